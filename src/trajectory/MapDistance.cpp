#include "hire/trajectory/MapDistance.h"

#include <cmath>

namespace hire::trajectory
{
    DistanceFunction mapDistanceFunction(const OccupancyMap &map)
    {
        const OccupancyMap *m = &map;
        return [m](const Vec3 &p, Vec3 *grad)
        {
            requireFinite(p, "distance query point");
            const double res = m->resolution();
            const Vec3 u = p / res - Vec3::Constant(0.5);  // in voxel-centre units
            const Vec3 base = u.array().floor();
            const Vec3 f = u - base;
            double d = 0.0;
            Vec3 g = Vec3::Zero();
            for (int c = 0; c < 8; ++c)
            {
                const Eigen::Vector3i bit((c >> 0) & 1, (c >> 1) & 1, (c >> 2) & 1);
                const Vec3 corner = (base + bit.cast<double>() + Vec3::Constant(0.5)) * res;
                const double dc = m->distance(corner);
                Vec3 w, dw;  // per-axis weight and its derivative w.r.t. f
                for (int a = 0; a < 3; ++a)
                {
                    w[a] = bit[a] ? f[a] : 1.0 - f[a];
                    dw[a] = bit[a] ? 1.0 : -1.0;
                }
                d += w.prod() * dc;
                g.x() += dw.x() * w.y() * w.z() * dc;
                g.y() += w.x() * dw.y() * w.z() * dc;
                g.z() += w.x() * w.y() * dw.z() * dc;
            }
            if (grad)
                *grad = g / res;
            return d - 0.5 * res;  // centre-to-centre -> clearance from the voxel's face
        };
    }
}  // namespace hire::trajectory
