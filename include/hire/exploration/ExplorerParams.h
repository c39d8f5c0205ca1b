#ifndef HIRE_EXPLORATION_EXPLORER_PARAMS_H
#define HIRE_EXPLORATION_EXPLORER_PARAMS_H

#include "hire/core/ParamTable.h"
#include "hire/core/Types.h"
#include "hire/exploration/EnclosedUnknownFilter.h"
#include "hire/exploration/PeopleTracker.h"
#include "hire/trajectory/TrajectoryOptimizer.h"

namespace hire::exploration
{
    /// Tunables of the exploration loop (paper Sec. IV, main loop; docs/design.md).
    struct ExplorerParams
    {
        double depthMinRange{0.1};  ///< depth pixels closer are ignored (m), [0, 10]
        double depthMaxRange{5.0};  ///< camera range (m), paper Table I, [0.1, 50]
        /// Wall-clock safety net of one planning iteration (s), [0.001, 60]. The planner's own
        /// counts (failure limits, N_max) end an iteration; this budget only guards against a
        /// runaway, and a mission that hits it is no longer reproducible (counted in
        /// IterationRecord::plannerBudgetHit and the summary's budget_hits).
        double plannerTimeBudget{10.0};
        double maxVelocity{1.0};        ///< paper Table I (m/s), [0.01, 20]
        double maxAcceleration{1.0};    ///< (m/s^2), [0.01, 50]
        double maxYawRate{0.8};         ///< paper Table I (rad/s), [0.01, 20]
        bool initialSpin{true};         ///< turn a full circle at take-off to build M_init
        bool optimizeTrajectory{true};  ///< B-spline optimisation (else the polyline is flown)
        /// B-spline optimiser. Its velocity / acceleration limits are overwritten by the above; its
        /// hard static margin defaults to kStaticHardMargin.
        trajectory::OptimizerParams optimizer{defaultOptimizer()};

        /// Minimum distance (m) of the trajectory from mapped obstacles: the 0.25 m half width of
        /// the robot box (paper Table I) plus 0.15 m for voxelisation and tracking error.
        static constexpr double kStaticHardMargin = 0.4;
        static constexpr double kOptimizerBudgetMs = 1000.0;
        static trajectory::OptimizerParams defaultOptimizer()
        {
            trajectory::OptimizerParams p;
            p.staticHardMargin = kStaticHardMargin;
            // The iteration cap ends the optimisation; the wall-clock budget is only a safety net,
            // generous so that a loaded machine does not change the mission (same seed, same run).
            p.timeBudgetMs = kOptimizerBudgetMs;
            return p;
        }

