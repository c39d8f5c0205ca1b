#define BOOST_TEST_MODULE MapInsertion
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "map/MapTestUtil.h"

using namespace hire;
using hire::test::MessageHas;
using hire::test::Snapshot;

namespace
{
    const double kNaN = std::numeric_limits<double>::quiet_NaN();
    const double kWallX = 3.05;  // centre of the voxel layer [3.0, 3.1): no point on a boundary
    const Vec3 kCamera(0.0, 0.0, 1.5);

    MapParams wallParams()
    {
        MapParams p;
        p.bounds = Box3(Vec3(-1, -4, -1), Vec3(6, 4, 4));
        return p;
    }

    /// Camera at kCamera looking along +x.
    Eigen::Isometry3d cameraPose()
    {
        return bodyPose(kCamera, 0.0) * opticalToBody();
    }

    /// World point of pixel (u, v) at z-depth d for cameraPose(), written out by hand.
    Vec3 pixelPoint(const CameraIntrinsics &k, int u, int v, double d)
    {
        const double xo = (u + 0.5 - k.cx) / k.fx * d, yo = (v + 0.5 - k.cy) / k.fy * d;
        return kCamera + Vec3(d, -xo, -yo);
    }

    /// OctoMap's own reference update for a set of end points (computeUpdate, no max range).
    void reference(const std::vector<Vec3> &pts, octomap::KeySet &freeCells,
                   octomap::KeySet &occCells)
    {
        octomap::OcTree ref(0.1);
        octomap::Pointcloud cloud;
        for (const Vec3 &p : pts)
            cloud.push_back(float(p.x()), float(p.y()), float(p.z()));
        const octomap::point3d o(float(kCamera.x()), float(kCamera.y()), float(kCamera.z()));
        ref.computeUpdate(cloud, o, freeCells, occCells, -1.0);
    }

    /// Set equality (OctoMap's tr1 KeySet has no operator==).
    bool same(const octomap::KeySet &a, const octomap::KeySet &b)
    {
        if (a.size() != b.size())
            return false;
        for (const auto &k : a)
            if (!b.count(k))
                return false;
        return true;
    }

