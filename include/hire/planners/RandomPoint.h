#ifndef HIRE_PLANNERS_RANDOM_POINT_H
#define HIRE_PLANNERS_RANDOM_POINT_H

#include <ompl/util/RandomNumbers.h>

#include "hire/core/Types.h"

namespace hire::planners
{
    /// A point uniform in box. The coordinates are drawn z, then y, then x, in statements of
    /// their own: C++ leaves the order of a call's arguments unspecified (GCC evaluates them
    /// last to first, clang first to last), and a seed must give the same mission whichever
    /// compiler built the planner. z-y-x is the order GCC's builds always drew in.
    inline Vec3 uniformInBox(ompl::RNG &rng, const Box3 &box)
    {
        const double z = rng.uniformReal(box.min().z(), box.max().z());
        const double y = rng.uniformReal(box.min().y(), box.max().y());
        const double x = rng.uniformReal(box.min().x(), box.max().x());
        return Vec3(x, y, z);
    }
}  // namespace hire::planners

#endif
