#include "hire/trajectory/TrapezoidPath.h"

#include <algorithm>
#include <cmath>

namespace hire::trajectory
{
    namespace
    {
        /// Segments shorter than this (m) are treated as repeated waypoints.
        constexpr double kMinSegmentLength = 1e-9;
        /// Turning angles below this (rad) count as straight (no corner speed cap).
        constexpr double kStraightAngle = 1e-9;
    }  // namespace

    void TrapezoidParams::validate() const
    {
        requireInRange(maxVel, 1e-9, 100.0, "TrapezoidParams::maxVel");
        if (!(maxAcc > 0.0))  // infinity is allowed
            throw InvalidInput("TrapezoidParams::maxAcc must be positive (or infinity), got " +
                               std::to_string(maxAcc));
        requireInRange(cornerDistance, 0.0, 100.0, "TrapezoidParams::cornerDistance");
    }

    namespace
    {
        /// The waypoints without zero-length segments, and for each input waypoint its vertex.
        std::vector<Vec3> uniqueVertices(const std::vector<Vec3> &waypoints,
                                         std::vector<std::size_t> &vertexOf)
        {
            std::vector<Vec3> verts{waypoints.front()};
            vertexOf.assign(waypoints.size(), 0);
            for (std::size_t i = 1; i < waypoints.size(); ++i)
            {
                if ((waypoints[i] - verts.back()).norm() > kMinSegmentLength)
                    verts.push_back(waypoints[i]);
                vertexOf[i] = verts.size() - 1;
            }
            return verts;
        }

        /// Speed at each vertex: the corner rule's cap, the start and end speeds, then forward
        /// and backward passes so that every segment can change speed at maxAcc.
        std::vector<double> vertexSpeeds(const std::vector<Vec3> &verts, const TrapezoidParams &p,
                                         double startSpeed, double endSpeed)
        {
            const double a = p.maxAcc, vmax = p.maxVel;
            const std::size_t nv = verts.size();
            std::vector<double> v(nv, vmax);
            for (std::size_t k = 1; k + 1 < nv; ++k)
            {
                const Vec3 din = (verts[k] - verts[k - 1]).normalized();
                const Vec3 dout = (verts[k + 1] - verts[k]).normalized();
                const double theta = std::acos(std::clamp(din.dot(dout), -1.0, 1.0));
                if (theta < kStraightAngle)
                    continue;
                if (p.cornerDistance <= 0.0 || theta >= kPi - kStraightAngle)
                {
                    v[k] = 0.0;
                    continue;
                }
                const double radius = p.cornerDistance / std::tan(0.5 * theta);
                v[k] = std::min(vmax, std::sqrt(a * radius));
            }
            v.front() = std::min(startSpeed, vmax);
            v.back() = std::min(endSpeed, vmax);
            for (std::size_t k = 0; k + 1 < nv; ++k)
            {
                const double len = (verts[k + 1] - verts[k]).norm();
                v[k + 1] = std::min(v[k + 1], std::sqrt(v[k] * v[k] + 2.0 * a * len));
            }
            for (std::size_t k = nv - 1; k > 0; --k)
            {
                const double len = (verts[k] - verts[k - 1]).norm();
                v[k - 1] = std::min(v[k - 1], std::sqrt(v[k] * v[k] + 2.0 * a * len));
            }
            return v;
        }
    }  // namespace

    TrapezoidPath::TrapezoidPath(const std::vector<Vec3> &waypoints, const TrapezoidParams &params,
                                 double startSpeed, double endSpeed)
        : params_(params)
    {
        params.validate();
        if (waypoints.size() < 2)
            throw InvalidInput("TrapezoidPath needs at least 2 waypoints, got " +
                               std::to_string(waypoints.size()));
        for (std::size_t i = 0; i < waypoints.size(); ++i)
            requireFinite(waypoints[i], "TrapezoidPath waypoint " + std::to_string(i));
        if (!(startSpeed >= 0.0 && std::isfinite(startSpeed)) ||
            !(endSpeed >= 0.0 && std::isfinite(endSpeed)))
            throw InvalidInput("TrapezoidPath start/end speed must be finite and >= 0");
        first_ = waypoints.front();
        last_ = waypoints.back();
        std::vector<std::size_t> vertexOf;
        const std::vector<Vec3> verts = uniqueVertices(waypoints, vertexOf);
        const std::vector<double> v = vertexSpeeds(verts, params, startSpeed, endSpeed);
        std::vector<double> vertexTimes(verts.size(), 0.0);
        for (std::size_t k = 0; k + 1 < verts.size(); ++k)
        {
            appendSegment(verts[k], verts[k + 1], v[k], v[k + 1]);
            vertexTimes[k + 1] = duration_;
        }
        for (std::size_t i = 0; i < waypoints.size(); ++i)
        {
            waypointTimes_.push_back(vertexTimes[vertexOf[i]]);
            waypointSpeeds_.push_back(v[vertexOf[i]]);
        }
    }

