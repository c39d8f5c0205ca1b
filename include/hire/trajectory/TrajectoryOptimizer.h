#ifndef HIRE_TRAJECTORY_TRAJECTORY_OPTIMIZER_H
#define HIRE_TRAJECTORY_TRAJECTORY_OPTIMIZER_H

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "hire/core/DynamicObstacle.h"
#include "hire/core/Types.h"
#include "hire/trajectory/PeopleCheck.h"
#include "hire/trajectory/UniformBSpline.h"

namespace hire::trajectory
{
    /// Static clearance: distance (m) to the nearest obstacle at p; if grad is non-null it must
    /// receive the gradient. Bind OccupancyMap::distance / distanceGradient, or an analytic field.
    using DistanceFunction = std::function<double(const Vec3 &p, Vec3 *grad)>;

    /// Tunables of TrajectoryOptimizer (defaults: paper Table I and the authors' code,
    /// docs/design.md).
    struct OptimizerParams
    {
        // Initial spline.
        /// Control-point spacing at cruise (m), (0, 5]; the authors': 0.25. The knot interval
        /// follows as dt = controlSpacing / maxVel (0.25 s) so that the nominal speed is
        /// feasible; the authors' 0.2 s with 0.25 m would mean 1.25 m/s, above Table I's limit.
        double controlSpacing{0.25};
        double maxVel{1.0};  ///< speed limit (m/s), (0, 20]; Table I 1.0
        double maxAcc{1.0};  ///< acceleration limit (m/s^2), (0, 50]; 1.0

        // Cost weights, each in [0, 1e6].
        double weightSmoothness{1.0};  ///< sum of squared third differences of control points
        /// Squared excess of |P_{i+1} - P_i| over v_max dt and |P_{i+2} - 2P_{i+1} + P_i| over
        /// a_max dt^2 (hull velocity / acceleration in control-point units).
        double weightFeasibility{100.0};
        double weightStatic{20.0};   ///< squared shortfall of static clearance
        double weightDynamic{20.0};  ///< squared shortfall of clearance from predicted people
        double weightWaypoint{2.0};  ///< squared distance to intermediate waypoints
        double weightGoal{20.0};     ///< squared distance of the end to the last waypoint

        // Soft thresholds.
        double staticThreshold{0.5};  ///< static clearance wanted at control points (m), (0, 5]
        /// Clearance wanted from a person's box (m), (0, 5]; 0.5. It tapers linearly with the
        /// prediction age tau: threshold * (1 - taper * tau / horizon) (floating point).
        double dynamicThreshold{0.5};
        double dynamicThresholdTaper{0.2};  ///< [0, 1]; 0 = no taper

        // Hard checks after optimisation (failure when violated).
        double staticHardMargin{0.25};  ///< min static distance along the curve (m), [0, 5]
        double goalTolerance{0.3};      ///< max distance of the end from the goal (m), (0, 5]
        PeopleCheckParams people;       ///< robot box vs predicted people boxes + prediction

        // Solver.
        /// Wall-clock budget per optimisation (ms), (0, 1e5]; 5 ms. When it runs out the best
        /// point so far is checked and returned (budgetExceeded is set).
        double timeBudgetMs{5.0};
        int maxIterations{100};          ///< L-BFGS iterations per round, [1, 100000]
        double gradientTolerance{1e-4};  ///< stop when |grad| (m) falls below, (0, 1]
        /// Stop when the cost decreased by less than this fraction over 3 iterations, [0, 1].
        double relativeCostTolerance{1e-5};
        int memory{8};  ///< L-BFGS correction pairs, [1, 100]
        /// After a solve that needs time re-scaling, the start state is re-imposed at the
        /// stretched interval and the solve repeated, at most this many times, [0, 10]; the last
        /// re-scaling is kept as is (it scales the start derivatives).
        int maxRetimingRounds{2};

        void validate() const;  ///< throws InvalidInput naming the bad field
        /// Keys, ranges and meanings (the people check's prefixed "people_").
        static const ParamTable<OptimizerParams> &table();
    };

    /// One trajectory request: the waypoint path chosen by path selection plus the world.
    struct TrajectoryProblem
    {
        std::vector<Vec3> waypoints;  ///< >= 2; waypoints[0] is the current position
        Vec3 startVel{Vec3::Zero()};
        Vec3 startAcc{Vec3::Zero()};
        Vec3 endVel{Vec3::Zero()};
        double startTime{0.0};      ///< absolute time of spline time 0 (people stamps share it)
        DistanceFunction distance;  ///< empty: no static term and no static hard check
        DynamicObstacles people;
    };

