#ifndef HIRE_EXPLORATION_EXPLORER_H
#define HIRE_EXPLORATION_EXPLORER_H

#include <ompl/base/Planner.h>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hire/core/BacktrackMeter.h"
#include "hire/core/DynamicObstacle.h"
#include "hire/core/ReferenceState.h"
#include "hire/exploration/EnclosedUnknownFilter.h"
#include "hire/exploration/ExplorerParams.h"
#include "hire/exploration/IterationRecord.h"
#include "hire/exploration/PeopleTracker.h"
#include "hire/exploration/PeopleZone.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/ExplorationPlanner.h"
#include "hire/trajectory/PeopleCheck.h"
#include "hire/trajectory/Trajectory.h"
#include "hire/trajectory/TrajectoryOptimizer.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::planners
{
    class FreeSpaceGrid;
    class GridSearch;
}  // namespace hire::planners

namespace hire::exploration
{
    /**
     * The exploration loop, free of ROS and of the simulator: it is fed what a drone has (pose,
     * depth images or point clouds, detected people, time), keeps the map, decides when to replan
     * (goal reached, path blocked by the map, goal no longer informative), calls the planner for
     * one iteration, turns the path into a time-parameterised reference within the speed limits and
     * declares exploration complete when the planner finds nothing informative several times in a
     * row (ExplorerParams::completeAfter). Goals reached without adding to the map retire the views
     * around them in the planner (ExplorerParams::stallRadius); they do not end the mission.
     */
    class Explorer
    {
    public:
        /// planner must implement planners::ExplorationPlanner and plan in si (whose validity
        /// checker reads map).
        Explorer(std::shared_ptr<OccupancyMap> map, ompl::base::SpaceInformationPtr si,
                 ompl::base::PlannerPtr planner, ExplorerParams params = ExplorerParams());

        /// Integrates a depth image taken at time t from the body pose (forward camera at the body
        /// origin). Pixels that land on a tracked person are left out (treated as closer than the
        /// minimum range), so people never become map obstacles nor prune the roadmap (IV-C/D).
        void integrateDepth(const DepthImage &image, const CameraIntrinsics &intrinsics,
                            const Eigen::Isometry3d &T_world_body, double t);
        /// Integrates a point cloud measured from origin.
        void integrateCloud(const std::vector<Vec3> &points, const Vec3 &origin);
        /// People currently detected (replaces the previous list).
        /// From the first detection on, the loop knows the world is dynamic
        /// (ExplorerParams::lookOffset).
        void setPeople(const DynamicObstacles &people, double now);
        /// The dynamic module's people tracks.
        const PeopleTracker &people() const { return tracker_; }

        /// Advances the loop to time t at the measured pose and velocity; returns the reference.
        ReferenceState update(double t, const Vec3 &position, const Vec3 &velocity, double yaw);

        bool complete() const { return complete_; }
        /// Side-steps made because a person walked towards the hovering robot.
        int escapes() const { return escapes_; }
        /// Side-steps that climbed above the people (ExplorerParams::refugeClearance).
        int refuges() const { return refuges_; }
        /// Climbs to the overflight altitude (ExplorerParams::overflyClearance).
        int overflyClimbs() const { return overflyClimbs_; }
        /// The lowest z the planner plans at above the people, once there is one (kept after
        /// the release).
        std::optional<double> overflyAltitude() const
        {
            return overflight_ == Overflight::None ? std::nullopt
                                                   : std::optional<double>(overflyAltitude_);
        }
        Overflight overflight() const { return overflight_; }
        /// Where people were detected (ExplorerParams::peopleZoneRadius); nullptr without an
        /// OctoMap validity checker.
        const PeopleZone *peopleZone() const { return peopleZone_.get(); }
        /// Goals put on cool-down because people kept cutting off their trajectories
        /// (ExplorerParams::conflictCooldown).
        int goalCooldowns() const { return goalCooldowns_; }
        /// Trajectories started against the people's own boxes only (freezeTimeout).
        int unfreezes() const { return unfreezes_; }
        const std::vector<IterationRecord> &iterations() const { return records_; }
        /// Wall time (ms) of each integrateDepth call: people tracking, masking and the map's
        /// insertion. The distance field's deferred update is not in it: it runs where the field
        /// is next read (the planner's or the optimiser's time).
        const std::vector<double> &mappingTimes() const { return mappingMs_; }
        const OccupancyMap &map() const { return *map_; }
        const ompl::base::PlannerPtr &planner() const { return planner_; }
        /// Waypoints of the path being flown.
        const std::vector<Vec3> &currentPath() const { return path_; }

