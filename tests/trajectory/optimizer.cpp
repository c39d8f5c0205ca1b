#define BOOST_TEST_MODULE TrajectoryOptimizer
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "hire/core/Types.h"
#include "hire/map/OccupancyMap.h"
#include "hire/trajectory/MapDistance.h"
#include "hire/trajectory/PeopleCheck.h"
#include "hire/trajectory/TrajectoryOptimizer.h"

using hire::DynamicObstacle;
using hire::DynamicObstacles;
using hire::InvalidInput;
using hire::Vec3;
using namespace hire::trajectory;

namespace
{
    const double kNaN = std::numeric_limits<double>::quiet_NaN();

    /// Signed distance to a sphere (negative inside) with its analytic gradient.
    DistanceFunction sphereField(const Vec3 &c, double r)
    {
        return [c, r](const Vec3 &p, Vec3 *g)
        {
            const Vec3 d = p - c;
            const double n = d.norm();
            if (g)
                *g = n > 0.0 ? Vec3(d / n) : Vec3::UnitX();
            return n - r;
        };
    }

    DynamicObstacle person(const Vec3 &pos, const Vec3 &vel, int id = 0)
    {
        DynamicObstacle o;
        o.id = id;
        o.position = pos;
        o.velocity = vel;
        o.stamp = 0.0;
        return o;
    }

    double minStatic(const UniformBSpline &s, const DistanceFunction &f)
    {
        double m = std::numeric_limits<double>::infinity();
        for (double t = 0.0; t <= s.duration(); t += 0.01)
            m = std::min(m, f(s.position(t), nullptr));
        return m;
    }

    /// Smallest distance of the curve to a person's predicted box (prediction as the optimiser).
    double minPersonDistance(const UniformBSpline &s, const DynamicObstacle &o,
                             const PredictionParams &pp, double t0 = 0.0)
    {
        double m = std::numeric_limits<double>::infinity();
        for (double t = 0.0; t <= s.duration(); t += 0.01)
        {
            const double tau = predictionAge(o, t0 + t, pp);
            m = std::min(
                m, signedDistanceToBox(s.position(t), o.position + o.velocity * tau, 0.5 * o.size));
        }
        return m;
    }

    /// Default parameters with a generous time budget, so results do not depend on machine load.
    OptimizerParams testParams()
    {
        OptimizerParams p;
        p.timeBudgetMs = 1e4;
        return p;
    }

