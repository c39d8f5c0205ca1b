#include "hire/exploration/PeopleTracker.h"

#include <algorithm>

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
                .real("map_mask_margin", &P::mapMaskMargin, ParamRange::closed(0, 2),
                      "PeopleTrackerParams::mapMaskMargin",
                      "depth points this close to a person box are not mapped (m)")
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
                std::find_if(people_.begin(), people_.end(),
                             [&](const DynamicObstacle &p) { return d.id >= 0 && p.id == d.id; });
            if (it == people_.end())
                people_.push_back(d);
            else if (d.stamp >= it->stamp)
                *it = d;
        }
        people_.erase(std::remove_if(people_.begin(), people_.end(),
                                     [&](const DynamicObstacle &p)
                                     { return now - p.stamp > params_.trackTimeout; }),
                      people_.end());
    }

    bool PeopleTracker::conflicts(const trajectory::Trajectory &traj, double t) const
    {
        if (people_.empty() || traj.empty())
            return false;
        const double from = std::max(0.0, t - traj.startTime());
        if (traj.isSpline())
            return !trajectory::checkAgainstPeople(traj.spline(), traj.startTime(), people_,
                                                   params_.check, from);
        // A polyline reference: the same check on its samples.
        const Vec3 half = params_.check.robotHalfExtents;
        for (double tau = from; tau <= traj.duration() + 1e-9; tau += params_.check.checkInterval)
        {
            const Vec3 p = traj.sample(tau).position;
            const double abs = traj.startTime() + tau;
            for (const DynamicObstacle &o : people_)
            {
                const double age = trajectory::predictionAge(o, abs, params_.check.prediction);
                if (age < 0)
                    continue;
                const Vec3 c = o.position + o.velocity * age;
                const double gap = trajectory::signedDistanceToBox(p, c, 0.5 * o.size + half);
                if (gap < params_.check.margin)
                    return true;
            }
        }
        return false;
    }

    std::vector<Vec3> PeopleTracker::blockedPoints(double t) const
    {
        std::vector<Vec3> out;
        const double horizon = params_.check.prediction.horizon;
        for (const DynamicObstacle &o : people_)
            for (double tau = 0.0; tau <= horizon + 1e-9; tau += params_.blockedStep)
                out.push_back(o.predict(std::max(t, o.stamp) + tau));
        return out;
    }

    bool PeopleTracker::isOnPerson(const Vec3 &p, double t) const
    {
        for (const DynamicObstacle &o : people_)
        {
            const Vec3 c = o.predict(t);
            if (trajectory::signedDistanceToBox(p, c, 0.5 * o.size) <= params_.mapMaskMargin)
                return true;
        }
        return false;
    }
}  // namespace hire::exploration
