#define BOOST_TEST_MODULE YawAndTrajectory
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "hire/trajectory/Trajectory.h"
#include "hire/trajectory/YawPlanner.h"

using hire::InvalidInput;
using hire::ReferenceState;
using hire::Vec3;
using namespace hire::trajectory;

namespace
{
    const double kPi = 3.14159265358979323846;
    const double kNaN = std::numeric_limits<double>::quiet_NaN();

    /// |wrap(a - b)|: angular distance.
    double angDist(double a, double b)
    {
        return std::abs(wrapAngle(a - b));
    }
}  // namespace

BOOST_AUTO_TEST_CASE(wrap_angle)
{
    BOOST_TEST(wrapAngle(0.0) == 0.0);
    BOOST_TEST(wrapAngle(3 * kPi / 2) == -kPi / 2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(wrapAngle(-3 * kPi / 2) == kPi / 2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(wrapAngle(kPi) == -kPi, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(wrapAngle(7.0) == 7.0 - 2 * kPi, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(yaw_respects_rate_and_reaches_targets)
{
    YawParams yp;
    yp.maxYawRate = 0.8;
    const std::vector<double> times{1.0, 3.0, 6.0, 12.0};
    const std::vector<double> yaws{1.0, -2.5, 2.9, 0.0};
    const YawPlanner yaw(0.2, times, yaws, yp);
    BOOST_TEST(yaw.yaw(-1.0) == 0.2);
    const double dt = 1e-3;
    double prev = yaw.yaw(0.0);
    for (double t = dt; t <= yaw.duration() + 1.0; t += dt)
    {
        const double y = yaw.yaw(t);
        BOOST_TEST(std::abs(y - prev) <= yp.maxYawRate * dt + 1e-12);  // continuous, rate-limited
        BOOST_TEST(std::abs(yaw.yawRate(t)) <= yp.maxYawRate + 1e-12);
        prev = y;
    }
    // 0.2 -> 1.0 takes 1 s: starts at once and ends on time at t = 1
    BOOST_TEST(angDist(yaw.yaw(1.0), 1.0) < 1e-9);
    // 1.0 -> -2.5: the short way is +2.78 rad through pi (not -3.5 rad); it needs 3.48 s, so it
    // cannot finish by t = 3 and ends late at t = 4.48
    const double d2 = 2 * kPi - 3.5, end2 = 1.0 + d2 / 0.8;
    BOOST_TEST(yaw.yawRate(2.0) == 0.8);
    BOOST_TEST(angDist(yaw.yaw(end2), -2.5) < 1e-9);
    BOOST_TEST(yaw.yaw(end2) > kPi);  // unwrapped: 3.78 rad, no jump to -2.5
    // -2.5 -> 2.9 is 0.88 rad decreasing through pi; it starts just in time to end at t = 6
    const double d3 = 2 * kPi - 5.4;
    BOOST_TEST(yaw.yawRate(6.0 - d3 / 0.8 - 0.01) == 0.0);  // holding before the turn
    BOOST_TEST(yaw.yawRate(6.0 - d3 / 0.8 + 0.01) == -0.8);
    BOOST_TEST(angDist(yaw.yaw(6.0), 2.9) < 1e-9);
    // 2.9 -> 0 (2.9 rad) ends exactly at t = 12
    BOOST_TEST(yaw.yawRate(12.0 - 2.9 / 0.8 - 0.01) == 0.0);
    BOOST_TEST(yaw.yawRate(12.0 - 2.9 / 0.8 + 0.01) == -0.8);
    BOOST_TEST(yaw.duration() == 12.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(std::abs(yaw.yaw(12.0)) < 1e-9);
    BOOST_TEST(std::abs(yaw.finalYaw()) < 1e-9);  // 0.2 + 0.8 + d2 - d3 - 2.9 = 0
    // unwrapped: the output has accumulated the full signed turn, no 2 pi jumps
    BOOST_TEST(std::abs(yaw.yaw(1e3) - yaw.finalYaw()) < 1e-12);
}

BOOST_AUTO_TEST_CASE(trajectory_from_spline_samples_spline_and_yaw)
{
    const std::vector<Vec3> wps{{0, 0, 1}, {2, 0, 1}, {2, 2, 1}};
    std::vector<double> times;
    const UniformBSpline s =
        UniformBSpline::fit(wps, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.25, 1.0, 1.0, &times);
    const std::vector<double> yaws{0.0, kPi / 2, kPi};  // heading, heading, a final look-back
    const Trajectory traj = Trajectory::fromSpline(s, times, yaws, 0.0, 100.0);
    BOOST_TEST(traj.isSpline());
    BOOST_TEST(traj.startTime() == 100.0);
    BOOST_TEST(traj.duration() >= s.duration());
    for (double t = 0.0; t <= s.duration(); t += 0.1)
    {
        const ReferenceState r = traj.sample(t);
        BOOST_TEST(r.time == 100.0 + t);
        BOOST_TEST((r.position - s.position(t)).norm() < 1e-12);
        BOOST_TEST((r.velocity - s.velocity(t)).norm() < 1e-12);
        BOOST_TEST((r.acceleration - s.acceleration(t)).norm() < 1e-12);
    }
    const ReferenceState end = traj.sample(1e6);  // clamped, holding at the goal
    BOOST_TEST((end.position - wps.back()).norm() < 1e-9);
    BOOST_TEST(end.velocity.norm() < 1e-9);
    BOOST_TEST(angDist(end.yaw, kPi) < 1e-9);
    BOOST_TEST(end.yawRate == 0.0);
}

BOOST_AUTO_TEST_CASE(trajectory_fallback_from_waypoints)
{
    const std::vector<Vec3> wps{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}};
    const std::vector<double> yaws{0.0, kPi / 2, kPi / 2};
    TrapezoidParams tp;  // stops at the corner
    const Trajectory traj = Trajectory::fromWaypoints(wps, yaws, 0.0, 5.0, tp);
    BOOST_TEST(!traj.isSpline());
    BOOST_CHECK_THROW(traj.spline(), InvalidInput);
    // each 1 m segment from rest to rest at 1 m/s^2: triangular, 2 s
    BOOST_TEST(traj.duration() == 4.0, boost::test_tools::tolerance(1e-9));
    const ReferenceState corner = traj.sample(2.0);
    BOOST_TEST((corner.position - wps[1]).norm() < 1e-9);
    BOOST_TEST(corner.velocity.norm() < 1e-9);
    BOOST_TEST(angDist(corner.yaw, kPi / 2) < 1e-9);
    for (double t = 0.0; t <= traj.duration(); t += 0.01)
    {
        const ReferenceState r = traj.sample(t);
        BOOST_TEST(r.velocity.norm() <= tp.maxVel + 1e-9);
        BOOST_TEST(std::abs(r.yawRate) <= YawParams().maxYawRate + 1e-12);
    }
    BOOST_TEST((traj.sample(traj.duration()).position - wps.back()).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(lead_in_turns_on_the_spot_before_moving)
{
    // Facing backwards (yaw pi) with the path ahead along +x: hold, turn, then fly.
    const std::vector<Vec3> wps{{0, 0, 1}, {2, 0, 1}};
    const std::vector<double> yaws{0.0, 0.0};
    const double lead = kPi / YawParams().maxYawRate;
    const Trajectory traj =
        Trajectory::fromWaypoints(wps, yaws, kPi, 10.0, TrapezoidParams(), YawParams(), lead);
    const Trajectory plain = Trajectory::fromWaypoints(wps, yaws, kPi, 10.0);
    BOOST_TEST(traj.curveStartTime() == 10.0 + lead);
    // 2 m from rest to rest at 1 m/s, 1 m/s^2: 1 s up, 1 s cruise, 1 s down after the lead-in.
    BOOST_TEST(traj.duration() == lead + 3.0, boost::test_tools::tolerance(1e-9));
    for (double t = 0.0; t < lead; t += 0.05)
    {
        const ReferenceState r = traj.sample(t);
        BOOST_TEST((r.position - wps[0]).norm() < 1e-12);  // held
        BOOST_TEST(r.velocity.norm() == 0.0);
    }
    BOOST_TEST(angDist(traj.sample(lead).yaw, 0.0) < 1e-9);  // facing the path when it moves
    for (double t = 0.0; t <= plain.duration(); t += 0.1)    // then the same curve, shifted
        BOOST_TEST((traj.sample(lead + t).position - plain.sample(t).position).norm() < 1e-9);
    BOOST_CHECK_THROW(
        Trajectory::fromWaypoints(wps, yaws, 0.0, 0.0, TrapezoidParams(), YawParams(), -1.0),
        InvalidInput);
}

BOOST_AUTO_TEST_CASE(a_polyline_started_at_speed_brakes_to_its_first_corner)
{
    // Flying +x at 0.8 m/s: brake over v^2 / 2a = 0.32 m to a stop, then 1 m along +y from rest.
    const double v = 0.8;
    TrapezoidParams tp;  // 1 m/s, 1 m/s^2
    const Vec3 stop(v * v / (2.0 * tp.maxAcc), 0, 1);
    const std::vector<Vec3> wps{{0, 0, 1}, stop, stop + Vec3(0, 1, 0)};
    const Trajectory traj =
        Trajectory::fromWaypoints(wps, {0.0, 0.0, 0.0}, 0.0, 3.0, tp, YawParams(), 0.0, v);
    BOOST_TEST((traj.sample(0.0).velocity - Vec3(v, 0, 0)).norm() < 1e-12);
    const double tStop = v / tp.maxAcc;
    BOOST_TEST((traj.sample(tStop).position - stop).norm() < 1e-9);
    BOOST_TEST(traj.sample(tStop).velocity.norm() < 1e-9);
    BOOST_TEST(traj.duration() == tStop + 2.0, boost::test_tools::tolerance(1e-9));
    for (double t = 0.0; t <= traj.duration(); t += 0.01)  // never past the stop in x
        BOOST_TEST(traj.sample(t).position.x() <= stop.x() + 1e-9);
    // A lead-in holds the start at rest: it cannot also start at speed.
    BOOST_CHECK_THROW(
        Trajectory::fromWaypoints(wps, {0.0, 0.0, 0.0}, 0.0, 0.0, tp, YawParams(), 1.0, v),
        InvalidInput);
    BOOST_CHECK_THROW(
        Trajectory::fromWaypoints(wps, {0.0, 0.0, 0.0}, 0.0, 0.0, tp, YawParams(), 0.0, kNaN),
        InvalidInput);
}

BOOST_AUTO_TEST_CASE(bad_input_throws)
{
    BOOST_CHECK_THROW((void)YawPlanner(kNaN), InvalidInput);
    BOOST_CHECK_THROW(YawPlanner(0.0, {1.0}, {0.0, 1.0}), InvalidInput);
    BOOST_CHECK_THROW(YawPlanner(0.0, {2.0, 1.0}, {0.0, 1.0}), InvalidInput);
    BOOST_CHECK_THROW(YawPlanner(0.0, {1.0}, {kNaN}), InvalidInput);
    YawParams bad;
    bad.maxYawRate = 0.0;
    BOOST_CHECK_THROW(YawPlanner(0.0, {1.0}, {1.0}, bad), InvalidInput);
    BOOST_CHECK_THROW(YawPlanner(0.0).yaw(kNaN), InvalidInput);
    BOOST_CHECK_THROW(Trajectory().sample(0.0), InvalidInput);
    BOOST_CHECK_THROW(Trajectory::fromWaypoints({{0, 0, 0}, {1, 0, 0}}, {0.0}, 0.0, 0.0),
                      InvalidInput);
    BOOST_CHECK_THROW(Trajectory::fromWaypoints({{0, 0, 0}}, {0.0}, 0.0, 0.0), InvalidInput);
    const Trajectory t = Trajectory::fromWaypoints({{0, 0, 0}, {1, 0, 0}}, {0.0, 0.0}, 0.0, 0.0);
    BOOST_CHECK_THROW(t.sample(kNaN), InvalidInput);
    BOOST_CHECK_THROW(Trajectory(UniformBSpline(), YawPlanner(0.0)), InvalidInput);
}

BOOST_AUTO_TEST_CASE(following_tracks_the_desired_yaw_at_the_rate_limit_then_turns_to_the_final)
{
    YawParams yp;
    yp.maxYawRate = 0.8;
    const double dt = 0.05;
    std::vector<double> desired(60, 1.0);  // 3 s towards yaw 1
    const YawPlanner y = YawPlanner::following(0.0, dt, desired, -1.0, yp);
    BOOST_TEST(y.yaw(0.0) == 0.0);
    BOOST_TEST(y.yaw(0.5) == 0.4, boost::test_tools::tolerance(1e-9));  // at the rate limit
    BOOST_TEST(y.yaw(2.0) == 1.0, boost::test_tools::tolerance(1e-9));  // reached, held
    BOOST_TEST(y.yaw(3.0) == 1.0, boost::test_tools::tolerance(1e-9));
    // Then the final turn, 2 rad at 0.8 rad/s from t = 3.
    BOOST_TEST(y.duration() == 3.0 + 2.0 / 0.8, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(y.finalYaw() == -1.0, boost::test_tools::tolerance(1e-9));
    for (double t = 0.0; t + 0.01 <= y.duration(); t += 0.01)
        BOOST_TEST(std::abs(y.yaw(t + 0.01) - y.yaw(t)) <= 0.8 * 0.01 + 1e-9);
    // The shortest way round: desired pi - 0.1 from -pi + 0.1 turns by -0.2, not 2 pi - 0.2.
    const YawPlanner w =
        YawPlanner::following(-kPi + 0.1, dt, std::vector<double>(20, kPi - 0.1), kPi - 0.1, yp);
    BOOST_TEST(angDist(w.finalYaw(), kPi - 0.1) < 1e-9);
    BOOST_TEST(std::abs(w.finalYaw() - (-kPi + 0.1)) == 0.2, boost::test_tools::tolerance(1e-9));
    BOOST_CHECK_THROW(YawPlanner::following(0.0, 0.0, desired, 0.0, yp), InvalidInput);
    BOOST_CHECK_THROW(YawPlanner::following(0.0, dt, {0.0, kNaN}, 0.0, yp), InvalidInput);
}

BOOST_AUTO_TEST_CASE(keep_motion_in_view_turns_a_backward_flight_forward_and_keeps_the_final_yaw)
{
    // 6 m along +x with the camera planned backwards (yaw pi) the whole way.
    TrapezoidParams tp;
    tp.maxVel = 1.0;
    tp.maxAcc = 1.0;
    YawParams yp;
    yp.maxYawRate = 0.8;
    const std::vector<Vec3> pts{Vec3(0, 0, 1), Vec3(6, 0, 1)};
    const Trajectory planned = Trajectory::fromWaypoints(pts, {kPi, kPi}, kPi, 0.0, tp, yp);
    Trajectory looking = planned;
    const double offset = 0.55;
    looking.keepMotionInView(offset, 0.2, 0.05, yp);
    double worstPlanned = 0.0, worstLooking = 0.0;
    // The turn from pi to the cone's edge takes (pi - 0.55) / 0.8 = 3.24 s; it starts when the
    // robot passes 0.2 m/s (0.2 s).
    for (double t = 3.5; t < 7.0; t += 0.05)
    {
        const ReferenceState p = planned.sample(t), l = looking.sample(t);
        if (l.velocity.head<2>().norm() <= 0.2)
            continue;
        worstPlanned = std::max(worstPlanned, angDist(p.yaw, 0.0));
        worstLooking = std::max(worstLooking, angDist(l.yaw, 0.0));
    }
    BOOST_TEST(worstPlanned == kPi, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(worstLooking <= offset + 1e-6);
    // Same curve, same start; the planned final yaw is kept, turned to after arrival.
    BOOST_TEST((looking.sample(7.0).position - planned.sample(7.0).position).norm() < 1e-12);
    BOOST_TEST(looking.sample(0.0).yaw == kPi);
    BOOST_TEST(angDist(looking.sample(looking.duration()).yaw, kPi) < 1e-9);
    BOOST_TEST(looking.duration() > planned.duration() + 2.0);
    for (double t = 0.0; t + 0.01 <= looking.duration(); t += 0.01)
        BOOST_TEST(std::abs(looking.sample(t + 0.01).yaw - looking.sample(t).yaw) <=
                   0.8 * 0.01 + 1e-9);
    BOOST_CHECK_THROW(looking.keepMotionInView(-0.1, 0.2, 0.05, yp), InvalidInput);
    BOOST_CHECK_THROW(Trajectory().keepMotionInView(0.5, 0.2, 0.05, yp), InvalidInput);
}
