#ifndef HIRE_TRAJECTORY_YAW_PLANNER_H
#define HIRE_TRAJECTORY_YAW_PLANNER_H

#include <vector>

namespace hire::trajectory
{
    /// Yaw limits.
    struct YawParams
    {
        /// Yaw-rate limit (rad/s), range (0, 10]; paper Table I: 0.8.
        double maxYawRate{0.8};
        void validate() const;  ///< throws InvalidInput naming the bad field
    };

    /// Wraps an angle to [-pi, pi).
    double wrapAngle(double a);

    /**
     * Yaw reference along a waypoint path (paper IV-D: every waypoint has a planned yaw, the
     * heading to the next waypoint, the last one its best-information yaw).
     *
     * For target k (yaw y_k due at time t_k) the yaw turns in the shortest angular direction at
     * the rate limit; the turn starts as late as possible so that it ends at t_k, i.e. the
     * camera keeps facing the previous heading (the direction of flight) for as long as it can,
     * but never before the previous turn has ended. A turn that cannot finish by t_k ends late
     * (still at the rate limit). The output is continuous and unwrapped (no 2 pi jumps); the
     * rate is piecewise constant in {-maxYawRate, 0, +maxYawRate} (following(): within
     * [-maxYawRate, maxYawRate]).
     */
    class YawPlanner
    {
    public:
        /// Constant yaw (no targets).
        explicit YawPlanner(double startYaw = 0.0);
        /// targetTimes non-decreasing, >= 0, same size as targetYaws; every value finite.
        /// Throws InvalidInput otherwise (or for bad params).
        YawPlanner(double startYaw, const std::vector<double> &targetTimes,
                   const std::vector<double> &targetYaws, const YawParams &params = YawParams());

        /// Unwrapped yaw and yaw rate at time t (t < 0 gives the start, beyond the end the final).
        double yaw(double t) const;
        double yawRate(double t) const;
        /**
         * A yaw that follows a desired yaw sampled every dt (s) from time 0, desired[k] due at
         * k dt, as fast as the rate limit allows (each step moves by the wrapped difference,
         * clamped to maxYawRate dt), then turns to finalYaw at the rate limit. Used to keep the
         * camera on the direction of flight (Trajectory::keepMotionInView). dt > 0, every value
         * finite; throws InvalidInput otherwise.
         */
        static YawPlanner following(double startYaw, double dt, const std::vector<double> &desired,
                                    double finalYaw, const YawParams &params = YawParams());

        /// Time at which the last turn ends (>= the last target time; 0 without targets).
        double duration() const { return duration_; }
        /// Unwrapped yaw reached at the end.
        double finalYaw() const;

    private:
        struct Turn
        {
            double start, end;  ///< times
            double fromYaw;     ///< unwrapped yaw at start
            double rate;        ///< signed rate during the turn
        };
        double startYaw_{0.0};
        std::vector<Turn> turns_;
        double duration_{0.0};
    };
}  // namespace hire::trajectory

#endif
