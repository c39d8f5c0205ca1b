// hire/hire.h, the one header an embedding program includes: it compiles alone, without
// OpenCV, and gives the map, validity, every planner by name and the exploration loop.
#define BOOST_TEST_MODULE Umbrella
#include "hire/hire.h"

#ifdef CV_VERSION_MAJOR
#error "hire/hire.h must not include OpenCV (the frontier detector's images stay behind HIRE)"
#endif

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <memory>

using namespace hire;

namespace
{
    /// A 6 x 4 x 3 m map, known free from (0.2, 0.2, 0.2) to freeMax, unknown elsewhere.
    std::shared_ptr<OccupancyMap> room(const Vec3 &freeMax)
    {
        MapParams mp;
        mp.bounds = Box3(Vec3::Zero(), Vec3(6, 4, 3));
        auto map = std::make_shared<OccupancyMap>(mp);
        map->setBox(Box3(Vec3(0.2, 0.2, 0.2), freeMax), VoxelState::Free);
        return map;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_planner_by_name_from_the_umbrella_header)
{
    const auto map = room(Vec3(3, 3.8, 2.8));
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

// OMPL's allocator convention: planners::allocator(name, map, seed) builds a fresh planner in the
// SpaceInformation it is handed, for SimpleSetup and for tools::Benchmark beside OMPL's own (on a
// map loaded from a .bt file); an unknown name is refused when the allocator is asked for, not at
// its first call.
BOOST_AUTO_TEST_CASE(planner_allocators_serve_simple_setup_and_the_benchmark)
{
    // On a map loaded from its file, as a user's program would hold an explored map.bt.
    const std::string file = (std::filesystem::temp_directory_path() / "hire_umbrella.bt").string();
    room(Vec3(5.8, 3.8, 2.8))->save(file);
    const std::shared_ptr<const OccupancyMap> map = OccupancyMap::load(file);
    std::filesystem::remove(file);
    BOOST_TEST(map->knownVoxelsOutsideBounds() == 0u);
    auto space = std::make_shared<spaces::PositionYawStateSpace>(map->bounds());
    ompl::geometric::SimpleSetup ss(space);
    validity::installOctomapValidity(ss.getSpaceInformation(), map);
    ompl::base::ScopedState<spaces::PositionYawStateSpace> start(space), goal(space);
    spaces::PositionYawStateSpace::set(start.get(), Vec3(1, 1, 1.2), 0.0);
    spaces::PositionYawStateSpace::set(goal.get(), Vec3(5, 3, 1.2), 0.0);
    ss.setStartAndGoalStates(start, goal);

    const ompl::base::PlannerAllocator hire = planners::allocator("hire", map, 7);
    const ompl::base::PlannerPtr a = hire(ss.getSpaceInformation());
    const ompl::base::PlannerPtr b = hire(ss.getSpaceInformation());
    BOOST_TEST(a != b);  // fresh each call
    BOOST_TEST(a->getName() == "HIRE");
    BOOST_TEST(a->params().getParam("seed")->getValue() == "7");
    BOOST_TEST(planners::allocator("rrtconnect", map, 1)(ss.getSpaceInformation())->getName() ==
               "RRTConnect");
    BOOST_CHECK_THROW(planners::allocator("no-such-planner", map, 1), InvalidInput);
    BOOST_CHECK_THROW(planners::makeQueryPlanner("tour", ss.getSpaceInformation(), map, 1),
                      InvalidInput);  // an exploration planner only

    ss.setPlannerAllocator(hire);
    ss.setup();
    BOOST_TEST(ss.getPlanner()->getName() == "HIRE");
    BOOST_TEST(ss.solve(5.0) == ompl::base::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(ss.getSolutionPath().check());

    ompl::tools::Benchmark bench(ss, "allocators");
    bench.addPlannerAllocator(hire);
    bench.addPlannerAllocator(planners::allocator("prm", map, 1));
    ompl::tools::Benchmark::Request req(2.0, 1024.0, 2);
    req.displayProgress = false;
    req.saveConsoleOutput = false;
    bench.benchmark(req);
    const auto &runs = bench.getRecordedExperimentData().planners;
    BOOST_REQUIRE(runs.size() == 2u);
    for (const auto &p : runs)
    {
        BOOST_TEST(p.runs.size() == 2u, p.name);
        for (const auto &run : p.runs)
            BOOST_TEST(run.at("solved BOOLEAN") == "1", p.name);
    }
}
