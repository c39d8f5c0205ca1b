#ifndef HIRE_PLANNERS_FRONTIER_FRONTIER_EXPLORATION_H
#define HIRE_PLANNERS_FRONTIER_FRONTIER_EXPLORATION_H

#include "hire/planners/frontier/FrontierPlannerBase.h"

namespace hire::planners
{
    /// Tunables of classic frontier exploration beyond FrontierPlannerParams.
    struct FrontierExplorationParams
    {
        /// A cluster's view point is searched among the reachable lattice cells within this
        /// distance of its centroid (m), [0.1, 10]. 1.5 m = the authors' d_max. A centroid outside
        /// the valid cells' heights with no view within it is searched for farther out, by the
        /// distance the vertical field of view needs to reach it from the nearest valid height.
        double viewRadius{1.5};
        void validate() const;  ///< throws InvalidInput naming the bad field
        static const ParamTable<FrontierExplorationParams> &table();  ///< keys, ranges, meanings
    };

    /**
     * Classic frontier-based exploration (Yamauchi, "A frontier-based approach for autonomous
     * exploration", CIRA 1997), in 3-D: each iteration detects the frontier voxels (known free,
     * next to unknown), groups them into clusters, gives each cluster a view point (the reachable
     * lattice cell nearest its centroid, FrontierExplorationParams::viewRadius, from which the
     * forward camera has the centroid in its vertical field of view: Yamauchi's robot saw all
     * around, ours looks ahead, so "go to the frontier" must end where it can be seen) and flies
     * the shortest collision-free path through known free space to the view point of the nearest
     * cluster by path length, facing the cluster. Clusters whose view was reached without clearing
     * them are retired after max_goal_visits visits (Yamauchi's list of inaccessible frontiers);
     * exploration is complete when no reachable cluster is left.
     *
     * Table III rows (componentTimes()): frontier = frontier detection and clustering; roadmap =
     * free-space lattice and Dijkstra from the robot; prune_ig = view points of the clusters;
     * path = choice of the nearest cluster, path extraction and shortcutting.
     *
     * Deterministic: nothing is random, so the factory's seed has no effect.
     */
    class FrontierExploration : public FrontierPlannerBase
    {
    public:
        FrontierExploration(const ompl::base::SpaceInformationPtr &si,
                            std::shared_ptr<const OccupancyMap> map);

        void setup() override;
        FrontierExplorationParams &frontierParams() { return params_; }
        const FrontierExplorationParams &frontierParams() const { return params_; }

    protected:
        std::optional<FrontierTarget> chooseTarget(
            const ompl::base::PlannerTerminationCondition &ptc) override;

    private:
        /// The view point of cluster i: among the reachable cells from which the level camera,
        /// turned toward the centroid, has it inside its vertical field of view and range, the
        /// one with the most clearance (up to the wanted one, in whole voxels), then nearest the
        /// centroid; the same order over all reachable cells when no cell sees the centroid;
        /// FreeSpaceGrid::kNone when no reachable cell is near.
        FreeSpaceGrid::Cell clusterView(std::size_t i) const;

        FrontierExplorationParams params_;
    };
}  // namespace hire::planners

#endif
