#define BOOST_TEST_MODULE FrontierExploration
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <random>
#include "PlannerTestWorld.h"

#include "hire/planners/PlannerFactory.h"
#include "hire/planners/frontier/FrontierExploration.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapMotionValidator.h"

using namespace hire;
using planners::FreeSpaceGrid;
using planners::FrontierExploration;
using spaces::PositionYawStateSpace;
namespace ob = ompl::base;

/// A solve's wall-clock safety net, not a claim (returns_within_the_time_budget makes those):
/// each solve returns when done; under ASan on CI's shared 2 cores one took over 1 s (5f82b2b).
constexpr double kSolveBudget = 10.0;

namespace
{
    /// 14 x 6 x 3 m world: known free for x < knownX (a pillar at x = 3), unknown beyond.
    struct World : test::PlannerTestWorld<FrontierExploration>
    {
        explicit World(double knownX = 6.0, Vec3 size = Vec3(14, 6, 3), bool distanceField = true)
        {
            MapParams p;
            p.bounds = Box3(Vec3::Zero(), size);
            p.distanceField = distanceField;
            map = std::make_shared<OccupancyMap>(p);
            map->setBox(Box3(Vec3::Zero(), Vec3(knownX, size.y(), size.z())), VoxelState::Free);
            map->setBox(Box3(Vec3(3, 2.5, 0), Vec3(3.5, 3.5, size.z())), VoxelState::Occupied);
            map->takeChanges();
            makeSpace();
            attach(std::make_shared<FrontierExploration>(si, map), Vec3(1, 1, 1.2), 50.0);
        }
    };

    /// count boxes of random position (corner in x 0.5-13, y 0.5-5, z zMin-2.5) and edges
    /// (0.1-maxEdge m) set to state in the 14 x 6 m room.
    void scatter(OccupancyMap &map, std::mt19937_64 &rng, int count, VoxelState state, double zMin,
                 double maxEdge)
    {
        std::uniform_real_distribution<double> ux(0.5, 13.0), uy(0.5, 5.0), uz(zMin, 2.5),
            us(0.1, maxEdge);
        for (int i = 0; i < count; ++i)
        {
            const Vec3 lo(ux(rng), uy(rng), uz(rng));
            map.setBox(Box3(lo, lo + Vec3(us(rng), us(rng), us(rng))), state);
        }
    }

    Vec3 endOf(const ompl::geometric::PathGeometric &p)
    {
        return PositionYawStateSpace::position(p.getState(p.getStateCount() - 1));
    }
}  // namespace

BOOST_AUTO_TEST_CASE(frontier_voxels_are_exactly_the_free_face_neighbours_of_unknown)
{
    World w;
    planners::FrontierClusterer clusterer;
    std::vector<planners::FrontierCluster> clusters;
    BOOST_TEST(clusterer.detect(*w.map, ob::plannerNonTerminatingCondition(), clusters));
    // The free layer x in [5.9, 6) borders the unknown half: 60 x 30 voxels.
    std::size_t voxels = 0;
    for (const auto &c : clusters)
    {
        voxels += c.voxels.size();
        BOOST_TEST(std::abs(c.centroid.x() - 5.95) < 1e-6);
        BOOST_TEST(c.outward.x() == 1.0);  // the unknown lies toward +x
        double reach = 0;
        for (const auto &v : c.voxels)
            reach = std::max(reach, (w.map->indexCenter(v) - c.centroid).norm());
        BOOST_TEST(reach <= 0.5 * clusterer.params().maxClusterExtent + 1e-9);
    }
    BOOST_TEST(voxels == 1800u);
    BOOST_TEST(clusters.size() > 4u);  // a 6 x 3 m plane split into pieces of <= 2 m
    // Components below the minimum size are dropped.
    planners::FrontierClusterParams p;
    p.minClusterSize = 2000;
    planners::FrontierClusterer strict(p);
    BOOST_TEST(strict.detect(*w.map, ob::plannerNonTerminatingCondition(), clusters));
    BOOST_TEST(clusters.empty());
}

