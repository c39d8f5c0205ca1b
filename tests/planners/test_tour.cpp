#define BOOST_TEST_MODULE TourExploration
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <numeric>
#include <random>
#include "PlannerTestWorld.h"

#include "hire/planners/PlannerFactory.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/planners/tour/TourExploration.h"
#include "hire/planners/tour/TourSolver.h"
#include "hire/planners/tour/ViewpointSampler.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapMotionValidator.h"

using namespace hire;
using planners::FreeSpaceGrid;
using planners::TourExploration;
using planners::TourSolver;
using spaces::PositionYawStateSpace;
namespace ob = ompl::base;

namespace
{
    /// 16 x 8 x 3 m room, known free except two unknown pockets: one at each end.
    struct World : test::PlannerTestWorld<TourExploration>
    {
        explicit World(bool allKnown = false)
        {
            MapParams p;
            p.bounds = Box3(Vec3::Zero(), Vec3(16, 8, 3));
            map = std::make_shared<OccupancyMap>(p);
            map->setBox(p.bounds, VoxelState::Free);
            if (!allKnown)
            {
                map->setBox(Box3(Vec3(0, 0, 0), Vec3(1.5, 2, 3)), VoxelState::Unknown);
                map->setBox(Box3(Vec3(14.5, 6, 0), Vec3(16, 8, 3)), VoxelState::Unknown);
            }
            map->setBox(Box3(Vec3(7, 3, 0), Vec3(8, 5, 3)), VoxelState::Occupied);  // pillar
            map->takeChanges();
            makeSpace();
            attach(std::make_shared<TourExploration>(si, map), Vec3(5, 4, 1.2), 50.0);
        }
    };

