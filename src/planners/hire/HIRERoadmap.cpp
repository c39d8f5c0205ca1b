// Paper Sec. IV-B, Alg. 1: heuristic incremental roadmap construction.
#include <cmath>

#include "hire/planners/hire/FrontierValidStateSampler.h"
#include "hire/planners/hire/HIRE.h"

namespace hire::planners
{
    std::size_t HIRE::connectStart(const Vec3 &p)
    {
        // The robot's position joins the roadmap (ignoring d_min, as PRM adds its start state)
        // unless a node connected to it already sits within half a voxel.
        const std::size_t nn = roadmap_.nearest(p);
        if (nn != Roadmap::kNone &&
            (roadmap_.node(nn).position - p).norm() <= 0.5 * map_->resolution())
            return nn;
        if (!isFree(p))
        {
            // The robot stands where the map says "not free" (unknown voxels around it, or it
            // drifted close to an obstacle): it plans from the nearest node within one edge
            // length, which the trajectory reaches first.
            if (nn != Roadmap::kNone &&
                (roadmap_.node(nn).position - p).norm() <= params_.maxEdgeLength)
                return nn;
            OMPL_WARN("%s: start position is not free and no roadmap node is within %g m",
                      getName().c_str(), params_.maxEdgeLength);
            return Roadmap::kNone;
        }
        const std::size_t s = roadmap_.addNode(p);
        newNodes_.push_back(s);
        return s;
    }

    bool HIRE::tryInsert(const Vec3 &p)
    {
        // Validity check of Alg. 1, lines 9-11: the node is free and d_min <= |n - nn| <= d_max.
        if (!map_->bounds().contains(p) || !isFree(p))
            return false;
        const std::size_t nn = roadmap_.nearest(p);
        if (nn != Roadmap::kNone)
        {
            const double d = (roadmap_.node(nn).position - p).norm();
            if (d < params_.minNodeDistance || d > params_.maxEdgeLength)
                return false;
        }
        newNodes_.push_back(roadmap_.addNode(p));
        return true;
    }

    void HIRE::growRoadmap(const Vec3 &robot, const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Heuristic stage (lines 5-13): weighted samples in the frontier circles; each of the k
        // nearest nodes is extended toward the sample by delta. Deviation from the paper: every
        // failed candidate counts toward N_max (the paper counts only spacing failures, which never
        // ends when all extensions fall in occupied or unknown space).
        if (!frontiers_.empty())
        {
            // A frontier on a slice outside the sampling bounds (below a raised floor) is
            // approached from the nearest height inside them.
            const Box3 bounds = samplingBounds();
            int failures = 0;
            while (failures < params_.frontierFailures && !ptc)
            {
                const Vec3 target = FrontierValidStateSampler::samplePoint(frontiers_, rng_)
                                        .cwiseMax(bounds.min())
                                        .cwiseMin(bounds.max());
                for (std::size_t n : roadmap_.kNearest(target, std::size_t(params_.neighbours)))
                {
                    const Vec3 from = roadmap_.node(n).position;
                    const Vec3 dir = target - from;
                    const double len = dir.norm();
                    if (len < 1e-9)
                        continue;
                    const Vec3 ext = from + dir * (std::min(params_.extensionDistance, len) / len);
                    if (!tryInsert(ext))
                        ++failures;
                }
            }
        }
        // Local (line 14) and global (line 15) region sampling.
        const Vec3 half(params_.localRegionXY, params_.localRegionXY, params_.localRegionZ);
        Box3 local(robot - half, robot + half);
        local = local.intersection(samplingBounds());
        if (!local.isEmpty())
            regionSampling(local, params_.localFailures, ptc);
        regionSampling(samplingBounds(), params_.globalFailures, ptc);
    }

    void HIRE::regionSampling(const Box3 &region, int maxFailures,
                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        int failures = 0;
        while (failures < maxFailures && !ptc)
            if (!tryInsert(uniformIn(region)))
                ++failures;
    }

