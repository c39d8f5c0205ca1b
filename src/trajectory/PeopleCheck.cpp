#include "hire/trajectory/PeopleCheck.h"

#include <algorithm>
#include <cmath>

namespace hire::trajectory
{
    const ParamTable<PredictionParams> &PredictionParams::table()
    {
        using P = PredictionParams;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("prediction_horizon", &P::horizon, ParamRange::openClosed(0.0, 60.0),
                      "PredictionParams::horizon",
                      "constant-velocity prediction horizon of people (s)")
                .flag("hold_beyond_horizon", &P::holdBeyondHorizon,
                      "PredictionParams::holdBeyondHorizon",
                      "beyond the horizon keep a person at its last prediction (else ignore it)");
        return t;
    }

    void PredictionParams::validate() const
    {
        table().check(*this);
    }

    const ParamTable<PeopleCheckParams> &PeopleCheckParams::table()
    {
        using P = PeopleCheckParams;
        static const ParamTable<P> t =
            ParamTable<P>()
                .vec3("robot_half_extents", &P::robotHalfExtents, ParamRange::openClosed(0.0, 10.0),
                      "PeopleCheckParams::robotHalfExtents",
                      "robot box half extents in the people check (m)")
                .real("margin", &P::margin, ParamRange::closed(0.0, 10.0),
                      "PeopleCheckParams::margin", "required gap between robot and person box (m)")
                .real("check_interval", &P::checkInterval, ParamRange::openClosed(0.0, 1.0),
                      "PeopleCheckParams::checkInterval",
                      "sampling interval along the trajectory (s)")
                .include(PredictionParams::table(), &P::prediction);
        return t;
    }

    void PeopleCheckParams::validate() const
    {
        table().check(*this);
    }

    void validateObstacles(const DynamicObstacles &people)
    {
        for (std::size_t i = 0; i < people.size(); ++i)
        {
            const DynamicObstacle &o = people[i];
            const std::string name = "dynamic obstacle " + std::to_string(i);
            requireFinite(o.position, name + " position");
            requireFinite(o.velocity, name + " velocity");
            requireFinite(o.size, name + " size");
            if (!std::isfinite(o.stamp))
                throw InvalidInput(name + " stamp must be finite");
            if (!(o.size.minCoeff() > 0.0))
                throw InvalidInput(name + " size must be positive in every axis");
            requireFinite(o.spread, name + " spread");
            if (!(o.spread.minCoeff() >= 0.0) || !(o.maxGrowth.array() >= 0.0).all())
                throw InvalidInput(name + " spread and max growth must not be negative");
        }
    }

    double predictionAge(const DynamicObstacle &o, double t, const PredictionParams &p)
    {
        const double age = std::max(0.0, t - o.stamp);
        if (age <= p.horizon)
            return age;
        return p.holdBeyondHorizon ? p.horizon : -1.0;
    }

    double signedDistanceToBox(const Vec3 &p, const Vec3 &centre, const Vec3 &halfExtents,
                               Vec3 *grad)
    {
        const Vec3 rel = p - centre;
        const Vec3 sign = rel.unaryExpr([](double x) { return x < 0.0 ? -1.0 : 1.0; });
        const Vec3 q = rel.cwiseAbs() - halfExtents;  // per-axis excess over the faces
        const Vec3 outside = q.cwiseMax(0.0);
        const double outNorm = outside.norm();
        if (outNorm > 0.0)
        {
            if (grad)
                *grad = outside.cwiseProduct(sign) / outNorm;
            return outNorm;
        }
        int axis = 0;
        const double inside = q.maxCoeff(&axis);  // <= 0: depth to the nearest face
        if (grad)
        {
            *grad = Vec3::Zero();
            (*grad)[axis] = sign[axis];
        }
        return inside;
    }

    double signedDistanceToCylinder(const Vec3 &p, const Vec3 &centre, double radius,
                                    double halfHeight, Vec3 *grad)
    {
        const Vec3 rel = p - centre;
        const double rho = rel.head<2>().norm();
        const Vec3 radial = rho > 0.0 ? Vec3(rel.x() / rho, rel.y() / rho, 0.0) : Vec3::UnitX();
        const Vec3 vertical(0.0, 0.0, rel.z() < 0.0 ? -1.0 : 1.0);
        const double dr = rho - radius, dz = std::abs(rel.z()) - halfHeight;
        if (dr > 0.0 && dz > 0.0)  // beyond the rim
        {
            const double d = std::hypot(dr, dz);
            if (grad)
                *grad = (dr * radial + dz * vertical) / d;
            return d;
        }
        if (grad)
            *grad = dr >= dz ? radial : vertical;
        return std::max(dr, dz);
    }

    bool checkAgainstPeople(const UniformBSpline &spline, double startTime,
                            const DynamicObstacles &people, const PeopleCheckParams &params,
                            double fromTime, PeopleConflict *conflict, double *minGap)
    {
        if (spline.empty())
            throw InvalidInput("checkAgainstPeople: empty spline");
        return checkAgainstPeople([&spline](double s) { return spline.position(s); },
                                  spline.duration(), startTime, people, params, fromTime, conflict,
                                  minGap);
    }

    bool checkAgainstPeople(const PositionAt &position, double duration, double startTime,
                            const DynamicObstacles &people, const PeopleCheckParams &params,
                            double fromTime, PeopleConflict *conflict, double *minGap)
    {
        params.validate();
        validateObstacles(people);
        if (!std::isfinite(startTime) || std::isnan(fromTime) || !std::isfinite(duration))
            throw InvalidInput(
                "checkAgainstPeople: start time, duration and from time must be finite");

        double best = kInfinity;
        const double end = std::max(0.0, duration);
        const double begin = std::clamp(fromTime, 0.0, end);
        const int steps = static_cast<int>(std::ceil((end - begin) / params.checkInterval));
        bool clear = true;
        for (int k = 0; k <= steps && (clear || minGap); ++k)
        {
            const double s = std::min(end, begin + k * params.checkInterval);
            const Vec3 p = position(s);
            for (std::size_t i = 0; i < people.size(); ++i)
            {
                const DynamicObstacle &o = people[i];
                const double tau = predictionAge(o, startTime + s, params.prediction);
                if (tau < 0.0)
                    continue;
                const Vec3 c = o.position + o.velocity * tau;
                const double gap = signedDistanceToBox(
                    p, c, o.halfExtentsAt(startTime + s) + params.robotHalfExtents);
                best = std::min(best, gap);
                if (gap < params.margin && clear)
                {
                    if (conflict)
                        *conflict = PeopleConflict{s, o.id, i, gap};
                    clear = false;
                    if (!minGap)
                        break;
                }
            }
        }
        if (minGap)
            *minGap = best;
        return clear;
    }
}  // namespace hire::trajectory
