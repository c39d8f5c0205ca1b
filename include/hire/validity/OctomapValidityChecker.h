#ifndef HIRE_VALIDITY_OCTOMAP_VALIDITY_CHECKER_H
#define HIRE_VALIDITY_OCTOMAP_VALIDITY_CHECKER_H

#include <ompl/base/StateValidityChecker.h>
#include <memory>

#include "hire/map/OccupancyMap.h"
#include "hire/validity/ExclusionRegion.h"

namespace hire::validity
{
    /// The robot's collision box (paper Table I: 0.5 x 0.5 x 0.3 m), axis-aligned in the world
    /// frame (the footprint is square, so yaw is ignored as in the authors' code).
    struct CollisionBox
    {
        Vec3 size{0.5, 0.5, 0.3};  ///< full edge lengths (m), each in (0, 10]
        /// The planner's checks (this checker and OctomapMotionValidator) grow the box by this
        /// on every side (m), [0, 0.5]; half a 0.1 m voxel by default. A voxel that a wall reaches
        /// only partly into can be mapped free by rays grazing the wall's face, and paths planned
        /// with the bare box grazed box corners by 2-20 mm there. The loop's own checks
        /// (side-steps, the trajectory's box check) keep the bare box.
        double planningMargin{0.05};
        Vec3 halfExtents() const { return 0.5 * size; }
        /// Half extents the planner's checks use: halfExtents() + planningMargin.
        Vec3 checkedHalfExtents() const { return halfExtents() + Vec3::Constant(planningMargin); }
        void validate() const;  ///< throws InvalidInput naming the bad edge
        static const ParamTable<CollisionBox> &table();  ///< keys, ranges and meanings
    };

    /**
     * "Node is free" (paper IV-B, Alg. 1 line 9) as an OMPL StateValidityChecker: a state of the
     * R^3 x SO(2) space is valid when it is inside the space bounds and the collision box centred
     * at its position overlaps only free voxels of the OctoMap (unknown voxels blocking by
     * default).
     *
     * Implementation choice, measured by bench_validity_checks (README, "Validity checks"): a
     * direct scan of the map's dense voxel mirror beats FCL's box-vs-fcl::OcTree query for this box
     * size, and FCL cannot express the unknown-space policy; the scan is used.
     *
     * The map is shared and read-only here; all methods are const and thread-safe as OMPL
     * requires. The owner mutates the map only between planner calls.
     */
    class OctomapValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        OctomapValidityChecker(const ompl::base::SpaceInformationPtr &si,
                               std::shared_ptr<const OccupancyMap> map,
                               CollisionBox box = CollisionBox(),
                               UnknownPolicy unknown = UnknownPolicy::Occupied);

        bool isValid(const ompl::base::State *state) const override;

        /// Conservative clearance: distance from the box centre to the nearest occupied voxel
        /// (map distance field) minus the box's half diagonal, at least 0.
        double clearance(const ompl::base::State *state) const override;

        const OccupancyMap &map() const { return *map_; }
        const CollisionBox &box() const { return box_; }
        /// The box the checks use (CollisionBox::checkedHalfExtents).
        const Vec3 &checkedHalfExtents() const { return half_; }
        UnknownPolicy unknownPolicy() const { return unknown_; }
        void setUnknownPolicy(UnknownPolicy p) { unknown_ = p; }
        /// A region states must also stay out of (nullptr: none, the default); the owner sets it
        /// between planner calls.
        void setExclusion(std::shared_ptr<const ExclusionRegion> region)
        {
            exclusion_ = std::move(region);
        }
        /// True when a region is set and the move from a to b crosses it.
        bool excludes(const Vec3 &a, const Vec3 &b) const
        {
            return exclusion_ && exclusion_->crosses(a, b);
        }

    private:
        std::shared_ptr<const OccupancyMap> map_;
        CollisionBox box_;
        Vec3 half_;
        UnknownPolicy unknown_;
        std::shared_ptr<const ExclusionRegion> exclusion_;
    };
}  // namespace hire::validity

#endif
