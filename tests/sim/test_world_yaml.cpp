#define BOOST_TEST_MODULE WorldYaml
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hire/sim/WorldLoader.h"
#include "hire/sim/YamlWorld.h"
#include "sim/SimTestUtil.h"

namespace fs = std::filesystem;
using hire::Vec3;
using hire::sim::World;
using hire::sim::WorldEvent;
using hire::test::errorOf;

namespace
{
    std::string writeTemp(const std::string &name, const std::string &text)
    {
        const fs::path dir = fs::temp_directory_path() / "hire_test_world_yaml";
        fs::create_directories(dir);
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p.string();
    }

    const char *kWorld = R"(# two rooms joined by a door, one walker, a table that is moved
name: two_rooms
bounds: {min: [0, 0, 0], max: [10, 6, 2.5]}
floor: true
start:
  position: [1.5, 1.5]
  yaw: 0.5
boxes:
  - {name: divider_south, center: [5, 1.25, 1.25], size: [0.2, 2.5, 2.5]}
  - {name: divider_north, center: [5, 4.75, 1.25], size: [0.2, 2.5, 2.5]}
  - name: table
    center: [7.5, 3, 0.4]
    size: [1.2, 0.8, 0.8]
    yaw: 0.3
cylinders:
  - {name: pillar, center: [2.5, 4.5, 1.25], radius: 0.3, height: 2.5}
people:
  - name: walker
    waypoints: [[1, 5, 0], [4, 5, 0], [4, 3, 0]]
    speed: 0.8
    size: [0.4, 0.4, 1.7]
  - {waypoints: [[8, 1, 0]]}
events:
  - {time: 30, kind: remove, target: crate}
  - {time: 20, kind: move, target: table, box: {center: [8.5, 4.5, 0.4], size: [1.2, 0.8, 0.8]}}
  - {time: 25, kind: add, box: {name: crate, center: [2, 2, 0.25], size: [0.5, 0.5, 0.5], yaw: 0}}
)";
}  // namespace

BOOST_AUTO_TEST_CASE(hand_written_file)
{
    const World w = hire::sim::loadWorld(writeTemp("two_rooms.yaml", kWorld));
    BOOST_TEST(w.name == "two_rooms");
    BOOST_TEST((w.bounds.min() - Vec3(0, 0, 0)).norm() == 0.0);
    BOOST_TEST((w.bounds.max() - Vec3(10, 6, 2.5)).norm() == 0.0);
    BOOST_TEST((w.start - Vec3(1.5, 1.5, 1.0)).norm() < 1e-12);  // [x, y] takes off at 1 m
    BOOST_TEST(w.startYaw == 0.5);
    BOOST_TEST(w.startNote.empty());
    BOOST_REQUIRE(w.boxes.size() == 3u);
    BOOST_TEST(w.boxes[2].name == "table");
    BOOST_TEST(std::abs(std::atan2(w.boxes[2].rotation(1, 0), w.boxes[2].rotation(0, 0)) - 0.3) <
               1e-12);
    BOOST_REQUIRE(w.cylinders.size() == 1u);
    BOOST_TEST(w.cylinders[0].radius == 0.3);
    BOOST_REQUIRE(w.people.size() == 2u);
    BOOST_TEST(w.people[0].speed == 0.8);
    BOOST_TEST(w.people[0].waypoints.size() == 3u);
    BOOST_TEST((w.people[0].size - Vec3(0.4, 0.4, 1.7)).norm() == 0.0);
    BOOST_TEST(w.people[1].name == "person1");  // defaults: name, speed, size
    BOOST_TEST(w.people[1].speed == 0.5);
    BOOST_TEST((w.people[1].size - Vec3(0.5, 0.5, 1.8)).norm() == 0.0);
    // Events come sorted by time: move (20), add (25), remove (30).
    BOOST_REQUIRE(w.events.size() == 3u);
    BOOST_TEST(int(w.events[0].kind) == int(WorldEvent::Kind::Move));
    BOOST_TEST(w.events[0].box.name == "table");
    BOOST_TEST(int(w.events[1].kind) == int(WorldEvent::Kind::Add));
    BOOST_TEST(int(w.events[2].kind) == int(WorldEvent::Kind::Remove));
    // The scripted changes happen in the geometry.
    BOOST_TEST(w.isOccupied(Vec3(7.5, 3, 0.4), 0.0));
    BOOST_TEST(!w.isOccupied(Vec3(7.5, 3, 0.4), 21.0));
    BOOST_TEST(w.isOccupied(Vec3(8.5, 4.5, 0.4), 21.0));
    BOOST_TEST(w.isOccupied(Vec3(2, 2, 0.25), 26.0));
    BOOST_TEST(!w.isOccupied(Vec3(2, 2, 0.25), 31.0));
    BOOST_TEST(w.isOccupied(Vec3(2.5, 4.5, 2.0), 0.0));  // the pillar
    BOOST_TEST(w.isOccupied(Vec3(5, 1, 2.0), 0.0));      // a divider
    BOOST_TEST(!w.isOccupied(Vec3(5, 3, 1.0), 0.0));     // the door between them
}