    Eigen::MatrixXd euclidean(const std::vector<Vec3> &pts)
    {
        const int n = int(pts.size());
        Eigen::MatrixXd c(n, n);
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b)
                c(a, b) = (pts[std::size_t(a)] - pts[std::size_t(b)]).norm();
        return c;
    }

    /// Shortest open tour from 0 by enumeration.
    double bruteForce(const Eigen::MatrixXd &c)
    {
        std::vector<int> rest(std::size_t(c.rows() - 1));
        std::iota(rest.begin(), rest.end(), 1);
        double best = 1e300;
        do
        {
            std::vector<int> order{0};
            order.insert(order.end(), rest.begin(), rest.end());
            best = std::min(best, TourSolver::length(c, order));
        } while (std::next_permutation(rest.begin(), rest.end()));
        return best;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(tour_solver_finds_short_open_tours)
{
    // Points on a line, given shuffled: the optimal open tour from the left end sweeps right.
    std::vector<Vec3> line{Vec3(0, 0, 0)};
    for (int x : {5, 2, 9, 1, 7, 3, 8, 4, 6})
        line.emplace_back(x, 0, 0);
    const auto c = euclidean(line);
    const auto order = TourSolver::solve(c, 100, ob::plannerNonTerminatingCondition());
    BOOST_TEST(TourSolver::length(c, order) == 9.0);
    // Random instances: a permutation from 0, never longer than nearest neighbour, within 10 % of
    // the optimum here (2-opt is a heuristic; these small instances are checked exactly).
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 10);
    double worst = 1.0;
    for (int trial = 0; trial < 30; ++trial)
    {
        std::vector<Vec3> pts;
        for (int i = 0; i < 8; ++i)
            pts.emplace_back(u(rng), u(rng), 0);
        const auto m = euclidean(pts);
        const auto o = TourSolver::solve(m, 100, ob::plannerNonTerminatingCondition());
        std::vector<int> sorted = o;
        std::sort(sorted.begin(), sorted.end());
        BOOST_TEST(o.front() == 0);
        BOOST_TEST((sorted == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
        const double len = TourSolver::length(m, o);
        BOOST_TEST(len <= TourSolver::length(m, TourSolver::nearestNeighbour(m)) + 1e-9);
        worst = std::max(worst, len / bruteForce(m));
    }
    BOOST_TEST(worst < 1.1);
    // Bad matrices are refused.
    Eigen::MatrixXd bad = c;
    bad(1, 2) = -1;
    BOOST_CHECK_THROW(TourSolver::solve(bad, 10, ob::plannerNonTerminatingCondition()),
                      InvalidInput);
    BOOST_CHECK_THROW(
        TourSolver::solve(Eigen::MatrixXd(2, 3), 10, ob::plannerNonTerminatingCondition()),
        InvalidInput);
}

BOOST_AUTO_TEST_CASE(line_of_sight_and_visibility_counts)
{
    World w(true);
    Eigen::Vector3i target;
    BOOST_REQUIRE(w.map->toIndex(Vec3(12.05, 4.05, 1.05), target));
    BOOST_TEST(planners::ViewpointSampler::lineOfSight(*w.map, Vec3(10.05, 4.05, 1.05), target));
    // Through the pillar (x 7..8): hidden.
    BOOST_TEST(!planners::ViewpointSampler::lineOfSight(*w.map, Vec3(5.05, 4.05, 1.05), target));
    planners::ViewpointSampler sampler;
    const std::vector<Eigen::Vector3i> samples{target};
    BOOST_TEST(sampler.countVisible(*w.map, Vec3(10.05, 4.05, 1.05), 0.0, samples) == 1);
    BOOST_TEST(sampler.countVisible(*w.map, Vec3(10.05, 4.05, 1.05), M_PI, samples) ==
               0);  // behind
    BOOST_TEST(sampler.countVisible(*w.map, Vec3(11.05, 4.05, 0.05), 0.0, samples) ==
               0);  // too steep
    BOOST_TEST(sampler.countVisible(*w.map, Vec3(5.05, 4.05, 1.05), 0.0, samples) ==
               0);  // occluded
    planners::ViewpointParams bad;
    bad.radiusMin = 3;
    bad.radiusMax = 2;
    BOOST_CHECK_THROW(bad.validate(), InvalidInput);
    BOOST_CHECK_THROW(planners::ViewpointSampler{bad}, InvalidInput);
}

namespace
{
    /// The planner's floor at floorZ over an unknown floor patch (RaisedFloorWorld): every cluster
    /// gets a valid view from the allowed heights, far enough out for the vertical field of
    /// view, that sees it.
    void checkRaisedFloorViews(double floorZ)
    {
        test::RaisedFloorWorld<TourExploration> w(floorZ);
        BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
        BOOST_TEST(!w.planner->explorationComplete());
        const auto &clusters = w.planner->clusters();
        const auto &views = w.planner->views();
        BOOST_REQUIRE(!clusters.empty());
        FreeSpaceGrid grid(w.si, *w.map, 2);
        planners::ViewpointSampler sampler;
        for (std::size_t i = 0; i < clusters.size(); ++i)
        {
            BOOST_TEST_CONTEXT("cluster " << i)
            {
                BOOST_REQUIRE(views[i] != FreeSpaceGrid::kNone);
                const Vec3 v = grid.center(views[i]);
                BOOST_TEST(v.z() >= floorZ);
                BOOST_TEST(w.valid(v));
                BOOST_TEST((v - clusters[i].centroid).head<2>().norm() >= 3.0);
                const int seen =
                    sampler.countVisible(*w.map, v, w.planner->viewYaws()[i], clusters[i].voxels);
                BOOST_TEST(seen >= 0.5 * sampler.params().minVisibleVoxels);
            }
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_floor_cluster_gets_a_view_from_a_raised_planner_floor)
{
    // FUEL's rings (0.5-2.5 m) at the cluster's heights are below the planner's floor; the views
    // come from the valid heights, about 3.7 m out. At 2.04 m the lattice level nearest the
    // clamped height (1.95 m; levels every 0.2 m from 0.15 m) is below the floor.
    for (const double floorZ : {2.1, 2.04})
    {
        BOOST_TEST_CONTEXT("floor at " << floorZ)
        {
            checkRaisedFloorViews(floorZ);
        }
    }
}

BOOST_AUTO_TEST_CASE(views_see_their_clusters_and_the_tour_visits_them_all)
{
    World w;
    BOOST_TEST(w.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto &clusters = w.planner->clusters();
    const auto &views = w.planner->views();
    BOOST_REQUIRE(!clusters.empty());
    std::size_t withView = 0;
    planners::ViewpointSampler sampler;
    FreeSpaceGrid grid(w.si, *w.map, 2);
    for (std::size_t i = 0; i < clusters.size(); ++i)
    {
        if (views[i] == FreeSpaceGrid::kNone)
            continue;
        ++withView;
        const Vec3 v = grid.center(views[i]);
        BOOST_TEST(w.valid(v));
        // The view sees its cluster at its yaw (chosen on a subsample: at least half of the
        // min_visible_voxels it was accepted with).
        const int seen =
            sampler.countVisible(*w.map, v, w.planner->viewYaws()[i], clusters[i].voxels);
        BOOST_TEST(seen >= 0.5 * sampler.params().minVisibleVoxels);
        // On a candidate ring (<= 2.5 m, +-0.5 m in height), snapped to the lattice.
        BOOST_TEST((v - clusters[i].centroid).norm() <= std::hypot(2.5, 0.5) + grid.spacing());
    }
    BOOST_TEST(w.planner->lastTour().size() == withView);
    BOOST_TEST(w.planner->lastTourLength() > 0.0);
    // The robot flies to the first view of the tour, along a collision-free path.
    auto path = w.path();
    BOOST_REQUIRE(path);
    BOOST_TEST(path->check());
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        BOOST_TEST(w.si->checkMotion(path->getState(i - 1), path->getState(i)));
    const Vec3 end = PositionYawStateSpace::position(path->getState(path->getStateCount() - 1));
    const std::size_t first = w.planner->lastTour().front();
    BOOST_TEST((end - grid.center(views[first])).norm() < 1e-9);
    BOOST_TEST(w.planner->viewGain(end) > 0.0);
    BOOST_TEST(!w.planner->explorationComplete());
}

BOOST_AUTO_TEST_CASE(the_tour_starts_with_the_nearer_pocket)
{
    // From near the first pocket (x < 1.5) the open tour starts there; from near the other one
    // (x > 14.5) it starts there.
    for (const auto &[start, nearLowX] :
         {std::pair{Vec3(3, 2, 1.2), true}, std::pair{Vec3(13, 6, 1.2), false}})
    {
        World w;
        w.setStart(start, 0.0);
        BOOST_REQUIRE(w.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
        BOOST_REQUIRE(!w.planner->lastTour().empty());  // front() of an empty tour is UB
        const auto &c = w.planner->clusters()[w.planner->lastTour().front()];
        BOOST_TEST((c.centroid.x() < 8.0) == nearLowX);
        // The cost cache makes the second iteration on the same map search less.
        const int first = w.planner->lastMatrixSearches();
        BOOST_TEST(w.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
        BOOST_TEST(w.planner->lastMatrixSearches() <= first);
    }
}

BOOST_AUTO_TEST_CASE(fully_known_map_means_exploration_complete)
{
    World w(true);
    BOOST_TEST(w.planner->solve(1.0) == ob::PlannerStatus::ABORT);
    BOOST_TEST(w.planner->explorationComplete());
}

BOOST_AUTO_TEST_CASE(returns_within_the_time_budget_under_a_never_valid_checker)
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
    // A 1 ms budget on the real checker: returns promptly whatever stage it interrupts.
    World v;
    const auto t1 = std::chrono::steady_clock::now();
    v.planner->solve(0.001);
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() < 0.02);
}

BOOST_AUTO_TEST_CASE(same_input_gives_the_same_path_and_parameters_are_checked)
{
    World a, b;
    BOOST_TEST(a.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(b.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_REQUIRE(a.path()->getStateCount() == b.path()->getStateCount());
    for (std::size_t i = 0; i < a.path()->getStateCount(); ++i)
        BOOST_TEST(a.si->distance(a.path()->getState(i), b.path()->getState(i)) == 0.0);
    BOOST_TEST(a.planner->lastTour() == b.planner->lastTour());

    BOOST_TEST(!a.planner->params().setParam("view_radius_min", "-1"));
    BOOST_TEST(!a.planner->params().setParam("view_radial_steps", "0"));
    BOOST_TEST(!a.planner->params().setParam("max_two_opt_passes", "-3"));
    BOOST_TEST(a.planner->params().setParam("min_visible_voxels", "30"));
    BOOST_TEST(a.planner->viewpointParams().minVisibleVoxels == 30.0);
    BOOST_CHECK_THROW(TourExploration(a.si, nullptr), InvalidInput);
    auto p = planners::makeExplorationPlanner("tour", a.si, a.map, 1);
    BOOST_TEST(p->getName() == "Tour");
}
