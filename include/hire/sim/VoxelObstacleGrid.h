#ifndef HIRE_SIM_VOXEL_OBSTACLE_GRID_H
#define HIRE_SIM_VOXEL_OBSTACLE_GRID_H

#include <array>
#include <cstdint>
#include <vector>

#include "hire/core/Types.h"

namespace octomap
{
    class OcTree;
}

namespace hire::sim
{
    /**
     * A dense bit grid mirroring a ground-truth octree (World::groundTruth) at its finest
     * resolution: a voxel is an obstacle when the tree says occupied, or when it is unknown and
     * unknown space counts as obstacle. Space outside the tree's leaves is unknown. Built once
     * per world (World::prepare); the simulator's rays, collision and clearance queries against
     * the octree are then array lookups instead of tree descents.
     *
     * Voxel cells are aligned with the octree keys: cell i along an axis covers
     * [i * res, (i + 1) * res) in world coordinates, as octomap's coordToKey.
     */
    class VoxelObstacleGrid
    {
    public:
        /// Mirrors `tree`; throws InvalidInput when the tree spans more than maxCells voxels.
        VoxelObstacleGrid(const octomap::OcTree &tree, bool unknownIsObstacle,
                          std::size_t maxCells);

        double resolution() const { return res_; }
        bool unknownIsObstacle() const { return unknownIsObstacle_; }
        /// World box covered by the dense grid (empty when the tree has no leaves).
        Box3 extent() const;
        /// Number of obstacle voxels inside the extent.
        std::size_t obstacleCount() const;

        /// True when the voxel containing p is an obstacle.
        bool isObstacle(const Vec3 &p) const;
        /// True when an obstacle voxel shares interior volume with the box.
        bool overlaps(const Box3 &box) const;
        /// Distance along the unit ray to the first obstacle voxel face (0 when the origin is in
        /// one); +infinity when none lies within maxRange. Amanatides-Woo voxel traversal.
        double raycast(const Vec3 &origin, const Vec3 &unitDir, double maxRange) const;
        /// Distance from the box to the nearest obstacle voxel (0 when overlapping); +infinity
        /// when that is more than maxDistance.
        double distance(const Box3 &box, double maxDistance) const;

    private:
        using Index = std::array<long, 3>;
        bool inside(const Index &c) const;
        bool bit(const Index &c) const;  ///< obstacle flag of an inside cell
        bool cellObstacle(const Index &c) const;
        /// Lowest and highest cell touching the open box (min, max), clamped to [-1, dims].
        void cellRange(const Vec3 &min, const Vec3 &max, Index &lo, Index &hi) const;
        /// Obstacle bits of row (y, z) for cells [x0, x1] as a sequence of words.
        template <typename F>
        void forEachSetBit(long y, long z, long x0, long x1, F &&f) const;

        double res_{0.1};
        double invRes_{10.0};
        bool unknownIsObstacle_{true};
        Index offset_{{0, 0, 0}};  ///< world cell index of grid cell 0
        Index dims_{{0, 0, 0}};
        std::size_t rowWords_{0};
        std::vector<std::uint64_t> bits_;
    };
}  // namespace hire::sim

#endif
