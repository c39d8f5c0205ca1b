#ifndef HIRE_CORE_REFERENCE_STATE_H
#define HIRE_CORE_REFERENCE_STATE_H

#include "hire/core/Types.h"

namespace hire
{
    /// One sample of a time-parameterised flight reference: what the exploration layer hands to a
    /// flight controller (or the simulator's UAV model). It lives in the bottom layer so that the
    /// exploration loop and the simulator share it without depending on each other.
    struct ReferenceState
    {
        double time{0.0};
        Vec3 position{Vec3::Zero()};
        Vec3 velocity{Vec3::Zero()};
        Vec3 acceleration{Vec3::Zero()};
        double yaw{0.0};
        double yawRate{0.0};
    };
}  // namespace hire

#endif