    /// Outcome of one optimisation.
    struct OptimizationResult
    {
        UniformBSpline spline;
        std::vector<double> waypointTimes;  ///< spline time at which each waypoint is targeted
        bool success{false};                ///< all hard checks passed
        std::string reason;                 ///< why not (empty on success)
        bool budgetExceeded{false};         ///< the solver was stopped by timeBudgetMs
        /// L-BFGS iterations summed over the re-timing rounds (when a round is interrupted by
        /// the budget or a line-search breakdown, its count is the number of improving steps).
        int iterations{0};
        int evaluations{0};       ///< cost evaluations
        double initialCost{0.0};  ///< J of the initial spline
        double cost{0.0};         ///< J at the end of the last solve (before a final re-timing)
        double minStaticClearance{0.0};  ///< along the final curve (+inf without distance field)
        double minPeopleGap{0.0};        ///< smallest robot-person box gap (+inf without people)
        double goalError{0.0};           ///< |p(T) - last waypoint| (m)
        double elapsedMs{0.0};
    };

    /**
     * Gradient-based B-spline optimisation (paper IV-D, after the "vision-aided" planner it
     * cites): L-BFGS (LBFGS++) on the control points of the fitted spline, the first three fixed
     * so the initial position, velocity and acceleration are kept, the last three tied to their
     * centre q as (q - dt v_T, q, q + dt v_T) so the curve ends at q with the problem's end
     * velocity v_T and no acceleration (a view is reached at rest). With P the control points,
     * and h(x) = max(0, x):
     *
     *   J = w_s sum_i |P_{i+3} - 3P_{i+2} + 3P_{i+1} - P_i|^2
     *     + w_f sum_i h(|P_{i+1} - P_i| - v_max dt)^2
     *     + w_f sum_i h(|P_{i+2} - 2P_{i+1} + P_i| - a_max dt^2)^2
     *     + w_c sum_i h(c_s - d(P_i))^2
     *     + w_d sum_i sum_o h(c_d(tau) - sd_o(P_i, tau))^2
     *     + w_w sum_k |p(t_k) - W_k|^2  (+ w_g |p(T) - W_last|^2 for the goal)
     *
     * (feasibility is measured in control-point units, i.e. |V_i| dt and |A_i| dt^2, which keeps
     * all terms in m^2 and the problem well conditioned). d = static distance function; sd_o =
     * signed distance to the vertical cylinder circumscribing person o's box (see
     * signedDistanceToCylinder), predicted at constant velocity at control point i's time
     * t_i = (i - 1) dt (its basis peak), tau its prediction age (beyond the horizon per
     * PredictionParams); c_d(tau) the tapered threshold. After the solve the spline is re-timed
     * to the limits (maxRetimingRounds) and checked densely: static distance >= staticHardMargin,
     * robot box vs people boxes, end within goalTolerance of the goal; any violation is a
     * failure (the planner then re-selects another roadmap path).
     *
     * Deterministic for a given input as long as the time budget is not hit (wall clock).
     */
    class TrajectoryOptimizer
    {
    public:
        explicit TrajectoryOptimizer(const OptimizerParams &params = OptimizerParams());

        const OptimizerParams &params() const { return params_; }
        /// Validates first; the optimizer is unchanged on throw.
        void setParams(const OptimizerParams &params);

        /// Fit (UniformBSpline::fit with the params' spacing / limits), optimise, check. The fit
        /// is not re-timed first: its local acceleration overshoots (where the trapezoid timing
        /// switches phase) are removed by the feasibility term at full speed, and only what
        /// remains is re-timed (see maxRetimingRounds).
        /// Throws InvalidInput on bad input (< 2 waypoints, NaN anywhere).
        OptimizationResult plan(const TrajectoryProblem &problem) const;

        /// Optimise a given initial spline whose waypoint k is targeted at waypointTimes[k]
        /// (problem.waypoints and waypointTimes have equal size). The start state encoded by the
        /// initial spline's first three control points is kept (re-imposed after re-timing).
        OptimizationResult optimize(const UniformBSpline &initial,
                                    const std::vector<double> &waypointTimes,
                                    const TrajectoryProblem &problem) const;

        /// The cost J of a spline; grad (if given) receives dJ/dP for every control point (the
        /// three fixed ones get zero).
        double cost(const UniformBSpline &spline, const std::vector<double> &waypointTimes,
                    const TrajectoryProblem &problem, Eigen::Matrix3Xd *grad = nullptr) const;

        /// Dense hard checks of a final spline; fills the clearance fields of result and
        /// returns the failure reason (empty when all checks pass).
        std::string check(const UniformBSpline &spline, const TrajectoryProblem &problem,
                          OptimizationResult *result) const;

    private:
        static void validateProblem(const TrajectoryProblem &problem);
        /// One L-BFGS run at the spline's current interval; accumulates counters into result.
        void solveRound(UniformBSpline &spline, const std::vector<double> &times,
                        const TrajectoryProblem &problem,
                        std::chrono::steady_clock::time_point start,
                        OptimizationResult *result) const;

        OptimizerParams params_;
    };
}  // namespace hire::trajectory

#endif
