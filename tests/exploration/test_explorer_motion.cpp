// How the loop moves the robot between goals: where it turns on the spot before it flies
// (ExplorerParams::blindTurnWhen), and the replan before the arrival that flies on to the next
// goal without stopping (ExplorerParams::replanAhead).
#define BOOST_TEST_MODULE ExplorerMotion
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "ScriptedViews.h"
#include "hire/exploration/Explorer.h"

using namespace hire;
using exploration::ExplorerParams;
using exploration::LoopAction;
using exploration::ReplanReason;
using test::quietLoop;
using test::Rig;

namespace
{
    /// The robot at (5, 2, 1) facing +x; the one goal behind it, at (3, 2, 1): a half turn.
    Vec3 afterOneSecondFlyingBack(ExplorerParams::BlindTurnWhen when)
    {
        ExplorerParams ep = quietLoop();
        ep.blindTurnWhen = when;
        Rig rig({Vec3(3, 2, 1)}, ep);
        rig.ref.position = Vec3(5, 2, 1);
        rig.run(1.0);
        return rig.ref.position;
    }

    const std::vector<Vec3> kLine = {Vec3(3, 2, 1), Vec3(5, 2, 1), Vec3(7, 2, 1), Vec3(9, 2, 1)};

    /// The mission over kLine: the time the last goal is reached and the lowest speed between
    /// the first departure and that arrival.
    struct LineFlight
    {
        double arrival{0};
        double slowest{1e9};
        std::vector<exploration::IterationRecord> iterations;
    };
    LineFlight flyTheLine(double replanAhead, bool onTheWay = true)
    {
        ExplorerParams ep = quietLoop();
        ep.replanAhead = replanAhead;
        ep.completionCheck = false;
        Rig rig(kLine, ep);
        rig.planner->onTheWay = onTheWay;
        LineFlight f;
        bool departed = false;
        for (double t = 0.0; t < 60.0 && !rig.explorer->complete(); t += 0.05)
        {
            rig.ref = rig.explorer->update(t, rig.ref.position, rig.ref.velocity, rig.ref.yaw);
            const double speed = rig.ref.velocity.norm();
            departed = departed || speed > 0.5;
            if (f.arrival == 0.0 && (rig.ref.position - kLine.back()).norm() < 0.05)
                f.arrival = t;
            if (departed && f.arrival == 0.0)
                f.slowest = std::min(f.slowest, speed);
        }
        f.iterations = rig.explorer->iterations();
        return f;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(where_nobody_was_seen_the_robot_flies_off_without_turning_first)
{
    // Always: the half turn at 0.8 rad/s takes 3.9 s before the robot moves; near people only
    // (the default), with no person seen, it sets off at once and turns on the way.
    const Vec3 start(5, 2, 1);
    BOOST_TEST((afterOneSecondFlyingBack(ExplorerParams::BlindTurnWhen::Always) - start).norm() <
               1e-6);
    BOOST_TEST(
        (afterOneSecondFlyingBack(ExplorerParams::BlindTurnWhen::NearPeople) - start).norm() > 0.1);
}

BOOST_AUTO_TEST_CASE(replanning_ahead_flies_through_the_goals_without_stopping)
{
    // Four goals 2 m apart in a line. Replanning at the arrival, the robot stops at each (from
    // rest to rest, 2 m at 1 m/s^2 take at least 2 * sqrt(2) = 2.8 s); replanning 1 s ahead it
    // flies on: it never slows below 0.2 m/s before the last goal and gets there sooner.
    const LineFlight stops = flyTheLine(0.0);
    const LineFlight flows = flyTheLine(1.0);
    BOOST_TEST(stops.slowest < 0.05);
    BOOST_TEST(flows.slowest > 0.2);
    BOOST_REQUIRE(stops.arrival > 0.0);
    BOOST_REQUIRE(flows.arrival > 0.0);
    BOOST_TEST(flows.arrival < stops.arrival - 2.0);
    int arriving = 0;
    for (const auto &r : flows.iterations)
        arriving += r.reason == ReplanReason::Arriving ? 1 : 0;
    BOOST_TEST(arriving >= 3);
    for (const auto &r : stops.iterations)
        BOOST_TEST((r.reason != ReplanReason::Arriving));
}

BOOST_AUTO_TEST_CASE(the_same_goal_found_ahead_is_flown_on_to_and_judged_on_its_whole_flight)
{
    // The planner answers the early call with the goal being flown to: the flight goes on
    // (FlewOn). Its arrival's stall test counts what the flight saw since it began: 9 m^3 of
    // the unknown shell mapped in its first second keep the goal's views; without them (the
    // control) the goal, reached with nothing gained, retires its views.
    const Vec3 goal(5, 2, 1);
    for (const bool seen : {true, false})
    {
        ExplorerParams ep = quietLoop();
        ep.replanAhead = 1.0;
        ep.completionCheck = false;
        Rig rig({goal, goal, Vec3(7, 2, 1)}, ep);
        rig.run(60.0,
                [&](double t)
                {
                    if (seen && std::abs(t - 1.0) < 1e-6)
                        rig.map->setBox(Box3(Vec3(0, 0, 0), Vec3(10, 0.3, 3)), VoxelState::Free);
                });
        int flewOn = 0;
        for (const auto &r : rig.explorer->iterations())
            flewOn += r.action == LoopAction::FlewOn ? 1 : 0;
        BOOST_TEST(flewOn >= 1);
        bool retired = false;
        for (const Vec3 &p : rig.planner->retired)
            retired = retired || (p - goal).norm() < 1e-6;
        BOOST_TEST(retired == !seen, (seen ? "seen" : "control"));
        // iterations.csv's gained_m3 counts each voxel once over the rows: the 9 m^3 in the
        // row the flight began with, none again in its 'flew on' row.
        double recorded = 0.0;
        for (const auto &r : rig.explorer->iterations())
            recorded += std::isfinite(r.gainedVolume) ? r.gainedVolume : 0.0;
        BOOST_TEST(std::abs(recorded - (seen ? 9.0 : 0.0)) < 1e-6, "recorded " << recorded);
    }
}

BOOST_AUTO_TEST_CASE(a_planner_that_does_not_replan_on_the_way_is_asked_at_the_arrival_only)
{
    // ExplorationPlanner::replansOnTheWay false (the frontier and tour baselines): replanAhead
    // has no effect, the robot stops at every goal.
    const LineFlight f = flyTheLine(1.0, false);
    BOOST_TEST(f.slowest < 0.05);
    for (const auto &r : f.iterations)
        BOOST_TEST((r.reason != ReplanReason::Arriving));
}

namespace
{
    /// The goal at x, then one back at (5, 2, 1), replanning 1 s ahead: the rows of the mission
    /// and the largest x the planner's box (0.3 m half extent in x) reached.
    std::pair<std::vector<exploration::IterationRecord>, double> reverseAfter(double x)
    {
        ExplorerParams ep = quietLoop();
        ep.replanAhead = 1.0;
        ep.completionCheck = false;
        Rig rig({Vec3(x, 2, 1), Vec3(5, 2, 1)}, ep);
        double reach = 0.0;
        rig.run(40.0, [&](double) { reach = std::max(reach, rig.ref.position.x() + 0.3); });
        return {rig.explorer->iterations(), reach};
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_flight_on_that_momentum_would_carry_out_of_known_space_is_not_taken)
{
    // Known free up to x = 9.7. The first goal's planner box reaches 9.65; 1 s before its
    // arrival the robot still flies at speed, and a turn back to (5, 2, 1) from there would
    // carry the box past 9.7 before it turns: the flight to the first goal goes on (FlewOn),
    // it brakes there, and turns back at the arrival. The control, 2 m short of the edge, flies
    // on to the new goal at speed.
    const auto [edge, edgeReach] = reverseAfter(9.35);
    const auto [open, openReach] = reverseAfter(7.35);
    // The first call ahead of an arrival (at the first goal): what came of it.
    auto firstAhead = [](const std::vector<exploration::IterationRecord> &rows)
    {
        for (const auto &r : rows)
            if (r.reason == ReplanReason::Arriving)
                return std::optional<LoopAction>(r.action);
        return std::optional<LoopAction>();
    };
    BOOST_REQUIRE(firstAhead(edge).has_value());
    BOOST_REQUIRE(firstAhead(open).has_value());
    BOOST_TEST((*firstAhead(edge) == LoopAction::FlewOn));
    BOOST_TEST((*firstAhead(open) != LoopAction::FlewOn));
    BOOST_TEST(edgeReach <= 9.7 + 1e-9, "reach " << edgeReach);
    BOOST_TEST(openReach > 7.35 + 0.3 + 0.05, "reach " << openReach);  // momentum: past the goal
}

// A polyline that its own box sweep finds blocked at the start is not flown. Flown, the next
// tick cancels it and the robot, having flown its first 0.1 s, creeps on towards what blocks it
// replan after replan (tall tunnel seed 6 touched a hanging arch so, at 0.1 m/s).
BOOST_AUTO_TEST_CASE(a_polyline_blocked_from_its_start_is_not_flown)
{
    auto flightsTo = [](bool patch)
    {
        ExplorerParams ep = quietLoop();
        ep.optimizeTrajectory = false;  // the polyline
        ep.completionCheck = false;
        Rig rig({Vec3(9, 2, 1)}, ep);
        // 0.4 m ahead of the robot's centre at (1, 2, 1), across the straight path to the goal
        // and past the sweep's 0.2 m start exemption: the robot box (0.25 m half width) clears
        // it by 0.15 m where it stands.
        if (patch)
            rig.map->setBox(Box3(Vec3(1.4, 1.8, 0.8), Vec3(1.5, 2.2, 1.2)), VoxelState::Occupied);
        rig.run(5.0);
        std::size_t flights = 0;
        for (const exploration::IterationRecord &r : rig.explorer->iterations())
            flights += r.goal.allFinite() && (r.goal - Vec3(9, 2, 1)).norm() < 1e-6;
        return std::make_pair(flights, rig.ref.position);
    };
    const auto [blocked, at] = flightsTo(true);
    BOOST_TEST(blocked == 0u);
    BOOST_TEST((at - Vec3(1, 2, 1)).norm() < 1e-6);  // it did not move
    // Control: without the patch the same polyline is flown.
    BOOST_TEST(flightsTo(false).first == 1u);
}
