#define BOOST_TEST_MODULE UniformBSpline
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "hire/trajectory/TrapezoidPath.h"
#include "hire/trajectory/UniformBSpline.h"

using hire::InvalidInput;
using hire::Vec3;
using hire::trajectory::TrapezoidParams;
using hire::trajectory::TrapezoidPath;
using hire::trajectory::UniformBSpline;

namespace
{
    UniformBSpline randomSpline(int n, double dt, unsigned seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-2.0, 2.0);
        Eigen::Matrix3Xd c(3, n);
        for (int i = 0; i < n; ++i)
            c.col(i) = Vec3(u(rng), u(rng), u(rng));
        return UniformBSpline(c, dt);
    }

    const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

BOOST_AUTO_TEST_CASE(knot_values_follow_basis_formulas)
{
    const double dt = 0.3;
    const UniformBSpline s = randomSpline(9, dt, 7);
    const auto &P = s.controlPoints();
    BOOST_TEST(s.numSegments() == 6);
    BOOST_TEST(s.duration() == 6 * dt, boost::test_tools::tolerance(1e-12));
    for (int i = 0; i <= s.numSegments(); ++i)
    {
        const double t = i * dt;
        const Vec3 p = (P.col(i) + 4.0 * P.col(i + 1) + P.col(i + 2)) / 6.0;
        const Vec3 v = (P.col(i + 2) - P.col(i)) / (2.0 * dt);
        const Vec3 a = (P.col(i) - 2.0 * P.col(i + 1) + P.col(i + 2)) / (dt * dt);
        BOOST_TEST((s.position(t) - p).norm() < 1e-12);
        BOOST_TEST((s.velocity(t) - v).norm() < 1e-10);
        BOOST_TEST((s.acceleration(t) - a).norm() < 1e-9);
    }
    for (int i = 0; i < s.numSegments(); ++i)
    {
        const Vec3 j =
            (-P.col(i) + 3.0 * P.col(i + 1) - 3.0 * P.col(i + 2) + P.col(i + 3)) / std::pow(dt, 3);
        BOOST_TEST((s.jerk((i + 0.37) * dt) - j).norm() < 1e-8);
        BOOST_TEST((s.jerk((i + 0.91) * dt) - j).norm() < 1e-8);
    }
}

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences)
{
    const UniformBSpline s = randomSpline(12, 0.25, 11);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ut(0.01, s.duration() - 0.01);
    const double h = 1e-5;
    for (int k = 0; k < 50; ++k)
    {
        double t = ut(rng);
        // keep the stencil inside one segment so that jerk (piecewise constant) is smooth there
        const double u = std::fmod(t, s.interval()) / s.interval();
        if (u < 0.01 || u > 0.99)
            t += 0.05 * s.interval();
        for (int order = 0; order < 3; ++order)
        {
            const Vec3 fd = (s.evaluate(t + h, order) - s.evaluate(t - h, order)) / (2.0 * h);
            const Vec3 an = s.evaluate(t, order + 1);
            BOOST_TEST((fd - an).norm() < 1e-5 * std::max(1.0, an.norm()));
        }
    }
}

BOOST_AUTO_TEST_CASE(second_derivative_is_continuous_across_knots)
{
    const UniformBSpline s = randomSpline(10, 0.2, 5);
    const double e = 1e-9;
    for (int i = 1; i < s.numSegments(); ++i)
    {
        const double t = i * s.interval();
        for (int order = 0; order < 3; ++order)
            BOOST_TEST((s.evaluate(t - e, order) - s.evaluate(t + e, order)).norm() < 1e-6);
    }
}

BOOST_AUTO_TEST_CASE(fit_imposes_boundary_conditions_and_follows_path)
{
    const std::vector<Vec3> wps{{0, 0, 1}, {2, 0, 1}, {2, 2, 1.5}, {4, 3, 1}};
    const Vec3 v0(0.4, 0.3, 0.0), a0(0.2, -0.1, 0.05), v1(0.1, 0.2, 0.0);
    std::vector<double> times;
    const UniformBSpline s = UniformBSpline::fit(wps, v0, a0, v1, 0.25, 1.0, 1.0, &times);
    BOOST_TEST((s.position(0.0) - wps.front()).norm() < 1e-12);
    BOOST_TEST((s.velocity(0.0) - v0).norm() < 1e-10);
    BOOST_TEST((s.acceleration(0.0) - a0).norm() < 1e-9);
    BOOST_TEST((s.position(s.duration()) - wps.back()).norm() < 1e-10);
    BOOST_TEST((s.velocity(s.duration()) - v1).norm() < 1e-9);
    BOOST_TEST(s.acceleration(s.duration()).norm() < 1e-8);
    // consecutive control points no further apart than the spacing (plus the corner wiggle)
    BOOST_TEST(s.maxHullVelocity() * s.interval() < 0.25 * 1.3);
    BOOST_REQUIRE(times.size() == wps.size());
    BOOST_TEST(times.front() == 0.0);
    BOOST_TEST(times.back() == s.duration(), boost::test_tools::tolerance(1e-9));
    // corners are cut, but the curve stays near every waypoint at its time
    for (std::size_t k = 0; k < wps.size(); ++k)
        BOOST_TEST((s.position(times[k]) - wps[k]).norm() < 0.15);
}

