#ifndef HIRE_MAP_OCCUPANCY_MAP_H
#define HIRE_MAP_OCCUPANCY_MAP_H

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/core/Types.h"
#include "hire/map/DepthImage.h"

namespace octomap
{
    class OcTree;
}
// dynamicEDT3D's DynamicEDTOctomap is a typedef of a class template.
template <class TREE>
class DynamicEDTOctomapBase;
typedef DynamicEDTOctomapBase<octomap::OcTree> DynamicEDTOctomap;

namespace hire
{
    class MapTree;        // the octomap::OcTree subclass the map owns (src/map/MapTree.h)
    struct ScanBuffers;   // insertion scratch space (src/map/MapTree.h)
    struct FieldChanges;  // changes not yet in the distance field (src/map/MapTree.h)

    /// State of one voxel of the occupancy map.
    enum class VoxelState : std::uint8_t
    {
        Unknown = 0,
        Free = 1,
        Occupied = 2
    };

    /// How box and segment queries treat unknown voxels.
    enum class UnknownPolicy
    {
        Occupied,  ///< unknown space blocks (the safe default for planning)
        Free       ///< unknown space is traversable (optimistic)
    };

    /// OctoMap's probabilistic sensor model (the authors' defaults).
    struct SensorModel
    {
        double probHit{0.70};             ///< P(occupied | hit), range (0.5, 1)
        double probMiss{0.35};            ///< P(occupied | pass-through), range (0, 0.5)
        double clampMin{0.12};            ///< lower clamping probability, range (0, 0.5)
        double clampMax{0.97};            ///< upper clamping probability, range (0.5, 1)
        double occupancyThreshold{0.80};  ///< a voxel is occupied above this, range (0.5, 1)
        /// A depth pixel's ray that meets its surface more obliquely than this (deg between the
        /// ray and the surface normal the image shows there, from the pixel's neighbours) frees
        /// no voxel the map holds occupied, range [0, 90]; 90: every ray does, as OctoMap's
        /// insertion. A wall thinner than two voxels reaches partly into both; rays grazing its
        /// face cross each one's free part, and as the robot flies along the wall they free
        /// both: the map shows a hole where there is wall. Point clouds carry no normals: there
        /// every ray frees.
        double grazingIncidenceDeg{75.0};
        void validate() const;  ///< throws InvalidInput naming the bad field
        static const ParamTable<SensorModel> &table();  ///< keys, ranges and meanings
    };

    /// Parameters of an OccupancyMap.
    struct MapParams
    {
        double resolution{0.1};  ///< voxel edge (m), range (0, 10]
        SensorModel sensor;
        /// Region of interest: covered by the dense state mirror and the distance field. Must be a
        /// finite box with min < max on every axis, inside the octree's reach (+/-32768 voxels).
        /// The mirror ("the grid") holds every voxel that overlaps it (bounds that are multiples
        /// of the resolution are matched exactly); state() falls back to the octree outside it.
        Box3 bounds{Vec3(-10, -10, 0), Vec3(10, 10, 3)};
        bool distanceField{true};                 ///< maintain the Euclidean distance field
        double maxDistance{2.0};                  ///< distance field saturation (m), range (0, 20]
        bool unknownAsOccupiedInDistance{false};  ///< distance field treats unknown as obstacle
        /// Insertion maps the parts of rays beyond the grid into the octree too, as OctoMap's own
        /// insertion does. Off (the default), a scan maps only the grid: nothing the planners,
        /// the distance field or the change set see, but most of the work where rays leave the
        /// region of interest (an open maze: 5 voxels beyond the grid for every one inside).
        bool mapBeyondBounds{false};
        /// Largest dense grid (voxels in bounds) accepted, range [1, 2^31]; the distance field
        /// costs about 25 bytes per voxel, so the default (2^26) caps it near 1.7 GB.
        std::size_t maxGridVoxels{std::size_t(1) << 26};
        void validate() const;  ///< throws InvalidInput naming the bad field
        /// Keys, ranges and meanings of the scalar fields (bounds and sensor excluded).
        static const ParamTable<MapParams> &table();
    };

    /// A voxel whose state differs from the state it had when changes were last taken.
    struct VoxelChange
    {
        Vec3 center;
        VoxelState previous;
        VoxelState current;
    };

