#ifndef HIRE_PLANNERS_NBVP_NBVP_H
#define HIRE_PLANNERS_NBVP_NBVP_H

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>
#include <memory>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/ExplorationPlanner.h"
#include "hire/planners/hire/InformationGain.h"

namespace hire::spaces
{
    class PositionChecker;
}

namespace hire::planners
{
    /// Tunables of the receding-horizon next-best-view planner (each is also an OMPL parameter).
    struct NBVPParams
    {
        /// RRT extension range: longest tree edge (m), [0.1, 20]. Bircher et al.'s nbvplanner
        /// uses 1 m; 1.5 m is the authors' d_max, HIRE's edge length, for a like-for-like budget.
        double maxEdgeLength{1.5};
        /// Nodes the tree gets before the best branch may be taken (N_init), [1, 1e5];
        /// nbvplanner: 15.
        int initialNodes{15};
        /// Tree size at which growth stops even when no node has gain >= min_branch_gain
        /// (nbvplanner's cut-off N_TOL), [1, 1e6]. Large so that the tree can reach unknown
        /// space left far away (the 41 m corridor of the paper's worlds).
        int maxNodes{1500};
        /// Consecutive failed extensions (state or edge invalid) that end growth, [1, 1e7].
        int maxFailures{5000};
        /// lambda of the gain discount exp(-lambda * path cost) (1/m), [0, 10]; Bircher: 0.5.
        double lambda{0.5};
        /// g_zero: a branch is informative when its gain reaches this (voxels, discounted),
        /// [0, 1e6]. A 50-voxel view one edge away (50 exp(-lambda d_max)); kept when HIRE's
        /// threshold went to 500 voxels (kDefaultMinInformationGain): NBVP's tree already stops
        /// short of far unknown space on the maze, a higher g_zero would stop it sooner.
        double minBranchGain{25.0};
        /// Consecutive iterations without an informative branch that end exploration, [1, 100].
        int completeAfter{3};
        /// Nodes must be at least this far from mapped obstacles (distance field), and so must
        /// every point of an edge as far as its start allows (m), [0, 5]: the trajectory
        /// optimiser's hard static margin (ExplorerParams::kStaticHardMargin) plus half a voxel,
        /// as nbvplanner inflates the robot's box by a safety margin. The same as the frontier
        /// baselines (ClearanceParams::minClearance).
        double minClearance{0.45};
        /// Samples are drawn this far inside the bottom and top of the map bounds (m), [0, 5]:
        /// nbvplanner's sampling box with flight altitude limits; the floor lies below the
        /// bounds, unseen by the distance field. The same as the frontier baselines.
        double heightMargin{0.5};
        /// When the robot's own pose is not valid the tree is rooted at the nearest valid point
        /// of a voxel lattice within this distance (m), [0.05, 10].
        double startSearchRadius{1.0};
        int seed{1};                                   ///< random seed, [0, 2^31)
        void validate() const;                         ///< throws InvalidInput naming the bad field
        static const ParamTable<NBVPParams> &table();  ///< keys, ranges and meanings
    };

    /// One RRT node.
    struct NBVPNode
    {
        Vec3 position{Vec3::Zero()};
        double yaw{0.0};        ///< sampled uniformly (the camera yaw of the view)
        std::size_t parent{0};  ///< index of the parent (the root is its own parent)
        double cost{0.0};       ///< path length from the root (m)
        double viewGain{0.0};   ///< unknown voxels visible at yaw (eq. 2 of the HIRE paper)
        double gain{0.0};       ///< Gain(n) = Gain(parent) + viewGain exp(-lambda cost)
    };

    /// What one solve() did.
    struct NBVPStats : ComponentTimes
    {
        std::size_t nodes{0}, reused{0}, gainsEvaluated{0};
        double bestGain{0.0};
    };

