#define BOOST_TEST_MODULE WorldSdf
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <octomap/OcTree.h>

#include "hire/sim/SdfLoader.h"
#include "hire/sim/WorldLoader.h"
#include "sim/SimTestUtil.h"

namespace fs = std::filesystem;
using hire::Vec3;
using hire::sim::World;
using hire::test::errorOf;

namespace
{
    /// Path of a shared world, or empty (with a message) when the folder is absent.
    std::string shared(const std::string &relative)
    {
        const fs::path p = fs::path(HIRE_SHARED_WORLDS) / relative;
        if (!fs::exists(p))
        {
            BOOST_TEST_MESSAGE("skipped: shared world " << p << " not found (HIRE_SHARED_WORLDS)");
            return "";
        }
        return p.string();
    }

    std::string writeTemp(const std::string &name, const std::string &text)
    {
        const fs::path dir = fs::temp_directory_path() / "hire_test_world_sdf";
        fs::create_directories(dir);
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p.string();
    }

    const hire::sim::OrientedBox *findBox(const World &w, const std::string &prefix)
    {
        for (const auto &b : w.boxes)
            if (b.name.rfind(prefix, 0) == 0)
                return &b;
        return nullptr;
    }

    const std::string kHeader = "<?xml version='1.0'?><sdf version='1.7'><world name='t'>";
    const std::string kFooter = "</world></sdf>";
    std::string boxModel(const std::string &name, const std::string &geometry)
    {
        return "<model name='" + name +
               "'><static>1</static><link name='l'><collision name='c'><geometry>" + geometry +
               "</geometry></collision></link></model>";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(corridor_dynamic_9_facts)
{
    const std::string path = shared("sdf/corridor_dynamic_9.world");
    if (path.empty())
        return;
    const World w = hire::sim::loadWorld(path);
    BOOST_TEST(w.boxes.size() == 13u);
    BOOST_TEST(w.cylinders.empty());
    BOOST_TEST(w.floor);
    BOOST_TEST((w.bounds.min() - Vec3(-0.575, -2.575, 0)).norm() < 1e-3);
    BOOST_TEST((w.bounds.max() - Vec3(40.575, 2.575, 2.5)).norm() < 1e-3);
    BOOST_REQUIRE(w.people.size() == 9u);
    for (const auto &p : w.people)
    {
        BOOST_TEST(p.speed == 0.5);
        BOOST_TEST((p.size - Vec3(0.5, 0.5, 1.8)).norm() < 1e-12);
        BOOST_TEST(p.waypoints.size() == 2u);
    }
    BOOST_TEST((w.people[0].waypoints[0] - Vec3(1, 1, 0)).norm() < 1e-12);
    BOOST_TEST((w.people[0].waypoints[1] - Vec3(3, 1, 0)).norm() < 1e-12);
    // The UAV starts at the origin, which is free in this world.
    BOOST_TEST((w.start - Vec3(0, 0, 1)).norm() < 1e-12);
    BOOST_TEST(w.startNote.empty());

    // <state> link poses replace model x link: the corridor model is at (8.737, -0.276) and its
    // Wall_0 link at (0, 2.5) in it, but the state puts the link at (20, 2.5) in the world.
    const auto *wall0 = findBox(w, "corridor/Wall_0/");
    BOOST_REQUIRE(wall0);
    BOOST_TEST((wall0->center - Vec3(20, 2.5, 1.25)).norm() < 1e-9);
    BOOST_TEST((wall0->size - Vec3(41.15, 0.15, 2.5)).norm() < 1e-12);
    // End walls are rotated by -1.5708 rad about z.
    const auto *wall4 = findBox(w, "corridor/Wall_4/");
    BOOST_REQUIRE(wall4);
    BOOST_TEST((wall4->center - Vec3(-0.5, 0, 1.25)).norm() < 1e-9);
    BOOST_TEST(std::abs(std::atan2(wall4->rotation(1, 0), wall4->rotation(0, 0)) + 1.5708) < 1e-9);
    // A box whose state entry is commented out keeps model x link x collision.
    const auto *kept = findBox(w, "box_1_1_2_0/");
    BOOST_REQUIRE(kept);
    BOOST_TEST((kept->center - Vec3(23.4315 - 0.85, 3.3 - 1.44, 1.0)).norm() < 1e-9);
    // People are not static geometry: the first person's start point is free.
    BOOST_TEST(!w.isOccupied(Vec3(1, 1, 0.5), 0.0));
    BOOST_TEST(w.isOccupied(Vec3(20, 2.5, 1.0), 0.0));
}

BOOST_AUTO_TEST_CASE(all_shared_sdf_worlds_load)
{
    const struct
    {
        const char *file;
        std::size_t people;
        double sizeX, sizeY;
    } cases[] = {{"sdf/corridor_static.world", 0, 41.15, 5.15},
                 {"sdf/corridor_dynamic_9.world", 9, 41.15, 5.15},
                 {"sdf/floorplan2_static.world", 0, 20.15, 20.15},
                 {"sdf/floorplan2_dynamic_5.world", 5, 20.15, 20.15}};
    for (const auto &c : cases)
    {
        const std::string path = shared(c.file);
        if (path.empty())
            continue;
        BOOST_TEST_CONTEXT(c.file)
        {
            const World w = hire::sim::loadWorld(path);
            BOOST_TEST(!w.boxes.empty());
            BOOST_TEST(w.people.size() == c.people);
            BOOST_TEST(std::abs(w.bounds.sizes().x() - c.sizeX) < 0.05);
            BOOST_TEST(std::abs(w.bounds.sizes().y() - c.sizeY) < 0.05);
            BOOST_TEST(std::abs(w.bounds.max().z() - 2.5) < 1e-9);
            BOOST_TEST(w.bounds.min().z() == 0.0);
            BOOST_TEST(!w.collidesStatic(w.start, Vec3(0.25, 0.25, 0.15), 0.0));
            for (const auto &p : w.people)
                BOOST_TEST(w.bounds.contains(p.positionAt(0.0)));
        }
    }
}

BOOST_AUTO_TEST_CASE(octomap_box_bt_loads)
{
    const std::string path = shared("octomap/box.bt");
    if (path.empty())
        return;
    const World w = hire::sim::loadWorld(path);
    BOOST_REQUIRE(w.groundTruth);
    BOOST_TEST(w.unknownIsObstacle);
    BOOST_TEST(!w.floor);
    BOOST_TEST((w.bounds.min() - Vec3(-11.8, -9.4, -2.5)).norm() < 1e-6);
    BOOST_TEST((w.bounds.max() - Vec3(12.3, 10.0, 3.6)).norm() < 1e-6);
    BOOST_TEST(!w.collidesStatic(w.start, Vec3(0.25, 0.25, 0.15), 0.0));
    hire::sim::WorldOptions opt;
    opt.unknownIsObstacle = false;
    BOOST_TEST(!hire::sim::loadWorld(path, opt).unknownIsObstacle);
}

BOOST_AUTO_TEST_CASE(sdf_cylinders_spheres_and_person_suffix)
{
    const std::string path = writeTemp(
        "shapes.world",
        kHeader +
            boxModel("ground_plane", "<plane><normal>0 0 1</normal><size>10 10</size></plane>") +
            "<model name='pillar'><static>1</static><pose>2 3 0 0 0 0</pose><link name='l'><pose>0 "
            "0 1 0 0 0</pose>"
            "<collision "
            "name='c'><geometry><cylinder><radius>0.3</radius><length>2</length></cylinder>"
            "</geometry></collision></link></model>" +
            boxModel("ball", "<sphere><radius>0.5</radius></sphere>") +
            "<model name='kid_0.3_0.4_1.2'><link name='l'><collision "
            "name='c'><geometry><box><size>0.1 0.1 0.1"
            "</size></box></geometry></collision></link><plugin name='m' "
            "filename='libobstaclePathPlugin.so'>"
            "<velocity>0.8</velocity><path><waypoint>1 2 0</waypoint><waypoint>4 2 0</waypoint>"
            "<waypoint>4 5 0</waypoint></path></plugin></model>" +
            kFooter);
    const World w = hire::sim::loadSdfWorld(path);
    BOOST_REQUIRE(w.cylinders.size() == 1u);
    BOOST_TEST((w.cylinders[0].center - Vec3(2, 3, 1)).norm() < 1e-12);
    BOOST_TEST(w.cylinders[0].radius == 0.3);
    BOOST_TEST(w.cylinders[0].height == 2.0);
    BOOST_REQUIRE(w.boxes.size() == 1u);  // the sphere's bounding box; the plane is skipped
    BOOST_TEST((w.boxes[0].size - Vec3(1, 1, 1)).norm() < 1e-12);
    BOOST_REQUIRE(w.people.size() == 1u);
    BOOST_TEST((w.people[0].size - Vec3(0.3, 0.4, 1.2)).norm() < 1e-12);
    BOOST_TEST(w.people[0].speed == 0.8);
    BOOST_TEST(w.people[0].waypoints.size() == 3u);
    BOOST_TEST((w.bounds.min() - Vec3(-0.5, -0.5, 0)).norm() < 1e-12);
    BOOST_TEST((w.bounds.max() - Vec3(2.3, 3.3, 2.0)).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(bad_world_files)
{
    std::string e = errorOf([] { hire::sim::loadWorld("/nonexistent/dir/nothing.world"); });
    BOOST_TEST(e.find("/nonexistent/dir/nothing.world") != std::string::npos, e);
    BOOST_TEST(e.find("not found") != std::string::npos, e);

    const std::string broken = writeTemp("broken.world", kHeader + "<model name='a'><link");
    e = errorOf([&] { hire::sim::loadWorld(broken); });
    BOOST_TEST(e.find("broken.world") != std::string::npos, e);
    BOOST_TEST(e.find("malformed") != std::string::npos, e);

    const std::string planeOnly = writeTemp(
        "plane_only.world",
        kHeader + boxModel("ground_plane", "<plane><normal>0 0 1</normal></plane>") + kFooter);
    e = errorOf([&] { hire::sim::loadWorld(planeOnly); });
    BOOST_TEST(e.find("no static geometry") != std::string::npos, e);

    const std::string mesh =
        writeTemp("mesh.world",
                  kHeader + boxModel("statue", "<mesh><uri>model://x.dae</uri></mesh>") + kFooter);
    e = errorOf([&] { hire::sim::loadWorld(mesh); });
    BOOST_TEST(e.find("mesh 'model://x.dae' not found") != std::string::npos, e);

    const std::string person =
        "<model name='p'><link name='l'/><plugin name='m' filename='libobstaclePathPlugin.so'>";
    const std::string wall = boxModel("wall", "<box><size>1 1 1</size></box>");
    const std::string noSpeed = writeTemp(
        "no_speed.world", kHeader + wall + person +
                              "<path><waypoint>0 0 0</waypoint></path></plugin></model>" + kFooter);
    e = errorOf([&] { hire::sim::loadWorld(noSpeed); });
    BOOST_TEST(e.find("<velocity>") != std::string::npos, e);

    const std::string badWaypoint = writeTemp(
        "bad_waypoint.world",
        kHeader + wall + person +
            "<velocity>0.5</velocity><path><waypoint>0 zero 0</waypoint></path></plugin></model>" +
            kFooter);
    e = errorOf([&] { hire::sim::loadWorld(badWaypoint); });
    BOOST_TEST(e.find("waypoint") != std::string::npos, e);

    // A size suffix beyond double's range (found by fuzzing: std::stod threw out_of_range).
    const std::string huge = writeTemp(
        "huge_person.world",
        kHeader + wall + "<model name='p_1" + std::string(400, '0') +
            "_1_1'><link name='l'/><plugin name='m' filename='libobstaclePathPlugin.so'>"
            "<velocity>0.5</velocity><path><waypoint>0 0 0</waypoint></path></plugin></model>" +
            kFooter);
    e = errorOf([&] { hire::sim::loadWorld(huge); });
    BOOST_TEST(e.find("unrepresentable size") != std::string::npos, e);

    // A version string SDFormat's version parser throws on (found by fuzzing: std::stoi's
    // invalid_argument escaped Root::Load).
    const std::string badVersion =
        writeTemp("bad_version.world", std::string("<?xml version='1.0'?><sdf version='") +
                                           char(0xD2) + "1.7'><world name='w'></world></sdf>");
    e = errorOf([&] { hire::sim::loadWorld(badVersion); });
    BOOST_TEST(e.find("bad_version.world") != std::string::npos, e);
    BOOST_TEST(e.find("malformed SDF") != std::string::npos, e);

    // A finite but absurd box (found by fuzzing: the scene index cast 1e300 cells to long).
    const std::string vast =
        writeTemp("vast_box.world",
                  kHeader + boxModel("slab", "<box><size>1e300 4 2</size></box>") + kFooter);
    e = errorOf([&] { hire::sim::loadWorld(vast); });
    BOOST_TEST(e.find("vast_box.world") != std::string::npos, e);
    BOOST_TEST(e.find("exceeds the largest world") != std::string::npos, e);

    const std::string garbageBt = writeTemp("garbage.bt", "this is not an octree\n");
    e = errorOf([&] { hire::sim::loadWorld(garbageBt); });
    BOOST_TEST(e.find("garbage.bt") != std::string::npos, e);

    e = errorOf([] { hire::sim::loadWorld("/nonexistent/map.bt"); });
    BOOST_TEST(e.find("/nonexistent/map.bt") != std::string::npos, e);
    octomap::OcTree empty(0.1);
    const std::string emptyBt = writeTemp("empty.bt", "");
    BOOST_REQUIRE(empty.writeBinary(emptyBt));
    e = errorOf([&] { hire::sim::loadWorld(emptyBt); });
    BOOST_TEST(e.find("empty") != std::string::npos, e);

    e = errorOf([] { hire::sim::loadWorld("castle"); });
    BOOST_TEST(e.find("unknown built-in world 'castle'") != std::string::npos, e);

    const std::string text = writeTemp("notes.txt", "hello");
    e = errorOf([&] { hire::sim::loadWorld(text); });
    BOOST_TEST(e.find("unsupported file type") != std::string::npos, e);

    hire::sim::WorldOptions bad;
    bad.takeoffHeight = std::nan("");
    e = errorOf([&] { hire::sim::loadWorld("corridor", bad); });
    BOOST_TEST(e.find("takeoffHeight") != std::string::npos, e);
}
