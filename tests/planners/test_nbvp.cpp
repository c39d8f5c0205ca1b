#define BOOST_TEST_MODULE NBVP
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include "PlannerTestWorld.h"

#include "hire/planners/PlannerFactory.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/planners/nbvp/NBVP.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapMotionValidator.h"

using namespace hire;
using planners::NBVP;
using spaces::PositionYawStateSpace;
namespace ob = ompl::base;

namespace
{
    /// 14 x 6 x 3 m world: known free for x < knownX (a pillar at x = 3), unknown beyond.
    struct World : test::PlannerTestWorld<NBVP>
    {
        explicit World(double knownX = 6.0, int seed = 1)
        {
            makeMap(Box3(Vec3(0, 0, 0), Vec3(14, 6, 3)), Box3(Vec3(0, 0, 0), Vec3(knownX, 6, 3)));
            map->setBox(Box3(Vec3(3, 2.5, 0), Vec3(3.5, 3.5, 3)), VoxelState::Occupied);
            map->takeChanges();
            makeSpace();
            auto nbvp = std::make_shared<NBVP>(si, map);
            nbvp->nbvpParams().seed = seed;
            const double minGain = nbvp->minInformationGain();
            attach(nbvp, Vec3(1, 1, 1.2), minGain);
        }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(tree_is_valid_and_gains_follow_the_receding_horizon_formula)
{
    World w;
    BOOST_TEST(w.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto &tree = w.planner->tree();
    const auto &p = w.planner->nbvpParams();
    BOOST_TEST(tree.size() > std::size_t(p.initialNodes));
    BOOST_TEST((tree[0].position - Vec3(1, 1, 1.2)).norm() < 1e-12);  // rooted at the robot
    for (std::size_t i = 1; i < tree.size(); ++i)
    {
        const auto &n = tree[i];
        const auto &parent = tree[n.parent];
        BOOST_TEST(n.parent < i);
        BOOST_TEST(w.valid(n.position));
        BOOST_TEST(w.map->distance(n.position) >= p.minClearance);
        const double edge = (n.position - parent.position).norm();
        BOOST_TEST(edge <= p.maxEdgeLength + 1e-9);
        BOOST_TEST(std::abs(n.cost - (parent.cost + edge)) < 1e-9);
        // Gain(n) = Gain(parent) + IG(n, yaw) exp(-lambda c(n)) (Bircher et al., eq. 1).
        BOOST_TEST(std::abs(n.gain - (parent.gain + n.viewGain * std::exp(-p.lambda * n.cost))) <
                   1e-9);
        BOOST_TEST(n.yaw >= -M_PI);
        BOOST_TEST(n.yaw <= M_PI);
    }
    // The best branch ends at the node of largest gain and reaches the threshold.
    const auto &branch = w.planner->bestBranch();
    BOOST_REQUIRE(branch.size() >= 2u);
    BOOST_TEST(branch.front() == 0u);
    for (const auto &n : tree)
        BOOST_TEST(n.gain <= tree[branch.back()].gain);
    BOOST_TEST(w.planner->lastStats().bestGain >= p.minBranchGain);
    // Only the first edge is returned: [start, first node of the branch], with its yaw.
    auto path = w.path();
    BOOST_REQUIRE(path);
    BOOST_TEST(path->getStateCount() == 2u);
    BOOST_TEST(path->check());
    BOOST_TEST(w.si->checkMotion(path->getState(0), path->getState(1)));
    const auto &first = tree[branch[1]];
    BOOST_TEST((PositionYawStateSpace::position(path->getState(1)) - first.position).norm() <
               1e-12);
    BOOST_TEST(std::abs(std::remainder(PositionYawStateSpace::yaw(path->getState(1)) - first.yaw,
                                       2 * M_PI)) < 1e-9);
    BOOST_TEST(!w.planner->explorationComplete());
    ob::PlannerData data(w.si);
    w.planner->getPlannerData(data);
    BOOST_TEST(data.numVertices() == tree.size());
    BOOST_TEST(data.numEdges() == tree.size() - 1);
}

BOOST_AUTO_TEST_CASE(best_branch_heads_for_the_unknown_and_its_rest_seeds_the_next_tree)
{
    World w;
    w.setStart(Vec3(1, 3, 1.5), M_PI);
    BOOST_TEST(w.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto &tree = w.planner->tree();
    const auto branch = w.planner->bestBranch();
    const Vec3 best = tree[branch.back()].position;
    BOOST_TEST(best.x() > 2.0);  // toward the unknown half (x > 6), away from the x = 0 wall
    BOOST_TEST(w.planner->viewGain(best) > 50.0);
    // The robot flies the first edge; the next tree starts with the rest of the branch.
    const Vec3 next = tree[branch[1]].position;
    std::vector<Vec3> kept;
    for (std::size_t k = 2; k < branch.size(); ++k)
        kept.push_back(tree[branch[k]].position);
    w.setStart(next, tree[branch[1]].yaw);
    BOOST_TEST(w.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(w.planner->lastStats().reused == kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k)
        BOOST_TEST((w.planner->tree()[k + 1].position - kept[k]).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(fully_known_map_ends_exploration_after_complete_after_iterations)
{
    World w(14.0);
    const int n = w.planner->nbvpParams().completeAfter;
    for (int i = 1; i <= n; ++i)
    {
        const ob::PlannerStatus s = w.planner->solve(5.0);
        BOOST_TEST(s == ob::PlannerStatus::ABORT);
        BOOST_TEST(w.planner->explorationComplete() == (i == n));
        BOOST_TEST(w.planner->lastStats().bestGain < w.planner->nbvpParams().minBranchGain);
        BOOST_TEST(w.planner->tree().size() ==
                   std::size_t(w.planner->nbvpParams().maxNodes) + 1);  // grew to the cut-off
    }
    // Something to see again: the count starts over.
    w.map->setBox(Box3(Vec3(10, 0, 0), Vec3(14, 6, 3)), VoxelState::Unknown);
    BOOST_TEST(w.planner->solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST(!w.planner->explorationComplete());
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
    }
    {
        // Nothing informative and a huge node budget: growth runs until the budget ends.
        World w(14.0);
        BOOST_TEST(w.planner->params().setParam("max_nodes", "1000000"));
        BOOST_TEST(w.planner->params().setParam("max_failures", "10000000"));
        // The whole map was just set: its distance field is brought up to date here, as the
        // exploration loop does before each plan, not by the planner's first query inside the
        // budget (one uninterruptible update of the 14 x 6 x 3 m field took 0.16-0.2 s).
        w.map->updateDistanceField();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = w.planner->solve(0.2);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        BOOST_TEST(s >= 0.2);
        BOOST_TEST(s < 0.2 + test::kTerminationSlack);
        BOOST_TEST(status == ob::PlannerStatus::TIMEOUT);
    }
}

BOOST_AUTO_TEST_CASE(same_seed_same_tree_other_seed_other_tree)
{
    World a(6.0, 7), b(6.0, 7), c(6.0, 8);
    for (World *w : {&a, &b, &c})
        BOOST_TEST(w->planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_REQUIRE(a.planner->tree().size() == b.planner->tree().size());
    for (std::size_t i = 0; i < a.planner->tree().size(); ++i)
    {
        BOOST_TEST((a.planner->tree()[i].position - b.planner->tree()[i].position).norm() == 0.0);
        BOOST_TEST(a.planner->tree()[i].yaw == b.planner->tree()[i].yaw);
    }
    BOOST_TEST((a.planner->tree()[1].position - c.planner->tree()[1].position).norm() > 0.0);
    // clear() starts the same sequence again.
    const Vec3 first = a.planner->tree()[1].position;
    a.planner->clear();
    a.setStart(Vec3(1, 1, 1.2), 0.0);
    BOOST_TEST(a.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST((a.planner->tree()[1].position - first).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(invalid_start_is_rooted_nearby_and_reselection_avoids_blocked_points)
{
    World w;
    // Right next to the pillar (x 3..3.5): the robot's own box overlaps it.
    w.setStart(Vec3(2.9, 3.0, 1.2), 0.0);
    BOOST_TEST(!w.valid(Vec3(2.9, 3.0, 1.2)));
    BOOST_TEST(w.planner->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const Vec3 root = w.planner->tree()[0].position;
    BOOST_TEST(w.valid(root));
    BOOST_TEST((root - Vec3(2.9, 3.0, 1.2)).norm() <= w.planner->nbvpParams().startSearchRadius);
    auto path = w.path();
    BOOST_TEST(path->getStateCount() == 3u);  // start, root, first node
    // Re-selection: the best branch whose first edge keeps away from the blocked point.
    const Vec3 first = PositionYawStateSpace::position(path->getState(2));
    if (w.planner->reselect({first}, 0.3))
        BOOST_TEST((PositionYawStateSpace::position(w.path()->getState(2)) - first).norm() > 0.3);
}

BOOST_AUTO_TEST_CASE(bad_input_and_other_goals_are_refused)
{
    World w;
    w.setStart(Vec3(1, std::nan(""), 1), 0.0);
    BOOST_TEST(w.planner->solve(1.0) == ob::PlannerStatus::INVALID_START);
    w.setStart(Vec3(1, 1, 1.2), 0.0);
    auto goal = std::make_shared<ob::GoalState>(w.si);
    ob::ScopedState<PositionYawStateSpace> g(w.si);
    PositionYawStateSpace::set(g.get(), Vec3(2, 2, 1), 0);
    goal->setState(g);
    w.pdef->setGoal(goal);
    BOOST_TEST(w.planner->solve(1.0) == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    BOOST_CHECK_THROW(NBVP(w.si, nullptr), InvalidInput);
    BOOST_TEST(!w.planner->params().setParam("lambda", "-0.1"));
    BOOST_TEST(!w.planner->params().setParam("max_nodes", "5"));  // below initial_nodes (15)
    BOOST_TEST(!w.planner->params().setParam("max_edge_length", "25"));
    BOOST_TEST(w.planner->nbvpParams().lambda == 0.5);
    BOOST_TEST(w.planner->nbvpParams().maxNodes == 1500);
    BOOST_TEST(w.planner->params().setParam("lambda", "0.25"));
    BOOST_TEST(w.planner->nbvpParams().lambda == 0.25);
    BOOST_TEST(w.planner->minInformationGain() == 0.0);
    auto p = planners::makeExplorationPlanner("nbvp", w.si, w.map, 3);
    BOOST_TEST(p->getName() == "NBVP");
    BOOST_TEST(std::dynamic_pointer_cast<NBVP>(p)->nbvpParams().seed == 3);
}
