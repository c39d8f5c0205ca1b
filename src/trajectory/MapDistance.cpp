#include "hire/trajectory/MapDistance.h"

#include <cmath>

#include "hire/core/Types.h"
#include "hire/trajectory/PeopleCheck.h"

namespace hire::trajectory
{
    DistanceFunction mapDistanceFunction(const OccupancyMap &map)
    {
        const OccupancyMap *m = &map;
        return [m](const Vec3 &p, Vec3 *grad)
        {
            const double res = m->resolution();
            // Distances at the 8 surrounding voxel centres, c[ix][iy][iz], and p's place among
            // them (OccupancyMap::distanceStencil).
            double c[2][2][2];
            Vec3 f;
            m->distanceStencil(p, c, f);
            const double wx[2] = {1.0 - f.x(), f.x()}, wy[2] = {1.0 - f.y(), f.y()};
            const double wz[2] = {1.0 - f.z(), f.z()};
            double d = 0.0;
            Vec3 g = Vec3::Zero();
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b)
                {
                    d += wx[a] * wy[b] * (wz[0] * c[a][b][0] + wz[1] * c[a][b][1]);
                    g.x() += wy[a] * wz[b] * (c[1][a][b] - c[0][a][b]);
                    g.y() += wx[a] * wz[b] * (c[a][1][b] - c[a][0][b]);
                    g.z() += wx[a] * wy[b] * (c[a][b][1] - c[a][b][0]);
                }
            if (grad)
                *grad = g / res;
            return d - 0.5 * res;  // centre-to-centre -> clearance from the voxel's face
        };
    }

    DistanceFunction boundedDistanceFunction(DistanceFunction distance, const Box3 &bounds,
                                             double boundMargin)
    {
        if (!distance)
            throw InvalidInput("boundedDistanceFunction: empty distance function");
        if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite())
            throw InvalidInput("boundedDistanceFunction: bounds must be a finite, non-empty box");
        if (!(boundMargin >= 0.0) || !std::isfinite(boundMargin))
            throw InvalidInput("boundedDistanceFunction: bound margin must be finite and >= 0");
        return [distance = std::move(distance), bounds, boundMargin](const Vec3 &p, Vec3 *grad)
        {
            const double d = distance(p, grad);
            // Inside the bounds: the depth to the nearest face (positive inside).
            Vec3 g;
            const double s = -signedDistanceToBox(p, bounds.center(), 0.5 * bounds.sizes(), &g);
            if (s + boundMargin >= d)
                return d;
            if (grad)
                *grad = -g;
            return s + boundMargin;
        };
    }
}  // namespace hire::trajectory
