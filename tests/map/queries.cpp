#define BOOST_TEST_MODULE MapQueries
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "map/MapTestUtil.h"

using namespace hire;
using hire::test::MessageHas;

namespace
{
    const double kRes = 0.1;

    MapParams queryParams()
    {
        MapParams p;
        p.bounds = Box3(Vec3(-3, -3, 0), Vec3(3, 3, 2));
        p.distanceField = false;
        return p;
    }

    bool blocks(VoxelState s, UnknownPolicy policy)
    {
        return s == VoxelState::Occupied ||
               (s == VoxelState::Unknown && policy == UnknownPolicy::Occupied);
    }

    /// Brute force by point sampling: a lattice over the closed box with spacing below half a
    /// voxel, corners included, visits every voxel that contains a point of the box.
    bool sampledBoxFree(const OccupancyMap &m, const Vec3 &c, const Vec3 &h, UnknownPolicy policy)
    {
        Eigen::Vector3i n;
        for (int i = 0; i < 3; ++i)
            n[i] = int(std::ceil(2.0 * h[i] / (0.45 * kRes)));
        for (int z = 0; z <= n.z(); ++z)
            for (int y = 0; y <= n.y(); ++y)
                for (int x = 0; x <= n.x(); ++x)
                {
                    const Eigen::Array3d f(n.x() ? double(x) / n.x() : 0.5,
                                           n.y() ? double(y) / n.y() : 0.5,
                                           n.z() ? double(z) / n.z() : 0.5);
                    const Vec3 q = c - h + (2.0 * h.array() * f).matrix();
                    if (blocks(test::referenceState(m, q), policy))
                        return false;
                }
        return true;
    }

