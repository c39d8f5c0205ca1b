#ifndef HIRE_TRAJECTORY_UNIFORM_B_SPLINE_H
#define HIRE_TRAJECTORY_UNIFORM_B_SPLINE_H

#include <vector>

#include <Eigen/Core>

#include "hire/core/Types.h"

namespace hire::trajectory
{
    /**
     * Cubic uniform B-spline in R^3 (paper IV-D, the "vision-aided B-spline" trajectory).
     *
     * Control points P_0..P_{N-1} (N >= 4), knot interval dt; segment i in [0, N-3) spans
     * t in [i dt, (i+1) dt] and, with u = t / dt - i in [0, 1],
     *
     *     p(t) = 1/6 [1 u u^2 u^3] M [P_i P_{i+1} P_{i+2} P_{i+3}]^T,
     *
     *           |  1  4  1  0 |
     *     M  =  | -3  0  3  0 |        (the standard cubic uniform B-spline basis matrix)
     *           |  3 -6  3  0 |
     *           | -1  3 -3  1 |
     *
     * Derivatives differentiate the monomials and divide by dt per order. Consequences used
     * throughout the module:
     *  - at knot t = i dt:  p = (P_i + 4 P_{i+1} + P_{i+2}) / 6,  v = (P_{i+2} - P_i) / (2 dt),
     *    a = (P_i - 2 P_{i+1} + P_{i+2}) / dt^2;
     *  - jerk on segment i is constant: (-P_i + 3 P_{i+1} - 3 P_{i+2} + P_{i+3}) / dt^3;
     *  - the velocity curve is a quadratic B-spline with control points V_i = (P_{i+1} - P_i) / dt
     *    and the acceleration a linear one with A_i = (V_{i+1} - V_i) / dt; by the convex-hull
     *    property max |v(t)| <= max |V_i| and max |a(t)| <= max |A_i| (used for feasibility).
     * The duration is (N - 3) dt.
     */
    class UniformBSpline
    {
    public:
        /// Number of control points one segment depends on (degree + 1).
        static constexpr int kSegmentPoints = 4;

        /// Empty spline (no control points); evaluation throws until one is assigned.
        UniformBSpline() = default;
        /// Throws InvalidInput unless there are >= 4 finite control points and dt > 0 is finite.
        UniformBSpline(const Eigen::Matrix3Xd &controlPoints, double interval);

        bool empty() const { return ctrl_.cols() == 0; }
        const Eigen::Matrix3Xd &controlPoints() const { return ctrl_; }
        int numControlPoints() const { return static_cast<int>(ctrl_.cols()); }
        int numSegments() const { return empty() ? 0 : numControlPoints() - 3; }
        double interval() const { return dt_; }
        double duration() const { return numSegments() * dt_; }

        /// Replace the control points (same validation as the constructor; unchanged on throw).
        void setControlPoints(const Eigen::Matrix3Xd &controlPoints);
        /// Replace the knot interval (> 0, finite; unchanged on throw).
        void setInterval(double interval);

        /// Derivative of the given order (0 position ... 3 jerk) at t, clamped to [0, duration].
        /// Throws InvalidInput for an empty spline, a NaN t or an order outside [0, 3].
        Vec3 evaluate(double t, int order) const;
        Vec3 position(double t) const { return evaluate(t, 0); }
        Vec3 velocity(double t) const { return evaluate(t, 1); }
        Vec3 acceleration(double t) const { return evaluate(t, 2); }
        Vec3 jerk(double t) const { return evaluate(t, 3); }

        /// Basis weights of the 4 control points P_first .. P_first+3 that define order-th
        /// derivative at t (same clamping); lets callers differentiate costs w.r.t. control points.
        Eigen::Vector4d basisWeights(double t, int order, int *first) const;

        /// max_i |V_i| and max_i |A_i| (convex-hull bounds of speed and acceleration).
        double maxHullVelocity() const;
        double maxHullAcceleration() const;

        /**
         * Time re-scaling: stretches dt by r = max(1, max|V_i| / maxVel, sqrt(max|A_i| / maxAcc))
         * so that afterwards |v(t)| <= maxVel and |a(t)| <= maxAcc everywhere (hull bound). The
         * path is unchanged; derivatives scale by 1/r, 1/r^2, 1/r^3 (including the start state).
         * Returns true if dt was stretched, false when the spline was already within the limits.
         * Throws InvalidInput for non-positive or non-finite limits or an empty spline.
         */
        bool rescaleToLimits(double maxVel, double maxAcc);

        /**
         * Fits a spline to a waypoint path (paper IV-D: the initial trajectory before
         * optimisation).
         *  1. The polyline is time-parameterised by TrapezoidPath (speed <= maxVel, tangential
         *     acceleration <= maxAcc, corners taken at the speed of a turn of radius set by
         *     controlSpacing; maxAcc = infinity gives constant speed maxVel) and sampled at
         *     M + 1 uniform times q_j = q(j dt), with dt = duration / M and M = max(3,
         *     ceil(duration / (controlSpacing / maxVel))): consecutive samples are at most
         *     controlSpacing apart and the nominal speed is feasible.
         *  2. N = M + 3 control points: P_0..P_2 are solved exactly from p(0) = q_0,
         *     v(0) = startVel, a(0) = startAcc; P_M..P_M+2 from p(T) = q_M, v(T) = endVel,
         *     a(T) = 0; the interior P_3..P_{M-1} minimise sum_j |p(j dt) - q_j|^2 for
         *     j = 1..M-1 (a banded least-squares problem, solved by sparse Cholesky).
         * If waypointTimes is given it receives the time at which the parameterisation passes
         * each waypoint. Throws InvalidInput for < 2 waypoints, NaN input or non-positive limits.
         */
        static UniformBSpline fit(const std::vector<Vec3> &waypoints, const Vec3 &startVel,
                                  const Vec3 &startAcc, const Vec3 &endVel, double controlSpacing,
                                  double maxVel, double maxAcc = kInfinity,
                                  std::vector<double> *waypointTimes = nullptr);

        /// Writes the first three control points of ctrl so that a spline of interval h starts
        /// at p0 with velocity v0 and acceleration a0 (exact for the uniform cubic basis).
        static void setStartTriple(Eigen::Matrix3Xd &ctrl, double h, const Vec3 &p0, const Vec3 &v0,
                                   const Vec3 &a0);
        /// Writes the last three control points of ctrl as (q - h vT, q, q + h vT): the spline
        /// ends at q with velocity vT and zero acceleration.
        static void setEndTriple(Eigen::Matrix3Xd &ctrl, double h, const Vec3 &q, const Vec3 &vT);

    private:
        static void validate(const Eigen::Matrix3Xd &controlPoints, double interval);

        Eigen::Matrix3Xd ctrl_;
        double dt_{1.0};
    };
}  // namespace hire::trajectory

#endif
