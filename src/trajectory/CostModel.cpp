#include "CostModel.h"

#include <algorithm>

#include "hire/trajectory/PeopleCheck.h"

namespace hire::trajectory
{
    CostModel::CostModel(const OptimizerParams &params, const TrajectoryProblem &prob,
                         const UniformBSpline &spline, const std::vector<double> &waypointTimes)
        : p(params), problem(prob), dt(spline.interval()), duration(spline.duration())
    {
        for (std::size_t k = 1; k < waypointTimes.size(); ++k)
        {
            int first = 0;
            wpWeights.push_back(spline.basisWeights(waypointTimes[k], 0, &first));
            wpFirst.push_back(first);
        }
    }

    double CostModel::evaluate(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G) const
    {
        const int n = static_cast<int>(P.cols());
        G.setZero(3, n);
        // Each term adds to f and G in turn, in this order (the sums are not regrouped: the
        // same control points give the same bits).
        double f = 0.0;
        addSmoothness(P, G, f);
        addFeasibility(P, G, f);
        for (int i = kFixedPoints; i < n; ++i)
            addClearance(P, i, G, f);
        addWaypoints(P, G, f);
        G.leftCols(std::min(kFixedPoints, n)).setZero();
        return f;
    }

    void CostModel::addSmoothness(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G, double &f) const
    {
        const int n = static_cast<int>(P.cols());
        // Smoothness: third differences (jerk * dt^3).
        for (int i = 0; i + 3 < n; ++i)
        {
            const Vec3 j = P.col(i + 3) - 3.0 * P.col(i + 2) + 3.0 * P.col(i + 1) - P.col(i);
            f += p.weightSmoothness * j.squaredNorm();
            const Vec3 g = 2.0 * p.weightSmoothness * j;
            G.col(i + 3) += g;
            G.col(i + 2) -= 3.0 * g;
            G.col(i + 1) += 3.0 * g;
            G.col(i) -= g;
        }
    }

    void CostModel::addFeasibility(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G, double &f) const
    {
        const int n = static_cast<int>(P.cols());
        // Feasibility: hull velocities and accelerations over the limits, measured in
        // control-point units (|V_i| dt, |A_i| dt^2) so that all terms are in m^2 and the
        // problem stays well conditioned whatever dt is.
        const double vLim = p.maxVel * dt, aLim = p.maxAcc * dt * dt;
        for (int i = 0; i + 1 < n; ++i)
        {
            const Vec3 d = P.col(i + 1) - P.col(i);
            const double nd = d.norm(), e = nd - vLim;
            if (e <= 0.0)
                continue;
            f += p.weightFeasibility * e * e;
            const Vec3 g = 2.0 * p.weightFeasibility * e * d / nd;
            G.col(i + 1) += g;
            G.col(i) -= g;
        }
        for (int i = 0; i + 2 < n; ++i)
        {
            const Vec3 d = P.col(i + 2) - 2.0 * P.col(i + 1) + P.col(i);
            const double nd = d.norm(), e = nd - aLim;
            if (e <= 0.0)
                continue;
            f += p.weightFeasibility * e * e;
            const Vec3 g = 2.0 * p.weightFeasibility * e * d / nd;
            G.col(i + 2) += g;
            G.col(i + 1) -= 2.0 * g;
            G.col(i) += g;
        }
    }

    void CostModel::addClearance(const Eigen::Matrix3Xd &P, int i, Eigen::Matrix3Xd &G,
                                 double &f) const
    {
        // Static and dynamic clearance at free control point i.
        const double horizon = p.people.prediction.horizon;
        const Vec3 pt = P.col(i);
        if (problem.distance && p.weightStatic > 0.0)
        {
            Vec3 g = Vec3::Zero();
            const double d = problem.distance(pt, &g);
            const double e = p.staticThreshold - d;
            if (e > 0.0)
            {
                f += p.weightStatic * e * e;
                G.col(i) -= 2.0 * p.weightStatic * e * g;
            }
        }
        if (p.weightDynamic <= 0.0)
            return;
        const double t = problem.startTime + std::clamp((i - 1) * dt, 0.0, duration);
        for (const DynamicObstacle &o : problem.people)
        {
            const double tau = predictionAge(o, t, p.people.prediction);
            if (tau < 0.0)
                continue;
            const double thr = p.dynamicThreshold * (1.0 - p.dynamicThresholdTaper * tau / horizon);
            Vec3 g;
            const Vec3 half = o.halfExtentsAt(t);
            const double d = signedDistanceToCylinder(pt, o.position + o.velocity * tau,
                                                      half.head<2>().norm(), half.z(), &g);
            const double e = thr - d;
            if (e > 0.0)
            {
                f += p.weightDynamic * e * e;
                G.col(i) -= 2.0 * p.weightDynamic * e * g;
            }
        }
    }

    void CostModel::addWaypoints(const Eigen::Matrix3Xd &P, Eigen::Matrix3Xd &G, double &f) const
    {
        // Waypoint following (the last waypoint is the goal).
        for (std::size_t k = 0; k < wpFirst.size(); ++k)
        {
            const double w = k + 1 == wpFirst.size() ? p.weightGoal : p.weightWaypoint;
            if (w <= 0.0)
                continue;
            const Vec3 r = P.middleCols<4>(wpFirst[k]) * wpWeights[k] - problem.waypoints[k + 1];
            f += w * r.squaredNorm();
            for (int m = 0; m < 4; ++m)
                G.col(wpFirst[k] + m) += 2.0 * w * wpWeights[k][m] * r;
        }
    }
}  // namespace hire::trajectory
