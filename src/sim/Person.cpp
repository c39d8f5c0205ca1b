// Walking people of the simulator: the authors' libobstaclePathPlugin.so behaviour (a box that
// walks back and forth along its waypoints at constant speed, the authors' worlds: 0.5 m/s), and
// the perfect-perception detector output World::peopleAt that feeds paper IV-D's prediction.

#include <cmath>

#include "hire/sim/World.h"

namespace hire::sim
{
    namespace
    {
        /// Where a person is on its polyline: the segment it walks on, the fraction along it and
        /// the walking direction (+1 towards the last waypoint, -1 back).
        struct PathPoint
        {
            std::size_t segment{0};
            double fraction{0.0};
            double direction{1.0};
        };

        /// Ping-pong parametrisation: arc length s = speed * t folded into [0, L] with period 2L.
        PathPoint locate(const Person &p, double t)
        {
            if (!std::isfinite(t))
                throw InvalidInput("person '" + p.name + "': time must be finite");
            PathPoint at;
            const double length = polylineLength(p.waypoints);
            if (p.waypoints.size() < 2 || length <= 0.0 || p.speed <= 0.0 || t <= 0.0)
                return at;
            double s = std::fmod(p.speed * t, 2.0 * length);
            if (s > length)
            {
                s = 2.0 * length - s;
                at.direction = -1.0;
            }
            for (std::size_t i = 1; i < p.waypoints.size(); ++i)
            {
                const double segment = (p.waypoints[i] - p.waypoints[i - 1]).norm();
                const bool last = i + 1 == p.waypoints.size();
                if (segment <= 0.0 && !last)
                    continue;  // repeated waypoint: nothing to walk
                if (s <= segment || last)
                {
                    at.segment = i - 1;
                    at.fraction = segment > 0.0 ? std::min(1.0, s / segment) : 0.0;
                    return at;
                }
                s -= segment;
            }
            return at;
        }
    }  // namespace

    Vec3 Person::positionAt(double t) const
    {
        if (waypoints.empty())
            throw InvalidInput("person '" + name + "' has no waypoints");
        Vec3 ground = waypoints.front();
        if (waypoints.size() >= 2)
        {
            const PathPoint at = locate(*this, t);
            const Vec3 &a = waypoints[at.segment];
            const Vec3 &b = waypoints[at.segment + 1];
            ground = a + at.fraction * (b - a);
        }
        else if (!std::isfinite(t))
            throw InvalidInput("person '" + name + "': time must be finite");
        return ground + Vec3(0.0, 0.0, 0.5 * size.z());
    }

    Vec3 Person::velocityAt(double t) const
    {
        if (waypoints.empty())
            throw InvalidInput("person '" + name + "' has no waypoints");
        if (waypoints.size() < 2)
        {
            if (!std::isfinite(t))
                throw InvalidInput("person '" + name + "': time must be finite");
            return Vec3::Zero();
        }
        const PathPoint at = locate(*this, t);
        const Vec3 d = waypoints[at.segment + 1] - waypoints[at.segment];
        const double n = d.norm();
        if (n <= 0.0 || speed <= 0.0 || t < 0.0)
            return Vec3::Zero();
        return at.direction * speed / n * d;
    }

    Box3 Person::boxAt(double t) const
    {
        const Vec3 c = positionAt(t);
        return Box3(c - 0.5 * size, c + 0.5 * size);
    }

    DynamicObstacles World::peopleAt(double t) const
    {
        DynamicObstacles out;
        out.reserve(people.size());
        for (std::size_t i = 0; i < people.size(); ++i)
        {
            DynamicObstacle o;
            o.id = int(i);
            o.position = people[i].positionAt(t);
            o.velocity = people[i].velocityAt(t);
            o.size = people[i].size;
            o.stamp = t;
            out.push_back(o);
        }
        return out;
    }
}  // namespace hire::sim
