#ifndef HIRE_SIM_UAV_MODEL_H
#define HIRE_SIM_UAV_MODEL_H

#include "hire/core/ParamTable.h"
#include "hire/core/ReferenceState.h"
#include "hire/core/Types.h"

namespace hire::sim
{
    /// Limits and gains of the simulated UAV (paper Table I: 1.0 m/s linear, 0.8 rad/s angular).
    struct UavParams
    {
        double maxVelocity{1.0};      ///< speed limit (m/s), range (0, 20]
        double maxAcceleration{2.0};  ///< acceleration limit (m/s^2), range (0, 50]
        double maxYawRate{0.8};       ///< yaw rate limit (rad/s), range (0, 10]
        /// Position gain (1/s^2), range [0, 400]. With kd, critically damped at 2 rad/s.
        double kp{4.0};
        double kd{4.0};       ///< velocity gain (1/s), range [0, 100]
        double yawGain{2.0};  ///< yaw error gain (1/s), range [0, 100]

        /// Throws InvalidInput naming the first field out of range.
        void validate() const;
        static const ParamTable<UavParams> &table();  ///< keys, ranges and meanings
    };

    /// Kinematic state of the UAV on the simulated clock.
    struct UavState
    {
        Vec3 position{Vec3::Zero()};
        Vec3 velocity{Vec3::Zero()};
        double yaw{0.0};   ///< rad, in (-pi, pi]
        double time{0.0};  ///< simulated seconds since reset
    };

    /**
     * A point-mass multirotor with a yaw axis tracking a flight reference (hire::ReferenceState
     * from the exploration layer, paper IV-D's B-spline sampled in time):
     *   a = a_ref + kp (p_ref - p) + kd (v_ref - v),  |a| <= maxAcceleration,
     *   v' = v + a dt projected onto {|v'| <= maxVelocity, |v' - v| <= maxAcceleration dt},
     *   p' = p + v' dt  (semi-implicit Euler),
     *   yaw rate = yawRate_ref + yawGain * wrap(yaw_ref - yaw), |yaw rate| <= maxYawRate.
     * The projection keeps both limits exact even when the speed limit binds while turning.
     */
    class UavModel
    {
    public:
        /// Throws InvalidInput for out-of-range parameters.
        explicit UavModel(const UavParams &params = UavParams());

        const UavParams &params() const { return params_; }
        const UavState &state() const { return state_; }
        const Vec3 &position() const { return state_.position; }
        const Vec3 &velocity() const { return state_.velocity; }
        double yaw() const { return state_.yaw; }
        double time() const { return state_.time; }
        /// Length of the flown path since reset (sum of |dp| over steps, m).
        double flownLength() const { return flownLength_; }
        /// Body pose (position + yaw) as an isometry.
        Eigen::Isometry3d pose() const;

        /// At rest at the given pose, clock and flown length at 0. Throws InvalidInput when not
        /// finite (the model is unchanged then).
        void reset(const Vec3 &position, double yaw);

        /// Advances by dt seconds, range (0, 1], towards ref. Throws InvalidInput for a bad dt
        /// or a non-finite reference (the state is unchanged then).
        void step(double dt, const ReferenceState &ref);

    private:
        UavParams params_;
        UavState state_;
        double flownLength_{0.0};
    };

    /// Angle wrapped to (-pi, pi].
    double wrapAngle(double a);
}  // namespace hire::sim

#endif