    /**
     * The map of record: an octomap::OcTree with OctoMap's sensor model, plus
     *  - a dense mirror of voxel states over MapParams::bounds so that the queries the planners
     *    call millions of times (state, box, segment) are array lookups;
     *  - a Euclidean distance field (OctoMap's dynamicEDT3D) for clearance queries and
     *    trajectory optimisation, updated incrementally with the changes of every insertion
     *    since it was last read, when it is next read;
     *  - a change set: voxels whose state changed since takeChanges() was last called (paper
     *    IV-C: node pruning and information-gain updates run on exactly this).
     *
     * All const methods are thread-safe, as OMPL validity checkers require (the one hidden
     * mutation, the distance field's deferred update, runs under a lock).
     * Every mutating method validates its input first and throws InvalidInput leaving the map
     * unchanged.
     */
    class OccupancyMap
    {
    public:
        explicit OccupancyMap(const MapParams &params = MapParams());
        ~OccupancyMap();
        OccupancyMap(const OccupancyMap &) = delete;
        OccupancyMap &operator=(const OccupancyMap &) = delete;

        const MapParams &params() const { return params_; }
        double resolution() const { return params_.resolution; }
        /// Volume of one voxel (m^3), resolution cubed: what turns voxel counts into m^3.
        double voxelVolume() const;
        const Box3 &bounds() const { return params_.bounds; }

        /// Integrates a depth image taken from T_world_optical (optical frame: x right, y down,
        /// z forward). Pixel (u, v) with z-depth d is the optical point ((u + 0.5 - cx) / fx * d,
        /// (v + 0.5 - cy) / fy * d, d); its range is that point's distance from the camera. Pixels
        /// with range in [minRange, maxRange] mark their end voxel occupied and the voxels the ray
        /// crosses before it free; pixels with no return (0, NaN, infinity) or range > maxRange
        /// clear the voxels up to the point at range maxRange on their ray (as insertPointCloud;
        /// never farther than a camera of that range saw); pixels closer than minRange are
        /// ignored. A return on the face between two voxels ends in the one its ray enters there
        /// (the voxel behind the surface). The ray casting is OctoMap's
        /// (computeRayKeys); a voxel that ends any ray of the image counts as a hit only, and each
        /// voxel is updated once per image. Throws InvalidInput (map unchanged) for a non-finite
        /// or non-rigid pose, invalid intrinsics, an image or depth vector whose size does not
        /// match them, a negative depth, or ranges not satisfying 0 < minRange < maxRange.
        void insertDepthImage(const DepthImage &image, const CameraIntrinsics &intrinsics,
                              const Eigen::Isometry3d &T_world_optical, double minRange,
                              double maxRange);

        /// Integrates a point cloud measured from origin (same rules as insertDepthImage, with
        /// Euclidean range): points within maxRange are hits, points beyond it clear their ray up
        /// to maxRange. Throws InvalidInput for a non-finite origin or point, or maxRange <= 0.
        void insertPointCloud(const std::vector<Vec3> &points, const Vec3 &origin, double maxRange);

        /// Sets the voxels whose centre lies in the closed box to the given state with clamped
        /// certainty, or deletes them for Unknown (for building maps by hand: tests, ground
        /// truth, scripted scenarios). Works inside and outside bounds(); mirror, change set and
        /// distance field follow. Throws InvalidInput for a non-finite or empty box, one beyond
        /// the octree or larger than MapParams::maxGridVoxels, or an invalid state.
        void setBox(const Box3 &box, VoxelState state);

        /// State of the voxel containing p (the voxel of index floor(p / resolution)): from the
        /// mirror inside the grid, else from the octree. Throws InvalidInput for non-finite p.
        VoxelState state(const Vec3 &p) const;

        /// True when every voxel overlapping the closed box center +/- halfExtents is free
        /// (unknown ones per policy). Voxel k of an axis is the half-open cell [k r, (k + 1) r), so
        /// the overlapping voxels are floor((c - h) / r) ... floor((c + h) / r) on every axis:
        /// exactly the voxels that contain some point of the box. Voxels outside the grid are
        /// unknown. Throws InvalidInput for non-finite input or negative half extents.
        bool isBoxFree(const Vec3 &center, const Vec3 &halfExtents, UnknownPolicy policy) const;

        /// True when the box swept from a to b is free: every voxel that the box overlaps (as in
        /// isBoxFree) at some t in [0, 1] while its centre moves from a to b is checked, exactly,
        /// by following the box faces across voxel boundaries (only the new slab of voxels is
        /// checked at each crossing), so no voxel between steps is skipped, corners included.
        bool isSegmentFree(const Vec3 &a, const Vec3 &b, const Vec3 &halfExtents,
                           UnknownPolicy policy) const;

        /// Volume (m^3) of known (free or occupied) voxels whose centre lies in the closed region
        /// (from the mirror when region's voxels are inside the grid, else from the octree).
        double exploredVolume(const Box3 &region) const;

        /// Number of known voxels inside bounds().
        std::size_t knownVoxelCount() const { return knownCount_; }

