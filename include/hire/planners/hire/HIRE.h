#ifndef HIRE_PLANNERS_HIRE_HIRE_H
#define HIRE_PLANNERS_HIRE_HIRE_H

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>
#include <memory>
#include <optional>
#include <unordered_set>
#include <utility>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/ExplorationPlanner.h"
#include "hire/planners/hire/FrontierRegion.h"
#include "hire/planners/hire/GainCalibration.h"
#include "hire/planners/hire/InformationGain.h"
#include "hire/planners/hire/PathSelector.h"
#include "hire/planners/hire/Roadmap.h"

namespace hire::spaces
{
    class PositionChecker;
}

namespace hire::planners
{
    class FrontierDetector;

    /// Tunables of HIRE (the authors' defaults, docs/design.md; each is also an OMPL planner
    /// parameter). The path-selection ones (Alg. 2) are inherited from PathSelectionParams.
    struct HIREParams : PathSelectionParams
    {
        int neighbours{15};             ///< k nearest for extension and connection, [1, 100]
        double minNodeDistance{0.8};    ///< d_min (m), [0.05, 10]
        double maxEdgeLength{1.5};      ///< d_max (m), [0.1, 20]
        double extensionDistance{1.0};  ///< delta (m), [0.05, 20] (not in the paper; ours)
        int frontierFailures{100};      ///< N_max frontier stage, [1, 100000]
        int localFailures{200};         ///< N_max local stage, [1, 100000]
        int globalFailures{100};        ///< N_max global stage, [1, 100000]
        double localRegionXY{5.0};      ///< local sampling half side in x, y (m), [0.5, 100]
        double localRegionZ{2.0};       ///< local sampling half side in z (m), [0.1, 100]
        double gainUpdateRadius{1.0};   ///< IG update radius around the flown path (m), [0, 50]
        /// Failed samples of the start-component expansion (reconnectStart), [0, 100000]; 0 = off.
        int reconnectFailures{500};
        /// Share of those samples moved to the height of their node (level steps), [0, 1].
        double reconnectHorizontal{0.5};
        /// Share of those samples that step from the component's node nearest a goal candidate
        /// outside it towards that goal (RRT-Connect's greedy step), [0, 1]; 0 = uniform steps
        /// from random nodes only (a component of hundreds of nodes then rarely finds the one
        /// doorway to a room whose nodes are cut off).
        double reconnectGoalBias{0.0};
        bool heuristicSampling{true};  ///< frontier stage on (false = the hire-uniform ablation)
        /// Ours: unknown voxels the view model counted from a goal the robot reached and looked
        /// from, and which stayed unknown (notifyViewTaken), no longer count in any node's
        /// information gain. false = eq. 2 counts every unknown voxel in view.
        bool forgetUnseen{true};
        /// Ours: the selected path is flown along straight shortcuts between its nodes where the
        /// validity checker passes them and they keep the smaller of the replaced nodes'
        /// clearance and shortcutClearance (PathShortcut.h); false = node to node (Alg. 2).
        bool pathShortcut{true};
        double shortcutClearance{0.5};  ///< (m), [0, 5]
        /// Ours: the candidate threshold (minInformationGain) divided by the share of their
        /// predicted gain the last gainCalibrationWindow goals got (GainCalibration), [0, 1000];
        /// 0 = the threshold as set. That share counts at least gainCalibrationFloor, (0, 1].
        int gainCalibrationWindow{10};
        double gainCalibrationFloor{0.2};
        int seed{1};  ///< planner random seed, [0, 2^31)
        /// Throws InvalidInput naming the first field out of range (or min > max edge).
        void validate() const;
        /// Keys, ranges and meanings (the OMPL parameters), PathSelectionParams' included.
        static const ParamTable<HIREParams> &table();
    };

    /// What one solve() call did: the paper's Table III component times and counts.
    struct HIREIterationStats : ComponentTimes
    {
        std::size_t frontiers{0}, added{0}, pruned{0}, gainsEvaluated{0}, candidates{0};
        std::size_t reconnected{0};  ///< nodes the start-component expansion added
        double bestGain{0}, bestScore{0};
    };

