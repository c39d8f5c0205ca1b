#include "hire/exploration/PeopleTracker.h"

#include <algorithm>
#include <cmath>

namespace hire::exploration
{
    const ParamTable<PeopleTrackerParams> &PeopleTrackerParams::table()
    {
        using P = PeopleTrackerParams;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("track_timeout", &P::trackTimeout, ParamRange::closed(0, 60),
                      "PeopleTrackerParams::trackTimeout",
                      "a track unseen this long is dropped (s)")
                .real("blocked_step", &P::blockedStep, ParamRange::closed(0.05, 10),
                      "PeopleTrackerParams::blockedStep",
                      "spacing of predicted points that block waypoints (s)")
                .real("blocked_radius", &P::blockedRadius, ParamRange::closed(0, 10),
                      "PeopleTrackerParams::blockedRadius",
                      "roadmap nodes this close to a blocked point are avoided (m)")
                .real("arrival_hold", &P::arrivalHold, ParamRange::closed(0, 10),
                      "PeopleTrackerParams::arrivalHold",
                      "hover at a trajectory's end that the people check covers too (s)")
                .real("map_mask_margin", &P::mapMaskMargin, ParamRange::closed(0, 2),
                      "PeopleTrackerParams::mapMaskMargin",
                      "depth points this close to a person box are not mapped (m)")
                .real("stale_after", &P::staleAfter, ParamRange::closed(0, 60),
                      "PeopleTrackerParams::staleAfter",
                      "a person undetected this long is out of view: a growing box (s)")
                .real("stale_growth", &P::staleGrowth, ParamRange::closed(0, 10),
                      "PeopleTrackerParams::staleGrowth",
                      "growth of an out-of-view box beyond the person's last speed (m/s)")
                .real("max_stale_growth", &P::maxStaleGrowth, ParamRange::closed(0, 10),
                      "PeopleTrackerParams::maxStaleGrowth", "cap of that growth on each side (m)")
                .real("observe_range", &P::observeRange, ParamRange::closed(0, 50),
                      "PeopleTrackerParams::observeRange",
                      "out-of-view boxes shrink to what the camera has not seen empty within this "
                      "range (m); 0 = off")
                .real("reach_step", &P::reachStep, ParamRange::closed(0.05, 5),
                      "PeopleTrackerParams::reachStep",
                      "walking time across one cell of an out-of-view person's set (s)")
                .integer("reach_max_cells", &P::reachMaxCells, ParamRange::closed(1, 1000),
                         "PeopleTrackerParams::reachMaxCells",
                         "cells of that set on each side of the last detection")
                .real("arrival_horizon", &P::arrivalHorizon, ParamRange::closed(0, 60),
                      "PeopleTrackerParams::arrivalHorizon",
                      "goals a tracked person walks into by the robot's arrival are refused, "
                      "the person followed this long after its detection (s); 0 = off")
                .include(trajectory::PeopleCheckParams::table(), &P::check);
        return t;
    }

    void PeopleTrackerParams::validate() const
    {
        table().check(*this);
    }

    PeopleTracker::PeopleTracker(const PeopleTrackerParams &params) : params_(params)
    {
        params_.validate();
    }

    void PeopleTracker::update(const DynamicObstacles &detections, double now)
    {
        trajectory::validateObstacles(detections);
        for (const DynamicObstacle &d : detections)
        {
            auto it =
                std::find_if(tracks_.begin(), tracks_.end(),
                             [&](const DynamicObstacle &p) { return d.id >= 0 && p.id == d.id; });
            if (it == tracks_.end())
            {
                tracks_.push_back(d);
                reach_.emplace_back();
            }
            else if (d.stamp >= it->stamp)
            {
                *it = d;
                reach_[std::size_t(it - tracks_.begin())].reset();
            }
        }
        keepTracks([&](std::size_t i) { return now - tracks_[i].stamp <= params_.trackTimeout; });
        rebuild(now);
    }

    void PeopleTracker::observe(const DepthImage &image, const CameraIntrinsics &k,
                                const Eigen::Isometry3d &T_world_optical, double t,
                                double cameraRange)
    {
        if (params_.observeRange <= 0.0 || image.width != k.width || image.height != k.height ||
            image.depth.size() != std::size_t(k.width) * std::size_t(k.height) ||
            !T_world_optical.matrix().allFinite() || !std::isfinite(t))
            return;
        const Eigen::Isometry3d T_optical_world = T_world_optical.inverse();
        // A person centred at p would be detected: p is in the image, within range, and the
        // pixel's surface (none: free out to the camera's range) lies beyond it.
        auto seen = [&](const Vec3 &p)
        {
            const Vec3 q = T_optical_world * p;
            const double range = q.norm();
            if (!(q.z() > 0.0) || range > params_.observeRange)
                return false;
            const double u = k.fx * q.x() / q.z() + k.cx, v = k.fy * q.y() / q.z() + k.cy;
            if (!(u >= 0.0 && v >= 0.0 && u < k.width && v < k.height))
                return false;
            const float d = image.at(int(u), int(v));
            if (!std::isfinite(d) || d <= 0.0f)
                return range <= cameraRange;
            return double(d) >= q.z();
        };
        bool changed = false;
        for (std::optional<ReachableSet> &r : reach_)
            changed = (r && r->clear(t, seen)) || changed;
        if (!changed)
            return;
        // Seen everywhere it could be: the track no longer describes anyone.
        keepTracks([&](std::size_t i) { return !reach_[i] || !reach_[i]->empty(t); });
        rebuild(t);
    }

