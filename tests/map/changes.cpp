#define BOOST_TEST_MODULE MapChanges
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <map>

#include "map/MapTestUtil.h"

using namespace hire;
using hire::test::MessageHas;

namespace
{
    MapParams changeParams()
    {
        MapParams p;
        p.bounds = Box3(Vec3(-2, -2, 0), Vec3(2, 2, 2));
        return p;
    }

    /// Voxel centres of a box whose faces lie between voxel centres, keyed for comparison.
    std::map<std::tuple<int, int, int>, int> keyed(const std::vector<VoxelChange> &changes,
                                                   double res)
    {
        std::map<std::tuple<int, int, int>, int> out;
        for (const VoxelChange &c : changes)
            ++out[{int(std::floor(c.center.x() / res)), int(std::floor(c.center.y() / res)),
                   int(std::floor(c.center.z() / res))}];
        return out;
    }

    const Box3 kObstacle(Vec3(0.0, 0.0, 0.5), Vec3(0.3, 0.2, 0.9));  // 3 x 2 x 4 voxels
}  // namespace

BOOST_AUTO_TEST_CASE(obstacle_added_then_removed_reports_each_voxel_once)
{
    OccupancyMap map(changeParams());
    map.setBox(Box3(Vec3(-1, -1, 0), Vec3(1, 1, 1.5)), VoxelState::Free);
    const auto first = map.takeChanges();
    BOOST_CHECK_EQUAL(first.size(), 20u * 20u * 15u);
    for (const VoxelChange &c : first)
        BOOST_REQUIRE(c.previous == VoxelState::Unknown && c.current == VoxelState::Free);
    BOOST_CHECK(map.takeChanges().empty());  // takeChanges resets

    map.setBox(kObstacle, VoxelState::Occupied);
    const auto added = map.takeChanges();
    BOOST_CHECK_EQUAL(added.size(), 24u);
    const auto k = keyed(added, map.resolution());
    BOOST_CHECK_EQUAL(k.size(), 24u);  // each voxel exactly once
    for (const VoxelChange &c : added)
    {
        BOOST_CHECK(c.previous == VoxelState::Free);
        BOOST_CHECK(c.current == VoxelState::Occupied);
        BOOST_CHECK(kObstacle.contains(c.center));
    }
    map.setBox(kObstacle, VoxelState::Free);
    const auto removed = map.takeChanges();
    BOOST_CHECK_EQUAL(removed.size(), 24u);
    for (const VoxelChange &c : removed)
        BOOST_CHECK(c.previous == VoxelState::Occupied && c.current == VoxelState::Free);
}

BOOST_AUTO_TEST_CASE(changes_that_return_to_the_original_state_are_not_reported)
{
    OccupancyMap map(changeParams());
    map.setBox(Box3(Vec3(-1, -1, 0), Vec3(1, 1, 1.5)), VoxelState::Free);
    map.takeChanges();
    map.setBox(kObstacle, VoxelState::Occupied);
    map.setBox(Box3(Vec3(1.5, 1.5, 1.5), Vec3(1.7, 1.7, 1.7)), VoxelState::Occupied);  // stays
    map.setBox(kObstacle, VoxelState::Free);
    const auto net = map.takeChanges();
    BOOST_CHECK_EQUAL(net.size(), 8u);
    for (const VoxelChange &c : net)
        BOOST_CHECK(c.previous == VoxelState::Unknown && c.current == VoxelState::Occupied);

    // through insertion: a wall seen twice, then its cells cleared by rays passing through it
    OccupancyMap m2(changeParams());
    const CameraIntrinsics k = CameraIntrinsics::fromFov(16, 12, 86.0, 57.0);
    const auto pose = bodyPose(Vec3(-1.5, 0, 1), 0.0) * opticalToBody();
    m2.insertDepthImage(DepthImage(k.width, k.height, 1.85f), k, pose, 0.1, 3.0);
    m2.insertDepthImage(DepthImage(k.width, k.height, 1.85f), k, pose, 0.1, 3.0);
    const std::size_t known = m2.knownVoxelCount();
    const auto seen = m2.takeChanges();
    BOOST_CHECK_EQUAL(seen.size(), known);
    std::size_t occ = 0;
    for (const VoxelChange &c : seen)
        occ += c.current == VoxelState::Occupied;
    BOOST_CHECK_GT(occ, 50u);
    for (int i = 0; i < 6; ++i)  // the wall is gone: free space seen through it
        m2.insertDepthImage(DepthImage(k.width, k.height, 2.85f), k, pose, 0.1, 3.0);
    std::size_t wallFreed = 0;
    for (const VoxelChange &c : m2.takeChanges())
    {
        BOOST_CHECK(c.previous != c.current);
        if (c.previous == VoxelState::Occupied)
        {
            BOOST_CHECK(c.current == VoxelState::Free);
            BOOST_CHECK_CLOSE(c.center.x(), 0.35, 1e-6);  // the old wall layer [0.3, 0.4)
            ++wallFreed;
        }
    }
    BOOST_CHECK_GT(wallFreed, occ / 2);
}