BOOST_AUTO_TEST_CASE(fit_of_straight_path_stays_on_the_line)
{
    const std::vector<Vec3> wps{{0, 0, 1}, {6, 0, 1}};
    const UniformBSpline s =
        UniformBSpline::fit(wps, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.25, 1.0, 1.0);
    for (double t = 0.0; t <= s.duration(); t += 0.01)
    {
        const Vec3 p = s.position(t);
        BOOST_TEST(std::abs(p.y()) < 1e-9);
        BOOST_TEST(std::abs(p.z() - 1.0) < 1e-9);
        BOOST_TEST(p.x() > -0.02);
        BOOST_TEST(p.x() < 6.02);
    }
    // a 6 m rest-to-rest trapezoid at 1 m/s, 1 m/s^2 takes 7 s
    BOOST_TEST(s.duration() == 7.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(rescale_respects_limits_and_keeps_geometry)
{
    const std::vector<Vec3> wps{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {3, 1, 2}};
    UniformBSpline s = UniformBSpline::fit(wps, Vec3(2.0, 0, 0), Vec3::Zero(), Vec3::Zero(), 0.25,
                                           3.0);  // fast, no acceleration limit
    const UniformBSpline before = s;
    const double vmax = 1.0, amax = 0.8;
    BOOST_TEST(s.maxHullVelocity() > vmax);
    BOOST_TEST(s.rescaleToLimits(vmax, amax));
    const double r = s.interval() / before.interval();
    BOOST_TEST(r > 1.0);
    for (double t = 0.0; t <= s.duration(); t += 0.005)
    {
        BOOST_TEST(s.velocity(t).norm() <= vmax + 1e-9);
        BOOST_TEST(s.acceleration(t).norm() <= amax + 1e-9);
        BOOST_TEST((s.position(t) - before.position(t / r)).norm() < 1e-9);
    }
    BOOST_TEST(!s.rescaleToLimits(vmax, amax));  // already within limits: unchanged
    BOOST_TEST(s.interval() == before.interval() * r);
}

BOOST_AUTO_TEST_CASE(trapezoid_path_profile)
{
    TrapezoidParams p;
    p.maxVel = 1.0;
    p.maxAcc = 0.5;
    p.cornerDistance = 0.0;
    const std::vector<Vec3> wps{{0, 0, 0}, {3, 0, 0}, {3, 0, 0}, {3, 0.5, 0}};
    const TrapezoidPath path(wps, p);
    // segment 1: 3 m, 2 s ramps of 1 m each + 1 s cruise = 5 s; segment 2: 0.5 m, triangular,
    // peak sqrt(0.25) = 0.5 m/s, 2 s.
    BOOST_TEST(path.duration() == 7.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(path.waypointTimes()[1] == 5.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(path.waypointTimes()[2] == 5.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(path.velocity(5.0).norm() < 1e-9);  // stops at the corner
    const double h = 1e-4;
    for (double t = h; t < path.duration() - h; t += 0.01)
    {
        BOOST_TEST(path.velocity(t).norm() <= 1.0 + 1e-9);
        const Vec3 fdv = (path.position(t + h) - path.position(t - h)) / (2 * h);
        BOOST_TEST((fdv - path.velocity(t)).norm() < 1e-3);
        BOOST_TEST(path.acceleration(t).norm() <= 0.5 + 1e-12);
    }
    BOOST_TEST((path.position(path.duration()) - wps.back()).norm() < 1e-12);
    // a straight-through corner is not slowed down; a right angle is capped at sqrt(a r)
    p.cornerDistance = 0.25;
    const TrapezoidPath corner({{0, 0, 0}, {5, 0, 0}, {5, 5, 0}}, p);
    BOOST_TEST(corner.waypointSpeeds()[1] == std::sqrt(0.5 * 0.25),
               boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(bad_input_throws)
{
    const Vec3 z = Vec3::Zero();
    const std::vector<Vec3> ok{{0, 0, 1}, {1, 0, 1}};
    BOOST_CHECK_THROW(UniformBSpline::fit({{0, 0, 1}}, z, z, z, 0.25, 1.0), InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline::fit({{0, 0, 1}, {kNaN, 0, 1}}, z, z, z, 0.25, 1.0),
                      InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline::fit(ok, Vec3(kNaN, 0, 0), z, z, 0.25, 1.0), InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline::fit(ok, z, z, z, 0.0, 1.0), InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline::fit(ok, z, z, z, 0.25, -1.0), InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline::fit(ok, z, z, z, 0.25, 1.0, 0.0), InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline(Eigen::Matrix3Xd::Zero(3, 3), 0.1), InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline(Eigen::Matrix3Xd::Zero(3, 5), 0.0), InvalidInput);
    Eigen::Matrix3Xd bad = Eigen::Matrix3Xd::Zero(3, 5);
    bad(1, 2) = kNaN;
    BOOST_CHECK_THROW(UniformBSpline(bad, 0.1), InvalidInput);

    UniformBSpline s = randomSpline(6, 0.2, 1);
    const UniformBSpline copy = s;
    BOOST_CHECK_THROW(s.setInterval(-0.1), InvalidInput);
    BOOST_CHECK_THROW(s.setControlPoints(bad), InvalidInput);
    BOOST_CHECK_THROW(s.rescaleToLimits(0.0, 1.0), InvalidInput);
    BOOST_CHECK_THROW(s.rescaleToLimits(1.0, -2.0), InvalidInput);
    BOOST_TEST(s.interval() == copy.interval());
    BOOST_TEST(s.controlPoints().isApprox(copy.controlPoints()));
    BOOST_CHECK_THROW(s.position(kNaN), InvalidInput);
    BOOST_CHECK_THROW(s.evaluate(0.1, 4), InvalidInput);
    BOOST_CHECK_THROW(UniformBSpline().position(0.0), InvalidInput);
    TrapezoidParams tp;
    tp.maxVel = 0.0;
    BOOST_CHECK_THROW(TrapezoidPath(ok, tp), InvalidInput);
}
