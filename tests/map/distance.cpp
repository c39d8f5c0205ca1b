#define BOOST_TEST_MODULE MapDistance
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "map/MapTestUtil.h"

using namespace hire;

namespace
{
    MapParams distanceParams()
    {
        MapParams p;
        p.bounds = Box3(Vec3(-2, -2, 0), Vec3(2, 2, 2));
        p.maxDistance = 1.0;
        return p;
    }

    /// Occupied voxel centres of the octree inside the map bounds (pruned leaves expanded).
    std::vector<Vec3> occupiedCentres(const OccupancyMap &m)
    {
        std::vector<Vec3> out;
        const auto &t = m.octree();
        const double r = t.getResolution();
        for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it)
        {
            if (!t.isNodeOccupied(*it))
                continue;
            const int side = 1 << (t.getTreeDepth() - it.getDepth());
            const octomap::point3d c0 = t.keyToCoord(it.getIndexKey());
            for (int dz = 0; dz < side; ++dz)
                for (int dy = 0; dy < side; ++dy)
                    for (int dx = 0; dx < side; ++dx)
                    {
                        const Vec3 c = Vec3(c0.x(), c0.y(), c0.z()) + Vec3(dx, dy, dz) * r;
                        if (m.bounds().contains(c))
                            out.push_back(c);
                    }
        }
        return out;
    }

    /// Brute-force distance from the centre of p's voxel to the nearest occupied voxel centre.
    double bruteDistance(const OccupancyMap &m, const std::vector<Vec3> &occ, const Vec3 &p)
    {
        Eigen::Vector3i idx;
        BOOST_REQUIRE(m.toIndex(p, idx));
        const Vec3 c = m.indexCenter(idx);
        double best = m.params().maxDistance;
        for (const Vec3 &o : occ)
            best = std::min(best, (o - c).norm());
        return best;
    }

    /// Largest |distance() - brute force| over random points.
    double maxDistanceError(const OccupancyMap &m, std::uint64_t seed, int n)
    {
        const std::vector<Vec3> occ = occupiedCentres(m);
        BOOST_REQUIRE(!occ.empty());
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1.99, 1.99), uz(0.01, 1.99);
        double worst = 0.0;
        for (int i = 0; i < n; ++i)
        {
            const Vec3 p(u(rng), u(rng), uz(rng));
            worst = std::max(worst, std::abs(m.distance(p) - bruteDistance(m, occ, p)));
        }
        return worst;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(distance_agrees_with_brute_force_nearest_occupied_voxel)
{
    OccupancyMap map(distanceParams());
    test::fillRandom(map, 31, 12);
    const double err = maxDistanceError(map, 5, 400);
    BOOST_TEST_MESSAGE("max |distance - brute force| = " << err);
    BOOST_CHECK_LE(err, map.resolution());
    // saturation
    BOOST_CHECK_LE(map.distance(Vec3(0, 0, 1)), map.params().maxDistance);
    BOOST_CHECK_EQUAL(map.distance(Vec3(50, 0, 1)), map.params().maxDistance);
}

BOOST_AUTO_TEST_CASE(the_distance_stencil_equals_eight_distance_reads)
{
    // The trilinear stencil's values are distance() at the 8 voxel centres around p, inside the
    // grid, across its faces and far outside; f is p's place among them.
    OccupancyMap map(distanceParams());
    test::fillRandom(map, 31, 12);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-2.3, 2.3), height(-0.3, 2.3);
    std::vector<Vec3> points{Vec3(-2.0, -2.0, 0.0), Vec3(1.95, 1.95, 1.95), Vec3(50.0, 0.0, 1.0),
                             Vec3(1e12, -1e12, 1e15)};
    for (int i = 0; i < 300; ++i)
        points.emplace_back(coord(rng), coord(rng), height(rng));
    const double res = map.resolution();
    int mismatches = 0;
    for (const Vec3 &p : points)
    {
        double c[2][2][2];
        Vec3 f;
        map.distanceStencil(p, c, f);
        const Vec3 u = p / res - Vec3::Constant(0.5);
        const Vec3 base = u.array().floor();
        BOOST_TEST((f - (u - base)).norm() == 0.0);
        BOOST_TEST(((f.array() >= 0.0).all() && (f.array() < 1.0).all()));
        for (int ix = 0; ix < 2; ++ix)
            for (int iy = 0; iy < 2; ++iy)
                for (int iz = 0; iz < 2; ++iz)
                    mismatches += c[ix][iy][iz] !=
                                  map.distance((base + Vec3(ix + 0.5, iy + 0.5, iz + 0.5)) * res);
    }
    BOOST_TEST(mismatches == 0);
    double c[2][2][2];
    Vec3 f;
    BOOST_CHECK_THROW(
        map.distanceStencil(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 1), c, f),
        InvalidInput);
}

