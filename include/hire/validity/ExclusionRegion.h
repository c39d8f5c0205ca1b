#ifndef HIRE_VALIDITY_EXCLUSION_REGION_H
#define HIRE_VALIDITY_EXCLUSION_REGION_H

#include "hire/core/Types.h"

namespace hire::validity
{
    /**
     * Space the planners must not plan in although the map holds it free (e.g. where people walk,
     * below their heads): OctomapValidityChecker refuses a state whose position it contains, and
     * OctomapMotionValidator a straight move it crosses.
     *
     * Its owner changes it only between planner calls; the checks only read it (const, and
     * thread-safe as OMPL requires as long as the owner does not write during a solve).
     */
    class ExclusionRegion
    {
    public:
        virtual ~ExclusionRegion() = default;
        /// True when p lies in the region.
        virtual bool contains(const Vec3 &p) const = 0;
        /// True when some point of the segment from a to b lies in the region.
        virtual bool crosses(const Vec3 &a, const Vec3 &b) const = 0;
    };
}  // namespace hire::validity

#endif
