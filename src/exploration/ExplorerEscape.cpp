// The dynamic module's last resort (paper IV-D "hover safely when nothing is feasible"): a
// hovering robot is not safe when a tracked person walks into it, so it side-steps to the nearby
// known-free point that keeps the largest predicted gap to the people.
#include <algorithm>
#include <cmath>
#include <optional>

#include "hire/exploration/Explorer.h"
#include "hire/trajectory/PeopleCheck.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::exploration
{
    double Explorer::predictedGap(const trajectory::PositionAt &position, double t,
                                  const DynamicObstacles &people, double horizon) const
    {
        // position(s) is where the robot is at t + s, over the horizon.
        trajectory::PeopleCheckParams check = tracker_.params().check;
        check.prediction.horizon = horizon;
        double gap = kInfinity;
        trajectory::checkAgainstPeople(position, horizon, t, people, check, 0.0, nullptr, &gap);
        return gap;
    }

    double Explorer::predictedGap(const trajectory::PositionAt &position, double t) const
    {
        return predictedGap(position, t, tracker_.people(),
                            tracker_.params().check.prediction.horizon);
    }

    double Explorer::sideStepGap(const trajectory::PositionAt &position, double t) const
    {
        // Everyone over the hard check's horizon; the people in view (constant velocity, not a
        // reachable set: grown over escapeHorizon that covers every step, and the robot kept
        // stepping, 27 times in 12 s, as a walker left its view) over escapeHorizon too.
        return std::min(predictedGap(position, t),
                        predictedGap(position, t, tracker_.inView(), params_.escapeHorizon));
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

    std::pair<double, double> Explorer::watchYaw(double t) const
    {
        // The nearest person out of view is the one to look for. Where the camera's views shrink
        // the reachable sets (people.observe_range), at the centre of its set: a look there
        // re-detects it or shrinks the set. Otherwise where it would be had it walked on (the
        // best guess to look at, though not trusted for safety).
        std::optional<Vec3> watched;
        double nearest = params_.depthMaxRange;
        auto consider = [&](const Vec3 &target, double distance)
        {
            if (distance < nearest)
            {
                nearest = distance;
                watched = target;
            }
        };
        if (tracker_.params().observeRange > 0.0)
        {
            for (const DynamicObstacle &o : tracker_.people())
                if (!o.spread.isZero())  // out of view
                {
                    const Box3 box = o.boxAt(t);
                    consider(box.center(),
                             box.exteriorDistance(
                                 Vec3(hoverPosition_.x(), hoverPosition_.y(), box.center().z())));
                }
        }
        else
            for (const DynamicObstacle &o : tracker_.tracks())
                if (t - o.stamp > tracker_.params().staleAfter)
                {
                    const Vec3 guess = o.predict(t);
                    consider(guess, (guess - hoverPosition_).head<2>().norm());
                }
        if (watched)
        {
            const Vec3 to = *watched - hoverPosition_;
            return {std::atan2(to.y(), to.x()), 0.0};
        }
        const double rate = params_.hoverScanRate;
        return {std::remainder(hoverYaw_ + rate * (t - hoverSince_), 2.0 * M_PI), rate};
    }

    double Explorer::startClearance(const Vec3 &start, double margin) const
    {
        const double step = 0.25 * map_->resolution();
        double m = margin;
        while (m > 0.0 &&
               !map_->isBoxFree(start, *robotHalf_ + Vec3::Constant(m), UnknownPolicy::Occupied))
            m = std::max(0.0, m - step);
        return m;
    }

    Vec3 Explorer::stoppingPoint(const Vec3 &position, const Vec3 &velocity) const
    {
        return position + velocity * (velocity.norm() / (2.0 * params_.maxAcceleration));
    }

    std::unique_ptr<trajectory::Trajectory> Explorer::brakeAndMove(double t, const Vec3 &position,
                                                                   const Vec3 &velocity, double yaw,
                                                                   const Vec3 &target) const
    {
        trajectory::TrapezoidParams trapezoid;
        trapezoid.maxVel = params_.maxVelocity;
        trapezoid.maxAcc = params_.maxAcceleration;
        trajectory::YawParams yawParams;
        yawParams.maxYawRate = params_.maxYawRate;
        return std::make_unique<trajectory::Trajectory>(trajectory::Trajectory::fromWaypoints(
            {position, stoppingPoint(position, velocity), target}, {yaw, yaw, yaw}, yaw, t,
            trapezoid, yawParams, 0.0, velocity.norm()));
    }

    bool Explorer::leavesContact(const Vec3 &a, const Vec3 &b) const
    {
        // Sampled at a tenth of a voxel, so that a box's corner cannot pass a voxel's corner
        // between samples by more than that.
        const double r = map_->resolution();
        const Vec3 h = *robotHalf_;
        auto range = [&](const Vec3 &c, Eigen::Vector3i &lo, Eigen::Vector3i &hi)
        {
            for (int i = 0; i < 3; ++i)
            {
                lo[i] = int(std::floor((c[i] - h[i]) / r));
                hi[i] = int(std::floor((c[i] + h[i]) / r));
            }
        };
        Eigen::Vector3i lo0, hi0, lo, hi;
        range(a, lo0, hi0);
        const int steps = int(std::ceil((b - a).norm() / (0.1 * r)));
        for (int s = 1; s <= steps; ++s)
        {
            range(a + (b - a) * (double(s) / steps), lo, hi);
            for (int z = lo.z(); z <= hi.z(); ++z)
                for (int y = lo.y(); y <= hi.y(); ++y)
                    for (int x = lo.x(); x <= hi.x(); ++x)
                    {
                        const Eigen::Vector3i k(x, y, z);
                        const bool overlapped =
                            (k.array() >= lo0.array()).all() && (k.array() <= hi0.array()).all();
                        if (!overlapped && map_->state((k.cast<double>() + Vec3::Constant(0.5)) *
                                                       r) == VoxelState::Occupied)
                            return false;
                    }
        }
        return true;
    }

    std::vector<Vec3> Explorer::sideStepMoves() const
    {
        std::vector<Vec3> moves;
        for (int k = 0; k < params_.escapeDirections; ++k)
            for (double dz : {0.0, params_.escapeClimb, -params_.escapeClimb})
            {
                const double a = 2.0 * M_PI * k / params_.escapeDirections;
                moves.emplace_back(params_.escapeDistance * std::cos(a),
                                   params_.escapeDistance * std::sin(a), dz);
            }
        return moves;
    }

    std::unique_ptr<trajectory::Trajectory> Explorer::bestSideStep(double t, const Vec3 &position,
                                                                   const Vec3 &velocity, double yaw,
                                                                   const std::vector<Vec3> &moves,
                                                                   double clearFrom, double margin,
                                                                   const SideStepScore &score,
                                                                   double &bestScore) const
    {
        bestScore = -kInfinity;
        if (!robotHalf_)
            return nullptr;
        const Vec3 half = *robotHalf_ + Vec3::Constant(params_.escapeMargin);
        // A robot closer than the margin to mapped or unknown space (hovering beside a wall not
        // seen whole) would find every path blocked at its start and stay in a person's way: its
        // paths keep the clearance it has. Not the bare box: a voxel mostly inside a thin wall
        // can be mapped free by rays grazing the wall's face, and a bare-box side-step touched a
        // wall's end that way (floorplan2_dynamic_5 seed 1, in an experiment with grown
        // predictions). Computed once: the same for every direction.
        const Vec3 stop = stoppingPoint(position, velocity);
        const Vec3 pathHalf = *robotHalf_ + Vec3::Constant(startClearance(stop, margin));
        // Only where the planner may plan from next.
        const Box3 bounds = planningBounds();
        std::unique_ptr<trajectory::Trajectory> best;
        for (const Vec3 &move : moves)
        {
            // A robot above or below the bounds (a trajectory overshooting them) steps back
            // into them.
            Vec3 q = stop + move;
            q.z() = std::clamp(q.z(), bounds.min().z(), bounds.max().z());
            if (!bounds.contains(q) || (q - stop).norm() <= 0.0)
                continue;
            const Vec3 from = stop + clearFrom * (q - stop).normalized();
            // Above the end, the margin stops half a voxel short of the top of the map's bounds
            // (unknown beyond them; a box face on theirs reads the voxel beyond): over the
            // people (overflyClearance) the robot flies closer to it than the margin, and no
            // step there was possible, not even the way out of a contact.
            const double room =
                map_->bounds().max().z() - 0.5 * map_->resolution() - q.z() - robotHalf_->z();
            const Vec3 endHalf(half.x(), half.y(),
                               robotHalf_->z() + std::clamp(room, 0.0, params_.escapeMargin));
            if (!map_->isBoxFree(q, endHalf, UnknownPolicy::Occupied))
                continue;
            if (!map_->isSegmentFree(from, q, pathHalf, UnknownPolicy::Occupied) ||
                (clearFrom > 0.0 && !leavesContact(stop, from)))
                continue;
            auto candidate = brakeAndMove(t, position, velocity, yaw, q);
            const double value = score(*candidate, q);
            if (value > bestScore)
            {
                bestScore = value;
                best = std::move(candidate);
            }
        }
        return best;
    }

    void Explorer::flySideStep(std::unique_ptr<trajectory::Trajectory> step, bool escaping)
    {
        trajectory_ = std::move(step);
        escaping_ = escaping;
        unfrozen_ = false;  // checked against everyone's prediction
        path_.clear();      // no goal: the next iteration plans afresh from where it ends
    }

    bool Explorer::escape(double t, const Vec3 &position, const Vec3 &velocity, double yaw)
    {
        auto gapOf = [&](const trajectory::Trajectory &c)
        { return sideStepGap([&](double s) { return c.sample(s).position; }, t); };
        double bestGap = 0.0;
        auto best = bestSideStep(
            t, position, velocity, yaw, sideStepMoves(), 0.0, params_.escapeMargin,
            [&](const trajectory::Trajectory &c, const Vec3 &) { return gapOf(c); }, bestGap);
        bool climbing = false;  // above the people (ExplorerParams::refugeClearance)
        if (auto climb = climbOverPeople(t, position, velocity, yaw))
        {
            const double gap = gapOf(*climb);
            if (gap > bestGap)
            {
                bestGap = gap;
                best = std::move(climb);
                climbing = true;
            }
        }
        // Moving must beat staying, or flying on with the side-step under way, by escapeMinGain.
        const trajectory::Trajectory *underWay = escaping_ ? trajectory_.get() : nullptr;
        const double current =
            underWay
                ? sideStepGap([&](double s)
                              { return underWay->sample(t - underWay->startTime() + s).position; },
                              t)
                : sideStepGap([&position](double) { return position; }, t);
        if (!best || bestGap <= current + params_.escapeMinGain)
            return false;
        flySideStep(std::move(best), true);
        refuges_ += climbing ? 1 : 0;
        return true;
    }

    std::unique_ptr<trajectory::Trajectory> Explorer::climbOverPeople(double t,
                                                                      const Vec3 &position,
                                                                      const Vec3 &velocity,
                                                                      double yaw) const
    {
        if (params_.refugeClearance <= 0.0 || !peopleSeen() || !robotHalf_)
            return nullptr;
        const Vec3 stop = stoppingPoint(position, velocity);
        const Vec3 q(stop.x(), stop.y(), peopleTop_ + params_.refugeClearance + robotHalf_->z());
        if (stop.z() >= q.z() || !planningBounds().contains(q))
            return nullptr;
        // The escape margin beside the climb, not above it: the refuge lies between the people's
        // heads and the top of the bounds, where there may be little more than the robot's height.
        const Vec3 margin(params_.escapeMargin, params_.escapeMargin, 0.0);
        const Vec3 half =
            *robotHalf_ +
            margin.cwiseMin(Vec3::Constant(startClearance(stop, params_.escapeMargin)));
        if (!map_->isSegmentFree(stop, q, half, UnknownPolicy::Occupied))
            return nullptr;
        return brakeAndMove(t, position, velocity, yaw, q);
    }

    bool Explorer::recover(double t, const Vec3 &position, const Vec3 &velocity, double yaw)
    {
        // The robot box overlaps mapped obstacles (a tracking error at a wall), or the planner's
        // box grown by its margin does: every path from here is blocked at its start. Move to the
        // nearby point farthest from the obstacles, its end checked with the escape margin. Where
        // the bare box overlaps, the path is checked with it from escapeDistance / 2 on (the
        // overlap being left); where it does not, the whole path keeps the clearance the robot
        // has, up to the planning margin: a move checked with the bare box from halfway grazed a
        // wall's corner by under a millimetre (tall tunnel).
        const Vec3 stop = stoppingPoint(position, velocity);
        const bool overlapping =
            robotHalf_ && !map_->isBoxFree(stop, *robotHalf_, UnknownPolicy::Occupied);
        const double clearFrom = overlapping ? 0.5 * params_.escapeDistance : 0.0;
        const double margin =
            overlapping || !robotHalf_ ? 0.0 : (plannerHalf_ - *robotHalf_).minCoeff();
        double clearance = 0.0;
        auto best = bestSideStep(
            t, position, velocity, yaw, sideStepMoves(), clearFrom, margin,
            [&](const trajectory::Trajectory &c, const Vec3 &q)
            {
                const double gap =
                    tracker_.empty()
                        ? kInfinity
                        : predictedGap([&](double s) { return c.sample(s).position; }, t);
                return gap < tracker_.params().check.margin ? -1.0 : map_->distance(q);
            },
            clearance);
        if (!best || clearance < 0.0)
            return false;
        flySideStep(std::move(best), false);
        return true;
    }
}  // namespace hire::exploration
