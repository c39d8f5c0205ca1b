// Internal helpers shared by the OccupancyMap sources: conversions between OctoMap keys, grid
// cells and points, the clamp cache flags and voxel-centre ranges.
#ifndef HIRE_SRC_MAP_MAP_GRID_H
#define HIRE_SRC_MAP_MAP_GRID_H

#include <octomap/OcTree.h>
#include <algorithm>
#include <cmath>

#include "hire/map/OccupancyMap.h"

namespace hire::grid
{
    /// OctoMap's key of global cell 0 (tree_max_val of a 16-level tree).
    constexpr int kKeyOffset = 32768;
    /// Tolerance (in cells) for snapping bounds that are multiples of the resolution up to
    /// rounding, so that e.g. 0.3 m / 0.1 m gives 3 cells, not 4.
    constexpr double kSnapCells = 1e-9;
    /// Largest magnitude (cells) converted to int; anything beyond lies outside every tree.
    constexpr double kCellClamp = 1 << 30;

    /// Clamp flag values and layout of OccupancyMap::cells_.
    constexpr std::uint32_t kClampNone = 0;
    constexpr std::uint32_t kClampLow = 1;
    constexpr std::uint32_t kClampHigh = 2;
    constexpr std::uint32_t kClampMask = 3;
    constexpr std::uint32_t kOccupiedBit = 4;
    constexpr unsigned kEpochShift = 3;
    constexpr std::uint32_t kMaxEpoch = (1u << (32 - kEpochShift)) - 1;

    /// Replaces the clamp flag of a cells_ word.
    inline void setClamp(std::uint32_t &cell, std::uint32_t flag)
    {
        cell = (cell & ~kClampMask) | flag;
    }

    inline octomap::OcTreeKey toKey(const Eigen::Vector3i &k)
    {
        return octomap::OcTreeKey(octomap::key_type(k.x()), octomap::key_type(k.y()),
                                  octomap::key_type(k.z()));
    }

    inline Eigen::Vector3i fromKey(const octomap::OcTreeKey &k)
    {
        return Eigen::Vector3i(int(k[0]), int(k[1]), int(k[2]));
    }

    inline octomap::point3d toPoint(const Vec3 &p)
    {
        return octomap::point3d(float(p.x()), float(p.y()), float(p.z()));
    }

    /// Which clamp (if any) a log-odds value sits at.
    inline std::uint32_t clampFlag(const octomap::OcTree &tree, float logOdds)
    {
        if (logOdds >= tree.getClampingThresMaxLog())
            return kClampHigh;
        if (logOdds <= tree.getClampingThresMinLog())
            return kClampLow;
        return kClampNone;
    }

    /// floor(v) as int, clamped to +/-kCellClamp (v finite).
    inline int floorCell(double v)
    {
        return int(std::clamp(std::floor(v), -kCellClamp, kCellClamp));
    }

    /// Global cells [lo, hi] of the voxels whose centre lies in the closed box; false if none.
    inline bool centreRange(const Box3 &box, double invRes, Eigen::Vector3i &lo,
                            Eigen::Vector3i &hi)
    {
        for (int i = 0; i < 3; ++i)
        {
            lo[i] = -floorCell(-(box.min()[i] * invRes - 0.5));  // ceil
            hi[i] = floorCell(box.max()[i] * invRes - 0.5);
            if (lo[i] > hi[i])
                return false;
        }
        return true;
    }

    /// OctoMap key of a finite point; false outside the tree's addressable space.
    inline bool pointToKey(const octomap::OcTree &tree, const Vec3 &p, octomap::OcTreeKey &key)
    {
        const double limit = kKeyOffset * tree.getResolution();
        if (!(p.array().abs() < limit).all())
            return false;
        return tree.coordToKeyChecked(p.x(), p.y(), p.z(), key);
    }

    /// Makes one voxel unknown (removes it from the tree, expanding a pruned leaf if needed);
    /// false when it was unknown already. VoxelDeletion.cpp explains why not deleteNode().
    bool deleteVoxel(octomap::OcTree &tree, const octomap::OcTreeKey &key);

    /// OctoMap's sensor model from the parameters.
    inline void applySensorModel(octomap::OcTree &tree, const SensorModel &s)
    {
        tree.setProbHit(s.probHit);
        tree.setProbMiss(s.probMiss);
        tree.setClampingThresMin(s.clampMin);
        tree.setClampingThresMax(s.clampMax);
        tree.setOccupancyThres(s.occupancyThreshold);
    }
}  // namespace hire::grid

#endif