        /// Look before flying (IV-D, camera-only people detection): when the first segment's
        /// heading is more than blindTurn (rad), [0, 3.2], off the current yaw and the robot is
        /// slower than leadInMaxSpeed (m/s), [0, 20], it turns on the spot before it moves, in
        /// the situations blindTurnWhen names.
        double blindTurn{0.6};
        double leadInMaxSpeed{0.3};
        enum class BlindTurnWhen
        {
            Always,     ///< before every such trajectory
            NearPeople  ///< once people have been detected, unless flying over them
        };
        /// Where nobody has been seen the map's known-free space is all the robot flies through:
        /// turning first only costs time (docs/benchmarks.md).
        BlindTurnWhen blindTurnWhen{BlindTurnWhen::NearPeople};
        /// Look where it flies (IV-D, camera-only people detection): once people have been
        /// detected, a trajectory's yaw keeps the direction of flight within lookOffset (rad),
        /// [0, 3.2], of the camera axis while the robot moves faster than lookSpeed (m/s),
        /// [0, 20] (trajectory::Trajectory::keepMotionInView; pi or more keeps the planned yaw).
        /// Not over the people (overflyClearance): nobody can walk into the robot there.
        /// The default leaves 0.2 rad of the camera's 0.75 rad half field of view (paper Table I).
        double lookOffset{0.55};
        double lookSpeed{0.2};
        /// Hover is unsafe when a tracked person's prediction comes closer than escapeGap (m),
        /// [0, 5]; the robot then side-steps escapeDistance (m), [0.1, 5], in the best of
        /// escapeDirections, [4, 64], horizontal directions, level or escapeClimb (m), [0, 2],
        /// up or down, through known free space.
        double escapeGap{0.3};
        double escapeDistance{1.0};
        int escapeDirections{16};
        double escapeClimb{0.3};
        /// The side-step's path keeps the robot box escapeMargin (m), [0, 1], clear of mapped and
        /// unknown space (the UAV's tracking error while it changes direction).
        double escapeMargin{0.15};
        /// Side-steps are compared by their smallest gap to the people in view predicted over
        /// escapeHorizon (s), [0.1, 60], the robot holding at the step's end (and to everyone
        /// over the hard check's horizon): longer than the check's 2 s, so a step along a
        /// walker's line (which keeps the gap for 2 s while the walker catches up) loses to one
        /// across it.
        double escapeHorizon{8.0};
        /// A side-step is flown only when it widens that gap by more than escapeMinGain (m),
        /// [0, 1], over staying (or flying on with the side-step under way): steps that each won
        /// a millimetre inside a walker's predicted set carried the robot across its head.
        double escapeMinGain{0.01};
        /// Hover above the people (IV-D "hover safely when nothing is feasible"): a hovering robot
        /// a person comes at may also escape straight up, through known free space, until its
        /// box is refugeClearance (m), [0, 2], above the tallest person detected, when that
        /// keeps a larger gap than every side-step; 0 = off (the default). Set it above escapeGap
        /// (0.35 was measured), so that a person passing underneath does not make the robot
        /// side-step again. Off because it measured neutral in the people worlds.
        double refugeClearance{0.0};
        /// Fly over the people (ours, beyond the paper's IV-D): once a person is detected, and
        /// where the bounds leave room for the planner's robot box above the tallest person
        /// detected plus overflyClearance (m), [0, 2] (0: off), at least a voxel below the top
        /// of the bounds, the robot climbs there and the planner plans above that altitude
        /// only: the state space's lower z bound is raised to it and the planner is cleared.
        /// The climb is a straight move from the stopping point, through known free space and
        /// clear of the people's predictions, to a point at most overflyReach (m), [0, 10], away
        /// horizontally (the shortest such move; the space straight above the robot is often
        /// unseen, the camera looking level), tried every checkPeriod until one is free; it
        /// interrupts a flight to a goal below the altitude, not the take-off turn or a
        /// side-step, and is flown as a side-step (a person conflict on the way side-steps if
        /// that beats climbing on). A person cannot walk into a robot above its head: the
        /// side-steps, the re-selection and the trajectory's people check remain for the climb,
        /// for people taller than the room allows, and with it off. The default keeps the bare
        /// box 0.15 m above the people (0.1 + the 0.05 m planning margin), beyond the people
        /// check's 0.1 m margin. The altitude is the planner's floor for the rest of the
        /// mission, unless overflyRelease.
        double overflyClearance{0.1};
        double overflyReach{3.0};
        /// When the planner finds nothing more above the people (its completion verdict, after
        /// the completion check), give it back the lower bound it had and explore on below their
        /// heads, for good (Overflight::Released), where nobody was seen walking
        /// (peopleZoneRadius): the feet of the rooms' walls, under the furniture and behind doors
        /// lower than the altitude, which a level camera up there does not see. Hovering below
        /// the altitude then climbs back to it: a walker the camera has not seen reaches a robot
        /// that waits in its height band.
        bool overflyRelease{true};
        /// Released, below the altitude the planners keep out of the columns within
        /// peopleZoneRadius (m), [0, 20], of any person detected in the mission (PeopleZone, the
        /// validity checker's exclusion): they explore low where nobody has been seen walking.
        /// 0: no zone.
        double peopleZoneRadius{2.0};
        /// After recoverAfter, [1, 1000], consecutive "path blocked" replans without reaching a
        /// goal the robot first moves away from what it touches (Explorer::recover).
        int recoverAfter{3};
        /// Watching while hovering (IV-D, camera-only people detection): a hovering robot faces
        /// where the nearest tracked person out of view within depthMaxRange would be had it walked
        /// on; with none it turns at
        /// hoverScanRate (rad/s), [0, 20], to look for people around it (0 keeps its yaw).
        double hoverScanRate{0.4};
        double checkPeriod{0.1};  ///< period of trajectory-vs-map/people checks (s), [0.01, 10]
        /// A flight to a planner's goal asks the planner again this long (s), [0, 10], before
        /// the curve arrives, from the moving robot: a new goal is flown to without the stop at
        /// the old one (the robot's acceleration limit makes every stop cost ~2 v/a). Only for
        /// planners that replan on the way (ExplorationPlanner::replansOnTheWay: HIRE's
        /// variants). 0: the loop replans at the arrival only.
        double replanAhead{1.0};
        double informativeCheckPeriod{
            1.0};                ///< period of "goal still informative" checks (s), [0.05, 60]
        int maxReselections{5};  ///< path re-selections when people block the trajectory, [0, 100]
        /// Re-selection also avoids where each refused trajectory first met a person (not only
        /// the people's predicted positions): an out-of-view person's reachable set grows to
        /// metres, and its edge, where the paths meet it, is far from its centre.
        bool avoidConflictPoints{true};
        /// A goal whose trajectories a person cut off ("person conflict") conflictRepeats times in
        /// a row, [1, 100], is not flown to for conflictCooldown (s), [0, 600] (0: never cooled):
        /// re-selection (IV-D) treats it as blocked meanwhile. Without it a goal beside a pacing
        /// walker was chosen again every second for 500-1000 s (tour in corridor_dynamic_9).
        int conflictRepeats{3};
        double conflictCooldown{30.0};
        /// The freezing robot (IV-D "hover safely when nothing is feasible", made live): after
        /// freezeTimeout (s), [0, 600], without flying to a goal (hovering or side-stepping),
        /// trajectories are optimised and checked against each tracked person's own box at
        /// constant velocity (held beyond the prediction horizon), not against the reachable
        /// sets of the people out of view, until one reaches its goal; the people in view are
        /// predicted as always. 0 = off. Without it, out-of-view walkers whose sets span a
        /// corridor refuse every path for the rest of the mission while the robot hovers.
        double freezeTimeout{30.0};
        PeopleTrackerParams people;
        EnclosedUnknownParams enclosed;  ///< fills unknown space enclosed by observed surfaces ///<
                                         ///< dynamic module: tracks, prediction, hard people check
        /// A goal reached whose trajectory added less known volume than stallVolume (m^3),
        /// [0, 1e3], or than stallFraction, [0, 1], of the goal's predicted gain is unproductive:
        /// the planner retires the views within stallRadius (m), [0, 20], of it
        /// (planners::ExplorationPlanner::retireViewsNear). Unproductive goals never end the
        /// mission; only the planner does (completeAfter).
        double stallFraction{0.25};
        double stallVolume{0.3};
        double stallRadius{2.0};
        /// While flying, every this many simulated seconds (s), [0, 60], the planner is also told
        /// what the camera has just looked at (planners::ExplorationPlanner::notifyViewTaken, as
        /// on reaching a goal); 0 = only at goals.
        double viewNotePeriod{0.0};
        /// Consecutive iterations that find no path while the planner reports exploration complete
        /// (planners::ExplorationPlanner::explorationComplete) that end exploration, [1, 100].
        int completeAfter{3};
        /// Ours: before those iterations end the mission, the loop searches the map's known free
        /// space (a lattice of robot positions, planners::FreeSpaceGrid) outward from the robot
        /// for a position whose view gain reaches the planner's minimum and that no retired view
        /// hides (completionCheckGainRatio), and flies there, arriving at the view's best yaw
        /// (the planner's roadmap may not reach it: a start component without goals, a gap its
        /// sampler missed). The mission ends only when there is none. false = the planner's
        /// verdict alone.
        bool completionCheck{true};
        /// Lattice spacing of that search (m), [0.1, 2]; views are evaluated every other cell.
        /// The lattice keeps 0.45 m from mapped voxels (ClearanceParams::minClearance): a 1 m
        /// doorway (jamb voxel centres 1.1 m apart) leaves a band of centres 0.2 m wide, which
        /// a 0.3 m lattice missed by its alignment and the check never passed the door.
        double completionCheckSpacing{0.2};
        /// Views one completion check evaluates at most, [2, 1e6]: the nearest half of them on
        /// the lattice's every other cell, the other half spread over all the reachable space
        /// beyond (one per block of that lattice, the blocks as small as the half allows). A
        /// gain evaluation costs milliseconds, so a bound in views, not in time, keeps the check
        /// the same on any machine and still reaches a pit 20 m away in a large world; searched
        /// outward from the robot to a time budget, the check had covered a few metres when it
        /// ended the mission.
        int completionCheckViews{4000};
        /// Wall-clock safety net of one completion check (s), [0.1, 600]; completionCheckViews
        /// bounds it. A check it stops counts as a budget hit (IterationRecord::plannerBudgetHit).
        double completionCheckTimeBudget{60.0};
        /// Flights of the completion check in a row that turn out unproductive (as for
        /// stallVolume / stallFraction) after which the check flies only to views predicting
        /// more than completionCheckGainRatio times the most any of them predicted, until one is
        /// productive or the planner finds a path itself, [1, 100]: the check is for regions the
        /// planner missed, not for the small views the gain model overrates (unknown voxels
        /// inside walls seen through gaps in their mapped faces), which it would otherwise fly
        /// to one after another; nor may those small views, nearer, hide a room it missed.
        int completionCheckTries{3};
        /// A view within stallRadius of a retired one still counts for that search when it
        /// predicts more than this many times the retired goal's predicted gain, [1, 1e6]: it
        /// sees something else, not the same overrated voxels (in a stairwell, 0.4 m higher
        /// over the slab's edge, 8 times as much). When no other view is left, those predicting
        /// more than this many times what the retired goal's flight gained count as well: the
        /// retired view's prediction was made on an older map (it looked up at a slab edge
        /// still unknown; from there 15.7 m^3 predicted, 2.3 gained, and 0.5 m higher 27 m^3
        /// with the edge mapped), and the mission must not end beside such a view. The same
        /// ratio over the spent tries (completionCheckTries) bounds all these flights: each
        /// raises the bar by this factor.
        double completionCheckGainRatio{4.0};
        /// Ours: when the check finds no view, it searches again with unknown voxels passable
        /// for an informative view in known free space beyond them, and flies to the cell of that
        /// path this far (m, along the path) before its first cell the robot cannot enter,
        /// looking along it, [0, 5]; 0 = off. A few voxels never seen (the roof of a passage
        /// sloping down under a ground shell) can close a known free cave to the box, and no
        /// view of those few voxels reaches the minimum gain. Each such place is flown to once;
        /// the flights count as check flights (completionCheckTries).
        double completionCheckGateDistance{1.0};
        double idleReplanPeriod{
            0.5};  ///< wait between iterations that found no path (s), [0.01, 60]
        /// M_init (paper Sec. III): half extents of the box set free around the start at the
        /// first update (m), each in [0, 100]; never less than the box the planner checks the
        /// start with (robot box + planning margin) plus half a voxel. The default is that
        /// least box for the default robot (0.25, 0.25, 0.15 + 0.05 + 0.05): only the space the
        /// robot stands in is known free. A larger box claims space nobody has seen (0.6 m mapped
        /// the corridor's west wall, 0.425 m from its start, free).
        Vec3 takeoffClearance{0.35, 0.35, 0.25};
        void validate() const;
        /// Keys, ranges and meanings of the loop's own fields (optimizer, people and enclosed
        /// have tables of their own).
        static const ParamTable<ExplorerParams> &table();
    };
}  // namespace hire::exploration

#endif
