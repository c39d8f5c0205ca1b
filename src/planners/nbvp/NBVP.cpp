#include "hire/planners/nbvp/NBVP.h"
#include "hire/core/Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <type_traits>

#include "hire/planners/HeightBand.h"
#include "hire/planners/PlannerParams.h"
#include "hire/planners/RandomPoint.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/spaces/PositionChecker.h"
#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    const ParamTable<NBVPParams> &NBVPParams::table()
    {
        using P = NBVPParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("max_edge_length", &P::maxEdgeLength, R::closed(0.1, 20),
                      "NBVPParams::maxEdgeLength", "RRT extension range: longest tree edge (m)")
                .integer("initial_nodes", &P::initialNodes, R::closed(1, 1e5),
                         "NBVPParams::initialNodes",
                         "nodes the tree gets before the best branch may be taken (N_init)")
                .integer("max_nodes", &P::maxNodes, R::closed(1, 1e6), "NBVPParams::maxNodes",
                         "tree size at which growth stops without an informative branch (N_TOL)")
                .integer("max_failures", &P::maxFailures, R::closed(1, 1e7),
                         "NBVPParams::maxFailures", "consecutive failed extensions that end growth")
                .real("lambda", &P::lambda, R::closed(0, 10), "NBVPParams::lambda",
                      "gain discount exp(-lambda * path cost) (1/m)")
                .real("min_branch_gain", &P::minBranchGain, R::closed(0, 1e6),
                      "NBVPParams::minBranchGain",
                      "g_zero: a branch is informative from this gain (voxels, discounted)")
                .integer("complete_after", &P::completeAfter, R::closed(1, 100),
                         "NBVPParams::completeAfter",
                         "iterations in a row without an informative branch that end exploration")
                .real("min_clearance", &P::minClearance, R::closed(0, 5),
                      "NBVPParams::minClearance",
                      "nodes and edges this far from mapped obstacles (m)")
                .real("height_margin", &P::heightMargin, R::closed(0, 5),
                      "NBVPParams::heightMargin",
                      "samples this far inside the bottom and top of the bounds (m)")
                .real("start_search_radius", &P::startSearchRadius, R::closed(0.05, 10),
                      "NBVPParams::startSearchRadius",
                      "an invalid robot pose roots the tree at the nearest valid point this close "
                      "(m)")
                .integer("seed", &P::seed, R::closed(0, 2147483647.0), "NBVPParams::seed",
                         "planner random seed");
        return t;
    }

    void NBVPParams::validate() const
    {
        table().check(*this);
        if (maxNodes < initialNodes)
            throw InvalidInput("NBVP max_nodes must not be below initial_nodes");
    }

    NBVP::NBVP(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const OccupancyMap> map)
        : ompl::base::Planner(si, "NBVP"),
          map_(std::move(map)),
          rng_(std::uint_fast32_t(params_.seed))
    {
        if (!map_)
            throw InvalidInput("NBVP needs an occupancy map");
        if (!dynamic_cast<const PositionYawStateSpace *>(si->getStateSpace().get()))
            throw InvalidInput("NBVP plans in hire::spaces::PositionYawStateSpace (R^3 x SO(2))");
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        specs_.directed = true;
        specs_.recognizedGoal = ompl::base::GOAL_ANY;
        declareParameters();
        addPlannerProgressProperty("iterations INTEGER",
                                   [this] { return std::to_string(iteration_); });
        addPlannerProgressProperty("tree nodes INTEGER",
                                   [this] { return std::to_string(tree_.size()); });
        addPlannerProgressProperty("best branch gain REAL",
                                   [this] { return std::to_string(stats_.bestGain); });
    }

    NBVP::~NBVP() = default;

    void NBVP::declareParameters()
    {
        declareParams(Planner::params(), NBVPParams::table(), &params_);
        declareParams(Planner::params(), InformationGainParams::plannerTable(), &gainParams_);
    }

    void NBVP::setup()
    {
        Planner::setup();
        params_.validate();
        gain_ = std::make_unique<InformationGain>(gainParams_);
        rng_ = ompl::RNG(std::uint_fast32_t(params_.seed));
        if (!positions_)
            positions_ = std::make_unique<spaces::PositionChecker>(si_);
    }

    void NBVP::clear()
    {
        Planner::clear();
        tree_.clear();
        branch_.clear();
        kept_.clear();
        iteration_ = 0;
        lowGainIterations_ = 0;
        complete_ = false;
        stats_ = NBVPStats();
        rng_ = ompl::RNG(std::uint_fast32_t(params_.seed));
    }

    bool NBVP::isFree(const Vec3 &p)
    {
        return positions_->isValid(p);
    }

    bool NBVP::isNodeFree(const Vec3 &p)
    {
        return map_->distance(p) >= params_.minClearance && isFree(p);
    }

    bool NBVP::isEdgeFree(const Vec3 &a, const Vec3 &b)
    {
        const double wanted = std::min(params_.minClearance, map_->distance(a));
        const double step = map_->resolution();
        const int n = std::max(1, int(std::ceil((b - a).norm() / step)));
        for (int k = 1; k <= n; ++k)
            if (map_->distance(a + (b - a) * (double(k) / n)) < wanted)
                return false;
        return positions_->checkMotion(a, b);
    }

    bool NBVP::findRoot(const Vec3 &robot, Vec3 &root)
    {
        if (isFree(robot))
        {
            root = robot;
            return true;
        }
        // Nearest valid point of the voxel lattice around the robot (ties: scan order).
        const double r = map_->resolution();
        const int k = int(std::floor(params_.startSearchRadius / r));
        double best = kInfinity;
        for (int dz = -k; dz <= k; ++dz)
            for (int dy = -k; dy <= k; ++dy)
                for (int dx = -k; dx <= k; ++dx)
                {
                    const Vec3 d = Vec3(dx, dy, dz) * r;
                    const double n = d.norm();
                    if (n > params_.startSearchRadius || n >= best || !isFree(robot + d))
                        continue;
                    best = n;
                    root = robot + d;
                }
        return std::isfinite(best);
    }

    std::size_t NBVP::addNode(const Vec3 &p, double yaw, std::size_t parent)
    {
        NBVPNode n;
        n.position = p;
        n.yaw = yaw;
        n.parent = parent;
        n.cost = tree_[parent].cost + (p - tree_[parent].position).norm();
        const auto t0 = SteadyClock::now();
        n.viewGain = gain_->evaluate(*map_, p).at(yaw);
        gainMs_ += millisecondsSince(t0);
        ++stats_.gainsEvaluated;
        n.gain = tree_[parent].gain + n.viewGain * std::exp(-params_.lambda * n.cost);
        tree_.push_back(n);
        return tree_.size() - 1;
    }

    std::size_t NBVP::nearest(const Vec3 &p) const
    {
        // Linear scan: the tree has at most max_nodes nodes and is rebuilt every iteration.
        std::size_t best = 0;
        double bestD = kInfinity;
        for (std::size_t i = 0; i < tree_.size(); ++i)
        {
            const double d = (tree_[i].position - p).squaredNorm();
            if (d < bestD)
            {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    void NBVP::reuseBranch(const ompl::base::PlannerTerminationCondition &ptc)
    {
        // The rest of the last best branch, re-checked on the current map, hangs from the root.
        std::size_t parent = 0;
        for (const NBVPNode &k : kept_)
        {
            if (ptc || !map_->bounds().contains(k.position) || !isNodeFree(k.position) ||
                !isEdgeFree(tree_[parent].position, k.position))
                break;
            parent = addNode(k.position, k.yaw, parent);
            ++stats_.reused;
        }
        kept_.clear();
    }

    void NBVP::grow(const ompl::base::PlannerTerminationCondition &ptc)
    {
        Box3 bounds = map_->bounds();
        const double margin = std::min(params_.heightMargin, 0.5 * bounds.sizes().z());
        std::tie(bounds.min().z(), bounds.max().z()) = heightBand(map_->bounds(), *si_, margin);
        int failures = 0;
        double best = 0.0;
        for (const NBVPNode &n : tree_)
            best = std::max(best, n.gain);
        while (!ptc)
        {
            const int nodes = int(tree_.size()) - 1;  // the root is not counted
            if (nodes >= params_.maxNodes || failures >= params_.maxFailures ||
                (nodes >= params_.initialNodes && best >= params_.minBranchGain))
                break;
            const Vec3 q = uniformInBox(rng_, bounds);
            const std::size_t near = nearest(q);
            const Vec3 from = tree_[near].position;
            const Vec3 dir = q - from;
            const double len = dir.norm();
            const Vec3 p =
                len > params_.maxEdgeLength ? Vec3(from + dir * (params_.maxEdgeLength / len)) : q;
            if (len < 1e-9 || !isNodeFree(p) || !isEdgeFree(from, p))
            {
                ++failures;
                continue;
            }
            failures = 0;
            const std::size_t i = addNode(p, rng_.uniformReal(-M_PI, M_PI), near);
            best = std::max(best, tree_[i].gain);
        }
    }

    ompl::base::PlannerStatus NBVP::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        const ompl::base::Goal *goal = pdef_->getGoal().get();
        if (goal != nullptr && dynamic_cast<const InformativeViewGoal *>(goal) == nullptr)
            return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        const ompl::base::State *start = pdef_->getStartState(pdef_->getStartStateCount() - 1);
        start_ = PositionYawStateSpace::position(start);
        startYaw_ = PositionYawStateSpace::yaw(start);
        if (!start_.allFinite() || !std::isfinite(startYaw_))
            return ompl::base::PlannerStatus::INVALID_START;
        ++iteration_;
        stats_ = NBVPStats();
        growMs_ = gainMs_ = 0.0;
        tree_.clear();
        branch_.clear();

        const auto t0 = SteadyClock::now();
        Vec3 root;
        if (!findRoot(start_, root))
        {
            OMPL_WARN("%s: no valid state within %g m of the start", getName().c_str(),
                      params_.startSearchRadius);
            kept_.clear();
            return ompl::base::PlannerStatus::INVALID_START;
        }
        NBVPNode r;
        r.position = root;
        r.yaw = startYaw_;
        tree_.push_back(r);
        reuseBranch(ptc);
        grow(ptc);
        const double treeMs = millisecondsSince(t0);
        stats_.roadmapMs = treeMs - gainMs_;
        stats_.pruneGainMs = gainMs_;
        stats_.nodes = tree_.size();

        const auto t1 = SteadyClock::now();
        std::size_t best = 0;
        for (std::size_t i = 1; i < tree_.size(); ++i)
            if (tree_[i].gain > tree_[best].gain || best == 0)
                best = i;
        stats_.bestGain = best == 0 ? 0.0 : tree_[best].gain;
        const bool informative = best != 0 && stats_.bestGain >= params_.minBranchGain;
        if (informative)
        {
            lowGainIterations_ = 0;
            complete_ = false;
            publish(branchTo(best));
        }
        stats_.pathMs = millisecondsSince(t1);
        if (informative)
            return ompl::base::PlannerStatus::EXACT_SOLUTION;
        // No informative branch within the node budget (or the time budget): Bircher et al. stop
        // here; we stop after complete_after such iterations in a row.
        complete_ = ++lowGainIterations_ >= params_.completeAfter;
        return ptc ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
    }

}  // namespace hire::planners
