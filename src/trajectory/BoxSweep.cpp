#include "hire/trajectory/BoxSweep.h"

#include <algorithm>
#include <cmath>

namespace hire::trajectory
{
    std::optional<double> firstBoxContact(const Trajectory &trajectory, const OccupancyMap &map,
                                          const Vec3 &half, double from, double step,
                                          double startExempt)
    {
        if (trajectory.empty())
            throw InvalidInput("firstBoxContact: empty trajectory");
        if (!(std::isfinite(from) && from >= 0.0))
            throw InvalidInput("firstBoxContact: start time must be finite and >= 0");
        if (!(std::isfinite(step) && step > 0.0))
            throw InvalidInput("firstBoxContact: step must be positive and finite");
        if (!(half.allFinite() && half.minCoeff() >= 0.0))
            throw InvalidInput("firstBoxContact: box half extents must be finite and >= 0");
        if (!(std::isfinite(startExempt) && startExempt >= 0.0))
            throw InvalidInput("firstBoxContact: start exemption must be finite and >= 0");
        const Vec3 start = trajectory.sample(0.0).position;
        const double end = trajectory.duration();
        if (from > end)
            return std::nullopt;
        for (double tau = from;; tau = std::min(end, tau + step))
        {
            const Vec3 p = trajectory.sample(tau).position;
            if ((p - start).norm() > startExempt && !map.isBoxFree(p, half, UnknownPolicy::Free))
                return tau;
            if (tau >= end)
                return std::nullopt;
        }
    }
}  // namespace hire::trajectory
