// Bircher et al. 2016: the best branch, its first edge as the solution, re-selection and the
// tree as OMPL planner data.
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hire/planners/nbvp/NBVP.h"
#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    std::vector<std::size_t> NBVP::branchTo(std::size_t node) const
    {
        std::vector<std::size_t> b;
        for (std::size_t i = node; i != 0; i = tree_[i].parent)
            b.push_back(i);
        b.push_back(0);
        return {b.rbegin(), b.rend()};
    }

    void NBVP::publish(const std::vector<std::size_t> &branch)
    {
        branch_ = branch;
        kept_.assign(branch.size() > 2 ? branch.size() - 2 : 0, NBVPNode());
        for (std::size_t k = 2; k < branch.size(); ++k)
            kept_[k - 2] = tree_[branch[k]];
        // Only the first edge is executed (receding horizon): [start, (root,) first node].
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        ompl::base::State *s = si_->allocState();
        const NBVPNode &first = tree_[branch[1]];
        PositionYawStateSpace::set(s, start_, startYaw_);
        path->append(s);
        const Vec3 root = tree_[0].position;
        if ((root - start_).norm() > 1e-9)
        {
            const Vec3 d = first.position - root;
            PositionYawStateSpace::set(s, root, std::atan2(d.y(), d.x()));
            path->append(s);
        }
        PositionYawStateSpace::set(s, first.position, first.yaw);
        path->append(s);
        si_->freeState(s);
        pdef_->clearSolutionPaths();
        pdef_->addSolutionPath(path, false, 0.0, getName());
    }

    bool NBVP::reselect(const std::vector<Vec3> &blocked, double radius)
    {
        auto clear = [&](const Vec3 &a, const Vec3 &b)
        {
            for (const Vec3 &q : blocked)
            {
                const Vec3 d = b - a;
                const double t = d.squaredNorm() > 0
                                     ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0)
                                     : 0.0;
                if ((a + t * d - q).norm() <= radius)
                    return false;
            }
            return true;
        };
        std::size_t best = 0;
        for (std::size_t i = 1; i < tree_.size(); ++i)
        {
            const std::vector<std::size_t> b = branchTo(i);
            if (tree_[i].gain < params_.minBranchGain ||
                !clear(tree_[0].position, tree_[b[1]].position) ||
                (best != 0 && tree_[i].gain <= tree_[best].gain))
                continue;
            best = i;
        }
        if (best == 0)
            return false;
        publish(branchTo(best));
        return true;
    }

    double NBVP::viewGain(const Vec3 &p) const
    {
        return gain_ ? gain_->bestView(*map_, p).second : 0.0;
    }

    double NBVP::viewYaw(const Vec3 &p) const
    {
        return gain_ ? gain_->bestView(*map_, p).first : std::numeric_limits<double>::quiet_NaN();
    }

    void NBVP::notifyMapChanges(const std::vector<VoxelChange> & /*changes*/)
    {
        // The tree is drawn afresh every iteration and the kept branch is re-checked.
    }

    void NBVP::notifyFlownPath(const std::vector<Vec3> & /*positions*/) {}

    void NBVP::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        std::vector<ompl::base::State *> states;
        for (const NBVPNode &n : tree_)
        {
            states.push_back(si_->allocState());
            PositionYawStateSpace::set(states.back(), n.position, n.yaw);
        }
        for (std::size_t i = 0; i < tree_.size(); ++i)
        {
            // The vertex tag carries the node's view gain (voxels).
            const ompl::base::PlannerDataVertex v(states[i], int(tree_[i].viewGain));
            if (i == 0)
                data.addStartVertex(v);
            else
                data.addEdge(ompl::base::PlannerDataVertex(states[tree_[i].parent]), v);
        }
        data.decoupleFromPlanner();
        for (ompl::base::State *s : states)
            si_->freeState(s);
    }
}  // namespace hire::planners