BOOST_AUTO_TEST_CASE(known_count_volume_and_bounds)
{
    OccupancyMap map(changeParams());
    BOOST_CHECK(map.knownBounds().isEmpty());
    BOOST_CHECK_EQUAL(map.exploredVolume(map.bounds()), 0.0);
    map.setBox(Box3(Vec3(-1, -1, 0), Vec3(1, 0, 1)), VoxelState::Free);
    map.setBox(Box3(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5)), VoxelState::Occupied);
    map.setBox(Box3(Vec3(3, 3, 3), Vec3(3.2, 3.2, 3.2)), VoxelState::Occupied);  // outside
    BOOST_CHECK_EQUAL(map.knownVoxelCount(), 20u * 10u * 10u + 125u);
    BOOST_CHECK_CLOSE(map.exploredVolume(map.bounds()), 2.0 + 0.125, 1e-9);
    BOOST_CHECK_CLOSE(map.exploredVolume(Box3(Vec3(-1, -1, 0), Vec3(0, 0, 1))), 1.0, 1e-9);
    // a region beyond the mirror is counted from the octree, consistently
    BOOST_CHECK_CLOSE(map.exploredVolume(Box3(Vec3(-5, -5, -5), Vec3(5, 5, 5))),
                      2.0 + 0.125 + 0.008, 1e-9);
    BOOST_CHECK_CLOSE(map.exploredVolume(Box3(Vec3(2.5, 2.5, 2.5), Vec3(3.12, 3.12, 3.12))), 0.001,
                      1e-9);
    const Box3 kb = map.knownBounds();
    BOOST_CHECK_SMALL((kb.min() - Vec3(-1, -1, 0)).norm(), 1e-5);
    BOOST_CHECK_SMALL((kb.max() - Vec3(3.2, 3.2, 3.2)).norm(), 1e-5);
    // deleting to unknown
    map.setBox(Box3(Vec3(-1, -1, 0), Vec3(1, 1, 1)), VoxelState::Unknown);
    BOOST_CHECK_EQUAL(map.knownVoxelCount(), 0u);
    BOOST_CHECK_EQUAL(test::mirrorMismatches(map), 0u);
    map.setBox(Box3(Vec3(2.9, 2.9, 2.9), Vec3(3.3, 3.3, 3.3)), VoxelState::Unknown);
    BOOST_CHECK(map.knownBounds().isEmpty());
    BOOST_CHECK(map.state(Vec3(0.1, 0.1, 0.1)) == VoxelState::Unknown);
    BOOST_CHECK(map.state(Vec3(100, 0, 0)) == VoxelState::Unknown);
}

BOOST_AUTO_TEST_CASE(bad_set_box_throws_and_leaves_map_unchanged)
{
    OccupancyMap map(changeParams());
    map.setBox(Box3(Vec3(0, 0, 0), Vec3(1, 1, 1)), VoxelState::Occupied);
    map.takeChanges();
    const test::Snapshot before(map);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    BOOST_CHECK_EXCEPTION(map.setBox(Box3(Vec3(0, 0, nan), Vec3(1, 1, 1)), VoxelState::Free),
                          InvalidInput, MessageHas{"setBox"});
    BOOST_CHECK_EXCEPTION(map.setBox(Box3(), VoxelState::Free), InvalidInput, MessageHas{"empty"});
    BOOST_CHECK_EXCEPTION(map.setBox(Box3(Vec3(0, 0, 0), Vec3(5000, 1, 1)), VoxelState::Free),
                          InvalidInput, MessageHas{"octree"});
    BOOST_CHECK_EXCEPTION(map.setBox(Box3(Vec3(0, 0, 0), Vec3(1, 1, 1)), VoxelState(7)),
                          InvalidInput, MessageHas{"VoxelState"});
    BOOST_CHECK_EXCEPTION(map.exploredVolume(Box3(Vec3(nan, 0, 0), Vec3(1, 1, 1))), InvalidInput,
                          MessageHas{"region"});
    BOOST_CHECK(test::Snapshot(map) == before);
    BOOST_CHECK(map.takeChanges().empty());
}