BOOST_AUTO_TEST_CASE(lattice_moves_are_collision_free_and_shortcuts_stay_checked)
{
    World w(14.0);
    // Clutter: boxes of random size and position.
    std::mt19937_64 rng(7);
    scatter(*w.map, rng, 25, VoxelState::Occupied, 0.0, 0.8);
    FreeSpaceGrid grid(w.si, *w.map, 2);
    std::uniform_int_distribution<FreeSpaceGrid::Cell> pick(0, grid.cellCount() - 1);
    int checked = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const FreeSpaceGrid::Cell c = pick(rng);
        if (!grid.valid(c))
            continue;
        grid.forEachMove(c,
                         [&](FreeSpaceGrid::Cell m, double cost)
                         {
                             ++checked;
                             BOOST_TEST(grid.checkMotion(grid.center(c), grid.center(m)));
                             BOOST_TEST(cost >= (grid.center(m) - grid.center(c)).norm() - 1e-9);
                         });
    }
    BOOST_TEST(checked > 10000);
    // A Dijkstra path across the room, shortcut: every segment passes checkMotion.
    planners::GridSearch search;
    const FreeSpaceGrid::Cell a = grid.nearestValid(Vec3(0.5, 0.5, 1.0), 1.0);
    const FreeSpaceGrid::Cell b = grid.nearestValid(Vec3(13.5, 5.5, 1.5), 1.0);
    BOOST_REQUIRE(a != FreeSpaceGrid::kNone);
    BOOST_REQUIRE(b != FreeSpaceGrid::kNone);
    BOOST_TEST(search.run(grid, a, ob::plannerNonTerminatingCondition()));
    const auto cells = search.path(b);
    BOOST_REQUIRE(cells.size() > 10u);
    std::vector<Vec3> pts;
    for (auto c : cells)
        pts.push_back(grid.center(c));
    const std::vector<Vec3> way = grid.shortcut(pts, 1.5);
    BOOST_REQUIRE(way.size() >= 2u);
    BOOST_TEST(way.size() < pts.size());
    BOOST_TEST((way.front() - pts.front()).norm() < 1e-12);
    BOOST_TEST((way.back() - pts.back()).norm() < 1e-12);
    double length = 0;
    for (std::size_t k = 1; k < way.size(); ++k)
    {
        BOOST_TEST(grid.checkMotion(way[k - 1], way[k]));
        BOOST_TEST((way[k] - way[k - 1]).norm() <= 1.5 + 1e-9);
        length += (way[k] - way[k - 1]).norm();
    }
    BOOST_TEST(length >= (pts.back() - pts.front()).norm() - 1e-9);
}

// Where a lattice search starts from a robot position: the nearest valid cell that one motion
// reaches. Among unknown clutter (valid boxes avoid it, the distance field does not see it) the
// nearest valid cell is sometimes behind a blob the robot's own box clears (two-floor seed 6:
// the check started nowhere and the mission ended at 0.967 of the viewable space).
BOOST_AUTO_TEST_CASE(a_search_starts_at_the_nearest_valid_cell_one_motion_reaches)
{
    World w(14.0);
    std::mt19937_64 rng(11);
    scatter(*w.map, rng, 120, VoxelState::Unknown, 0.3, 0.3);
    std::uniform_real_distribution<double> ux(0.5, 13.0), uy(0.5, 5.0), uz(0.3, 2.5);
    FreeSpaceGrid grid(w.si, *w.map, 2);
    ob::State *s = w.si->allocState();
    int positions = 0, differ = 0;
    for (int i = 0; i < 4000; ++i)
    {
        const Vec3 p(ux(rng), uy(rng), uz(rng));
        PositionYawStateSpace::set(s, p, 0.0);
        if (!w.si->isValid(s))
            continue;
        ++positions;
        const FreeSpaceGrid::Cell entry = grid.nearestEntry(p, 1.0);
        const FreeSpaceGrid::Cell nearest = grid.nearestValid(p, 1.0);
        if (entry == FreeSpaceGrid::kNone)
        {
            for (FreeSpaceGrid::Cell c : grid.cellsWithin(p, 1.0))
                BOOST_TEST(!(grid.valid(c) && grid.checkMotion(p, grid.center(c))));
            continue;
        }
        BOOST_TEST(grid.valid(entry));
        BOOST_TEST(grid.checkMotion(p, grid.center(entry)));
        const double d = (grid.center(entry) - p).norm();
        BOOST_TEST(d <= 1.0 + 1e-9);
        // No valid cell nearer is reached by one motion.
        for (FreeSpaceGrid::Cell c : grid.cellsWithin(p, d - 1e-9))
            BOOST_TEST(!(grid.valid(c) && grid.checkMotion(p, grid.center(c))));
        differ += entry != nearest;
    }
    w.si->freeState(s);
    BOOST_TEST(positions > 1000);
    BOOST_TEST(differ > 0);  // the case exists: the nearest valid cell blocked, another reached
}