    /**
     * Receding-horizon next-best-view planner (Bircher, Kamel, Alexis, Oleynikova, Siegwart,
     * "Receding Horizon Next-Best-View Planner for 3D Exploration", ICRA 2016), as an OMPL
     * planner. Each solve() is one iteration:
     *  - an RRT grows from the robot's pose through free space: uniform samples in the map bounds,
     *    the nearest node is extended toward them by at most max_edge_length, the new node gets a
     *    uniformly random yaw and is kept when its state and the edge are valid (si->isValid,
     *    si->checkMotion) and keep min_clearance (samples stay height_margin inside the bounds'
     *    bottom and top). The rest of the previous best branch seeds the tree first (each node
     *    and edge re-checked against the current map);
     *  - every node's gain is Gain(n) = Gain(parent) + IG(n, yaw) exp(-lambda c(n)), with IG the
     *    unknown voxels the camera would see (InformationGain at the node's yaw) and c(n) the
     *    path length from the root;
     *  - growth continues until the tree has initial_nodes nodes and some node reaches
     *    min_branch_gain, or max_nodes nodes, max_failures failures in a row, or ptc;
     *  - the best branch (root to the node of largest Gain) is taken and only its first edge is
     *    returned: the path [start, first node] with the node's yaw.
     * No informative branch: ABORT (the robot waits and the next tree is drawn afresh); after
     * complete_after such iterations in a row explorationComplete() turns true.
     *
     * retireViewsNear() is not overridden: the tree is drawn afresh each iteration and Bircher et
     * al. keep no memory of views. minInformationGain() is 0: NBVP executes each first edge to its
     * end (its goal is a step of a branch, not a view that must stay informative), so the loop
     * never abandons it for a low IG.
     *
     * Table III rows (componentTimes()): frontier = 0 (no frontier stage); roadmap = tree growth
     * and re-checking the kept branch (sampling, nearest node, collision checks); prune_ig = the
     * nodes' information gain; path = choice of the best branch and the returned path.
     */
    class NBVP : public ompl::base::Planner, public ExplorationPlanner
    {
    public:
        NBVP(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const OccupancyMap> map);
        ~NBVP() override;

        void setup() override;
        void clear() override;
        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(
            const ompl::base::PlannerTerminationCondition &ptc) override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        void notifyMapChanges(const std::vector<VoxelChange> &changes) override;
        void notifyFlownPath(const std::vector<Vec3> &positions) override;
        bool explorationComplete() const override { return complete_; }
        /// The best branch of the last tree whose first node is farther than radius from every
        /// blocked point; its first edge becomes the solution path.
        bool reselect(const std::vector<Vec3> &blocked, double radius) override;
        ComponentTimes componentTimes() const override { return stats_; }
        double viewGain(const Vec3 &p) const override;
        double viewYaw(const Vec3 &p) const override;
        double minInformationGain() const override { return 0.0; }

        NBVPParams &nbvpParams() { return params_; }
        const NBVPParams &nbvpParams() const { return params_; }
        InformationGainParams &gainParams() { return gainParams_; }
        void setCameraModel(const CameraModel &camera) override { gainParams_.setCamera(camera); }
        const NBVPStats &lastStats() const { return stats_; }
        const std::vector<NBVPNode> &tree() const { return tree_; }
        /// Node indices of the last best branch (root first).
        const std::vector<std::size_t> &bestBranch() const { return branch_; }

    private:
        void declareParameters();
        // The checks below write the position checker's states: non-const.
        bool isFree(const Vec3 &p);
        /// Collision-free (si->checkMotion) and clear: every point at least min(min_clearance,
        /// clearance at a) from mapped obstacles, sampled at the map resolution.
        bool isEdgeFree(const Vec3 &a, const Vec3 &b);
        /// Valid state with min_clearance.
        bool isNodeFree(const Vec3 &p);
        /// Root position: the robot's, or the nearest valid lattice point near it.
        bool findRoot(const Vec3 &robot, Vec3 &root);
        std::size_t addNode(const Vec3 &p, double yaw, std::size_t parent);
        void reuseBranch(const ompl::base::PlannerTerminationCondition &ptc);
        void grow(const ompl::base::PlannerTerminationCondition &ptc);
        std::size_t nearest(const Vec3 &p) const;
        /// Node indices root..node.
        std::vector<std::size_t> branchTo(std::size_t node) const;
        void publish(const std::vector<std::size_t> &branch);

        std::shared_ptr<const OccupancyMap> map_;
        NBVPParams params_;
        InformationGainParams gainParams_;
        std::unique_ptr<InformationGain> gain_;
        ompl::RNG rng_;
        std::vector<NBVPNode> tree_;
        std::vector<std::size_t> branch_;
        std::vector<NBVPNode> kept_;  ///< rest of the last best branch (after its first node)
        Vec3 start_{Vec3::Zero()};
        double startYaw_{0.0};
        std::size_t iteration_{0};
        int lowGainIterations_{0};
        bool complete_{false};
        NBVPStats stats_;
        double growMs_{0.0}, gainMs_{0.0};
        std::unique_ptr<spaces::PositionChecker> positions_;  ///< made by setup()
    };

    using NBVPPtr = std::shared_ptr<NBVP>;
}  // namespace hire::planners

#endif
