#ifndef HIRE_PLANNERS_HIRE_INFORMATION_GAIN_H
#define HIRE_PLANNERS_HIRE_INFORMATION_GAIN_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/core/Types.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/ExplorationPlanner.h"
#include "hire/planners/hire/VoxelMask.h"

namespace hire::planners
{
    /// Tunables of the information gain (paper IV-C; camera of paper Table I, docs/design.md).
    struct InformationGainParams
    {
        /// Number B of stored view directions; bin i looks at yaw i * 2 pi / B. Range [1, 4096].
        /// The authors' default 32 (they hard-coded the divisor 32; here B is used
        /// everywhere).
        int yawBins{32};
        /// Horizontal field of view of the pinhole camera (deg), range (0, 180). Paper Table I: 86.
        double hfovDeg{86.0};
        /// Vertical field of view of the pinhole camera (deg), range (0, 180). Paper Table I: 57.
        double vfovDeg{57.0};
        /// Sensor range (m): voxels whose centre is farther are not counted, range (0, 100]; the
        /// table also needs range / map resolution <= 126 (evaluate() throws otherwise).
        /// Paper Table I: 5 m (the authors' code used an optimistic 2 m, 90 x 90 deg model).
        double range{5.0};
        /// Occlusion beam width (voxels), range [1, 8]. The view space is partitioned into
        /// angular cells that are split whenever their width reaches this many voxels; every
        /// voxel is tested against the ray of its cell, so a shadow edge is placed to within
        /// about this width. Measured on the benchmark corridor (depth-camera map, 0.1 m, 16
        /// nodes x 8 bins against the exact count from the same voxel centre, rayJitter 0.5):
        /// 1 -> 0.8 % error, 3.9 table entries per visible voxel; 1.5 -> 1.0 %, 2.0;
        /// 2 -> 1.6 %, 1.5; 3 -> 2.6 %, 1.15. Time grows with the entries: 2 is the default,
        /// 1.5 the choice when accuracy matters more (worst bin 6 % instead of 21 % of the
        /// node's best bin: rays offset towards a wall seen at a grazing angle are stopped early).
        double beamWidthVoxels{2.0};
        /// Anti-aliasing of the occlusion rays, range [0, 0.5]: each cell's ray passes through a
        /// point drawn uniformly within +/- rayJitter cell widths of the cell's centre (0: the
        /// centre). A regular ray lattice aliases with the regular hit patterns depth images
        /// leave on grazed walls (every other voxel occupied); measured on the same corridor,
        /// 0.5 lowers the error at beam width 2 from 3.1 % to 1.6 %.
        double rayJitter{0.5};
        /// Unknown voxels a ray counts past a gap in a mapped surface (0: no limit, as eq. 2),
        /// range [0, 126]. Ours, beyond the paper: depth images leave holes in surfaces seen at
        /// grazing angles, and a ray through such a hole would count the unknown inside of the
        /// wall or block behind it, which no view can reveal. A gap is where a ray leaves free
        /// space into an unknown voxel that is, or whose free predecessor on the ray is,
        /// occupied on two or more of its faces (a hole in a face; evaluate()).
        int surfaceGapDepth{0};
        /// Seed of the ray jitter: the table, hence every result, is the same for the same seed.
        std::uint64_t seed{1};
        /// Field of view and range from camera (ExplorationPlanner::setCameraModel).
        void setCamera(const CameraModel &camera);
        /// Throws InvalidInput naming the first bad field.
        void validate() const;
        /// Keys, ranges and meanings of every field but the seed.
        static const ParamTable<InformationGainParams> &table();
        /// The rows a planner declares as its OMPL parameters: all but the camera model's, which
        /// follows the configured sensor.
        static const ParamTable<InformationGainParams> &plannerTable();
    };

    /**
     * IG(n, phi) at B yaw bins (paper IV-C: "we discrete the view angles to store the information
     * gain and use interpolation to find the information gain at any angle").
     */
    class YawGains
    {
    public:
        YawGains() = default;
        /// Takes the per-bin values; bin i is at yaw i * 2 pi / values.size().
        explicit YawGains(std::vector<double> values) : values_(std::move(values)) {}

        const std::vector<double> &values() const { return values_; }
        std::size_t bins() const { return values_.size(); }
        double operator[](std::size_t i) const { return values_[i]; }

        /// Linear interpolation between the two bins around yaw, circularly (any finite yaw, rad).
        /// Returns 0 when there are no bins; throws InvalidInput for a non-finite yaw.
        double at(double yaw) const { return interpolate(values_, yaw); }

        /// (yaw in (-pi, pi], value) of the best bin; the first one on ties; (0, 0) when empty.
        std::pair<double, double> best() const { return best(values_); }

        /// at() and best() on a plain vector (the planner stores per-node gains as one).
        static double interpolate(const std::vector<double> &values, double yaw);
        static std::pair<double, double> best(const std::vector<double> &values);

    private:
        std::vector<double> values_;
    };