    /// Keys of all known voxels of the map's octree, by state (pruned leaves expanded).
    void knownKeys(const OccupancyMap &m, octomap::KeySet &freeCells, octomap::KeySet &occCells)
    {
        const auto &t = m.octree();
        for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it)
        {
            const int side = 1 << (t.getTreeDepth() - it.getDepth());
            const octomap::OcTreeKey k0 = it.getIndexKey();
            octomap::KeySet &out = t.isNodeOccupied(*it) ? occCells : freeCells;
            for (int dz = 0; dz < side; ++dz)
                for (int dy = 0; dy < side; ++dy)
                    for (int dx = 0; dx < side; ++dx)
                        out.insert(octomap::OcTreeKey(octomap::key_type(k0[0] + dx),
                                                      octomap::key_type(k0[1] + dy),
                                                      octomap::key_type(k0[2] + dz)));
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(wall_takes_two_hits_and_matches_octomap_reference)
{
    const CameraIntrinsics k = CameraIntrinsics::fromFov(32, 24, 86.0, 57.0);
    DepthImage img(k.width, k.height, float(kWallX));
    std::vector<Vec3> pts;
    for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u)
            pts.push_back(pixelPoint(k, u, v, kWallX));
    octomap::KeySet refFree, refOcc;
    reference(pts, refFree, refOcc);
    // analytic expectation: the rays end in the wall layer x in [3.0, 3.1); oblique rays may
    // cross a few layer cells before their end cell, nothing lies beyond the layer
    const octomap::key_type wallKey = octomap::key_type(32768 + 30);
    for (const auto &key : refOcc)
        BOOST_REQUIRE_EQUAL(key[0], wallKey);
    for (const auto &key : refFree)
        BOOST_REQUIRE_LE(key[0], wallKey);
    BOOST_REQUIRE_GT(refOcc.size(), 300u);

    OccupancyMap map(wallParams());
    map.insertDepthImage(img, k, cameraPose(), 0.1, 5.0);
    octomap::KeySet gotFree, gotOcc;
    knownKeys(map, gotFree, gotOcc);
    // one hit: p = 0.7 < 0.8, so the wall is known but not yet occupied
    BOOST_CHECK(gotOcc.empty());
    octomap::KeySet all = refFree;
    all.insert(refOcc.begin(), refOcc.end());
    BOOST_CHECK(same(gotFree, all));
    BOOST_CHECK_EQUAL(map.knownVoxelCount(), all.size());
    BOOST_CHECK(map.state(Vec3(kWallX, 0, 1.5)) == VoxelState::Free);

    map.insertDepthImage(img, k, cameraPose(), 0.1, 5.0);
    gotFree.clear();
    gotOcc.clear();
    knownKeys(map, gotFree, gotOcc);
    BOOST_CHECK(same(gotOcc, refOcc));
    BOOST_CHECK(same(gotFree, refFree));
    BOOST_CHECK(map.state(Vec3(kWallX, 0, 1.5)) == VoxelState::Occupied);
    BOOST_CHECK(map.state(Vec3(2.0, 0, 1.5)) == VoxelState::Free);
    BOOST_CHECK(map.state(Vec3(3.5, 0, 1.5)) == VoxelState::Unknown);  // behind the wall
    BOOST_CHECK_EQUAL(test::mirrorMismatches(map), 0u);
}

BOOST_AUTO_TEST_CASE(a_return_on_a_voxel_face_ends_in_the_voxel_behind_the_surface)
{
    // A wall whose face lies on the voxel boundary x = 3.0 (as every face of a voxel ground
    // truth does): z-depth 3.0 puts each return exactly on it, where float rounding alone
    // would pick the side. The rays enter layer [3.0, 3.1) there: that layer is the wall, and
    // the layer in front of it, [2.9, 3.0), is free space every ray crossed.
    const CameraIntrinsics k = CameraIntrinsics::fromFov(32, 24, 86.0, 57.0);
    const DepthImage img(k.width, k.height, 3.0f);
    OccupancyMap map(wallParams());
    map.insertDepthImage(img, k, cameraPose(), 0.1, 5.0);
    map.insertDepthImage(img, k, cameraPose(), 0.1, 5.0);
    octomap::KeySet gotFree, gotOcc;
    knownKeys(map, gotFree, gotOcc);
    const octomap::key_type wallKey = octomap::key_type(32768 + 30);
    BOOST_TEST(gotOcc.size() > 300u);
    for (const auto &key : gotOcc)
        BOOST_REQUIRE_EQUAL(key[0], wallKey);
    BOOST_CHECK(map.state(Vec3(2.95, 0, 1.5)) == VoxelState::Free);
    BOOST_CHECK(map.state(Vec3(3.05, 0, 1.5)) == VoxelState::Occupied);
    // The same for a point cloud of those returns.
    OccupancyMap cloudMap(wallParams());
    std::vector<Vec3> pts;
    for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u)
            pts.push_back(pixelPoint(k, u, v, 3.0));
    cloudMap.insertPointCloud(pts, kCamera, 5.0);
    cloudMap.insertPointCloud(pts, kCamera, 5.0);
    gotFree.clear();
    octomap::KeySet cloudOcc;
    knownKeys(cloudMap, gotFree, cloudOcc);
    BOOST_TEST(same(cloudOcc, gotOcc));
}

