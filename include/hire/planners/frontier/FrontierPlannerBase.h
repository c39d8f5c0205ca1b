#ifndef HIRE_PLANNERS_FRONTIER_FRONTIER_PLANNER_BASE_H
#define HIRE_PLANNERS_FRONTIER_FRONTIER_PLANNER_BASE_H

#include <ompl/base/Planner.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hire/map/OccupancyMap.h"
#include "hire/planners/ExplorationPlanner.h"
#include "hire/planners/PlannerParams.h"
#include "hire/planners/frontier/FreeSpaceGrid.h"
#include "hire/planners/frontier/FrontierClusters.h"
#include "hire/planners/hire/InformationGain.h"

namespace hire::planners
{
    /// Tunables shared by the frontier baselines (each is also an OMPL planner parameter).
    struct FrontierPlannerParams
    {
        /// Spacing of the free-space lattice in voxels, [1, 16]; 2 = 0.2 m at the paper's 0.1 m
        /// map. Clamped so the lattice's corner rule stays exact for the robot box (FreeSpaceGrid).
        int gridStride{2};
        /// The robot plans from the nearest valid lattice cell within this distance (m), [0.05,
        /// 10]: right after take-off or beside a smoothed corner its own box may touch unknown.
        double startSearchRadius{1.0};
        /// A goal counts as reached when the flown path came this close (m), [0.01, 10].
        double goalReachedRadius{0.5};
        /// Waypoints of the returned path are at most this far apart (m), [0.1, 20]: the authors'
        /// d_max, so the trajectory optimiser gets waypoints as dense as HIRE's roadmap paths.
        double maxWaypointSpacing{1.5};
        /// IG (voxels) below which the loop calls the goal's view uninformative, [0, 1e6]. Not
        /// HIRE's kDefaultMinInformationGain: a frontier baseline picks its goal by cluster, not
        /// by gain, so a view of a small cluster can start below 500 voxels and the loop would
        /// abandon it at once, again and again (measured: corridor_static, coverage 0.45 at the
        /// 900 s limit in every seed). 50 voxels, HIRE's former threshold.
        double minInformationGain{50.0};
        void validate() const;  ///< throws InvalidInput naming the bad field
        static const ParamTable<FrontierPlannerParams> &table();  ///< keys, ranges and meanings
    };

    /// The view a frontier baseline flies to.
    struct FrontierTarget
    {
        std::size_t cluster{0};  ///< index into clusters()
        FreeSpaceGrid::Cell cell{FreeSpaceGrid::kNone};
        double yaw{0.0};  ///< camera yaw at the view (rad)
    };

    /**
     * What the frontier baselines (FrontierExploration, TourExploration) share: an OMPL planner
     * whose solve() is one exploration iteration on the current map:
     *  1. frontier clusters (FrontierClusterer; Table III row "frontier"),
     *  2. the free-space lattice and Dijkstra from the robot (row "roadmap"); path costs prefer
     *     the trajectory optimiser's static clearance (ClearanceParams), as FUEL and TARE plan on
     * an inflated map, so that the optimised trajectory exists and tracking errors stay harmless,
     *  3. the subclass picks a view to fly to (chooseTarget(); it times its own stages),
     *  4. the shortest lattice path to it, shortcut with checkMotion, with headings along the way
     *     and the view's yaw at the end (row "path").
     * It returns EXACT_SOLUTION with that path, or ABORT with explorationComplete() when no
     * reachable cluster is left (Yamauchi's termination), TIMEOUT when ptc fired first.
     *
     * Only exploration queries are answered (InformativeViewGoal or no goal); other goals give
     * UNRECOGNIZED_GOAL_TYPE. Frontier voxels are re-detected from the whole map every iteration,
     * so notifyMapChanges() needs to record nothing; notifyFlownPath() tells whether the last goal
     * was reached (then the voxels of its cluster that are still frontier get a strike).
     */
    class FrontierPlannerBase : public ompl::base::Planner, public ExplorationPlanner
    {
    public:
        FrontierPlannerBase(const ompl::base::SpaceInformationPtr &si,
                            std::shared_ptr<const OccupancyMap> map, const std::string &name);
        ~FrontierPlannerBase() override;