    /**
     * Heuristic-based Incremental Probabilistic Roadmap Exploration (Xu et al., paper Sec. IV).
     *
     * One solve() is one planning iteration: heuristic frontier detection (IV-A), incremental
     * roadmap construction (IV-B, Alg. 1), node pruning and information-gain update (IV-C), path
     * selection by information-gain rate (IV-D, Alg. 2). The roadmap persists across solve() calls
     * like OMPL's PRM; clear() empties it.
     *
     * Goals: with an InformativeViewGoal (or no goal) the planner explores: the solution is the
     * path of best score S = sum_i IG(n_i, heading_i) / t_est, with a yaw per waypoint. With any
     * GoalSampleableRegion (e.g. GoalState) the same roadmap answers a point-to-point query,
     * growing with uniform samples until the goal connects or the termination condition fires.
     *
     * The owner of the map tells the planner what changed between iterations
     * (notifyMapChanges, notifyFlownPath); the planner reads the map only.
     */
    class HIRE : public ompl::base::Planner, public ExplorationPlanner
    {
    public:
        HIRE(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const OccupancyMap> map);
        ~HIRE() override;

        void setup() override;
        void clear() override;
        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(
            const ompl::base::PlannerTerminationCondition &ptc) override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /// Voxel changes since the last iteration (OccupancyMap::takeChanges): newly occupied
        /// voxels prune nodes and edges; changed voxels make nearby gains stale (IV-C).
        void notifyMapChanges(const std::vector<VoxelChange> &changes) override;
        /// Positions flown since the last iteration: nodes within gainUpdateRadius get their IG
        /// re-evaluated (IV-C, "nodes close to the robot path").
        void notifyFlownPath(const std::vector<Vec3> &positions) override;

        /// Path re-selection (IV-D): selects again from the current roadmap, avoiding nodes within
        /// radius of the blocked points; no collision checks. Adds the path to the problem
        /// definition and returns true when one is found.
        bool reselect(const std::vector<Vec3> &blocked, double radius) override;

        /// True when the last exploration iteration found no informative reachable node.
        bool explorationComplete() const override { return complete_; }
        ComponentTimes componentTimes() const override { return stats_; }
        double viewGain(const Vec3 &p) const override;
        double viewYaw(const Vec3 &p) const override;
        /// minInformationGain over GainCalibration::ratio() (HIREParams::gainCalibrationWindow).
        double minInformationGain() const override;
        /// Every roadmap node carries a gain the next iteration re-evaluates: a goal left on
        /// the way keeps what its view still offers.
        bool replansOnTheWay() const override { return true; }
        /// Retires the nodes within radius of p as goals (as if visited max_goal_visits times),
        /// and every node added there later: the region stays retired until clear().
        void retireViewsNear(const Vec3 &p, double radius) override;
        /// With forget_unseen: the unknown voxels eq. 2 counts from here at this yaw (the core
        /// of the view: the bins within one of yaw's, within the range less two voxels) and that
        /// are still unknown join unseenVoxels().
        void notifyViewTaken(const Vec3 &position, double yaw) override;
        /// Voxels the information gain no longer counts (forget_unseen).
        const VoxelMask &unseenVoxels() const { return unseen_; }
        const HIREIterationStats &lastStats() const { return stats_; }
        const Roadmap &roadmap() const { return roadmap_; }
        const std::vector<FrontierRegion> &frontiers() const { return frontiers_; }
        /// Roadmap nodes of the last selected path.
        const std::vector<std::size_t> &lastPathNodes() const { return lastPath_; }

        HIREParams &hireParams() { return params_; }
        const HIREParams &hireParams() const { return params_; }
        FrontierDetectorParams &frontierParams() { return frontierParams_; }
        InformationGainParams &gainParams() { return gainParams_; }
        void setCameraModel(const CameraModel &camera) override { gainParams_.setCamera(camera); }

