#include "hire/trajectory/YawPlanner.h"

#include <algorithm>
#include <cmath>

#include "hire/core/Types.h"

namespace hire::trajectory
{
    void YawParams::validate() const
    {
        requireInRange(maxYawRate, 1e-9, 10.0, "YawParams::maxYawRate");
    }

    double wrapAngle(double a)
    {
        const double w = std::fmod(a + kPi, 2.0 * kPi);
        return (w < 0.0 ? w + 2.0 * kPi : w) - kPi;
    }

    YawPlanner::YawPlanner(double startYaw) : startYaw_(startYaw)
    {
        if (!std::isfinite(startYaw))
            throw InvalidInput("YawPlanner start yaw must be finite");
    }

    YawPlanner::YawPlanner(double startYaw, const std::vector<double> &targetTimes,
                           const std::vector<double> &targetYaws, const YawParams &params)
        : YawPlanner(startYaw)
    {
        params.validate();
        if (targetTimes.size() != targetYaws.size())
            throw InvalidInput("YawPlanner: " + std::to_string(targetTimes.size()) +
                               " target times for " + std::to_string(targetYaws.size()) + " yaws");
        for (std::size_t k = 0; k < targetTimes.size(); ++k)
        {
            if (!std::isfinite(targetTimes[k]) || !std::isfinite(targetYaws[k]))
                throw InvalidInput("YawPlanner: target " + std::to_string(k) + " is not finite");
            if (targetTimes[k] < 0.0 || (k > 0 && targetTimes[k] < targetTimes[k - 1]))
                throw InvalidInput("YawPlanner: target times must be >= 0 and non-decreasing");
        }
        double yaw = startYaw, prevEnd = 0.0;
        for (std::size_t k = 0; k < targetTimes.size(); ++k)
        {
            const double delta = wrapAngle(targetYaws[k] - yaw);  // shortest direction
            const double dur = std::abs(delta) / params.maxYawRate;
            if (dur > 0.0)
            {
                const double start = std::max(prevEnd, targetTimes[k] - dur);
                turns_.push_back({start, start + dur, yaw,
                                  delta > 0.0 ? params.maxYawRate : -params.maxYawRate});
                prevEnd = start + dur;
            }
            yaw += delta;
        }
        duration_ = std::max(prevEnd, targetTimes.empty() ? 0.0 : targetTimes.back());
    }

    YawPlanner YawPlanner::following(double startYaw, double dt, const std::vector<double> &desired,
                                     double finalYaw, const YawParams &params)
    {
        params.validate();
        if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(finalYaw))
            throw InvalidInput("YawPlanner::following: dt must be > 0 and the final yaw finite");
        YawPlanner out(startYaw);
        const double step = params.maxYawRate * dt;
        double yaw = startYaw;
        auto turn = [&](double start, double delta, double duration)
        {
            if (delta == 0.0)
                return;
            out.turns_.push_back({start, start + duration, yaw, delta / duration});
            yaw += delta;
        };
        for (std::size_t k = 0; k < desired.size(); ++k)
        {
            if (!std::isfinite(desired[k]))
                throw InvalidInput("YawPlanner::following: desired yaw " + std::to_string(k) +
                                   " is not finite");
            turn(k * dt, std::clamp(wrapAngle(desired[k] - yaw), -step, step), dt);
        }
        const double end = desired.size() * dt;
        const double last = wrapAngle(finalYaw - yaw);
        turn(end, last, std::abs(last) / params.maxYawRate);
        out.duration_ = out.turns_.empty() ? end : std::max(end, out.turns_.back().end);
        return out;
    }

    double YawPlanner::yaw(double t) const
    {
        if (std::isnan(t))
            throw InvalidInput("YawPlanner: time is NaN");
        const auto it = std::upper_bound(turns_.begin(), turns_.end(), t,
                                         [](double x, const Turn &tr) { return x < tr.start; });
        if (it == turns_.begin())
            return startYaw_;
        const Turn &tr = *(it - 1);
        return tr.fromYaw + tr.rate * (std::min(t, tr.end) - tr.start);
    }

    double YawPlanner::yawRate(double t) const
    {
        if (std::isnan(t))
            throw InvalidInput("YawPlanner: time is NaN");
        const auto it = std::upper_bound(turns_.begin(), turns_.end(), t,
                                         [](double x, const Turn &tr) { return x < tr.start; });
        if (it == turns_.begin())
            return 0.0;
        const Turn &tr = *(it - 1);
        return t < tr.end ? tr.rate : 0.0;
    }

    double YawPlanner::finalYaw() const
    {
        if (turns_.empty())
            return startYaw_;
        const Turn &tr = turns_.back();
        return tr.fromYaw + tr.rate * (tr.end - tr.start);
    }
}  // namespace hire::trajectory