BOOST_AUTO_TEST_CASE(distance_follows_insertions_and_removals)
{
    OccupancyMap map(distanceParams());
    map.setBox(map.bounds(), VoxelState::Free);
    BOOST_CHECK_EQUAL(map.distance(Vec3(0.05, 0.05, 1.05)), 1.0);
    map.setBox(Box3(Vec3(0.5, -2, 0), Vec3(0.6, 2, 2)), VoxelState::Occupied);  // wall x = 0.55
    BOOST_CHECK_CLOSE(map.distance(Vec3(0.05, 0.05, 1.05)), 0.5, 1e-4);
    BOOST_CHECK_EQUAL(map.distance(Vec3(0.55, 0.05, 1.05)), 0.0);
    BOOST_CHECK_LE(maxDistanceError(map, 6, 200), map.resolution());
    // gradient points away from the wall, with unit slope
    const Vec3 g = map.distanceGradient(Vec3(0.05, 0.05, 1.05));
    BOOST_CHECK_CLOSE(g.x(), -1.0, 1e-3);
    BOOST_CHECK_SMALL(g.y(), 1e-6);
    BOOST_CHECK_SMALL(g.z(), 1e-6);
    // removing the wall (to unknown) restores the saturated field
    map.setBox(Box3(Vec3(0.5, -2, 0), Vec3(0.6, 2, 2)), VoxelState::Unknown);
    BOOST_CHECK_EQUAL(map.distance(Vec3(0.05, 0.05, 1.05)), 1.0);
    BOOST_CHECK(map.state(Vec3(0.55, 0, 1)) == VoxelState::Unknown);
    // a depth image of a wall makes it an obstacle of the field; its cells were clamped free
    // (log-odds -1.99), so it takes four hits of +0.85 to pass the 0.8 threshold (1.39)
    const CameraIntrinsics k = CameraIntrinsics::fromFov(32, 24, 86.0, 57.0);
    const DepthImage img(k.width, k.height, 1.25f);
    const auto pose = bodyPose(Vec3(-0.5, 0, 1), 0.0) * opticalToBody();
    for (int i = 0; i < 3; ++i)
        map.insertDepthImage(img, k, pose, 0.1, 3.0);
    BOOST_CHECK(map.state(Vec3(0.75, 0, 1)) == VoxelState::Free);
    map.insertDepthImage(img, k, pose, 0.1, 3.0);
    BOOST_CHECK(map.state(Vec3(0.75, 0, 1)) == VoxelState::Occupied);
    BOOST_CHECK_CLOSE(map.distance(Vec3(0.25, 0.05, 1.05)), 0.5, 1e-4);
    BOOST_CHECK_LE(maxDistanceError(map, 7, 200), map.resolution());
}

BOOST_AUTO_TEST_CASE(disabled_or_unknown_as_occupied_fields)
{
    MapParams p = distanceParams();
    p.distanceField = false;
    OccupancyMap off(p);
    off.setBox(Box3(Vec3(0, 0, 0), Vec3(0.3, 0.3, 0.3)), VoxelState::Occupied);
    BOOST_CHECK_EQUAL(off.distance(Vec3(0.1, 0.1, 0.1)), p.maxDistance);
    BOOST_CHECK(off.distanceGradient(Vec3(0.1, 0.1, 0.1)).isZero());
    BOOST_CHECK_EQUAL(off.knownVoxelCount(), 27u);  // change detection still feeds the mirror

    p.distanceField = true;
    p.unknownAsOccupiedInDistance = true;
    OccupancyMap pess(p);
    BOOST_CHECK_EQUAL(pess.distance(Vec3(0.05, 0.05, 1.05)), 0.0);  // all unknown
    pess.setBox(Box3(Vec3(-0.5, -0.5, 0.5), Vec3(0.5, 0.5, 1.5)), VoxelState::Free);
    BOOST_CHECK_CLOSE(pess.distance(Vec3(0.05, 0.05, 1.05)), 0.5, 1e-4);
    pess.setBox(Box3(Vec3(-0.5, -0.5, 0.5), Vec3(0.5, 0.5, 1.5)), VoxelState::Unknown);
    BOOST_CHECK_EQUAL(pess.distance(Vec3(0.05, 0.05, 1.05)), 0.0);
}

