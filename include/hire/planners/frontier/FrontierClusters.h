#ifndef HIRE_PLANNERS_FRONTIER_FRONTIER_CLUSTERS_H
#define HIRE_PLANNERS_FRONTIER_FRONTIER_CLUSTERS_H

#include <ompl/base/PlannerTerminationCondition.h>
#include <cstdint>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/map/OccupancyMap.h"

namespace hire::planners
{
    /// Tunables of classic frontier detection and clustering (Yamauchi 1997, in 3-D; the
    /// splitting of large clusters is FUEL's, Zhou et al. 2021).
    struct FrontierClusterParams
    {
        /// Connected components with fewer frontier voxels are ignored as noise, [1, 1e6]. FUEL's
        /// cluster_min is 100 voxels at 0.1 m; 50 (0.5 m^2 of frontier surface) keeps the small
        /// patches behind furniture that a 0.95 coverage needs.
        int minClusterSize{50};
        /// Components whose voxels reach farther than half this from their centroid are split
        /// in two across their principal axis, recursively (m), [0.2, 1000]. FUEL: 2 m. Without
        /// it the frontier ring around the robot would be one cluster centred on the robot.
        double maxClusterExtent{2.0};
        /// A cluster whose view was reached and whose voxels are still frontier gets a strike per
        /// voxel; voxels with this many strikes are retired (never frontier again): Yamauchi's
        /// "inaccessible frontier" list, for unknown space no view can reveal, [1, 100].
        int maxGoalVisits{2};
        void validate() const;  ///< throws InvalidInput naming the bad field
        static const ParamTable<FrontierClusterParams> &table();  ///< keys, ranges and meanings
    };

    /// One cluster of frontier voxels.
    struct FrontierCluster
    {
        std::vector<Eigen::Vector3i> voxels;  ///< map grid indices (OccupancyMap::gridSize())
        Vec3 centroid{Vec3::Zero()};          ///< mean voxel centre
        /// Mean direction from the voxels to their unknown face neighbours (unit, or zero when they
        /// cancel): where the unknown space lies.
        Vec3 outward{Vec3::Zero()};
    };

    /**
     * Classic frontier detection: frontier voxels are known-free voxels of the map's dense grid
     * with at least one unknown face neighbour (6-adjacency) inside the grid; they are grouped into
     * 26-connected components, components smaller than minClusterSize are dropped and large ones
     * split (FrontierClusterParams). The whole grid is scanned every call, as Yamauchi's
     * detector scans its evidence grid.
     *
     * Keeps the per-voxel strike counts that retire frontier voxels no view can clear.
     */
    class FrontierClusterer
    {
    public:
        explicit FrontierClusterer(const FrontierClusterParams &params = FrontierClusterParams());

        const FrontierClusterParams &params() const { return params_; }
        /// Validates and replaces the parameters (strikes are kept).
        void setParams(const FrontierClusterParams &params);

        /// Clusters of the current map; false (and what was found so far) when ptc fired.
        bool detect(const OccupancyMap &map, const ompl::base::PlannerTerminationCondition &ptc,
                    std::vector<FrontierCluster> &clusters);

        /// True when the grid voxel is free, not retired and has an unknown face neighbour.
        bool isFrontier(const OccupancyMap &map, const Eigen::Vector3i &idx) const;

        /// The cluster's view was reached: every voxel of it that is still frontier gets a strike.
        void strike(const OccupancyMap &map, const FrontierCluster &cluster);
        /// Retires every voxel of the cluster at once.
        void retire(const OccupancyMap &map, const FrontierCluster &cluster);
        std::size_t retiredCount() const { return retired_; }
        /// Forgets all strikes.
        void clear();

    private:
        std::size_t linear(const OccupancyMap &map, const Eigen::Vector3i &idx) const;
        void ensureSize(const OccupancyMap &map);
        /// Splits a component recursively and appends the pieces to out.
        void split(const OccupancyMap &map, std::vector<Eigen::Vector3i> voxels,
                   std::vector<FrontierCluster> &out) const;
        FrontierCluster summarise(const OccupancyMap &map,
                                  std::vector<Eigen::Vector3i> voxels) const;

        FrontierClusterParams params_;
        Eigen::Vector3i size_{Eigen::Vector3i::Zero()};
        std::vector<std::uint8_t> strikes_;  ///< per grid voxel
        std::size_t retired_{0};
    };
}  // namespace hire::planners

#endif