        /// Axis-aligned bounds of all known voxels (empty box if nothing is known).
        Box3 knownBounds() const;

        /// Known voxels of the octree outside the grid (not mirrored, so invisible to the
        /// planners and to knownVoxelCount()): a loaded file larger than the bounds asked for,
        /// or insertion with MapParams::mapBeyondBounds. O(octree leaves).
        std::size_t knownVoxelsOutsideBounds() const;

        /// Grid voxels whose state differs from their state at the last call (a voxel that
        /// changed and changed back is not reported), in grid order; resets the change set.
        /// Voxels outside the grid are not tracked. A loaded map starts with an empty set.
        std::vector<VoxelChange> takeChanges();

        /// Distance (m) from the centre of p's voxel to the centre of the nearest occupied voxel
        /// of the grid (unknown ones too with unknownAsOccupiedInDistance), saturated at
        /// maxDistance; maxDistance when the field is disabled or p is outside the grid.
        double distance(const Vec3 &p) const;

        /**
         * The stencil of a trilinear interpolation of distance() at p: with u = p / resolution -
         * 1/2 (p in voxel-centre units), c[ix][iy][iz] is distance() at the centre of voxel
         * floor(u) + (ix, iy, iz) and f = u - floor(u), each in [0, 1). The same values as eight
         * distance() calls, read with one finiteness check and one field update check (the
         * trajectory optimiser reads it thousands of times per call). Throws InvalidInput for a
         * non-finite p.
         */
        void distanceStencil(const Vec3 &p, double c[2][2][2], Vec3 &f) const;

        /// Brings the distance field up to date with every change since it was last read; each
        /// read does this first, so the first read after many scans pays for them all. Call it
        /// before a section with a wall-clock budget (a planner's solve, an optimisation) so the
        /// section does not pay. Thread-safe; a no-op when nothing changed.
        void updateDistanceField() const;

        /// Gradient of distance() by central differences at the map resolution:
        /// (distance(p + r e_i) - distance(p - r e_i)) / 2r.
        Vec3 distanceGradient(const Vec3 &p) const;

        /// Saves the octree as an OctoMap binary (.bt) file; throws InvalidInput on I/O failure.
        void save(const std::string &path) const;

        /// Loads a .bt file. Resolution comes from the file; when params.bounds is empty
        /// (Box3()) the bounds of the file's tree are used. Throws InvalidInput naming the file
        /// when it is missing or not a valid OctoMap binary tree: the header and the node stream
        /// are checked before OctoMap parses them, so corrupt or truncated files are rejected.
        /// Bounds given (MapParams' default is a 20 x 20 x 3 m box) crop what the planners see:
        /// knownVoxelsOutsideBounds() tells how much was left out.
        static std::unique_ptr<OccupancyMap> load(const std::string &path, MapParams params);
        /// load(path, params) with the file's extent as bounds and the other parameters'
        /// defaults.
        static std::unique_ptr<OccupancyMap> load(const std::string &path);
        /// A map of a copy of tree (a program's own OctoMap), as load() would read it saved as
        /// a .bt file: free and occupied leaves at the clamping log-odds of params.sensor, the
        /// tree's resolution, params.bounds or (Box3()) the tree's extent. The tree is not
        /// adopted: the map owns an OcTree subclass (change tracking).
        static std::unique_ptr<OccupancyMap> fromOctree(const octomap::OcTree &tree,
                                                        MapParams params);

        /// The underlying octree (read-only).
        const octomap::OcTree &octree() const { return *tree_; }

        /// Dense-grid helpers over bounds(): cell idx is the octree voxel of key origin + idx.
        Eigen::Vector3i gridSize() const { return size_; }
        /// Grid cell of p (OctoMap's key arithmetic); false outside the grid or for non-finite p.
        bool toIndex(const Vec3 &p, Eigen::Vector3i &idx) const;
        /// Centre of grid cell idx (equals octree keyToCoord of its key).
        Vec3 indexCenter(const Eigen::Vector3i &idx) const;
        VoxelState stateAt(const Eigen::Vector3i &idx) const
        {
            return VoxelState(grid_[linear(idx)]);
        }
        /// Grid layer z in place, for scans of whole layers (frontier slice images): byte
        /// y * gridSize().x() + x is the VoxelState value of cell (x, y, z). Read-only; the
        /// pointer and the bytes stay valid until the next mutating call. Throws InvalidInput
        /// unless 0 <= z < gridSize().z().
        const std::uint8_t *gridLayer(int z) const;