    private:
        /// integrateDepth's work, untimed.
        void insertDepth(const DepthImage &image, const CameraIntrinsics &intrinsics,
                         const Eigen::Isometry3d &T_world_body, double t);
        ReferenceState hover(double t) const;
        /// The trajectory's reference, or the hover point; a hover threatened by a person
        /// becomes a side-step first (also after completion).
        ReferenceState guardedReference(double t, const Vec3 &position, const Vec3 &velocity,
                                        double yaw);
        /// M_init and the take-off turn (ExplorerParams::initialSpin), at the first update.
        void takeOff(double t, const Vec3 &position, double yaw);
        /// Why the loop replans now, if it does (an escape under way may side-step again here).
        std::optional<ReplanReason> replanReason(double t, const Vec3 &position,
                                                 const Vec3 &velocity, double yaw);
        /// An iteration's common start: its record, the last goal's outcome, the planner's call.
        ompl::base::PlannerStatus startIteration(double t, const Vec3 &position, double yaw,
                                                 ReplanReason reason, IterationRecord &rec);
        /// One iteration: the last goal's outcome, the planner's call, completion, the trajectory
        /// to the goal found, or a recovery when the planner refuses the start.
        void replan(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                    ReplanReason reason);
        /// The iteration of ExplorerParams::replanAhead: the planner asked before the arrival;
        /// its path replaces the flight when it leads to another goal, else the flight goes on.
        void replanAhead(double t, const Vec3 &position, const Vec3 &velocity, double yaw);
        /// The last waypoint of the planner's exact solution, if it found one.
        std::optional<Vec3> solutionGoal(ompl::base::PlannerStatus status) const;
        /// What the last goal came to (the previous record's gain and flight, views retired,
        /// conflicts counted), before the planner is asked again.
        void noteOutcome(double t, const Vec3 &position, double yaw, ReplanReason reason);
        /// Hands the map's changes and the flown path to the planner and runs it from position
        /// (timings and status into rec).
        ompl::base::PlannerStatus plan(const Vec3 &position, double yaw, IterationRecord &rec);
        /// Where a goal flight begins.
        enum class FlightStart
        {
            Here,      ///< where the robot is, flying or not: it must go somewhere
            OnTheWay,  ///< on the way to the current goal (replanAhead), which it may keep
        };
        /// Flies the planner's path (solved) or, when people refuse it, a re-selected one (IV-D);
        /// no trajectory when none is feasible. OnTheWay, a trajectory whose lead-in leaves the
        /// planner's space (leadInLeavesPlannerSpace) is dropped too, without a re-selection.
        void flyToGoal(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                       bool solved, FlightStart start, IterationRecord &rec);
        bool pathBlocked(double t) const;
        /// Keeps the trajectory just started when pathBlocked() finds it clear; else drops it
        /// (trajectory_ reset) and returns false.
        bool keepIfClear(double t);
        /// True when the new trajectory, while the robot could still be braking from its start
        /// speed (speed / max acceleration, and the map resolution's flight), puts the planner's
        /// box (robot box + margin) on a voxel not known free. A flight on at speed curves
        /// through where momentum takes it, past the goal it was braking to; the planner's own
        /// states keep that margin because a wall's face may lie inside a voxel mapped free.
        bool leadInLeavesPlannerSpace(double t, const Vec3 &velocity) const;
        enum class TrajectoryKind
        {
            Spline,    ///< the optimised B-spline
            Polyline,  ///< the time-parameterised waypoint path (optimisation off or failed)
            Failed     ///< nothing safe from the people (no trajectory set)
        };
        /// B-spline through the waypoints optimised against the map and the people (IV-D); the
        /// time-parameterised polyline when optimisation is off or fails and the polyline is clear
        /// of the people; Failed (and no trajectory) otherwise.
        TrajectoryKind startTrajectory(double t, const std::vector<Vec3> &points,
                                       const std::vector<double> &yaws, double startYaw,
                                       const Vec3 &startVelocity, IterationRecord &rec);
        /// A trajectory of the given kind flies to the goal pts.back(), predicted to gain
        /// gainVolume (m^3): the goal's state (path_, goalGain_, what its arrival is judged on)
        /// and its record.
        void beginGoalFlight(double t, const std::vector<Vec3> &pts, double gainVolume,
                             TrajectoryKind kind, IterationRecord &rec);
        /// Puts the braking from velocity before the polyline points (points.front() being the
        /// robot): its stopping point, and the robot's position again when the straight way on
        /// from there is not clear. Returns the speed the polyline starts at (0 when the braking
        /// distance is under half a voxel and nothing changed).
        double brakeFirst(std::vector<Vec3> &points, std::vector<double> &yaws,
                          const Vec3 &velocity) const;
        /// True when the new trajectory meets a person (checkedPeople()): drops it and notes
        /// where in conflictPoints_.
        bool personConflict(double t);
        /// Smallest predicted box gap (m) to the tracked people over the prediction horizon of a
        /// robot at position(s) at time t + s (or standing at position).
        double predictedGap(const trajectory::PositionAt &position, double t) const;
        double predictedGap(const Vec3 &position, double t) const;
        /// The same against the given people predicted over horizon (s).
        double predictedGap(const trajectory::PositionAt &position, double t,
                            const DynamicObstacles &people, double horizon) const;
        /// What side-steps are compared by: the smaller of the predicted gap to everyone and the
        /// gap to the people in view predicted over escapeHorizon.
        double sideStepGap(const trajectory::PositionAt &position, double t) const;
        /// The hover point is within escapeGap of a tracked person's prediction.
        bool hoverThreatened(double t) const;
        /// Hover yaw and yaw rate at time t (ExplorerParams::hoverScanRate).
        std::pair<double, double> watchYaw(double t) const;
        /// Side-steps from the robot (at position, moving with velocity) to the reachable nearby
        /// point with the largest predicted gap (sets the trajectory; false when no point beats
        /// staying, or beats flying on with the side-step under way).
        bool escape(double t, const Vec3 &position, const Vec3 &velocity, double yaw);
        /// Flies step (a side-step or the climb: no goal, checked against everyone's prediction);
        /// escaping marks it as made away from a person (escaping_).
        void flySideStep(std::unique_ptr<trajectory::Trajectory> step, bool escaping);
        /// Moves from the robot to the nearby reachable point farthest from mapped obstacles,
        /// clear of the people (sets the trajectory; false when there is none): the way out of a
        /// wall contact that blocks every path at its start.
        bool recover(double t, const Vec3 &position, const Vec3 &velocity, double yaw);
        /// The climb from the robot's stopping point straight up to refugeClearance above the
        /// tallest person detected (nullptr when it is off, the robot is already that high, or
        /// the climb is not through known free space inside the bounds): escape's candidate
        /// beside the side-steps.
        std::unique_ptr<trajectory::Trajectory> climbOverPeople(double t, const Vec3 &position,
                                                                const Vec3 &velocity,
                                                                double yaw) const;
        /// ExplorerParams::overflyClearance: the altitude above the tallest person detected, where
        /// the bounds leave room for it (called on every detection; the altitude only rises).
        void noteOverflyAltitude();
        /// Below the overflight altitude, starts the climb to it when one is free (true); at it,
        /// raises the planner's bounds to it and clears the planner (once per altitude).
        bool overfly(double t, const Vec3 &position, const Vec3 &velocity, double yaw);
        /// ExplorerParams::overflyRelease: when the planner finds nothing more (above the people,
        /// or below them, not yet up), gives it back the lower bound it had before and the
        /// people zone as its checker's exclusion (true); the planner is cleared unless the
        /// robot was over the altitude. False when there is no overflight to release.
        bool releaseOverflight(double t);
        /// An altitude noted and not released (Overflight::Below or Over).
        bool overflightPending() const
        {
            return overflight_ == Overflight::Below || overflight_ == Overflight::Over;
        }
        /// Adds the loop's record of a climb or a descent at time t.
        void recordOverflight(double t, LoopAction action);
        /// Sets the planner's lower z bound; a raised one clears the planner (its roadmap or
        /// tree holds states below it), a lowered one keeps them (they are inside).
        void setLowerBound(double z);
        /// Below the altitude, not busy and a checkPeriod after the last try: starts the climb to
        /// it (true when one was free).
        bool climbWhenDue(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                          bool busy);
        /// Starts the shortest straight move from the stopping point to a point half a voxel above
        /// the overflight altitude, at most overflyReach away horizontally, whose end keeps the
        /// robot box escapeMargin from mapped and unknown space, through known free space and
        /// clear of the people (false when there is none): the climb, and the way back to a
        /// start the planner can use when its box touches something up there.
        bool moveToAltitude(double t, const Vec3 &position, const Vec3 &velocity, double yaw);
        /// Tells the planner what the camera saw from position at yaw (notifyViewTaken), unless
        /// people are tracked.
        void noteViewTaken(const Vec3 &position, double yaw);
        /// Retires the planner's views within stallRadius of p and remembers p with the current
        /// goal's predicted gain and the volume (m^3) its flight gained (retiredViews_).
        void retireViews(const Vec3 &p, double gained);
        /// True if view, predicted to gain predictedGain (m^3), lies within stallRadius of a
        /// retired view and does not predict more than completionCheckGainRatio times what that
        /// one predicted (Hiding::ByPrediction) or gained (Hiding::ByOutcome).
        enum class Hiding
        {
            ByPrediction,
            ByOutcome
        };
        bool hiddenByRetiredView(const Vec3 &view, double predictedGain, Hiding rule) const;
        /// Counts a completion-check flight that was (un)productive (completionCheckTries).
        void noteCheckOutcome(bool unproductive);
        /// The tries start afresh: a productive check flight, or a path the planner found.
        void resetCheckTries();
        /// ExplorerParams::completionCheck: flies to the nearest informative view that known free
        /// space leads to (sets the trajectory and path_, fills rec); false when there is none.
        bool flyToRemainingView(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                                IterationRecord &rec);
        /// ExplorerParams::completionCheckGateDistance: with no view left on grid (searched from
        /// source as `known`), flies to the gate before the unknown voxels that close the way to
        /// one; false when there is none.
        bool flyToGate(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                       const planners::FreeSpaceGrid &grid, const planners::GridSearch &known,
                       std::uint32_t source, IterationRecord &rec);
        /// Who chose the goal being flown to.
        enum class GoalSource
        {
            Planner,
            CompletionCheck,
            CompletionGate  ///< a check flight to look at unknown voxels in the way
        };
        /// Starts a check flight along the lattice path cells (shortcut), from position; the
        /// goal's source and the record's action follow `source`.
        bool flyAlong(const planners::FreeSpaceGrid &grid, const std::vector<std::uint32_t> &cells,
                      const Vec3 &position, double yaw, const Vec3 &velocity, double gainVolume,
                      double arrivalYaw, GoalSource source, double t, IterationRecord &rec);
        /// Starts the check's flight along pts (the robot's position first, the view last),
        /// predicted to gain gainVolume (m^3), arriving at arrivalYaw (NaN: the view's best);
        /// false if no trajectory follows them.
        bool startCheckFlight(double t, const std::vector<Vec3> &pts, double yaw,
                              const Vec3 &velocity, double gainVolume, double arrivalYaw,
                              IterationRecord &rec);
        /// Where a robot at position moving with velocity comes to rest braking straight at
        /// maxAcceleration (the start of a move that cannot go on from the velocity it has).
        Vec3 stoppingPoint(const Vec3 &position, const Vec3 &velocity) const;
        /// Brakes straight from velocity to the stopping point, then flies straight to target at
        /// the limits, keeping yaw (the side-steps' and the climb's trajectory; unchecked).
        std::unique_ptr<trajectory::Trajectory> brakeAndMove(double t, const Vec3 &position,
                                                             const Vec3 &velocity, double yaw,
                                                             const Vec3 &target) const;
        using SideStepScore =
            std::function<double(const trajectory::Trajectory &, const Vec3 &target)>;
        /// The largest clearance up to margin (m), in steps of a quarter voxel, that the robot box
        /// at start keeps from mapped and unknown space (0 when even the bare box touches).
        double startClearance(const Vec3 &start, double margin) const;
        /// The bare robot box moved straight from a to b meets no voxel mapped occupied beyond
        /// those it overlaps at a: the way out of a contact, before the path is checked whole.
        bool leavesContact(const Vec3 &a, const Vec3 &b) const;
        /// The side-steps' moves from the stopping point: escapeDistance in each of
        /// escapeDirections directions, level or escapeClimb up or down.
        std::vector<Vec3> sideStepMoves() const;
        /// The best-scoring side-step: braking from velocity to the stopping point (unavoidable,
        /// so not a choice and not checked), then a straight move by one of moves (from the
        /// stopping point; e.g. sideStepMoves()) whose end keeps the
        /// robot box escapeMargin and whose path, from clearFrom (m) on, margin (m) clear of
        /// mapped and unknown space (or the startClearance of the stopping point, where that is
        /// less), and before clearFrom leavesContact, inside the planning bounds. A side-step built
        /// from rest where the robot flew at speed overshot by the braking distance, unchecked,
        /// into a box's corner (tour and hire-uniform in corridor_dynamic_9).
        std::unique_ptr<trajectory::Trajectory> bestSideStep(double t, const Vec3 &position,
                                                             const Vec3 &velocity, double yaw,
                                                             const std::vector<Vec3> &moves,
                                                             double clearFrom, double margin,
                                                             const SideStepScore &score,
                                                             double &bestScore) const;
        /// Seconds to turn on the spot before moving (ExplorerParams::blindTurn), 0 if none.
        double leadIn(const std::vector<Vec3> &points, double startYaw,
                      const Vec3 &startVelocity) const;
        /// Counts a person conflict on the trajectory to goal; the conflictRepeats-th in a row on
        /// the same goal starts its cool-down.
        void noteConflict(double t, const Vec3 &goal);
        /// Goals within PeopleTrackerParams::blockedRadius are the same goal (the radius
        /// re-selection keeps from a blocked point).
        bool sameGoal(const Vec3 &a, const Vec3 &b) const;
        /// The goals on cool-down at time t (expired ones are dropped).
        std::vector<Vec3> cooledGoals(double t);
        /// The people the trajectory is optimised and checked against: everyone's prediction
        /// (reachable sets for those out of view), or, for a trajectory started after
        /// freezeTimeout, each person's own box (PeopleTracker::tracks) until one arrives.
        const DynamicObstacles &checkedPeople() const
        {
            return unfrozen_ ? tracker_.tracks() : tracker_.people();
        }
        /// The state space's position bounds: where the planner may plan from (e.g. above the
        /// floor clearance), so where trajectories and side-steps must stay.
        Box3 planningBounds() const;
        /// Where the planner plans from: the robot's position, or, when the planner's state
        /// check refuses it (the robot drifted into the planning margin of a wall, or below
        /// the raised floor over the people by its tracking error), the nearest point within
        /// the planning margin plus half a voxel that passes it (the trajectory starts at the
        /// robot and reaches it first). Without it a robot 0.3 m from a wall voxel mapped after
        /// it arrived, out of reach of every side-step, hovered there for the rest of the
        /// mission.
        Vec3 plannerStart(const Vec3 &position) const;
        /// The planner's solution path as waypoints from the robot position, with yaws.
        void solutionWaypoints(const Vec3 &position, double yaw, std::vector<Vec3> &pts,
                               std::vector<double> &yaws) const;

