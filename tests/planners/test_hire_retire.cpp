// HIRE::retireViewsNear (ExplorationPlanner): views the exploration loop found unproductive are
// not chosen as goals again, including roadmap nodes the frontier stage adds there afterwards.
#define BOOST_TEST_MODULE HIRERetire
#include <ompl/base/PlannerStatus.h>
#include <boost/test/unit_test.hpp>

#include "PlannerTestWorld.h"

#include <limits>

#include "hire/planners/hire/HIRE.h"
#include "hire/spaces/PositionYawStateSpace.h"

using namespace hire;
using planners::HIRE;
using spaces::PositionYawStateSpace;
namespace ob = ompl::base;

namespace
{
    /// 14 x 6 x 3 m world: known free for x < 6, unknown beyond (informative views near x = 6).
    struct World : test::PlannerTestWorld<HIRE>
    {
        World()
        {
            makeMap(Box3(Vec3(0, 0, 0), Vec3(14, 6, 3)), Box3(Vec3(0, 0, 0), Vec3(6, 6, 3)));
            map->takeChanges();
            makeSpace();
            attach(std::make_shared<HIRE>(si, map), Vec3(1, 1, 1.2), 50.0);
        }
        Vec3 goal() const
        {
            const auto p = path();
            BOOST_REQUIRE(p);
            return PositionYawStateSpace::position(p->getState(p->getStateCount() - 1));
        }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(a_retired_region_also_retires_nodes_added_later)
{
    World w;
    // Retired before the roadmap has a node there: the nodes sampled later are no goals either.
    const Vec3 centre(5.0, 3.0, 1.5);
    const double radius = 2.5;
    w.planner->retireViewsNear(centre, radius);
    for (int i = 0; i < 4; ++i)
    {
        const ob::PlannerStatus s = w.planner->solve(test::kIterationBudget);
        if (s != ob::PlannerStatus::EXACT_SOLUTION)
            break;
        BOOST_TEST((w.goal() - centre).norm() > radius, "goal " << w.goal().transpose());
    }
    // Nodes in the region exist (they may be waypoints), none is a goal.
    std::size_t inside = 0;
    for (std::size_t i = 0; i < w.planner->roadmap().nodeCount(); ++i)
        if ((w.planner->roadmap().node(i).position - centre).norm() <= radius)
            ++inside;
    BOOST_TEST(inside > 0u);
}

BOOST_AUTO_TEST_CASE(everything_retired_means_exploration_complete_until_clear)
{
    World w;
    w.planner->retireViewsNear(Vec3(7, 3, 1.5), 20.0);
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::ABORT);
    BOOST_TEST(w.planner->explorationComplete());
    w.planner->clear();  // forgets the retired regions with the roadmap
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(!w.planner->explorationComplete());
    // A point that is not finite retires nothing.
    w.planner->retireViewsNear(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0), 20.0);
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
}