    private:
        /// distance() of grid cell idx, inside the grid, with the field up to date.
        double fieldDistance(const Eigen::Vector3i &idx) const;
        std::size_t linear(const Eigen::Vector3i &idx) const
        {
            return (std::size_t(idx.z()) * size_.y() + idx.y()) * size_.x() + idx.x();
        }
        /// The map of an OctoMap binary stream (.bt contents, header checked by the caller) of
        /// resolution res; what names its source at the start of an error's message.
        static std::unique_ptr<OccupancyMap> fromBinary(const std::string &data, double res,
                                                        MapParams params, const std::string &what);
        /// Adopts an already filled octree (load()): builds mirror and distance field from it.
        OccupancyMap(const MapParams &params, std::unique_ptr<MapTree> tree);
        /// Grid geometry (origin, size, keys) from params_; throws if the grid is too large.
        void initGrid();
        /// Fills mirror, clamp cache and known count from the whole octree, builds the distance
        /// field, and arms change detection.
        void rebuildFromTree();
        /// Copies the octree's changed keys into the mirror and the change set, then updates the
        /// distance field (which consumes the octree's change detection).
        void syncChanges();
        void setGrid(std::size_t lin, VoxelState s);
        /// Flags (empty: none) marking the rays to hits[i] and clears[i] that free no occupied
        /// voxel (SensorModel::grazingIncidenceDeg).
        struct GrazingRays
        {
            std::vector<char> hits, clears;
        };
        /// Applies one scan with OctoMap's sensor model (paper Table I camera): every ray from
        /// origin to hits[i] marks its cells free and its end cell occupied; rays to clears[i] only
        /// mark free, but a grazing ray frees no occupied voxel. Each voxel is updated once per
        /// scan, occupied taking precedence.
        void integrate(const Vec3 &origin, const std::vector<Vec3> &hits,
                       const std::vector<Vec3> &clears, const GrazingRays &grazing = {});
        /// integrate()'s steps: a new scan epoch (its free tag), the end cells occupied, the
        /// cells the rays pass free, the voxels beyond the grid deduplicated into the updates.
        std::uint32_t beginScan();
        void markEndCells(const std::vector<Vec3> &hits, std::uint32_t occTag);
        void markRays(const Vec3 &origin, const std::vector<Vec3> &hits,
                      const std::vector<Vec3> &clears, const GrazingRays &grazing,
                      std::uint32_t freeTag);
        void queueOutsideUpdates();
        /// Grid cell of octree key components (may lie outside the grid).
        Eigen::Vector3i keyToIndex(const Eigen::Vector3i &key) const { return key - originKey_; }
        bool inGrid(const Eigen::Vector3i &idx) const
        {
            return (idx.array() >= 0).all() && (idx.array() < size_.array()).all();
        }
        /// True when every grid cell in [lo, hi] is acceptable under policy; cells outside the
        /// grid count as unknown.
        bool rangeFree(const Eigen::Vector3i &lo, const Eigen::Vector3i &hi,
                       UnknownPolicy policy) const;
        /// Grid cell range of the voxels containing a point of the closed box c +/- h.
        void boxRange(const Vec3 &c, const Vec3 &h, Eigen::Vector3i &lo, Eigen::Vector3i &hi) const;

        MapParams params_;
        std::unique_ptr<octomap::OcTree> tree_;  ///< always a MapTree
        MapTree *mapTree_{nullptr};              ///< tree_ as its concrete type
        std::unique_ptr<DynamicEDTOctomap> edt_;
        /// Octree keys changed since the distance field last took them (updateDistanceField).
        std::unique_ptr<FieldChanges> fieldChanges_;
        Vec3 origin_;                 ///< min corner of the dense grid (voxel-aligned)
        Eigen::Vector3i size_;        ///< voxels per axis
        double invRes_{10.0};         ///< 1 / resolution, exactly as OctoMap computes keys
        Eigen::Vector3i originCell_;  ///< global cell index (floor(x / res)) of grid cell 0
        Eigen::Vector3i originKey_;   ///< octree key of grid cell 0
        std::vector<std::uint8_t> grid_;
        /// Per grid cell, for insertion: bits 0-1 the clamp its log-odds sits at (0 none, 1
        /// lower, 2 upper) so that updates OctoMap would ignore are skipped without a tree
        /// search; bit 2 "occupied in the current scan"; bits 3-31 the last scan (epoch_) that
        /// visited the cell, so each voxel is updated once per scan. One word: one cache miss.
        std::vector<std::uint32_t> cells_;
        std::uint32_t epoch_{0};
        std::unique_ptr<ScanBuffers> scan_;
        std::size_t knownCount_{0};
        /// linear index -> state at the time changes were last taken
        std::unordered_map<std::size_t, VoxelState> pending_;
    };
}  // namespace hire

#endif
