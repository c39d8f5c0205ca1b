#define BOOST_TEST_MODULE SensorsWorld
#include <boost/test/unit_test.hpp>

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "hire/sim/GeometryQueries.h"
#include "hire/sim/StaticScene.h"
#include "hire/sim/World.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();

    OrientedBox box(const std::string &name, const Vec3 &c, const Vec3 &size, double yaw = 0.0,
                    double pitch = 0.0)
    {
        OrientedBox b;
        b.name = name;
        b.center = c;
        b.size = size;
        b.rotation =
            (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()))
                .toRotationMatrix();
        return b;
    }

    WorldEvent event(double t, WorldEvent::Kind kind, const std::string &target,
                     const OrientedBox &b = OrientedBox())
    {
        WorldEvent e;
        e.time = t;
        e.kind = kind;
        e.target = target;
        e.box = b;
        return e;
    }

    /// A cluttered random world: boxes (some tilted), cylinders, floor.
    World randomWorld(std::uint64_t seed, int boxes)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> xy(0, 30), z(0, 3), sz(0.2, 3), ang(-M_PI, M_PI);
        World w;
        for (int i = 0; i < boxes; ++i)
            w.boxes.push_back(box("b" + std::to_string(i), Vec3(xy(rng), xy(rng), z(rng)),
                                  Vec3(sz(rng), sz(rng), sz(rng)), ang(rng),
                                  i % 4 == 0 ? ang(rng) : 0.0));
        for (int i = 0; i < boxes / 5; ++i)
        {
            Cylinder c;
            c.center = Vec3(xy(rng), xy(rng), z(rng));
            c.radius = 0.5 * sz(rng);
            c.height = sz(rng);
            w.cylinders.push_back(c);
        }
        w.events.push_back(event(5.0, WorldEvent::Kind::Remove, "b3"));
        w.events.push_back(
            event(2.0, WorldEvent::Kind::Move, "b1", box("", Vec3(10, 10, 1), Vec3(2, 2, 2))));
        return w;
    }

    double bruteRay(const World &w, const Vec3 &o, const Vec3 &d, double maxRange, double t)
    {
        double best = kInf, s;
        for (const auto &b : w.boxesAt(t))
            if (geom::rayObb(o, d, geom::Obb::fromOriented(b, "b"), s))
                best = std::min(best, s);
        for (const auto &c : w.cylinders)
            if (geom::rayCylinder(o, d, geom::UprightCylinder::fromCylinder(c, "c"), s))
                best = std::min(best, s);
        if (w.floor && geom::rayFloor(o, d, s))
            best = std::min(best, s);
        return best <= maxRange ? best : kInf;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(events_apply_in_time_order)
{
    World w;
    w.boxes = {box("table", Vec3(1, 0, 0.5), Vec3(1, 1, 1)),
               box("shelf", Vec3(5, 0, 1), Vec3(1, 2, 2))};
    // Listed out of order: the Move at t = 3 comes after the Add at t = 1.
    w.events.push_back(
        event(3.0, WorldEvent::Kind::Move, "table", box("", Vec3(2, 2, 0.5), Vec3(2, 1, 1))));
    w.events.push_back(
        event(1.0, WorldEvent::Kind::Add, "", box("crate", Vec3(8, 0, 0.4), Vec3(1, 1, 0.8))));
    w.events.push_back(event(4.0, WorldEvent::Kind::Remove, "shelf"));
    BOOST_TEST(w.boxesAt(0.0).size() == 2u);
    BOOST_TEST(w.boxesAt(0.999).size() == 2u);
    BOOST_TEST(w.boxesAt(1.0).size() == 3u);  // time <= t applies
    BOOST_TEST(w.boxesAt(3.0)[0].center.isApprox(Vec3(2, 2, 0.5)));
    BOOST_TEST(w.boxesAt(3.0)[0].name == "table");
    BOOST_TEST(w.boxesAt(3.0)[0].size.isApprox(Vec3(2, 1, 1)));
    const auto late = w.boxesAt(10.0);
    BOOST_TEST_REQUIRE(late.size() == 2u);
    BOOST_TEST(late[0].name == "table");
    BOOST_TEST(late[1].name == "crate");

    // Queries see the epochs: the shelf blocks the ray until it is removed at t = 4.
    w.floor = false;
    BOOST_TEST(w.raycast(Vec3(3, 0, 1), Vec3::UnitX(), 20, 3.9, false) == 1.5);
    BOOST_TEST(w.raycast(Vec3(3, 0, 1), Vec3::UnitX(), 20, 4.0, false) == kInf);
    BOOST_TEST(w.isOccupied(Vec3(1, 0, 0.5), 2.9));
    BOOST_TEST(!w.isOccupied(Vec3(1, 0, 0.5), 3.0));
    BOOST_TEST(w.collidesStatic(Vec3(8, 0, 0.5), Vec3::Constant(0.1), 1.0));
    BOOST_TEST(!w.collidesStatic(Vec3(8, 0, 0.5), Vec3::Constant(0.1), 0.5));

    World bad = w;
    bad.events.push_back(event(6.0, WorldEvent::Kind::Remove, "shelf"));  // already removed
    BOOST_CHECK_THROW(bad.prepare(), InvalidInput);
    BOOST_CHECK_THROW(bad.boxesAt(0.0), InvalidInput);
    BOOST_CHECK_THROW(w.boxesAt(std::nan("")), InvalidInput);
}

BOOST_AUTO_TEST_CASE(point_box_and_ray_queries_on_hand_cases)
{
    World w;
    w.boxes = {box("wall", Vec3(5, 0, 1), Vec3(0.2, 4, 2), M_PI / 4)};
    Cylinder c;
    c.center = Vec3(0, 5, 1);
    c.radius = 0.5;
    c.height = 2.0;
    w.cylinders = {c};
    Person p;
    p.waypoints = {Vec3(2, 0, 0)};
    w.people = {p};

    BOOST_TEST(w.isOccupied(Vec3(5, 0, 1), 0));
    BOOST_TEST(w.isOccupied(Vec3(0, 5.49, 1.99), 0));
    BOOST_TEST(!w.isOccupied(Vec3(0, 5.51, 1), 0));
    BOOST_TEST(w.isOccupied(Vec3(20, 20, -0.01), 0));  // the floor
    BOOST_TEST(!w.isOccupied(Vec3(20, 20, 0.01), 0));

    // The person at x = 2 (box x in [1.75, 2.25]) is hit only when people are included.
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, true) == 1.75);
    // The 0.2 m thick wall rotated 45 deg: its near face is the plane (p - c).n = -0.1.
    const double expect = 5.0 - 0.1 * std::sqrt(2.0);
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == expect,
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3(3, 0, 0), 10, 0, false) == expect,
               boost::test_tools::tolerance(1e-12));  // direction is normalised
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 3, 0, false) == kInf);
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3(0, 0, -1), 10, 0, false) == 1.0);
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3(0, 1, 0), 10, 0, false) == 4.5);
    BOOST_CHECK_THROW(w.raycast(Vec3(0, 0, 1), Vec3::Zero(), 10, 0, false), InvalidInput);
    BOOST_CHECK_THROW(w.raycast(Vec3(0, 0, std::nan("")), Vec3::UnitX(), 10, 0, false),
                      InvalidInput);

    const Vec3 half(0.25, 0.25, 0.15);
    BOOST_TEST(!w.collidesStatic(Vec3(0, 0, 1), half, 0));
    BOOST_TEST(w.collidesStatic(Vec3(0, 0, 0.1), half, 0));    // into the floor
    BOOST_TEST(!w.collidesStatic(Vec3(0, 0, 0.15), half, 0));  // resting on it
    BOOST_TEST(w.collidesStatic(Vec3(0, 4.3, 1), half, 0));
    BOOST_TEST(w.distanceStatic(Vec3(0, 0, 1.5), half, 0, 10) == 1.35,
               boost::test_tools::tolerance(1e-12));  // floor
    BOOST_TEST(w.distanceStatic(Vec3(0, 3.5, 1.5), half, 0, 10) == 0.75,
               boost::test_tools::tolerance(1e-12));  // cylinder side at y = 4.5
    BOOST_TEST(w.distanceStatic(Vec3(0, 3.5, 1.5), half, 0, 0.5) == kInf);
    BOOST_CHECK_THROW(w.collidesStatic(Vec3(0, 0, 1), Vec3(-1, 0, 0), 0), InvalidInput);
}

