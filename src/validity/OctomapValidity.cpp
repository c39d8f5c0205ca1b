#include "hire/validity/OctomapValidity.h"

namespace hire::validity
{
    std::shared_ptr<OctomapValidityChecker> installOctomapValidity(
        const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const OccupancyMap> map,
        CollisionBox box, UnknownPolicy unknown)
    {
        auto checker = std::make_shared<OctomapValidityChecker>(si, std::move(map), box, unknown);
        si->setStateValidityChecker(checker);
        si->setMotionValidator(std::make_shared<OctomapMotionValidator>(si, checker));
        return checker;
    }
}  // namespace hire::validity
