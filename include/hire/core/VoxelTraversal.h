#ifndef HIRE_CORE_VOXEL_TRAVERSAL_H
#define HIRE_CORE_VOXEL_TRAVERSAL_H

#include <cmath>
#include <cstdlib>

#include "hire/core/Types.h"

namespace hire
{
    /**
     * The voxels of a grid of `size` voxels (integer coordinates, edge 1) that a ray from the
     * centre of voxel `from` along the unit direction d passes, in order (Amanatides & Woo's
     * traversal): visit(v) is called for `from`, then for each voxel the ray enters within
     * `reach` voxel edges of the start, until visit returns false or the ray leaves the grid.
     * Where the ray crosses an edge or a corner exactly it steps one axis at a time (z before y
     * before x on ties), so the voxels visited are 6-connected. `from` must lie in the grid.
     * The map's insertion keeps its own traversal (OctoMap's, to the same float arithmetic).
     */
    template <typename Visit>
    void traverseVoxels(const Eigen::Vector3i &from, const Vec3 &d, double reach,
                        const Eigen::Vector3i &size, Visit &&visit)
    {
        Eigen::Vector3i v = from, step;
        Vec3 tMax, tDelta;
        for (int k = 0; k < 3; ++k)
        {
            step[k] = d[k] > 0 ? 1 : -1;
            const double a = std::abs(d[k]);
            tDelta[k] = a > 1e-12 ? 1.0 / a : HUGE_VAL;
            tMax[k] = 0.5 * tDelta[k];  // from the voxel's centre to its face
        }
        if (!visit(v))
            return;
        while (true)
        {
            const int k =
                tMax.x() < tMax.y() ? (tMax.x() < tMax.z() ? 0 : 2) : (tMax.y() < tMax.z() ? 1 : 2);
            if (tMax[k] > reach)
                return;
            v[k] += step[k];
            if (v[k] < 0 || v[k] >= size[k])
                return;
            tMax[k] += tDelta[k];
            if (!visit(v))
                return;
        }
    }

    /// True when every voxel the segment between the centres of voxels a and b passes
    /// (traverseVoxels from a towards b, a and b included) is clear(v). a and b must lie in the
    /// grid of `size` voxels.
    template <typename Clear>
    bool segmentClear(const Eigen::Vector3i &a, const Eigen::Vector3i &b,
                      const Eigen::Vector3i &size, Clear &&clear)
    {
        const Vec3 delta = (b - a).cast<double>();
        const double length = delta.norm();
        if (length == 0.0)
            return clear(a);
        bool ok = true;
        traverseVoxels(a, delta / length, length, size,
                       [&](const Eigen::Vector3i &v)
                       {
                           ok = clear(v);
                           return ok && v != b;
                       });
        return ok;
    }
}  // namespace hire

#endif