BOOST_AUTO_TEST_CASE(no_return_and_far_pixels_clear_up_to_max_range_only)
{
    const CameraIntrinsics k = CameraIntrinsics::fromFov(16, 12, 86.0, 57.0);
    DepthImage img(k.width, k.height, 0.0f);  // no return anywhere...
    for (int u = 0; u < k.width; ++u)
        img.at(u, 0) = std::numeric_limits<float>::infinity();
    img.at(3, 3) = 9.0f;  // ...or beyond maxRange
    img.at(4, 4) = std::nanf("");
    const double maxRange = 2.0;
    std::vector<Vec3> ends;
    for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u)
        {
            // each ray ends at range maxRange (its z-depth is shorter off the optical axis)
            const Vec3 unit = pixelPoint(k, u, v, 1.0) - kCamera;
            ends.push_back(pixelPoint(k, u, v, maxRange / unit.norm()));
        }
    // clearing rays mark every cell up to (not including) their end cell, nothing occupied
    octomap::KeySet refFree;
    octomap::OcTree ref(0.1);
    octomap::KeyRay ray;
    for (const Vec3 &e : ends)
    {
        BOOST_REQUIRE(ref.computeRayKeys(octomap::point3d(0, 0, 1.5),
                                         octomap::point3d(float(e.x()), float(e.y()), float(e.z())),
                                         ray));
        refFree.insert(ray.begin(), ray.end());
    }

    OccupancyMap map(wallParams());
    map.insertDepthImage(img, k, cameraPose(), 0.1, maxRange);
    octomap::KeySet gotFree, gotOcc;
    knownKeys(map, gotFree, gotOcc);
    BOOST_CHECK(gotOcc.empty());
    BOOST_CHECK(same(gotFree, refFree));
    BOOST_CHECK(map.state(Vec3(1.5, 0, 1.5)) == VoxelState::Free);
    BOOST_CHECK(map.state(Vec3(2.2, 0, 1.5)) == VoxelState::Unknown);
    // nothing is cleared beyond the range, not even at the image's corners (a corner ray at
    // z-depth maxRange is 1.47 x maxRange long)
    const double halfDiagonal = 0.5 * std::sqrt(3.0) * map.resolution();
    for (const auto &key : gotFree)
    {
        const octomap::point3d c = ref.keyToCoord(key);
        BOOST_CHECK_LE((Vec3(c.x(), c.y(), c.z()) - kCamera).norm(), maxRange + halfDiagonal);
    }
}

BOOST_AUTO_TEST_CASE(pixels_closer_than_min_range_are_ignored)
{
    const CameraIntrinsics k = CameraIntrinsics::fromFov(16, 12, 86.0, 57.0);
    DepthImage img(k.width, k.height, 0.2f);  // range below 0.3 m even at the corners
    OccupancyMap map(wallParams());
    map.insertDepthImage(img, k, cameraPose(), 0.3, 5.0);
    BOOST_CHECK_EQUAL(map.knownVoxelCount(), 0u);
    BOOST_CHECK_EQUAL(map.octree().size(), 0u);
    BOOST_CHECK(map.takeChanges().empty());
}

