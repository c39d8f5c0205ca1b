#ifndef HIRE_PLANNERS_HIRE_PATH_SELECTOR_H
#define HIRE_PLANNERS_HIRE_PATH_SELECTOR_H

#include <functional>
#include <optional>
#include <unordered_set>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/planners/ExplorationPlanner.h"
#include "hire/planners/hire/Roadmap.h"

namespace hire::planners
{
    /// Tunables of Alg. 2 (the authors' code).
    struct PathSelectionParams
    {
        double alpha{0.5};      ///< candidates while IG >= alpha * IG_max, [0, 1]
        int maxCandidates{10};  ///< candidates scored, [1, 1000]
        /// Besides them, the goals nearest by roadmap distance also scored, [0, 1000]; 0 = the
        /// paper's Alg. 2 (ours: see PathSelector).
        int nearCandidates{10};
        /// IG (voxels) below which a node is no candidate, [0, 1e6].
        double minInformationGain{kDefaultMinInformationGain};
        double maxVelocity{1.0};  ///< t_est linear speed (m/s), [0.01, 20]
        double maxYawRate{0.8};   ///< t_est yaw rate (rad/s), [0.01, 20]
        double minPathTime{0.1};  ///< lower bound of t_est (s), [1e-3, 10]
        int maxGainRefresh{30};   ///< stale candidates re-evaluated per selection, [0, 10000]
        int maxGoalVisits{3};     ///< nodes reached this often as goals are retired, [1, 1000]
        /// Weight of the gains of the waypoints before the goal in S (eq. 3), [0, 1]; 1 = the
        /// paper (ours: see PathSelector).
        double waypointGainWeight{1.0};
        /// Goals taken in the order of a tour over goal regions; false = the paper (ours: see
        /// PathSelector).
        bool tourOrder{true};
        double tourRegionRadius{6.0};  ///< radius of a goal region of that tour (m), [0.1, 50]
        int tourMaxRegions{40};        ///< regions in that tour at most, [2, 500]
        /// A region enters that tour when its seed's IG is at least this share of IG_max, [0, 1].
        double tourMinShare{0.1};
        /// Goals this close to the start along the roadmap (m) come before the tour's first
        /// region, whatever their share, [0, 50]; 0 = off (ours: a room's small pockets are
        /// taken while the robot is there, not in a tail across the map).
        double tourLocalRadius{3.0};
        /// Keys, ranges and meanings (HIRE's OMPL parameters; HIREParams::table inherits them).
        static const ParamTable<PathSelectionParams> &table();
    };

    /// The path Alg. 2 chose: roadmap nodes from the start, a yaw per node, its score S.
    struct SelectedPath
    {
        std::vector<std::size_t> nodes;
        std::vector<double> yaws;
        double score{0.0};
    };

    /**
     * Path selection by information-gain rate (paper IV-D, Alg. 2): nodes leave the max-priority
     * queue PQ_ig by best-yaw gain while IG >= alpha * IG_max; the shortest roadmap path to each
     * is scored with S = sum_i IG(n_i, heading to n_{i+1}) / t_est (eq. 3; last node at its best
     * yaw) and the best path wins. No collision checks: roadmap edges are collision-free.
     *
     * Ours, beyond the paper: the nearCandidates goals nearest to the start along the roadmap
     * are scored too, whatever their gain. Late in a mission every remaining gain is small and
     * alpha * IG_max keeps only the largest, wherever they are; without the near goals the
     * robot crosses the map for a view worth little more than the one beside it.
     *
     * waypointGainWeight scales the waypoints' terms of eq. 3 (the goal's counts whole). Nodes
     * along a path lie a metre or so apart and see, facing along it, much the same unknown space:
     * the sum counts it once per waypoint, so a long path scores as if it saw several times what
     * it can, and late in a mission the robot crossed the map for it (0 scores the goal's gain
     * per second of flight).
     *
     * Tour order (ours, tourOrder): late in a mission the remaining gains are
     * small pockets spread over the map, and a rate that looks one goal ahead flies between them
     * in whatever order their gains happen to rank (FUEL's and TARE's point: without a global
     * order the robot leaves regions behind and comes back). The candidates are grouped into
     * regions (highest gain first; a node joins the first region whose seed lies within
     * tourRegionRadius), an open tour from the start through the regions' seeds is solved over
     * roadmap distances (OpenTour), and the goal is the best-scoring node (eq. 3) of the
     * tour's first region. Eq. 3 still chooses within a region and the path there; the tour
     * only decides which region is next (FUEL's split of a global tour and a local choice).
     */
    class PathSelector
    {
    public:
        /// Re-evaluates node i's gains if they are stale; returns true when it did (lazy refresh).
        using RefreshFunction = std::function<bool(std::size_t)>;
        /// IG of node i at yaw.
        using GainAt = std::function<double(std::size_t, double)>;

        explicit PathSelector(const PathSelectionParams &params = PathSelectionParams())
            : params_(params)
        {
        }

        /// Selects from start (robot yaw startYaw), never through or to excluded nodes.
        /// goalVisits (indexed by node) retires over-visited goals. Fills the diagnostics.
        std::optional<SelectedPath> select(const Roadmap &roadmap, std::size_t start,
                                           double startYaw,
                                           const std::unordered_set<std::size_t> &excluded,
                                           const std::vector<unsigned> &goalVisits,
                                           const GainAt &gainAt, const RefreshFunction &refresh);

        /// True when node i may be a goal: alive, not retired by goalVisits, IG >= the minimum.
        /// (select() also requires it reachable and not excluded.)
        bool isGoalCandidate(const Roadmap &roadmap, std::size_t i,
                             const std::vector<unsigned> &goalVisits) const;

        /// Score S of a node path (yaws: heading per node, last at its best yaw).
        double score(const Roadmap &roadmap, const std::vector<std::size_t> &path, double startYaw,
                     const GainAt &gainAt, std::vector<double> &yaws) const;

        int lastCandidates() const { return candidates_; }
        double lastBestGain() const { return bestGain_; }

    private:
        /// Scores the roadmap path start..goal (predecessor of start's shortest paths) and keeps
        /// it in best when it scores higher.
        void keepIfBetter(const Roadmap &roadmap, std::size_t start, std::size_t goal,
                          const std::vector<std::size_t> &predecessor, double startYaw,
                          const GainAt &gainAt, std::optional<SelectedPath> &best) const;
        /// Ours (nearCandidates): the nearest eligible nodes not yet scored, by path distance
        /// from the start (ties: the lower index), each refreshed if stale and, still eligible,
        /// passed to consider; at most nearCandidates of them.
        void considerNearest(const Roadmap &roadmap, const std::vector<double> &distance,
                             const std::unordered_set<std::size_t> &scored,
                             const std::function<bool(std::size_t)> &eligible,
                             const std::function<bool(std::size_t)> &refresh,
                             const std::function<void(std::size_t)> &consider) const;
        /// The tour-order choice: the best-scoring node of the first region of a tour from start
        /// through the regions of the eligible nodes; nullopt when no node is eligible.
        std::optional<SelectedPath> selectByTour(const Roadmap &roadmap, std::size_t start,
                                                 double startYaw,
                                                 const std::unordered_set<std::size_t> &excluded,
                                                 const std::vector<double> &distance,
                                                 const std::vector<std::size_t> &predecessor,
                                                 const std::function<bool(std::size_t)> &eligible,
                                                 const std::function<bool(std::size_t)> &refresh,
                                                 const GainAt &gainAt, double gainMax);

        PathSelectionParams params_;
        int candidates_{0};
        double bestGain_{0.0};
    };
}  // namespace hire::planners

#endif
