#ifndef HIRE_EXPLORATION_ITERATION_RECORD_H
#define HIRE_EXPLORATION_ITERATION_RECORD_H

#include <limits>
#include <string>

#include "hire/core/Types.h"
#include "hire/planners/ExplorationPlanner.h"

namespace hire::exploration
{
    /// Why the loop ran an iteration (iterations.csv's reason, summary.json's replan_reasons).
    enum class ReplanReason
    {
        TakeOff,             ///< the turn on the spot at the first update
        NoTrajectory,        ///< hovering, idleReplanPeriod after the last iteration
        GoalReached,         ///< the trajectory (to a goal or a side-step's end) is over
        PersonConflict,      ///< a person's prediction meets the trajectory
        PathBlocked,         ///< the map now has an obstacle on the rest of the trajectory
        GoalNotInformative,  ///< the goal's view gain fell below the planner's minimum
        Overfly,             ///< the climb to the altitude above the people
        Arriving             ///< ExplorerParams::replanAhead before a goal flight's arrival
    };
    /// The reason as the CSV and the summary write it ("goal reached", ...).
    const char *toString(ReplanReason reason);

    /// Where the loop is in the overflight (ExplorerParams::overflyClearance).
    enum class Overflight
    {
        None,     ///< no altitude: no person seen, the bounds leave no room, or it is off
        Below,    ///< an altitude, the robot below it (climbing when a climb is free)
        Over,     ///< at it: the planner's lower bound is raised to it
        Released  ///< the planner found nothing more: the bound is back, for good
    };

    /// What the loop did in an iteration besides asking the planner.
    enum class LoopAction
    {
        Planned,          ///< the planner was asked (its status is the record's status)
        Spin,             ///< the take-off turn, no planner call
        Recovery,         ///< a move off the obstacles that block every path (Explorer::recover)
        CompletionCheck,  ///< a flight to a view the planner missed (completionCheck)
        Climb,            ///< the climb to the overflight altitude
        Descent,          ///< the planner's bounds lowered again (Overflight::Released)
        FlewOn,           ///< asked while Arriving: the same goal or none, the flight goes on
        CompletionGate    ///< a check flight to look at unknown voxels closing a way
    };
    /// The action as the CSV and the summary write it ("spin", ...).
    const char *toString(LoopAction action);

    /// What happened in one planning iteration.
    struct IterationRecord
    {
        double time{0};                ///< simulated mission time
        double plannerMs{0};           ///< planner wall time
        double trajectoryMs{0};        ///< trajectory generation wall time
        int reselections{0};           ///< path re-selections because people blocked the trajectory
        bool spline{false};            ///< the optimised B-spline is flown (else the polyline)
        bool plannerBudgetHit{false};  ///< the planner was stopped by the wall-clock safety net
        int optimizerBudgetHits{0};    ///< optimisations stopped by their wall-clock safety net
        planners::ComponentTimes components;
        /// The goal flown to (the path's last waypoint) and its predicted gain (m^3) when the
        /// trajectory started; NaN when the iteration started no trajectory.
        Vec3 goal{Vec3::Constant(std::numeric_limits<double>::quiet_NaN())};
        double goalGain{std::numeric_limits<double>::quiet_NaN()};
        /// What came of it, set at the next replan: the known volume the map gained (m^3) and
        /// the distance flown (m) from this iteration to the next; NaN for the last one.
        double gainedVolume{std::numeric_limits<double>::quiet_NaN()};
        double flownLength{std::numeric_limits<double>::quiet_NaN()};
        /// Of flownLength, the part flown back over earlier flight (BacktrackMeter with its
        /// defaults: 1 m cells left 30 s ago or more; m, NaN for the last one).
        double backtrackLength{std::numeric_limits<double>::quiet_NaN()};
        ReplanReason reason{ReplanReason::NoTrajectory};  ///< why the loop replanned
        LoopAction action{LoopAction::Planned};
        std::string plannerStatus;  ///< OMPL's status of the planner call, if any
        /// The planner's status for a planned iteration, else the action ("recovery", ...).
        std::string status() const;
    };
}  // namespace hire::exploration

#endif
