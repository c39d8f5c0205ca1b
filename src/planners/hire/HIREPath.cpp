// Paper Sec. IV-D, Alg. 2: path selection by information-gain rate; and point-to-point queries.
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <algorithm>
#include <cmath>

#include "hire/planners/PathShortcut.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/planners/hire/PathSelector.h"
#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    bool HIRE::selectPath(std::size_t start, double startYaw,
                          const std::unordered_set<std::size_t> &excluded)
    {
        retireNewNodes();
        PathSelectionParams selection = params_;
        selection.minInformationGain = minInformationGain();
        PathSelector selector(selection);
        auto gainAt = [this](std::size_t i, double yaw)
        {
            const RoadmapNode &n = roadmap_.node(i);
            return n.gains.empty() ? 0.0 : gain_->interpolate(n.gains, yaw);
        };
        auto refresh = [this](std::size_t i)
        {
            if (roadmap_.node(i).gainEpoch == iteration_)
                return false;
            evaluateGain(i);
            return true;
        };
        const std::optional<SelectedPath> best =
            selector.select(roadmap_, start, startYaw, excluded, goalVisits_, gainAt, refresh);
        stats_.candidates = std::size_t(selector.lastCandidates());
        stats_.bestGain = selector.lastBestGain();
        stats_.bestScore = best ? best->score : 0.0;
        complete_ = !best;
        if (!best)
            return false;
        ++goalVisits_[best->nodes.back()];
        lastSelection_.emplace(roadmap_.node(best->nodes.back()).bestGain, map_->knownVoxelCount());
        publishPath(best->nodes, best->yaws);
        return true;
    }

    void HIRE::publishPath(const std::vector<std::size_t> &path, const std::vector<double> &yaws)
    {
        lastPath_ = path;
        std::vector<Vec3> points;
        for (std::size_t n : path)
            points.push_back(roadmap_.node(n).position);
        std::vector<double> headings = yaws;
        if (params_.pathShortcut && points.size() > 2)
        {
            points = shortcutPoints(points);
            // As PathSelector::score: look along each segment, the goal at its own yaw.
            headings.assign(points.size(), yaws.back());
            for (std::size_t k = 0; k + 1 < points.size(); ++k)
            {
                const Vec3 d = points[k + 1] - points[k];
                headings[k] = std::atan2(d.y(), d.x());
            }
        }
        auto out = std::make_shared<ompl::geometric::PathGeometric>(si_);
        for (std::size_t k = 0; k < points.size(); ++k)
        {
            ompl::base::State *s = si_->allocState();
            PositionYawStateSpace::set(s, points[k], headings[k]);
            out->append(s);
            si_->freeState(s);
        }
        pdef_->clearSolutionPaths();
        pdef_->addSolutionPath(out, false, 0.0, getName());
    }

    std::vector<Vec3> HIRE::shortcutPoints(const std::vector<Vec3> &points) const
    {
        ompl::base::State *a = si_->allocState();
        ompl::base::State *b = si_->allocState();
        auto segmentValid = [&](const Vec3 &p, const Vec3 &q)
        {
            PositionYawStateSpace::set(a, p, 0.0);
            PositionYawStateSpace::set(b, q, 0.0);
            return si_->checkMotion(a, b);
        };
        const std::vector<Vec3> kept = shortcutKeepingClearance(
            points,
            [this](const Vec3 &p)
            { return clearanceInBounds(*map_, p, params_.shortcutClearance); },
            map_->resolution(), segmentValid);
        si_->freeState(a);
        si_->freeState(b);
        return splitLongSegments(kept, params_.maxEdgeLength);
    }

    void HIRE::retireViewsNear(const Vec3 &p, double radius)
    {
        if (!p.allFinite())
            return;
        goalVisits_.resize(roadmap_.nodeCount(), 0);
        for (std::size_t n : roadmap_.withinRadius(p, radius))
            goalVisits_[n] = unsigned(params_.maxGoalVisits);
        // Also the nodes the frontier stage adds there later: the same unknown voxels draw
        // samples back to the region (ExplorationPlanner: not chosen "again").
        retiredRegions_.emplace_back(p, radius);
    }

    void HIRE::retireNewNodes()
    {
        goalVisits_.resize(roadmap_.nodeCount(), 0);
        for (std::size_t i = retiredChecked_; i < roadmap_.nodeCount(); ++i)
            for (const auto &[centre, radius] : retiredRegions_)
                if ((roadmap_.node(i).position - centre).norm() <= radius)
                {
                    goalVisits_[i] = unsigned(params_.maxGoalVisits);
                    break;
                }
        retiredChecked_ = roadmap_.nodeCount();
    }

    bool HIRE::reselect(const std::vector<Vec3> &blocked, double radius)
    {
        if (startNode_ == Roadmap::kNone)
            return false;
        // The path just rejected was not flown: its goal was not visited, and people blocking
        // every path do not make the exploration complete.
        if (!lastPath_.empty() && lastPath_.back() < goalVisits_.size() &&
            goalVisits_[lastPath_.back()] > 0)
            --goalVisits_[lastPath_.back()];
        const bool wasComplete = complete_;
        std::unordered_set<std::size_t> excluded;
        for (const Vec3 &b : blocked)
            for (std::size_t n : roadmap_.withinRadius(b, radius))
                if (n != startNode_)
                    excluded.insert(n);
        const bool found = selectPath(startNode_, startYaw_, excluded);
        if (!found)
            complete_ = wasComplete;
        return found;
    }

    ompl::base::PlannerStatus HIRE::solvePointToPoint(
        const ompl::base::PlannerTerminationCondition &ptc)
    {
        auto *goal = pdef_->getGoal()->as<ompl::base::GoalSampleableRegion>();
        const ompl::base::State *start = pis_.nextStart();
        if (start == nullptr)
            start = pdef_->getStartStateCount() > 0 ? pdef_->getStartState(0) : nullptr;
        if (start == nullptr || !si_->isValid(start))
            return ompl::base::PlannerStatus::INVALID_START;
        if (!goal->canSample())
            return ompl::base::PlannerStatus::INVALID_GOAL;
        ompl::base::State *goalState = si_->allocState();
        goal->sampleGoal(goalState);
        const Vec3 gp = PositionYawStateSpace::position(goalState);
        const double goalYaw = PositionYawStateSpace::yaw(goalState);
        si_->freeState(goalState);
        if (!isFree(gp))
            return ompl::base::PlannerStatus::INVALID_GOAL;

        auto addConnected = [this](const Vec3 &p)
        {
            const std::size_t nn = roadmap_.nearest(p);
            if (nn != Roadmap::kNone && (roadmap_.node(nn).position - p).norm() < 1e-9)
                return nn;
            const std::size_t i = roadmap_.addNode(p);
            connectNode(i);
            return i;
        };
        const Vec3 sp = PositionYawStateSpace::position(start);
        const std::size_t s = addConnected(sp);
        const std::size_t g = addConnected(gp);
        std::vector<double> distance;
        std::vector<std::size_t> predecessor;
        // Grow with uniform global samples (the roadmap's global stage) until start and goal
        // connect.
        while (true)
        {
            roadmap_.shortestPaths(s, distance, predecessor);
            if (std::isfinite(distance[g]))
                break;
            if (ptc)
                return ompl::base::PlannerStatus::TIMEOUT;
            newNodes_.clear();
            regionSampling(samplingBounds(), params_.globalFailures, ptc);
            connectNewNodes(ptc);
        }
        const std::vector<std::size_t> path = Roadmap::extractPath(s, g, predecessor);
        std::vector<double> yaws(path.size());
        for (std::size_t k = 0; k + 1 < path.size(); ++k)
        {
            const Vec3 d = roadmap_.node(path[k + 1]).position - roadmap_.node(path[k]).position;
            yaws[k] = std::atan2(d.y(), d.x());
        }
        yaws.back() = goalYaw;
        yaws.front() = PositionYawStateSpace::yaw(start);
        publishPath(path, yaws);
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    }
}  // namespace hire::planners