    /**
     * Information gain of a camera view (paper IV-C, eq. 2):
     *   IG(n, phi) = |{ v in V_unknown : v in sensorRange(n, phi) }|,
     * the number of unknown voxels that the pinhole camera (hfov x vfov, range), mounted level
     * on the UAV at n and facing yaw phi, would see.
     *
     * Model:
     *  - a voxel is in view when its centre c satisfies, with d = c - n split into forward f,
     *    left l and up u components: f > 0, |l| <= f tan(hfov/2), |u| <= f tan(vfov/2) and
     *    |d| <= range;
     *  - it is visible when the segment from n to c crosses no occupied voxel. Unknown and free
     *    voxels do not occlude: unknown space is what the view is meant to reveal, and treating
     *    it as opaque would make every unexplored region look worthless from outside;
     *  - with surfaceGapDepth = k > 0 (ours), a ray that leaves free space through a gap in a
     *    mapped surface (it enters an unknown voxel, or leaves a free one, that is occupied on
     *    two or more faces) counts only the first k unknown voxels behind it, then is hidden;
     *  - voxels outside the map's dense grid (bounds()) are not counted (a segment between two
     *    grid points never leaves the grid).
     *
     * Method of evaluate() (ours; exact frustum, approximate occlusion, every voxel read once):
     *  - a table, built once per map resolution, lists every voxel offset that some yaw can see
     *    with the yaw bins that see it. For a voxel at azimuth theta, horizontal distance rho
     *    and height u, the bins seeing it are those with |phi_i - theta| <= min(hfov/2,
     *    acos(|u| / (rho tan(vfov/2)))): the pinhole's vertical limit |u| <= f tan(vfov/2) with
     *    f = rho cos(theta - phi) handled exactly. Each visible voxel adds +1/-1 to a circular
     *    difference array, so all B bins cost O(1) per voxel;
     *  - occlusion: azimuth x elevation cells, refined with distance so that a cell is never
     *    wider than beamWidthVoxels, partition the view space; each cell's voxels are tested
     *    against the voxels its ray (through a seeded random point of the cell) crosses: an
     *    occupied one hides the rest of the cell and all its sub-cells, which the table skips in
     *    one jump;
     *  - the camera sits at the centre of the voxel containing n (the table is relative to it),
     *    and its own voxel is never counted.
     * Measured agreement with bruteForce(), which uses the exact position (test_information_gain,
     * hand-made maps, bins seeing >= 5 % of the best one): exact on open space and under the
     * vertical limit; <= 1.4 % with random clutter and in a half-explored room from a voxel
     * centre, 6.6 % off-centre (the snapping); 4.4 % on the bin that sees a 1 m door at the edge
     * of its field of view. On depth-camera maps (bench_planners_information_gain): summed over
     * bins 1.6 % in a corridor (plus 2.3 % from the snapping); in a well explored office or
     * maze, where what is left unknown is mostly wall interiors seen through gaps at grazing
     * angles, 13-14 % of small counts: there the exact count itself changes by up to 2x when the
     * camera moves 3 cm.
     */
    class InformationGain
    {
    public:
        /// Validates params (throws InvalidInput naming the bad field).
        explicit InformationGain(const InformationGainParams &params = InformationGainParams());
        ~InformationGain();

        const InformationGainParams &params() const { return params_; }

        /// IG at every yaw bin for a camera at position (must be finite and inside the map's
        /// grid, else InvalidInput). Unknown voxels in unseen (when given) do not count; they
        /// do not occlude either. Thread-safe; the first call for a resolution builds the table.
        YawGains evaluate(const OccupancyMap &map, const Vec3 &position,
                          const VoxelMask *unseen = nullptr) const;

        /// (yaw in (-pi, pi], IG) of the best view from position (YawGains::best of
        /// evaluate()); (NaN, 0) where position is not finite or lies outside the map's bounds.
        std::pair<double, double> bestView(const OccupancyMap &map, const Vec3 &position,
                                           const VoxelMask *unseen = nullptr) const;

        /// The unknown voxels (grid indices) that evaluate() counts for the camera at position
        /// with every yaw bin within marginBins of the bin nearest yaw (the core of the view,
        /// robust to a yaw that is a little off), and whose centres lie within reach (m) of
        /// the camera voxel's centre. Evaluated after the robot has looked from there, these are
        /// the voxels the model says it saw and the map did not get: unknown voxels the camera
        /// cannot turn known as the model assumes (inside walls, behind holes in a surface).
        std::vector<Eigen::Vector3i> unseenInView(const OccupancyMap &map, const Vec3 &position,
                                                  double yaw, int marginBins, double reach) const;

        /// Exact IG at one yaw: every voxel in range is tested against the pinhole frustum from
        /// the exact position and walked to with an exact voxel traversal (slow; for tests).
        std::size_t bruteForce(const OccupancyMap &map, const Vec3 &position, double yaw) const;

        /// Builds the table for a resolution ahead of the first evaluate() (optional).
        void prepare(double resolution) const;

        /// Table entries for a resolution (builds it if needed): evaluate() reads at most this
        /// many voxels (fewer where occupied voxels or the map bounds cut cells short).
        std::size_t tableSize(double resolution) const;

        /// Convenience forwards to YawGains (the planner stores gains as plain vectors).
        double interpolate(const std::vector<double> &gains, double yaw) const
        {
            return YawGains::interpolate(gains, yaw);
        }
        std::pair<double, double> best(const std::vector<double> &gains) const
        {
            return YawGains::best(gains);
        }

        struct Table;  ///< the precomputed view table (InformationGain.cpp)

    private:
        std::shared_ptr<const Table> table(double resolution) const;
        /// Grid cell of the camera (position finite and in the grid, else InvalidInput).
        static Eigen::Vector3i cameraCell(const OccupancyMap &map, const Vec3 &position);
        /// The table walk with occlusion: visit(entry, cell, state) for every voxel in view that
        /// is not occupied (InformationGain.cpp).
        template <typename Visit>
        static void walk(const OccupancyMap &map, const Eigen::Vector3i &c, const Table &t,
                         int gapDepth, Visit &&visit);
        template <bool StopAtGaps, typename Visit>
        static void walkTable(const OccupancyMap &map, const Eigen::Vector3i &c, const Table &t,
                              int gapDepth, Visit &visit);

        InformationGainParams params_;
        mutable std::mutex mutex_;
        mutable std::shared_ptr<const Table> table_;  ///< for the last resolution asked
    };
}  // namespace hire::planners

#endif
