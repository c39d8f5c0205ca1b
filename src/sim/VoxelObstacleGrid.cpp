#include "hire/sim/VoxelObstacleGrid.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hire::sim
{
    namespace
    {
        constexpr long kWordBits = 64;
        /// octomap's key of world cell index 0 (tree_max_val for the 16-level tree).
        constexpr long kKeyOrigin = 32768;

        inline double gap(double aMin, double aMax, double bMin, double bMax)
        {
            return std::max({0.0, aMin - bMax, bMin - aMax});
        }
    }  // namespace

    VoxelObstacleGrid::VoxelObstacleGrid(const octomap::OcTree &tree, bool unknownIsObstacle,
                                         std::size_t maxCells)
        : res_(tree.getResolution()),
          invRes_(1.0 / tree.getResolution()),
          unknownIsObstacle_(unknownIsObstacle)
    {
        const unsigned depth = tree.getTreeDepth();
        Index lo{{std::numeric_limits<long>::max(), std::numeric_limits<long>::max(),
                  std::numeric_limits<long>::max()}};
        Index hi{{std::numeric_limits<long>::min(), std::numeric_limits<long>::min(),
                  std::numeric_limits<long>::min()}};
        bool any = false;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            const octomap::OcTreeKey k = it.getIndexKey();
            const long size = 1L << (depth - it.getDepth());
            for (int i = 0; i < 3; ++i)
            {
                lo[i] = std::min(lo[i], long(k[i]));
                hi[i] = std::max(hi[i], long(k[i]) + size - 1);
            }
            any = true;
        }
        if (!any)
            return;
        std::size_t cells = 1;
        for (int i = 0; i < 3; ++i)
        {
            dims_[i] = hi[i] - lo[i] + 1;
            offset_[i] = lo[i] - kKeyOrigin;
            cells *= std::size_t(dims_[i]);
        }
        if (cells > maxCells)
            throw InvalidInput("ground-truth octree spans " + std::to_string(cells) +
                               " voxels, more than the limit of " + std::to_string(maxCells));
        rowWords_ = std::size_t((dims_[0] + kWordBits - 1) / kWordBits);
        bits_.assign(rowWords_ * std::size_t(dims_[1] * dims_[2]),
                     unknownIsObstacle ? ~std::uint64_t(0) : std::uint64_t(0));
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            const octomap::OcTreeKey k = it.getIndexKey();
            const long size = 1L << (depth - it.getDepth());
            const bool occ = tree.isNodeOccupied(*it);
            const long x0 = long(k[0]) - lo[0], y0 = long(k[1]) - lo[1], z0 = long(k[2]) - lo[2];
            for (long z = z0; z < z0 + size; ++z)
                for (long y = y0; y < y0 + size; ++y)
                {
                    std::uint64_t *row = &bits_[(std::size_t(z) * dims_[1] + y) * rowWords_];
                    for (long x = x0; x < x0 + size; ++x)
                    {
                        const std::uint64_t m = std::uint64_t(1) << (x % kWordBits);
                        row[x / kWordBits] =
                            occ ? (row[x / kWordBits] | m) : (row[x / kWordBits] & ~m);
                    }
                }
        }
    }

    Box3 VoxelObstacleGrid::extent() const
    {
        if (bits_.empty())
            return Box3();
        Vec3 lo, hi;
        for (int i = 0; i < 3; ++i)
        {
            lo[i] = double(offset_[i]) * res_;
            hi[i] = double(offset_[i] + dims_[i]) * res_;
        }
        return Box3(lo, hi);
    }

    std::size_t VoxelObstacleGrid::obstacleCount() const
    {
        std::size_t n = 0;
        for (long z = 0; z < dims_[2]; ++z)
            for (long y = 0; y < dims_[1]; ++y)
                forEachSetBit(y, z, 0, dims_[0] - 1, [&](long) { ++n; });
        return n;
    }

    bool VoxelObstacleGrid::inside(const Index &c) const
    {
        return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < dims_[0] && c[1] < dims_[1] &&
               c[2] < dims_[2];
    }

    bool VoxelObstacleGrid::bit(const Index &c) const
    {
        const std::size_t w = (std::size_t(c[2]) * dims_[1] + c[1]) * rowWords_ + c[0] / kWordBits;
        return (bits_[w] >> (c[0] % kWordBits)) & 1u;
    }

    bool VoxelObstacleGrid::cellObstacle(const Index &c) const
    {
        return inside(c) ? bit(c) : unknownIsObstacle_;
    }

    bool VoxelObstacleGrid::isObstacle(const Vec3 &p) const
    {
        Index c;
        for (int i = 0; i < 3; ++i)
            c[i] = long(std::floor(p[i] * invRes_)) - offset_[i];
        return cellObstacle(c);
    }

    void VoxelObstacleGrid::cellRange(const Vec3 &min, const Vec3 &max, Index &lo, Index &hi) const
    {
        for (int i = 0; i < 3; ++i)
        {
            const double l = std::floor(min[i] * invRes_) - double(offset_[i]);
            const double h = std::ceil(max[i] * invRes_) - 1.0 - double(offset_[i]);
            lo[i] = long(std::clamp(l, -1.0, double(dims_[i])));
            hi[i] = long(std::clamp(h, -1.0, double(dims_[i])));
        }
    }

    template <typename F>
    void VoxelObstacleGrid::forEachSetBit(long y, long z, long x0, long x1, F &&f) const
    {
        const std::uint64_t *row = &bits_[(std::size_t(z) * dims_[1] + y) * rowWords_];
        for (long w = x0 / kWordBits; w <= x1 / kWordBits; ++w)
        {
            std::uint64_t word = row[w];
            const long base = w * kWordBits;
            if (base < x0)
                word &= ~std::uint64_t(0) << (x0 - base);
            if (x1 - base < kWordBits - 1)
                word &= ~std::uint64_t(0) >> (kWordBits - 1 - (x1 - base));
            while (word)
            {
                const int b = __builtin_ctzll(word);
                f(base + b);
                word &= word - 1;
            }
        }
    }

    bool VoxelObstacleGrid::overlaps(const Box3 &box) const
    {
        Index lo, hi;
        cellRange(box.min(), box.max(), lo, hi);
        for (int i = 0; i < 3; ++i)
        {
            if (hi[i] < lo[i])
                return false;
            if ((lo[i] < 0 || hi[i] >= dims_[i]) && unknownIsObstacle_)
                return true;
            lo[i] = std::max(lo[i], 0L);
            hi[i] = std::min(hi[i], dims_[i] - 1);
            if (hi[i] < lo[i])
                return false;
        }
        bool hit = false;
        for (long z = lo[2]; z <= hi[2] && !hit; ++z)
            for (long y = lo[1]; y <= hi[1] && !hit; ++y)
                forEachSetBit(y, z, lo[0], hi[0], [&](long) { hit = true; });
        return hit;
    }

    double VoxelObstacleGrid::raycast(const Vec3 &origin, const Vec3 &unitDir,
                                      double maxRange) const
    {
        Vec3 g;  // origin in continuous cell coordinates
        Index c;
        for (int i = 0; i < 3; ++i)
        {
            g[i] = origin[i] * invRes_ - double(offset_[i]);
            c[i] = long(std::floor(g[i]));
        }
        double t = 0.0;
        if (!inside(c))
        {
            if (unknownIsObstacle_)
                return 0.0;
            // Clip the ray to the grid box [0, dims] and start at its entry.
            double tEnter = 0.0, tExit = kInfinity;
            for (int i = 0; i < 3; ++i)
            {
                const double d = unitDir[i] * invRes_;
                if (d == 0.0)
                {
                    if (g[i] < 0.0 || g[i] >= double(dims_[i]))
                        return kInfinity;
                    continue;
                }
                double t1 = (0.0 - g[i]) / d, t2 = (double(dims_[i]) - g[i]) / d;
                if (t1 > t2)
                    std::swap(t1, t2);
                tEnter = std::max(tEnter, t1);
                tExit = std::min(tExit, t2);
            }
            if (tEnter >= tExit || tEnter > maxRange)
                return kInfinity;
            t = tEnter;
            for (int i = 0; i < 3; ++i)
                c[i] =
                    std::clamp(long(std::floor(g[i] + unitDir[i] * invRes_ * t)), 0L, dims_[i] - 1);
        }
        std::array<double, 3> tMax, tDelta;
        std::array<long, 3> step;
        for (int i = 0; i < 3; ++i)
        {
            const double d = unitDir[i] * invRes_;
            if (d > 0.0)
            {
                step[i] = 1;
                tMax[i] = (double(c[i] + 1) - g[i]) / d;
                tDelta[i] = 1.0 / d;
            }
            else if (d < 0.0)
            {
                step[i] = -1;
                tMax[i] = (double(c[i]) - g[i]) / d;
                tDelta[i] = -1.0 / d;
            }
            else
            {
                step[i] = 0;
                tMax[i] = kInfinity;
                tDelta[i] = kInfinity;
            }
        }
        while (true)
        {
            if (bit(c))
                return t;
            const int a =
                (tMax[0] < tMax[1]) ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
            t = tMax[a];
            if (t > maxRange)
                return kInfinity;
            c[a] += step[a];
            if (c[a] < 0 || c[a] >= dims_[a])
                return unknownIsObstacle_ ? t : kInfinity;
            tMax[a] += tDelta[a];
        }
    }

    double VoxelObstacleGrid::distance(const Box3 &box, double maxDistance) const
    {
        double best = kInfinity;
        const Box3 ext = extent();
        if (unknownIsObstacle_)
        {
            // Everything outside the grid is an obstacle: distance to the grid's complement.
            if (bits_.empty() || !ext.contains(box))
                return 0.0;
            for (int i = 0; i < 3; ++i)
                best = std::min({best, box.min()[i] - ext.min()[i], ext.max()[i] - box.max()[i]});
        }
        if (bits_.empty())
            return best <= maxDistance ? best : kInfinity;
        Index lo, hi;
        const Vec3 pad = Vec3::Constant(std::min(maxDistance, best));
        cellRange(box.min() - pad, box.max() + pad, lo, hi);
        for (int i = 0; i < 3; ++i)
        {
            lo[i] = std::max(lo[i], 0L);
            hi[i] = std::min(hi[i], dims_[i] - 1);
            if (hi[i] < lo[i])
                return best <= maxDistance ? best : kInfinity;
        }
        double best2 = best * best;
        for (long z = lo[2]; z <= hi[2]; ++z)
        {
            const double z0 = double(z + offset_[2]) * res_;
            const double gz = gap(box.min().z(), box.max().z(), z0, z0 + res_);
            for (long y = lo[1]; y <= hi[1]; ++y)
            {
                const double y0 = double(y + offset_[1]) * res_;
                const double gy = gap(box.min().y(), box.max().y(), y0, y0 + res_);
                const double base = gz * gz + gy * gy;
                if (base >= best2)
                    continue;
                forEachSetBit(y, z, lo[0], hi[0],
                              [&](long x)
                              {
                                  const double x0 = double(x + offset_[0]) * res_;
                                  const double gx =
                                      gap(box.min().x(), box.max().x(), x0, x0 + res_);
                                  best2 = std::min(best2, base + gx * gx);
                              });
            }
        }
        best = std::sqrt(best2);
        return best <= maxDistance ? best : kInfinity;
    }
}  // namespace hire::sim