    private:
        void declareParameters();
        // IV-B, Alg. 1
        std::size_t connectStart(const Vec3 &p);
        void growRoadmap(const Vec3 &robot, const ompl::base::PlannerTerminationCondition &ptc);
        bool tryInsert(const Vec3 &p);
        void regionSampling(const Box3 &region, int maxFailures,
                            const ompl::base::PlannerTerminationCondition &ptc);
        void connectNewNodes(const ompl::base::PlannerTerminationCondition &ptc);
        void connectNode(std::size_t i);
        bool reconnectStart(const ompl::base::PlannerTerminationCondition &ptc);
        /// reconnectGoalBias's sample: a step of d_max from the component's node nearest a
        /// random goal candidate outside it (sets from) towards that goal, jittered.
        Vec3 stepTowardsGoal(const std::vector<std::size_t> &component,
                             const std::vector<std::size_t> &outside, std::size_t &from);
        // IV-C
        void pruneChanged();
        void updateGains(const ompl::base::PlannerTerminationCondition &ptc);
        void evaluateGain(std::size_t i);
        // IV-D, Alg. 2
        bool selectPath(std::size_t start, double startYaw,
                        const std::unordered_set<std::size_t> &excluded);
        /// Nodes added since the last call that lie in a retired region are retired as goals.
        void retireNewNodes();
        void publishPath(const std::vector<std::size_t> &path, const std::vector<double> &yaws);
        /// The path's positions with straight shortcuts (HIREParams::pathShortcut), long
        /// segments split at maxEdgeLength.
        std::vector<Vec3> shortcutPoints(const std::vector<Vec3> &points) const;
        ompl::base::PlannerStatus solvePointToPoint(
            const ompl::base::PlannerTerminationCondition &ptc);

        /// The checks of the roadmap's nodes and edges (write the checker's states: non-const).
        bool isFree(const Vec3 &p);
        /// Where nodes are sampled: the map's bounds within the state space's position bounds
        /// (a node outside the latter is never valid; e.g. below a raised floor).
        Box3 samplingBounds() const;
        bool isEdgeFree(const Vec3 &a, const Vec3 &b);
        Vec3 uniformIn(const Box3 &box);
        Vec3 uniformInBall(const Vec3 &centre, double radius);

        std::shared_ptr<const OccupancyMap> map_;
        HIREParams params_;
        FrontierDetectorParams frontierParams_;
        InformationGainParams gainParams_;
        std::unique_ptr<FrontierDetector> detector_;
        std::unique_ptr<InformationGain> gain_;
        ompl::RNG rng_;
        Roadmap roadmap_;
        std::vector<FrontierRegion> frontiers_;
        std::vector<std::size_t> newNodes_;
        std::vector<Vec3> newlyOccupied_;
        std::vector<Vec3> flown_;
        std::vector<unsigned> goalVisits_;
        /// Regions (centre, radius) of views the loop found unproductive (retireViewsNear).
        std::vector<std::pair<Vec3, double>> retiredRegions_;
        VoxelMask unseen_;               ///< notifyViewTaken()'s voxels
        std::size_t retiredChecked_{0};  ///< nodes below this index were checked against them
        std::vector<std::size_t> lastPath_;
        std::size_t startNode_{Roadmap::kNone};
        double startYaw_{0.0};
        double robotRadius_{0.0};  ///< half diagonal of the validity checker's box (m)
        std::size_t iteration_{0};
        bool complete_{false};
        HIREIterationStats stats_;
        std::unique_ptr<spaces::PositionChecker> positions_;  ///< made by setup()
        GainCalibration calibration_{0, 1.0};                 ///< made by setup()
        /// The last selection's goal gain (voxels) and the map's known voxels then, until the
        /// next solve() records their outcome.
        std::optional<std::pair<double, std::size_t>> lastSelection_;
        /// The state space's bounds the calibration's outcomes were had in: views in a space
        /// that grew (the loop gives the planner the space below the people back) are not like
        /// those before, and the calibration starts again.
        std::optional<Box3> calibratedBounds_;
    };

    using HIREPtr = std::shared_ptr<HIRE>;
}  // namespace hire::planners

#endif
