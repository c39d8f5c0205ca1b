#define BOOST_TEST_MODULE PositionYawStateSpace
#include <ompl/base/ScopedState.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>

#include "hire/spaces/PositionYawStateSpace.h"

using hire::Box3;
using hire::Vec3;
using hire::spaces::PositionYawStateSpace;

BOOST_AUTO_TEST_CASE(accessors_round_trip_and_wrap_yaw)
{
    auto space = std::make_shared<PositionYawStateSpace>(Box3(Vec3(-1, -2, 0), Vec3(3, 4, 2.5)));
    ompl::base::ScopedState<PositionYawStateSpace> s(space);
    PositionYawStateSpace::set(s.get(), Vec3(1.5, -1, 2), 3 * M_PI);
    BOOST_TEST((PositionYawStateSpace::position(s.get()) - Vec3(1.5, -1, 2)).norm() < 1e-12);
    BOOST_TEST(std::abs(std::abs(PositionYawStateSpace::yaw(s.get())) - M_PI) < 1e-9);
    BOOST_TEST(space->satisfiesBounds(s.get()));
    PositionYawStateSpace::set(s.get(), Vec3(1.5, -1, 2.6), 0);
    BOOST_TEST(!space->satisfiesBounds(s.get()));
    BOOST_TEST(space->getDimension() == 4u);
}

BOOST_AUTO_TEST_CASE(distance_weights_position_and_yaw)
{
    auto space =
        std::make_shared<PositionYawStateSpace>(Box3(Vec3(-5, -5, -5), Vec3(5, 5, 5)), 0.5);
    ompl::base::ScopedState<PositionYawStateSpace> a(space), b(space);
    PositionYawStateSpace::set(a.get(), Vec3(0, 0, 0), 0);
    PositionYawStateSpace::set(b.get(), Vec3(3, 4, 0), M_PI / 2);
    BOOST_TEST(std::abs(space->distance(a.get(), b.get()) - (5.0 + 0.5 * M_PI / 2)) < 1e-9);
}

BOOST_AUTO_TEST_CASE(bad_bounds_are_refused)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    BOOST_CHECK_THROW(PositionYawStateSpace(Box3(Vec3(0, 0, 0), Vec3(nan, 1, 1))),
                      hire::InvalidInput);
    BOOST_CHECK_THROW(PositionYawStateSpace(Box3(Vec3(0, 0, 0), Vec3(1, 1, 0))),
                      hire::InvalidInput);
    BOOST_CHECK_THROW(PositionYawStateSpace(Box3(Vec3(0, 0, 0), Vec3(1, 1, 1)), -1.0),
                      hire::InvalidInput);
    auto space = std::make_shared<PositionYawStateSpace>(Box3(Vec3(0, 0, 0), Vec3(1, 1, 1)));
    BOOST_CHECK_THROW(space->setBounds(Box3(Vec3(2, 0, 0), Vec3(1, 1, 1))), hire::InvalidInput);
    BOOST_TEST((space->bounds().max() - Vec3(1, 1, 1)).norm() < 1e-12);  // unchanged
}
