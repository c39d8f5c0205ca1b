#include "hire/planners/HeightBand.h"

#include <algorithm>

#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::planners
{
    std::pair<double, double> heightBand(const Box3 &mapBounds,
                                         const ompl::base::SpaceInformation &si,
                                         double heightMargin)
    {
        const Box3 state = si.getStateSpace()->as<spaces::PositionYawStateSpace>()->bounds();
        const double lo = std::max(mapBounds.min().z() + heightMargin, state.min().z());
        const double hi = std::min(mapBounds.max().z() - heightMargin, state.max().z());
        if (lo <= hi)
            return {lo, hi};
        return {state.min().z(), state.max().z()};
    }
}  // namespace hire::planners
