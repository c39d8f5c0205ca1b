#include "hire/trajectory/UniformBSpline.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>

#include "hire/trajectory/TrapezoidPath.h"

namespace hire::trajectory
{
    namespace
    {
        /// The cubic uniform B-spline basis matrix M (see the class comment), times 1/6.
        const Eigen::Matrix4d &basisMatrix()
        {
            static const Eigen::Matrix4d m = (Eigen::Matrix4d() << 1, 4, 1, 0,  //
                                              -3, 0, 3, 0,                      //
                                              3, -6, 3, 0,                      //
                                              -1, 3, -3, 1)
                                                 .finished() /
                                             6.0;
            return m;
        }

        /// Fewest fitted intervals M: makes the start and end control-point triples disjoint.
        constexpr int kMinFitIntervals = 3;

        /// Direction of the first (or, with reverse, last) non-degenerate segment; zero if none.
        Vec3 endDirection(const std::vector<Vec3> &w, bool reverse)
        {
            const std::size_t n = w.size();
            for (std::size_t k = 0; k + 1 < n; ++k)
            {
                const std::size_t a = reverse ? n - 1 - k - 1 : k, b = a + 1;
                const Vec3 d = w[b] - w[a];
                if (d.norm() > 0.0)
                    return d.normalized();
            }
            return Vec3::Zero();
        }
    }  // namespace

    void UniformBSpline::validate(const Eigen::Matrix3Xd &controlPoints, double interval)
    {
        if (controlPoints.cols() < kSegmentPoints)
            throw InvalidInput("UniformBSpline needs at least 4 control points, got " +
                               std::to_string(controlPoints.cols()));
        requireFinite(controlPoints, "UniformBSpline control points");
        if (!(interval > 0.0) || !std::isfinite(interval))
            throw InvalidInput("UniformBSpline knot interval must be positive and finite, got " +
                               std::to_string(interval));
    }

    UniformBSpline::UniformBSpline(const Eigen::Matrix3Xd &controlPoints, double interval)
    {
        validate(controlPoints, interval);
        ctrl_ = controlPoints;
        dt_ = interval;
    }

    void UniformBSpline::setControlPoints(const Eigen::Matrix3Xd &controlPoints)
    {
        validate(controlPoints, dt_);
        ctrl_ = controlPoints;
    }

    void UniformBSpline::setInterval(double interval)
    {
        validate(empty() ? Eigen::Matrix3Xd::Zero(3, kSegmentPoints) : ctrl_, interval);
        dt_ = interval;
    }

    Eigen::Vector4d UniformBSpline::basisWeights(double t, int order, int *first) const
    {
        if (empty())
            throw InvalidInput("UniformBSpline: evaluating an empty spline");
        if (std::isnan(t))
            throw InvalidInput("UniformBSpline: evaluation time is NaN");
        if (order < 0 || order > 3)
            throw InvalidInput("UniformBSpline: derivative order must be in [0, 3], got " +
                               std::to_string(order));
        t = std::clamp(t, 0.0, duration());
        const int seg = std::min(static_cast<int>(std::floor(t / dt_)), numSegments() - 1);
        const double u = t / dt_ - seg;
        Eigen::RowVector4d mono;
        switch (order)
        {
            case 0:
                mono << 1.0, u, u * u, u * u * u;
                break;
            case 1:
                mono << 0.0, 1.0, 2.0 * u, 3.0 * u * u;
                break;
            case 2:
                mono << 0.0, 0.0, 2.0, 6.0 * u;
                break;
            default:
                mono << 0.0, 0.0, 0.0, 6.0;
                break;
        }
        *first = seg;
        return (mono * basisMatrix()).transpose() / std::pow(dt_, order);
    }

    Vec3 UniformBSpline::evaluate(double t, int order) const
    {
        int first = 0;
        const Eigen::Vector4d w = basisWeights(t, order, &first);
        return ctrl_.middleCols<kSegmentPoints>(first) * w;
    }

    double UniformBSpline::maxHullVelocity() const
    {
        double m = 0.0;
        for (int i = 0; i + 1 < numControlPoints(); ++i)
            m = std::max(m, (ctrl_.col(i + 1) - ctrl_.col(i)).norm() / dt_);
        return m;
    }

    double UniformBSpline::maxHullAcceleration() const
    {
        double m = 0.0;
        for (int i = 0; i + 2 < numControlPoints(); ++i)
            m = std::max(
                m, (ctrl_.col(i + 2) - 2.0 * ctrl_.col(i + 1) + ctrl_.col(i)).norm() / (dt_ * dt_));
        return m;
    }

