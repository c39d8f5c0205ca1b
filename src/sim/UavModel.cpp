#include "hire/sim/UavModel.h"

#include <algorithm>
#include <cmath>

#include "hire/map/DepthImage.h"

namespace hire::sim
{
    namespace
    {
        /// Closest point to x in {|v'| <= vmax} intersected with {|v' - v| <= r}, for |v| <= vmax.
        Vec3 projectVelocity(const Vec3 &x, const Vec3 &v, double vmax, double r)
        {
            const double nx = x.norm();
            if (nx <= vmax)
                return x;                    // x = v + a dt with |a dt| <= r already
            const Vec3 p = x * (vmax / nx);  // projection onto the speed ball
            if ((p - v).norm() <= r)
                return p;  // it lies in the other ball too, so it is the projection
            // Otherwise the projection lies on the circle where both spheres meet: in the plane
            // normal to v at distance s from the origin, radius rho.
            const double nv = v.norm();
            const Vec3 e = v / nv;  // nv > 0 here: with v = 0 the speed-ball projection is feasible
            const double s = std::clamp((vmax * vmax - r * r + nv * nv) / (2.0 * nv), -vmax, vmax);
            const double rho = std::sqrt(std::max(0.0, vmax * vmax - s * s));
            Vec3 w = x - x.dot(e) * e;
            const double nw = w.norm();
            w = nw > 0.0 ? Vec3(w / nw) : Vec3(e.unitOrthogonal());
            return s * e + rho * w;
        }
    }  // namespace

    double wrapAngle(double a)
    {
        a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
        return a <= -M_PI ? a + 2.0 * M_PI : a;
    }

    const ParamTable<UavParams> &UavParams::table()
    {
        using P = UavParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("max_velocity", &P::maxVelocity, R::openClosed(0, 20), "UAV maxVelocity",
                      "speed limit of the simulated UAV (m/s)")
                .real("max_acceleration", &P::maxAcceleration, R::openClosed(0, 50),
                      "UAV maxAcceleration", "acceleration limit (m/s^2)")
                .real("max_yaw_rate", &P::maxYawRate, R::openClosed(0, 10), "UAV maxYawRate",
                      "yaw rate limit (rad/s)")
                .real("kp", &P::kp, R::closed(0, 400), "UAV position gain kp",
                      "position gain (1/s^2)")
                .real("kd", &P::kd, R::closed(0, 100), "UAV velocity gain kd",
                      "velocity gain (1/s)")
                .real("yaw_gain", &P::yawGain, R::closed(0, 100), "UAV yawGain",
                      "yaw error gain (1/s)");
        return t;
    }

    void UavParams::validate() const
    {
        table().check(*this);
    }

    UavModel::UavModel(const UavParams &params) : params_(params)
    {
        params_.validate();
    }

    Eigen::Isometry3d UavModel::pose() const
    {
        return bodyPose(state_.position, state_.yaw);
    }

    void UavModel::reset(const Vec3 &position, double yaw)
    {
        requireFinite(position, "UAV reset position");
        if (!std::isfinite(yaw))
            throw InvalidInput("UAV reset yaw must be finite");
        state_ = UavState();
        state_.position = position;
        state_.yaw = wrapAngle(yaw);
        flownLength_ = 0.0;
    }

    void UavModel::step(double dt, const ReferenceState &ref)
    {
        if (!(dt > 0.0 && dt <= 1.0))
            throw InvalidInput("UAV step dt must be in (0, 1] s, got " + std::to_string(dt));
        requireFinite(ref.position, "reference position");
        requireFinite(ref.velocity, "reference velocity");
        requireFinite(ref.acceleration, "reference acceleration");
        if (!std::isfinite(ref.yaw) || !std::isfinite(ref.yawRate))
            throw InvalidInput("reference yaw and yaw rate must be finite");

        const UavParams &k = params_;
        Vec3 a = ref.acceleration + k.kp * (ref.position - state_.position) +
                 k.kd * (ref.velocity - state_.velocity);
        const double na = a.norm();
        if (na > k.maxAcceleration)
            a *= k.maxAcceleration / na;
        const Vec3 v = projectVelocity(state_.velocity + a * dt, state_.velocity, k.maxVelocity,
                                       k.maxAcceleration * dt);
        const Vec3 dp = v * dt;

        const double rate = std::clamp(ref.yawRate + k.yawGain * wrapAngle(ref.yaw - state_.yaw),
                                       -k.maxYawRate, k.maxYawRate);
        state_.position += dp;
        state_.velocity = v;
        state_.yaw = wrapAngle(state_.yaw + rate * dt);
        state_.time += dt;
        flownLength_ += dp.norm();
    }
}  // namespace hire::sim
