// Embedding HIRE in a plain OMPL program: a point-to-point query with ompl::geometric::SimpleSetup
// on HIRE's R^3 x SO(2) state space, an OctoMap-based occupancy map, HIRE's validity checking, its
// frontier sampler and the HIRE planner. Exits 0 only if the query is solved with a valid path.
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <iostream>
#include <memory>

#include "hire/hire.h"
#include "hire/planners/hire/FrontierDetector.h"  // the frontiers for the sampler (OpenCV)

namespace ob = ompl::base;
namespace og = ompl::geometric;
using hire::Box3;
using hire::Vec3;
using hire::VoxelState;

int main()
{
    // 1. The map: an 8 x 6 x 3 m room, known free inside, walls all around and a dividing wall
    //    with a 1.4 m doorway. A real program would insert depth images or load a map:
    //    hire::OccupancyMap::load("map.bt") (the file's extent), or copy its own OctoMap:
    //    hire::OccupancyMap::fromOctree(tree, params).
    hire::MapParams params;
    params.resolution = 0.1;
    params.bounds = Box3(Vec3(0, 0, 0), Vec3(8, 6, 3));
    auto map = std::make_shared<hire::OccupancyMap>(params);
    map->setBox(params.bounds, VoxelState::Occupied);
    map->setBox(Box3(Vec3(0.2, 0.2, 0.2), Vec3(7.8, 5.8, 2.8)), VoxelState::Free);
    map->setBox(Box3(Vec3(3.9, 0.2, 0.2), Vec3(4.1, 4.4, 2.8)), VoxelState::Occupied);  // wall
    map->takeChanges();  // the planner is told about later changes (HIRE::notifyMapChanges)

    // 2. The state space (x, y, z, yaw) bounded by the map, and SimpleSetup on it.
    auto space = std::make_shared<hire::spaces::PositionYawStateSpace>(map->bounds());
    og::SimpleSetup ss(space);
    const ob::SpaceInformationPtr &si = ss.getSpaceInformation();

    // 3. Validity: the UAV's collision box must overlap only free voxels (unknown counts as
    //    occupied); motions are checked as swept boxes.
    hire::validity::installOctomapValidity(si, map);

    // 4. HIRE's frontier sampler as the valid state sampler: samplers allocated from si (by OMPL
    //    planners such as PRM) draw inside the frontier circles found in the map, uniformly when
    //    there are none (as in this fully known room). HIRE samples its frontiers itself.
    auto frontiers = std::make_shared<std::vector<hire::planners::FrontierRegion>>(
        hire::planners::FrontierDetector().detect(*map));
    si->setValidStateSamplerAllocator(
        hire::planners::FrontierValidStateSampler::allocator(frontiers));

    // 5. The query: start and goal on either side of the wall. With a plain goal state (any
    //    GoalSampleableRegion) HIRE answers a point-to-point query on its roadmap; with an
    //    InformativeViewGoal it explores instead.
    ob::ScopedState<hire::spaces::PositionYawStateSpace> start(space), goal(space);
    hire::spaces::PositionYawStateSpace::set(start.get(), Vec3(1.0, 1.0, 1.2), 0.0);
    hire::spaces::PositionYawStateSpace::set(goal.get(), Vec3(7.0, 1.0, 1.2), 1.57);
    ss.setStartAndGoalStates(start, goal);

    // 6. The planner works on the same map. An OMPL planner allocator builds it (any name of
    //    hire::planners::explorationPlannerNames() or queryPlannerNames(), seeded); the class
    //    itself would do as well: std::make_shared<hire::planners::HIRE>(si, map).
    ss.setPlannerAllocator(hire::planners::allocator("hire", map, 1));
    ss.setup();

    const ob::PlannerStatus status = ss.solve(5.0);
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::cerr << "not solved: " << status.asString() << "\n";
        return 1;
    }
    og::PathGeometric &path = ss.getSolutionPath();
    const bool valid = path.check();
    std::cout << "solved: " << path.getStateCount() << " states, path length " << path.length()
              << " m, " << (valid ? "valid" : "INVALID") << "\n";
    return valid ? 0 : 1;
}