BOOST_AUTO_TEST_CASE(accelerated_queries_equal_brute_force)
{
    World w = randomWorld(11, 300);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> xy(-2, 32), z(-0.5, 4), dir(-1, 1), tm(0, 8);
    int hits = 0, collisions = 0, occupied = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const Vec3 o(xy(rng), xy(rng), z(rng));
        Vec3 d(dir(rng), dir(rng), dir(rng));
        if (i % 10 == 0)
            d = Vec3(0, 0, dir(rng));  // vertical rays
        if (d.norm() < 1e-3)
            continue;
        d.normalize();
        const double t = tm(rng);
        const double range = i % 3 == 0 ? kInf : 8.0;
        const double got = w.raycast(o, d, range, t, false);
        const double want = bruteRay(w, o, d, range, t);
        BOOST_TEST_REQUIRE((got == want || std::abs(got - want) < 1e-9));
        hits += std::isfinite(got) && got > 0.0;

        const Vec3 half(0.25, 0.25, 0.15);
        const Box3 rb(o - half, o + half);
        bool coll = o.z() - half.z() < 0.0;
        double dist = std::max(0.0, o.z() - half.z());
        for (const auto &b : w.boxesAt(t))
        {
            const auto ob = geom::Obb::fromOriented(b, "b");
            coll = coll || geom::overlaps(rb, ob);
            dist = std::min(dist, geom::distance(rb, ob));
        }
        for (const auto &c : w.cylinders)
        {
            const auto oc = geom::UprightCylinder::fromCylinder(c, "c");
            coll = coll || geom::overlaps(rb, oc);
            dist = std::min(dist, geom::distance(rb, oc));
        }
        BOOST_TEST_REQUIRE(w.collidesStatic(o, half, t) == coll);
        collisions += coll;
        BOOST_TEST_REQUIRE(w.distanceStatic(o, half, t, 100.0) == dist,
                           boost::test_tools::tolerance(1e-12));
        const double capped = w.distanceStatic(o, half, t, 0.3);
        BOOST_TEST_REQUIRE((dist <= 0.3 ? capped == dist : capped == kInf));

        bool occ = o.z() <= 0.0;
        for (const auto &b : w.boxesAt(t))
            occ = occ || geom::containsPoint(geom::Obb::fromOriented(b, "b"), o);
        for (const auto &c : w.cylinders)
            occ = occ || geom::containsPoint(geom::UprightCylinder::fromCylinder(c, "c"), o);
        BOOST_TEST_REQUIRE(w.isOccupied(o, t) == occ);
        occupied += occ;
    }
    // The sample exercises every outcome.
    BOOST_TEST(hits > 1000);
    BOOST_TEST(collisions > 300);
    BOOST_TEST(occupied > 100);
    BOOST_TEST(collisions < 2700);
}

