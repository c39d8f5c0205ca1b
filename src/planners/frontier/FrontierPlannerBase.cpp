#include "hire/planners/frontier/FrontierPlannerBase.h"
#include "hire/core/Stopwatch.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <cmath>
#include <limits>

#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    const ParamTable<FrontierPlannerParams> &FrontierPlannerParams::table()
    {
        using P = FrontierPlannerParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .integer("grid_stride", &P::gridStride, R::closed(1, 16),
                         "FrontierPlannerParams::gridStride",
                         "spacing of the free-space lattice (voxels)")
                .real("start_search_radius", &P::startSearchRadius, R::closed(0.05, 10),
                      "FrontierPlannerParams::startSearchRadius",
                      "the robot plans from the nearest valid lattice cell this close (m)")
                .real("goal_reached_radius", &P::goalReachedRadius, R::closed(0.01, 10),
                      "FrontierPlannerParams::goalReachedRadius",
                      "a goal is reached when the flown path came this close (m)")
                .real("max_waypoint_spacing", &P::maxWaypointSpacing, R::closed(0.1, 20),
                      "FrontierPlannerParams::maxWaypointSpacing",
                      "waypoints of the returned path at most this far apart (m)")
                .real("min_information_gain", &P::minInformationGain, R::closed(0, 1e6),
                      "FrontierPlannerParams::minInformationGain",
                      "IG (voxels) below which the loop calls the goal's view uninformative");
        return t;
    }

    void FrontierPlannerParams::validate() const
    {
        table().check(*this);
    }

    FrontierPlannerBase::FrontierPlannerBase(const ompl::base::SpaceInformationPtr &si,
                                             std::shared_ptr<const OccupancyMap> map,
                                             const std::string &name)
        : ompl::base::Planner(si, name), map_(std::move(map))
    {
        if (!map_)
            throw InvalidInput(name + " needs an occupancy map");
        if (!dynamic_cast<const PositionYawStateSpace *>(si->getStateSpace().get()))
            throw InvalidInput(name + " plans in hire::spaces::PositionYawStateSpace");
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        specs_.directed = false;
        specs_.recognizedGoal = ompl::base::GOAL_ANY;
        declareCommonParameters();
        addPlannerProgressProperty("iterations INTEGER",
                                   [this] { return std::to_string(iteration_); });
        addPlannerProgressProperty("frontier clusters INTEGER",
                                   [this] { return std::to_string(clusters_.size()); });
        addPlannerProgressProperty("retired frontier voxels INTEGER",
                                   [this] { return std::to_string(clusterer_.retiredCount()); });
    }

    FrontierPlannerBase::~FrontierPlannerBase() = default;

    void FrontierPlannerBase::declareCommonParameters()
    {
        declareParams(Planner::params(), FrontierPlannerParams::table(), &common_);
        declareParams(Planner::params(), ClearanceParams::table(), &clearanceParams_);
        declareParams(Planner::params(), FrontierClusterParams::table(), &clusterParams_);
        declareParams(Planner::params(), InformationGainParams::plannerTable(), &gainParams_);
    }

    void FrontierPlannerBase::setup()
    {
        Planner::setup();
        common_.validate();
        clearanceParams_.validate();
        clusterer_.setParams(clusterParams_);
        gain_ = std::make_unique<InformationGain>(gainParams_);
    }

    void FrontierPlannerBase::clear()
    {
        Planner::clear();
        clusterer_.clear();
        clusters_.clear();
        views_.clear();
        grid_.reset();
        search_ = GridSearch();
        times_ = ComponentTimes();
        startCell_ = FreeSpaceGrid::kNone;
        lastTarget_.reset();
        lastGoalReached_ = false;
        lastPath_.clear();
        iteration_ = 0;
        complete_ = false;
    }

    void FrontierPlannerBase::notifyMapChanges(const std::vector<VoxelChange> & /*changes*/)
    {
        // Frontiers are re-detected from the whole map every iteration (Yamauchi's detector).
    }

    void FrontierPlannerBase::notifyFlownPath(const std::vector<Vec3> &positions)
    {
        if (!lastTarget_)
            return;
        for (const Vec3 &p : positions)
            if ((p - lastGoal_).norm() <= common_.goalReachedRadius)
                lastGoalReached_ = true;
    }

    void FrontierPlannerBase::updateStrikes()
    {
        if (lastTarget_ &&
            (lastGoalReached_ || (robot_ - lastGoal_).norm() <= common_.goalReachedRadius))
            clusterer_.strike(*map_, *lastTarget_);
        lastTarget_.reset();
        lastGoalReached_ = false;
    }

    bool FrontierPlannerBase::planFromRobot(const ompl::base::PlannerTerminationCondition &ptc)
    {
        // The lattice's corner rule is exact for an axis-aligned robot box only while
        // stride <= (2 h + r) / r for its smallest half extent h (FreeSpaceGrid).
        int stride = common_.gridStride;
        const auto *checker = dynamic_cast<const validity::OctomapValidityChecker *>(
            si_->getStateValidityChecker().get());
        if (checker != nullptr)
        {
            const double h = checker->box().halfExtents().minCoeff();
            const double r = map_->resolution();
            stride = std::clamp(int(std::floor((2.0 * h + r) / r + 1e-9)), 1, stride);
        }
        grid_ = std::make_unique<FreeSpaceGrid>(si_, *map_, stride, clearanceParams_);
        startCell_ = grid_->nearestValid(robot_, common_.startSearchRadius);
        if (startCell_ == FreeSpaceGrid::kNone)
            return false;
        search_.run(*grid_, startCell_, ptc);
        return true;
    }

    ompl::base::PlannerStatus FrontierPlannerBase::solve(
        const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        const ompl::base::Goal *goal = pdef_->getGoal().get();
        if (goal != nullptr && dynamic_cast<const InformativeViewGoal *>(goal) == nullptr)
            return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        const ompl::base::State *start = pdef_->getStartState(pdef_->getStartStateCount() - 1);
        robot_ = PositionYawStateSpace::position(start);
        robotYaw_ = PositionYawStateSpace::yaw(start);
        if (!robot_.allFinite() || !std::isfinite(robotYaw_))
            return ompl::base::PlannerStatus::INVALID_START;
        clusterer_.setParams(clusterParams_);
        ++iteration_;
        times_ = ComponentTimes();
        lastPath_.clear();
        updateStrikes();

        auto t0 = SteadyClock::now();
        const bool detected = clusterer_.detect(*map_, ptc, clusters_);
        times_.frontierMs = millisecondsSince(t0);
        views_.assign(clusters_.size(), FreeSpaceGrid::kNone);
        if (!detected)
            return ompl::base::PlannerStatus::TIMEOUT;
        if (clusters_.empty())
        {
            complete_ = true;
            return ompl::base::PlannerStatus::ABORT;
        }

        t0 = SteadyClock::now();
        const bool started = planFromRobot(ptc);
        times_.roadmapMs = millisecondsSince(t0);
        if (!started)
        {
            OMPL_WARN("%s: no valid lattice cell within %g m of the robot", getName().c_str(),
                      common_.startSearchRadius);
            return ompl::base::PlannerStatus::INVALID_START;
        }
        const std::optional<FrontierTarget> target = chooseTarget(ptc);
        if (!target)
        {
            if (ptc)
                return ompl::base::PlannerStatus::TIMEOUT;
            // No reachable cluster is left: exploration is complete (OMPL 1.5 has no
            // "infeasible" status; ABORT with explorationComplete() says it, as HIRE does).
            complete_ = true;
            return ompl::base::PlannerStatus::ABORT;
        }
        complete_ = false;
        t0 = SteadyClock::now();
        publish(*target);
        times_.pathMs += millisecondsSince(t0);
        return lastPath_.empty() ? ompl::base::PlannerStatus::ABORT
                                 : ompl::base::PlannerStatus::EXACT_SOLUTION;
    }

    double FrontierPlannerBase::facingYaw(const FrontierCluster &c, const Vec3 &p,
                                          double fallback) const
    {
        const Vec3 d = c.centroid - p;
        const double spacing = grid_ ? grid_->spacing() : map_->resolution();
        if (d.head<2>().norm() >= spacing)
            return std::atan2(d.y(), d.x());
        if (c.outward.head<2>().norm() > 0.0)
            return std::atan2(c.outward.y(), c.outward.x());
        return fallback;
    }

    void FrontierPlannerBase::publish(const FrontierTarget &target)
    {
        lastPath_.clear();
        const std::vector<FreeSpaceGrid::Cell> cells = search_.path(target.cell);
        if (cells.empty())
            return;
        std::vector<Vec3> pts;
        // The robot joins the path directly when it can; otherwise it first steps to its start
        // cell (within start_search_radius), as HIRE plans from the nearest roadmap node.
        const bool direct = grid_->checkMotion(robot_, grid_->center(cells.front()));
        if (direct)
            pts.push_back(robot_);
        for (FreeSpaceGrid::Cell c : cells)
            pts.push_back(grid_->center(c));
        std::vector<Vec3> way = grid_->shortcut(pts, common_.maxWaypointSpacing);
        if (way.empty())
        {
            OMPL_WARN("%s: lattice path fails checkMotion (checker not an axis-aligned box?)",
                      getName().c_str());
            return;
        }
        if (!direct)
            way.insert(way.begin(), robot_);
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        ompl::base::State *s = si_->allocState();
        double heading = robotYaw_;
        for (std::size_t k = 0; k < way.size(); ++k)
        {
            if (k + 1 < way.size())
            {
                const Vec3 d = way[k + 1] - way[k];
                if (d.head<2>().norm() > 1e-9)
                    heading = std::atan2(d.y(), d.x());
            }
            PositionYawStateSpace::set(s, way[k], k + 1 < way.size() ? heading : target.yaw);
            path->append(s);
        }
        si_->freeState(s);
        lastPath_ = way;
        lastTarget_ = clusters_[target.cluster];
        lastGoal_ = way.back();
        lastGoalReached_ = false;
        pdef_->clearSolutionPaths();
        pdef_->addSolutionPath(path, false, 0.0, getName());
    }

    bool FrontierPlannerBase::reselect(const std::vector<Vec3> &blocked, double radius)
    {
        if (!grid_ || startCell_ == FreeSpaceGrid::kNone || clusters_.empty())
            return false;
        for (const Vec3 &b : blocked)
            grid_->block(b, radius, startCell_);
        const auto never = ompl::base::plannerNonTerminatingCondition();
        search_.run(*grid_, startCell_, never);
        const std::optional<FrontierTarget> target = chooseTarget(never);
        if (!target)
            return false;
        publish(*target);
        return !lastPath_.empty();
    }

    double FrontierPlannerBase::viewGain(const Vec3 &p) const
    {
        return gain_ ? gain_->bestView(*map_, p).second : 0.0;
    }

    double FrontierPlannerBase::viewYaw(const Vec3 &p) const
    {
        return gain_ ? gain_->bestView(*map_, p).first : std::numeric_limits<double>::quiet_NaN();
    }

    void FrontierPlannerBase::retireViewsNear(const Vec3 &p, double radius)
    {
        if (!grid_ || !p.allFinite())
            return;
        for (std::size_t i = 0; i < clusters_.size() && i < views_.size(); ++i)
            if (views_[i] != FreeSpaceGrid::kNone &&
                (grid_->center(views_[i]) - p).norm() <= radius)
                clusterer_.retire(*map_, clusters_[i]);
    }

    void FrontierPlannerBase::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        // The last path as a chain from the start vertex; the other clusters' views as vertices
        // tagged with their cluster's voxel count.
        std::vector<ompl::base::State *> states;
        auto vertex = [&](const Vec3 &p, int tag)
        {
            states.push_back(si_->allocState());
            PositionYawStateSpace::set(states.back(), p, 0.0);
            return ompl::base::PlannerDataVertex(states.back(), tag);
        };
        for (std::size_t k = 0; k < lastPath_.size(); ++k)
        {
            const ompl::base::PlannerDataVertex v = vertex(lastPath_[k], 0);
            if (k == 0)
                data.addStartVertex(v);
            else if (k + 1 == lastPath_.size())
                data.addGoalVertex(v);
            else
                data.addVertex(v);
            if (k > 0)
                data.addEdge(ompl::base::PlannerDataVertex(states[states.size() - 2]), v);
        }
        if (grid_)
            for (std::size_t i = 0; i < views_.size(); ++i)
                if (views_[i] != FreeSpaceGrid::kNone)
                    data.addVertex(
                        vertex(grid_->center(views_[i]), int(clusters_[i].voxels.size())));
        // PlannerData refers to states by pointer: give it copies it owns, then free ours.
        data.decoupleFromPlanner();
        for (ompl::base::State *s : states)
            si_->freeState(s);
    }
}  // namespace hire::planners
