#include "hire/sim/CollisionMonitor.h"

#include <algorithm>
#include <cmath>

#include "hire/sim/GeometryQueries.h"

namespace hire::sim
{
    const ParamTable<CollisionMonitorParams> &CollisionMonitorParams::table()
    {
        using P = CollisionMonitorParams;
        static const ParamTable<P> t = ParamTable<P>().real(
            "static_clearance_horizon", &P::staticClearanceHorizon, ParamRange::openClosed(0, 100),
            "collision monitor staticClearanceHorizon",
            "static clearance is computed exactly up to this distance (m)");
        return t;
    }

    void CollisionMonitorParams::validate() const
    {
        table().check(*this);
    }

    CollisionMonitor::CollisionMonitor(const CollisionMonitorParams &params) : params_(params)
    {
        params_.validate();
    }

    void CollisionMonitor::reset()
    {
        const CollisionMonitorParams p = params_;
        *this = CollisionMonitor(p);
    }

    int CollisionMonitor::count(CollisionEvent::Kind kind) const
    {
        return int(std::count_if(events_.begin(), events_.end(),
                                 [kind](const CollisionEvent &e) { return e.kind == kind; }));
    }

    void CollisionMonitor::check(const World &world, double t, const Vec3 &position,
                                 const Vec3 &robotHalfExtents, const Vec3 &velocity)
    {
        if (!std::isfinite(t))
            throw InvalidInput("collision monitor: time must be finite");
        requireFinite(position, "collision monitor robot position");
        requireFinite(robotHalfExtents, "collision monitor robot half extents");
        requireFinite(velocity, "collision monitor robot velocity");
        if (!(robotHalfExtents.array() >= 0.0).all())
            throw InvalidInput("collision monitor robot half extents must be non-negative");
        const Box3 robot(position - robotHalfExtents, position + robotHalfExtents);

        // Compute everything first so that a throw leaves the counters unchanged.
        const bool inStatic = world.collidesStatic(position, robotHalfExtents, t);
        const double clearStatic = inStatic ? 0.0
                                            : world.distanceStatic(position, robotHalfExtents, t,
                                                                   params_.staticClearanceHorizon);
        bool inDynamic = false;
        double clearDynamic = kInfinity;
        for (const Person &p : world.people)
        {
            const Box3 box = p.boxAt(t);
            inDynamic = inDynamic || geom::overlaps(robot, box);
            clearDynamic = std::min(clearDynamic, geom::distance(robot, box));
        }

        using Kind = CollisionEvent::Kind;
        if (inStatic && !inStatic_)
            events_.push_back(CollisionEvent{t, Kind::Static, position, velocity});
        if (inDynamic && !inDynamic_)
            events_.push_back(CollisionEvent{t, Kind::Dynamic, position, velocity});
        inStatic_ = inStatic;
        inDynamic_ = inDynamic;
        lastStatic_ = clearStatic;
        lastDynamic_ = clearDynamic;
        minStatic_ = std::min(minStatic_, clearStatic);
        minDynamic_ = std::min(minDynamic_, clearDynamic);
        ++checks_;
    }
}  // namespace hire::sim