BOOST_AUTO_TEST_CASE(cache_follows_copies_replacements_and_prepare)
{
    World w;
    w.floor = false;
    w.boxes = {box("a", Vec3(3, 0, 1), Vec3(1, 1, 1))};
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == 2.5);
    World copy = w;
    copy.boxes[0].center.x() = 6;  // in place on a copy: the copy has its own fresh cache
    BOOST_TEST(copy.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == 5.5);
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == 2.5);
    w.boxes.push_back(box("b", Vec3(1.5, 0, 1), Vec3(1, 1, 1)));  // growth is detected
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == 1.0);
    w.boxes[1].center.x() = 8;  // in place: needs prepare()
    w.prepare();
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == 2.5);

    // A failed prepare leaves the previous structures answering.
    w.boxes[1].size.x() = std::nan("");
    BOOST_CHECK_THROW(w.prepare(), InvalidInput);
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == 2.5);
    w.boxes[1].size.x() = 1;

    SceneParams sp;
    sp.cellSize = 0.01;
    BOOST_CHECK_THROW(w.prepare(sp), InvalidInput);
    sp.cellSize = 0.05;
    sp.maxIndexCells = 4;  // forces coarser cells, same answers
    w.prepare(sp);
    BOOST_TEST(w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 10, 0, false) == 2.5);
}

