#ifndef HIRE_SIM_STATIC_SCENE_H
#define HIRE_SIM_STATIC_SCENE_H

#include <cstdint>
#include <memory>
#include <vector>

#include "hire/sim/GeometryQueries.h"
#include "hire/sim/VoxelObstacleGrid.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    /// Tunables of the simulator's static-geometry acceleration structures (World::prepare).
    /// They change speed only, never results.
    struct SceneParams
    {
        /// Edge of the square x-y index cells (m), range [0.05, 100]. About the size of a
        /// maze cell or a table: small enough that a cell lists a few primitives.
        double cellSize{1.0};
        /// Largest number of x-y index cells, range [1, 2^26]; the cell edge grows (doubling)
        /// until the primitives' footprint fits.
        std::size_t maxIndexCells{std::size_t(1) << 22};
        /// Largest ground-truth octree mirrored as a dense bit grid (voxels), range [1, 2^34];
        /// the default (2^31) costs 256 MB. A larger tree is rejected with InvalidInput.
        std::size_t maxVoxelCells{std::size_t(1) << 31};

        /// Throws InvalidInput naming the first field out of range.
        void validate() const;
    };

    /**
     * The static geometry of a World during one event epoch (between two WorldEvents): the
     * oriented boxes in force, the cylinders, the mesh triangles, the floor and the ground-truth
     * voxel mirror, with a uniform x-y grid listing the primitives whose footprint touches each
     * cell (a triangle: the cells its x-y projection meets). Immutable, so
     * one scene is shared by every query, thread and sensor until the next event.
     *
     * All queries are exact (see GeometryQueries.h for the conventions); the grid only selects
     * the candidates.
     */
    class StaticScene
    {
    public:
        /// Validates and prepares the primitives; throws InvalidInput naming a bad primitive.
        /// triangles (may be null) are the world's mesh surfaces, shared by every epoch.
        StaticScene(std::vector<OrientedBox> boxes, const std::vector<Cylinder> &cylinders,
                    bool floor, std::shared_ptr<const VoxelObstacleGrid> voxels,
                    const SceneParams &params,
                    std::shared_ptr<const std::vector<Triangle>> triangles = nullptr);

        /// The boxes in force, as the world describes them (names kept).
        const std::vector<OrientedBox> &orientedBoxes() const { return source_; }
        /// The same boxes prepared for queries (same order).
        const std::vector<geom::Obb> &boxes() const { return boxes_; }
        const std::vector<geom::UprightCylinder> &cylinders() const { return cylinders_; }
        /// The mesh triangles (world frame).
        const std::vector<Triangle> &triangles() const { return *triangles_; }
        bool hasFloor() const { return floor_; }
        /// The ground-truth voxel mirror, null when the world has no octree.
        const VoxelObstacleGrid *voxels() const { return voxels_.get(); }

        /// Distance along the unit ray to the first static surface; +infinity when nothing is
        /// hit within maxRange (which may be +infinity).
        double raycast(const Vec3 &origin, const Vec3 &unitDir, double maxRange) const;
        /// Point inside (or on) static geometry; for a mesh triangle, on it (within 1e-9 m).
        bool isOccupied(const Vec3 &p) const;
        /// The axis-aligned box shares interior volume with static geometry.
        bool collides(const Box3 &box) const;
        /// Distance from the axis-aligned box to static geometry (0 when colliding); +infinity
        /// when nothing is within maxDistance (which may be +infinity).
        double distance(const Box3 &box, double maxDistance) const;

        /// Primitives listed in the index cells the x-y footprint of `region` touches, sorted and
        /// unique: item i < boxes().size() is box i, then come the cylinders (i - boxes().size())
        /// and the triangles (i - boxes().size() - cylinders().size()). A superset of the
        /// primitives whose bounds meet the region.
        void candidates(const Box3 &region, std::vector<std::uint32_t> &items) const;

    private:
        /// Calls f(item) for every primitive listed in the cells the x-y range touches (an item
        /// spanning several cells comes once per cell). f returns false to stop.
        template <typename F>
        void forItemsIn(double x0, double y0, double x1, double y1, F &&f) const;
        double rayItem(std::uint32_t item, const Vec3 &o, const Vec3 &d) const;
        /// The triangle of item, null when item is a box or cylinder.
        const Triangle *triangleOf(std::uint32_t item) const
        {
            const std::size_t first = boxes_.size() + cylinders_.size();
            return item >= first ? &(*triangles_)[item - first] : nullptr;
        }
        /// f(shape) with item's box (geom::Obb), cylinder or triangle: the one place that knows
        /// the order of the items (boxes, cylinders, triangles).
        template <typename F>
        decltype(auto) withItem(std::uint32_t item, F &&f) const
        {
            if (const Triangle *t = triangleOf(item))
                return f(*t);
            if (item < boxes_.size())
                return f(boxes_[item]);
            return f(cylinders_[item - boxes_.size()]);
        }
        void buildIndex(const SceneParams &params);

        std::vector<OrientedBox> source_;
        std::vector<geom::Obb> boxes_;
        std::vector<geom::UprightCylinder> cylinders_;
        std::shared_ptr<const std::vector<Triangle>> triangles_;
        std::vector<Box3> bounds_;  ///< per item: boxes, cylinders, then triangles
        bool floor_{true};
        std::shared_ptr<const VoxelObstacleGrid> voxels_;

        // x-y index: cells (ix, iy) of edge cell_ from origin_, items in CSR layout.
        Eigen::Vector2d origin_{Eigen::Vector2d::Zero()};
        double cell_{1.0};
        long nx_{0}, ny_{0};
        std::vector<std::uint32_t> cellStart_;
        std::vector<std::uint32_t> cellItems_;
    };
}  // namespace hire::sim

#endif