    void TrapezoidPath::appendSegment(const Vec3 &from, const Vec3 &to, double vStart, double vEnd)
    {
        const double a = params_.maxAcc, vmax = params_.maxVel;
        Segment s;
        s.start = from;
        s.length = (to - from).norm();
        s.direction = (to - from) / s.length;
        s.startTime = duration_;
        s.vStart = vStart;
        s.vEnd = vEnd;
        const double peak =
            std::sqrt((2.0 * a * s.length + s.vStart * s.vStart + s.vEnd * s.vEnd) / 2.0);
        s.vPeak = std::max({std::min(vmax, peak), s.vStart, s.vEnd});
        s.tAcc = (s.vPeak - s.vStart) / a;
        s.tDec = (s.vPeak - s.vEnd) / a;
        const double dAcc = (s.vPeak * s.vPeak - s.vStart * s.vStart) / (2.0 * a);
        const double dDec = (s.vPeak * s.vPeak - s.vEnd * s.vEnd) / (2.0 * a);
        s.tCruise = std::max(0.0, s.length - dAcc - dDec) / s.vPeak;
        duration_ += s.tAcc + s.tCruise + s.tDec;
        length_ += s.length;
        segments_.push_back(s);
    }

    std::size_t TrapezoidPath::segmentAt(double t) const
    {
        const auto it =
            std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double x, const Segment &s) { return x < s.startTime; });
        return it == segments_.begin() ? 0 : static_cast<std::size_t>(it - segments_.begin() - 1);
    }

    TrapezoidPath::Local TrapezoidPath::localState(const Segment &seg, double tau) const
    {
        const double a = params_.maxAcc;
        if (tau < seg.tAcc)
            return {seg.vStart * tau + 0.5 * a * tau * tau, seg.vStart + a * tau, a};
        const double dAcc = seg.vStart * seg.tAcc + 0.5 * (seg.vPeak - seg.vStart) * seg.tAcc;
        if (tau < seg.tAcc + seg.tCruise)
            return {dAcc + seg.vPeak * (tau - seg.tAcc), seg.vPeak, 0.0};
        const double td = std::min(tau - seg.tAcc - seg.tCruise, seg.tDec);
        if (!(td > 0.0))  // also covers maxAcc = infinity, where the phase has zero length
            return {dAcc + seg.vPeak * seg.tCruise, seg.vPeak, 0.0};
        const double s = dAcc + seg.vPeak * seg.tCruise + seg.vPeak * td - 0.5 * a * td * td;
        return {std::min(s, seg.length), seg.vPeak - a * td, td < seg.tDec ? -a : 0.0};
    }

    Vec3 TrapezoidPath::position(double t) const
    {
        if (segments_.empty() || !(t > 0.0))
            return first_;
        if (t >= duration_)
            return last_;
        const Segment &seg = segments_[segmentAt(t)];
        return seg.start + seg.direction * localState(seg, t - seg.startTime).s;
    }

    Vec3 TrapezoidPath::velocity(double t) const
    {
        if (segments_.empty())
            return Vec3::Zero();
        t = std::clamp(t, 0.0, duration_);
        const Segment &seg = segments_[segmentAt(t)];
        return seg.direction * localState(seg, t - seg.startTime).v;
    }

    Vec3 TrapezoidPath::acceleration(double t) const
    {
        if (segments_.empty() || !(t >= 0.0) || t >= duration_)
            return Vec3::Zero();
        const Segment &seg = segments_[segmentAt(t)];
        return seg.direction * localState(seg, t - seg.startTime).a;
    }
}  // namespace hire::trajectory