        std::shared_ptr<OccupancyMap> map_;
        ompl::base::SpaceInformationPtr si_;
        ompl::base::PlannerPtr planner_;
        planners::ExplorationPlanner *exploration_;
        ExplorerParams params_;
        ompl::base::ProblemDefinitionPtr pdef_;

        std::unique_ptr<trajectory::Trajectory> trajectory_;
        trajectory::TrajectoryOptimizer optimizer_;
        PeopleTracker tracker_;
        EnclosedUnknownFilter enclosed_;
        double lastEnclosed_{-1e9};
        double lastViewNote_{-1e9};       ///< ExplorerParams::viewNotePeriod
        std::optional<Vec3> robotHalf_;   ///< the validity checker's robot box (if octomap-based)
        Vec3 plannerHalf_{Vec3::Zero()};  ///< the box it checks states with (box + margin)
        std::vector<Vec3> path_;
        Vec3 hoverPosition_{Vec3::Zero()};
        double hoverYaw_{0};
        double hoverSince_{0};  ///< time the hover began (the scan's phase)
        std::vector<Vec3> flown_;
        double lastCheck_{-1e9}, lastInformativeCheck_{-1e9}, lastPlan_{-1e9},
            lastEscapeCheck_{-1e9};
        int escapes_{0};
        int refuges_{0};
        Overflight overflight_{Overflight::None};
        double overflyAltitude_{0};       ///< see overflyAltitude()
        double boundBelowOverflight_{0};  ///< the planner's lower bound before it was raised
        std::shared_ptr<PeopleZone> peopleZone_;
        /// The OctoMap validity checker (if any): the people zone becomes its exclusion.
        std::shared_ptr<validity::OctomapValidityChecker> checker_;
        double lastClimbTry_{-1e9};
        int overflyClimbs_{0};
        int blockedInARow_{0};             ///< consecutive "path blocked" replans
        Vec3 conflictGoal_{Vec3::Zero()};  ///< goal of the last person conflict
        int conflictsAtGoal_{0};           ///< person conflicts in a row on conflictGoal_
        /// Where this replan's refused trajectories met a person: re-selection avoids them.
        std::vector<Vec3> conflictPoints_;
        std::vector<std::pair<Vec3, double>> cooled_;  ///< goals on cool-down, with its end
        int goalCooldowns_{0};
        /// Last time the robot flew to a goal checked against everyone's prediction, or arrived
        /// at one (or took off).
        double lastGoalFlight_{0.0};
        bool unfrozen_{false};  ///< trajectories are checked against the people's own boxes
        int unfreezes_{0};
        std::optional<Vec3> uninformativeGoal_;  ///< the last goal cancelled as not informative
        /// The trajectory is an escape side-step: a person conflict makes it escape again (if
        /// that beats flying on), not replan (a replan stops it, and the next escape restarts from
        /// rest: the robot would stand in the person's way).
        bool escaping_{false};
        bool started_{false};
        /// The highest top of a person box detected (m); -infinity until a person is detected.
        double peopleTop_{-kInfinity};
        /// A person has been detected (the world is dynamic).
        bool peopleSeen() const { return peopleTop_ > -kInfinity; }
        /// People have been seen and the robot is not over them: someone may walk into it.
        bool peopleMayMeet() const { return peopleSeen() && overflight_ != Overflight::Over; }
        bool complete_{false};
        int emptyIterations_{0};
        /// Where the loop retired views (retireViewsNear), what the goal there was predicted to
        /// gain and what its flight gained (m^3).
        struct RetiredView
        {
            Vec3 position;
            double predictedGain;
            double gained;
        };
        std::vector<RetiredView> retiredViews_;
        std::vector<Vec3> gatesFlown_;      ///< completion-check gates, each flown to once
        std::size_t knownAtIteration_{0};   ///< known voxels at the last planner call
        std::size_t knownAtGoalFlight_{0};  ///< ... when the flight to the goal began
        bool askedAhead_{false};            ///< replanAhead asked during this flight
        double goalGain_{0.0};              ///< predicted gain (m^3) of the goal being flown to
        GoalSource goalSource_{GoalSource::Planner};
        int unproductiveChecks_{0};   ///< completion-check flights in a row that gained little
        double spentCheckGain_{0.0};  ///< the most one of them predicted (m^3)
        std::vector<IterationRecord> records_;
        std::vector<double> mappingMs_;     ///< mappingTimes()
        BacktrackMeter backtrack_;          ///< IterationRecord::backtrackLength
        double backtrackAtIteration_{0.0};  ///< backtrack_.total() at the last iteration
    };
}  // namespace hire::exploration

#endif
