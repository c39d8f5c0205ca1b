// OctoMap's 3-D DDA (Amanatides & Woo), as OcTreeBaseImpl::computeRayKeys() runs it, with the
// same float/double arithmetic so that it visits exactly the same voxels, but calling a visitor
// per voxel instead of filling a KeyRay: insertion then stamps its dense grid directly.
#ifndef HIRE_SRC_MAP_RAY_TRACE_H
#define HIRE_SRC_MAP_RAY_TRACE_H

#include <octomap/OcTree.h>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace hire::grid
{
    /// Marks "outside the dense grid" in place of a linear index.
    constexpr std::size_t kOutsideGrid = std::numeric_limits<std::size_t>::max();

    /// True when p lies inside the tree's addressable cube (checked before OctoMap converts it
    /// to a key: its (int) cast of far-away coordinates would overflow).
    inline bool withinTree(const octomap::OcTree &tree, const octomap::point3d &p)
    {
        const double limit = 32768.0 * tree.getResolution();
        return std::fabs(p.x()) < limit && std::fabs(p.y()) < limit && std::fabs(p.z()) < limit;
    }

    /// A dense grid of size cells whose cell 0 has octree key originKey, x fastest.
    struct GridFrame
    {
        Eigen::Vector3i originKey;
        Eigen::Vector3i size;
    };

    /// Visits the voxels from origin up to, not including, the voxel of end: the cells that
    /// computeRayKeys(origin, end, ray) would list, in the same order, as visit(key, lin) with
    /// lin the cell's linear index in g (kOutsideGrid outside it). With gridOnly, only the cells
    /// inside g are visited and the walk ends where the ray leaves g (a line enters a box at
    /// most once). Returns false, visiting nothing, when either point is outside the tree, like
    /// computeRayKeys.
    template <class Visit>
    bool traceRay(const octomap::OcTree &tree, const octomap::point3d &origin,
                  const octomap::point3d &end, const GridFrame &g, Visit &&visit,
                  bool gridOnly = false)
    {
        octomap::OcTreeKey kOrigin, kEnd;
        if (!withinTree(tree, origin) || !withinTree(tree, end) ||
            !tree.coordToKeyChecked(origin, kOrigin) || !tree.coordToKeyChecked(end, kEnd))
            return false;
        if (kOrigin == kEnd)
            return true;
        // grid index tracked along the ray (x fastest): lin stays linear in the index even
        // outside the grid, where it is not used
        const long long stride[3] = {1, g.size.x(), (long long)g.size.x() * g.size.y()};
        int idx[3];
        long long lin = 0;
        for (unsigned i = 0; i < 3; ++i)
        {
            idx[i] = int(kOrigin[i]) - g.originKey[i];
            lin += idx[i] * stride[i];
        }
        auto inside = [&]()
        {
            return unsigned(idx[0]) < unsigned(g.size.x()) &&
                   unsigned(idx[1]) < unsigned(g.size.y()) &&
                   unsigned(idx[2]) < unsigned(g.size.z());
        };
        bool entered = inside();
        if (entered || !gridOnly)
            visit(kOrigin, entered ? std::size_t(lin) : kOutsideGrid);

        // octomath: norm() is sqrt of a float sum of squares; normalising divides in float
        octomap::point3d direction = end - origin;
        const float length = float(direction.norm());
        direction /= length;

        const double res = tree.getResolution();
        int step[3];
        double tMax[3], tDelta[3];
        octomap::OcTreeKey key = kOrigin;
        for (unsigned i = 0; i < 3; ++i)
        {
            step[i] = direction(i) > 0.0f ? 1 : (direction(i) < 0.0f ? -1 : 0);
            if (step[i] != 0)
            {
                double border = tree.keyToCoord(key[i]);
                border += float(step[i] * res * 0.5);
                tMax[i] = (border - origin(i)) / direction(i);
                tDelta[i] = res / std::fabs(direction(i));
            }
            else
            {
                tMax[i] = std::numeric_limits<double>::max();
                tDelta[i] = std::numeric_limits<double>::max();
            }
        }
        for (;;)
        {
            unsigned dim;
            if (tMax[0] < tMax[1])
                dim = tMax[0] < tMax[2] ? 0 : 2;
            else
                dim = tMax[1] < tMax[2] ? 1 : 2;
            key[dim] = octomap::key_type(key[dim] + step[dim]);
            idx[dim] += step[dim];
            lin += step[dim] * stride[dim];
            tMax[dim] += tDelta[dim];
            if (key == kEnd)
                return true;
            // stop where accumulated rounding would carry the ray past its end voxel
            if (std::min(std::min(tMax[0], tMax[1]), tMax[2]) > length)
                return true;
            const bool in = inside();
            if (gridOnly && !in)
            {
                if (entered)
                    return true;
                continue;
            }
            entered = entered || in;
            visit(key, in ? std::size_t(lin) : kOutsideGrid);
        }
    }
}  // namespace hire::grid

#endif
