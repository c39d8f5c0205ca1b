// Paper Sec. IV-C: node pruning and information-gain update.
#include <cmath>
#include <unordered_set>

#include "hire/planners/hire/HIRE.h"

namespace hire::planners
{
    void HIRE::pruneChanged()
    {
        if (newlyOccupied_.empty())
            return;
        // A voxel that turned occupied can invalidate a node whose box overlaps it, or an edge
        // passing near it. Every point of an edge lies within d_max / 2 of one of its ends, so the
        // nodes to re-check are those within d_max / 2 + box half diagonal + voxel half diagonal.
        const double voxelRadius = 0.5 * std::sqrt(3.0) * map_->resolution();
        const double radius = 0.5 * params_.maxEdgeLength + robotRadius_ + voxelRadius;
        std::unordered_set<std::size_t> suspects;
        for (const Vec3 &v : newlyOccupied_)
            for (std::size_t n : roadmap_.withinRadius(v, radius))
                suspects.insert(n);
        newlyOccupied_.clear();
        for (std::size_t n : suspects)
        {
            if (!roadmap_.node(n).alive)
                continue;
            if (!isFree(roadmap_.node(n).position))
            {
                roadmap_.removeNode(n);
                ++stats_.pruned;
                continue;
            }
            for (std::size_t m : roadmap_.neighbours(n))
                if (!isEdgeFree(roadmap_.node(n).position, roadmap_.node(m).position))
                    roadmap_.removeEdge(n, m);
        }
    }

    void HIRE::evaluateGain(std::size_t i)
    {
        RoadmapNode &n = roadmap_.node(i);
        n.gains = gain_->evaluate(*map_, n.position, &unseen_).values();
        const auto best = gain_->best(n.gains);
        n.bestYaw = best.first;
        n.bestGain = best.second;
        n.gainEpoch = iteration_;
        ++stats_.gainsEvaluated;
    }

    void HIRE::updateGains(const ompl::base::PlannerTerminationCondition &ptc)
    {
        // New nodes, and nodes close to the path flown since the last iteration.
        std::unordered_set<std::size_t> todo(newNodes_.begin(), newNodes_.end());
        for (const Vec3 &p : flown_)
            for (std::size_t n : roadmap_.withinRadius(p, params_.gainUpdateRadius))
                todo.insert(n);
        flown_.clear();
        for (std::size_t n : todo)
        {
            if (ptc)
                break;
            if (roadmap_.node(n).alive)
                evaluateGain(n);
        }
    }
}  // namespace hire::planners
