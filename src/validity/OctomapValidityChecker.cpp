#include "hire/validity/OctomapValidityChecker.h"

#include <ompl/base/SpaceInformation.h>
#include <algorithm>

#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::validity
{
    namespace
    {
        constexpr double kMaxBoxEdge = 10.0;        ///< largest accepted collision box edge (m)
        constexpr double kMaxPlanningMargin = 0.5;  ///< largest accepted planning margin (m)
    }                                               // namespace

    const ParamTable<CollisionBox> &CollisionBox::table()
    {
        static const ParamTable<CollisionBox> t =
            ParamTable<CollisionBox>()
                .vec3("size", &CollisionBox::size, ParamRange::openClosed(0.0, kMaxBoxEdge),
                      "CollisionBox::size", "collision box edges x, y, z (m), axis-aligned")
                .real("planning_margin", &CollisionBox::planningMargin,
                      ParamRange::closed(0.0, kMaxPlanningMargin), "CollisionBox::planningMargin",
                      "the planner's state and motion checks grow the box by this on every side "
                      "(m; a voxel a wall reaches partly into may be mapped free)");
        return t;
    }

    void CollisionBox::validate() const
    {
        table().check(*this);
    }

    OctomapValidityChecker::OctomapValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                   std::shared_ptr<const OccupancyMap> map,
                                                   CollisionBox box, UnknownPolicy unknown)
        : ompl::base::StateValidityChecker(si), map_(std::move(map)), box_(box), unknown_(unknown)
    {
        if (!map_)
            throw InvalidInput("OctomapValidityChecker needs a map");
        box_.validate();
        half_ = box_.checkedHalfExtents();
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
    }

    bool OctomapValidityChecker::isValid(const ompl::base::State *state) const
    {
        const Vec3 p = spaces::PositionYawStateSpace::position(state);
        if (!p.allFinite() || !si_->satisfiesBounds(state) ||
            (exclusion_ && exclusion_->contains(p)))
            return false;
        return map_->isBoxFree(p, half_, unknown_);
    }

    double OctomapValidityChecker::clearance(const ompl::base::State *state) const
    {
        const Vec3 p = spaces::PositionYawStateSpace::position(state);
        if (!p.allFinite())
            return 0.0;
        return std::max(0.0, map_->distance(p) - half_.norm());
    }
}  // namespace hire::validity