BOOST_AUTO_TEST_CASE(path_is_collision_free_and_ends_facing_the_nearest_frontier)
{
    for (double y : {1.0, 5.0})
    {
        World w;
        w.setStart(Vec3(4.5, y, 1.5), M_PI);
        BOOST_TEST(w.planner->solve(kSolveBudget) == ob::PlannerStatus::EXACT_SOLUTION);
        auto path = w.path();
        BOOST_REQUIRE(path);
        BOOST_TEST(path->check());
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
            BOOST_TEST(w.si->checkMotion(path->getState(i - 1), path->getState(i)));
        const Vec3 goal = endOf(*path);
        const double yaw = PositionYawStateSpace::yaw(path->getState(path->getStateCount() - 1));
        BOOST_TEST(goal.x() > 4.4);                // next to the frontier plane x = 6
        BOOST_TEST(std::abs(goal.y() - y) < 1.6);  // of the cluster nearest the robot
        BOOST_TEST(std::cos(yaw) > 0.7);           // facing the unknown (+x)
        BOOST_TEST(w.planner->viewGain(goal) > 50.0);
        BOOST_TEST(!w.planner->explorationComplete());
        const auto t = w.planner->componentTimes();
        BOOST_TEST(t.frontierMs > 0.0);
        BOOST_TEST(t.roadmapMs > 0.0);
    }
}

