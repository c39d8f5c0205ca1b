#ifndef HIRE_CORE_DYNAMIC_OBSTACLE_H
#define HIRE_CORE_DYNAMIC_OBSTACLE_H

#include <algorithm>
#include <vector>

#include "hire/core/Types.h"

namespace hire
{
    /// A moving obstacle (a person) as an onboard detector reports it: an axis-aligned box of
    /// the given size centred at position, moving at velocity. Paper IV-D / the authors': people
    /// are predicted at constant velocity over a short horizon. A person out of view is a
    /// reachable set instead: its box grows by spread per second since the stamp (at most
    /// maxGrowth on each side, per axis), so a turn at the end of its walk stays inside.
    struct DynamicObstacle
    {
        int id{-1};  ///< track id (stable over time for the same person), -1 if unknown
        Vec3 position{Vec3::Zero()};
        Vec3 velocity{Vec3::Zero()};
        Vec3 size{0.5, 0.5, 1.8};
        double stamp{0.0};  ///< time of the measurement (s)
        /// Growth of the half extents per second after stamp (m/s, each >= 0); zero for a person
        /// in view.
        Vec3 spread{Vec3::Zero()};
        /// Cap of that growth on each side, per axis (m, each >= 0).
        Vec3 maxGrowth{Vec3::Constant(kInfinity)};

        /// Centre predicted at time t (constant velocity from stamp).
        Vec3 predict(double t) const { return position + velocity * (t - stamp); }
        /// Half extents at time t (grown by spread since stamp, capped by maxGrowth).
        Vec3 halfExtentsAt(double t) const
        {
            const Vec3 growth = spread * std::max(0.0, t - stamp);
            return 0.5 * size + growth.cwiseMin(maxGrowth);
        }
        /// Box occupied at time t.
        Box3 boxAt(double t) const
        {
            const Vec3 c = predict(t), h = halfExtentsAt(t);
            return Box3(c - h, c + h);
        }
    };

    using DynamicObstacles = std::vector<DynamicObstacle>;
}  // namespace hire

#endif