    /// Exact brute force for a sweep: every blocking voxel near the segment is tested for
    /// intersection with the swept box (segment against the voxel grown by h, slab method).
    bool sweptFree(const OccupancyMap &m, const Vec3 &a, const Vec3 &b, const Vec3 &h,
                   UnknownPolicy policy)
    {
        const Vec3 lo = a.cwiseMin(b) - h, hi = a.cwiseMax(b) + h;
        const Eigen::Vector3i k0 = (lo / kRes).array().floor().cast<int>() - 1;
        const Eigen::Vector3i k1 = (hi / kRes).array().floor().cast<int>() + 1;
        for (int kz = k0.z(); kz <= k1.z(); ++kz)
            for (int ky = k0.y(); ky <= k1.y(); ++ky)
                for (int kx = k0.x(); kx <= k1.x(); ++kx)
                {
                    const Vec3 cmin = Vec3(kx, ky, kz) * kRes;
                    if (!blocks(test::referenceState(m, cmin + Vec3::Constant(kRes / 2)), policy))
                        continue;
                    const Vec3 emin = cmin - h, emax = cmin + Vec3::Constant(kRes) + h;
                    double t0 = 0.0, t1 = 1.0;
                    bool hit = true;
                    for (int i = 0; i < 3 && hit; ++i)
                    {
                        const double d = b[i] - a[i];
                        if (d == 0.0)
                            hit = a[i] >= emin[i] && a[i] <= emax[i];
                        else
                        {
                            double ta = (emin[i] - a[i]) / d, tb = (emax[i] - a[i]) / d;
                            if (ta > tb)
                                std::swap(ta, tb);
                            t0 = std::max(t0, ta);
                            t1 = std::min(t1, tb);
                            hit = t0 <= t1;
                        }
                    }
                    if (hit)
                        return false;
                }
        return true;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(box_free_agrees_with_sampling_on_1000_random_queries)
{
    OccupancyMap map(queryParams());
    test::fillRandom(map, 21);
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> ux(-3.2, 3.2), uz(-0.2, 2.2), uh(0.0, 0.4);
    int freeCount = 0, blocked = 0;
    for (int i = 0; i < 1000; ++i)
    {
        const Vec3 c(ux(rng), ux(rng), uz(rng));
        const Vec3 h = i % 3 == 0 ? Vec3(0.25, 0.25, 0.15) : Vec3(uh(rng), uh(rng), uh(rng));
        const auto policy = i % 2 ? UnknownPolicy::Occupied : UnknownPolicy::Free;
        const bool got = map.isBoxFree(c, h, policy);
        BOOST_CHECK_EQUAL(got, sampledBoxFree(map, c, h, policy));
        (got ? freeCount : blocked)++;
    }
    BOOST_CHECK_GT(freeCount, 150);  // both outcomes well represented
    BOOST_CHECK_GT(blocked, 150);
}

BOOST_AUTO_TEST_CASE(segment_free_agrees_with_exact_sweep_on_1000_random_queries)
{
    OccupancyMap map(queryParams());
    test::fillRandom(map, 22, 30);
    std::mt19937_64 rng(98);
    std::uniform_real_distribution<double> ux(-3.0, 3.0), uz(0.0, 2.0), ud(-1.0, 1.0), uh(0.0, 0.3);
    int freeCount = 0, blocked = 0;
    for (int i = 0; i < 1000; ++i)
    {
        const Vec3 a(ux(rng), ux(rng), uz(rng));
        const Vec3 b = a + Vec3(ud(rng), ud(rng), 0.5 * ud(rng)) * 1.5;
        const Vec3 h = i % 3 == 0 ? Vec3(0.25, 0.25, 0.15) : Vec3(uh(rng), uh(rng), uh(rng));
        const auto policy = i % 2 ? UnknownPolicy::Occupied : UnknownPolicy::Free;
        const bool got = map.isSegmentFree(a, b, h, policy);
        BOOST_CHECK_EQUAL(got, sweptFree(map, a, b, h, policy));
        (got ? freeCount : blocked)++;
        // a free sweep implies free end boxes
        if (got)
            BOOST_CHECK(map.isBoxFree(a, h, policy) && map.isBoxFree(b, h, policy));
    }
    BOOST_CHECK_GT(freeCount, 150);
    BOOST_CHECK_GT(blocked, 150);
}

BOOST_AUTO_TEST_CASE(sweep_catches_a_corner_that_resolution_steps_would_miss)
{
    OccupancyMap map(queryParams());
    map.setBox(Box3(Vec3(-1, -1, 0.5), Vec3(1, 1, 1.5)), VoxelState::Free);
    // one occupied voxel [0.3,0.4) x [0.0,0.1) x [1.0,1.1)
    map.setBox(Box3(Vec3(0.31, 0.01, 1.01), Vec3(0.39, 0.09, 1.09)), VoxelState::Occupied);
    const Vec3 h(0.05, 0.05, 0.05);
    // Moving along (1, 1), the box's (x min, y max) corner passes the voxel's (0.4, 0.0)
    // corner: they overlap only for t in [0.10, 0.15).
    const Vec3 a(0.42, -0.07, 1.05), b(0.62, 0.13, 1.05);
    int sampledBlocked = 0;
    for (int i = 0; i <= 3; ++i)  // steps of 0.094 m, no longer than the resolution
        sampledBlocked += !map.isBoxFree(a + (b - a) * (i / 3.0), h, UnknownPolicy::Occupied);
    BOOST_CHECK_EQUAL(sampledBlocked, 0);
    BOOST_CHECK(!sweptFree(map, a, b, h, UnknownPolicy::Occupied));
    BOOST_CHECK(!map.isSegmentFree(a, b, h, UnknownPolicy::Occupied));
    BOOST_CHECK(!map.isSegmentFree(b, a, h, UnknownPolicy::Occupied));
    // 5 cm lower the corner passes clear of the voxel
    const Vec3 down(0, 0.05, 0);
    BOOST_CHECK(sweptFree(map, a - down, b - down, h, UnknownPolicy::Occupied));
    BOOST_CHECK(map.isSegmentFree(a - down, b - down, h, UnknownPolicy::Occupied));
}

BOOST_AUTO_TEST_CASE(outside_bounds_is_unknown_and_policies_differ)
{
    OccupancyMap map(queryParams());
    map.setBox(map.bounds(), VoxelState::Free);
    const Vec3 h(0.25, 0.25, 0.15);
    BOOST_CHECK(map.isBoxFree(Vec3(0, 0, 1), h, UnknownPolicy::Occupied));
    // pokes out through the ceiling
    BOOST_CHECK(!map.isBoxFree(Vec3(0, 0, 1.9), h, UnknownPolicy::Occupied));
    BOOST_CHECK(map.isBoxFree(Vec3(0, 0, 1.9), h, UnknownPolicy::Free));
    BOOST_CHECK(map.isBoxFree(Vec3(50, 0, 1), h, UnknownPolicy::Free));
    BOOST_CHECK(!map.isBoxFree(Vec3(50, 0, 1), h, UnknownPolicy::Occupied));
    BOOST_CHECK(!map.isSegmentFree(Vec3(0, 0, 1), Vec3(4, 0, 1), h, UnknownPolicy::Occupied));
    BOOST_CHECK(map.isSegmentFree(Vec3(-1e6, 0, 1), Vec3(1e6, 0, 1), h, UnknownPolicy::Free));
    map.setBox(Box3(Vec3(0.5, -3, 0), Vec3(0.6, 3, 2)), VoxelState::Occupied);  // a wall
    BOOST_CHECK(!map.isSegmentFree(Vec3(-1e6, 0, 1), Vec3(1e6, 0, 1), h, UnknownPolicy::Free));
    BOOST_CHECK(map.isSegmentFree(Vec3(-1, 0, 1), Vec3(0, 0, 1), h, UnknownPolicy::Occupied));
    BOOST_CHECK(!map.isSegmentFree(Vec3(0, 0, 1), Vec3(1, 0, 1), h, UnknownPolicy::Occupied));
    // a zero-length sweep is the box check; zero half extents check the single voxel
    BOOST_CHECK(
        !map.isSegmentFree(Vec3(0.55, 0, 1), Vec3(0.55, 0, 1), Vec3::Zero(), UnknownPolicy::Free));
    BOOST_CHECK(map.isBoxFree(Vec3(0.45, 0, 1), Vec3::Zero(), UnknownPolicy::Occupied));
    BOOST_CHECK(!map.isBoxFree(Vec3(0.45, 0, 1), Vec3(0.06, 0, 0), UnknownPolicy::Occupied));
}

BOOST_AUTO_TEST_CASE(state_queries_and_bad_query_inputs)
{
    OccupancyMap map(queryParams());
    map.setBox(Box3(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5)), VoxelState::Occupied);
    map.setBox(Box3(Vec3(9, 9, 9), Vec3(9.2, 9.2, 9.2)), VoxelState::Free);  // outside bounds
    BOOST_CHECK(map.state(Vec3(0.25, 0.25, 0.25)) == VoxelState::Occupied);
    BOOST_CHECK(map.state(Vec3(0.75, 0.25, 0.25)) == VoxelState::Unknown);
    BOOST_CHECK(map.state(Vec3(9.1, 9.1, 9.1)) == VoxelState::Free);  // octree fallback
    BOOST_CHECK(map.state(Vec3(1e9, 0, 0)) == VoxelState::Unknown);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    BOOST_CHECK_EXCEPTION(map.state(Vec3(nan, 0, 0)), InvalidInput, MessageHas{"state"});
    BOOST_CHECK_EXCEPTION(map.isBoxFree(Vec3(0, nan, 0), Vec3::Ones(), UnknownPolicy::Free),
                          InvalidInput, MessageHas{"center"});
    BOOST_CHECK_EXCEPTION(map.isBoxFree(Vec3::Zero(), Vec3(-0.1, 0, 0), UnknownPolicy::Free),
                          InvalidInput, MessageHas{"half extents"});
    BOOST_CHECK_EXCEPTION(
        map.isSegmentFree(Vec3::Zero(), Vec3(0, 0, nan), Vec3::Ones(), UnknownPolicy::Free),
        InvalidInput, MessageHas{"end"});
}

BOOST_AUTO_TEST_CASE(grid_layers_hold_the_cell_states)
{
    OccupancyMap map(queryParams());
    map.setBox(Box3(Vec3(-1, -2, 0.5), Vec3(0.5, 1, 1.2)), VoxelState::Free);
    map.setBox(Box3(Vec3(0, 0, 0.8), Vec3(0.3, 0.6, 0.9)), VoxelState::Occupied);
    const Eigen::Vector3i n = map.gridSize();
    std::size_t differ = 0, occupied = 0;
    for (int z = 0; z < n.z(); ++z)
    {
        const std::uint8_t *layer = map.gridLayer(z);
        for (int y = 0; y < n.y(); ++y)
            for (int x = 0; x < n.x(); ++x)
            {
                const VoxelState s = VoxelState(layer[std::size_t(y) * n.x() + x]);
                differ += s != map.stateAt({x, y, z});
                occupied += s == VoxelState::Occupied;
            }
    }
    BOOST_TEST(differ == 0u);
    BOOST_TEST(occupied > 0u);
    BOOST_CHECK_EXCEPTION(map.gridLayer(-1), InvalidInput, MessageHas{"gridLayer"});
    BOOST_CHECK_EXCEPTION(map.gridLayer(n.z()), InvalidInput, MessageHas{"gridLayer"});
}
