#define BOOST_TEST_MODULE SensorsUav
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "hire/sim/UavModel.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    constexpr double kDt = 0.01;

    /// Steps the model, asserting the limits at every step; returns the max position error.
    template <typename Ref>
    double fly(UavModel &uav, double duration, Ref &&reference)
    {
        const UavParams &k = uav.params();
        double worst = 0.0;
        const int steps = int(std::lround(duration / kDt));
        for (int i = 0; i < steps; ++i)
        {
            const ReferenceState ref = reference(uav.time());
            const Vec3 v0 = uav.velocity();
            const double yaw0 = uav.yaw();
            uav.step(kDt, ref);
            BOOST_TEST_REQUIRE(uav.velocity().norm() <= k.maxVelocity * (1 + 1e-12));
            BOOST_TEST_REQUIRE((uav.velocity() - v0).norm() <=
                               k.maxAcceleration * kDt * (1 + 1e-9));
            BOOST_TEST_REQUIRE(std::abs(wrapAngle(uav.yaw() - yaw0)) <=
                               k.maxYawRate * kDt * (1 + 1e-9));
            worst = std::max(worst, (uav.position() - reference(uav.time()).position).norm());
        }
        return worst;
    }

    ReferenceState straight(double t)
    {
        ReferenceState r;
        r.time = t;
        r.position = Vec3(0.5 * t, 0, 1);
        r.velocity = Vec3(0.5, 0, 0);
        return r;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(follows_a_straight_reference_at_half_a_metre_per_second)
{
    UavModel uav;
    uav.reset(Vec3(0, 0, 1), 0.0);
    const double worst = fly(uav, 3.0, straight);
    // From rest the velocity error decays as 0.5 t exp(-2 t) (critically damped, 2 rad/s).
    BOOST_TEST(worst < 0.1);
    BOOST_TEST((uav.position() - straight(uav.time()).position).norm() < 0.01);
    const double settled = fly(uav, 5.0, straight);
    BOOST_TEST(settled < 0.01);
    BOOST_TEST(uav.velocity().isApprox(Vec3(0.5, 0, 0), 1e-3));
    BOOST_TEST(uav.time() == 8.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(never_exceeds_the_limits)
{
    UavModel uav;
    uav.reset(Vec3::Zero(), 0.0);
    // A far target: saturates acceleration, then speed.
    fly(uav, 4.0,
        [](double t)
        {
            ReferenceState r;
            r.time = t;
            r.position = Vec3(100, 50, 0);
            r.yaw = 3.0;
            return r;
        });
    BOOST_TEST(uav.velocity().norm() == 1.0, boost::test_tools::tolerance(1e-9));
    // A circle at 3 m/s: the speed limit binds while turning; both limits still hold exactly.
    fly(uav, 10.0,
        [](double t)
        {
            ReferenceState r;
            r.time = t;
            r.position = Vec3(3 * std::cos(t), 3 * std::sin(t), 0);
            r.velocity = Vec3(-3 * std::sin(t), 3 * std::cos(t), 0);
            r.acceleration = -r.position;
            r.yawRate = 5.0;
            return r;
        });
}

BOOST_AUTO_TEST_CASE(yaw_rate_is_clamped_and_takes_the_short_way)
{
    UavModel uav;
    uav.reset(Vec3::Zero(), 0.0);
    ReferenceState r;
    r.yaw = M_PI / 2;
    for (int i = 0; i < 50; ++i)
        uav.step(kDt, r);
    BOOST_TEST(uav.yaw() == 0.4, boost::test_tools::tolerance(1e-9));  // 0.8 rad/s for 0.5 s
    for (int i = 0; i < 1500; ++i)
        uav.step(kDt, r);
    BOOST_TEST(uav.yaw() == M_PI / 2, boost::test_tools::tolerance(1e-6));

    // From -3.0 to 3.0 rad the short way is through +-pi (0.28 rad, unclamped), not 6 rad back.
    uav.reset(Vec3::Zero(), -3.0);
    r.yaw = 3.0;
    uav.step(kDt, r);
    BOOST_TEST(uav.yaw() == -3.0 + 2.0 * (6.0 - 2 * M_PI) * kDt,
               boost::test_tools::tolerance(1e-12));
    for (int i = 0; i < 1000; ++i)
        uav.step(kDt, r);
    BOOST_TEST(uav.yaw() == 3.0, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(flown_length_equals_path_length)
{
    // Trapezoidal profile along a 3 m line: 0.5 m/s^2 up to 0.5 m/s, cruise, brake.
    auto line = [](double t)
    {
        const double a = 0.5, v = 0.5, L = 3.0, ta = v / a, tc = (L - v * ta) / v;
        double s, sd, sdd;
        if (t < ta)
        {
            s = 0.5 * a * t * t, sd = a * t, sdd = a;
        }
        else if (t < ta + tc)
        {
            s = 0.5 * a * ta * ta + v * (t - ta), sd = v, sdd = 0;
        }
        else if (t < 2 * ta + tc)
        {
            const double u = 2 * ta + tc - t;
            s = L - 0.5 * a * u * u, sd = a * u, sdd = -a;
        }
        else
        {
            s = L, sd = 0, sdd = 0;
        }
        ReferenceState r;
        r.time = t;
        r.position = Vec3(1, 2, 1) + s * Vec3(0.6, 0.8, 0);
        r.velocity = sd * Vec3(0.6, 0.8, 0);
        r.acceleration = sdd * Vec3(0.6, 0.8, 0);
        return r;
    };
    UavModel uav;
    uav.reset(Vec3(1, 2, 1), 0.0);
    const double worst = fly(uav, 10.0, line);
    BOOST_TEST(worst < 0.01);
    BOOST_TEST(uav.flownLength() == 3.0, boost::test_tools::tolerance(1e-3));

    // A full circle of radius 1 at 0.5 m/s, starting on it with the right velocity.
    auto circle = [](double t)
    {
        ReferenceState r;
        const double w = 0.5;
        r.time = t;
        r.position = Vec3(std::cos(w * t), std::sin(w * t), 1);
        r.velocity = Vec3(-w * std::sin(w * t), w * std::cos(w * t), 0);
        r.acceleration = -w * w * Vec3(std::cos(w * t), std::sin(w * t), 0);
        return r;
    };
    uav.reset(Vec3(1, 0, 1), 0.0);
    for (int i = 0; i < int(std::lround(4 * M_PI / kDt)); ++i)
        uav.step(kDt, circle(uav.time()));
    BOOST_TEST(uav.flownLength() == 2 * M_PI, boost::test_tools::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(bad_input_throws_and_leaves_state)
{
    UavParams p;
    p.maxVelocity = 0;
    BOOST_CHECK_THROW(UavModel{p}, InvalidInput);
    p = UavParams();
    p.kp = -1;
    BOOST_CHECK_THROW(UavModel{p}, InvalidInput);
    UavModel uav;
    uav.reset(Vec3(1, 2, 3), 0.5);
    BOOST_CHECK_THROW(uav.step(0.0, ReferenceState()), InvalidInput);
    ReferenceState bad;
    bad.position.x() = std::nan("");
    BOOST_CHECK_THROW(uav.step(kDt, bad), InvalidInput);
    BOOST_CHECK_THROW(uav.reset(Vec3(0, 0, std::nan("")), 0), InvalidInput);
    BOOST_TEST(uav.position().isApprox(Vec3(1, 2, 3)));
    BOOST_TEST(uav.yaw() == 0.5);
    BOOST_TEST(uav.time() == 0.0);
    BOOST_TEST(uav.pose().translation().isApprox(Vec3(1, 2, 3)));
}
