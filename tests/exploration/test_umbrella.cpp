// hire/hire.h, the one header an embedding program includes: it compiles alone, without
// OpenCV, and gives the map, validity, every planner by name and the exploration loop.
#define BOOST_TEST_MODULE Umbrella
#include "hire/hire.h"

#ifdef CV_VERSION_MAJOR
#error "hire/hire.h must not include OpenCV (the frontier detector's images stay behind HIRE)"
#endif

#include <ompl/base/SpaceInformation.h>
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <memory>

using namespace hire;

BOOST_AUTO_TEST_CASE(every_planner_by_name_from_the_umbrella_header)
{
    MapParams mp;
    mp.bounds = Box3(Vec3::Zero(), Vec3(6, 4, 3));
    auto map = std::make_shared<OccupancyMap>(mp);
    map->setBox(Box3(Vec3(0.2, 0.2, 0.2), Vec3(3, 3.8, 2.8)), VoxelState::Free);
    auto space = std::make_shared<spaces::PositionYawStateSpace>(map->bounds());
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    const auto checker = validity::installOctomapValidity(si, map);
    si->setup();
    BOOST_REQUIRE(checker);
    BOOST_TEST(si->getStateValidityChecker() == checker);

    const std::vector<std::string> names = planners::explorationPlannerNames();
    for (const char *expected : {"hire", "hire-paper", "hire-uniform", "tour", "frontier", "nbvp"})
        BOOST_TEST(std::count(names.begin(), names.end(), expected) == 1, expected);
    for (const std::string &name : names)
    {
        const ompl::base::PlannerPtr p = planners::makeExplorationPlanner(name, si, map, 1);
        BOOST_REQUIRE(p);
        BOOST_TEST(dynamic_cast<planners::ExplorationPlanner *>(p.get()) != nullptr, name);
    }
    BOOST_CHECK_THROW(planners::makeExplorationPlanner("no-such-planner", si, map, 1),
                      InvalidInput);
    // HIRE by class, as the README's embedding example builds it.
    BOOST_TEST(std::make_shared<planners::HIRE>(si, map)->getName() == "HIRE");
}
