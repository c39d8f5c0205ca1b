// The exploration loop's parameters: their table (keys, ranges, meanings) and validation.
#include "hire/exploration/Explorer.h"

namespace hire::exploration
{
    namespace
    {
        using E = ExplorerParams;
        using R = ParamRange;

        /// Mapping, planning budget, trajectory and flight.
        void flightRows(ParamTable<E> &t)
        {
            t.real("depth_min_range", &E::depthMinRange, R::closed(0, 10),
                   "ExplorerParams::depthMinRange", "depth pixels closer are ignored (m)")
                .real("depth_max_range", &E::depthMaxRange, R::closed(0.1, 50),
                      "ExplorerParams::depthMaxRange", "camera range used for mapping (m)")
                .real("planner_time_budget", &E::plannerTimeBudget, R::closed(0.001, 60),
                      "ExplorerParams::plannerTimeBudget",
                      "wall-clock safety net of one planning iteration (s)")
                .real("max_velocity", &E::maxVelocity, R::closed(0.01, 20),
                      "ExplorerParams::maxVelocity", "speed limit of the reference (m/s)")
                .real("max_acceleration", &E::maxAcceleration, R::closed(0.01, 50),
                      "ExplorerParams::maxAcceleration", "acceleration limit (m/s^2)")
                .real("max_yaw_rate", &E::maxYawRate, R::closed(0.01, 20),
                      "ExplorerParams::maxYawRate", "yaw rate limit (rad/s)")
                .flag("initial_spin", &E::initialSpin, "ExplorerParams::initialSpin",
                      "turn a full circle at take-off")
                .flag("optimize_trajectory", &E::optimizeTrajectory,
                      "ExplorerParams::optimizeTrajectory",
                      "optimise a B-spline (else fly the polyline)")
                .real("check_period", &E::checkPeriod, R::closed(0.01, 10),
                      "ExplorerParams::checkPeriod",
                      "period of trajectory-vs-map/people checks (s)")
                .real("replan_ahead", &E::replanAhead, R::closed(0, 10),
                      "ExplorerParams::replanAhead",
                      "a goal flight asks the planner again this long before it arrives, flying "
                      "on to a new goal without stopping (s; HIRE's planners; 0: at the arrival)")
                .real("blind_turn", &E::blindTurn, R::closed(0, 3.2), "ExplorerParams::blindTurn",
                      "turn on the spot first when the first heading is farther off (rad)")
                .real("lead_in_max_speed", &E::leadInMaxSpeed, R::closed(0, 20),
                      "ExplorerParams::leadInMaxSpeed",
                      "turning on the spot first only below this speed (m/s)")
                .choice("blind_turn_when", &E::blindTurnWhen,
                        {{"always", E::BlindTurnWhen::Always},
                         {"near_people", E::BlindTurnWhen::NearPeople}},
                        "ExplorerParams::blindTurnWhen",
                        "that turn before every trajectory (always) or once people are seen, "
                        "unless flying over them (near_people)")
                .real("look_offset", &E::lookOffset, R::closed(0, 3.2),
                      "ExplorerParams::lookOffset",
                      "once people are seen, the flight direction stays this close to the camera "
                      "axis (rad; pi or more: off)")
                .real("look_speed", &E::lookSpeed, R::closed(0, 20), "ExplorerParams::lookSpeed",
                      "speed above which that holds (m/s)");
        }

        /// Around people: side-steps, refuge, overflight, re-selection, cool-down, freeze.
        void peopleRows(ParamTable<E> &t)
        {
            t.real("escape_gap", &E::escapeGap, R::closed(0, 5), "ExplorerParams::escapeGap",
                   "a hover closer than this to a person's prediction side-steps (m)")
                .real("escape_distance", &E::escapeDistance, R::closed(0.1, 5),
                      "ExplorerParams::escapeDistance", "length of the side-step (m)")
                .integer("escape_directions", &E::escapeDirections, R::closed(4, 64),
                         "ExplorerParams::escapeDirections",
                         "horizontal directions tried for the side-step")
                .real("escape_climb", &E::escapeClimb, R::closed(0, 2),
                      "ExplorerParams::escapeClimb",
                      "height change also tried for the side-step (m)")
                .real("escape_margin", &E::escapeMargin, R::closed(0, 1),
                      "ExplorerParams::escapeMargin",
                      "clearance of the side-step's path beyond the robot box (m)")
                .real("escape_horizon", &E::escapeHorizon, R::closed(0.1, 60),
                      "ExplorerParams::escapeHorizon",
                      "side-steps are compared by their gap to the people in view predicted this "
                      "long (s)")
                .real("escape_min_gain", &E::escapeMinGain, R::closed(0, 1),
                      "ExplorerParams::escapeMinGain",
                      "a side-step must widen that gap by more than this over staying (m)")
                .real("refuge_clearance", &E::refugeClearance, R::closed(0, 2),
                      "ExplorerParams::refugeClearance",
                      "a hovering robot may escape a person by climbing until its box is this "
                      "far above the tallest person seen (m); 0 = off")
                .real("overfly_clearance", &E::overflyClearance, R::closed(0, 2),
                      "ExplorerParams::overflyClearance",
                      "once people are seen, plan with the robot box this far above the tallest "
                      "person, where the bounds leave room (m); 0 = off")
                .real("overfly_reach", &E::overflyReach, R::closed(0, 10),
                      "ExplorerParams::overflyReach",
                      "farthest horizontal move of the climb to that altitude (m)")
                .flag("overfly_release", &E::overflyRelease, "ExplorerParams::overflyRelease",
                      "when the planner finds nothing more above the people, explore on below "
                      "their heads, away from where people were seen")
                .real("people_zone_radius", &E::peopleZoneRadius, R::closed(0, 20),
                      "ExplorerParams::peopleZoneRadius",
                      "with overfly_release: below the people's heads, keep this far from where "
                      "any person was detected (m); 0 = no zone")
                .integer("recover_after", &E::recoverAfter, R::closed(1, 1000),
                         "ExplorerParams::recoverAfter",
                         "consecutive 'path blocked' replans before moving away from a contact")
                .real("hover_scan_rate", &E::hoverScanRate, R::closed(0, 20),
                      "ExplorerParams::hoverScanRate",
                      "yaw rate of a hovering robot looking for people, none tracked (rad/s)")
                .real("informative_check_period", &E::informativeCheckPeriod, R::closed(0.05, 60),
                      "ExplorerParams::informativeCheckPeriod",
                      "period of goal-still-informative checks (s)")
                .integer("max_reselections", &E::maxReselections, R::closed(0, 100),
                         "ExplorerParams::maxReselections",
                         "path re-selections when people block the trajectory")
                .flag("avoid_conflict_points", &E::avoidConflictPoints,
                      "ExplorerParams::avoidConflictPoints",
                      "re-selection also avoids where the refused trajectories met a person")
                .integer("conflict_repeats", &E::conflictRepeats, R::closed(1, 100),
                         "ExplorerParams::conflictRepeats",
                         "person conflicts in a row on one goal that put it on cool-down")
                .real("conflict_cooldown", &E::conflictCooldown, R::closed(0, 600),
                      "ExplorerParams::conflictCooldown",
                      "time a goal on cool-down is not flown to (s; 0: off)")
                .real("freeze_timeout", &E::freezeTimeout, R::closed(0, 600),
                      "ExplorerParams::freezeTimeout",
                      "after this long without a trajectory to a goal, the next is checked "
                      "against the people's own boxes, not the out-of-view reachable sets (s; 0: "
                      "off)");
        }