    bool UniformBSpline::rescaleToLimits(double maxVel, double maxAcc)
    {
        if (empty())
            throw InvalidInput("UniformBSpline::rescaleToLimits on an empty spline");
        if (!(maxVel > 0.0) || !std::isfinite(maxVel) || !(maxAcc > 0.0) || !std::isfinite(maxAcc))
            throw InvalidInput(
                "UniformBSpline::rescaleToLimits: limits must be positive and "
                "finite, got maxVel=" +
                std::to_string(maxVel) + " maxAcc=" + std::to_string(maxAcc));
        const double r =
            std::max({1.0, maxHullVelocity() / maxVel, std::sqrt(maxHullAcceleration() / maxAcc)});
        if (r <= 1.0)
            return false;
        dt_ *= r;
        return true;
    }

    void UniformBSpline::setStartTriple(Eigen::Matrix3Xd &ctrl, double h, const Vec3 &p0,
                                        const Vec3 &v0, const Vec3 &a0)
    {
        ctrl.col(0) = p0 + h * h * a0 / 3.0 - h * v0;
        ctrl.col(1) = p0 - h * h * a0 / 6.0;
        ctrl.col(2) = p0 + h * h * a0 / 3.0 + h * v0;
    }

    void UniformBSpline::setEndTriple(Eigen::Matrix3Xd &ctrl, double h, const Vec3 &q,
                                      const Vec3 &vT)
    {
        const Eigen::Index n = ctrl.cols();
        ctrl.col(n - 3) = q - h * vT;
        ctrl.col(n - 2) = q;
        ctrl.col(n - 1) = q + h * vT;
    }

    UniformBSpline UniformBSpline::fit(const std::vector<Vec3> &waypoints, const Vec3 &startVel,
                                       const Vec3 &startAcc, const Vec3 &endVel,
                                       double controlSpacing, double maxVel, double maxAcc,
                                       std::vector<double> *waypointTimes)
    {
        if (waypoints.size() < 2)
            throw InvalidInput("UniformBSpline::fit needs at least 2 waypoints, got " +
                               std::to_string(waypoints.size()));
        requireFinite(startVel, "UniformBSpline::fit start velocity");
        requireFinite(startAcc, "UniformBSpline::fit start acceleration");
        requireFinite(endVel, "UniformBSpline::fit end velocity");
        requireInRange(controlSpacing, 1e-6, 100.0, "UniformBSpline::fit controlSpacing");
        requireInRange(maxVel, 1e-6, 100.0, "UniformBSpline::fit maxVel");

        // 1. Time parameterisation of the polyline (validates waypoints and maxAcc).
        TrapezoidParams tp;
        tp.maxVel = maxVel;
        tp.maxAcc = maxAcc;
        tp.cornerDistance = controlSpacing;
        const double v0 = std::max(0.0, startVel.dot(endDirection(waypoints, false)));
        const double v1 = std::max(0.0, endVel.dot(endDirection(waypoints, true)));
        const TrapezoidPath path(waypoints, tp, v0, v1);

        const double nominalDt = controlSpacing / maxVel;
        const int m =
            std::max(kMinFitIntervals, static_cast<int>(std::ceil(path.duration() / nominalDt)));
        const double dt = path.duration() > 0.0 ? path.duration() / m : nominalDt;
        std::vector<Vec3> q(m + 1);
        for (int j = 0; j <= m; ++j)
            q[j] = path.position(j * dt);

        // 2. Boundary triples, exact.
        Eigen::Matrix3Xd ctrl(3, m + 3);
        setStartTriple(ctrl, dt, q[0], startVel, startAcc);
        setEndTriple(ctrl, dt, q[m], endVel);

        // Interior least squares: rows j = 1..m-1 of P_j + 4 P_{j+1} + P_{j+2} = 6 q_j.
        const int n = m - kMinFitIntervals;  // unknowns P_3..P_{m-1}
        if (n > 0)
        {
            Eigen::SparseMatrix<double> a(m - 1, n);
            Eigen::MatrixXd rhs(m - 1, 3);
            std::vector<Eigen::Triplet<double>> trip;
            const double coeff[3] = {1.0, 4.0, 1.0};
            for (int j = 1; j <= m - 1; ++j)
            {
                rhs.row(j - 1) = 6.0 * q[j].transpose();
                for (int c = 0; c < 3; ++c)
                {
                    const int idx = j + c;
                    if (idx >= 3 && idx <= m - 1)
                        trip.emplace_back(j - 1, idx - 3, coeff[c]);
                    else
                        rhs.row(j - 1) -= coeff[c] * ctrl.col(idx).transpose();
                }
            }
            a.setFromTriplets(trip.begin(), trip.end());
            const Eigen::SparseMatrix<double> ata = a.transpose() * a;
            Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(ata);
            if (solver.info() != Eigen::Success)
                throw InvalidInput("UniformBSpline::fit: interpolation system is singular");
            const Eigen::MatrixXd x = solver.solve(Eigen::MatrixXd(a.transpose() * rhs));
            ctrl.middleCols(3, n) = x.transpose();
        }
        if (waypointTimes)
            *waypointTimes = path.waypointTimes();
        return UniformBSpline(ctrl, dt);
    }
}  // namespace hire::trajectory
