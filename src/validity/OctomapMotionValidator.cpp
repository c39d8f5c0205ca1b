#include "hire/validity/OctomapMotionValidator.h"

#include <ompl/base/SpaceInformation.h>
#include <cmath>

#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::validity
{
    using spaces::PositionYawStateSpace;

    OctomapMotionValidator::OctomapMotionValidator(
        const ompl::base::SpaceInformationPtr &si,
        std::shared_ptr<const OctomapValidityChecker> checker)
        : ompl::base::MotionValidator(si), checker_(std::move(checker))
    {
        if (!checker_)
            throw InvalidInput("OctomapMotionValidator needs a validity checker");
    }

    bool OctomapMotionValidator::checkMotion(const ompl::base::State *s1,
                                             const ompl::base::State *s2) const
    {
        if (!checker_->isValid(s2))
        {
            ++invalid_;
            return false;
        }
        const Vec3 a = PositionYawStateSpace::position(s1);
        const Vec3 b = PositionYawStateSpace::position(s2);
        const bool ok = !checker_->excludes(a, b) &&
                        checker_->map().isSegmentFree(a, b, checker_->checkedHalfExtents(),
                                                      checker_->unknownPolicy());
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool OctomapMotionValidator::checkMotion(
        const ompl::base::State *s1, const ompl::base::State *s2,
        std::pair<ompl::base::State *, double> &lastValid) const
    {
        // Walk the segment at the map resolution; the last valid state is the last free step.
        const Vec3 a = PositionYawStateSpace::position(s1);
        const Vec3 b = PositionYawStateSpace::position(s2);
        const double step = checker_->map().resolution();
        const int n = std::max(1, int(std::ceil((b - a).norm() / step)));
        ompl::base::State *probe = si_->allocState();
        double lastT = 0.0;
        bool ok = true;
        for (int i = 1; i <= n; ++i)
        {
            const double t = double(i) / n;
            si_->getStateSpace()->interpolate(s1, s2, t, probe);
            if (!checker_->isValid(probe))
            {
                ok = false;
                break;
            }
            lastT = t;
        }
        if (!ok)
        {
            if (lastValid.first != nullptr)
                si_->getStateSpace()->interpolate(s1, s2, lastT, lastValid.first);
            lastValid.second = lastT;
        }
        si_->freeState(probe);
        ok ? ++valid_ : ++invalid_;
        return ok;
    }
}  // namespace hire::validity
