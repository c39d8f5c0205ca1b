#include "hire/spaces/PositionChecker.h"

#include <utility>

#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::spaces
{
    PositionChecker::PositionChecker(ompl::base::SpaceInformationPtr si)
        : si_(std::move(si)), from_(si_->allocState()), to_(si_->allocState())
    {
    }

    PositionChecker::~PositionChecker()
    {
        si_->freeState(from_);
        si_->freeState(to_);
    }

    bool PositionChecker::isValid(const Vec3 &p)
    {
        PositionYawStateSpace::set(from_, p, 0.0);
        return si_->isValid(from_);
    }

    bool PositionChecker::checkMotion(const Vec3 &a, const Vec3 &b)
    {
        PositionYawStateSpace::set(from_, a, 0.0);
        PositionYawStateSpace::set(to_, b, 0.0);
        return si_->checkMotion(from_, to_);
    }
}  // namespace hire::spaces
