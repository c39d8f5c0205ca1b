#ifndef HIRE_VALIDITY_OCTOMAP_VALIDITY_H
#define HIRE_VALIDITY_OCTOMAP_VALIDITY_H

// What an OMPL program calls to check states and motions against an OccupancyMap.

#include <ompl/base/SpaceInformation.h>
#include <memory>

#include "hire/validity/OctomapMotionValidator.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::validity
{
    /// Installs an OctomapValidityChecker (the robot box against the map, unknown space as
    /// unknown says) and an OctomapMotionValidator (that box swept along each motion) on si, and
    /// returns the checker. Call before si->setup().
    std::shared_ptr<OctomapValidityChecker> installOctomapValidity(
        const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const OccupancyMap> map,
        CollisionBox box = CollisionBox(), UnknownPolicy unknown = UnknownPolicy::Occupied);
}  // namespace hire::validity

#endif
