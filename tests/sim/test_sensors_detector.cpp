#define BOOST_TEST_MODULE SensorsDetector
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "hire/map/DepthImage.h"
#include "hire/sim/PeopleDetector.h"
#include "hire/sim/World.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    Person walker(const Vec3 &a, const Vec3 &b, double speed = 0.5)
    {
        Person p;
        p.waypoints = {a, b};
        p.speed = speed;
        return p;
    }

    /// People placed around a camera at (0, 0, 1) looking along +x.
    World crowd()
    {
        World w;
        w.people = {
            walker(Vec3(3, -1, 0), Vec3(3, 1, 0)),   // 0: ahead, walking across the view
            walker(Vec3(-3, 0, 0), Vec3(-3, 1, 0)),  // 1: behind
            walker(Vec3(6, 0, 0), Vec3(7, 0, 0)),    // 2: beyond 5 m
            walker(Vec3(2, 3, 0), Vec3(2, 4, 0)),    // 3: outside the 43 deg half-angle
            walker(Vec3(4, 1, 0), Vec3(4, 1, 0)),    // 4: ahead, standing
        };
        return w;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(reports_people_in_view_and_range_only)
{
    PeopleDetector det;
    const World w = crowd();
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), 0.0);
    const DynamicObstacles out = det.detect(w, 2.0, T);
    BOOST_TEST_REQUIRE(out.size() == 2u);
    BOOST_TEST(out[0].id == 0);
    BOOST_TEST(out[0].position.isApprox(Vec3(3, 0, 0.9)));  // 1 m along its path at t = 2
    BOOST_TEST(out[0].velocity.isApprox(Vec3(0, 0.5, 0)));
    BOOST_TEST(out[0].size.isApprox(Vec3(0.5, 0.5, 1.8)));
    BOOST_TEST(out[0].stamp == 2.0);
    BOOST_TEST(out[1].id == 4);
    BOOST_TEST(out[1].velocity.norm() == 0.0);

    // Turning the camera round sees the one behind (3 m away, 1 m to its left at t = 2).
    const DynamicObstacles back = det.detect(w, 2.0, bodyPose(Vec3(0, 0, 1), M_PI));
    BOOST_TEST_REQUIRE(back.size() == 1u);
    BOOST_TEST(back[0].id == 1);
    BOOST_TEST(det.inView(Vec3(2, 1.8, 1), T));
    BOOST_TEST(!det.inView(Vec3(2, 1.9, 1), T));  // tan(43 deg) * 2 = 1.865
    BOOST_TEST(!det.inView(Vec3(2, 0, 2.2), T));  // tan(28.5 deg) * 2 = 1.086 above the axis
}

BOOST_AUTO_TEST_CASE(a_person_close_below_the_camera_is_seen_by_the_head)
{
    // Camera at 2.2 m, person 1.5 m ahead: its centre (0.9 m) is 41 deg below the axis, outside
    // the 28.5 deg half field of view, its head (1.62 m) is inside.
    World w;
    w.people = {walker(Vec3(1.5, 0, 0), Vec3(1.5, 0, 0))};
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 2.2), 0.0);
    PeopleDetector det;
    BOOST_TEST(det.detect(w, 1.0, T).size() == 1u);
    PeopleDetectorParams centreOnly;
    centreOnly.bodyFractions = Vec3(0.5, 0.5, 0.5);
    PeopleDetector centre(centreOnly);
    BOOST_TEST(centre.detect(w, 1.0, T).empty());
    centreOnly.bodyFractions = Vec3(0.5, 1.5, 0.5);
    BOOST_CHECK_THROW(PeopleDetector{centreOnly}, InvalidInput);
}

BOOST_AUTO_TEST_CASE(static_geometry_occludes_unless_disabled)
{
    World w = crowd();
    OrientedBox wall;
    wall.center = Vec3(2, 0, 1);
    wall.size = Vec3(0.1, 0.6, 2);  // hides person 0 at t = 2, not person 4 at y = 1
    w.boxes = {wall};
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), 0.0);
    PeopleDetector on;
    const DynamicObstacles seen = on.detect(w, 2.0, T);
    BOOST_TEST_REQUIRE(seen.size() == 1u);
    BOOST_TEST(seen[0].id == 4);
    PeopleDetectorParams p;
    p.occlusion = false;
    PeopleDetector off(p);
    BOOST_TEST(off.detect(w, 2.0, T).size() == 2u);
}

BOOST_AUTO_TEST_CASE(latency_stamps_and_positions)
{
    PeopleDetectorParams p;
    p.latency = 0.4;
    PeopleDetector det(p);
    const World w = crowd();
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), 0.0);
    BOOST_TEST(det.detect(w, 0.3, T).empty());  // no measurement yet
    const DynamicObstacles out = det.detect(w, 2.4, T);
    BOOST_TEST_REQUIRE(out.size() == 2u);
    BOOST_TEST(out[0].stamp == 2.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(out[0].position.isApprox(w.people[0].positionAt(2.0)));
    // Predicting forward from the stamp recovers the true position now.
    BOOST_TEST(out[0].predict(2.4).isApprox(w.people[0].positionAt(2.4)));
}

BOOST_AUTO_TEST_CASE(noise_is_seeded)
{
    PeopleDetectorParams p;
    p.positionNoiseStd = 0.1;
    p.velocityNoiseStd = 0.05;
    p.seed = 9;
    PeopleDetector a(p), b(p);
    p.seed = 10;
    PeopleDetector c(p);
    const World w = crowd();
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), 0.0);
    const auto da = a.detect(w, 2.0, T), db = b.detect(w, 2.0, T), dc = c.detect(w, 2.0, T);
    BOOST_TEST_REQUIRE(da.size() == 2u);
    BOOST_TEST(da[0].position == db[0].position);
    BOOST_TEST(da[0].velocity == db[0].velocity);
    BOOST_TEST(da[0].position != dc[0].position);
    // Over many frames the error has the configured spread.
    double sq = 0;
    int n = 0;
    for (int k = 0; k < 2000; ++k)
        for (const auto &o : a.detect(w, 2.0, T))
        {
            sq += (o.position - w.people[std::size_t(o.id)].positionAt(2.0)).squaredNorm();
            n += 3;
        }
    BOOST_TEST(std::sqrt(sq / n) == 0.1, boost::test_tools::tolerance(0.05));
}

BOOST_AUTO_TEST_CASE(bad_input_throws)
{
    PeopleDetectorParams p;
    p.range = 0;
    BOOST_CHECK_THROW(PeopleDetector{p}, InvalidInput);
    p = PeopleDetectorParams();
    p.latency = -1;
    BOOST_CHECK_THROW(PeopleDetector{p}, InvalidInput);
    p = PeopleDetectorParams();
    p.positionNoiseStd = std::nan("");
    BOOST_CHECK_THROW(PeopleDetector{p}, InvalidInput);
    PeopleDetector det;
    BOOST_CHECK_THROW(det.detect(crowd(), std::nan(""), bodyPose(Vec3::Zero(), 0)), InvalidInput);
}