    void PeopleTracker::keepTracks(const std::function<bool(std::size_t)> &keep)
    {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < tracks_.size(); ++i)
        {
            if (!keep(i))
                continue;
            if (kept != i)  // (a self-move would empty the set)
            {
                tracks_[kept] = tracks_[i];
                reach_[kept] = std::move(reach_[i]);
            }
            ++kept;
        }
        tracks_.resize(kept);
        reach_.resize(kept);
    }

    void PeopleTracker::makeTurnable(DynamicObstacle &p) const
    {
        p.spread = p.velocity.cwiseAbs() + Vec3::Constant(params_.staleGrowth);
        p.spread.z() = 0.0;
        p.maxGrowth = Vec3::Constant(params_.maxStaleGrowth);
        p.velocity.setZero();
    }

    DynamicObstacles PeopleTracker::turnable() const
    {
        DynamicObstacles out = people_;
        for (DynamicObstacle &p : out)
            if (p.spread.isZero())
                makeTurnable(p);
        return out;
    }

    void PeopleTracker::rebuild(double now)
    {
        // A person out of view may have stopped or turned at the end of its walk: instead of
        // a constant-velocity guess it is a box at its last position that grows, in both
        // directions, at its last speed along each horizontal axis (plus staleGrowth), less
        // the places seen empty since (observe).
        people_.clear();
        inView_.clear();
        for (std::size_t i = 0; i < tracks_.size(); ++i)
        {
            DynamicObstacle p = tracks_[i];
            if (now - p.stamp <= params_.staleAfter)
            {
                people_.push_back(p);
                inView_.push_back(p);
                continue;
            }
            makeTurnable(p);
            if (params_.observeRange > 0.0 && params_.maxStaleGrowth > 0.0)
            {
                if (!reach_[i])
                    reach_[i].emplace(p.position, p.stamp, p.spread, params_.maxStaleGrowth,
                                      params_.reachStep, params_.reachMaxCells);
                const Box3 centres = reach_[i]->centreBounds(now);
                if (centres.isEmpty())
                    continue;
                // The box of the centres now, growing from now on up to the cap around the
                // last detection on the side with more room left (one growth per axis: the
                // other side may pass the cap, a larger set, never a smaller one).
                const Vec3 capLow = p.position - p.maxGrowth, capHigh = p.position + p.maxGrowth;
                p.maxGrowth = (centres.min() - capLow).cwiseMax(capHigh - centres.max());
                p.maxGrowth = p.maxGrowth.cwiseMax(Vec3::Zero());
                p.position.head<2>() = centres.center().head<2>();
                p.size.head<2>() += centres.sizes().head<2>();
                p.stamp = now;
            }
            people_.push_back(p);
        }
    }

    bool PeopleTracker::conflicts(const trajectory::Trajectory &traj, double t) const
    {
        return conflicts(traj, t, people_);
    }

    bool PeopleTracker::conflicts(const trajectory::Trajectory &traj, double t,
                                  const DynamicObstacles &people, Vec3 *where) const
    {
        if (people.empty() || traj.empty())
            return false;
        const double from = std::max(0.0, t - traj.startTime());
        auto position = [&traj](double s) { return traj.sample(s).position; };  // holds past end
        trajectory::PeopleConflict conflict;
        if (trajectory::checkAgainstPeople(position, traj.duration() + params_.arrivalHold,
                                           traj.startTime(), people, params_.check, from,
                                           &conflict))
            return false;
        if (where != nullptr)
            *where = position(conflict.time);
        return true;
    }

    bool PeopleTracker::inWayAtArrival(const Vec3 &goal, double arrival) const
    {
        if (tracks_.empty() || params_.arrivalHorizon <= 0.0)
            return false;
        // The hard check's sampler over the hover at the goal, with each person's own box (a
        // reachable set grown over ~15 s would refuse every goal within metres of anyone
        // standing or walking past) followed for arrivalHorizon, and no claim made beyond it.
        trajectory::PeopleCheckParams check = params_.check;
        check.prediction.horizon = params_.arrivalHorizon;
        check.prediction.holdBeyondHorizon = false;
        return !trajectory::checkAgainstPeople([&goal](double) { return goal; },
                                               params_.arrivalHold, arrival, tracks_, check);
    }

    std::vector<Vec3> PeopleTracker::blockedPoints(double t) const
    {
        std::vector<Vec3> out;
        const double horizon = params_.check.prediction.horizon;
        for (const DynamicObstacle &o : people_)
            for (double tau = 0.0; tau <= horizon + 1e-9; tau += params_.blockedStep)
            {
                const double at = std::max(t, o.stamp) + tau;
                const Vec3 c = o.predict(at);
                out.push_back(c);
                if (o.spread.isZero())
                    continue;
                // A growing box blocks its horizontal extent, not just its centre.
                const Vec3 grown = o.halfExtentsAt(at) - 0.5 * o.size;
                for (const Vec3 &d : {Vec3(grown.x(), 0, 0), Vec3(0, grown.y(), 0)})
                {
                    out.push_back(c + d);
                    out.push_back(c - d);
                }
            }
        return out;
    }

    bool PeopleTracker::isOnPerson(const Vec3 &p, double t) const
    {
        // The person's own box at its constant-velocity prediction, not the reachable set of
        // one out of view: that grows to metres and, as a mask, kept whole regions unmapped
        // (corridor_dynamic_9 seed 7: two walkers pacing across the corridor ahead hid its end
        // from the map; the mission ended at coverage 0.75).
        for (const DynamicObstacle &o : tracks_)
        {
            if (trajectory::signedDistanceToBox(p, o.predict(t), 0.5 * o.size) <=
                params_.mapMaskMargin)
                return true;
        }
        return false;
    }
}  // namespace hire::exploration
