#ifndef HIRE_PLANNERS_EXPLORATION_PLANNER_H
#define HIRE_PLANNERS_EXPLORATION_PLANNER_H

#include <limits>
#include <vector>

#include "hire/map/OccupancyMap.h"

namespace hire::planners
{
    /**
     * Default information gain (voxels) below which a view is not worth flying to: HIRE's
     * candidate threshold and its "goal no longer informative" check (the frontier baselines,
     * which do not choose goals by gain, keep 50 for that check). The paper and
     * the authors' code give none (the code never ends a mission). 500 voxels = 0.5 m^3 at the
     * 0.1 m map resolution; below that, the tail after 99 % coverage chases views whose
     * predicted unknown voxels the camera cannot complete.
     */
    constexpr double kDefaultMinInformationGain = 500.0;

    /// Wall-clock time (ms) of the paper's Table III components in one planning iteration.
    struct ComponentTimes
    {
        double frontierMs{0};   ///< heuristic frontier detection (IV-A) or its baseline analogue
        double roadmapMs{0};    ///< roadmap / tree construction (IV-B)
        double pruneGainMs{0};  ///< node pruning and information update (IV-C)
        double pathMs{0};       ///< path selection (IV-D; the trajectory is timed by the caller)
    };

    /// The camera a planner's view model assumes (information gain, view sampling).
    struct CameraModel
    {
        double hfovDeg{86.0};  ///< full horizontal field of view (deg), (0, 180)
        double vfovDeg{57.0};  ///< full vertical field of view (deg), (0, 180)
        double range{5.0};     ///< farthest voxel counted (m), (0, 100]
    };

    /**
     * What the exploration loop needs from a planner beyond ompl::base::Planner: news of the map
     * between iterations, the exploration-complete verdict, re-selection and per-component times.
     * HIRE and every baseline implement it, so the loop and the benchmark treat them alike.
     */
    class ExplorationPlanner
    {
    public:
        virtual ~ExplorationPlanner() = default;
        /// Voxel changes since the last iteration (OccupancyMap::takeChanges()).
        virtual void notifyMapChanges(const std::vector<VoxelChange> &changes) = 0;
        /// Positions flown since the last iteration.
        virtual void notifyFlownPath(const std::vector<Vec3> &positions) = 0;
        /// True when the last iteration found nothing informative left to reach. The planner's
        /// verdict alone ends a mission: the loop stops after
        /// exploration::ExplorerParams::completeAfter such iterations in a row without a path.
        virtual bool explorationComplete() const = 0;
        /// Selects another path avoiding the blocked points (e.g. people on waypoints); false if
        /// none.
        virtual bool reselect(const std::vector<Vec3> &blocked, double radius) = 0;
        /// Component times of the last iteration.
        virtual ComponentTimes componentTimes() const = 0;
        /// Information gain (voxels) of the best view from p (any yaw), for the loop's
        /// "goal no longer informative" check.
        virtual double viewGain(const Vec3 &p) const = 0;
        /// The yaw (rad) of that best view, where a robot sent to p should look; NaN when the
        /// planner's view model prefers no heading. Default: NaN.
        virtual double viewYaw(const Vec3 & /*p*/) const
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
        /// The gain threshold below which a view is uninformative.
        virtual double minInformationGain() const = 0;
        /// True when the planner may be asked again before the robot reaches its goal and its
        /// new path flown at once (exploration::ExplorerParams::replanAhead). A planner whose
        /// goals are single poses that must be reached to count (a view of one frontier
        /// cluster) answers false: asked on the way it gives up goals whose view is half seen.
        /// Default: false.
        virtual bool replansOnTheWay() const { return false; }
        /// Views near p proved unproductive (the robot reached a goal there and the map hardly
        /// grew, e.g. the predicted unknown voxels lie inside an obstacle whose surface the map has
        /// not closed): the planner should not choose goals within radius of p again. This is all
        /// the loop does with an unproductive goal; when no goal is left, the planner reports
        /// explorationComplete(). Default: ignored.
        virtual void retireViewsNear(const Vec3 & /*p*/, double /*radius*/) {}
        /// The robot reached a goal and looked from position at yaw; the map holds what it saw.
        /// Unknown voxels the planner's view model says were in view then, and which stayed
        /// unknown, cannot be seen as the model assumes (e.g. inside walls, or behind holes in a
        /// surface too small for the camera's rays). Default: ignored.
        virtual void notifyViewTaken(const Vec3 & /*position*/, double /*yaw*/) {}
        /// The camera the planner's view model assumes; set before setup() (episode::makePlanner
        /// passes the simulated sensor's, so the planner never plans for another camera than
        /// the one that maps). Out-of-range values throw InvalidInput at setup(). HIRE and every
        /// baseline take it; default: ignored (a planner without a view model).
        virtual void setCameraModel(const CameraModel & /*camera*/) {}
    };
}  // namespace hire::planners

#endif
