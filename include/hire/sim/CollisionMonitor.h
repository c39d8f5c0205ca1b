#ifndef HIRE_SIM_COLLISION_MONITOR_H
#define HIRE_SIM_COLLISION_MONITOR_H

#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    /// Tunables of the collision accounting.
    struct CollisionMonitorParams
    {
        /// Static clearance is computed exactly up to this distance (m), range (0, 100]; farther
        /// geometry counts as "clear" (+infinity). Well above the authors' 0.5 m thresholds.
        double staticClearanceHorizon{5.0};

        /// Throws InvalidInput naming the first field out of range.
        void validate() const;
        static const ParamTable<CollisionMonitorParams> &table();  ///< keys, ranges and meanings
    };

    /// One collision event: the step at which the robot box started to overlap something.
    struct CollisionEvent
    {
        enum class Kind
        {
            Static,  ///< static geometry (world primitives, floor, octree)
            Dynamic  ///< a person
        };
        double time{0.0};  ///< simulated time of the first overlapping check (s)
        Kind kind{Kind::Static};
        Vec3 position{Vec3::Zero()};  ///< robot box centre at that check
        Vec3 velocity{Vec3::Zero()};  ///< robot velocity at that check (as passed to check())
    };

    /**
     * Safety accounting of an episode (summary.json keys collisions_static,
     * collisions_dynamic, min_clearance_dynamic_m): called once per simulation step with the
     * robot's axis-aligned collision box (paper Table I: 0.5 x 0.5 x 0.3 m). A collision EVENT
     * is a transition from not colliding to colliding, counted separately for static geometry
     * and for people (exact box-box overlap of interiors). Clearances are exact distances
     * between the robot box and the nearest person box / static solid (0 while colliding),
     * +infinity until something is seen (no people, nothing within the static horizon).
     */
    class CollisionMonitor
    {
    public:
        /// Throws InvalidInput for out-of-range parameters.
        explicit CollisionMonitor(const CollisionMonitorParams &params = CollisionMonitorParams());

        /// Accounts for the robot box at time t (velocity only annotates the events). Throws
        /// InvalidInput for non-finite input or negative half extents (nothing changes then).
        void check(const World &world, double t, const Vec3 &position, const Vec3 &robotHalfExtents,
                   const Vec3 &velocity = Vec3::Zero());

        int staticCollisions() const { return count(CollisionEvent::Kind::Static); }
        int dynamicCollisions() const { return count(CollisionEvent::Kind::Dynamic); }
        /// Every event so far in time order; a step that starts both kinds records both.
        const std::vector<CollisionEvent> &events() const { return events_; }
        double minClearanceStatic() const { return minStatic_; }
        double minClearanceDynamic() const { return minDynamic_; }
        /// Clearances at the last check.
        double clearanceStatic() const { return lastStatic_; }
        double clearanceDynamic() const { return lastDynamic_; }
        /// The robot box overlapped static geometry / a person / either at the last check.
        bool inStaticCollision() const { return inStatic_; }
        bool inDynamicCollision() const { return inDynamic_; }
        bool inCollision() const { return inStatic_ || inDynamic_; }
        /// Number of checks so far.
        long checks() const { return checks_; }

        /// Back to the initial state (no collisions, infinite clearances).
        void reset();

    private:
        CollisionMonitorParams params_;
        double minStatic_{kInfinity};
        double minDynamic_{kInfinity};
        double lastStatic_{kInfinity};
        double lastDynamic_{kInfinity};
        bool inStatic_{false};
        bool inDynamic_{false};
        long checks_{0};
        std::vector<CollisionEvent> events_;  ///< the counters are counts of these by kind
        int count(CollisionEvent::Kind kind) const;
    };
}  // namespace hire::sim

#endif
