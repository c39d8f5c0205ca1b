// HIRE's start-component expansion (HIRE::reconnectStart): a robot left in a pocket whose roadmap
// edges were pruned is not "exploration complete" while goals exist elsewhere.
#define BOOST_TEST_MODULE HIREReconnect
#include <ompl/base/PlannerStatus.h>
#include <boost/test/unit_test.hpp>

#include "PlannerTestWorld.h"

#include "hire/planners/hire/HIRE.h"
#include "hire/spaces/PositionYawStateSpace.h"

using namespace hire;
using planners::HIRE;
using spaces::PositionYawStateSpace;
namespace ob = ompl::base;

namespace
{
    /// 14 x 6 x 3 m world, known free for x < 6 and unknown beyond (the goals are near x = 6).
    /// After a few iterations a 2.4 m high table appears under x < 4 and the robot stands in the
    /// 0.6 m between its top and the ceiling: the table prunes every node and edge under it, so
    /// the robot's node has no edge, and the uniform stages (one sample each here) add none.
    struct World : test::PlannerTestWorld<HIRE>
    {
        static constexpr double kTableTop = 2.4;
        static constexpr double kTableEnd = 4.0;
        static constexpr double kRetired = 3.6;
        const Vec3 robot{2.0, 3.0, 2.7};

        explicit World(int reconnectFailures)
        {
            makeMap(Box3(Vec3(0, 0, 0), Vec3(14, 6, 3)), Box3(Vec3(0, 0, 0), Vec3(6, 6, 3)));
            map->takeChanges();
            // The pocket is sized for the bare box (the corridor's was 0.13 m high for the centre).
            validity::CollisionBox bare;
            bare.planningMargin = 0.0;
            makeSpace(bare);
            attach(std::make_shared<HIRE>(si, map), Vec3(5, 3, 1.2), 50.0);
            for (int i = 0; i < 3; ++i)
                BOOST_REQUIRE(planner->solve(test::kIterationBudget) ==
                              ob::PlannerStatus::EXACT_SOLUTION);

            map->setBox(Box3(Vec3(0, 0, 0), Vec3(kTableEnd, 6, kTableTop)), VoxelState::Occupied);
            planner->notifyMapChanges(map->takeChanges());
            BOOST_REQUIRE(valid(robot));
            setStart(robot, 0.0);
            // The robot just reached a goal here: the views above the table are spent (a sphere
            // through its corners).
            planner->retireViewsNear(robot, kRetired);
            planner->hireParams().localFailures = 1;
            planner->hireParams().globalFailures = 1;
            planner->hireParams().heuristicSampling = false;
            planner->hireParams().reconnectFailures = reconnectFailures;
        }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(a_start_cut_off_from_every_goal_is_reconnected)
{
    World w(500);
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(!w.planner->explorationComplete());
    BOOST_TEST(w.planner->lastStats().reconnected > 0u);
    const auto path = w.path();
    BOOST_REQUIRE(path);
    BOOST_REQUIRE(path->getStateCount() >= 2u);
    const Vec3 first = PositionYawStateSpace::position(path->getState(0));
    BOOST_TEST((first - w.robot).norm() < 1e-9);
    // The way out runs above the table to beyond its end; every waypoint and leg is free.
    const Vec3 goal = PositionYawStateSpace::position(path->getState(path->getStateCount() - 1));
    BOOST_TEST(goal.x() > World::kTableEnd, "goal " << goal.transpose());
    for (std::size_t k = 0; k < path->getStateCount(); ++k)
    {
        const Vec3 p = PositionYawStateSpace::position(path->getState(k));
        BOOST_TEST(w.valid(p), "waypoint " << p.transpose());
        if (p.x() < World::kTableEnd)
            BOOST_TEST(p.z() > World::kTableTop, "waypoint " << p.transpose());
        if (k > 0)
            BOOST_TEST(w.edgeFree(PositionYawStateSpace::position(path->getState(k - 1)), p));
    }
}

BOOST_AUTO_TEST_CASE(without_the_expansion_the_same_pocket_reads_as_complete)
{
    // The control: HIRE as it was, whose "no informative view reachable" was met by a two-node
    // component (hire-uniform, corridor_dynamic_9 seed 9, coverage 0.884 at 142 s).
    World w(0);
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::ABORT);
    BOOST_TEST(w.planner->explorationComplete());
    BOOST_TEST(w.planner->lastStats().reconnected == 0u);
}

BOOST_AUTO_TEST_CASE(no_goal_anywhere_stays_complete_without_sampling)
{
    // Goals retired everywhere: nothing to reconnect to, so the expansion adds no node.
    World w(500);
    w.planner->retireViewsNear(Vec3(7, 3, 1.5), 20.0);
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::ABORT);
    BOOST_TEST(w.planner->explorationComplete());
    BOOST_TEST(w.planner->lastStats().reconnected == 0u);
}
