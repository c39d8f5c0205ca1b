#ifndef HIRE_PLANNERS_TOUR_TOUR_EXPLORATION_H
#define HIRE_PLANNERS_TOUR_TOUR_EXPLORATION_H

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>

#include "hire/planners/frontier/FrontierPlannerBase.h"
#include "hire/planners/tour/ViewpointSampler.h"

namespace hire::planners
{
    /// Tunables of the tour beyond FrontierPlannerParams and ViewpointParams.
    struct TourParams
    {
        int maxTwoOptPasses{100};  ///< 2-opt sweeps over the tour per iteration, [0, 1e6]
        void validate() const;     ///< throws InvalidInput naming the bad field
        static const ParamTable<TourParams> &table();  ///< keys, ranges and meanings
    };

    /**
     * Tour-based frontier exploration in the style of FUEL (Zhou et al., RA-L 2021) and TARE (Cao
     * et al., RSS 2021), reduced to their global layer: every iteration
     *  1. detects and clusters the frontier (FrontierClusterer, FUEL's splitting of big
     *     clusters),
     *  2. gives every cluster the view point that sees most of it (ViewpointSampler: FUEL's
     *     cylindrical candidates, a direct visibility count); a cluster whose voxels did not
     *     change keeps its view point while it stays valid and reachable, as in FUEL,
     *  3. computes path costs through known free space between the robot and all view points
     *     (Dijkstra on the free-space lattice from each new view point; costs between view
     *     points that persist from the last iteration are reused, as FUEL reuses the costs of
     *     unchanged clusters: they may be stale by what the map learnt since),
     *  4. orders the view points into a global open tour from the robot (nearest neighbour +
     *     2-opt, TourSolver), recomputed from scratch every iteration,
     *  5. flies the shortest path to the first view point of the tour, ending at its yaw.
     * Not included: FUEL's local refinement of the next few views with yaw-aware costs, TARE's
     * local coverage planner. Exploration is complete when no cluster has a reachable view point
     * seeing at least min_visible_voxels of it.
     *
     * Table III rows (componentTimes()): frontier = detection and clustering; roadmap = lattice,
     * Dijkstra from the robot and the view-point distance matrix; prune_ig = view point sampling
     * and visibility counts (the information stage); path = tour and path extraction. When ptc
     * fires while the matrix is computed, the missing entries are straight-line distances (lower
     * bounds) so that the iteration still returns a tour.
     *
     * Deterministic: nothing is random, so the factory's seed has no effect.
     */
    class TourExploration : public FrontierPlannerBase
    {
    public:
        TourExploration(const ompl::base::SpaceInformationPtr &si,
                        std::shared_ptr<const OccupancyMap> map);

        void setup() override;
        TourParams &tourParams() { return params_; }
        ViewpointParams &viewpointParams() { return viewParams_; }
        /// Cluster indices in the order of the last tour (the first is the target).
        const std::vector<std::size_t> &lastTour() const { return tour_; }
        /// Path length of the last tour from the robot (m).
        double lastTourLength() const { return tourLength_; }
        /// Camera yaw at each cluster's view of the last iteration (rad).
        const std::vector<double> &viewYaws() const { return viewYaws_; }
        /// Dijkstra searches the last distance matrix needed (the rest came from the cache).
        int lastMatrixSearches() const { return matrixSearches_; }
        void clear() override;

    protected:
        std::optional<FrontierTarget> chooseTarget(
            const ompl::base::PlannerTerminationCondition &ptc) override;

    private:
        /// Path lengths between the robot (row 0) and the views of the clusters in idx.
        Eigen::MatrixXd distanceMatrix(const std::vector<std::size_t> &idx,
                                       const ompl::base::PlannerTerminationCondition &ptc);

        /// Identity of a cluster across iterations: a hash of its voxels.
        static std::uint64_t clusterKey(const FrontierCluster &c);

        TourParams params_;
        ViewpointParams viewParams_;
        std::unique_ptr<ViewpointSampler> sampler_;
        std::vector<double> viewYaws_;
        std::vector<std::size_t> tour_;
        double tourLength_{0.0};
        /// Lattice path cost between two view cells (key: smaller cell << 32 | larger cell).
        std::unordered_map<std::uint64_t, double> costCache_;
        /// View point of each cluster of the last iteration, by clusterKey().
        std::unordered_map<std::uint64_t, Viewpoint> viewCache_;
        int matrixSearches_{0};
    };
}  // namespace hire::planners

#endif
