#define BOOST_TEST_MODULE WorldGroundTruth
#include <boost/test/unit_test.hpp>

#include <octomap/OcTree.h>

#include <filesystem>

#include "hire/map/OccupancyMap.h"
#include "hire/sim/GroundTruth.h"
#include "hire/sim/WorldLoader.h"
#include "hire/sim/YamlWorld.h"

namespace fs = std::filesystem;
using hire::Box3;
using hire::OccupancyMap;
using hire::Vec3;
using hire::VoxelState;
using hire::sim::GroundTruth;
using hire::sim::World;

namespace
{
    /// A 2 x 2 x 1 m room split by a wall at x in [1.0, 1.2]; the start is in the west half.
    World splitRoom(const std::string &extra = "")
    {
        World w = hire::sim::parseYamlWorld(
            "bounds: {min: [0, 0, 0], max: [2, 2, 1]}\n"
            "start: {position: [0.5, 1, 0.5]}\n"
            "boxes:\n"
            "  - {name: wall, center: [1.1, 1, 0.5], size: [0.2, 2, 1]}\n" +
                extra,
            "split.yaml");
        return w;
    }

    /// Reference count of reachable voxels the map knows, by point queries.
    std::size_t slowKnown(const GroundTruth &gt, const OccupancyMap &map)
    {
        std::size_t known = 0;
        const Eigen::Vector3i n = gt.gridSize();
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x)
                {
                    const Vec3 c = gt.voxelCenter(Eigen::Vector3i(x, y, z));
                    known += gt.isReachable(c) && map.state(c) != VoxelState::Unknown;
                }
        return known;
    }

    OccupancyMap *newMap(const Box3 &bounds, double resolution)
    {
        hire::MapParams p;
        p.bounds = bounds;
        p.resolution = resolution;
        p.distanceField = false;
        return new OccupancyMap(p);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(counts_match_the_geometry)
{
    const World w = splitRoom();
    const GroundTruth gt(w);
    BOOST_TEST((gt.gridSize() - Eigen::Vector3i(20, 20, 10)).norm() == 0);
    BOOST_TEST(gt.occupiedCount() == 2u * 20u * 10u);    // x centres 1.05 and 1.15
    BOOST_TEST(gt.reachableCount() == 10u * 20u * 10u);  // the west half only
    BOOST_TEST(std::abs(gt.reachableVolume() - 2.0) < 1e-9);
    BOOST_TEST(gt.isReachable(Vec3(0.3, 0.3, 0.3)));
    BOOST_TEST(!gt.isReachable(Vec3(1.5, 1.0, 0.5)));  // free but sealed off
    BOOST_TEST(!gt.isOccupied(Vec3(1.5, 1.0, 0.5)));
    BOOST_TEST(gt.isOccupied(Vec3(1.1, 1.0, 0.5)));
    BOOST_TEST(!gt.isReachable(Vec3(5, 5, 5)));
    // A door in the wall joins both halves: 20 x 20 x 10 minus the wall's remaining voxels.
    World door = splitRoom();
    door.boxes[0] = door.boxes[0];
    door.boxes.push_back(door.boxes[0]);
    door.boxes[0].center = Vec3(1.1, 0.5, 0.5);
    door.boxes[0].size = Vec3(0.2, 1.0, 1.0);  // y in [0, 1]
    door.boxes[1].center = Vec3(1.1, 1.75, 0.5);
    door.boxes[1].size = Vec3(0.2, 0.5, 1.0);  // y in [1.5, 2]: door y in [1, 1.5]
    const GroundTruth open(door);
    BOOST_TEST(open.occupiedCount() == 2u * 15u * 10u);
    BOOST_TEST(open.reachableCount() == 20u * 20u * 10u - 2u * 15u * 10u);
    // Start in the wall: an error, not a silent zero.
    World bad = splitRoom();
    bad.start = Vec3(1.1, 1, 0.5);
    BOOST_CHECK_THROW(GroundTruth{bad}, hire::InvalidInput);
    hire::sim::GroundTruthParams p;
    p.resolution = 0.0;
    BOOST_CHECK_THROW(GroundTruth(w, p), hire::InvalidInput);
}

BOOST_AUTO_TEST_CASE(events_before_the_time_count)
{
    const World w = splitRoom("events: [{time: 5, kind: remove, target: wall}]\n");
    hire::sim::GroundTruthParams p;
    BOOST_TEST(GroundTruth(w, p).reachableCount() == 2000u);
    p.time = 6.0;
    BOOST_TEST(GroundTruth(w, p).reachableCount() == 4000u);
}

BOOST_AUTO_TEST_CASE(coverage_of_a_map)
{
    const World w = splitRoom();
    const GroundTruth gt(w);
    std::unique_ptr<OccupancyMap> map(newMap(w.bounds, 0.1));
    BOOST_TEST(gt.coverage(*map) == 0.0);
    // Half of the reachable west half known (x in [0, 0.5]), plus the sealed east half.
    map->setBox(Box3(Vec3(0.02, 0.02, 0.02), Vec3(0.48, 1.98, 0.98)), VoxelState::Free);
    map->setBox(Box3(Vec3(1.22, 0.02, 0.02), Vec3(1.98, 1.98, 0.98)), VoxelState::Free);
    BOOST_TEST(gt.knownReachableCount(*map) == slowKnown(gt, *map));
    BOOST_TEST(std::abs(gt.coverage(*map) - 0.5) < 1e-12);
    BOOST_TEST(std::abs(gt.exploredVolume(*map) - 1.0) < 1e-9);
    map->setBox(Box3(Vec3(0.52, 0.02, 0.02), Vec3(0.98, 0.98, 0.98)), VoxelState::Occupied);
    BOOST_TEST(gt.knownReachableCount(*map) == slowKnown(gt, *map));
    BOOST_TEST(std::abs(gt.coverage(*map) - 0.75) < 1e-12);

    // A map covering only part of the world and a map of another resolution agree with the
    // point-query reference too.
    std::unique_ptr<OccupancyMap> part(newMap(Box3(Vec3(0, 0, 0), Vec3(0.6, 2, 1)), 0.1));
    part->setBox(Box3(Vec3(0.02, 0.02, 0.02), Vec3(0.98, 1.98, 0.98)), VoxelState::Free);
    BOOST_TEST(gt.knownReachableCount(*part) == slowKnown(gt, *part));
    BOOST_TEST(gt.knownReachableCount(*part) > 0u);
    std::unique_ptr<OccupancyMap> coarse(newMap(w.bounds, 0.2));
    coarse->setBox(Box3(Vec3(0.02, 0.02, 0.02), Vec3(0.58, 1.98, 0.98)), VoxelState::Free);
    BOOST_TEST(gt.knownReachableCount(*coarse) == slowKnown(gt, *coarse));
    BOOST_TEST(gt.coverage(*coarse) > 0.5);
}

// false_free_voxels: the wall (x in [1.0, 1.2], 2 x 20 x 10 voxels of 0.1 m) is 400 voxels; a map
// that holds a slab of it free (x in [1.0, 1.1], y in [0, 1]: 1 x 10 x 10) counts those 100, and
// free space around the wall or an occupied wall counts nothing.
BOOST_AUTO_TEST_CASE(false_free_voxels_are_the_walls_the_map_holds_free)
{
    const World w = splitRoom();
    const GroundTruth gt(w);
    std::unique_ptr<OccupancyMap> map(newMap(w.bounds, 0.1));
    map->setBox(Box3(Vec3(0.02, 0.02, 0.02), Vec3(0.98, 1.98, 0.98)), VoxelState::Free);
    map->setBox(Box3(Vec3(1.02, 0.02, 0.02), Vec3(1.18, 1.98, 0.98)), VoxelState::Occupied);
    BOOST_TEST(gt.falseFreeCount(*map) == 0u);
    map->setBox(Box3(Vec3(1.02, 0.02, 0.02), Vec3(1.08, 0.98, 0.98)), VoxelState::Free);
    BOOST_TEST(gt.falseFreeCount(*map) == 100u);
    map->setBox(Box3(Vec3(1.02, 0.02, 0.02), Vec3(1.18, 1.98, 0.98)), VoxelState::Free);
    BOOST_TEST(gt.falseFreeCount(*map) == 400u);
}

BOOST_AUTO_TEST_CASE(export_as_octomap)
{
    const World w = splitRoom();
    const GroundTruth gt(w);
    const fs::path dir = fs::temp_directory_path() / "hire_test_world_gt";
    fs::create_directories(dir);
    const std::string path = (dir / "split.bt").string();
    BOOST_REQUIRE(gt.exportBt(path));
    octomap::OcTree tree(0.1);
    BOOST_REQUIRE(tree.readBinary(path));
    BOOST_TEST(tree.getResolution() == 0.1);
    std::size_t checked = 0;
    const Eigen::Vector3i n = gt.gridSize();
    for (int z = 0; z < n.z(); z += 3)
        for (int y = 0; y < n.y(); y += 3)
            for (int x = 0; x < n.x(); ++x)
            {
                const Vec3 c = gt.voxelCenter(Eigen::Vector3i(x, y, z));
                const octomap::OcTreeNode *node = tree.search(c.x(), c.y(), c.z());
                BOOST_REQUIRE(node);
                BOOST_TEST(tree.isNodeOccupied(node) == gt.isOccupied(c));
                ++checked;
            }
    BOOST_TEST(checked == 4u * 7u * 20u);
    BOOST_TEST(!tree.search(2.5, 1.0, 0.5));  // outside the bounds: unknown
    // As a world again, the export gives the same reachable volume.
    const World back = hire::sim::loadWorld(path,
                                            []
                                            {
                                                hire::sim::WorldOptions o;
                                                o.start = Vec3(0.5, 1, 0.5);
                                                return o;
                                            }());
    BOOST_TEST(GroundTruth(back).reachableCount() == gt.reachableCount());
    BOOST_TEST(!gt.exportBt("/nonexistent/dir/x.bt"));
}

BOOST_AUTO_TEST_CASE(large_maze_ground_truth)
{
    const World maze = hire::sim::loadWorld("maze");
    const GroundTruth gt(maze);
    const Eigen::Vector3i n = gt.gridSize();
    BOOST_TEST(double(n.x()) * n.y() * n.z() == 4.0e6);  // 400 x 400 x 25 voxels
    BOOST_TEST(gt.reachableCount() + gt.occupiedCount() ==
               4000000u);  // perfect maze: all free is reachable
    std::unique_ptr<OccupancyMap> map(newMap(maze.bounds, 0.1));
    map->setBox(Box3(Vec3(0.01, 0.01, 0.01), Vec3(20.01, 39.99, 2.49)), VoxelState::Free);
    const double c = gt.coverage(*map);
    BOOST_TEST(c > 0.4);
    BOOST_TEST(c < 0.6);
}

namespace
{
    /// 6 x 2 x 1 m, a wall at x in [2.0, 2.2] with a slot at y in [0.8, 1.1] (3 voxels): the east
    /// part is free and 6-connected to the start, but narrower than the planner's box to enter.
    World slotWall()
    {
        return hire::sim::parseYamlWorld(
            "bounds: {min: [0, 0, 0], max: [6, 2, 1]}\n"
            "floor: false\n"
            "start: {position: [1, 1, 0.5]}\n"
            "boxes:\n"
            "  - {name: south, center: [2.1, 0.4, 0.5], size: [0.2, 0.8, 1]}\n"
            "  - {name: north, center: [2.1, 1.55, 0.5], size: [0.2, 0.9, 1]}\n",
            "slot.yaml");
    }

    hire::sim::RobotReachParams slotReach(double range)
    {
        hire::sim::RobotReachParams p;
        p.halfExtents = Vec3(0.3, 0.3, 0.2);  // covers voxels within 3, 3, 2 of its centre
        p.centreBounds = Box3(Vec3(0, 0, 0), Vec3(6, 2, 1));
        p.range = range;
        return p;
    }

    /// The 0.6 x 0.6 x 0.4 m box anywhere in the bounds [0, boundsMax], a 5 m camera.
    hire::sim::RobotReachParams boxReach(const Vec3 &boundsMax, double vfovDeg)
    {
        hire::sim::RobotReachParams p = slotReach(5.0);
        p.centreBounds = Box3(Vec3(0, 0, 0), boundsMax);
        p.vfovDeg = vfovDeg;
        return p;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(robot_reach_excludes_what_the_box_cannot_enter)
{
    GroundTruth gt(slotWall());
    // West 20 x 20 x 10, slot 2 x 3 x 10, east 38 x 20 x 10 voxels: all 6-connected.
    BOOST_TEST(gt.reachableCount() == 4000u + 60u + 7600u);
    BOOST_TEST(gt.viewableCount() == 0u);  // not computed yet
    // Box centres keep 3 voxels from the bounds in x and y and 2 in z, and 3 from the wall
    // (x index <= 16): 14 x 14 x 6. Their boxes cover the whole west part (4000 voxels).
    // Range 0.05 m: only those body voxels themselves.
    gt.computeRobotReach(Vec3(1, 1, 0.5), slotReach(0.05));
    BOOST_TEST(gt.boxReachableCount() == 14u * 14u * 6u);
    BOOST_TEST(gt.viewableCount() == 4000u);
    // Range 0.25 m = 2.5 voxels: the slot's two layers (1 and 2 voxels from the west face) join;
    // the first east layer is 3 voxels from the body voxel its walk came from.
    gt.computeRobotReach(Vec3(1, 1, 0.5), slotReach(0.25));
    BOOST_TEST(gt.viewableCount() == 4060u);
    BOOST_TEST(gt.isViewable(Vec3(2.15, 0.95, 0.5)));   // the slot's second layer
    BOOST_TEST(!gt.isViewable(Vec3(2.25, 0.95, 0.5)));  // the first east layer
    BOOST_TEST(std::abs(gt.viewableVolume() - 4.06) < 1e-9);
    // A camera range beyond the world: what a line from the west through the slot reaches, not
    // the east part's corners behind the wall (a line from x <= 2.0 through the slot's
    // y >= 0.8 at x 2.2 would need y 3.8 at x 2.0 to reach y 0.05 at x 2.25).
    gt.computeRobotReach(Vec3(1, 1, 0.5), slotReach(100));
    BOOST_TEST(gt.viewableCount() < gt.reachableCount());
    BOOST_TEST(gt.isViewable(Vec3(5.95, 0.95, 0.5)));   // straight through the slot
    BOOST_TEST(!gt.isViewable(Vec3(2.25, 0.05, 0.5)));  // behind the wall's south part
    // A box too tall for the room (0.5 m half height in a 1 m room with the bounds blocking):
    // nowhere to stand, nothing viewable.
    hire::sim::RobotReachParams tall = slotReach(5);
    tall.halfExtents.z() = 0.5;
    gt.computeRobotReach(Vec3(1, 1, 0.5), tall);
    BOOST_TEST(gt.viewableCount() == 0u);
    BOOST_CHECK_THROW(gt.computeRobotReach(Vec3(1, 1, 0.5), slotReach(0)), hire::InvalidInput);
}

BOOST_AUTO_TEST_CASE(viewable_coverage_counts_known_viewable_voxels)
{
    GroundTruth gt(slotWall());
    gt.computeRobotReach(Vec3(1, 1, 0.5), slotReach(0.25));
    std::unique_ptr<OccupancyMap> map(newMap(Box3(Vec3(0, 0, 0), Vec3(6, 2, 1)), 0.1));
    BOOST_TEST(gt.viewableCoverage(*map) == 0.0);
    // The west half known: 4000 of the 4060 viewable voxels, 4000 of the 11660 reachable ones.
    map->setBox(Box3(Vec3(0, 0, 0), Vec3(2, 2, 1)), VoxelState::Free);
    BOOST_TEST(std::abs(gt.viewableCoverage(*map) - 4000.0 / 4060.0) < 1e-12);
    BOOST_TEST(std::abs(gt.coverage(*map) - 4000.0 / 11660.0) < 1e-12);
}

BOOST_AUTO_TEST_CASE(unseen_viewable_regions_are_the_connected_gaps_largest_first)
{
    GroundTruth gt(slotWall());
    std::unique_ptr<OccupancyMap> map(newMap(Box3(Vec3(0, 0, 0), Vec3(6, 2, 1)), 0.1));
    BOOST_TEST(gt.unseenViewableRegions(*map, 10).empty());  // no robot reach yet
    gt.computeRobotReach(Vec3(1, 1, 0.5), slotReach(0.25));
    // The west part known but its corner x, y in [0, 0.5] (5 x 5 x 10 = 250 voxels): that corner
    // and the slot (2 x 3 x 10 = 60 voxels, x in [2, 2.2], y in [0.8, 1.1]) are unseen, apart.
    map->setBox(Box3(Vec3(0.5, 0, 0), Vec3(2, 2, 1)), VoxelState::Free);
    map->setBox(Box3(Vec3(0, 0.5, 0), Vec3(0.5, 2, 1)), VoxelState::Free);
    const auto regions = gt.unseenViewableRegions(*map, 10);
    BOOST_TEST_REQUIRE(regions.size() == 2u);
    BOOST_TEST(regions[0].voxels == 250u);
    BOOST_TEST((regions[0].centroid - Vec3(0.25, 0.25, 0.5)).norm() < 1e-9);
    BOOST_TEST((regions[0].bounds.min() - Vec3(0, 0, 0)).norm() < 1e-9);
    BOOST_TEST((regions[0].bounds.max() - Vec3(0.5, 0.5, 1)).norm() < 1e-9);
    BOOST_TEST(regions[1].voxels == 60u);
    BOOST_TEST((regions[1].centroid - Vec3(2.1, 0.95, 0.5)).norm() < 1e-9);
    BOOST_TEST((regions[1].bounds.max() - Vec3(2.2, 1.1, 1)).norm() < 1e-9);
    // They are what viewable coverage misses: 310 of 4060.
    BOOST_TEST(std::abs(gt.viewableCoverage(*map) - (4060.0 - 310.0) / 4060.0) < 1e-12);
    BOOST_TEST(gt.unseenViewableRegions(*map, 1).size() == 1u);
    BOOST_TEST(gt.unseenViewableRegions(*map, 1)[0].voxels == 250u);
}

BOOST_AUTO_TEST_CASE(robot_reach_sees_under_a_slab_only_what_lies_in_sight_through_its_hole)
{
    // A room 1 m tall over a 0.1 m slab (z 0.9-1.0) with a 0.4 x 0.4 m hole at x 1.0-1.4,
    // y 1.3-1.7; below it a cave 0.9 m tall the 0.6 m box cannot enter (a sensor map's ground
    // shell with the free space under it). The walk passes the hole (4 x 4 voxels) into the
    // cave; only what a straight line from the room through the hole reaches is viewable.
    GroundTruth gt(hire::sim::parseYamlWorld(
        "bounds: {min: [0, 0, 0], max: [6, 3, 2]}\n"
        "floor: false\n"
        "start: {position: [3, 1.5, 1.5]}\n"
        "boxes:\n"
        "  - {name: west, center: [0.5, 1.5, 0.95], size: [1.0, 3, 0.1]}\n"
        "  - {name: east, center: [3.7, 1.5, 0.95], size: [4.6, 3, 0.1]}\n"
        "  - {name: south, center: [1.2, 0.65, 0.95], size: [0.4, 1.3, 0.1]}\n"
        "  - {name: north, center: [1.2, 2.35, 0.95], size: [0.4, 1.3, 0.1]}\n",
        "cave.yaml"));
    // Sight alone (a level camera's limit: the next test).
    gt.computeRobotReach(Vec3(3, 1.5, 1.5), boxReach(Vec3(6, 3, 2), 180));
    BOOST_TEST(!gt.boxReachableAt(Eigen::Vector3i(30, 15, 4)));  // (3.05, 1.55, 0.45): no box
    BOOST_TEST(gt.isViewable(Vec3(3, 1.5, 1.5)));                // the room
    BOOST_TEST(gt.isViewable(Vec3(5.95, 0.05, 1.05)));           // its far corner, on the slab
    BOOST_TEST(gt.isViewable(Vec3(1.25, 1.55, 0.45)));           // straight below the hole
    BOOST_TEST(gt.isViewable(Vec3(1.25, 1.55, 0.05)));
    // 2.6 m beside the hole at 0.45 m below the slab: a line through the hole to there crosses
    // the slab's 0.1 m over at least 0.1 / (0.45 / 2.6) = 0.58 m of x, more than the hole's
    // 0.4 m. The walk's bend round the hole's edge counted it, and all the cave within 5 m.
    BOOST_TEST(!gt.isViewable(Vec3(4.05, 1.55, 0.45)));
    BOOST_TEST(!gt.isViewable(Vec3(5.95, 2.95, 0.05)));
    BOOST_TEST(gt.viewableCount() < gt.reachableCount());
}

BOOST_AUTO_TEST_CASE(a_level_camera_sees_into_a_shaft_only_as_deep_as_its_field_of_view_reaches)
{
    // A room 2 m tall (z 2-4) over solid ground with a 0.5 x 0.5 m shaft (x 2.75-3.25,
    // y 1.25-1.75) down to z 0, narrower than the 0.6 m box: 4 x 4 free voxels across (those
    // whose centres lie on its faces count occupied), 20 deep. The box's lowest centre is at
    // z 2.2, so the body set begins at z 2.0 (voxel centre 2.05, layer 20).
    GroundTruth gt(hire::sim::parseYamlWorld(
        "bounds: {min: [0, 0, 0], max: [6, 3, 4]}\n"
        "floor: false\n"
        "start: {position: [1, 1.5, 3]}\n"
        "boxes:\n"
        "  - {name: west, center: [1.375, 1.5, 1], size: [2.75, 3, 2]}\n"
        "  - {name: east, center: [4.625, 1.5, 1], size: [2.75, 3, 2]}\n"
        "  - {name: south, center: [3, 0.625, 1], size: [0.5, 1.25, 2]}\n"
        "  - {name: north, center: [3, 2.375, 1], size: [0.5, 1.25, 2]}\n",
        "shaft.yaml"));
    hire::sim::RobotReachParams p = boxReach(Vec3(6, 3, 4), 180);
    gt.computeRobotReach(Vec3(1, 1.5, 3), p);
    // Without a field of view the whole shaft lies in sight from the body voxels above it.
    BOOST_TEST(gt.isViewable(Vec3(3.05, 1.55, 1.05)));
    BOOST_TEST(gt.isViewable(Vec3(3.05, 1.55, 0.05)));
    const std::size_t unlimited = gt.viewableCount();
    p.vfovDeg = 57;  // 28.5 deg below the horizontal: tan = 0.543
    gt.computeRobotReach(Vec3(1, 1.5, 3), p);
    // 0.2 m below the body (z 1.85, by the shaft's west wall at x 2.85): seen at 28.5 deg from
    // 0.28 m or more east at z 2.05; from 0.3 m east the line falls 0.05 m over 0.075 m and
    // crosses z 2.0 at x 3.08, inside the opening.
    BOOST_TEST(gt.isViewable(Vec3(2.85, 1.55, 1.85)));
    // 1 m below: 1.75 m or more away at z 2.05, where a 28.5 deg line crosses z 2.0 1.66 m
    // from the shaft's axis, on the ground, not in the 0.25 m half-wide opening.
    BOOST_TEST(!gt.isViewable(Vec3(3.05, 1.55, 1.05)));
    BOOST_TEST(!gt.isViewable(Vec3(3.05, 1.55, 0.05)));
    BOOST_TEST(gt.isViewable(Vec3(3.05, 1.55, 2.05)));  // the room itself, the floor's voxels
    BOOST_TEST(gt.isViewable(Vec3(0.05, 0.05, 2.05)));  // the room's corner at floor level
    BOOST_TEST(gt.isViewable(Vec3(5.95, 2.95, 3.95)));  // and at the ceiling
    // Layers 19 and 18 stay (0.1 and 0.2 m down: from layer 20 on the far side a line crosses
    // z 2.0 within 0.23 m of the voxel). From layer 17 a 28.5 deg line starts 0.46 m or more
    // away and crosses z 2.0 0.38 m or more from the voxel, past the 0.4 m opening's far edge
    // (at most 0.35 m from a voxel's centre). The other 18 layers of 16 voxels are gone.
    BOOST_TEST(unlimited - gt.viewableCount() == 4u * 4u * 18u);
    p.vfovDeg = 0.5;
    BOOST_CHECK_THROW(gt.computeRobotReach(Vec3(1, 1.5, 3), p), hire::InvalidInput);
}

BOOST_AUTO_TEST_CASE(robot_reach_does_not_look_through_pinholes)
{
    // The slot wall with the slot closed but for one voxel at y 0.95, z 0.45: the east is free
    // and 6-connected to the start through it, but no 3 x 3 x 3 block of free voxels spans the
    // hole, so however far the camera reaches it sees only the west part.
    GroundTruth gt(hire::sim::parseYamlWorld(
        "bounds: {min: [0, 0, 0], max: [6, 2, 1]}\n"
        "floor: false\n"
        "start: {position: [1, 1, 0.5]}\n"
        "boxes:\n"
        "  - {name: south, center: [2.1, 0.45, 0.5], size: [0.2, 0.9, 1]}\n"
        "  - {name: north, center: [2.1, 1.5, 0.5], size: [0.2, 1.0, 1]}\n"
        "  - {name: below, center: [2.1, 0.95, 0.2], size: [0.2, 0.1, 0.4]}\n"
        "  - {name: above, center: [2.1, 0.95, 0.75], size: [0.2, 0.1, 0.5]}\n",
        "pinhole.yaml"));
    BOOST_TEST(gt.reachableCount() == 4000u + 2u + 7600u);
    gt.computeRobotReach(Vec3(1, 1, 0.5), slotReach(100));
    BOOST_TEST(gt.viewableCount() == 4000u);
}