BOOST_AUTO_TEST_CASE(point_cloud_equals_depth_image_of_the_same_points)
{
    const CameraIntrinsics k = CameraIntrinsics::fromFov(24, 16, 86.0, 57.0);
    DepthImage img(k.width, k.height);
    std::vector<Vec3> pts;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> depth(1.0, 4.0);
    for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u)
        {
            const double d = (u * 7 + v * 3) % 11 == 0 ? 7.0 : depth(rng);  // some beyond range
            img.at(u, v) = float(d);
            pts.push_back(pixelPoint(k, u, v, d));
        }
    OccupancyMap a(wallParams()), b(wallParams());
    a.insertDepthImage(img, k, cameraPose(), 0.1, 5.0);
    a.insertDepthImage(img, k, cameraPose(), 0.1, 5.0);
    std::vector<Vec3> cloud;
    for (const Vec3 &p : pts)
    {
        // both bound the range; hand the cloud only points within the image's
        if ((p - kCamera).norm() <= 5.0)
            cloud.push_back(p);
    }
    b.insertPointCloud(cloud, kCamera, 100.0);
    b.insertPointCloud(cloud, kCamera, 100.0);
    BOOST_CHECK_GT(a.knownVoxelCount(), 1000u);
    // far pixels only clear in a; the hit cells must agree exactly and b's free cells are a's
    octomap::KeySet fa, oa, fb, ob;
    knownKeys(a, fa, oa);
    knownKeys(b, fb, ob);
    BOOST_CHECK_GT(oa.size(), 100u);
    BOOST_CHECK(same(oa, ob));
    BOOST_CHECK_GT(fa.size(), fb.size());
    std::size_t missing = 0;
    for (const auto &key : fb)
        missing += fa.count(key) == 0;
    BOOST_CHECK_EQUAL(missing, 0u);

    // points beyond maxRange only clear: nothing occupied 3 m away
    OccupancyMap c(wallParams());
    c.insertPointCloud({Vec3(4.0, 0, 1.5)}, kCamera, 3.0);
    c.insertPointCloud({Vec3(4.0, 0, 1.5)}, kCamera, 3.0);
    BOOST_CHECK(c.state(Vec3(2.5, 0, 1.5)) == VoxelState::Free);
    BOOST_CHECK(c.state(Vec3(4.0, 0, 1.5)) == VoxelState::Unknown);
    BOOST_CHECK(c.state(Vec3(3.05, 0, 1.5)) == VoxelState::Unknown);
}