        void setup() override;
        void clear() override;
        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(
            const ompl::base::PlannerTerminationCondition &ptc) override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        void notifyMapChanges(const std::vector<VoxelChange> &changes) override;
        void notifyFlownPath(const std::vector<Vec3> &positions) override;
        bool explorationComplete() const override { return complete_; }
        /// Plans again on this iteration's lattice with the cells within radius of the blocked
        /// points removed; sets the solution path and returns true when a view is reachable.
        bool reselect(const std::vector<Vec3> &blocked, double radius) override;
        ComponentTimes componentTimes() const override { return times_; }
        /// Best-yaw IG (eq. 2) of a camera at p (0 outside the map's grid).
        double viewGain(const Vec3 &p) const override;
        double viewYaw(const Vec3 &p) const override;
        double minInformationGain() const override { return common_.minInformationGain; }
        /// Retires the clusters whose view lies within radius of p.
        void retireViewsNear(const Vec3 &p, double radius) override;

        FrontierPlannerParams &commonParams() { return common_; }
        FrontierClusterParams &clusterParams() { return clusterParams_; }
        ClearanceParams &clearanceParams() { return clearanceParams_; }
        InformationGainParams &gainParams() { return gainParams_; }
        void setCameraModel(const CameraModel &camera) override { gainParams_.setCamera(camera); }
        const std::vector<FrontierCluster> &clusters() const { return clusters_; }
        /// Views of the clusters found in the last iteration (cells; kNone for none).
        const std::vector<FreeSpaceGrid::Cell> &views() const { return views_; }
        const FrontierClusterer &clusterer() const { return clusterer_; }
        std::size_t iterations() const { return iteration_; }

    protected:
        /// Picks the view to fly to among clusters() given the lattice and the Dijkstra search
        /// from the robot; fills views_ (one per cluster). std::nullopt when none is reachable
        /// or ptc fired.
        virtual std::optional<FrontierTarget> chooseTarget(
            const ompl::base::PlannerTerminationCondition &ptc) = 0;

        /// Yaw facing the cluster from position p: toward its centroid, or along its outward
        /// direction when the centroid is (horizontally) within a lattice spacing of p.
        double facingYaw(const FrontierCluster &c, const Vec3 &p, double fallback) const;

        std::shared_ptr<const OccupancyMap> map_;
        FrontierPlannerParams common_;
        FrontierClusterParams clusterParams_;
        ClearanceParams clearanceParams_;
        InformationGainParams gainParams_;
        std::unique_ptr<InformationGain> gain_;
        FrontierClusterer clusterer_;
        std::vector<FrontierCluster> clusters_;
        std::vector<FreeSpaceGrid::Cell> views_;
        std::unique_ptr<FreeSpaceGrid> grid_;
        GridSearch search_;  ///< from the robot's cell
        ComponentTimes times_;

    private:
        void declareCommonParameters();
        void updateStrikes();
        /// Lattice, start cell and search from the robot; false when there is no start cell.
        bool planFromRobot(const ompl::base::PlannerTerminationCondition &ptc);
        void publish(const FrontierTarget &target);

        Vec3 robot_{Vec3::Zero()};
        double robotYaw_{0.0};
        FreeSpaceGrid::Cell startCell_{FreeSpaceGrid::kNone};
        std::optional<FrontierCluster> lastTarget_;
        Vec3 lastGoal_{Vec3::Zero()};
        bool lastGoalReached_{false};
        std::vector<Vec3> lastPath_;
        std::size_t iteration_{0};
        bool complete_{false};
    };

}  // namespace hire::planners

#endif
