#include "hire/trajectory/TrajectoryOptimizer.h"
#include "hire/core/Stopwatch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <LBFGS.h>

#include "CostModel.h"

namespace hire::trajectory
{
    namespace
    {
        /// Window (iterations) of the relative cost-decrease stopping test.
        constexpr int kCostTestWindow = 3;

        std::string fmt(double v)
        {
            char buf[32];
            std::snprintf(buf, sizeof(buf), "%.2f", v);
            return buf;
        }

        struct BudgetExceeded
        {
        };

        /// Sets the fixed start triple so that p(0), v(0), a(0) equal the given state at the
        /// spline's current interval (UniformBSpline::fit's boundary formulas).
        void imposeStartState(UniformBSpline &spline, const Vec3 &p0, const Vec3 &v0,
                              const Vec3 &a0)
        {
            Eigen::Matrix3Xd ctrl = spline.controlPoints();
            UniformBSpline::setStartTriple(ctrl, spline.interval(), p0, v0, a0);
            spline.setControlPoints(ctrl);
        }

        /**
         * The optimisation variables: the interior control points P_3 .. P_{N-4} and the end
         * triple's centre q. The end triple is tied to q as (q - h v_T, q, q + h v_T), so every
         * solution ends at q with the requested end velocity v_T and zero acceleration
         * (UniformBSpline::fit's end formulas): a view goal is reached at rest, never with the
         * reference stopping under a moving robot.
         */
        struct FreeVariables
        {
            FreeVariables(int numControlPoints, double interval, const Vec3 &endVel)
                : n(numControlPoints),
                  interior(numControlPoints - kFixedPoints - kTiedEndPoints),
                  interval(interval),
                  endVel(endVel)
            {
            }

            int n, interior;
            double interval;
            Vec3 endVel;

            int size() const { return 3 * (interior + 1); }

            Eigen::VectorXd pack(const Eigen::Matrix3Xd &P) const
            {
                Eigen::VectorXd x(size());
                x.head(3 * interior) = Eigen::Map<const Eigen::VectorXd>(
                    P.middleCols(kFixedPoints, interior).data(), 3 * interior);
                x.tail<3>() = P.col(n - 2);
                return x;
            }

            void unpack(const Eigen::VectorXd &x, Eigen::Matrix3Xd &P) const
            {
                P.middleCols(kFixedPoints, interior) =
                    Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, interior);
                UniformBSpline::setEndTriple(P, interval, x.tail<3>(), endVel);
            }

            /// dJ/dx from dJ/dP (the tied triple's gradients add up on q).
            void gradient(const Eigen::Matrix3Xd &G, Eigen::VectorXd &grad) const
            {
                grad.resize(size());
                grad.head(3 * interior) = Eigen::Map<const Eigen::VectorXd>(
                    G.middleCols(kFixedPoints, interior).data(), 3 * interior);
                grad.tail<3>() = G.col(n - 3) + G.col(n - 2) + G.col(n - 1);
            }
        };

        /// Re-ties the end triple at the spline's current interval (after a re-timing).
        void imposeEndState(UniformBSpline &spline, const Vec3 &endVel)
        {
            const FreeVariables vars(spline.numControlPoints(), spline.interval(), endVel);
            Eigen::Matrix3Xd ctrl = spline.controlPoints();
            vars.unpack(vars.pack(ctrl), ctrl);
            spline.setControlPoints(ctrl);
        }

        /// LBFGS++ objective over the free variables; remembers the best point seen and
        /// enforces the wall-clock budget.
        struct Objective
        {
            Objective(const CostModel &m, const FreeVariables &v, const Eigen::Matrix3Xd &initial,
                      SteadyClock::time_point t0, double budget)
                : model(m), vars(v), P(initial), start(t0), budgetMs(budget)
            {
            }

            const CostModel &model;
            const FreeVariables &vars;
            Eigen::Matrix3Xd P, G;
            SteadyClock::time_point start;
            double budgetMs;
            int evaluations{0}, improvements{0};
            double best{kInfinity};
            Eigen::VectorXd bestX;

