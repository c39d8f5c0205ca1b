#include "hire/spaces/PositionYawStateSpace.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <cmath>

namespace hire::spaces
{
    PositionYawStateSpace::PositionYawStateSpace(const Box3 &bounds, double yawWeight)
    {
        requireInRange(yawWeight, 0.0, 10.0, "yaw weight");
        setName("PositionYaw" + getName());
        addSubspace(std::make_shared<ompl::base::RealVectorStateSpace>(3), 1.0);
        addSubspace(std::make_shared<ompl::base::SO2StateSpace>(), yawWeight);
        lock();
        setBounds(bounds);
    }

    void PositionYawStateSpace::setBounds(const Box3 &bounds)
    {
        requireFinite(bounds.min(), "state space bounds (min)");
        requireFinite(bounds.max(), "state space bounds (max)");
        if (bounds.isEmpty() || (bounds.sizes().array() <= 0.0).any())
            throw InvalidInput("state space bounds must be a non-empty box");
        ompl::base::RealVectorBounds b(3);
        for (int i = 0; i < 3; ++i)
        {
            b.setLow(i, bounds.min()[i]);
            b.setHigh(i, bounds.max()[i]);
        }
        as<ompl::base::RealVectorStateSpace>(0)->setBounds(b);
    }

    Box3 PositionYawStateSpace::bounds() const
    {
        const auto &b = as<ompl::base::RealVectorStateSpace>(0)->getBounds();
        return Box3(Vec3(b.low[0], b.low[1], b.low[2]), Vec3(b.high[0], b.high[1], b.high[2]));
    }

    void PositionYawStateSpace::set(ompl::base::State *s, const Vec3 &p, double yaw)
    {
        auto *st = s->as<StateType>();
        st->setPosition(p);
        // SO(2) bounds are [-pi, pi): remainder() can return +pi.
        double y = std::remainder(yaw, 2.0 * M_PI);
        if (y >= M_PI)
            y -= 2.0 * M_PI;
        st->setYaw(y);
    }

    ompl::base::State *PositionYawStateSpace::allocState() const
    {
        auto *state = new StateType();
        allocStateComponents(state);
        return state;
    }

    void PositionYawStateSpace::freeState(ompl::base::State *state) const
    {
        CompoundStateSpace::freeState(state);
    }

    void PositionYawStateSpace::registerProjections()
    {
        // Default projection: the (x, y) position; cells split each bounded side into
        // kProjectionCellsPerSide, as OMPL's own defaultCellSizes() does for real vector spaces.
        static constexpr double kProjectionCellsPerSide = 20.0;
        class XYProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            explicit XYProjection(const ompl::base::StateSpace *space) : ProjectionEvaluator(space)
            {
            }
            unsigned int getDimension() const override { return 2; }
            void defaultCellSizes() override
            {
                const auto *s = space_->as<PositionYawStateSpace>();
                const Box3 b = s->bounds();
                cellSizes_ = {b.sizes().x() / kProjectionCellsPerSide,
                              b.sizes().y() / kProjectionCellsPerSide};
            }
            void project(const ompl::base::State *state,
                         Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const Vec3 p = PositionYawStateSpace::position(state);
                projection[0] = p.x();
                projection[1] = p.y();
            }
        };
        registerDefaultProjection(std::make_shared<XYProjection>(this));
    }
}  // namespace hire::spaces
