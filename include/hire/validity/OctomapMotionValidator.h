#ifndef HIRE_VALIDITY_OCTOMAP_MOTION_VALIDATOR_H
#define HIRE_VALIDITY_OCTOMAP_MOTION_VALIDATOR_H

#include <ompl/base/MotionValidator.h>

#include "hire/validity/OctomapValidityChecker.h"

namespace hire::validity
{
    /**
     * "Edge is free" (paper IV-B, collision-free connection): the collision box swept along the
     * straight segment between two states overlaps no blocking voxel. Unlike OMPL's
     * DiscreteMotionValidator, which checks states at a fraction of the space extent, this checks
     * the swept box at steps no longer than the map resolution, so no voxel is skipped.
     */
    class OctomapMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /// Uses the map, box and unknown policy of the given validity checker.
        OctomapMotionValidator(const ompl::base::SpaceInformationPtr &si,
                               std::shared_ptr<const OctomapValidityChecker> checker);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        std::shared_ptr<const OctomapValidityChecker> checker_;
    };
}  // namespace hire::validity

#endif
