#ifndef HIRE_PLANNERS_TOUR_VIEWPOINT_SAMPLER_H
#define HIRE_PLANNERS_TOUR_VIEWPOINT_SAMPLER_H

#include <optional>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/frontier/FreeSpaceGrid.h"
#include "hire/planners/frontier/FrontierClusters.h"

namespace hire::planners
{
    /// Tunables of coverage-based view point selection (FUEL, Zhou et al. 2021, Sec. IV-B; its
    /// defaults where they exist; camera of paper Table I).
    struct ViewpointParams
    {
        double radiusMin{0.5};        ///< nearest candidate ring around the centroid (m), [0, 20]
        double radiusMax{2.5};        ///< farthest ring (m), [radiusMin, 20]; FUEL: 2.5
        int radialSteps{5};           ///< rings from radiusMin to radiusMax, [1, 100]
        double angularStepDeg{15.0};  ///< candidate spacing on a ring (deg), [1, 180]; FUEL: 15
        /// Candidate heights: the centroid's height plus k * heightStep for |k| <= heightSteps,
        /// so that clusters on the floor can be seen from flying height, [0, 20].
        int heightSteps{1};
        double heightStep{0.5};  ///< (m), [0.05, 5]
        /// Cluster voxels tested per candidate (an even subsample of larger clusters), [1, 1e5].
        int maxSamples{64};
        /// Views seeing fewer cluster voxels (scaled from the subsample) are dropped, [0, 1e6];
        /// FUEL's min_visib_num: 15.
        double minVisibleVoxels{15.0};
        double hfovDeg{86.0};   ///< camera horizontal field of view (deg), (0, 180); Table I
        double vfovDeg{57.0};   ///< camera vertical field of view (deg), (0, 180); Table I
        double range{5.0};      ///< camera range (m), (0, 100]; Table I
        void validate() const;  ///< throws InvalidInput naming the bad field
        static const ParamTable<ViewpointParams> &table();  ///< keys, ranges and meanings
        /// The rows a planner declares: all but the camera's, which follows the sensor.
        static const ParamTable<ViewpointParams> &plannerTable();
    };

    /// A view point chosen for a cluster.
    struct Viewpoint
    {
        FreeSpaceGrid::Cell cell{FreeSpaceGrid::kNone};
        Vec3 position{Vec3::Zero()};
        double yaw{0.0};    ///< camera yaw (rad)
        double score{0.0};  ///< seen / FreeSpaceGrid::costFactor(cell): what the choice maximises
        double seen{0.0};   ///< cluster voxels seen (estimated from the subsample)
    };

    /**
     * Picks, for one frontier cluster, the view point that sees most of it: candidates on rings
     * around the cluster centroid (FUEL's cylindrical sampling, here also at a few heights) are
     * snapped to the free-space lattice. A candidate height outside the valid cells' heights
     * (FreeSpaceGrid::heightLimits(): a cluster on the floor, the planner's floor raised over the
     * people by exploration::ExplorerParams::overflyClearance) is clamped into them, and its
     * rings move out to where the level camera's vertical field of view first reaches the
     * centroid from the clamped height (dz / tan(vfov / 2)): FUEL's rings, 0.5-2.5 m, assume
     * views at about the cluster's height, and from 2.2 m a floor cluster is in view only from
     * about 4 m. (Unclamped, such candidates snapped to invalid cells, and a cluster on the floor
     * had no view: the tour declared completion at coverage 0.73 on floorplan2_dynamic_5.) A
     * candidate counts when its cell is valid and reachable
     * (finite distance in the robot's GridSearch). Its yaw faces the mean direction to the
     * cluster's voxels; a voxel is seen when its centre is inside the pinhole frustum (hfov x
     * vfov, range) at that yaw and the voxels between are all known free (occupied and unknown
     * ones hide it). Candidates seeing fewer than minVisibleVoxels are dropped; the best of the
     * rest maximises seen / costFactor (clearance preference of the lattice), ties going to the
     * one nearer the centroid, then the lower cell index (deterministic).
     */
    class ViewpointSampler
    {
    public:
        explicit ViewpointSampler(const ViewpointParams &params = ViewpointParams());
        const ViewpointParams &params() const { return params_; }

        std::optional<Viewpoint> best(const OccupancyMap &map, const FreeSpaceGrid &grid,
                                      const GridSearch &reach,
                                      const FrontierCluster &cluster) const;

        /// Voxels of samples seen by a camera at p facing yaw.
        int countVisible(const OccupancyMap &map, const Vec3 &p, double yaw,
                         const std::vector<Eigen::Vector3i> &samples) const;

        /// True when the straight line from a to the centre of voxel target crosses only free
        /// voxels (target itself excepted); false when a leaves the map's grid.
        static bool lineOfSight(const OccupancyMap &map, const Vec3 &a,
                                const Eigen::Vector3i &target);

    private:
        ViewpointParams params_;
        double tanH_, tanV_;
    };
}  // namespace hire::planners

#endif