BOOST_AUTO_TEST_CASE(a_floor_cluster_is_seen_from_a_raised_planner_floor)
{
    // The planner's floor at 2.1 m over an unknown floor patch: no cell within view_radius
    // (1.5 m) has the centroid in the vertical field of view; the view is searched farther out.
    test::RaisedFloorWorld<FrontierExploration> w(2.1);
    BOOST_TEST(w.planner->solve(kSolveBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto &clusters = w.planner->clusters();
    const auto &views = w.planner->views();
    BOOST_REQUIRE(!clusters.empty());
    FreeSpaceGrid grid(w.si, *w.map, 2);
    const double tanV = std::tan(0.5 * 57.0 * M_PI / 180.0);
    for (std::size_t i = 0; i < clusters.size(); ++i)
    {
        BOOST_TEST_CONTEXT("cluster " << i)
        {
            BOOST_REQUIRE(views[i] != FreeSpaceGrid::kNone);
            const Vec3 d = clusters[i].centroid - grid.center(views[i]);
            BOOST_TEST(grid.center(views[i]).z() >= 2.1);
            BOOST_TEST(d.head<2>().norm() > 1.5);
            BOOST_TEST(std::abs(d.z()) <= d.head<2>().norm() * tanV);  // in view
        }
    }
}

BOOST_AUTO_TEST_CASE(fully_known_map_means_exploration_complete)
{
    World w(14.0);
    BOOST_TEST(w.planner->solve(kSolveBudget) == ob::PlannerStatus::ABORT);
    BOOST_TEST(w.planner->explorationComplete());
    BOOST_TEST(!w.path());
}

BOOST_AUTO_TEST_CASE(unobservable_frontiers_are_retired_and_exploration_ends)
{
    // Nothing in this loop updates the map, as if the unknown half could not be seen: each
    // reached view strikes its cluster; after max_goal_visits they are all retired.
    World w;
    int iterations = 0;
    std::vector<Vec3> goals;
    while (iterations < 200)
    {
        ++iterations;
        const ob::PlannerStatus s = w.planner->solve(kSolveBudget);
        if (s != ob::PlannerStatus::EXACT_SOLUTION)
            break;
        const Vec3 goal = endOf(*w.path());
        goals.push_back(goal);
        w.planner->notifyFlownPath({goal});
        w.setStart(goal, 0.0);
    }
    BOOST_TEST(w.planner->explorationComplete());
    BOOST_TEST(w.planner->clusterer().retiredCount() == 1800u);
    BOOST_TEST(goals.size() >= 2u * 4u);  // every cluster visited max_goal_visits = 2 times
    BOOST_TEST(iterations < 200);
}

BOOST_AUTO_TEST_CASE(reselection_avoids_blocked_points)
{
    World w;
    w.setStart(Vec3(4.5, 3.0, 1.5), 0.0);
    BOOST_TEST(w.planner->solve(kSolveBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    const Vec3 first = endOf(*w.path());
    BOOST_TEST(w.planner->reselect({first}, 0.6));
    const auto path = w.path();
    BOOST_REQUIRE(path);
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        BOOST_TEST((PositionYawStateSpace::position(path->getState(i)) - first).norm() > 0.6);
    ob::PlannerData data(w.si);
    w.planner->getPlannerData(data);
    BOOST_TEST(data.numStartVertices() == 1u);
    BOOST_TEST(data.numGoalVertices() == 1u);
}

BOOST_AUTO_TEST_CASE(returns_within_the_time_budget)
{
    {
        World w;
        w.si->setStateValidityChecker([](const ob::State *) { return false; });
        w.si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(w.si));
        w.si->setup();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = w.planner->solve(0.2);
        BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() <
                   0.2 + test::kTerminationSlack);
        BOOST_TEST(status != ob::PlannerStatus::EXACT_SOLUTION);
        BOOST_TEST(!w.planner->explorationComplete());
    }
    {
        // A large map whose frontier scan and search take far longer than 5 ms.
        World w(20.0, Vec3(40, 20, 3), false);
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = w.planner->solve(0.005);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        BOOST_TEST(s < 0.03);
        BOOST_TEST(status == ob::PlannerStatus::TIMEOUT);
    }
}

BOOST_AUTO_TEST_CASE(same_input_gives_the_same_path_and_other_goals_are_refused)
{
    World a, b;
    BOOST_TEST(a.planner->solve(kSolveBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(b.planner->solve(kSolveBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_REQUIRE(a.path()->getStateCount() == b.path()->getStateCount());
    for (std::size_t i = 0; i < a.path()->getStateCount(); ++i)
        BOOST_TEST(a.si->distance(a.path()->getState(i), b.path()->getState(i)) == 0.0);

    auto goal = std::make_shared<ob::GoalState>(a.si);
    ob::ScopedState<PositionYawStateSpace> g(a.si);
    PositionYawStateSpace::set(g.get(), Vec3(2, 2, 1), 0);
    goal->setState(g);
    a.pdef->setGoal(goal);
    BOOST_TEST(a.planner->solve(kSolveBudget) == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused)
{
    World w;
    w.setStart(Vec3(std::nan(""), 1, 1), 0.0);
    BOOST_TEST(w.planner->solve(kSolveBudget) == ob::PlannerStatus::INVALID_START);
    BOOST_CHECK_THROW(FrontierExploration(w.si, nullptr), InvalidInput);
    BOOST_TEST(!w.planner->params().setParam("view_radius", "0"));
    BOOST_TEST(!w.planner->params().setParam("grid_stride", "17"));
    BOOST_TEST(!w.planner->params().setParam("clearance", "-1"));
    BOOST_TEST(w.planner->frontierParams().viewRadius == 1.5);
    BOOST_TEST(w.planner->commonParams().gridStride == 2);
    BOOST_TEST(w.planner->params().setParam("min_cluster_size", "20"));
    BOOST_TEST(w.planner->clusterParams().minClusterSize == 20);
    BOOST_CHECK_THROW(FreeSpaceGrid(w.si, *w.map, 0), InvalidInput);
    // The factory knows the baselines.
    auto p = planners::makeExplorationPlanner("frontier", w.si, w.map, 1);
    BOOST_TEST(p->getName() == "Frontier");
    BOOST_CHECK_THROW(planners::makeExplorationPlanner("nope", w.si, w.map, 1), InvalidInput);
}
