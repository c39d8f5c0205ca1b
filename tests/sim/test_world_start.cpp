#define BOOST_TEST_MODULE WorldStart
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "hire/sim/WorldLoader.h"
#include "hire/sim/YamlWorld.h"

using hire::Vec3;
using hire::sim::World;
using hire::sim::WorldOptions;

namespace
{
    /// A 6 x 6 x 2.5 room with a 1 x 1 x 2 box at (3, 3) standing on the floor.
    World room()
    {
        return hire::sim::parseYamlWorld(
            "bounds: {min: [0, 0, 0], max: [6, 6, 2.5]}\n"
            "boxes: [{name: block, center: [3, 3, 1], size: [1, 1, 2]}]\n",
            "room.yaml");
    }

    const Vec3 kHalf(0.25, 0.25, 0.15);  // paper Table I robot box 0.5 x 0.5 x 0.3
}  // namespace

BOOST_AUTO_TEST_CASE(free_start_is_kept)
{
    World w = room();
    WorldOptions opt;
    opt.start = Vec3(1, 1, 1);
    w.startNote = "stale";
    hire::sim::placeStart(w, opt);
    BOOST_TEST((w.start - Vec3(1, 1, 1)).norm() == 0.0);
    BOOST_TEST(w.startNote.empty());
}

BOOST_AUTO_TEST_CASE(start_inside_a_box_moves_to_the_nearest_free_point)
{
    World w = room();
    WorldOptions opt;
    opt.start = Vec3(3, 3, 1);  // the box's centre
    hire::sim::placeStart(w, opt);
    // The nearest free grid point: 0.8 m sideways (box face at 0.5, robot half width 0.25,
    // 0.1 m grid), closer than over the top (2.0 + 0.15 - 1.0 = 1.15 m).
    BOOST_TEST(std::abs((w.start - Vec3(3, 3, 1)).norm() - 0.8) < 1e-9,
               "start " << w.start.transpose());
    BOOST_TEST(std::abs(w.start.z() - 1.0) < 1e-9);
    BOOST_TEST(!w.collidesStatic(w.start, kHalf, 0.0));
    BOOST_TEST(w.startNote.find("intersects static geometry") != std::string::npos, w.startNote);
    BOOST_TEST(w.startNote.find("moved 0.80 m") != std::string::npos, w.startNote);
}

BOOST_AUTO_TEST_CASE(start_outside_bounds_and_under_the_floor)
{
    World w = room();
    WorldOptions opt;
    opt.start = Vec3(-0.5, 1, 1);
    hire::sim::placeStart(w, opt);
    BOOST_TEST(w.bounds.contains(w.start));
    BOOST_TEST(std::abs(w.start.x() - 0.3) < 1e-9);  // first grid point with the box inside
    BOOST_TEST(w.startNote.find("leaves the bounds") != std::string::npos, w.startNote);
    World low = room();
    opt.start = Vec3(1, 1, 0.05);  // the robot box would dip below the floor
    hire::sim::placeStart(low, opt);
    BOOST_TEST(low.start.z() >= 0.15 - 1e-9);
    BOOST_TEST(!low.startNote.empty());
}

BOOST_AUTO_TEST_CASE(takeoff_height_and_override_through_loadWorld)
{
    WorldOptions opt;
    opt.takeoffHeight = 1.6;
    const World a = hire::sim::loadWorld("corridor", opt);
    BOOST_TEST(a.start.z() == 1.6);
    opt.start = Vec3(20, 0, 1.2);
    const World b = hire::sim::loadWorld("corridor", opt);
    BOOST_TEST(!b.collidesStatic(b.start, kHalf, 0.0));
    BOOST_TEST((b.start - Vec3(20, 0, 1.2)).norm() <= 1.5);  // at most around a box
}

BOOST_AUTO_TEST_CASE(no_free_point_throws_and_leaves_world_unchanged)
{
    World w = hire::sim::parseYamlWorld(
        "bounds: {min: [0, 0, 0], max: [6, 6, 2.5]}\n"
        "boxes: [{name: solid, center: [3, 3, 1.25], size: [6, 6, 2.5]}]\n",
        "solid.yaml");
    const Vec3 before = w.start;
    WorldOptions opt;
    opt.startSearchRadius = 1.0;
    BOOST_CHECK_THROW(hire::sim::placeStart(w, opt), hire::InvalidInput);
    BOOST_TEST((w.start - before).norm() == 0.0);
    opt.startSearchStep = 0.0;
    BOOST_CHECK_THROW(hire::sim::placeStart(w, opt), hire::InvalidInput);
    WorldOptions nan;
    nan.start = Vec3(std::nan(""), 0, 1);
    BOOST_CHECK_THROW(hire::sim::placeStart(w, nan), hire::InvalidInput);
}