        /// Goals and the end of the mission: stalls, completion and its check, take-off.
        void goalRows(ParamTable<E> &t)
        {
            t.real("stall_fraction", &E::stallFraction, R::closed(0, 1),
                   "ExplorerParams::stallFraction",
                   "a goal adding less than this fraction of its predicted gain is unproductive")
                .real("stall_volume", &E::stallVolume, R::closed(0, 1e3),
                      "ExplorerParams::stallVolume",
                      "a goal adding less known volume is unproductive (m^3)")
                .real("stall_radius", &E::stallRadius, R::closed(0, 20),
                      "ExplorerParams::stallRadius",
                      "views this close to an unproductive goal are retired (m)")
                .real("view_note_period", &E::viewNotePeriod, R::closed(0, 60),
                      "ExplorerParams::viewNotePeriod",
                      "while flying, tell the planner what the camera just saw this often (s; 0: "
                      "only at goals)")
                .integer("complete_after", &E::completeAfter, R::closed(1, 100),
                         "ExplorerParams::completeAfter",
                         "consecutive empty iterations (the planner reporting completion) that "
                         "end exploration")
                .flag("completion_check", &E::completionCheck, "ExplorerParams::completionCheck",
                      "before ending, search known free space for a reachable view with the "
                      "planner's minimum gain and fly there")
                .real("completion_check_spacing", &E::completionCheckSpacing, R::closed(0.1, 2),
                      "ExplorerParams::completionCheckSpacing",
                      "lattice spacing of that search (m)")
                .integer("completion_check_views", &E::completionCheckViews, R::closed(2, 1e6),
                         "ExplorerParams::completionCheckViews",
                         "views one completion check evaluates at most: the nearest half, the "
                         "other half spread over the reachable space beyond")
                .real("completion_check_time_budget", &E::completionCheckTimeBudget,
                      R::closed(0.1, 600), "ExplorerParams::completionCheckTimeBudget",
                      "wall-clock safety net of one completion check (s); a check it stops is a "
                      "budget hit")
                .integer("completion_check_tries", &E::completionCheckTries, R::closed(1, 100),
                         "ExplorerParams::completionCheckTries",
                         "unproductive completion-check flights in a row after which it flies "
                         "only to views predicting completion_check_gain_ratio times what they did")
                .real("completion_check_gain_ratio", &E::completionCheckGainRatio,
                      R::closed(1, 1e6), "ExplorerParams::completionCheckGainRatio",
                      "that search still flies to a view near a retired one when it predicts more "
                      "than this many times the retired goal's gain")
                .real("completion_check_gate_distance", &E::completionCheckGateDistance,
                      R::closed(0, 5), "ExplorerParams::completionCheckGateDistance",
                      "when no view is left, fly this far short of the unknown voxels that close "
                      "the way to an informative view and look at them (m; 0: off)")
                .real("idle_replan_period", &E::idleReplanPeriod, R::closed(0.01, 60),
                      "ExplorerParams::idleReplanPeriod",
                      "wait between iterations that found no path (s)")
                .vec3("takeoff_clearance", &E::takeoffClearance, R::closed(0, 100),
                      "ExplorerParams::takeoffClearance",
                      "half extents of the box set free around the start at take-off, M_init (m)");
        }

    }  // namespace

    const ParamTable<ExplorerParams> &ExplorerParams::table()
    {
        static const ParamTable<E> t = []
        {
            ParamTable<E> rows;
            flightRows(rows);
            peopleRows(rows);
            goalRows(rows);
            return rows;
        }();
        return t;
    }

    void ExplorerParams::validate() const
    {
        table().check(*this);
        if (depthMinRange >= depthMaxRange)
            throw InvalidInput(
                "ExplorerParams::depthMinRange must be below ExplorerParams::depthMaxRange");
        people.validate();
        enclosed.validate();
    }
}  // namespace hire::exploration