    TrajectoryProblem straightProblem()
    {
        TrajectoryProblem p;
        p.waypoints = {{0, 0, 1}, {6, 0, 1}};
        return p;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(signed_box_distance)
{
    const Vec3 c(1, 2, 3), h(0.5, 0.5, 1.0);
    Vec3 g;
    BOOST_TEST(signedDistanceToBox(Vec3(2.5, 2, 3), c, h, &g) == 1.0,
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST((g - Vec3::UnitX()).norm() < 1e-12);
    BOOST_TEST(signedDistanceToBox(Vec3(2.5, 3.5, 3), c, h, &g) == std::sqrt(2.0),
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(signedDistanceToBox(Vec3(1, 2, 3.8), c, h, &g) == -0.2,
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST((g - Vec3::UnitZ()).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(cost_gradient_matches_finite_differences)
{
    TrajectoryOptimizer opt(testParams());
    TrajectoryProblem p;
    p.waypoints = {{0, 0, 1}, {2, 0.5, 1}, {4, 0, 1.2}};
    p.distance = sphereField(Vec3(2.0, 0.2, 1.0), 0.4);
    p.people = {person(Vec3(3.0, -0.6, 0.9), Vec3(0, 0.5, 0))};
    std::vector<double> times;
    UniformBSpline s = UniformBSpline::fit(p.waypoints, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                           0.25, 2.0, 3.0, &times);  // infeasible: w_f active
    Eigen::Matrix3Xd g;
    const double f = opt.cost(s, times, p, &g);
    BOOST_TEST(f > 0.0);
    BOOST_TEST(g.leftCols(3).norm() == 0.0);  // start triple is fixed
    const double h = 1e-6;
    double worst = 0.0;
    for (int i = 3; i < s.numControlPoints(); ++i)
        for (int a = 0; a < 3; ++a)
        {
            Eigen::Matrix3Xd c = s.controlPoints();
            c(a, i) += h;
            const double fp = opt.cost(UniformBSpline(c, s.interval()), times, p);
            c(a, i) -= 2 * h;
            const double fm = opt.cost(UniformBSpline(c, s.interval()), times, p);
            worst = std::max(worst, std::abs((fp - fm) / (2 * h) - g(a, i)));
        }
    BOOST_TEST(worst < 1e-4 * std::max(1.0, g.cwiseAbs().maxCoeff()));
}

BOOST_AUTO_TEST_CASE(pushes_trajectory_off_static_obstacle)
{
    TrajectoryOptimizer opt(testParams());
    TrajectoryProblem p = straightProblem();
    p.distance = sphereField(Vec3(3.0, 0.15, 1.0), 0.6);
    std::vector<double> times;
    const UniformBSpline initial = UniformBSpline::fit(p.waypoints, Vec3::Zero(), Vec3::Zero(),
                                                       Vec3::Zero(), 0.25, 1.0, 1.0, &times);
    BOOST_TEST(minStatic(initial, p.distance) < 0.0);  // straight through the sphere
    const OptimizationResult r = opt.plan(p);
    BOOST_TEST_MESSAGE("static: " << r.reason << " iters " << r.iterations << " ms "
                                  << r.elapsedMs);
    BOOST_TEST(r.success);
    BOOST_TEST(r.reason.empty());
    BOOST_TEST(minStatic(r.spline, p.distance) > 0.4);
    BOOST_TEST(r.minStaticClearance > 0.4);
    BOOST_TEST(r.cost < r.initialCost);
    BOOST_TEST((r.spline.position(r.spline.duration()) - p.waypoints.back()).norm() < 0.3);
    BOOST_TEST(r.spline.maxHullVelocity() <= opt.params().maxVel + 1e-9);
    BOOST_TEST(r.spline.maxHullAcceleration() <= opt.params().maxAcc + 1e-9);
    BOOST_TEST((r.spline.position(0.0) - p.waypoints.front()).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(avoids_person_crossing_the_path)
{
    OptimizerParams params = testParams();
    params.dynamicThresholdTaper = 0.0;
    TrajectoryOptimizer opt(params);
    TrajectoryProblem p = straightProblem();
    p.startVel = Vec3(1.0, 0, 0);  // already cruising: reaches x = 1.5 at t = 1.5 s
    p.people = {person(Vec3(1.5, -0.75, 0.9), Vec3(0, 0.5, 0), 4)};  // at y = 0 at t = 1.5 s
    std::vector<double> times;
    const UniformBSpline initial = UniformBSpline::fit(p.waypoints, p.startVel, Vec3::Zero(),
                                                       Vec3::Zero(), 0.25, 1.0, 1.0, &times);
    const PredictionParams &pp = params.people.prediction;
    const double before = minPersonDistance(initial, p.people[0], pp);
    BOOST_TEST(before < 0.0);  // flies through the person
    BOOST_TEST(!checkAgainstPeople(initial, 0.0, p.people, params.people));

    const OptimizationResult r = opt.plan(p);
    BOOST_TEST_MESSAGE("person: " << r.reason << " iters " << r.iterations << " ms "
                                  << r.elapsedMs);
    BOOST_TEST(r.success);
    const double after = minPersonDistance(r.spline, p.people[0], pp);
    BOOST_TEST(after > before + 0.5);
    BOOST_TEST(after > params.dynamicThreshold - 0.15);
    BOOST_TEST(r.minPeopleGap >= 0.0);
    BOOST_TEST(checkAgainstPeople(r.spline, 0.0, p.people, params.people));
    // initial state kept: exactly through re-timing rounds, up to the last small re-scaling
    BOOST_TEST((r.spline.velocity(0.0) - p.startVel).norm() < 0.03);
    BOOST_TEST(r.spline.velocity(0.0).normalized().dot(Vec3::UnitX()) > 1.0 - 1e-12);
}

BOOST_AUTO_TEST_CASE(ends_at_rest_on_the_goal_when_obstacles_push_the_end)
{
    // An obstacle beside the goal and a person crossing near it push the end control points;
    // the curve still ends on (near) the goal with zero velocity and acceleration, so the
    // reference never stops under a robot still flying (the static contact of
    // corridor_moved_box seed 4: the reference ended at 0.5 m/s, 0.3 m from a box).
    TrajectoryOptimizer opt(testParams());
    TrajectoryProblem p;
    p.waypoints = {{0, 0, 1}, {2.5, 1.0, 1}, {4, 0.6, 1}};
    p.distance = sphereField(Vec3(4.0, 1.25, 1.0), 0.3);  // 0.35 m beyond the goal
    p.people = {person(Vec3(3.0, -1.5, 0.9), Vec3(0, 0.4, 0), 2)};
    const OptimizationResult r = opt.plan(p);
    BOOST_TEST_MESSAGE("end: " << r.reason << " goal error " << r.goalError);
    const double T = r.spline.duration();
    BOOST_TEST(r.spline.velocity(T).norm() < 1e-9);
    BOOST_TEST(r.spline.acceleration(T).norm() < 1e-9);
    BOOST_TEST(r.goalError < opt.params().goalTolerance);
    BOOST_TEST(r.cost < r.initialCost);

    // A requested end velocity is met in direction; its size only shrinks by the last re-timing.
    p.distance = nullptr;
    p.people.clear();
    p.endVel = Vec3(0.0, -0.5, 0.0);
    const OptimizationResult moving = opt.plan(p);
    const Vec3 vT = moving.spline.velocity(moving.spline.duration());
    BOOST_TEST(vT.normalized().dot(-Vec3::UnitY()) > 1.0 - 1e-9);
    BOOST_TEST(vT.norm() <= 0.5 + 1e-9);
    BOOST_TEST(vT.norm() > 0.25);
    BOOST_TEST(moving.spline.acceleration(moving.spline.duration()).norm() < 1e-9);
}

BOOST_AUTO_TEST_CASE(bounded_distance_keeps_curves_inside_the_planning_volume)
{
    // The distance field reads "far from everything" outside the map, so an obstacle above a
    // low path pushed the curve down and out of the planning volume (into the floor). Bounded by
    // the volume (margin = the hard margin) the curve stays inside or the plan fails.
    const hire::Box3 bounds(Vec3(-1, -3, 0.45), Vec3(7, 3, 2.35));
    const double margin = 0.4;
    const DistanceFunction sphere = sphereField(Vec3(3.0, 0.0, 1.3), 0.6);
    const DistanceFunction bounded = boundedDistanceFunction(sphere, bounds, margin);
    // Far from the faces it is the field; near the floor the floor; below it less than the margin.
    BOOST_TEST(bounded(Vec3(3, 0, 1.95), nullptr) == sphere(Vec3(3, 0, 1.95), nullptr));
    Vec3 g;
    BOOST_TEST(bounded(Vec3(0, 0, 0.5), &g) == 0.05 + margin, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.isApprox(Vec3::UnitZ()));
    BOOST_TEST(bounded(Vec3(0, 0, 0.3), nullptr) < margin);
    BOOST_TEST(bounded(Vec3(0, 2.9, 1.0), &g) == 0.1 + margin, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.isApprox(-Vec3::UnitY()));
    BOOST_CHECK_THROW(boundedDistanceFunction(sphere, hire::Box3(), margin), InvalidInput);
    BOOST_CHECK_THROW(boundedDistanceFunction(sphere, bounds, -0.1), InvalidInput);
    BOOST_CHECK_THROW(boundedDistanceFunction(nullptr, bounds, margin), InvalidInput);

    OptimizerParams params = testParams();
    params.staticHardMargin = margin;
    TrajectoryOptimizer opt(params);
    TrajectoryProblem p;
    p.waypoints = {{0, 0, 0.5}, {6, 0, 0.5}};
    const auto lowest = [](const UniformBSpline &s)
    {
        double z = std::numeric_limits<double>::infinity();
        for (double t = 0.0; t <= s.duration(); t += 0.01)
            z = std::min(z, s.position(t).z());
        return z;
    };
    p.distance = sphere;  // control: the field alone lets the curve leave through the floor
    const OptimizationResult free = opt.plan(p);
    BOOST_TEST_MESSAGE("unbounded: lowest z " << lowest(free.spline) << " " << free.reason);
    BOOST_TEST(lowest(free.spline) < bounds.min().z() - 0.05);
    p.distance = bounded;
    const OptimizationResult kept = opt.plan(p);
    BOOST_TEST_MESSAGE("bounded: lowest z " << lowest(kept.spline) << " " << kept.reason);
    if (kept.success)
        BOOST_TEST(lowest(kept.spline) >= bounds.min().z() - 1e-6);
    else
        BOOST_TEST(kept.reason.find("static") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(fails_when_person_stands_on_goal)
{
    TrajectoryOptimizer opt(testParams());
    TrajectoryProblem p;
    p.waypoints = {{0, 0, 1}, {1.5, 0.5, 1}, {3, 0, 1}};
    p.people = {person(Vec3(3.0, 0.0, 0.9), Vec3::Zero(), 9)};
    const OptimizationResult r = opt.plan(p);
    BOOST_TEST_MESSAGE("blocked goal: " << r.reason);
    BOOST_TEST(!r.success);
    BOOST_TEST(!r.reason.empty());
    BOOST_TEST((r.reason.find("person") != std::string::npos ||
                r.reason.find("goal") != std::string::npos));
    // re-selection: another goal away from the person is fine
    p.waypoints.back() = Vec3(1.5, 2.0, 1.0);
    BOOST_TEST(opt.plan(p).success);
}

BOOST_AUTO_TEST_CASE(map_distance_is_continuous_with_consistent_gradient)
{
    hire::MapParams mp;
    mp.bounds = hire::Box3(Vec3(-1, -2, 0), Vec3(7, 2, 2.5));
    hire::OccupancyMap map(mp);
    map.setBox(mp.bounds, hire::VoxelState::Free);
    const hire::Box3 obstacle(Vec3(2.6, -0.4, 0.0), Vec3(3.4, 0.5, 2.0));
    map.setBox(obstacle, hire::VoxelState::Occupied);
    const DistanceFunction f = mapDistanceFunction(map);
    const double h = 1e-6;
    for (double x = 1.0; x < 2.5; x += 0.0137)
    {
        const Vec3 p(x, 0.23, 1.01);
        Vec3 g;
        const double d = f(p, &g);
        const double truth = obstacle.exteriorDistance(p);
        BOOST_TEST(std::abs(d - truth) < mp.resolution);
        const double fd = (f(p + Vec3(h, 0, 0), nullptr) - f(p - Vec3(h, 0, 0), nullptr)) / (2 * h);
        BOOST_TEST(std::abs(fd - g.x()) < 1e-4);
    }
    // a roadmap path around the obstacle (nodes 0.35 m from it): the fitted spline cuts the
    // corners into the clearance margin, the optimiser restores it
    TrajectoryProblem p;
    p.waypoints = {{0, 0, 1}, {2.4, 0.85, 1}, {3.6, 0.85, 1}, {6, 0, 1}};
    p.distance = f;
    const auto minTrueClearance = [&obstacle](const UniformBSpline &s)
    {
        double m = 1e9;
        for (double t = 0.0; t <= s.duration(); t += 0.01)
            m = std::min(m, obstacle.exteriorDistance(s.position(t)));
        return m;
    };
    const UniformBSpline initial =
        UniformBSpline::fit(p.waypoints, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.25, 1.0, 1.0);
    const OptimizationResult r = TrajectoryOptimizer(testParams()).plan(p);
    BOOST_TEST_MESSAGE("map: " << r.reason << " iters " << r.iterations << " initial clearance "
                               << minTrueClearance(initial));
    BOOST_TEST(r.success);
    const double minTrue = minTrueClearance(r.spline);
    BOOST_TEST(minTrueClearance(initial) < 0.4);
    BOOST_TEST(minTrue > minTrueClearance(initial) + 0.05);
    BOOST_TEST(minTrue > 0.4);
}

BOOST_AUTO_TEST_CASE(people_check_on_remaining_trajectory)
{
    PeopleCheckParams cp;
    cp.margin = 0.0;  // the first overlap, not the first approach closer than a margin
    const UniformBSpline s = UniformBSpline::fit({{0, 0, 1}, {6, 0, 1}}, Vec3(1, 0, 0),
                                                 Vec3::Zero(), Vec3::Zero(), 0.25, 1.0, 1.0);
    const DynamicObstacles standing{person(Vec3(1.0, 0.0, 0.9), Vec3::Zero(), 3)};
    PeopleConflict c;
    double gap = 0.0;
    BOOST_TEST(!checkAgainstPeople(s, 0.0, standing, cp, 0.0, &c, &gap));
    BOOST_TEST(c.obstacleId == 3);
    BOOST_TEST(gap < 0.0);
    // first overlap when the robot front (x + 0.25) reaches the person back (1 - 0.25)
    BOOST_TEST(std::abs(s.position(c.time).x() - 0.5) < 0.06);
    BOOST_TEST(checkAgainstPeople(s, 0.0, standing, cp, c.time + 1.5));  // already passed
    BOOST_TEST(checkAgainstPeople(s, 0.0, DynamicObstacles{}, cp));
    // a person who will walk onto the path after the horizon: seen only when held
    const DynamicObstacles later{person(Vec3(4.0, -2.0, 0.9), Vec3(0, 0.5, 0))};
    cp.prediction.horizon = 2.0;
    cp.prediction.holdBeyondHorizon = false;
    BOOST_TEST(checkAgainstPeople(s, 0.0, later, cp));
    cp.prediction.horizon = 10.0;
    BOOST_TEST(!checkAgainstPeople(s, 0.0, later, cp));
}

BOOST_AUTO_TEST_CASE(time_budget_and_determinism)
{
    TrajectoryProblem p;
    p.waypoints = {{0, 0, 1}, {2, 1, 1}, {4, 0, 1}, {6, 1, 1}};
    p.distance = sphereField(Vec3(3.0, 0.6, 1.0), 0.5);
    p.people = {person(Vec3(5.0, -1.0, 0.9), Vec3(0, 0.5, 0))};
    OptimizerParams params = testParams();
    TrajectoryOptimizer opt(params);
    const OptimizationResult a = opt.plan(p), b = opt.plan(p);
    BOOST_TEST(!a.budgetExceeded);
    BOOST_TEST(a.iterations == b.iterations);
    BOOST_TEST((a.spline.controlPoints() - b.spline.controlPoints()).norm() == 0.0);
    params.timeBudgetMs = 1e-6;
    opt.setParams(params);
    const OptimizationResult c = opt.plan(p);
    BOOST_TEST(c.budgetExceeded);
    BOOST_TEST(c.evaluations == 1);
}

BOOST_AUTO_TEST_CASE(bad_input_throws_and_leaves_optimizer_unchanged)
{
    TrajectoryOptimizer opt;
    TrajectoryProblem p = straightProblem();
    p.waypoints.push_back(Vec3(kNaN, 0, 1));
    BOOST_CHECK_THROW(opt.plan(p), InvalidInput);
    p.waypoints = {{0, 0, 1}};
    BOOST_CHECK_THROW(opt.plan(p), InvalidInput);
    p = straightProblem();
    p.people = {person(Vec3(kNaN, 0, 0), Vec3::Zero())};
    BOOST_CHECK_THROW(opt.plan(p), InvalidInput);
    p.people = {};
    p.startVel = Vec3(0, kNaN, 0);
    BOOST_CHECK_THROW(opt.plan(p), InvalidInput);

    for (int k = 0; k < 5; ++k)
    {
        OptimizerParams bad;
        if (k == 0)
            bad.maxVel = 0.0;
        if (k == 1)
            bad.maxAcc = -1.0;
        if (k == 2)
            bad.weightStatic = -1.0;
        if (k == 3)
            bad.dynamicThreshold = kNaN;
        if (k == 4)
            bad.people.robotHalfExtents.x() = 0.0;
        BOOST_CHECK_THROW(opt.setParams(bad), InvalidInput);
        BOOST_CHECK_THROW(TrajectoryOptimizer{bad}, InvalidInput);
    }
    BOOST_TEST(opt.params().maxVel == 1.0);
    BOOST_TEST(opt.params().weightStatic == OptimizerParams().weightStatic);
    PeopleCheckParams cp;
    cp.checkInterval = 0.0;
    const UniformBSpline s(Eigen::Matrix3Xd::Zero(3, 4), 0.2);
    BOOST_CHECK_THROW(checkAgainstPeople(s, 0.0, {}, cp), InvalidInput);
}
