#ifndef HIRE_TRAJECTORY_TRAPEZOID_PATH_H
#define HIRE_TRAJECTORY_TRAPEZOID_PATH_H

#include <limits>
#include <vector>

#include "hire/core/Types.h"

namespace hire::trajectory
{
    /// Limits of a TrapezoidPath.
    struct TrapezoidParams
    {
        /// Cruise speed limit (m/s), range (0, 100]; paper Table I: 1.0.
        double maxVel{1.0};
        /// Tangential acceleration limit (m/s^2), range (0, inf]; infinity means speed changes are
        /// instantaneous (constant-speed parameterisation). Default 1.0 (as OptimizerParams).
        double maxAcc{1.0};
        /// Distance (m) from a corner over which the turn is assumed to be flown, range [0, 100].
        /// The corner speed is capped at sqrt(maxAcc * r) with r = cornerDistance / tan(theta / 2)
        /// the radius of the circle tangent to both segments at that distance (theta = turning
        /// angle). 0 stops at every corner (the safe fallback for flying a raw polyline).
        double cornerDistance{0.0};
        void validate() const;  ///< throws InvalidInput naming the bad field
    };

    /**
     * Time parameterisation of a polyline: per-vertex speed caps from the corner rule of
     * TrapezoidParams, then the classic forward/backward pass so that every segment can be flown
     * with a trapezoidal speed profile (accelerate at maxAcc, cruise at maxVel, decelerate at
     * maxAcc) meeting the vertex speeds. Used (a) by UniformBSpline::fit to place the samples that
     * the spline interpolates, so the initial spline is already close to feasible, and (b) as the
     * fallback reference of Trajectory when a plain waypoint path has to be flown.
     *
     * Velocity is tangent to the path; at a corner flown at non-zero speed its direction jumps
     * (the B-spline fit smooths this; the fallback uses cornerDistance = 0 and stops instead).
     */
    class TrapezoidPath
    {
    public:
        /// waypoints: at least 2 finite points (zero-length segments are allowed and skipped).
        /// startSpeed / endSpeed >= 0 are clipped to the limits. Throws InvalidInput on bad input.
        TrapezoidPath(const std::vector<Vec3> &waypoints, const TrapezoidParams &params,
                      double startSpeed = 0.0, double endSpeed = 0.0);

        double duration() const { return duration_; }
        double length() const { return length_; }
        /// Time at which the path passes waypoint k (same indexing as the constructor input).
        const std::vector<double> &waypointTimes() const { return waypointTimes_; }
        /// Speed (m/s) with which waypoint k is passed.
        const std::vector<double> &waypointSpeeds() const { return waypointSpeeds_; }

        /// State at time t, clamped to [0, duration()].
        Vec3 position(double t) const;
        Vec3 velocity(double t) const;
        Vec3 acceleration(double t) const;  ///< tangential part only

    private:
        struct Segment
        {
            Vec3 start;
            Vec3 direction;  ///< unit
            double length, startTime;
            double vStart, vPeak, vEnd;
            double tAcc, tCruise, tDec;  ///< durations of the three phases
        };
        struct Local
        {
            double s, v, a;  ///< arc length, speed, tangential acceleration within the segment
        };
        std::size_t segmentAt(double t) const;
        Local localState(const Segment &seg, double tau) const;
        /// The trapezoid (or triangle) from `from` to `to` between the two speeds, starting at
        /// duration_, which it extends.
        void appendSegment(const Vec3 &from, const Vec3 &to, double vStart, double vEnd);

        TrapezoidParams params_;
        std::vector<Segment> segments_;
        std::vector<double> waypointTimes_, waypointSpeeds_;
        Vec3 first_{Vec3::Zero()}, last_{Vec3::Zero()};
        double duration_{0.0}, length_{0.0};
    };
}  // namespace hire::trajectory

#endif
