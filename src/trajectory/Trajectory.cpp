#include "hire/trajectory/Trajectory.h"

#include <algorithm>
#include <cmath>

namespace hire::trajectory
{
    namespace
    {
        void requireFiniteTime(double t, const char *what)
        {
            if (!std::isfinite(t))
                throw InvalidInput(std::string("Trajectory: ") + what + " must be finite");
        }

        void requireLeadIn(double leadIn)
        {
            requireFiniteTime(leadIn, "lead-in");
            if (leadIn < 0.0)
                throw InvalidInput("Trajectory: lead-in must be >= 0");
        }

        std::vector<double> shifted(std::vector<double> times, double by)
        {
            for (double &t : times)
                t += by;
            return times;
        }
    }  // namespace

    Trajectory::Trajectory(UniformBSpline spline, YawPlanner yaw, double startTime, double leadIn)
        : yaw_(std::move(yaw)), startTime_(startTime), leadIn_(leadIn)
    {
        requireFiniteTime(startTime, "start time");
        requireLeadIn(leadIn);
        if (spline.empty())
            throw InvalidInput("Trajectory: empty spline");
        spline_ = std::move(spline);
    }

    Trajectory::Trajectory(TrapezoidPath path, YawPlanner yaw, double startTime, double leadIn)
        : path_(std::move(path)), yaw_(std::move(yaw)), startTime_(startTime), leadIn_(leadIn)
    {
        requireFiniteTime(startTime, "start time");
        requireLeadIn(leadIn);
    }

    Trajectory Trajectory::fromSpline(const UniformBSpline &spline,
                                      const std::vector<double> &waypointTimes,
                                      const std::vector<double> &yaws, double startYaw,
                                      double startTime, const YawParams &yawParams, double leadIn)
    {
        requireLeadIn(leadIn);
        return Trajectory(spline,
                          YawPlanner(startYaw, shifted(waypointTimes, leadIn), yaws, yawParams),
                          startTime, leadIn);
    }

    Trajectory Trajectory::fromWaypoints(const std::vector<Vec3> &positions,
                                         const std::vector<double> &yaws, double startYaw,
                                         double startTime, const TrapezoidParams &params,
                                         const YawParams &yawParams, double leadIn,
                                         double startSpeed)
    {
        requireLeadIn(leadIn);
        if (leadIn > 0.0 && startSpeed > 0.0)
            throw InvalidInput("Trajectory::fromWaypoints: a lead-in starts at rest, not at " +
                               std::to_string(startSpeed) + " m/s");
        if (positions.size() != yaws.size())
            throw InvalidInput("Trajectory::fromWaypoints: " + std::to_string(yaws.size()) +
                               " yaws for " + std::to_string(positions.size()) + " positions");
        TrapezoidPath path(positions, params, startSpeed);
        YawPlanner yaw(startYaw, shifted(path.waypointTimes(), leadIn), yaws, yawParams);
        return Trajectory(std::move(path), std::move(yaw), startTime, leadIn);
    }

    void Trajectory::keepMotionInView(double maxOffset, double minSpeed, double dt,
                                      const YawParams &params)
    {
        if (empty())
            throw InvalidInput("Trajectory::keepMotionInView: empty trajectory");
        if (!(maxOffset >= 0.0) || !(minSpeed >= 0.0) || !(dt > 0.0) || !std::isfinite(dt) ||
            !std::isfinite(minSpeed))
            throw InvalidInput(
                "Trajectory::keepMotionInView: offset and speed must be >= 0, dt > 0");
        if (maxOffset >= M_PI)
            return;  // the cone holds every direction: the planned yaw stays
        const double moving = leadIn_ + curveDuration();
        std::vector<double> desired;
        for (double t = 0.0; t < moving; t += dt)
        {
            const ReferenceState s = sample(t);
            const double planned = s.yaw;
            const Vec3 &v = s.velocity;
            if (v.head<2>().norm() <= minSpeed)
                desired.push_back(planned);
            else
            {
                const double heading = std::atan2(v.y(), v.x());
                desired.push_back(heading +
                                  std::clamp(wrapAngle(planned - heading), -maxOffset, maxOffset));
            }
        }
        yaw_ = YawPlanner::following(yaw_.yaw(0.0), dt, desired, yaw_.finalYaw(), params);
    }

    const UniformBSpline &Trajectory::spline() const
    {
        if (!spline_)
            throw InvalidInput("Trajectory: not a B-spline trajectory");
        return *spline_;
    }

    double Trajectory::curveDuration() const
    {
        return spline_ ? spline_->duration() : (path_ ? path_->duration() : 0.0);
    }

    double Trajectory::duration() const
    {
        return std::max(leadIn_ + curveDuration(), yaw_.duration());
    }

    ReferenceState Trajectory::sample(double t) const
    {
        if (empty())
            throw InvalidInput("Trajectory: sampling an empty trajectory");
        if (std::isnan(t))
            throw InvalidInput("Trajectory: sample time is NaN");
        t = std::clamp(t, 0.0, duration());
        ReferenceState s;
        s.time = startTime_ + t;
        const double T = curveDuration();
        const double tc = std::clamp(t - leadIn_, 0.0, T);
        const bool moving = t >= leadIn_ && t - leadIn_ <= T;  // lead-in or past the end: hold
        if (spline_)
        {
            s.position = spline_->position(tc);
            s.velocity = moving ? spline_->velocity(tc) : Vec3::Zero();
            s.acceleration = moving ? spline_->acceleration(tc) : Vec3::Zero();
        }
        else
        {
            s.position = path_->position(tc);
            s.velocity = moving ? path_->velocity(tc) : Vec3::Zero();
            s.acceleration = moving ? path_->acceleration(tc) : Vec3::Zero();
        }
        s.yaw = yaw_.yaw(t);
        s.yawRate = yaw_.yawRate(t);
        return s;
    }
}  // namespace hire::trajectory