            double operator()(const Eigen::VectorXd &x, Eigen::VectorXd &grad)
            {
                if (evaluations > 0 && millisecondsSince(start) > budgetMs)
                    throw BudgetExceeded{};
                vars.unpack(x, P);
                const double f = model.evaluate(P, G);
                vars.gradient(G, grad);
                ++evaluations;
                if (f < best)
                {
                    best = f;
                    bestX = x;
                    ++improvements;
                }
                return f;
            }
        };
    }  // namespace

    const ParamTable<OptimizerParams> &OptimizerParams::table()
    {
        using O = OptimizerParams;
        const ParamRange weight = ParamRange::closed(0.0, 1e6);
        static const ParamTable<O> t =
            ParamTable<O>()
                .real("control_spacing", &O::controlSpacing, ParamRange::openClosed(0.0, 5.0),
                      "OptimizerParams::controlSpacing",
                      "B-spline control-point spacing at cruise (m); interval = spacing / max_vel")
                .real("max_vel", &O::maxVel, ParamRange::openClosed(0.0, 20.0),
                      "OptimizerParams::maxVel", "speed limit (m/s)")
                .real("max_acc", &O::maxAcc, ParamRange::openClosed(0.0, 50.0),
                      "OptimizerParams::maxAcc", "acceleration limit (m/s^2)")
                .real("weight_smoothness", &O::weightSmoothness, weight,
                      "OptimizerParams::weightSmoothness", "weight of squared jerk differences")
                .real("weight_feasibility", &O::weightFeasibility, weight,
                      "OptimizerParams::weightFeasibility",
                      "weight of velocity / acceleration excess")
                .real("weight_static", &O::weightStatic, weight, "OptimizerParams::weightStatic",
                      "weight of static clearance shortfall")
                .real("weight_dynamic", &O::weightDynamic, weight, "OptimizerParams::weightDynamic",
                      "weight of clearance shortfall from predicted people")
                .real("weight_waypoint", &O::weightWaypoint, weight,
                      "OptimizerParams::weightWaypoint", "weight of distance to waypoints")
                .real("weight_goal", &O::weightGoal, weight, "OptimizerParams::weightGoal",
                      "weight of the end's distance to the goal")
                .real("static_threshold", &O::staticThreshold, ParamRange::openClosed(0.0, 5.0),
                      "OptimizerParams::staticThreshold", "static clearance wanted (m)")
                .real("dynamic_threshold", &O::dynamicThreshold, ParamRange::openClosed(0.0, 5.0),
                      "OptimizerParams::dynamicThreshold", "clearance wanted from people (m)")
                .real("dynamic_threshold_taper", &O::dynamicThresholdTaper,
                      ParamRange::closed(0.0, 1.0), "OptimizerParams::dynamicThresholdTaper",
                      "taper of the dynamic threshold with prediction age (0: none)")
                .real("static_hard_margin", &O::staticHardMargin, ParamRange::closed(0.0, 5.0),
                      "OptimizerParams::staticHardMargin",
                      "minimum static distance along the curve (m)")
                .real("goal_tolerance", &O::goalTolerance, ParamRange::openClosed(0.0, 5.0),
                      "OptimizerParams::goalTolerance",
                      "largest distance of the end from the goal (m)")
                .include(PeopleCheckParams::table(), &O::people, "people_")
                .real("time_budget_ms", &O::timeBudgetMs, ParamRange::openClosed(0.0, 1e5),
                      "OptimizerParams::timeBudgetMs",
                      "wall-clock safety net per optimisation (ms)")
                .integer("max_iterations", &O::maxIterations, ParamRange::closed(1, 100000),
                         "OptimizerParams::maxIterations", "L-BFGS iterations per round")
                .real("gradient_tolerance", &O::gradientTolerance, ParamRange::openClosed(0.0, 1.0),
                      "OptimizerParams::gradientTolerance", "stop when |gradient| falls below")
                .real("relative_cost_tolerance", &O::relativeCostTolerance,
                      ParamRange::closed(0.0, 1.0), "OptimizerParams::relativeCostTolerance",
                      "stop when the cost fell by less than this fraction over 3 iterations")
                .integer("memory", &O::memory, ParamRange::closed(1, 100),
                         "OptimizerParams::memory", "L-BFGS correction pairs")
                .integer("max_retiming_rounds", &O::maxRetimingRounds, ParamRange::closed(0, 10),
                         "OptimizerParams::maxRetimingRounds", "re-solves after time re-scaling");
        return t;
    }

    void OptimizerParams::validate() const
    {
        table().check(*this);
    }

    TrajectoryOptimizer::TrajectoryOptimizer(const OptimizerParams &params)
    {
        setParams(params);
    }

    void TrajectoryOptimizer::setParams(const OptimizerParams &params)
    {
        params.validate();
        params_ = params;
    }

    void TrajectoryOptimizer::validateProblem(const TrajectoryProblem &problem)
    {
        if (problem.waypoints.size() < 2)
            throw InvalidInput("TrajectoryProblem needs at least 2 waypoints, got " +
                               std::to_string(problem.waypoints.size()));
        for (std::size_t i = 0; i < problem.waypoints.size(); ++i)
            requireFinite(problem.waypoints[i], "TrajectoryProblem waypoint " + std::to_string(i));
        requireFinite(problem.startVel, "TrajectoryProblem start velocity");
        requireFinite(problem.startAcc, "TrajectoryProblem start acceleration");
        requireFinite(problem.endVel, "TrajectoryProblem end velocity");
        if (!std::isfinite(problem.startTime))
            throw InvalidInput("TrajectoryProblem start time must be finite");
        validateObstacles(problem.people);
    }

    OptimizationResult TrajectoryOptimizer::plan(const TrajectoryProblem &problem) const
    {
        validateProblem(problem);
        std::vector<double> times;
        UniformBSpline spline = UniformBSpline::fit(
            problem.waypoints, problem.startVel, problem.startAcc, problem.endVel,
            params_.controlSpacing, params_.maxVel, params_.maxAcc, &times);
        return optimize(spline, times, problem);
    }

    double TrajectoryOptimizer::cost(const UniformBSpline &spline,
                                     const std::vector<double> &waypointTimes,
                                     const TrajectoryProblem &problem, Eigen::Matrix3Xd *grad) const
    {
        validateProblem(problem);
        if (spline.empty() || waypointTimes.size() != problem.waypoints.size())
            throw InvalidInput(
                "TrajectoryOptimizer::cost: empty spline or one waypoint time per "
                "waypoint expected");
        const CostModel model(params_, problem, spline, waypointTimes);
        Eigen::Matrix3Xd g;
        const double f = model.evaluate(spline.controlPoints(), g);
        if (grad)
            *grad = g;
        return f;
    }

    void TrajectoryOptimizer::solveRound(UniformBSpline &spline, const std::vector<double> &times,
                                         const TrajectoryProblem &problem,
                                         std::chrono::steady_clock::time_point start,
                                         OptimizationResult *result) const
    {
        const CostModel model(params_, problem, spline, times);
        const FreeVariables vars(spline.numControlPoints(), spline.interval(), problem.endVel);
        Objective obj(model, vars, spline.controlPoints(), start, params_.timeBudgetMs);
        Eigen::VectorXd x = vars.pack(spline.controlPoints());

        LBFGSpp::LBFGSParam<double> lp;
        lp.m = params_.memory;
        lp.epsilon = params_.gradientTolerance;
        lp.epsilon_rel = 0.0;
        lp.past = kCostTestWindow;
        lp.delta = params_.relativeCostTolerance;
        lp.max_iterations = params_.maxIterations;
        lp.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
        LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBracketing> solver(lp);
        double fx = 0.0;
        try
        {
            result->iterations += solver.minimize(obj, x, fx);
        }
        catch (const BudgetExceeded &)
        {
            result->budgetExceeded = true;
            result->iterations += obj.improvements;
        }
        catch (const std::exception &)
        {
            // Line-search breakdown (typically at a kink near the optimum): keep the best point.
            result->iterations += obj.improvements;
        }
        result->evaluations += obj.evaluations;
        if (obj.bestX.size() == x.size())
        {
            Eigen::Matrix3Xd ctrl = spline.controlPoints();
            vars.unpack(obj.bestX, ctrl);
            spline.setControlPoints(ctrl);
            result->cost = obj.best;
        }
    }

    OptimizationResult TrajectoryOptimizer::optimize(const UniformBSpline &initial,
                                                     const std::vector<double> &waypointTimes,
                                                     const TrajectoryProblem &problem) const
    {
        const SteadyClock::time_point start = SteadyClock::now();
        validateProblem(problem);
        if (initial.numControlPoints() < kFixedPoints + kTiedEndPoints)
            throw InvalidInput(
                "TrajectoryOptimizer::optimize: the initial spline needs at least " +
                std::to_string(kFixedPoints + kTiedEndPoints) +
                " control points (a fixed start triple and a tied end triple), got " +
                std::to_string(initial.numControlPoints()));
        if (waypointTimes.size() != problem.waypoints.size())
            throw InvalidInput(
                "TrajectoryOptimizer::optimize: " + std::to_string(waypointTimes.size()) +
                " waypoint times for " + std::to_string(problem.waypoints.size()) + " waypoints");
        for (double t : waypointTimes)
            if (!std::isfinite(t))
                throw InvalidInput("TrajectoryOptimizer::optimize: waypoint time must be finite");

        OptimizationResult result;
        {
            const CostModel model(params_, problem, initial, waypointTimes);
            Eigen::Matrix3Xd g;
            result.initialCost = model.evaluate(initial.controlPoints(), g);
        }
        // The start state the fixed triple encodes (kept exactly across re-timing rounds).
        const Vec3 p0 = initial.position(0.0), v0 = initial.velocity(0.0);
        const Vec3 a0 = initial.acceleration(0.0);

        UniformBSpline spline = initial;
        std::vector<double> times = waypointTimes;
        for (int round = 0;; ++round)
        {
            solveRound(spline, times, problem, start, &result);
            const double dt = spline.interval();
            if (!spline.rescaleToLimits(params_.maxVel, params_.maxAcc))
                break;
            const double stretch = spline.interval() / dt;
            for (double &t : times)
                t *= stretch;
            if (round >= params_.maxRetimingRounds || result.budgetExceeded)
                break;  // keep the re-timed spline (start derivatives scaled by 1/stretch)
            imposeStartState(spline, p0, v0, a0);  // at the new interval, then optimise again
            imposeEndState(spline, problem.endVel);
        }
        result.waypointTimes = times;
        result.reason = check(spline, problem, &result);
        if (result.budgetExceeded && !result.reason.empty())
            result.reason = "time budget exceeded; " + result.reason;
        result.success = result.reason.empty();
        result.spline = std::move(spline);
        result.elapsedMs = millisecondsSince(start);
        return result;
    }

    std::string TrajectoryOptimizer::check(const UniformBSpline &spline,
                                           const TrajectoryProblem &problem,
                                           OptimizationResult *result) const
    {
        validateProblem(problem);
        if (spline.empty())
            throw InvalidInput("TrajectoryOptimizer::check: empty spline");
        std::string reason;
        const auto add = [&reason](const std::string &r)
        { reason += (reason.empty() ? "" : "; ") + r; };

        double minStatic = kInfinity;
        if (problem.distance)
        {
            const double T = spline.duration(), step = params_.people.checkInterval;
            const int steps = static_cast<int>(std::ceil(T / step));
            bool reported = false;
            for (int k = 0; k <= steps; ++k)
            {
                const double t = std::min(T, k * step);
                const double d = problem.distance(spline.position(t), nullptr);
                minStatic = std::min(minStatic, d);
                if (!(d >= params_.staticHardMargin) && !reported)  // NaN counts as a collision
                {
                    add("collides with static obstacle at t=" + fmt(t) + " s (clearance " + fmt(d) +
                        " m < " + fmt(params_.staticHardMargin) + " m)");
                    reported = true;
                }
            }
        }
        PeopleConflict conflict;
        double gap = kInfinity;
        if (!checkAgainstPeople(spline, problem.startTime, problem.people, params_.people, 0.0,
                                &conflict, &gap))
            add("person conflict at t=" + fmt(conflict.time) + " s with obstacle id " +
                std::to_string(conflict.obstacleId) + " (box gap " + fmt(conflict.gap) + " m)");
        const double goalError =
            (spline.position(spline.duration()) - problem.waypoints.back()).norm();
        if (goalError > params_.goalTolerance)
            add("end misses the goal by " + fmt(goalError) + " m (goal blocked?)");
        if (result)
        {
            result->minStaticClearance = minStatic;
            result->minPeopleGap = gap;
            result->goalError = goalError;
        }
        return reason;
    }
}  // namespace hire::trajectory
