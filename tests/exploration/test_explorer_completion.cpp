// Who ends an exploration mission: the planner (ExplorationPlanner::explorationComplete() for
// ExplorerParams::completeAfter iterations in a row), not a count of unproductive goals. An
// unproductive goal (reached, and the map hardly grew) only retires the views around it
// (ExplorationPlanner::retireViewsNear). And what a mission starts from: M_init, the space set
// free at take-off.
#define BOOST_TEST_MODULE ExplorerCompletion
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ScriptedViews.h"
#include "hire/exploration/Explorer.h"

using namespace hire;
using exploration::ExplorerParams;
using exploration::LoopAction;
using exploration::ReplanReason;
using spaces::PositionYawStateSpace;
using test::quietLoop;
using test::Rig;

namespace
{
    const std::vector<Vec3> kViews = {Vec3(3, 2, 1),   Vec3(5, 2, 1),   Vec3(7, 2, 1),
                                      Vec3(9, 2, 1),   Vec3(7, 2, 1.8), Vec3(5, 2, 1.8),
                                      Vec3(3, 2, 1.8), Vec3(1, 2, 1.8)};

    const Vec3 kGoal(5, 2, 1), kAlternative(2, 3, 2);

    /// The iterations that started a completion-check flight (to a view or a gate), in order.
    std::vector<exploration::IterationRecord> checkFlights(const Rig &rig)
    {
        std::vector<exploration::IterationRecord> out;
        for (const exploration::IterationRecord &r : rig.explorer->iterations())
            if (r.action == LoopAction::CompletionCheck || r.action == LoopAction::CompletionGate)
                out.push_back(r);
        return out;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(unproductive_goals_retire_views_but_do_not_end_the_mission)
{
    // The planner's views alone: the completion check, which has its own cases below, would
    // fly on beside the retired ones (every view here predicts 1 m^3, every flight gains 0).
    ExplorerParams ep = quietLoop();
    ep.completionCheck = false;
    Rig rig(kViews, ep);
    rig.run(300.0);
    // Every view was flown to although none added anything (the old rule stopped after four in
    // a row, with informative views left).
    BOOST_TEST(rig.planner->flownTo() == kViews.size());
    BOOST_REQUIRE(rig.planner->retired.size() == kViews.size());
    for (std::size_t i = 0; i < kViews.size(); ++i)
        BOOST_TEST((rig.planner->retired[i] - kViews[i]).norm() < 0.3, "view " << i);
    for (const exploration::IterationRecord &r : rig.explorer->iterations())
        BOOST_TEST(r.status() != "stalled");
    // Each iteration that started a trajectory records its goal (the view, in order) and that
    // goal's predicted gain; the others record none (iterations.csv's goal columns).
    std::size_t flown = 0;
    for (const exploration::IterationRecord &r : rig.explorer->iterations())
    {
        if (!r.goal.allFinite())
        {
            BOOST_TEST(std::isnan(r.goalGain));
            continue;
        }
        BOOST_REQUIRE(flown < kViews.size());
        BOOST_TEST((r.goal - kViews[flown]).norm() < 1e-6, "goal " << flown);
        BOOST_TEST(std::isfinite(r.goalGain));
        ++flown;
    }
    BOOST_TEST(flown == kViews.size());
    // What came of each iteration is filled in at the next one: the flight to each view is
    // flown before the next replan, so it has a length; only the last record has none yet.
    const auto &its = rig.explorer->iterations();
    BOOST_REQUIRE(!its.empty());
    BOOST_TEST(std::isnan(its.back().flownLength));
    for (std::size_t i = 0; i + 1 < its.size(); ++i)
    {
        BOOST_TEST(std::isfinite(its[i].gainedVolume));
        BOOST_TEST(its[i].flownLength >= 0.0);
        if (its[i].goal.allFinite())
            BOOST_TEST(its[i].flownLength > 0.1, "iteration " << i);
    }
}

// Regression (frontier, floorplan2_dynamic_5, every seed at cf57bd0): a goal cancelled because its
// view gain fell below the threshold was chosen again at once, 1555 times in a row. Chosen again
// after such a cancel, it now retires the views around it; one cancel alone does not.
BOOST_AUTO_TEST_CASE(a_goal_cancelled_twice_as_no_longer_informative_retires_its_views)
{
    const Vec3 dull(7, 2, 1), next(3, 2, 1.8);
    auto cancels = [](const Rig &rig)
    {
        const auto &its = rig.explorer->iterations();
        return std::count_if(its.begin(), its.end(),
                             [](const exploration::IterationRecord &r)
                             { return r.reason == ReplanReason::GoalNotInformative; });
    };
    Rig twice({dull, dull, next}, quietLoop());
    twice.planner->uninformative = dull;
    twice.run(300.0);
    BOOST_TEST(cancels(twice) == 2);
    BOOST_REQUIRE(!twice.planner->retired.empty());
    BOOST_TEST((twice.planner->retired.front() - dull).norm() < 1e-6);
    BOOST_TEST(twice.planner->flownTo() == 3u);
    // Control: cancelled once, then another view: nothing retired for the cancel (the only
    // retirement is the unproductive arrival at the next view).
    Rig once({dull, next}, quietLoop());
    once.planner->uninformative = dull;
    once.run(300.0);
    BOOST_TEST(cancels(once) == 1);
    for (const Vec3 &p : once.planner->retired)
        BOOST_TEST((p - dull).norm() > 1.0);
}

BOOST_AUTO_TEST_CASE(the_mission_ends_when_the_planner_is_complete_complete_after_times)
{
    ExplorerParams ep = quietLoop();
    ep.completeAfter = 3;
    Rig rig(kViews, ep);
    rig.run(300.0);
    BOOST_TEST(rig.explorer->complete());
    BOOST_TEST(rig.planner->explorationComplete());
    // The last completeAfter iterations found nothing, and the planner said it was complete.
    const std::string aborted =
        ompl::base::PlannerStatus(ompl::base::PlannerStatus::ABORT).asString();
    const auto &its = rig.explorer->iterations();
    BOOST_REQUIRE(its.size() >= kViews.size() + 3);
    for (std::size_t k = its.size() - 3; k < its.size(); ++k)
        BOOST_TEST(its[k].status() == aborted);
    BOOST_TEST(its[its.size() - 4].status() != aborted);

    // A planner with views left is never cut short: the loop keeps going to the time limit.
    std::vector<Vec3> backAndForth;
    for (int k = 0; k < 40; ++k)
        backAndForth.push_back(k % 2 == 0 ? Vec3(7, 2, 1) : Vec3(3, 2, 1));
    Rig endless(backAndForth, quietLoop());
    endless.run(60.0);
    BOOST_TEST(!endless.explorer->complete());
    BOOST_TEST(endless.planner->retired.size() >= 5);
}

namespace
{
    constexpr double kCooldown = 5.0;

    /// A planner that always chooses the goal (5, 2, 1), and (2, 3, 2) once when re-selection
    /// blocks that goal; a person appears on the way for 0.2 s every 2 s (a pacing walker who
    /// turns back into the path), cutting off each trajectory to the goal.
    Rig goalBehindABlinkingPerson(double cooldown, std::vector<double> &conflicts)
    {
        ExplorerParams ep = quietLoop();
        ep.conflictRepeats = 3;
        ep.conflictCooldown = cooldown;
        ep.people.trackTimeout = 0.2;
        Rig rig(std::vector<Vec3>(200, kGoal), ep);
        rig.planner->offerAlternative(kAlternative);
        rig.run(20.0,
                [&rig](double t)
                {
                    DynamicObstacles seen;
                    if (std::fmod(t, 2.0) >= 1.0 && std::fmod(t, 2.0) < 1.2)
                    {
                        DynamicObstacle person;
                        person.id = 1;
                        person.position = Vec3(4.0, 2.0, 0.9);
                        person.stamp = t;
                        seen.push_back(person);
                    }
                    rig.explorer->setPeople(seen, t);
                });
        for (const exploration::IterationRecord &r : rig.explorer->iterations())
            if (r.reason == ReplanReason::PersonConflict)
                conflicts.push_back(r.time);
        return rig;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_goal_people_keep_cutting_off_cools_down_and_is_flown_to_again_after)
{
    std::vector<double> conflicts;
    Rig rig = goalBehindABlinkingPerson(kCooldown, conflicts);
    BOOST_REQUIRE(conflicts.size() >= 3);
    const double cooledAt = conflicts[2];
    BOOST_TEST(rig.explorer->goalCooldowns() >= 1);
    bool alternativeFlown = false, goalAgain = false;
    for (const exploration::IterationRecord &r : rig.explorer->iterations())
    {
        BOOST_TEST_MESSAGE("t " << r.time << " " << toString(r.reason) << ": goal "
                                << r.goal.transpose() << " reselections " << r.reselections);
        if (!r.goal.allFinite() || r.time < cooledAt)
            continue;
        if ((r.goal - kAlternative).norm() < 1e-6)
        {
            alternativeFlown = true;
            BOOST_TEST(r.time < cooledAt + kCooldown);
        }
        else if ((r.goal - kGoal).norm() < 1e-6)
        {
            // Not flown to during its cool-down; flown to again after it.
            BOOST_TEST(r.time >= cooledAt + kCooldown - 1e-9);
            goalAgain = true;
        }
    }
    BOOST_TEST(alternativeFlown);
    BOOST_TEST(goalAgain);
}

BOOST_AUTO_TEST_CASE(control_without_a_cooldown_the_cut_off_goal_is_chosen_again_and_again)
{
    std::vector<double> conflicts;
    Rig rig = goalBehindABlinkingPerson(0.0, conflicts);
    BOOST_TEST(conflicts.size() >= 5);
    BOOST_TEST(rig.explorer->goalCooldowns() == 0);
    for (const exploration::IterationRecord &r : rig.explorer->iterations())
        BOOST_TEST(!(r.goal.allFinite() && (r.goal - kAlternative).norm() < 1e-6));
}

namespace
{
    /// One goal, 4 m ahead, behind a walker last detected 8 s before every update (at (3, 2),
    /// walking along +y): out of view, its reachable set spans the 4 m wide box and every path
    /// to the goal, while the track is never dropped (PeopleTrackerParams::trackTimeout 12 s).
    /// Its own box, held where its constant-velocity prediction ends (2 s on, at (3, 3)), leaves
    /// the straight path at y = 2 clear.
    Rig goalBehindAnOutOfViewWalker(double freezeTimeout, double &closest)
    {
        closest = kInfinity;  // the robot's closest approach to the goal
        ExplorerParams ep = quietLoop();
        ep.freezeTimeout = freezeTimeout;
        Rig rig(std::vector<Vec3>(200, kGoal), ep);  // offered at every replan (one per view)
        rig.run(60.0,
                [&](double t)
                {
                    closest = std::min(closest, (rig.ref.position - kGoal).norm());
                    DynamicObstacle walker;
                    walker.id = 0;
                    walker.position = Vec3(3.0, 2.0, 0.9);
                    walker.velocity = Vec3(0.0, 0.5, 0.0);
                    walker.stamp = t - 8.0;
                    rig.explorer->setPeople({walker}, t);
                });
        return rig;
    }

    /// Time of the first iteration that started a trajectory to the goal (infinity if none).
    double firstFlightToGoal(const Rig &rig)
    {
        for (const exploration::IterationRecord &r : rig.explorer->iterations())
            if (r.goal.allFinite() && (r.goal - kGoal).norm() < 1e-6)
                return r.time;
        return kInfinity;
    }
}  // namespace

// The freezing robot: with every path inside an out-of-view walker's reachable set, the robot
// hovers; after freezeTimeout it flies against the walker's own box and reaches the goal (inside
// the set too, so it side-steps from there, and flies back after the next freezeTimeout).
BOOST_AUTO_TEST_CASE(a_robot_frozen_by_reachable_sets_flies_on_after_the_freeze_timeout)
{
    constexpr double kFreeze = 10.0;
    double closest = kInfinity;
    Rig rig = goalBehindAnOutOfViewWalker(kFreeze, closest);
    const double flown = firstFlightToGoal(rig);
    BOOST_TEST(flown >= kFreeze - 1e-9);
    BOOST_TEST(flown < kFreeze + 1.0);
    BOOST_TEST(rig.explorer->unfreezes() >= 1);
    BOOST_TEST(rig.explorer->unfreezes() <= int(60.0 / kFreeze));
    BOOST_TEST(closest < 0.1);
}

// Control: with it off, the robot never sets off.
BOOST_AUTO_TEST_CASE(control_with_no_freeze_timeout_the_robot_hovers_for_good)
{
    double closest = kInfinity;
    Rig rig = goalBehindAnOutOfViewWalker(0.0, closest);
    BOOST_TEST(firstFlightToGoal(rig) == kInfinity);
    BOOST_TEST(rig.explorer->unfreezes() == 0);
    BOOST_TEST(closest > 3.5);
}

namespace
{
    /// The polyline from (1, 2, 1) to (9, 2, 1) meets a person standing at (5, 2) when the
    /// robot box comes within the check margin of the person's, at x = conflictX(); returns how
    /// many points given to reselect() lie there, and the robot's x at the end.
    double conflictX(const ExplorerParams &ep)
    {
        return 5.0 - 0.5 * DynamicObstacle().size.x() - ep.people.check.robotHalfExtents.x() -
               ep.people.check.margin;
    }

    long blockedAtTheConflict(bool avoidConflictPoints, double &robotX)
    {
        ExplorerParams ep = quietLoop();
        ep.optimizeTrajectory = false;  // the polyline: a known conflict point
        ep.avoidConflictPoints = avoidConflictPoints;
        Rig rig(std::vector<Vec3>(50, Vec3(9, 2, 1)), ep);
        rig.run(2.0,
                [&rig](double t)
                {
                    DynamicObstacle person;
                    person.id = 1;
                    person.position = Vec3(5.0, 2.0, 0.9);
                    person.stamp = t;
                    rig.explorer->setPeople({person}, t);
                });
        const auto &seen = rig.planner->blockedSeen;
        BOOST_REQUIRE(!seen.empty());
        robotX = rig.ref.position.x();
        return std::count_if(seen.begin(), seen.end(),
                             [&](const Vec3 &b)
                             {
                                 return std::abs(b.x() - conflictX(ep)) < 0.1 &&
                                        std::abs(b.y() - 2.0) < 1e-6 &&
                                        std::abs(b.z() - 1.0) < 1e-6;
                             });
    }
}  // namespace

// Re-selection is told where the refused trajectory met the person, not only where the person
// is (the robot never flies into the person either way).
BOOST_AUTO_TEST_CASE(reselection_avoids_where_the_refused_path_met_a_person)
{
    double robotX = 0.0;
    BOOST_TEST(blockedAtTheConflict(true, robotX) > 0);
    BOOST_TEST(robotX < conflictX(quietLoop()));
}

// Control: with explorer.avoid_conflict_points off, only the person's predicted positions.
BOOST_AUTO_TEST_CASE(control_without_conflict_points_only_the_person_is_blocked)
{
    double robotX = 0.0;
    BOOST_TEST(blockedAtTheConflict(false, robotX) == 0);
    BOOST_TEST(robotX < conflictX(quietLoop()));
}

namespace
{
    /// The map after the first update of a robot at (1, 2, 1) in an unknown map, the wall the
    /// corridor worlds have 0.425 m west of their start (face at x = 0.575) not yet seen.
    std::shared_ptr<OccupancyMap> afterTakeOff(const ExplorerParams &params)
    {
        Rig rig({}, params);
        rig.map->setBox(rig.map->params().bounds, VoxelState::Unknown);
        rig.explorer->update(0.0, rig.ref.position, Vec3::Zero(), 0.0);
        return rig.map;
    }
}  // namespace

// M_init (paper Sec. III): the take-off frees the space the robot stands in, not space beyond
// what it knows; here the voxel that holds the wall's face (x 0.5-0.6) stays unknown.
BOOST_AUTO_TEST_CASE(take_off_frees_the_robot_box_and_not_a_wall_beside_it)
{
    const auto map = afterTakeOff(quietLoop());
    const Vec3 start(1.0, 2.0, 1.0);
    BOOST_TEST(
        map->isBoxFree(start, validity::CollisionBox().halfExtents(), UnknownPolicy::Occupied));
    BOOST_TEST((map->state(Vec3(0.55, 2.0, 1.0)) == VoxelState::Unknown));
    BOOST_TEST((map->state(Vec3(1.0, 2.0, 0.65)) == VoxelState::Unknown));
    BOOST_TEST((map->state(Vec3(1.45, 2.0, 1.0)) == VoxelState::Unknown));
}

// The planner's start box (robot box + planning margin) is free even when takeoff_clearance is
// set smaller: a start it cannot check would leave the robot where it is.
BOOST_AUTO_TEST_CASE(take_off_frees_at_least_the_box_the_planner_checks_the_start_with)
{
    ExplorerParams tight = quietLoop();
    tight.takeoffClearance = Vec3::Zero();
    const auto map = afterTakeOff(tight);
    BOOST_TEST(map->isBoxFree(Vec3(1.0, 2.0, 1.0), validity::CollisionBox().checkedHalfExtents(),
                              UnknownPolicy::Occupied));
}

// Control: the former 0.6 m half side maps the wall's voxel free.
BOOST_AUTO_TEST_CASE(control_a_wider_take_off_box_maps_the_wall_free)
{
    ExplorerParams wide = quietLoop();
    wide.takeoffClearance = Vec3(0.6, 0.6, 0.4);
    BOOST_TEST((afterTakeOff(wide)->state(Vec3(0.55, 2.0, 1.0)) == VoxelState::Free));
}

// A robot that drifted into the planning margin of a wall (its bare box clear, the planner's box
// not) plans from the nearest point just outside the margin, not from where the planner refuses
// to start (Explorer::plannerStart).
BOOST_AUTO_TEST_CASE(a_start_inside_the_planning_margin_plans_from_just_outside_it)
{
    const Vec3 hover(1.0, 2.0, 1.4);
    Rig rig({hover, Vec3(5, 2, 1)}, quietLoop());
    Vec3 position = rig.ref.position;
    double t = 0.0;
    rig.ref = rig.explorer->update(t, position, Vec3::Zero(), 0.0);
    BOOST_TEST_REQUIRE(rig.planner->starts.size() == 1u);
    BOOST_TEST(rig.planner->starts[0].isApprox(position));  // a free start is used as it is
    // A wall voxel whose face lies 0.05 m beyond the bare box's at the hover point: inside the
    // box grown by the 0.05 m planning margin (a face on a voxel boundary reads that voxel).
    rig.map->setBox(Box3(Vec3(1.3, 1.5, 0.9), Vec3(1.4, 2.5, 1.9)), VoxelState::Occupied);
    while (rig.planner->starts.size() < 2u && t < 20.0)
    {
        t += 0.05;
        position = rig.ref.position;
        rig.ref = rig.explorer->update(t, position, rig.ref.velocity, rig.ref.yaw);
    }
    BOOST_TEST_REQUIRE(rig.planner->starts.size() == 2u);
    const Vec3 start = rig.planner->starts[1];
    BOOST_TEST_MESSAGE("robot at " << position.transpose() << ", planner start "
                                   << start.transpose());
    BOOST_TEST((position - hover).norm() < 0.01);  // at the hover point (it flew there)
    ompl::base::ScopedState<PositionYawStateSpace> robotState(rig.si), startState(rig.si);
    PositionYawStateSpace::set(robotState.get(), position, 0.0);
    PositionYawStateSpace::set(startState.get(), start, 0.0);
    BOOST_TEST(!rig.si->isValid(robotState.get()));  // the planner refuses the robot's position
    BOOST_TEST(rig.si->isValid(startState.get()));
    const double margin = validity::CollisionBox().planningMargin;
    BOOST_TEST((start - position).norm() > 0.0);
    BOOST_TEST((start - position).norm() <= margin + 0.5 * rig.map->resolution() + 1e-9);
    BOOST_TEST(start.x() < position.x());  // away from the wall
}

// Completion that is true: a planner that finds nothing (its roadmap never reached the region)
// while the map's known free space leads to informative views does not end the mission; the loop
// flies to the nearest such view, and ends once every one is retired or completion_check_tries
// check flights in a row were unproductive (each arrival here adds nothing to the map, so each
// retires the views within stall_radius of it).
BOOST_AUTO_TEST_CASE(the_loop_flies_to_a_view_the_planner_missed_before_it_completes)
{
    Rig rig({}, quietLoop());
    rig.planner->informativeBeyond = 7.0;
    rig.run(600.0);
    BOOST_TEST(rig.explorer->complete());
    const std::vector<exploration::IterationRecord> flights = checkFlights(rig);
    const std::size_t checks = flights.size();
    for (const exploration::IterationRecord &r : flights)
    {
        BOOST_TEST(r.goal.x() > 7.0);
        BOOST_TEST(std::abs(r.goalGain - 1.0) < 1e-9);  // 1000 voxels of 0.1 m
    }
    BOOST_TEST(checks >= 1u);
    // Every check's goal was retired on arrival; the region x in (7, 9.7) is within 2 m of them.
    BOOST_TEST(rig.planner->retired.size() == checks);
    for (const Vec3 &p : rig.planner->retired)
        BOOST_TEST(p.x() > 7.0);
    // At most completion_check_tries unproductive check flights in a row (every one is here:
    // the views all predict 1 m^3, none the ratio's 4 times more that could still be flown to).
    BOOST_TEST(checks <= std::size_t(quietLoop().completionCheckTries));
    ExplorerParams once = quietLoop();
    once.completionCheckTries = 1;
    Rig one({}, once);
    one.planner->informativeBeyond = 7.0;
    one.run(600.0);
    BOOST_TEST(one.explorer->complete());
    BOOST_TEST(one.planner->retired.size() == 1u);
    // Control: the planner's verdict alone ends the mission where it started.
    ExplorerParams off = quietLoop();
    off.completionCheck = false;
    Rig control({}, off);
    control.planner->informativeBeyond = 7.0;
    control.run(600.0);
    BOOST_TEST(control.explorer->complete());
    BOOST_TEST(control.planner->retired.empty());
    BOOST_TEST((control.ref.position - Vec3(1, 2, 1)).norm() < 1e-6);
}

// The completion check evaluates at most completion_check_views views, whatever the world's size:
// the nearest half of them, and one per block of the lattice over all the rest. A region far
// beyond the nearest views is still found (searched outward to a time budget instead, the check
// covered a few metres around the robot on tree.bt and ended the mission there at 0.959 of what
// could be seen).
BOOST_AUTO_TEST_CASE(the_completion_check_evaluates_a_bounded_number_of_views_over_all_the_space)
{
    // Nothing informative: the one check evaluates every view it may, then the mission ends. The
    // rig's box holds a few hundred lattice views (0.4 m apart), all evaluated by default.
    Rig all({}, quietLoop());
    all.planner->informativeBeyond = 100.0;
    all.run(60.0);
    BOOST_TEST(all.explorer->complete());
    BOOST_TEST(all.planner->gainQueries > 200u);
    ExplorerParams bounded = quietLoop();
    bounded.completionCheckViews = 40;
    Rig few({}, bounded);
    few.planner->informativeBeyond = 100.0;
    few.run(60.0);
    BOOST_TEST(few.explorer->complete());
    BOOST_TEST(few.planner->gainQueries <= 40u);
    BOOST_TEST(few.planner->gainQueries >= 20u);  // the nearest half, then the blocks
    // Informative only beyond x = 7, 6 m from the start at x = 1: the 20 nearest views lie
    // within about 1.5 m of it, one of the blocks (about 1.6 m wide here) beyond x = 7.
    Rig far({}, bounded);
    far.planner->informativeBeyond = 7.0;
    far.run(600.0);
    BOOST_TEST(far.explorer->complete());
    const std::vector<exploration::IterationRecord> flights = checkFlights(far);
    const std::size_t checks = flights.size();
    for (const exploration::IterationRecord &r : flights)
        BOOST_TEST(r.goal.x() > 7.0);
    BOOST_TEST(checks >= 1u);
}

// A retired view hides the views around it from the completion check only where they predict
// what it did: one predicting more than completion_check_gain_ratio times its gain sees something
// else (a stairwell's views over the slab's edge).
BOOST_AUTO_TEST_CASE(a_retired_view_hides_only_views_that_predict_no_more_than_it_did)
{
    const Vec3 spent(5, 2, 1);
    const auto firstCheck = [&](double ratio)
    {
        ExplorerParams ep = quietLoop();
        ep.completionCheckGainRatio = ratio;
        Rig rig({spent}, ep);
        rig.planner->richAbove = spent;
        rig.run(600.0);
        BOOST_REQUIRE(!rig.planner->retired.empty());
        BOOST_TEST((rig.planner->retired.front() - spent).norm() < 0.3);
        const std::vector<exploration::IterationRecord> flights = checkFlights(rig);
        if (!flights.empty())
            return std::make_pair(flights.front().goal, flights.front().goalGain);
        BOOST_FAIL("no completion check flight");
        return std::make_pair(Vec3(Vec3::Zero()), 0.0);
    };
    // The spent goal predicted 1 m^3 (1000 voxels of 0.1 m); within stall_radius 2 m the views
    // above it predict 10 m^3 > 4 x 1: the check flies up there, the nearest view not hidden.
    const auto [up, upGain] = firstCheck(4.0);
    BOOST_TEST((up - spent).norm() <= quietLoop().stallRadius);
    BOOST_TEST(up.z() > spent.z());
    BOOST_TEST(std::abs(upGain - 10.0) < 1e-9);
    // Control: with a ratio above 10 they are hidden too; the check's view lies beyond 2 m.
    const auto [away, awayGain] = firstCheck(20.0);
    BOOST_TEST((away - spent).norm() > quietLoop().stallRadius);
    BOOST_TEST(std::abs(awayGain - 1.0) < 1e-9);
}

// A retired view hides the views around it by what it predicted, but the mission does not end
// beside them: when no other view is left, those predicting more than
// completion_check_gain_ratio times what the retired goal's flight gained are flown to (its
// prediction was made on an older map). Here the one scripted view predicts 1 m^3 and its flight
// gains nothing; every informative view lies within 1.5 m of it.
BOOST_AUTO_TEST_CASE(the_views_a_retired_one_hides_are_flown_to_when_no_other_is_left)
{
    const Vec3 spent(5, 2, 1);
    const auto checkGoals = [&](std::optional<Vec3> farView)
    {
        Rig rig({spent}, quietLoop());
        rig.planner->informativeNear = std::make_pair(spent, 1.5);
        rig.planner->farView = farView;
        rig.run(900.0);
        BOOST_TEST(rig.explorer->complete());
        BOOST_REQUIRE(!rig.planner->retired.empty());
        BOOST_TEST((rig.planner->retired.front() - spent).norm() < 0.3);
        std::vector<Vec3> goals;
        for (const exploration::IterationRecord &r : checkFlights(rig))
            goals.push_back(r.goal);
        return goals;
    };
    // 1 m^3 <= 4 x 1 m^3 predicted: hidden; > 4 x 0 gained: flown to, nearest first, until
    // completion_check_tries (3) flights in a row were unproductive (the bar is then 4 m^3).
    const std::vector<Vec3> near = checkGoals(std::nullopt);
    BOOST_TEST(near.size() == std::size_t(quietLoop().completionCheckTries));
    for (const Vec3 &g : near)
        BOOST_TEST((g - spent).norm() <= 1.5 + 1e-9);
    // Control: a view left elsewhere (8.5, 2, 1) is flown to first, though farther.
    const std::vector<Vec3> far = checkGoals(Vec3(8.5, 2, 1));
    BOOST_REQUIRE(!far.empty());
    BOOST_TEST((far.front() - Vec3(8.5, 2, 1)).norm() <= 0.5 + 1e-9);
}

// The spent tries do not hide a region the check has not flown to: past completion_check_tries
// unproductive flights (here one, to the nearest view, 1 m^3 where the robot starts), the check
// still flies to a view predicting more than completion_check_gain_ratio times the most they
// predicted (the far end's 10 m^3 > 4 x 1), and ends after that one (40 m^3 would be needed).
BOOST_AUTO_TEST_CASE(past_the_spent_tries_the_check_flies_only_to_views_predicting_far_more)
{
    const auto flightsWith = [](double ratio)
    {
        ExplorerParams ep = quietLoop();
        ep.completionCheckTries = 1;
        ep.completionCheckGainRatio = ratio;
        Rig rig({}, ep);
        rig.planner->richBeyond = 8.5;
        rig.run(900.0);
        BOOST_TEST(rig.explorer->complete());
        return checkFlights(rig);
    };
    const auto flights = flightsWith(4.0);
    BOOST_REQUIRE(flights.size() == 2u);
    BOOST_TEST(flights[0].goal.x() < 8.5);
    BOOST_TEST(std::abs(flights[0].goalGain - 1.0) < 1e-9);
    BOOST_TEST(flights[1].goal.x() > 8.5);
    BOOST_TEST(std::abs(flights[1].goalGain - 10.0) < 1e-9);
    // Control: with a ratio above 10 the spent try ends the mission near the start.
    const auto control = flightsWith(20.0);
    BOOST_REQUIRE(control.size() == 1u);
    BOOST_TEST(control[0].goal.x() < 8.5);
}

// A doorway whose voxels were never seen closes the known free room beyond it to the robot's box,
// and no view of the doorway itself reaches the minimum gain (tree.bt: a cave under the ground
// shell, known free from above, its sloping entrance's roof unknown). With no view left, the
// check flies to the gate completion_check_gate_distance before the doorway, facing it; once the
// camera has seen the doorway free, the room's views are flown to.
BOOST_AUTO_TEST_CASE(a_way_closed_by_unknown_voxels_is_looked_at_from_its_gate)
{
    const Box3 wall(Vec3(5.0, 0.0, 0.0), Vec3(5.2, 4.0, 3.0));
    const Box3 door(Vec3(5.0, 1.0, 0.3), Vec3(5.2, 3.0, 2.7));
    const auto closedRoom = [&](const ExplorerParams &ep)
    {
        auto rig = std::make_unique<Rig>(std::vector<Vec3>{}, ep);
        rig->map->setBox(wall, VoxelState::Occupied);
        rig->map->setBox(door, VoxelState::Unknown);
        rig->planner->informativeBeyond = 6.0;  // the room's views; the doorway's gain 10 voxels
        return rig;
    };
    const auto beforeDoor = [](const exploration::IterationRecord &r) { return r.goal.x() < 5.0; };
    // Nothing opens the doorway here: one flight to its gate, then the mission ends there,
    // the robot facing the doorway.
    auto closed = closedRoom(quietLoop());
    closed->run(600.0);
    BOOST_TEST(closed->explorer->complete());
    const auto flights = checkFlights(*closed);
    BOOST_REQUIRE(flights.size() == 1u);
    BOOST_TEST(beforeDoor(flights[0]));
    BOOST_TEST(flights[0].status() == "completion gate");
    // 1 m back along the way from the doorway's first closed lattice cell (x 4.9 or so)
    BOOST_TEST(flights[0].goal.x() > 3.5);
    BOOST_TEST(flights[0].goal.x() < 4.3);
    BOOST_TEST(std::abs(closed->ref.yaw) < 0.5);  // the 86 deg camera sees 0.75 rad aside
    BOOST_TEST((closed->ref.position - flights[0].goal).norm() < 0.05);
    // The camera sees the doorway free when the robot faces it from the gate: the room's views
    // are then flown to.
    auto opened = closedRoom(quietLoop());
    opened->run(600.0,
                [&](double)
                {
                    if (opened->ref.position.x() > 3.5 && std::abs(opened->ref.yaw) < 0.5)
                        opened->map->setBox(door, VoxelState::Free);
                });
    const auto after = checkFlights(*opened);
    BOOST_REQUIRE(after.size() >= 2u);
    BOOST_TEST(beforeDoor(after[0]));
    BOOST_TEST(after[1].goal.x() > 6.0);
    // Control: with the gate distance 0 the mission ends where it started.
    ExplorerParams off = quietLoop();
    off.completionCheckGateDistance = 0.0;
    auto control = closedRoom(off);
    control->run(600.0);
    BOOST_TEST(control->explorer->complete());
    BOOST_TEST(checkFlights(*control).empty());
    BOOST_TEST((control->ref.position - Vec3(1, 2, 1)).norm() < 1e-6);
}

BOOST_AUTO_TEST_CASE(replan_reasons_and_loop_actions_keep_their_csv_names)
{
    // iterations.csv and summary.json's replan_reasons / planner_statuses are read by scripts
    // and earlier sweeps: the names are a contract.
    BOOST_TEST(std::string(toString(ReplanReason::TakeOff)) == "take-off");
    BOOST_TEST(std::string(toString(ReplanReason::NoTrajectory)) == "no trajectory");
    BOOST_TEST(std::string(toString(ReplanReason::GoalReached)) == "goal reached");
    BOOST_TEST(std::string(toString(ReplanReason::PersonConflict)) == "person conflict");
    BOOST_TEST(std::string(toString(ReplanReason::PathBlocked)) == "path blocked");
    BOOST_TEST(std::string(toString(ReplanReason::GoalNotInformative)) ==
               "goal no longer informative");
    BOOST_TEST(std::string(toString(ReplanReason::Overfly)) == "overfly");
    BOOST_TEST(std::string(toString(ReplanReason::Arriving)) == "arriving");
    exploration::IterationRecord r;
    r.plannerStatus = "Exact solution";
    BOOST_TEST(r.status() == "Exact solution");  // a planned iteration reports OMPL's status
    r.action = LoopAction::Recovery;
    BOOST_TEST(r.status() == "recovery");
    r.action = LoopAction::CompletionCheck;
    BOOST_TEST(r.status() == "completion check");
    BOOST_TEST(std::string(toString(LoopAction::Spin)) == "spin");
    BOOST_TEST(std::string(toString(LoopAction::Climb)) == "climb");
    BOOST_TEST(std::string(toString(LoopAction::Descent)) == "descent");
    BOOST_TEST(std::string(toString(LoopAction::FlewOn)) == "flew on");
    BOOST_TEST(std::string(toString(LoopAction::CompletionGate)) == "completion gate");
}
