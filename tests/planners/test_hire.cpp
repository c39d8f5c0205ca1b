#define BOOST_TEST_MODULE HIRE
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <boost/test/unit_test.hpp>

#include "PlannerTestWorld.h"

#include <chrono>
#include <cmath>

#include "hire/planners/PlannerFactory.h"
#include "hire/planners/hire/FrontierValidStateSampler.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapMotionValidator.h"

using namespace hire;
using planners::HIRE;
using spaces::PositionYawStateSpace;
namespace ob = ompl::base;

namespace
{
    /// 14 x 6 x 3 m world: known free for x < 6 (with a pillar), unknown beyond.
    struct World : test::PlannerTestWorld<HIRE>
    {
        explicit World(bool allKnown = false)
        {
            makeMap(Box3(Vec3(0, 0, 0), Vec3(14, 6, 3)),
                    Box3(Vec3(0, 0, 0), Vec3(allKnown ? 14 : 6, 6, 3)));
            map->setBox(Box3(Vec3(3, 2.5, 0), Vec3(3.5, 3.5, 3)), VoxelState::Occupied);
            map->takeChanges();
            makeSpace();
            attach(std::make_shared<HIRE>(si, map), Vec3(1, 1, 1.2), 50.0);
        }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(roadmap_stays_on_free_space_and_respects_spacing)
{
    World w;
    for (int i = 0; i < 3; ++i)
        BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto &rm = w.planner->roadmap();
    const auto &params = w.planner->hireParams();
    BOOST_TEST(rm.aliveCount() > 10u);
    for (std::size_t i = 0; i < rm.nodeCount(); ++i)
    {
        if (!rm.node(i).alive)
            continue;
        BOOST_TEST(w.valid(rm.node(i).position));
        for (std::size_t j : rm.neighbours(i))
        {
            const double len = (rm.node(j).position - rm.node(i).position).norm();
            BOOST_TEST(len <= params.maxEdgeLength + 1e-9);
            BOOST_TEST(w.edgeFree(rm.node(i).position, rm.node(j).position));
        }
    }
    // d_min between sampled nodes (node 0 is the start, added regardless of spacing).
    for (std::size_t i = 1; i < rm.nodeCount(); ++i)
        for (std::size_t j = i + 1; j < rm.nodeCount(); ++j)
            BOOST_TEST((rm.node(i).position - rm.node(j).position).norm() >=
                       params.minNodeDistance - 1e-9);
}

BOOST_AUTO_TEST_CASE(exploration_path_heads_for_the_unknown_and_carries_yaws)
{
    World w;
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    auto path =
        std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(w.pdef->getSolutionPath());
    BOOST_REQUIRE(path);
    BOOST_TEST(path->getStateCount() >= 1u);
    const Vec3 goal = PositionYawStateSpace::position(path->getState(path->getStateCount() - 1));
    // The best view looks into the unknown half (x > 6) from the known half.
    BOOST_TEST(goal.x() > 2.0);
    BOOST_TEST(w.planner->viewGain(goal) > 50.0);
    BOOST_TEST(!w.planner->explorationComplete());
}

BOOST_AUTO_TEST_CASE(solve_clear_cycles_keep_working)
{
    World w;
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    const std::size_t first = w.planner->roadmap().nodeCount();
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(w.planner->roadmap().nodeCount() >= first);  // the roadmap persists
    w.planner->clear();
    BOOST_TEST(w.planner->roadmap().nodeCount() == 0u);
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(w.si);
    w.planner->getPlannerData(data);
    BOOST_TEST(data.numVertices() == w.planner->roadmap().aliveCount());
    BOOST_TEST(data.numEdges() == 2 * w.planner->roadmap().edgeCount());  // undirected -> both ways
}

BOOST_AUTO_TEST_CASE(pruning_removes_exactly_the_nodes_under_a_new_obstacle)
{
    World w;
    for (int i = 0; i < 3; ++i)
        w.planner->solve(test::kIterationBudget);
    const auto &rm = w.planner->roadmap();
    std::vector<std::size_t> before;
    for (std::size_t i = 0; i < rm.nodeCount(); ++i)
        if (rm.node(i).alive)
            before.push_back(i);
    // A table moved into the known part of the room.
    w.map->setBox(Box3(Vec3(1.5, 3.5, 0), Vec3(3.0, 5.5, 1.5)), VoxelState::Occupied);
    w.planner->notifyMapChanges(w.map->takeChanges());
    w.planner->solve(test::kIterationBudget);
    std::size_t expectGone = 0, gone = 0;
    for (std::size_t i : before)
    {
        const bool freeNow = w.valid(rm.node(i).position);
        expectGone += !freeNow;
        gone += !rm.node(i).alive;
        BOOST_TEST(rm.node(i).alive == freeNow);
    }
    BOOST_TEST(expectGone > 0u);
    BOOST_TEST(gone == expectGone);
    for (auto [it, end] = boost::edges(rm.graph()); it != end; ++it)
        BOOST_TEST(w.edgeFree(rm.node(boost::source(*it, rm.graph())).position,
                              rm.node(boost::target(*it, rm.graph())).position));
}

BOOST_AUTO_TEST_CASE(point_to_point_query_on_a_known_map)
{
    World w(true);
    auto goal = std::make_shared<ob::GoalState>(w.si);
    ob::ScopedState<PositionYawStateSpace> g(w.si);
    PositionYawStateSpace::set(g.get(), Vec3(12, 5, 1.5), 1.0);
    goal->setState(g);
    w.pdef->setGoal(goal);
    BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
    auto path =
        std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(w.pdef->getSolutionPath());
    BOOST_REQUIRE(path);
    BOOST_TEST(path->check());
    const Vec3 end = PositionYawStateSpace::position(path->getState(path->getStateCount() - 1));
    BOOST_TEST((end - Vec3(12, 5, 1.5)).norm() < 1e-9);
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        BOOST_TEST(w.si->checkMotion(path->getState(i - 1), path->getState(i)));
}

BOOST_AUTO_TEST_CASE(start_in_collision_or_not_finite_is_refused)
{
    World w(true);
    auto goal = std::make_shared<ob::GoalState>(w.si);
    ob::ScopedState<PositionYawStateSpace> g(w.si);
    PositionYawStateSpace::set(g.get(), Vec3(12, 5, 1.5), 1.0);
    goal->setState(g);
    w.pdef->setGoal(goal);
    w.setStart(Vec3(3.25, 3.0, 1.5), 0.0);  // inside the pillar
    BOOST_TEST(w.planner->solve(1.0) == ob::PlannerStatus::INVALID_START);
    BOOST_TEST(!w.pdef->getSolutionPath());

    World e;  // exploration mode: a NaN pose is refused, nothing is added to the roadmap
    e.setStart(Vec3(std::nan(""), 1, 1), 0.0);
    BOOST_TEST(e.planner->solve(1.0) == ob::PlannerStatus::INVALID_START);
    BOOST_TEST(e.planner->roadmap().nodeCount() == 0u);
}

BOOST_AUTO_TEST_CASE(never_valid_checker_returns_within_the_time_budget)
{
    World w(true);
    w.si->setStateValidityChecker([](const ob::State *) { return false; });
    w.si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(w.si));
    w.si->setup();
    for (bool pointToPoint : {false, true})
    {
        if (pointToPoint)
        {
            auto goal = std::make_shared<ob::GoalState>(w.si);
            ob::ScopedState<PositionYawStateSpace> g(w.si);
            PositionYawStateSpace::set(g.get(), Vec3(12, 5, 1.5), 0);
            goal->setState(g);
            w.pdef->setGoal(goal);
        }
        w.planner->clear();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = w.planner->solve(0.2);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        BOOST_TEST(s < 0.2 + test::kTerminationSlack);
        BOOST_TEST(status != ob::PlannerStatus::EXACT_SOLUTION);
    }
}

BOOST_AUTO_TEST_CASE(parameters_have_ranges_and_refuse_bad_values)
{
    World w;
    BOOST_TEST(w.planner->params().hasParam("alpha"));
    BOOST_TEST(w.planner->params().hasParam("heuristic_sampling"));
    BOOST_TEST(!w.planner->params()["min_node_distance"].getRangeSuggestion().empty());
    BOOST_TEST(w.planner->params().setParam("alpha", "0.7"));
    BOOST_TEST(w.planner->hireParams().alpha == 0.7);
    BOOST_TEST(!w.planner->params().setParam("alpha", "1.5"));  // OMPL reports the setter's refusal
    BOOST_TEST(!w.planner->params().setParam("max_edge_length", "0.5"));  // below d_min
    BOOST_TEST(w.planner->hireParams().alpha == 0.7);                     // unchanged
    BOOST_TEST(w.planner->hireParams().maxEdgeLength == 1.5);
    BOOST_TEST(w.planner->hireParams().nearCandidates == 10);
    BOOST_TEST(!w.planner->params().setParam("near_candidates", "-1"));
    BOOST_TEST(w.planner->params().setParam("near_candidates", "0"));  // the paper's Alg. 2
    BOOST_TEST(w.planner->hireParams().nearCandidates == 0);
    BOOST_TEST(!w.planner->params().setParam("waypoint_gain_weight", "1.5"));
    BOOST_TEST(w.planner->params().setParam("waypoint_gain_weight", "0.25"));
    BOOST_TEST(w.planner->hireParams().waypointGainWeight == 0.25);
    // Flags read and write as OMPL's 0 and 1; a fraction is kept exactly.
    BOOST_TEST(w.planner->params().setParam("heuristic_sampling", "0"));
    BOOST_TEST(!w.planner->hireParams().heuristicSampling);
    BOOST_TEST(w.planner->params()["heuristic_sampling"].getValue() == "0");
    BOOST_TEST(w.planner->params()["heuristic_sampling"].getRangeSuggestion() == "0,1");
    BOOST_TEST(w.planner->params().setParam("extension_distance", "1.25"));
    BOOST_TEST(w.planner->params()["extension_distance"].getValue() == "1.25");
    BOOST_TEST(!w.planner->params().setParam("neighbours", "2.5"));
    BOOST_TEST(w.planner->hireParams().neighbours == 15);
    // The information gain's tunables are planner keys; its camera is not (it follows the
    // sensor: setCameraModel).
    BOOST_TEST(w.planner->params().setParam("surface_gap_depth", "3"));
    BOOST_TEST(w.planner->gainParams().surfaceGapDepth == 3);
    BOOST_TEST(!w.planner->params().setParam("surface_gap_depth", "127"));
    BOOST_TEST(!w.planner->params().hasParam("hfov_deg"));
}

BOOST_AUTO_TEST_CASE(frontier_sampler_draws_valid_states_inside_the_circles)
{
    World w(true);
    auto regions = std::make_shared<std::vector<planners::FrontierRegion>>();
    planners::FrontierRegion r;
    r.center = Vec3(10, 3, 1.5);
    r.radius = 1.0;
    r.weight = 1.0;
    regions->push_back(r);
    planners::FrontierValidStateSampler sampler(w.si.get(), regions);
    ob::ScopedState<PositionYawStateSpace> s(w.si);
    for (int i = 0; i < 200; ++i)
    {
        BOOST_REQUIRE(sampler.sample(s.get()));
        const Vec3 p = PositionYawStateSpace::position(s.get());
        BOOST_TEST((p - r.center).head<2>().norm() <= 1.0 + 1e-9);
        BOOST_TEST(std::abs(p.z() - 1.5) < 1e-9);
        BOOST_TEST(w.si->isValid(s.get()));
    }
}

BOOST_AUTO_TEST_CASE(a_view_taken_forgets_the_voxels_it_did_not_see)
{
    // From (5.5, 3, 1.2) facing +x the camera looks into the unknown half (x >= 6). Had it
    // looked, it would have mapped them; that they are still unknown is what notifyViewTaken()
    // stands for (voxels the camera cannot see as eq. 2 assumes).
    World w;
    w.planner->solve(test::kIterationBudget);  // sets up the gain model
    const Vec3 p(5.5, 3.0, 1.2);
    const double before = w.planner->viewGain(p);
    BOOST_TEST(before > 1000.0);
    w.planner->notifyViewTaken(p, 0.0);
    const double after = w.planner->viewGain(p);
    BOOST_TEST(w.planner->unseenVoxels().count() > 1000u);
    // The best view now looks elsewhere, or past the forgotten core of this one: it lost at
    // least the core's voxels (all of the best bin's when it was the facing one).
    BOOST_TEST(after < before);
    // Off: nothing is forgotten.
    World off;
    off.planner->solve(test::kIterationBudget);
    BOOST_TEST(off.planner->params().setParam("forget_unseen", "0"));
    off.planner->notifyViewTaken(p, 0.0);
    BOOST_TEST(off.planner->unseenVoxels().count() == 0u);
    BOOST_TEST(off.planner->viewGain(p) == before);
    // clear() forgets what was forgotten.
    w.planner->clear();
    BOOST_TEST(w.planner->unseenVoxels().count() == 0u);
}

BOOST_AUTO_TEST_CASE(hire_paper_is_the_paper_s_algorithm)
{
    World w;
    const auto paper = std::dynamic_pointer_cast<HIRE>(
        planners::makeExplorationPlanner("hire-paper", w.si, w.map, 3));
    BOOST_REQUIRE(paper);
    BOOST_TEST(paper->getName() == "HIRE-paper");
    BOOST_TEST(paper->hireParams().nearCandidates == 0);
    BOOST_TEST(paper->hireParams().reconnectFailures == 0);
    BOOST_TEST(!paper->hireParams().forgetUnseen);
    BOOST_TEST(!paper->hireParams().tourOrder);
    BOOST_TEST(!paper->hireParams().pathShortcut);
    BOOST_TEST(paper->hireParams().gainCalibrationWindow == 0);
    BOOST_TEST(paper->gainParams().surfaceGapDepth == 0);  // eq. 2 as written
    BOOST_TEST(paper->hireParams().heuristicSampling);
    BOOST_TEST(paper->hireParams().seed == 3);
    const auto ours =
        std::dynamic_pointer_cast<HIRE>(planners::makeExplorationPlanner("hire", w.si, w.map, 3));
    BOOST_TEST(ours->hireParams().nearCandidates == 10);
    BOOST_TEST(ours->hireParams().forgetUnseen);
    BOOST_TEST(ours->hireParams().pathShortcut);
    BOOST_TEST(ours->hireParams().gainCalibrationWindow == 10);
    // Ours: rays stop two voxels past a surface gap (docs/design.md); the parameter's value.
    BOOST_TEST(ours->gainParams().surfaceGapDepth == 2);
    BOOST_TEST(ours->params()["surface_gap_depth"].getValue() == "2");
    // The gain's parameter is an OMPL parameter of the planner, validated like the others.
    BOOST_TEST(ours->params().setParam("surface_gap_depth", "0"));
    BOOST_TEST(ours->gainParams().surfaceGapDepth == 0);
    BOOST_TEST(!ours->params().setParam("surface_gap_depth", "-1"));
    BOOST_TEST(ours->gainParams().surfaceGapDepth == 0);
}

BOOST_AUTO_TEST_CASE(goals_that_see_nothing_raise_the_candidate_threshold)
{
    // No sensor here: every goal selected turns nothing known. With a window of 2, the third
    // solve has two outcomes of 0 over their predictions: the share is clamped to the floor,
    // 0.25, and the threshold is 4 x min_information_gain (a 2 m^3 view counts as 0.5 m^3).
    World w;
    w.planner->hireParams().gainCalibrationWindow = 2;
    w.planner->hireParams().gainCalibrationFloor = 0.25;
    w.planner->setup();  // setup() makes the calibration from the parameters
    const double base = w.planner->hireParams().minInformationGain;
    for (int i = 0; i < 2; ++i)
    {
        BOOST_TEST(w.planner->solve(test::kIterationBudget) == ob::PlannerStatus::EXACT_SOLUTION);
        BOOST_TEST(w.planner->minInformationGain() == base);
    }
    w.planner->solve(test::kIterationBudget);
    BOOST_TEST(w.planner->minInformationGain() == 4.0 * base);
    // The unknown half turned known since the last selection (144,000 voxels, more than the
    // two predictions in the window) brings it back.
    w.map->setBox(Box3(Vec3(6, 0, 0), Vec3(14, 6, 3)), VoxelState::Free);
    w.planner->solve(test::kIterationBudget);
    BOOST_TEST(w.planner->minInformationGain() == base);
}

BOOST_AUTO_TEST_CASE(a_grown_space_starts_the_calibration_again)
{
    // As when the loop gives the planner the space below the people back: the outcomes had
    // above say nothing of the views below, and the threshold is the one set until the window
    // fills again.
    World w;
    auto *space = w.space.get();
    const Box3 full = space->bounds();
    Box3 raised = full;
    raised.min().z() = 1.0;
    space->setBounds(raised);
    w.planner->hireParams().gainCalibrationWindow = 2;
    w.planner->setup();  // setup() makes the calibration from the parameters
    const double base = w.planner->hireParams().minInformationGain;
    for (int i = 0; i < 3; ++i)
        w.planner->solve(test::kIterationBudget);
    BOOST_TEST(w.planner->minInformationGain() == 5.0 * base);  // floor 0.2
    space->setBounds(full);
    w.planner->solve(test::kIterationBudget);
    BOOST_TEST(w.planner->minInformationGain() == base);
}