namespace
{
    /// A depth image of the plane x = faceX (y -1 .. 3, z 0 .. 2.5) from pose T; 0 elsewhere.
    DepthImage faceImage(const CameraIntrinsics &k, const Eigen::Isometry3d &T, double faceX)
    {
        DepthImage img(k.width, k.height);  // 0: no return
        for (int v = 0; v < k.height; ++v)
            for (int u = 0; u < k.width; ++u)
            {
                const Vec3 r =
                    T.linear() * Vec3((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
                if (r.x() <= 1e-9)
                    continue;
                const double depth = (faceX - T.translation().x()) / r.x();  // z-depth
                const Vec3 q = T.translation() + depth * r;
                if (q.y() >= -1.0 && q.y() <= 3.0 && q.z() >= 0.0 && q.z() <= 2.5)
                    img.at(u, v) = float(depth);
            }
        return img;
    }

    /// The face x = 2.425 of a 0.15 m wall, a quarter voxel short of the centres of the layer
    /// x in [2.4, 2.5). Two head-on point-cloud scans make that layer occupied at z 1.05,
    /// y -0.5 .. 0.5. Then a robot flies along the wall 0.125 m from its face, looking along it
    /// (+y), a depth frame (96 x 64, 86 deg) every 0.2 m from y = -3 to -1: its rays meet the
    /// face at 85-88 deg from the normal and cross the layer's free quarter for their last metre.
    std::unique_ptr<OccupancyMap> grazedWall(double grazingDeg)
    {
        MapParams p = wallParams();
        p.sensor.grazingIncidenceDeg = grazingDeg;
        auto map = std::make_unique<OccupancyMap>(p);
        std::vector<Vec3> headOn;
        for (int i = 0; i <= 50; ++i)
            headOn.push_back(Vec3(2.425, -0.5 + 0.02 * i, 1.05));
        for (int i = 0; i < 2; ++i)
            map->insertPointCloud(headOn, Vec3(1.0, 0.0, 1.05), 10.0);
        const CameraIntrinsics k = CameraIntrinsics::fromFov(96, 64, 86.0, 60.0);
        for (int i = 0; i <= 10; ++i)
        {
            const Eigen::Isometry3d T =
                bodyPose(Vec3(2.3, -3.0 + 0.2 * i, 1.05), M_PI / 2) * opticalToBody();
            map->insertDepthImage(faceImage(k, T, 2.425), k, T, 0.1, 5.0);
        }
        return map;
    }

    int occupiedAlongTheFace(const OccupancyMap &m)
    {
        int n = 0;
        for (int j = 0; j < 10; ++j)
            n += m.state(Vec3(2.45, -0.45 + 0.1 * j, 1.05)) == VoxelState::Occupied;
        return n;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(rays_grazing_a_thin_walls_face_do_not_open_a_hole_in_it)
{
    // By default (75 deg) the grazing rays leave the face's occupied voxels alone: all 10 stay.
    BOOST_TEST(occupiedAlongTheFace(*grazedWall(SensorModel().grazingIncidenceDeg)) == 10);
    // OctoMap's rule (90: every ray frees what it crosses): the same frames carve the wall.
    BOOST_TEST(occupiedAlongTheFace(*grazedWall(90.0)) < 5);
}

BOOST_AUTO_TEST_CASE(rays_that_meet_a_surface_head_on_free_what_they_cross)
{
    // The wall of rays_grazing_... gone, a camera 1.5 m west of it looks east at a surface
    // 2 m behind it: its rays meet that surface within 50 deg of the normal and free the
    // layer (from clamped, +3.48 log-odds, six misses of -0.62 take it below 0).
    const auto map = grazedWall(SensorModel().grazingIncidenceDeg);
    const CameraIntrinsics k = CameraIntrinsics::fromFov(96, 64, 86.0, 60.0);
    const Eigen::Isometry3d T = bodyPose(Vec3(0.9, 0.0, 1.05), 0.0) * opticalToBody();
    for (int i = 0; i < 6; ++i)
        map->insertDepthImage(DepthImage(k.width, k.height, 3.5f), k, T, 0.1, 5.0);
    BOOST_TEST(occupiedAlongTheFace(*map) == 0);
    for (int j = 0; j < 10; ++j)
        BOOST_TEST((map->state(Vec3(2.45, -0.45 + 0.1 * j, 1.05)) == VoxelState::Free));
}

BOOST_AUTO_TEST_CASE(mirror_stays_equal_to_octree_under_random_insertions)
{
    MapParams p = wallParams();
    p.bounds = Box3(Vec3(-2, -2, 0), Vec3(2, 2, 2));
    p.mapBeyondBounds = true;  // rays leave the mirror too
    OccupancyMap map(p);
    test::fillRandom(map, 11, 10);
    test::RandomScans scans(5);
    for (int i = 0; i < 12; ++i)
    {
        scans.insertInto({&map});
        BOOST_REQUIRE_EQUAL(test::mirrorMismatches(map), 0u);
    }
}

BOOST_AUTO_TEST_CASE(bad_depth_inputs_throw_and_leave_the_map_unchanged)
{
    OccupancyMap map(wallParams());
    const CameraIntrinsics k = CameraIntrinsics::fromFov(16, 12, 86.0, 57.0);
    DepthImage img(k.width, k.height, 2.0f);
    map.insertDepthImage(img, k, cameraPose(), 0.1, 5.0);
    const Snapshot before(map);
    BOOST_REQUIRE_GT(before.known, 0u);

    Eigen::Isometry3d nanPose = cameraPose();
    nanPose.translation().x() = kNaN;
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, k, nanPose, 0.1, 5.0), InvalidInput,
                          MessageHas{"T_world_optical"});
    Eigen::Isometry3d infPose = cameraPose();
    infPose.linear()(0, 0) = std::numeric_limits<double>::infinity();
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, k, infPose, 0.1, 5.0), InvalidInput,
                          MessageHas{"T_world_optical"});
    Eigen::Isometry3d scaled = cameraPose();
    scaled.linear() *= 2.0;
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, k, scaled, 0.1, 5.0), InvalidInput,
                          MessageHas{"rigid"});
    DepthImage wrongSize(k.width + 1, k.height, 2.0f);
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(wrongSize, k, cameraPose(), 0.1, 5.0), InvalidInput,
                          MessageHas{"intrinsics"});
    DepthImage shortVec = img;
    shortVec.depth.pop_back();
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(shortVec, k, cameraPose(), 0.1, 5.0), InvalidInput,
                          MessageHas{"depth values"});
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, k, cameraPose(), 0.0, 5.0), InvalidInput,
                          MessageHas{"minRange"});
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, k, cameraPose(), -1.0, 5.0), InvalidInput,
                          MessageHas{"minRange"});
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, k, cameraPose(), 3.0, 2.0), InvalidInput,
                          MessageHas{"maxRange"});
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, k, cameraPose(), 0.1, kNaN), InvalidInput,
                          MessageHas{"finite"});
    DepthImage negative = img;
    negative.at(5, 6) = -1.0f;
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(negative, k, cameraPose(), 0.1, 5.0), InvalidInput,
                          MessageHas{"(5, 6)"});
    CameraIntrinsics badK = k;
    badK.fx = 0.0;
    BOOST_CHECK_EXCEPTION(map.insertDepthImage(img, badK, cameraPose(), 0.1, 5.0), InvalidInput,
                          MessageHas{"focal"});
    BOOST_CHECK_EXCEPTION(map.insertPointCloud({Vec3(1, 0, 1), Vec3(kNaN, 0, 1)}, kCamera, 5.0),
                          InvalidInput, MessageHas{"point 1"});
    BOOST_CHECK_EXCEPTION(map.insertPointCloud({Vec3(1, 0, 1)}, Vec3(0, kNaN, 0), 5.0),
                          InvalidInput, MessageHas{"origin"});
    BOOST_CHECK_EXCEPTION(map.insertPointCloud({Vec3(1, 0, 1)}, kCamera, 0.0), InvalidInput,
                          MessageHas{"maxRange"});
    BOOST_CHECK(Snapshot(map) == before);
}

