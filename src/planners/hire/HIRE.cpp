#include "hire/planners/hire/HIRE.h"
#include "hire/map/Stopwatch.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <cmath>

#include "hire/planners/hire/FrontierValidStateSampler.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    void HIREParams::validate() const
    {
        requireInRange(neighbours, 1, 100, "HIRE neighbours");
        requireInRange(minNodeDistance, 0.05, 10, "HIRE min_node_distance");
        requireInRange(maxEdgeLength, 0.1, 20, "HIRE max_edge_length");
        if (minNodeDistance > maxEdgeLength)
            throw InvalidInput("HIRE min_node_distance must not exceed max_edge_length");
        requireInRange(extensionDistance, 0.05, 20, "HIRE extension_distance");
        requireInRange(frontierFailures, 1, 1e5, "HIRE frontier_failures");
        requireInRange(localFailures, 1, 1e5, "HIRE local_failures");
        requireInRange(globalFailures, 1, 1e5, "HIRE global_failures");
        requireInRange(localRegionXY, 0.5, 100, "HIRE local_region_xy");
        requireInRange(localRegionZ, 0.1, 100, "HIRE local_region_z");
        requireInRange(alpha, 0, 1, "HIRE alpha");
        requireInRange(maxCandidates, 1, 1000, "HIRE max_candidates");
        requireInRange(nearCandidates, 0, 1000, "HIRE near_candidates");
        requireInRange(gainUpdateRadius, 0, 50, "HIRE gain_update_radius");
        requireInRange(reconnectFailures, 0, 1e5, "HIRE reconnect_failures");
        requireInRange(reconnectHorizontal, 0, 1, "HIRE reconnect_horizontal");
        requireInRange(maxGainRefresh, 0, 10000, "HIRE max_gain_refresh");
        requireInRange(minInformationGain, 0, 1e6, "HIRE min_information_gain");
        requireInRange(maxVelocity, 0.01, 20, "HIRE max_velocity");
        requireInRange(maxYawRate, 0.01, 20, "HIRE max_yaw_rate");
        requireInRange(minPathTime, 1e-3, 10, "HIRE min_path_time");
        requireInRange(maxGoalVisits, 1, 1000, "HIRE max_goal_visits");
        requireInRange(waypointGainWeight, 0, 1, "HIRE waypoint_gain_weight");
        requireInRange(tourRegionRadius, 0.1, 50, "HIRE tour_region_radius");
        requireInRange(tourMaxRegions, 2, 500, "HIRE tour_max_regions");
        requireInRange(tourMinShare, 0, 1, "HIRE tour_min_share");
        requireInRange(seed, 0, 2147483647.0, "HIRE seed");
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

    HIRE::~HIRE()
    {
        if (scratchA_ != nullptr)
            si_->freeState(scratchA_);
        if (scratchB_ != nullptr)
            si_->freeState(scratchB_);
    }

    void HIRE::declareParameters()
    {
        auto &ps = Planner::params();
        auto real =
            [&](const std::string &name, double HIREParams::*field, const std::string &range)
        {
            ps.declareParam<double>(
                name,
                [this, field, name](double v)
                {
                    HIREParams p = params_;
                    p.*field = v;
                    p.validate();
                    params_ = p;
                },
                [this, field] { return params_.*field; });
            ps[name].setRangeSuggestion(range);
        };
        auto integer =
            [&](const std::string &name, int HIREParams::*field, const std::string &range)
        {
            ps.declareParam<int>(
                name,
                [this, field](int v)
                {
                    HIREParams p = params_;
                    p.*field = v;
                    p.validate();
                    params_ = p;
                },
                [this, field] { return params_.*field; });
            ps[name].setRangeSuggestion(range);
        };
        integer("neighbours", &HIREParams::neighbours, "1:1:100");
        real("min_node_distance", &HIREParams::minNodeDistance, "0.05:0.05:10");
        real("max_edge_length", &HIREParams::maxEdgeLength, "0.1:0.1:20");
        real("extension_distance", &HIREParams::extensionDistance, "0.05:0.05:20");
        integer("frontier_failures", &HIREParams::frontierFailures, "1:1:100000");
        integer("local_failures", &HIREParams::localFailures, "1:1:100000");
        integer("global_failures", &HIREParams::globalFailures, "1:1:100000");
        real("local_region_xy", &HIREParams::localRegionXY, "0.5:0.5:100");
        real("local_region_z", &HIREParams::localRegionZ, "0.1:0.1:100");
        real("alpha", &HIREParams::alpha, "0:0.05:1");
        integer("max_candidates", &HIREParams::maxCandidates, "1:1:1000");
        integer("near_candidates", &HIREParams::nearCandidates, "0:1:1000");
        real("gain_update_radius", &HIREParams::gainUpdateRadius, "0:0.1:50");
        integer("reconnect_failures", &HIREParams::reconnectFailures, "0:1:100000");
        real("reconnect_horizontal", &HIREParams::reconnectHorizontal, "0:0.05:1");
        integer("max_gain_refresh", &HIREParams::maxGainRefresh, "0:1:10000");
        real("min_information_gain", &HIREParams::minInformationGain, "0:1:1000000");
        real("max_velocity", &HIREParams::maxVelocity, "0.01:0.01:20");
        real("max_yaw_rate", &HIREParams::maxYawRate, "0.01:0.01:20");
        real("min_path_time", &HIREParams::minPathTime, "0.001:0.001:10");
        integer("max_goal_visits", &HIREParams::maxGoalVisits, "1:1:1000");
        real("waypoint_gain_weight", &HIREParams::waypointGainWeight, "0:0.05:1");
        real("tour_region_radius", &HIREParams::tourRegionRadius, "0.1:0.1:50");
        integer("tour_max_regions", &HIREParams::tourMaxRegions, "2:1:500");
        real("tour_min_share", &HIREParams::tourMinShare, "0:0.05:1");
        integer("seed", &HIREParams::seed, "0:1:2147483647");
        ps.declareParam<bool>(
            "heuristic_sampling", [this](bool v) { params_.heuristicSampling = v; },
            [this] { return params_.heuristicSampling; });
        ps["heuristic_sampling"].setRangeSuggestion("0,1");
        ps.declareParam<bool>(
            "forget_unseen", [this](bool v) { params_.forgetUnseen = v; },
            [this] { return params_.forgetUnseen; });
        ps["forget_unseen"].setRangeSuggestion("0,1");
        ps.declareParam<bool>(
            "tour_order", [this](bool v) { params_.tourOrder = v; },
            [this] { return params_.tourOrder; });
        ps["tour_order"].setRangeSuggestion("0,1");
        ps.declareParam<int>(
            "surface_gap_depth",
            [this](int v)
            {
                InformationGainParams p = gainParams_;
                p.surfaceGapDepth = v;
                p.validate();
                gainParams_ = p;
            },
            [this] { return gainParams_.surfaceGapDepth; });
        ps["surface_gap_depth"].setRangeSuggestion("0:1:126");
    }

    void HIRE::setup()
    {
        Planner::setup();
        params_.validate();
        detector_ = std::make_unique<FrontierDetector>(frontierParams_);
        gain_ = std::make_unique<InformationGain>(gainParams_);
        rng_ = ompl::RNG(std::uint_fast32_t(params_.seed));
        // Pruning needs the robot's size; with a checker other than ours, assume a point robot
        // inflated by one voxel.
        const auto *checker = dynamic_cast<const validity::OctomapValidityChecker *>(
            si_->getStateValidityChecker().get());
        robotRadius_ =
            checker != nullptr ? checker->box().halfExtents().norm() : map_->resolution();
        if (scratchA_ == nullptr)
        {
            scratchA_ = si_->allocState();
            scratchB_ = si_->allocState();
        }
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

    double HIRE::viewGain(const Vec3 &p) const
    {
        return gain_ ? gain_->best(gain_->evaluate(*map_, p, &unseen_).values()).second : 0.0;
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

    bool HIRE::isFree(const Vec3 &p) const
    {
        PositionYawStateSpace::set(scratchA_, p, 0.0);
        return si_->isValid(scratchA_);
    }

    bool HIRE::isEdgeFree(const Vec3 &a, const Vec3 &b) const
    {
        PositionYawStateSpace::set(scratchA_, a, 0.0);
        PositionYawStateSpace::set(scratchB_, b, 0.0);
        return si_->checkMotion(scratchA_, scratchB_);
    }

    Box3 HIRE::samplingBounds() const
    {
        return map_->bounds().intersection(
            si_->getStateSpace()->as<PositionYawStateSpace>()->bounds());
    }

    Vec3 HIRE::uniformIn(const Box3 &box)
    {
        return Vec3(rng_.uniformReal(box.min().x(), box.max().x()),
                    rng_.uniformReal(box.min().y(), box.max().y()),
                    rng_.uniformReal(box.min().z(), box.max().z()));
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