    void HIRE::connectNewNodes(const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Line 16: collision-free edges from each new node to its neighbourhood (k nearest within
        // d_max).
        for (std::size_t i : newNodes_)
        {
            if (ptc)
                break;
            connectNode(i);
        }
    }

    void HIRE::connectNode(std::size_t i)
    {
        const Vec3 p = roadmap_.node(i).position;
        for (std::size_t n : roadmap_.kNearest(p, std::size_t(params_.neighbours) + 1))
        {
            if (n == i || roadmap_.hasEdge(i, n))
                continue;
            const Vec3 q = roadmap_.node(n).position;
            if ((q - p).norm() <= params_.maxEdgeLength && isEdgeFree(p, q))
                roadmap_.addEdge(i, n);
        }
    }

    namespace
    {
        /// The start's component of the roadmap: membership by node, its nodes, the goal
        /// candidates outside it, and whether it holds one.
        struct StartComponent
        {
            std::vector<char> member;
            std::vector<std::size_t> nodes, outside;
            bool reached{false};
        };

        StartComponent startComponent(const Roadmap &roadmap, std::size_t start,
                                      const PathSelector &goals,
                                      const std::vector<unsigned> &goalVisits)
        {
            std::vector<double> distance;
            std::vector<std::size_t> predecessor;
            roadmap.shortestPaths(start, distance, predecessor);
            StartComponent c;
            c.member.assign(roadmap.nodeCount(), 0);
            for (std::size_t i = 0; i < roadmap.nodeCount(); ++i)
            {
                c.member[i] = std::isfinite(distance[i]);
                if (c.member[i])
                    c.nodes.push_back(i);
                if (!goals.isGoalCandidate(roadmap, i, goalVisits))
                    continue;
                if (c.member[i])
                    c.reached = true;
                else
                    c.outside.push_back(i);
            }
            return c;
        }
    }  // namespace

    bool HIRE::reconnectStart(const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Ours, beyond Alg. 1: the start's component can hold no goal while others do, after
        // pruning cut the edges the robot came by (a box top seen from above turned the voxels
        // beside an edge occupied) and left it in a pocket too thin for the uniform stages to
        // sample. Grow that component as an RRT grows its tree: a sample within d_max of one of
        // its nodes (a share of them level with it) joins it when the motion is free and it keeps
        // d_min from the component's nodes, and connects to its neighbourhood, until a goal
        // candidate is reachable or reconnect_failures samples have failed.
        const PathSelector goals(params_);
        goalVisits_.resize(roadmap_.nodeCount(), 0);
        StartComponent c = startComponent(roadmap_, startNode_, goals, goalVisits_);
        const std::size_t before = roadmap_.nodeCount();
        int failures = 0;
        while (!c.reached && !c.outside.empty() && failures < params_.reconnectFailures && !ptc)
        {
            std::size_t from;
            Vec3 p;
            if (params_.reconnectGoalBias > 0.0 && rng_.uniform01() < params_.reconnectGoalBias)
                p = stepTowardsGoal(c.nodes, c.outside, from);
            else
            {
                from = c.nodes[std::size_t(rng_.uniformInt(0, int(c.nodes.size()) - 1))];
                const Vec3 &start = roadmap_.node(from).position;
                p = uniformInBall(start, params_.maxEdgeLength);
                if (rng_.uniform01() < params_.reconnectHorizontal)
                    p.z() = start.z();  // a level step: the pockets are slabs (above a box)
            }
            const Vec3 a = roadmap_.node(from).position;
            // d_min spaces the component's own nodes only: the sample may (and should) come
            // close to the other components' nodes, which the motions it bridges lead to.
            bool crowded = false;
            for (std::size_t n : roadmap_.kNearest(p, std::size_t(params_.neighbours)))
                crowded = crowded || (c.member[n] && (roadmap_.node(n).position - p).norm() <
                                                         params_.minNodeDistance);
            if (crowded || !map_->bounds().contains(p) || !isEdgeFree(a, p))
            {
                ++failures;
                continue;
            }
            const std::size_t i = roadmap_.addNode(p);
            newNodes_.push_back(i);
            roadmap_.addEdge(from, i);
            connectNode(i);
            evaluateGain(i);
            c.member.push_back(1);
            c.nodes.push_back(i);
            bool joined = false;
            for (std::size_t n : roadmap_.neighbours(i))
                joined = joined || !c.member[n];
            if (joined)
                c = startComponent(roadmap_, startNode_, goals, goalVisits_);
        }
        stats_.reconnected = roadmap_.nodeCount() - before;
        return c.reached;
    }

    Vec3 HIRE::stepTowardsGoal(const std::vector<std::size_t> &component,
                               const std::vector<std::size_t> &outside, std::size_t &from)
    {
        const Vec3 goal =
            roadmap_.node(outside[std::size_t(rng_.uniformInt(0, int(outside.size()) - 1))])
                .position;
        double nearest = kInfinity;
        for (std::size_t n : component)
            if (const double d2 = (roadmap_.node(n).position - goal).squaredNorm(); d2 < nearest)
            {
                nearest = d2;
                from = n;
            }
        const Vec3 &a = roadmap_.node(from).position;
        const double d = (goal - a).norm();
        // A jitter of a quarter step keeps repeated tries from the same node from being one try.
        const Vec3 step =
            d > params_.maxEdgeLength ? a + (goal - a) * (params_.maxEdgeLength / d) : goal;
        return step + uniformInBall(Vec3::Zero(), 0.25 * params_.maxEdgeLength);
    }
}  // namespace hire::planners