// By default a scan maps only the grid (MapParams::mapBeyondBounds): the same grid states, changes
// and distance field as mapping beyond it, and no octree voxel outside the bounds.
BOOST_AUTO_TEST_CASE(rays_beyond_the_bounds_are_mapped_only_when_asked)
{
    MapParams p = wallParams();
    p.bounds = Box3(Vec3(-2, -2, 0), Vec3(2, 2, 2));
    MapParams beyond = p;
    beyond.mapBeyondBounds = true;
    OccupancyMap gridOnly(p), full(beyond);
    test::RandomScans scans(9);
    for (int i = 0; i < 12; ++i)
    {
        scans.insertInto({&gridOnly, &full});
        BOOST_REQUIRE_EQUAL(gridOnly.takeChanges().size(), full.takeChanges().size());
    }
    BOOST_TEST((test::Snapshot(gridOnly).states == test::Snapshot(full).states));
    BOOST_TEST((test::fieldAtAllCells(gridOnly) == test::fieldAtAllCells(full)));
    BOOST_TEST(gridOnly.knownVoxelCount() == full.knownVoxelCount());
    BOOST_TEST(gridOnly.knownVoxelCount() > 1000u);
    BOOST_TEST(test::mirrorMismatches(gridOnly) == 0u);
    auto leavesOutside = [&](const OccupancyMap &m)
    {
        std::size_t out = 0;
        const Box3 grown(p.bounds.min() - Vec3::Constant(1e-6),
                         p.bounds.max() + Vec3::Constant(1e-6));
        for (auto it = m.octree().begin_leafs(), end = m.octree().end_leafs(); it != end; ++it)
        {
            const double h = 0.5 * it.getSize();
            const Vec3 c(it.getX(), it.getY(), it.getZ());
            out += !grown.contains(Box3(c - Vec3::Constant(h), c + Vec3::Constant(h)));
        }
        return out;
    };
    BOOST_TEST(leavesOutside(gridOnly) == 0u);
    BOOST_TEST(leavesOutside(full) > 100u);  // the control: these rays do leave the grid
}