BOOST_AUTO_TEST_CASE(concurrent_queries_agree)
{
    const World w = randomWorld(5, 200);  // never prepared: the threads race to build it
    std::vector<double> results(8, 0.0);
    std::vector<std::thread> threads;
    for (int k = 0; k < 8; ++k)
        threads.emplace_back(
            [&, k]
            {
                double sum = 0.0;
                for (int i = 0; i < 200; ++i)
                {
                    const double a = 0.03 * i;
                    const double s = w.raycast(Vec3(15, 15, 1), Vec3(std::cos(a), std::sin(a), 0),
                                               50, 3.0, false);
                    sum += std::isfinite(s) ? s : 100.0;
                }
                results[std::size_t(k)] = sum;
            });
    for (auto &t : threads)
        t.join();
    for (double r : results)
        BOOST_TEST(r == results[0]);
}

BOOST_AUTO_TEST_CASE(ground_truth_octree_voxels)
{
    // A 2 m cube of known space: free except an occupied slab at x in [1.5, 1.6).
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            for (int k = 0; k < 20; ++k)
                tree->updateNode(
                    octomap::point3d(0.1f * i + 0.05f, 0.1f * j + 0.05f, 0.1f * k + 0.05f),
                    i == 15);
    World w;
    w.floor = false;
    w.groundTruth = tree;
    w.unknownIsObstacle = true;
    BOOST_TEST(w.raycast(Vec3(0.55, 1.05, 1.05), Vec3::UnitX(), 5, 0, false) == 0.95,
               boost::test_tools::tolerance(1e-9));
    // Leaving the known cube into unknown space is a hit at its face (x = 0)...
    BOOST_TEST(w.raycast(Vec3(0.55, 1.05, 1.05), -Vec3::UnitX(), 5, 0, false) == 0.55,
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST(w.isOccupied(Vec3(1.55, 1, 1), 0));
    BOOST_TEST(!w.isOccupied(Vec3(1.45, 1, 1), 0));
    BOOST_TEST(w.isOccupied(Vec3(-1, 1, 1), 0));  // unknown
    const Vec3 half(0.25, 0.25, 0.15);
    BOOST_TEST(!w.collidesStatic(Vec3(1.0, 1, 1), half, 0));
    BOOST_TEST(w.collidesStatic(Vec3(1.3, 1, 1), half, 0));
    BOOST_TEST(w.distanceStatic(Vec3(1.0, 1, 1), half, 0, 5) == 0.25,
               boost::test_tools::tolerance(1e-9));
    // ... and unknown space counts in distances too: the face x = 0 is 0.35 from the box.
    BOOST_TEST(w.distanceStatic(Vec3(0.6, 1, 1), half, 0, 5) == 0.35,
               boost::test_tools::tolerance(1e-9));

    // ...unless unknown space is free.
    w.unknownIsObstacle = false;
    BOOST_TEST(w.raycast(Vec3(0.55, 1.05, 1.05), -Vec3::UnitX(), 5, 0, false) == kInf);
    BOOST_TEST(w.raycast(Vec3(-3, 1.05, 1.05), Vec3::UnitX(), 5, 0, false) == 4.5,
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST(!w.isOccupied(Vec3(-1, 1, 1), 0));
    BOOST_TEST(w.distanceStatic(Vec3(0.6, 1, 1), half, 0, 5) == 0.65,
               boost::test_tools::tolerance(1e-9));

    // The mirror agrees with the tree voxel by voxel.
    const auto scene = w.sceneAt(0);
    BOOST_TEST_REQUIRE(scene->voxels() != nullptr);
    BOOST_TEST(scene->voxels()->obstacleCount() == 400u);
    SceneParams sp;
    sp.maxVoxelCells = 100;
    BOOST_CHECK_THROW(w.prepare(sp), InvalidInput);
}
