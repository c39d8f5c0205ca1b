#ifndef HIRE_SIM_GROUND_TRUTH_H
#define HIRE_SIM_GROUND_TRUTH_H

#include <cstdint>
#include <string>
#include <vector>

#include "hire/map/OccupancyMap.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    /// Parameters of the ground truth.
    struct GroundTruthParams
    {
        /// Voxel edge (m), range [0.01, 2]. Default 0.1 m, the map resolution (paper Table I).
        double resolution{0.1};
        /// The static geometry is taken at this simulated time (s), range [0, 1e9]. Default 0.
        double time{0.0};
        /// Largest grid accepted (voxels over the world's bounds), range [1, 2^32 - 1]; checked
        /// before anything is allocated. Default: MapParams::maxGridVoxels' default, as an
        /// episode's map over the same bounds must fit too.
        std::size_t maxVoxels{MapParams().maxGridVoxels};
        /// Throws InvalidInput naming the bad field.
        void validate() const;
    };

    /// Where the robot can go and what it could see from there (GroundTruth::computeRobotReach).
    struct RobotReachParams
    {
        /// Half extents of the box the planner checks (robot + planning margin, m), each in
        /// (0, 10].
        Vec3 halfExtents{0.3, 0.3, 0.2};
        /// Box the box's centre must stay in (the planning bounds: floor clearance, ceiling).
        Box3 centreBounds;
        /// Camera range (m), (0, 100]: free voxels farther than this from every place the box
        /// can occupy do not count as viewable.
        double range{5.0};
        /// Full vertical field of view of the level camera (deg), [1, 180]: a voxel counts only
        /// from where it lies within half of it above or below the horizontal; 180 = no limit.
        double vfovDeg{57.0};
        void validate() const;  ///< throws InvalidInput naming the bad field
    };

    /// A 6-connected set of viewable voxels a map does not know
    /// (GroundTruth::unseenViewableRegions).
    struct UnseenRegion
    {
        std::size_t voxels{0};
        Vec3 centroid{Vec3::Zero()};  ///< mean voxel centre (m)
        Box3 bounds;                  ///< the voxels' boxes' hull (m)
    };

    /**
     * What "explored" is measured against (README, summary.json `coverage`): the free
     * voxels inside the world's bounds that are reachable from the start, by a 6-connected flood
     * fill over voxel centres that are not inside static geometry (World::isOccupied at
     * params.time); a mesh surface occupies every voxel whose closed box a triangle meets. Voxels
     * sit on OctoMap's grid (centres at (k + 1/2) * resolution), so an OccupancyMap of the same
     * resolution is index-aligned with it and coverage() is a tight loop of array lookups over
     * run-length rows of reachable voxels.
     */
    class GroundTruth
    {
    public:
        /// Throws InvalidInput for bad parameters, a grid over params.maxVoxels, or a start
        /// outside the bounds or inside static geometry.
        explicit GroundTruth(const World &world,
                             const GroundTruthParams &params = GroundTruthParams());

        double resolution() const { return res_; }
        /// Voxels per axis of the grid over the world's bounds.
        Eigen::Vector3i gridSize() const { return size_; }
        /// Centre of grid voxel idx (0 <= idx < gridSize()).
        Vec3 voxelCenter(const Eigen::Vector3i &idx) const
        {
            return ((idx + kmin_).cast<double>().array() + 0.5).matrix() * res_;
        }

        /// Grid index of the voxel containing p; false when p is outside the grid (or not finite).
        bool toIndex(const Vec3 &p, Eigen::Vector3i &idx) const;

        /// Number and volume (m^3) of reachable free voxels.
        std::size_t reachableCount() const { return reachableCount_; }
        double reachableVolume() const { return double(reachableCount_) * res_ * res_ * res_; }
        /// Voxels inside static geometry (whether reachable or not).
        std::size_t occupiedCount() const { return occupiedCount_; }
        /// True when p lies in a reachable free voxel.
        bool isReachable(const Vec3 &p) const;
        /// True when p lies in a voxel whose centre is inside static geometry (or that a mesh
        /// triangle meets).
        bool isOccupied(const Vec3 &p) const;

        /// Reachable free voxels the map knows (state Free or Occupied).
        std::size_t knownReachableCount(const OccupancyMap &map) const;
        /// knownReachableCount / reachableCount, in [0, 1].
        double coverage(const OccupancyMap &map) const;
        /// knownReachableCount * resolution^3 (m^3).
        double exploredVolume(const OccupancyMap &map) const;
        /// Voxels inside static geometry that the map holds free (summary.json
        /// `false_free_voxels`): walls a sensor model carved out, by the voxel centres the map
        /// can index. A map of another resolution is read at each of our voxels' centres.
        std::size_t falseFreeCount(const OccupancyMap &map) const;

        /**
         * The part of the reachable free space the robot could map (summary.json
         * `viewable_volume_m3`, `coverage_viewable`): the places the planner's box fits (no
         * occupied voxel of the ground truth under it, its centre in p.centreBounds) are flood-
         * filled 6-connected from the start; the voxels the box covers there are the body set;
         * open space is the reachable free voxels that lie in some free 3 x 3 x 3 block; a voxel
         * is viewable when a 6-connected walk through open space leads to it from the body set,
         * it lies within p.range of the body voxel that walk started from and in its sight
         * (the segment between the two centres crosses no occupied voxel), and a level camera
         * sees it within half of p.vfovDeg above or below the horizontal: from that body voxel
         * or, when it lies too steeply above or below, from a body voxel at the same height in
         * one of 8 directions at 1, 1.5, 2 or 3 times the horizontal distance that angle needs
         * (in range and in sight). An approximation of what a camera could see, not a
         * visibility proof: openings of one or two voxels pass no view (too little where a ray
         * lines up with one), a voxel is judged from the body voxels whose walks reach its
         * neighbours first and from those few others (too little where only another one sees
         * it), and a body voxel stands for a camera position (the camera is at the box's centre:
         * too much by up to the box's half extents). What it removes is what the robot can
         * neither enter nor look into: thin rays of free voxels through holes in real-sensor
         * maps' walls and floors, the space beyond a corner (under a sensor map's ground shell,
         * seen only through a hole), pits and shafts deeper than a level camera looks from their
         * rim, space farther than the camera's range from anywhere the box fits. Call again to
         * recompute; until the first call viewableCount() is 0. Throws InvalidInput for bad
         * parameters.
         */
        void computeRobotReach(const Vec3 &start, const RobotReachParams &p);
        /// Viewable voxels (0 before computeRobotReach, or when the box fits nowhere near the
        /// start).
        std::size_t viewableCount() const { return viewableCount_; }
        double viewableVolume() const { return double(viewableCount_) * res_ * res_ * res_; }
        /// Voxel centres the planner's box can be flown to (computeRobotReach).
        std::size_t boxReachableCount() const { return boxReachableCount_; }
        /// True when p lies in a viewable voxel (false before computeRobotReach).
        bool isViewable(const Vec3 &p) const;
        /// Viewable voxels the map knows, over viewableCount() (0 when there are none).
        double viewableCoverage(const OccupancyMap &map) const;
        /// Where the map falls short of the viewable space: the viewable voxels it does not know,
        /// as 6-connected regions, largest first (ties: lowest first voxel index), at most
        /// maxRegions of them; their voxels sum to viewableCount() x (1 - viewableCoverage())
        /// when maxRegions allows all. Empty before computeRobotReach. A diagnostic for missions
        /// that end short of complete (hire_world --map).
        std::vector<UnseenRegion> unseenViewableRegions(const OccupancyMap &map,
                                                        std::size_t maxRegions) const;

        /// Queries of grid voxel idx, 0 <= idx < gridSize() (not checked): inside static
        /// geometry; viewable; a centre the planner's box can be flown to. The last two are
        /// false before computeRobotReach.
        bool occupiedAt(const Eigen::Vector3i &idx) const
        {
            return bit(occupied_, linear(idx.x(), idx.y(), idx.z()));
        }
        bool viewableAt(const Eigen::Vector3i &idx) const
        {
            return !viewable_.empty() && bit(viewable_, linear(idx.x(), idx.y(), idx.z()));
        }
        bool boxReachableAt(const Eigen::Vector3i &idx) const
        {
            return !boxReachable_.empty() && bit(boxReachable_, linear(idx.x(), idx.y(), idx.z()));
        }

        /// Writes the ground truth as an OctoMap binary: occupied = static geometry, free = every
        /// other voxel in bounds (octomap::OcTree::writeBinary). False when writing fails.
        bool exportBt(const std::string &path) const;

    private:
        /// A row of consecutive reachable voxels along x.
        struct Run
        {
            std::int32_t x0, y, z, length;
        };
        /// Voxels of the grid.
        std::size_t voxelTotal() const
        {
            return std::size_t(size_.x()) * std::size_t(size_.y()) * std::size_t(size_.z());
        }
        std::size_t linear(int x, int y, int z) const
        {
            return (std::size_t(z) * std::size_t(size_.y()) + std::size_t(y)) *
                       std::size_t(size_.x()) +
                   std::size_t(x);
        }
        /// Grid coordinates of linear index i.
        Eigen::Vector3i coordsOf(std::size_t i) const
        {
            const std::size_t sx = std::size_t(size_.x()), sy = std::size_t(size_.y());
            return Eigen::Vector3i(int(i % sx), int((i / sx) % sy), int(i / (sx * sy)));
        }
        /// Calls f(j) for the linear index j of each 6-neighbour of voxel i inside the grid
        /// (-x, +x, -y, +y, -z, +z).
        template <typename F>
        void forEachNeighbour(std::size_t i, F &&f) const
        {
            const Eigen::Vector3i v = coordsOf(i);
            const std::size_t sx = std::size_t(size_.x()), sxy = sx * std::size_t(size_.y());
            if (v.x() > 0)
                f(i - 1);
            if (v.x() + 1 < size_.x())
                f(i + 1);
            if (v.y() > 0)
                f(i - sx);
            if (v.y() + 1 < size_.y())
                f(i + sx);
            if (v.z() > 0)
                f(i - sxy);
            if (v.z() + 1 < size_.z())
                f(i + sxy);
        }
        static bool bit(const std::vector<std::uint64_t> &b, std::size_t i)
        {
            return (b[i >> 6] >> (i & 63)) & 1u;
        }
        static void set(std::vector<std::uint64_t> &b, std::size_t i)
        {
            b[i >> 6] |= std::uint64_t(1) << (i & 63);
        }
        static void unset(std::vector<std::uint64_t> &b, std::size_t i)
        {
            b[i >> 6] &= ~(std::uint64_t(1) << (i & 63));
        }
        void classify(const World &world, double time);
        void floodFill(const Vec3 &start);
        /// Runs of consecutive set bits of b along x.
        std::vector<Run> runsOf(const std::vector<std::uint64_t> &b) const;
        /// computeRobotReach's steps: the voxels no box centre may occupy (occupied voxels
        /// grown by reach), the valid centre nearest start (the grid's size if none), the
        /// centres flood-filled from seed (fills boxReachable_), the reachable voxels in some
        /// free 3 x 3 x 3 block, and the walk through those from the box's body (fills
        /// viewable_).
        std::vector<char> boxCentresBlocked(const Eigen::Vector3i &reach) const;
        bool centreOk(std::size_t i, const std::vector<char> &blocked,
                      const Box3 &centreBounds) const
        {
            return !blocked[i] && centreBounds.contains(voxelCenter(coordsOf(i)));
        }
        std::size_t reachSeed(const Vec3 &start, const std::vector<char> &blocked,
                              const Box3 &centreBounds) const;
        std::vector<char> boxCentresFrom(std::size_t seed, const std::vector<char> &blocked,
                                         const Box3 &centreBounds);
        std::vector<char> openSpace() const;
        /// No occupied voxel on the segment between the centres of voxels from and to.
        bool inSight(const Eigen::Vector3i &from, const Eigen::Vector3i &to) const;
        void walkViewable(const std::vector<char> &body, const std::vector<char> &open,
                          const RobotReachParams &p);
        /// Whether a level camera at some body voxel sees target: from source (within range, in
        /// sight) or, when target lies outside source's vertical field of view, from a body
        /// voxel at source's height farther away horizontally. Lengths in voxels.
        bool levelCameraSees(const std::vector<char> &body, const Eigen::Vector3i &source,
                             const Eigen::Vector3i &target, double range, double tanHalf) const;
        /// Voxels of runs the map knows (state Free or Occupied).
        std::size_t knownCount(const OccupancyMap &map, const std::vector<Run> &runs) const;

        double res_;
        Eigen::Vector3i kmin_;  ///< OctoMap-grid integer coordinate of voxel (0, 0, 0)
        Eigen::Vector3i size_;
        std::vector<std::uint64_t> occupied_;   ///< bitset over the grid
        std::vector<std::uint64_t> reachable_;  ///< bitset over the grid
        std::vector<Run> runs_;
        std::vector<std::uint64_t> viewable_;  ///< bitset over the grid (computeRobotReach)
        std::vector<Run> viewableRuns_;
        std::vector<std::uint64_t> boxReachable_;  ///< bitset over the grid (computeRobotReach)
        std::size_t reachableCount_{0};
        std::size_t viewableCount_{0};
        std::size_t boxReachableCount_{0};
        std::size_t occupiedCount_{0};
    };
}  // namespace hire::sim

#endif
