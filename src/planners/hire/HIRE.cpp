#include "hire/planners/hire/HIRE.h"
#include "hire/core/Stopwatch.h"
#include "hire/planners/hire/FrontierDetector.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <cmath>
#include <limits>

#include "hire/planners/PlannerParams.h"
#include "hire/planners/RandomPoint.h"
#include "hire/planners/hire/FrontierValidStateSampler.h"
#include "hire/spaces/PositionChecker.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    namespace
    {
        /// HIRE's InformationGainParams::surfaceGapDepth (ours): rays count two unknown voxels
        /// past a hole in a mapped surface. The struct's 0 (eq. 2) stays the baselines' gain and
        /// hire-paper's (PlannerFactory); docs/design.md has the measurements.
        constexpr int kSurfaceGapDepth = 2;
    }  // namespace

    const ParamTable<HIREParams> &HIREParams::table()
    {
        using P = HIREParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .integer("neighbours", &P::neighbours, R::closed(1, 100), "HIREParams::neighbours",
                         "k nearest nodes for extension and connection")
                .real("min_node_distance", &P::minNodeDistance, R::closed(0.05, 10),
                      "HIREParams::minNodeDistance", "d_min: least distance between nodes (m)")
                .real("max_edge_length", &P::maxEdgeLength, R::closed(0.1, 20),
                      "HIREParams::maxEdgeLength", "d_max: longest roadmap edge (m)")
                .real("extension_distance", &P::extensionDistance, R::closed(0.05, 20),
                      "HIREParams::extensionDistance",
                      "delta: a sample farther from its nearest node is moved this close (m; ours)")
                .integer("frontier_failures", &P::frontierFailures, R::closed(1, 1e5),
                         "HIREParams::frontierFailures", "N_max of the frontier sampling stage")
                .integer("local_failures", &P::localFailures, R::closed(1, 1e5),
                         "HIREParams::localFailures", "N_max of the local sampling stage")
                .integer("global_failures", &P::globalFailures, R::closed(1, 1e5),
                         "HIREParams::globalFailures", "N_max of the global sampling stage")
                .real("local_region_xy", &P::localRegionXY, R::closed(0.5, 100),
                      "HIREParams::localRegionXY",
                      "half side of the local sampling box in x, y (m)")
                .real("local_region_z", &P::localRegionZ, R::closed(0.1, 100),
                      "HIREParams::localRegionZ", "half side of the local sampling box in z (m)")
                .real("gain_update_radius", &P::gainUpdateRadius, R::closed(0, 50),
                      "HIREParams::gainUpdateRadius",
                      "nodes this close to the flown path get their gain re-evaluated (m)")
                .integer("reconnect_failures", &P::reconnectFailures, R::closed(0, 1e5),
                         "HIREParams::reconnectFailures",
                         "failed samples of the start-component expansion; 0 = off (ours)")
                .real("reconnect_horizontal", &P::reconnectHorizontal, R::closed(0, 1),
                      "HIREParams::reconnectHorizontal",
                      "share of those samples moved to the height of their node")
                .real("reconnect_goal_bias", &P::reconnectGoalBias, R::closed(0, 1),
                      "HIREParams::reconnectGoalBias",
                      "share of those samples stepping towards a goal outside the component")
                .flag("heuristic_sampling", &P::heuristicSampling, "HIREParams::heuristicSampling",
                      "frontier sampling stage on (false: the hire-uniform ablation)")
                .flag("forget_unseen", &P::forgetUnseen, "HIREParams::forgetUnseen",
                      "unknown voxels still unseen after a look from a goal no longer count "
                      "(ours; false: eq. 2)")
                .flag("path_shortcut", &P::pathShortcut, "HIREParams::pathShortcut",
                      "fly straight shortcuts between the path's nodes (ours; false: node to node)")
                .real("shortcut_clearance", &P::shortcutClearance, R::closed(0, 5),
                      "HIREParams::shortcutClearance",
                      "clearance a shortcut keeps, at most the replaced nodes' own (m)")
                .integer("gain_calibration_window", &P::gainCalibrationWindow, R::closed(0, 1000),
                         "HIREParams::gainCalibrationWindow",
                         "goals whose gain got over gain predicted scales the candidate threshold "
                         "(ours; 0: off)")
                .real("gain_calibration_floor", &P::gainCalibrationFloor, R::openClosed(0, 1),
                      "HIREParams::gainCalibrationFloor",
                      "least share of that calibration (the threshold grows at most 1/floor)")
                .integer("seed", &P::seed, R::closed(0, 2147483647.0), "HIREParams::seed",
                         "planner random seed")
                .inherit(PathSelectionParams::table());
        return t;
    }

    void HIREParams::validate() const
    {
        table().check(*this);
        if (minNodeDistance > maxEdgeLength)
            throw InvalidInput("HIRE min_node_distance must not exceed max_edge_length");
    }

    HIRE::HIRE(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const OccupancyMap> map)
        : ompl::base::Planner(si, "HIRE"),
          map_(std::move(map)),
          rng_(std::uint_fast32_t(params_.seed))
    {
        if (!map_)
            throw InvalidInput("HIRE needs an occupancy map");
        if (!dynamic_cast<const PositionYawStateSpace *>(si->getStateSpace().get()))
            throw InvalidInput("HIRE plans in hire::spaces::PositionYawStateSpace (R^3 x SO(2))");
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        specs_.directed = false;
        specs_.recognizedGoal = ompl::base::GOAL_ANY;
        gainParams_.surfaceGapDepth = kSurfaceGapDepth;
        declareParameters();
        addPlannerProgressProperty("iterations INTEGER",
                                   [this] { return std::to_string(iteration_); });
        addPlannerProgressProperty("roadmap vertices INTEGER",
                                   [this] { return std::to_string(roadmap_.aliveCount()); });
        addPlannerProgressProperty("roadmap edges INTEGER",
                                   [this] { return std::to_string(roadmap_.edgeCount()); });
        addPlannerProgressProperty("best information gain REAL",
                                   [this] { return std::to_string(stats_.bestGain); });
    }

    HIRE::~HIRE() = default;

    void HIRE::declareParameters()
    {
        declareParams(Planner::params(), HIREParams::table(), &params_);
        declareParams(Planner::params(), InformationGainParams::plannerTable(), &gainParams_);
    }

    void HIRE::setup()
    {
        Planner::setup();
        params_.validate();
        detector_ = std::make_unique<FrontierDetector>(frontierParams_);
        gain_ = std::make_unique<InformationGain>(gainParams_);
        rng_ = ompl::RNG(std::uint_fast32_t(params_.seed));
        calibration_ = GainCalibration(params_.gainCalibrationWindow, params_.gainCalibrationFloor);
        lastSelection_.reset();
        calibratedBounds_.reset();
        // Pruning needs the robot's size; with a checker other than ours, assume a point robot
        // inflated by one voxel.
        const auto *checker = dynamic_cast<const validity::OctomapValidityChecker *>(
            si_->getStateValidityChecker().get());
        robotRadius_ =
            checker != nullptr ? checker->box().halfExtents().norm() : map_->resolution();
        if (!positions_)
            positions_ = std::make_unique<spaces::PositionChecker>(si_);
    }

    void HIRE::clear()
    {
        Planner::clear();
        roadmap_.clear();
        frontiers_.clear();
        newNodes_.clear();
        newlyOccupied_.clear();
        flown_.clear();
        goalVisits_.clear();
        retiredRegions_.clear();
        unseen_.clear();
        calibration_.clear();
        lastSelection_.reset();
        calibratedBounds_.reset();
        retiredChecked_ = 0;
        lastPath_.clear();
        startNode_ = Roadmap::kNone;
        iteration_ = 0;
        complete_ = false;
        stats_ = HIREIterationStats();
    }

    ompl::base::PlannerStatus HIRE::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        if (dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get()) != nullptr)
            return solvePointToPoint(ptc);

        // Exploration: the newest start state is the robot's pose. It is not required to be valid
        // (near unknown space right after take-off it may not be); connectStart() copes.
        const ompl::base::State *start = pdef_->getStartState(pdef_->getStartStateCount() - 1);
        const Vec3 robot = PositionYawStateSpace::position(start);
        startYaw_ = PositionYawStateSpace::yaw(start);
        if (!robot.allFinite())
            return ompl::base::PlannerStatus::INVALID_START;

        ++iteration_;
        stats_ = HIREIterationStats();
        newNodes_.clear();

        auto t0 = SteadyClock::now();
        if (params_.heuristicSampling)
            frontiers_ = detector_->detect(*map_);
        else
            frontiers_.clear();
        stats_.frontiers = frontiers_.size();
        stats_.frontierMs = millisecondsSince(t0);

        t0 = SteadyClock::now();
        startNode_ = connectStart(robot);
        if (startNode_ == Roadmap::kNone)
            return ompl::base::PlannerStatus::INVALID_START;
        growRoadmap(robot, ptc);
        connectNewNodes(ptc);
        stats_.added = newNodes_.size();
        stats_.roadmapMs = millisecondsSince(t0);

        t0 = SteadyClock::now();
        pruneChanged();
        updateGains(ptc);
        stats_.pruneGainMs = millisecondsSince(t0);

        t0 = SteadyClock::now();
        const Box3 bounds = si_->getStateSpace()->as<PositionYawStateSpace>()->bounds();
        if (calibratedBounds_ && !calibratedBounds_->isApprox(bounds))
            calibration_.clear();
        else if (lastSelection_)
            calibration_.record(lastSelection_->first,
                                double(map_->knownVoxelCount()) - double(lastSelection_->second));
        calibratedBounds_ = bounds;
        lastSelection_.reset();
        bool found = selectPath(startNode_, startYaw_, {});
        if (!found && !ptc && reconnectStart(ptc))
            found = selectPath(startNode_, startYaw_, {});
        stats_.pathMs = millisecondsSince(t0);
        if (found)
            return ompl::base::PlannerStatus::EXACT_SOLUTION;
        if (ptc)
            return ompl::base::PlannerStatus::TIMEOUT;
        // No informative view is reachable, even after growing the start's component toward the
        // others: exploration is complete. OMPL 1.5 has no "infeasible" status; ABORT ("no
        // solution for another reason") with explorationComplete() says it.
        return ompl::base::PlannerStatus::ABORT;
    }

    void HIRE::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        std::vector<ompl::base::State *> states(roadmap_.nodeCount(), nullptr);
        for (std::size_t i = 0; i < roadmap_.nodeCount(); ++i)
        {
            const RoadmapNode &n = roadmap_.node(i);
            if (!n.alive)
                continue;
            states[i] = si_->allocState();
            PositionYawStateSpace::set(states[i], n.position, n.bestYaw);
            // The vertex tag carries the node's best information gain (voxels).
            const ompl::base::PlannerDataVertex v(states[i], int(n.bestGain));
            if (i == startNode_)
                data.addStartVertex(v);
            else
                data.addVertex(v);
        }
        for (auto [it, end] = boost::edges(roadmap_.graph()); it != end; ++it)
        {
            const std::size_t a = boost::source(*it, roadmap_.graph());
            const std::size_t b = boost::target(*it, roadmap_.graph());
            // Both directions, as OMPL's PRM does for its undirected roadmap.
            data.addEdge(ompl::base::PlannerDataVertex(states[a]),
                         ompl::base::PlannerDataVertex(states[b]));
            data.addEdge(ompl::base::PlannerDataVertex(states[b]),
                         ompl::base::PlannerDataVertex(states[a]));
        }
        // PlannerData keeps pointers: give it its own copies before the states are freed.
        data.decoupleFromPlanner();
        for (ompl::base::State *s : states)
            if (s != nullptr)
                si_->freeState(s);
    }

    void HIRE::notifyMapChanges(const std::vector<VoxelChange> &changes)
    {
        for (const VoxelChange &c : changes)
            if (c.current == VoxelState::Occupied && c.previous == VoxelState::Free)
                newlyOccupied_.push_back(c.center);
    }

    void HIRE::notifyFlownPath(const std::vector<Vec3> &positions)
    {
        flown_.insert(flown_.end(), positions.begin(), positions.end());
    }

    double HIRE::minInformationGain() const
    {
        return params_.minInformationGain / calibration_.ratio();
    }

    double HIRE::viewGain(const Vec3 &p) const
    {
        return gain_ ? gain_->bestView(*map_, p, &unseen_).second : 0.0;
    }

    double HIRE::viewYaw(const Vec3 &p) const
    {
        return gain_ ? gain_->bestView(*map_, p, &unseen_).first
                     : std::numeric_limits<double>::quiet_NaN();
    }

    void HIRE::notifyViewTaken(const Vec3 &position, double yaw)
    {
        Eigen::Vector3i cell;
        if (!params_.forgetUnseen || !gain_ || !std::isfinite(yaw) ||
            !map_->toIndex(position, cell))
            return;
        if (unseen_.gridSize() != map_->gridSize())
            unseen_ = VoxelMask(map_->gridSize());
        // Two voxels short of the range: the camera's rays end at its range, where a voxel
        // centre the model counts may lie just beyond the ray that would have crossed it.
        const double reach = gainParams_.range - 2.0 * map_->resolution();
        for (const Eigen::Vector3i &v : gain_->unseenInView(*map_, position, yaw, 1, reach))
            unseen_.insert(v);
    }

    bool HIRE::isFree(const Vec3 &p)
    {
        return positions_->isValid(p);
    }

    bool HIRE::isEdgeFree(const Vec3 &a, const Vec3 &b)
    {
        return positions_->checkMotion(a, b);
    }

    Box3 HIRE::samplingBounds() const
    {
        return map_->bounds().intersection(
            si_->getStateSpace()->as<PositionYawStateSpace>()->bounds());
    }

    Vec3 HIRE::uniformIn(const Box3 &box)
    {
        return uniformInBox(rng_, box);
    }

    Vec3 HIRE::uniformInBall(const Vec3 &centre, double radius)
    {
        // Rejection from the enclosing cube (accepts pi / 6 of the draws). Not
        // ompl::RNG::uniformInBall: after setup()'s `rng_ = ompl::RNG(seed)` it crashed HIRE (its
        // sphere sampler belongs to the RNG object it was made in; on a copy-assigned RNG it gave
        // different numbers for the same seed from run to run).
        const Vec3 half = Vec3::Constant(radius);
        while (true)
        {
            const Vec3 p = uniformIn(Box3(centre - half, centre + half));
            if ((p - centre).squaredNorm() <= radius * radius)
                return p;
        }
    }
}  // namespace hire::planners