BOOST_AUTO_TEST_CASE(round_trip_through_writer)
{
    const World a = hire::sim::loadWorld(writeTemp("round_a.yaml", kWorld));
    const std::string out =
        (fs::temp_directory_path() / "hire_test_world_yaml" / "round_b.yaml").string();
    hire::sim::saveYamlWorld(a, out);
    const World b = hire::sim::loadWorld(out);
    BOOST_TEST(b.name == a.name);
    BOOST_TEST((b.start - a.start).norm() == 0.0);
    BOOST_TEST(b.startYaw == a.startYaw);
    BOOST_TEST(b.floor == a.floor);
    BOOST_REQUIRE(b.boxes.size() == a.boxes.size());
    for (std::size_t i = 0; i < a.boxes.size(); ++i)
    {
        BOOST_TEST(b.boxes[i].name == a.boxes[i].name);
        BOOST_TEST((b.boxes[i].center - a.boxes[i].center).norm() == 0.0);
        BOOST_TEST((b.boxes[i].size - a.boxes[i].size).norm() == 0.0);
        BOOST_TEST((b.boxes[i].rotation - a.boxes[i].rotation).norm() < 1e-12);
    }
    BOOST_REQUIRE(b.people.size() == a.people.size());
    for (std::size_t i = 0; i < a.people.size(); ++i)
    {
        BOOST_TEST(b.people[i].name == a.people[i].name);
        BOOST_TEST(b.people[i].waypoints == a.people[i].waypoints);
        BOOST_TEST(b.people[i].speed == a.people[i].speed);
    }
    BOOST_REQUIRE(b.events.size() == a.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i)
    {
        BOOST_TEST(b.events[i].time == a.events[i].time);
        BOOST_TEST(int(b.events[i].kind) == int(a.events[i].kind));
        BOOST_TEST(b.events[i].target == a.events[i].target);
        BOOST_TEST((b.events[i].box.center - a.events[i].box.center).norm() == 0.0);
    }
    BOOST_TEST(b.cylinders.size() == a.cylinders.size());
    // A procedural world survives the round trip as well.
    const World maze = hire::sim::loadWorld("maze");
    const World back = hire::sim::parseYamlWorld(hire::sim::toYaml(maze), "maze.yaml");
    BOOST_TEST(back.boxes.size() == maze.boxes.size());
    BOOST_TEST((back.boxes.back().center - maze.boxes.back().center).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_yaml_inputs)
{
    const std::string minimal =
        "bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nboxes: [{center: [1, 1, 1], size: [1, 1, 1]}]\n";
    const struct
    {
        const char *file;
        std::string text;
        const char *expected;
    } cases[] = {
        {"unknown_top.yaml", minimal + "colour: red\n", "colour: unknown key"},
        {"unknown_nested.yaml",
         "bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nboxes: [{center: [1, 1, 1], size: [1, 1, 1], "
         "colour: red}]\n",
         "boxes[0].colour: unknown key"},
        {"malformed.yaml", "bounds: {min: [0, 0, 0], max: [4, 4\n", "malformed YAML"},
        {"no_bounds.yaml", "boxes: [{center: [1, 1, 1], size: [1, 1, 1]}]\n", "bounds: required"},
        {"empty_bounds.yaml",
         "bounds: {min: [0, 0, 0], max: [4, 0, 2]}\nboxes: [{center: [1, 1, 1], size: [1, 1, "
         "1]}]\n",
         "bounds: empty"},
        {"no_geometry.yaml", "bounds: {min: [0, 0, 0], max: [4, 4, 2]}\n", "no static geometry"},
        {"negative_size.yaml",
         "bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nboxes: [{center: [1, 1, 1], size: [1, -1, "
         "1]}]\n",
         "boxes[0].size"},
        {"nan.yaml",
         "bounds: {min: [0, 0, .nan], max: [4, 4, 2]}\nboxes: [{center: [1, 1, 1], size: [1, 1, "
         "1]}]\n",
         "bounds.min[2]: must be a finite number"},
        {"short_vector.yaml", "bounds: {min: [0, 0], max: [4, 4, 2]}\n",
         "bounds.min: must be [x, y, z]"},
        {"bad_kind.yaml", minimal + "events: [{time: 1, kind: explode, target: box0}]\n",
         "events[0].kind"},
        {"unknown_target.yaml", minimal + "events: [{time: 1, kind: remove, target: ghost}]\n",
         "unknown box 'ghost'"},
        {"remove_with_box.yaml",
         minimal + "events: [{time: 1, kind: remove, target: box0, box: {center: [1, 1, 1], size: "
                   "[1, 1, 1]}}]\n",
         "events[0].box: not allowed for remove"},
        {"negative_speed.yaml", minimal + "people: [{waypoints: [[1, 1, 0]], speed: -1}]\n",
         "people[0].speed"},
        {"no_waypoints.yaml", minimal + "people: [{speed: 1}]\n", "people[0].waypoints"},
        {"not_a_map.yaml", "- 1\n- 2\n", "must be a mapping"},
        // yaml-cpp keeps both pairs of a duplicated key; one of them would be dropped silently.
        {"duplicate_key.yaml", minimal + "people: [{waypoints: [[1, 1, 0]], speed: 1, speed: 2}]\n",
         "duplicate key people[0].speed (line 3)"},
        {"duplicate_bounds.yaml", minimal + "bounds: {min: [0, 0, 0], max: [8, 8, 2]}\n",
         "duplicate key bounds (line 3)"},
        {"sequence_key.yaml", minimal + "[1]: 2\n", "a key of the document is not a plain name"},
    };
    for (const auto &c : cases)
    {
        const std::string path = writeTemp(c.file, c.text);
        const std::string e = errorOf([&] { hire::sim::loadWorld(path); });
        BOOST_TEST(e.find(c.expected) != std::string::npos, c.file << ": got '" << e << "'");
        BOOST_TEST(e.find(c.file) != std::string::npos,
                   c.file << ": message does not name the file: " << e);
    }
    const std::string missing = errorOf([] { hire::sim::loadWorld("/no/such/world.yaml"); });
    BOOST_TEST(missing.find("/no/such/world.yaml") != std::string::npos, missing);
    // A tilted box cannot be written in the yaw-only format.
    World tilted = hire::sim::loadWorld(writeTemp("tilted.yaml", minimal));
    tilted.boxes[0].rotation = Eigen::AngleAxisd(0.2, Vec3::UnitX()).toRotationMatrix();
    BOOST_CHECK_THROW(hire::sim::toYaml(tilted), hire::InvalidInput);
}
