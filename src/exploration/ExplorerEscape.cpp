// The dynamic module's last resort (paper IV-D "hover safely when nothing is feasible"): a
// hovering robot is not safe when a tracked person walks into it, so it side-steps to the nearby
// known-free point that keeps the largest predicted gap to the people.
#include <cmath>
#include <limits>

#include "hire/exploration/Explorer.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/trajectory/PeopleCheck.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::exploration
{
    double Explorer::predictedGap(const trajectory::PositionAt &position, double t) const
    {
        // position(s) is where the robot is at t + s, over the people's prediction horizon.
        double gap = std::numeric_limits<double>::infinity();
        trajectory::checkAgainstPeople(position, tracker_.params().check.prediction.horizon, t,
                                       tracker_.people(), tracker_.params().check, 0.0, nullptr,
                                       &gap);
        return gap;
    }

    double Explorer::predictedGap(const Vec3 &position, double t) const
    {
        return predictedGap([&position](double) { return position; }, t);
    }

    bool Explorer::hoverThreatened(double t) const
    {
        if (tracker_.empty())
            return false;
        return predictedGap(hoverPosition_, t) < params_.escapeGap;
    }

    bool Explorer::escape(double t, const Vec3 &position, double yaw)
    {
        if (!robotHalf_)
            return false;
        const Vec3 half = *robotHalf_;
        trajectory::TrapezoidParams trapezoid;
        trapezoid.maxVel = params_.maxVelocity;
        trapezoid.maxAcc = params_.maxAcceleration;
        trajectory::YawParams yawParams;
        yawParams.maxYawRate = params_.maxYawRate;

        // Only where the planner may plan from next (the state space's bounds, e.g. above the
        // floor clearance).
        const Box3 bounds = si_->getStateSpace()->as<spaces::PositionYawStateSpace>()->bounds();
        std::unique_ptr<trajectory::Trajectory> best;
        double bestGap = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < params_.escapeDirections; ++k)
            for (double dz : {0.0, params_.escapeClimb, -params_.escapeClimb})
            {
                const double a = 2.0 * M_PI * k / params_.escapeDirections;
                const Vec3 q = position + Vec3(params_.escapeDistance * std::cos(a),
                                               params_.escapeDistance * std::sin(a), dz);
                if (!bounds.contains(q) || !map_->isBoxFree(q, half, UnknownPolicy::Occupied) ||
                    !map_->isSegmentFree(position, q, half, UnknownPolicy::Occupied))
                    continue;
                auto candidate =
                    std::make_unique<trajectory::Trajectory>(trajectory::Trajectory::fromWaypoints(
                        {position, q}, {yaw, yaw}, yaw, t, trapezoid, yawParams));
                const double gap =
                    predictedGap([&](double s) { return candidate->sample(s).position; }, t);
                if (gap > bestGap)
                {
                    bestGap = gap;
                    best = std::move(candidate);
                }
            }
        if (!best || bestGap <= predictedGap(position, t))  // moving must beat staying
            return false;
        trajectory_ = std::move(best);
        path_.clear();  // no goal: the next iteration plans afresh from where it ends
        return true;
    }
}  // namespace hire::exploration
