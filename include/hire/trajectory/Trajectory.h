#ifndef HIRE_TRAJECTORY_TRAJECTORY_H
#define HIRE_TRAJECTORY_TRAJECTORY_H

#include <optional>
#include <vector>

#include "hire/core/ReferenceState.h"
#include "hire/core/Types.h"
#include "hire/trajectory/TrapezoidPath.h"
#include "hire/trajectory/UniformBSpline.h"
#include "hire/trajectory/YawPlanner.h"

namespace hire::trajectory
{
    /**
     * The flight reference handed to the controller (paper IV-D): a position curve (the
     * optimised B-spline, or the trapezoid-timed polyline fallback) plus a YawPlanner, started at
     * an absolute time. An optional lead-in holds the start position (zero velocity) while the
     * yaw turns on the spot before the curve starts, so that a camera-only robot does not fly
     * where it cannot see; beyond the curve's end (while a final turn finishes) the position is
     * held likewise.
     */
    class Trajectory
    {
    public:
        /// Empty trajectory; sample() throws until one is assigned.
        Trajectory() = default;
        /// leadIn: seconds (>= 0, finite) the start is held before the curve begins; the yaw
        /// planner runs in trajectory time (from startTime, lead-in included).
        Trajectory(UniformBSpline spline, YawPlanner yaw, double startTime = 0.0,
                   double leadIn = 0.0);
        Trajectory(TrapezoidPath path, YawPlanner yaw, double startTime = 0.0, double leadIn = 0.0);

        /// B-spline trajectory whose yaw turns to yaws[k] by leadIn + waypointTimes[k] (the
        /// optimiser's OptimizationResult::waypointTimes); sizes must match.
        static Trajectory fromSpline(const UniformBSpline &spline,
                                     const std::vector<double> &waypointTimes,
                                     const std::vector<double> &yaws, double startYaw,
                                     double startTime, const YawParams &yawParams = YawParams(),
                                     double leadIn = 0.0);

        /// Fallback for a plain waypoint path: trapezoid speed profile along the polyline
        /// (stopping at corners unless params.cornerDistance > 0), yaw targets at the waypoints.
        /// startSpeed (m/s, >= 0) is the speed along the first segment at the start (a robot
        /// already moving that way, e.g. braking to a stop first); it excludes a lead-in (the
        /// lead-in holds the start at rest): both > 0 throws InvalidInput.
        static Trajectory fromWaypoints(const std::vector<Vec3> &positions,
                                        const std::vector<double> &yaws, double startYaw,
                                        double startTime,
                                        const TrapezoidParams &params = TrapezoidParams(),
                                        const YawParams &yawParams = YawParams(),
                                        double leadIn = 0.0, double startSpeed = 0.0);

        /**
         * Vision-aided yaw (IV-D, camera-only people detection): re-plans the yaw so that
         * while the robot moves horizontally faster than minSpeed (m/s) the direction of flight
         * stays within maxOffset (rad) of the camera axis, the yaw being the planned one
         * clamped to that cone (and the planned one while slower: the lead-in, the end). It
         * follows that at the rate limit, sampled every dt (s), and ends with the planned final
         * yaw (a turn at the end, where the robot hovers, when the cone kept it off). A robot
         * flying backwards or sideways does not see the people it flies into. maxOffset >= pi
         * leaves the yaw as planned.
         */
        void keepMotionInView(double maxOffset, double minSpeed, double dt,
                              const YawParams &params = YawParams());

        bool empty() const { return !spline_ && !path_; }
        bool isSpline() const { return spline_.has_value(); }
        /// The spline (throws InvalidInput when this is a polyline or empty trajectory).
        const UniformBSpline &spline() const;
        const YawPlanner &yawPlanner() const { return yaw_; }

        double startTime() const { return startTime_; }
        /// Absolute time at which the position curve starts (startTime() + lead-in).
        double curveStartTime() const { return startTime_ + leadIn_; }
        /// Length (s): the longer of the position curve and the yaw profile.
        double duration() const;
        double endTime() const { return startTime_ + duration(); }
        /// Absolute time at which the position curve arrives (the yaw may turn on after it).
        double curveEndTime() const { return curveStartTime() + curveDuration(); }

        /// Reference at local time t in [0, duration()] (clamped) since the start;
        /// ReferenceState::time = startTime() + t. Throws InvalidInput for NaN t or when empty.
        ReferenceState sample(double t) const;

    private:
        double curveDuration() const;

        std::optional<UniformBSpline> spline_;
        std::optional<TrapezoidPath> path_;
        YawPlanner yaw_;
        double startTime_{0.0};
        double leadIn_{0.0};
    };
}  // namespace hire::trajectory

#endif
