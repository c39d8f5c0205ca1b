#ifndef HIRE_TRAJECTORY_SRC_COST_MODEL_H
#define HIRE_TRAJECTORY_SRC_COST_MODEL_H

// Private to hire_trajectory: the optimiser's cost function (TrajectoryOptimizer class comment).

#include <vector>

#include "hire/trajectory/TrajectoryOptimizer.h"

namespace hire::trajectory
{
    /// Control points kept fixed: they carry the initial position, velocity and acceleration.
    constexpr int kFixedPoints = 3;
    /// Control points tied to the end state (TrajectoryOptimizer: they end the curve at rest).
    constexpr int kTiedEndPoints = 3;

    /// Cost J of the TrajectoryOptimizer class comment on a full control-point matrix at a fixed
    /// knot interval; the gradient of the fixed start triple is zeroed.
    struct CostModel
    {
        /// Precomputes the basis weights of every waypoint k >= 1 at waypointTimes[k].
        CostModel(const OptimizerParams &params, const TrajectoryProblem &problem,
                  const UniformBSpline &spline, const std::vector<double> &waypointTimes);

        /// J(P); G receives dJ/dP (3 x N).
        double evaluate(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G) const;

        /// The terms of J, each added to f and G: smoothness (third differences), feasibility
        /// (hull velocities and accelerations over the limits), static and dynamic clearance at
        /// free control point i, waypoint following.
        void addSmoothness(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G, double &f) const;
        void addFeasibility(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G, double &f) const;
        void addClearance(const Eigen::Matrix3Xd &P, int i, Eigen::Matrix3Xd &G, double &f) const;
        void addWaypoints(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G, double &f) const;

        const OptimizerParams &p;
        const TrajectoryProblem &problem;
        double dt{1.0};
        double duration{0.0};
        /// Per waypoint k >= 1: first control point index and basis weights at its time.
        std::vector<int> wpFirst;
        std::vector<Eigen::Vector4d> wpWeights;
    };
}  // namespace hire::trajectory

#endif
