#ifndef HIRE_MAP_DYNAMIC_OBSTACLE_H
#define HIRE_MAP_DYNAMIC_OBSTACLE_H

#include <vector>

#include "hire/map/Types.h"

namespace hire
{
    /// A moving obstacle (a person) as an onboard detector reports it: an axis-aligned box of
    /// the given size centred at position, moving at velocity. Paper IV-D / DESIGN.md §4: people
    /// are predicted at constant velocity over a short horizon.
    struct DynamicObstacle
    {
        int id{-1};  ///< track id (stable over time for the same person), -1 if unknown
        Vec3 position{Vec3::Zero()};
        Vec3 velocity{Vec3::Zero()};
        Vec3 size{0.5, 0.5, 1.8};
        double stamp{0.0};  ///< time of the measurement (s)

        /// Centre predicted at time t (constant velocity from stamp).
        Vec3 predict(double t) const { return position + velocity * (t - stamp); }
        /// Box occupied at time t.
        Box3 boxAt(double t) const
        {
            const Vec3 c = predict(t);
            return Box3(c - 0.5 * size, c + 0.5 * size);
        }
    };

    using DynamicObstacles = std::vector<DynamicObstacle>;
}  // namespace hire

#endif