namespace
{
    /// One seeded depth scan from a random pose (random depths, some without return), inserted
    /// into each of maps. Unlike test::RandomScans its depths mostly end within the 2 m range,
    /// so voxels are hit repeatedly and become obstacles of the field.
    void insertScan(std::initializer_list<OccupancyMap *> maps, std::mt19937_64 &rng)
    {
        const CameraIntrinsics k = CameraIntrinsics::fromFov(24, 16, 86.0, 57.0);
        std::uniform_real_distribution<double> u(-1.5, 1.5), uz(0.3, 1.7), yaw(-M_PI, M_PI),
            depth(0.3, 2.5);
        DepthImage img(k.width, k.height, 0.0f);
        for (int v = 0; v < k.height; ++v)
            for (int c = 0; c < k.width; ++c)
                img.at(c, v) = (c + v) % 7 == 0 ? 0.0f : float(depth(rng));
        const auto pose = bodyPose(Vec3(u(rng), u(rng), uz(rng)), yaw(rng)) * opticalToBody();
        for (OccupancyMap *m : maps)
            m->insertDepthImage(img, k, pose, 0.1, 2.0);
    }
}  // namespace

// The field is updated when it is read, with every change since its last read: read once after
// many scans and a removal it equals the field read after every scan.
BOOST_AUTO_TEST_CASE(a_field_read_after_many_scans_equals_one_read_after_every_scan)
{
    OccupancyMap eager(distanceParams()), deferred(distanceParams());
    std::mt19937_64 rng(17);
    for (int i = 0; i < 40; ++i)
    {
        insertScan({&eager, &deferred}, rng);
        eager.distance(Vec3(0, 0, 1));  // brings the field up to date
        if (i == 25)                    // a removal with scans still pending in `deferred`
            for (OccupancyMap *m : {&eager, &deferred})
                m->setBox(Box3(Vec3(-1, -1, 0.5), Vec3(0, 0, 1.5)), VoxelState::Unknown);
    }
    const std::vector<double> a = test::fieldAtAllCells(eager), b = test::fieldAtAllCells(deferred);
    BOOST_REQUIRE_EQUAL(a.size(), b.size());
    std::size_t differ = 0, obstacles = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        differ += a[i] != b[i] ? 1 : 0;
        obstacles += a[i] == 0.0 ? 1 : 0;
    }
    BOOST_TEST(obstacles > 20u);  // the scans did map obstacles (50 with these seeds)
    BOOST_TEST(differ == 0u);
    BOOST_CHECK_LE(maxDistanceError(deferred, 8, 200), deferred.resolution());
}

// Const reads are thread-safe: threads that read a field with changes pending (the first read
// updates it) all see the up-to-date field.
BOOST_AUTO_TEST_CASE(concurrent_reads_of_a_field_with_pending_changes_agree)
{
    OccupancyMap reference(distanceParams()), shared(distanceParams());
    std::mt19937_64 rng(23);
    for (int i = 0; i < 10; ++i)
        insertScan({&reference, &shared}, rng);
    const std::vector<double> expected = test::fieldAtAllCells(reference);
    std::vector<std::vector<double>> seen(4);
    std::vector<std::thread> threads;
    for (auto &s : seen)
        threads.emplace_back([&shared, &s] { s = test::fieldAtAllCells(shared); });
    for (auto &t : threads)
        t.join();
    for (const auto &s : seen)
        BOOST_TEST((s == expected));
}
