#ifndef HIRE_SPACES_POSITION_YAW_STATE_SPACE_H
#define HIRE_SPACES_POSITION_YAW_STATE_SPACE_H

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "hire/core/Types.h"

namespace hire::spaces
{
    /**
     * The UAV's configuration space R^3 x SO(2): position (x, y, z) and yaw (docs/design.md). A
     * compound space so OMPL's planners, samplers and interpolation work unchanged; the state type
     * carries accessors so no caller indexes components by hand.
     */
    class PositionYawStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        class StateType : public ompl::base::CompoundStateSpace::StateType
        {
        public:
            Vec3 position() const
            {
                const double *v = as<ompl::base::RealVectorStateSpace::StateType>(0)->values;
                return Vec3(v[0], v[1], v[2]);
            }
            double yaw() const { return as<ompl::base::SO2StateSpace::StateType>(1)->value; }
            void setPosition(const Vec3 &p)
            {
                double *v = as<ompl::base::RealVectorStateSpace::StateType>(0)->values;
                v[0] = p.x();
                v[1] = p.y();
                v[2] = p.z();
            }
            void setYaw(double yaw) { as<ompl::base::SO2StateSpace::StateType>(1)->value = yaw; }
        };

        /// Default weight of the yaw component in distance(), as OMPL's SE2StateSpace uses; range
        /// [0, 10]. Position is weighted 1.
        static constexpr double kDefaultYawWeight = 0.5;

        explicit PositionYawStateSpace(const Box3 &bounds, double yawWeight = kDefaultYawWeight);

        /// Sets the position bounds from a finite, non-empty box (throws InvalidInput otherwise).
        void setBounds(const Box3 &bounds);
        Box3 bounds() const;

        static Vec3 position(const ompl::base::State *s) { return s->as<StateType>()->position(); }
        static double yaw(const ompl::base::State *s) { return s->as<StateType>()->yaw(); }
        /// Writes position and yaw (wrapped to [-pi, pi)) into s.
        static void set(ompl::base::State *s, const Vec3 &p, double yaw);

        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;
        void registerProjections() override;
    };

    using PositionYawStateSpacePtr = std::shared_ptr<PositionYawStateSpace>;
}  // namespace hire::spaces

#endif
