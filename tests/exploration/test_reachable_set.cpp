// Where a person out of view can be (exploration::ReachableSet) and the tracker's use of it: the
// box model when nothing is seen, negative information from the camera otherwise.
#define BOOST_TEST_MODULE ReachableSet
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "hire/exploration/PeopleTracker.h"
#include "hire/exploration/ReachableSet.h"

using namespace hire;
using exploration::ReachableSet;

namespace
{
    const Vec3 kOrigin(2.0, 1.0, 0.9);
    const Vec3 kSpeed(0.7, 0.2, 0.0);  // a 0.5 m/s walker along x, plus 0.2 m/s
    constexpr double kCap = 3.0, kStep = 0.25;
    constexpr int kMaxCells = 100;

    ReachableSet walkerSet()
    {
        return ReachableSet(kOrigin, 0.0, kSpeed, kCap, kStep, kMaxCells);
    }

    /// A camera at the origin of the world's x axis looking along +x (optical z), 86 x 57 deg.
    Eigen::Isometry3d lookingAlongX(const Vec3 &at)
    {
        Eigen::Matrix3d R;
        R.col(0) = Vec3(0, -1, 0);  // optical x: image right
        R.col(1) = Vec3(0, 0, -1);  // optical y: image down
        R.col(2) = Vec3(1, 0, 0);   // optical z: forward
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = R;
        T.translation() = at;
        return T;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(unseen_set_is_the_box_model)
{
    // Nothing seen: the centres' box is origin +/- min(speed * age, cap) on each axis.
    const ReachableSet set = walkerSet();
    for (double t : {0.0, 0.3, 1.0, 2.5, 4.0, 9.0, 20.0})
    {
        const Box3 b = set.centreBounds(t);
        BOOST_REQUIRE(!b.isEmpty());
        const Vec3 g(std::min(kSpeed.x() * t, kCap), std::min(kSpeed.y() * t, kCap), 0.0);
        BOOST_TEST((b.min() - (kOrigin - g)).norm() < 1e-9, "t = " << t);
        BOOST_TEST((b.max() - (kOrigin + g)).norm() < 1e-9, "t = " << t);
    }
    BOOST_TEST(!set.empty(100.0));
}

BOOST_AUTO_TEST_CASE(a_side_seen_empty_stays_clear_and_regrows_at_walking_speed)
{
    ReachableSet set = walkerSet();
    const double t = 3.0;  // box model: x in [-0.1, 4.1]
    // The side beyond x = 2.5 is seen empty at t.
    const double edge = 2.5;
    BOOST_TEST(set.clear(t, [&](const Vec3 &p) { return p.x() > edge; }));
    const double cellX = kSpeed.x() * kStep;
    Box3 b = set.centreBounds(t);
    BOOST_TEST(b.min().x() == kOrigin.x() - kSpeed.x() * t, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(b.max().x() <= edge + 1.5 * cellX + 1e-9);
    BOOST_TEST(b.max().x() >= edge);  // the unseen cells up to the edge stay
    // Seen again and again while the camera looks, the side stays clear.
    for (double s = t + 0.1; s <= t + 1.0 + 1e-9; s += 0.1)
        set.clear(s, [&](const Vec3 &p) { return p.x() > edge; });
    BOOST_TEST(set.centreBounds(t + 1.0).max().x() <= edge + 2.5 * cellX + 1e-9);
    // Once the camera turns away, a person at the edge walks back in at its speed: the set
    // holds every place it can reach (never less), and not much more (one cell's slack).
    const double last = t + 1.0;
    for (double dt : {0.5, 1.0, 2.0})
    {
        b = set.centreBounds(last + dt);
        BOOST_TEST(b.max().x() >= edge + kSpeed.x() * dt, "dt = " << dt);
        BOOST_TEST(b.max().x() <= edge + kSpeed.x() * dt + 3.0 * cellX + 1e-9, "dt = " << dt);
    }
    // Up to the box model's extent, not past it.
    BOOST_TEST(set.centreBounds(30.0).max().x() == kOrigin.x() + kCap,
               boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(a_set_seen_empty_everywhere_is_empty)
{
    ReachableSet set = walkerSet();
    BOOST_TEST(!set.clear(2.0, [](const Vec3 &) { return false; }));  // nothing seen: no change
    BOOST_TEST(!set.empty(2.0));
    BOOST_TEST(set.clear(2.0, [](const Vec3 &) { return true; }));
    BOOST_TEST(set.empty(2.0));
    BOOST_TEST(set.empty(50.0));
    BOOST_TEST(set.centreBounds(3.0).isEmpty());
}

BOOST_AUTO_TEST_CASE(a_person_standing_still_grows_only_by_the_extra_speed_and_bad_input_throws)
{
    // A set with no growth along y (speed 0) is one cell thick there.
    const ReachableSet line(kOrigin, 1.0, Vec3(0.5, 0.0, 0.0), kCap, kStep, kMaxCells);
    const Box3 b = line.centreBounds(3.0);
    BOOST_TEST(b.sizes().y() == 0.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(b.sizes().x() == 2.0, boost::test_tools::tolerance(1e-9));
    // A coarse grid (maxCells) never gives a smaller set than the box model.
    ReachableSet coarse(kOrigin, 0.0, kSpeed, kCap, kStep, 4);
    coarse.clear(2.0, [](const Vec3 &p) { return p.x() > 2.0; });
    BOOST_TEST(coarse.centreBounds(4.0).max().x() >= 2.0 + kSpeed.x() * 2.0 - 1e-9);
    for (double bad : {0.0, -1.0, std::nan("")})
    {
        BOOST_CHECK_THROW(ReachableSet(kOrigin, 0.0, kSpeed, bad, kStep, kMaxCells), InvalidInput);
        BOOST_CHECK_THROW(ReachableSet(kOrigin, 0.0, kSpeed, kCap, bad, kMaxCells), InvalidInput);
    }
    BOOST_CHECK_THROW(ReachableSet(kOrigin, 0.0, Vec3(-0.1, 0, 0), kCap, kStep, kMaxCells),
                      InvalidInput);
    BOOST_CHECK_THROW(ReachableSet(Vec3(std::nan(""), 0, 0), 0.0, kSpeed, kCap, kStep, 1),
                      InvalidInput);
    BOOST_CHECK_THROW(ReachableSet(kOrigin, 0.0, kSpeed, kCap, kStep, 0), InvalidInput);
}

// ---------------------------------------------------------------------------------------------
// The tracker: depth images as negative information.

namespace
{
    DynamicObstacle walker(double stamp)
    {
        DynamicObstacle d;
        d.id = 2;
        d.position = kOrigin;
        d.velocity = Vec3(0.5, 0, 0);
        d.stamp = stamp;
        return d;
    }

    struct Camera
    {
        CameraIntrinsics k = CameraIntrinsics::fromFov(96, 64, 86.0, 57.0);
        DepthImage image{96, 64, 0.0f};  // no return anywhere: free out to the camera range
    };
}  // namespace

namespace
{
    /// The tracker with negative information on (off by default), at the detector's range less
    /// a margin.
    exploration::PeopleTrackerParams observing()
    {
        exploration::PeopleTrackerParams p;
        p.observeRange = 4.5;
        return p;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(tracker_drops_a_person_the_camera_sees_is_nowhere_it_could_be)
{
    exploration::PeopleTracker tracker(observing());
    tracker.update({walker(0.0)}, 0.0);
    tracker.update({}, 1.0);  // out of view: x in [1.3, 2.7], y in [0.8, 1.2]
    BOOST_REQUIRE(tracker.people().size() == 1u);
    Camera cam;
    // Looking the other way changes nothing.
    Eigen::Isometry3d away = lookingAlongX(Vec3(0.5, 1.0, 0.9));
    away.linear() = Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix() * away.linear();
    tracker.observe(cam.image, cam.k, away, 1.0, 5.0);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    BOOST_TEST(tracker.people()[0].boxAt(1.0).sizes().x() == 0.5 + 1.4,
               boost::test_tools::tolerance(1e-9));
    // An image of the wrong size changes nothing either.
    tracker.observe(DepthImage(4, 4, 0.0f), cam.k, lookingAlongX(Vec3(0.5, 1.0, 0.9)), 1.0, 5.0);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    // Looking at all of it, nobody there: the track is gone.
    tracker.observe(cam.image, cam.k, lookingAlongX(Vec3(0.5, 1.0, 0.9)), 1.0, 5.0);
    BOOST_TEST(tracker.people().empty());
    BOOST_TEST(tracker.tracks().empty());
}

BOOST_AUTO_TEST_CASE(tracker_keeps_what_a_wall_hides_and_what_is_out_of_range)
{
    exploration::PeopleTrackerParams p = observing();
    exploration::PeopleTracker tracker(p);
    tracker.update({walker(0.0)}, 0.0);
    tracker.update({}, 2.0);  // x in [0.6, 3.4]
    Camera cam;
    // A wall at x = 1, 2 m ahead of a camera at x = -1: z-depth 2 in every pixel.
    const double wallX = 1.0, cellX = 0.7 * p.reachStep;
    std::fill(cam.image.depth.begin(), cam.image.depth.end(), 2.0f);
    tracker.observe(cam.image, cam.k, lookingAlongX(Vec3(-1.0, 1.0, 0.9)), 2.0, 5.0);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    const Box3 behind = tracker.people()[0].boxAt(2.0);
    BOOST_TEST(behind.min().x() >= wallX - 0.25 - 1.5 * cellX);  // centres behind the wall
    BOOST_TEST(behind.max().x() == 3.4 + 0.25, boost::test_tools::tolerance(1e-9));
    // The box grows back from there, toward the camera too, once it looks away.
    BOOST_TEST(tracker.people()[0].boxAt(4.0).min().x() <= behind.min().x() - 0.7 * 2.0 + 1e-9);

    // Free space, but the far end beyond observeRange of a camera farther back stays.
    exploration::PeopleTracker far(p);
    far.update({walker(0.0)}, 0.0);
    far.update({}, 2.0);
    Camera open;
    far.observe(open.image, open.k, lookingAlongX(Vec3(-1.5, 1.0, 0.9)), 2.0, 5.0);
    BOOST_REQUIRE(far.people().size() == 1u);
    const Box3 b = far.people()[0].boxAt(2.0);
    BOOST_TEST(b.min().x() >= -1.5 + p.observeRange - 0.25 - 1.5 * cellX);
    BOOST_TEST(b.max().x() == 3.4 + 0.25, boost::test_tools::tolerance(1e-9));
    // observe_range 0: boxes only grow.
    p.observeRange = 0.0;
    exploration::PeopleTracker off(p);
    off.update({walker(0.0)}, 0.0);
    off.update({}, 2.0);
    off.observe(open.image, open.k, lookingAlongX(Vec3(0.5, 1.0, 0.9)), 2.0, 5.0);
    BOOST_REQUIRE(off.people().size() == 1u);
    BOOST_TEST(off.people()[0].boxAt(2.0).sizes().x() == 0.5 + 2.8,
               boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(a_turnable_person_grows_both_ways_along_its_walk_instead_of_walking_on)
{
    exploration::PeopleTracker tracker;
    tracker.update({walker(0.0)}, 0.0);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    const DynamicObstacles turnable = tracker.turnable();
    BOOST_REQUIRE(turnable.size() == 1u);
    const DynamicObstacle &p = turnable[0];
    const double growth = tracker.params().staleGrowth;
    // At 2 s: not 1 m further along x, but anywhere within 0.5 m/s (+ staleGrowth) of where it
    // was seen along x, within staleGrowth along y, at its height.
    const Box3 box = p.boxAt(2.0);
    BOOST_TEST(box.center().x() == kOrigin.x(), boost::test_tools::tolerance(1e-9));
    BOOST_TEST(box.sizes().x() == 0.5 + 2.0 * 2.0 * (0.5 + growth),
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST(box.sizes().y() == 0.5 + 2.0 * 2.0 * growth, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(box.sizes().z() == 1.8, boost::test_tools::tolerance(1e-9));
    // The tracker's own view of it is unchanged: walking on at constant velocity.
    BOOST_TEST(tracker.people()[0].boxAt(2.0).center().x() == kOrigin.x() + 1.0,
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST(tracker.people()[0].boxAt(2.0).sizes().x() == 0.5,
               boost::test_tools::tolerance(1e-9));
}
