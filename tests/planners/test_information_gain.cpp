#define BOOST_TEST_MODULE InformationGain
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "hire/planners/hire/InformationGain.h"

using hire::Box3;
using hire::InvalidInput;
using hire::OccupancyMap;
using hire::Vec3;
using hire::VoxelState;
using hire::planners::InformationGain;
using hire::planners::InformationGainParams;
using hire::planners::YawGains;

namespace
{
    std::unique_ptr<OccupancyMap> makeMap(const Vec3 &lo, const Vec3 &hi)
    {
        hire::MapParams p;
        p.resolution = 0.1;
        p.bounds = Box3(lo, hi);
        p.distanceField = false;
        return std::make_unique<OccupancyMap>(p);
    }

    double binYaw(int i, int bins)
    {
        return 2.0 * M_PI * i / bins;
    }

    /// The stated accuracy of evaluate() against the exact count: relative error <= relTol on
    /// every checked bin that sees at least 5 % of the largest bin, absolute error <= relTol
    /// times the largest bin elsewhere. Returns the worst relative error seen on large bins.
    double checkAgainstBruteForce(const InformationGain &ig, const OccupancyMap &map, const Vec3 &p,
                                  int binStep, double relTol)
    {
        const YawGains g = ig.evaluate(map, p);
        const int bins = int(g.bins());
        std::vector<double> exact(std::size_t(bins), -1.0);
        double largest = 0.0;
        for (int i = 0; i < bins; i += binStep)
        {
            exact[std::size_t(i)] = double(ig.bruteForce(map, p, binYaw(i, bins)));
            largest = std::max(largest, exact[std::size_t(i)]);
        }
        double worst = 0.0;
        for (int i = 0; i < bins; i += binStep)
        {
            const double e = exact[std::size_t(i)], a = g[std::size_t(i)];
            BOOST_TEST_MESSAGE("bin " << i << ": evaluate " << a << " exact " << e);
            if (e >= 0.05 * largest && e > 0)
            {
                worst = std::max(worst, std::abs(a - e) / e);
                BOOST_TEST(std::abs(a - e) <= relTol * e);
            }
            else
                BOOST_TEST(std::abs(a - e) <= relTol * largest);
        }
        return worst;
    }

    bool throwsNaming(const std::function<void()> &f, const std::string &name)
    {
        try
        {
            f();
        }
        catch (const InvalidInput &e)
        {
            return std::string(e.what()).find(name) != std::string::npos;
        }
        return false;
    }

    /// A 10 x 8 x 3 m room with 0.1 m walls, explored (free) for x < 5, unknown beyond with
    /// some furniture (occupied boxes) in the unknown half.
    std::unique_ptr<OccupancyMap> halfExploredRoom()
    {
        auto map = makeMap(Vec3(0, 0, 0), Vec3(10, 8, 3));
        map->setBox(Box3(Vec3(0, 0, 0), Vec3(10, 8, 3)), VoxelState::Occupied);
        map->setBox(Box3(Vec3(0.1, 0.1, 0.1), Vec3(9.9, 7.9, 2.9)), VoxelState::Unknown);
        map->setBox(Box3(Vec3(0.1, 0.1, 0.1), Vec3(5.0, 7.9, 2.9)), VoxelState::Free);
        map->setBox(Box3(Vec3(6.0, 2.0, 0.0), Vec3(6.6, 3.5, 1.2)), VoxelState::Occupied);
        map->setBox(Box3(Vec3(7.0, 5.0, 0.0), Vec3(7.3, 5.3, 3.0)), VoxelState::Occupied);
        map->setBox(Box3(Vec3(2.0, 6.0, 0.0), Vec3(3.0, 7.0, 0.8)), VoxelState::Occupied);
        return map;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(open_unknown_space_counts_the_frustum_volume)
{
    // All unknown, far from the bounds: every bin sees the sphere-capped pyramid, of solid
    // angle 4 asin(sin(hfov/2) sin(vfov/2)) and volume solidAngle * r^3 / 3.
    auto map = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 5));
    InformationGain ig;
    const Vec3 p(6.05, 6.05, 2.55);  // a voxel centre
    const YawGains g = ig.evaluate(*map, p);
    BOOST_REQUIRE_EQUAL(g.bins(), 32u);
    const double omega =
        4.0 * std::asin(std::sin(43.0 * M_PI / 180.0) * std::sin(28.5 * M_PI / 180.0));
    const double expected = omega * 125.0 / 3.0 / 1e-3;  // voxels of 1e-3 m^3
    for (std::size_t i = 0; i < g.bins(); ++i)
        BOOST_TEST(std::abs(g[i] - expected) < 0.02 * expected);
    checkAgainstBruteForce(ig, *map, p, 8, 0.01);
}

BOOST_AUTO_TEST_CASE(vertical_limit_of_the_pinhole_is_exact)
{
    // Known-free space with a one-voxel unknown layer 1 m above the camera: the layer is seen
    // only where the forward distance f >= 1 / tan(28.5 deg), which depends on the yaw; free
    // space occludes nothing, so only the frustum decides and agreement must be near exact.
    auto map = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 4));
    map->setBox(map->bounds(), VoxelState::Free);
    map->setBox(Box3(Vec3(0, 0, 2.5), Vec3(12, 12, 2.6)), VoxelState::Unknown);
    InformationGain ig;
    const Vec3 p(6.05, 6.05, 1.55);
    BOOST_TEST(checkAgainstBruteForce(ig, *map, p, 3, 0.01) < 0.01);
    BOOST_TEST(ig.evaluate(*map, p)[0] > 1000.0);
}

BOOST_AUTO_TEST_CASE(wall_hides_the_unknown_region_behind_it)
{
    auto map = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 3));
    map->setBox(map->bounds(), VoxelState::Free);
    map->setBox(Box3(Vec3(8, 0, 0), Vec3(12, 12, 3)), VoxelState::Unknown);
    map->setBox(Box3(Vec3(7.0, 0, 0), Vec3(7.2, 12, 3)), VoxelState::Occupied);
    InformationGain ig;
    const Vec3 p(5.05, 6.05, 1.55);
    const YawGains closed = ig.evaluate(*map, p);
    BOOST_TEST(closed[0] == 0.0);  // facing the wall: everything unknown is behind it
    BOOST_TEST(ig.bruteForce(*map, p, 0.0) == 0u);
    BOOST_TEST(closed.best().second == 0.0);

    // A door 1 m wide and 2 m high: only what is seen through it counts.
    map->setBox(Box3(Vec3(7.0, 5.5, 0.1), Vec3(7.2, 6.5, 2.1)), VoxelState::Free);
    const YawGains open = ig.evaluate(*map, p);
    BOOST_TEST(open[0] > 1000.0);
    BOOST_TEST(open[16] == 0.0);  // facing away
    // The worst case of the occlusion approximation: every shadow edge is the door's, seen at
    // 2 m; measured 4.4 % on the bin that sees the door at the edge of the field of view.
    checkAgainstBruteForce(ig, *map, p, 2, 0.07);
    // Without the wall the same view sees much more: the wall really occludes.
    map->setBox(Box3(Vec3(7.0, 0, 0), Vec3(7.2, 12, 3)), VoxelState::Free);
    BOOST_TEST(ig.evaluate(*map, p)[0] > 3.0 * open[0]);
}

BOOST_AUTO_TEST_CASE(half_explored_room_agrees_with_brute_force)
{
    auto map = halfExploredRoom();
    InformationGain ig;
    // At a voxel centre, and off-centre (the camera is placed at its voxel's centre).
    const double worstCentre = checkAgainstBruteForce(ig, *map, Vec3(3.05, 4.05, 1.25), 2, 0.05);
    const double worstOff = checkAgainstBruteForce(ig, *map, Vec3(4.37, 3.21, 1.58), 2, 0.08);
    BOOST_TEST_MESSAGE("worst relative error: centre " << worstCentre << ", off-centre "
                                                       << worstOff);
}

BOOST_AUTO_TEST_CASE(random_clutter_agrees_with_brute_force)
{
    // Random occupied boxes and a random mix of free and unknown voxels.
    auto map = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 3));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 80; ++k)
    {
        const Vec3 lo(u(rng) * 12, u(rng) * 12, u(rng) * 3);
        const Vec3 size(0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng), 0.1 + 1.5 * u(rng));
        map->setBox(Box3(lo, lo + size), u(rng) < 0.5 ? VoxelState::Free : VoxelState::Occupied);
    }
    map->setBox(Box3(Vec3(5.5, 5.5, 1.0), Vec3(6.5, 6.5, 2.0)), VoxelState::Free);
    InformationGain ig;
    checkAgainstBruteForce(ig, *map, Vec3(6.05, 6.05, 1.45), 4, 0.05);
}

BOOST_AUTO_TEST_CASE(facing_a_known_free_region_gains_nothing)
{
    // Unknown only for x < 3; the camera at x = 6 facing +x sees known-free space only.
    auto map = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 3));
    map->setBox(Box3(Vec3(3, 0, 0), Vec3(12, 12, 3)), VoxelState::Free);
    InformationGain ig;
    const Vec3 p(6.05, 6.05, 1.55);
    const YawGains g = ig.evaluate(*map, p);
    BOOST_TEST(g[0] == 0.0);
    BOOST_TEST(ig.bruteForce(*map, p, 0.0) == 0u);
    BOOST_TEST(g[16] > 1000.0);
    BOOST_TEST(std::abs(g.best().first) == M_PI, boost::test_tools::tolerance(1e-12));
    checkAgainstBruteForce(ig, *map, p, 4, 0.02);
}

BOOST_AUTO_TEST_CASE(interpolation_between_bins_is_linear_and_circular)
{
    const YawGains g({0.0, 10.0, 20.0, 30.0});  // bins at 0, 90, 180, 270 deg
    BOOST_TEST(g.at(0.0) == 0.0);
    BOOST_TEST(g.at(M_PI / 4) == 5.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.at(M_PI) == 20.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.at(-M_PI / 4) == 15.0, boost::test_tools::tolerance(1e-12));  // 315 deg
    BOOST_TEST(g.at(2 * M_PI + M_PI / 2) == 10.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.at(7 * M_PI / 4 + 1e-13) == 15.0, boost::test_tools::tolerance(1e-9));
    const auto best = g.best();
    BOOST_TEST(best.first == -M_PI / 2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(best.second == 30.0);
    BOOST_TEST(YawGains().at(1.0) == 0.0);
    BOOST_TEST(throwsNaming([&] { g.at(NAN); }, "yaw"));

    // On a real evaluation: half-way between two bins is their mean.
    auto map = halfExploredRoom();
    InformationGain ig;
    const YawGains r = ig.evaluate(*map, Vec3(3.05, 4.05, 1.25));
    const double step = 2 * M_PI / 32;
    BOOST_TEST(r.at(3.5 * step) == 0.5 * (r[3] + r[4]), boost::test_tools::tolerance(1e-9));
    BOOST_TEST(ig.interpolate(r.values(), 31.25 * step) == 0.75 * r[31] + 0.25 * r[0],
               boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(yaw_bins_parameter_is_honoured)
{
    auto map = halfExploredRoom();
    const Vec3 p(3.05, 4.05, 1.25);
    InformationGainParams p8, p64, p1;
    p8.yawBins = 8;
    p64.yawBins = 64;
    p1.yawBins = 1;
    const YawGains g8 = InformationGain(p8).evaluate(*map, p);
    const YawGains g64 = InformationGain(p64).evaluate(*map, p);
    const YawGains g1 = InformationGain(p1).evaluate(*map, p);
    BOOST_REQUIRE_EQUAL(g8.bins(), 8u);
    BOOST_REQUIRE_EQUAL(g64.bins(), 64u);
    BOOST_REQUIRE_EQUAL(g1.bins(), 1u);
    // Bin i of 8 and bin 8 i of 64 look the same way: same count.
    for (int i = 0; i < 8; ++i)
        BOOST_TEST(g8[std::size_t(i)] == g64[std::size_t(8 * i)]);
    BOOST_TEST(g1[0] == g8[0]);
    // Bin 1 of 8 is at 45 deg (a hard-coded divisor of 32 would put it at 11.25 deg).
    InformationGain ig8(p8);
    const double exact = double(ig8.bruteForce(*map, p, M_PI / 4));
    BOOST_TEST(std::abs(g8[1] - exact) <= 0.05 * exact);
    BOOST_TEST(std::abs(g8[1] - double(ig8.bruteForce(*map, p, M_PI / 16))) > 0.05 * exact);
}

BOOST_AUTO_TEST_CASE(results_are_deterministic_and_thread_safe)
{
    auto map = halfExploredRoom();
    InformationGain ig;
    const Vec3 a(3.05, 4.05, 1.25), b(4.37, 3.21, 1.58);
    const std::vector<double> ra = ig.evaluate(*map, a).values();
    const std::vector<double> rb = ig.evaluate(*map, b).values();
    std::vector<double> ta, tb;
    std::thread t1([&] { ta = ig.evaluate(*map, a).values(); });
    std::thread t2([&] { tb = ig.evaluate(*map, b).values(); });
    t1.join();
    t2.join();
    BOOST_TEST(ta == ra);
    BOOST_TEST(tb == rb);
    BOOST_TEST(InformationGain().evaluate(*map, a).values() == ra);
    BOOST_TEST(ig.tableSize(0.1) > 100000u);
    // The jitter seed changes the table (hence, slightly, the counts); the same seed repeats it.
    InformationGainParams other;
    other.seed = 2;
    const std::vector<double> rc = InformationGain(other).evaluate(*map, a).values();
    BOOST_TEST(rc != ra);
    BOOST_TEST(InformationGain(other).evaluate(*map, a).values() == rc);
    for (std::size_t i = 0; i < ra.size(); ++i)
        BOOST_TEST(std::abs(rc[i] - ra[i]) <= 0.05 * std::max(ra[i], 100.0));
}

BOOST_AUTO_TEST_CASE(bad_parameters_and_inputs_throw)
{
    auto make = [](auto edit)
    {
        InformationGainParams p;
        edit(p);
        return [p] { InformationGain ig(p); };
    };
    BOOST_TEST(throwsNaming(make([](auto &p) { p.yawBins = 0; }), "yawBins"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.yawBins = -3; }), "yawBins"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.hfovDeg = 0; }), "hfovDeg"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.hfovDeg = 180; }), "hfovDeg"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.vfovDeg = -1; }), "vfovDeg"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.vfovDeg = NAN; }), "vfovDeg"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.range = 0; }), "range"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.beamWidthVoxels = 0.5; }), "beamWidthVoxels"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.rayJitter = 0.6; }), "rayJitter"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.rayJitter = NAN; }), "rayJitter"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.surfaceGapDepth = -1; }), "surfaceGapDepth"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.surfaceGapDepth = 127; }), "surfaceGapDepth"));
    BOOST_CHECK_NO_THROW(make([](auto &) {})());

    auto map = halfExploredRoom();
    InformationGain ig;
    BOOST_TEST(throwsNaming([&] { ig.evaluate(*map, Vec3(NAN, 1, 1)); }, "position"));
    BOOST_TEST(throwsNaming([&] { ig.evaluate(*map, Vec3(11, 1, 1)); }, "outside"));
    BOOST_TEST(throwsNaming([&] { ig.bruteForce(*map, Vec3(1, 1, 1), NAN); }, "yaw"));
    InformationGainParams far;
    far.range = 50.0;  // 500 voxels at 0.1 m: the table would not fit
    BOOST_TEST(throwsNaming([&] { InformationGain(far).evaluate(*map, Vec3(1, 1, 1)); },
                            "range / map resolution"));
}

BOOST_AUTO_TEST_CASE(unseen_in_view_is_the_core_of_the_view)
{
    // All unknown; the camera voxel's centre is (5.05, 5.05, 1.55), 32 bins of 11.25 deg, the
    // 86 deg camera (43 deg each side).
    auto map = makeMap(Vec3(0, 0, 0), Vec3(10, 10, 3));
    const InformationGain ig;
    const Vec3 cam(5.0, 5.0, 1.5);
    const auto has =
        [](const std::vector<Eigen::Vector3i> &cells, const OccupancyMap &m, const Vec3 &p)
    {
        Eigen::Vector3i c;
        BOOST_REQUIRE(m.toIndex(p, c));
        return std::find(cells.begin(), cells.end(), c) != cells.end();
    };
    const auto core = ig.unseenInView(*map, cam, 0.0, 1, 5.0);
    BOOST_TEST(has(core, *map, Vec3(7.05, 5.05, 1.55)));   // 2 m straight ahead
    BOOST_TEST(!has(core, *map, Vec3(3.05, 5.05, 1.55)));  // behind
    // Azimuth atan2(1.3, 1.5) = 40.9 deg: bin 0 sees it (< 43), bin 1 (11.25 deg) too, bin -1
    // (-11.25 deg, 52.2 deg off) does not: outside the core with one bin of margin, inside
    // with none.
    BOOST_TEST(!has(core, *map, Vec3(6.55, 6.35, 1.55)));
    BOOST_TEST(has(ig.unseenInView(*map, cam, 0.0, 0, 5.0), *map, Vec3(6.55, 6.35, 1.55)));
    // 4.5 m ahead: within a 5 m reach, not within 4 m.
    BOOST_TEST(has(core, *map, Vec3(9.55, 5.05, 1.55)));
    BOOST_TEST(!has(ig.unseenInView(*map, cam, 0.0, 1, 4.0), *map, Vec3(9.55, 5.05, 1.55)));
    // A yaw of 2 pi is yaw 0; known voxels are never listed.
    BOOST_TEST(ig.unseenInView(*map, cam, 2.0 * M_PI, 1, 5.0).size() == core.size());
    BOOST_TEST(ig.unseenInView(*map, cam, -2000.0 * M_PI, 1, 5.0).size() == core.size());
    map->setBox(Box3(Vec3(6.9, 4.9, 1.4), Vec3(7.2, 5.2, 1.7)), VoxelState::Free);
    BOOST_TEST(!has(ig.unseenInView(*map, cam, 0.0, 1, 5.0), *map, Vec3(7.05, 5.05, 1.55)));
    BOOST_CHECK_THROW(ig.unseenInView(*map, cam, NAN, 1, 5.0), InvalidInput);
}

BOOST_AUTO_TEST_CASE(masked_voxels_do_not_count_and_do_not_occlude)
{
    auto map = makeMap(Vec3(0, 0, 0), Vec3(10, 10, 3));
    const InformationGain ig;
    const Vec3 cam(5.0, 5.0, 1.5);
    const YawGains before = ig.evaluate(*map, cam);
    const auto core = ig.unseenInView(*map, cam, 0.0, 1, 5.0);
    hire::planners::VoxelMask mask(map->gridSize());
    for (const Eigen::Vector3i &v : core)
        BOOST_TEST(mask.insert(v));
    BOOST_TEST(!mask.insert(core.front()));  // a member already
    BOOST_TEST(mask.count() == core.size());
    const YawGains after = ig.evaluate(*map, cam, &mask);
    // Bin 0 sees every core voxel: it loses exactly those and nothing behind them (masked
    // voxels do not occlude). Bin 16 looks the other way and sees none of them.
    BOOST_TEST(after[0] == before[0] - double(core.size()));
    BOOST_TEST(after[16] == before[16]);
    BOOST_TEST(ig.evaluate(*map, cam, nullptr)[0] == before[0]);
}

namespace
{
    InformationGain gapStopping(int depth)
    {
        InformationGainParams p;
        p.surfaceGapDepth = depth;
        return InformationGain(p);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(surface_gaps_stop_rays_behind_the_holes_of_a_grazed_face)
{
    // Free space before the one-voxel face (x in [7.0, 7.1)) of a block whose unknown inside
    // fills x >= 7.1. Seen at a grazing angle, depth images hit every other voxel of such a
    // face: here the voxels with iy + iz odd are holes, left unknown (or free, where a ray
    // passed). Every hole touches four occupied face voxels, so it is a gap: with depth k the
    // rays through it count at most k voxels behind their entry: what is left is the holes
    // and a layer k voxels deep behind them (the face fills the frustum at 2 m, about 3.7 x
    // 2.2 m: 400 holes, so at most 400 (1 + k) voxels; measured 260 and 172 at k = 2, as
    // many rays through a hole graze an occupied neighbour). eq. 2 counts the block's inside
    // through the holes out to 5 m: thousands of voxels (measured 7121 and 6924) that no view
    // can reveal.
    for (const VoxelState hole : {VoxelState::Unknown, VoxelState::Free})
    {
        auto map = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 3));
        map->setBox(map->bounds(), VoxelState::Free);
        map->setBox(Box3(Vec3(7.1, 0, 0), Vec3(12, 12, 3)), VoxelState::Unknown);
        map->setBox(Box3(Vec3(7.0, 0, 0), Vec3(7.1, 12, 3)), VoxelState::Occupied);
        for (int iy = 0; iy < 120; ++iy)
            for (int iz = (iy + 1) % 2; iz < 30; iz += 2)
                map->setBox(Box3(Vec3(7.02, 0.1 * iy + 0.02, 0.1 * iz + 0.02),
                                 Vec3(7.08, 0.1 * iy + 0.08, 0.1 * iz + 0.08)),
                            hole);
        const Vec3 p(5.05, 6.05, 1.55);
        const double eq2 = gapStopping(0).evaluate(*map, p)[0];
        const double one = gapStopping(1).evaluate(*map, p)[0];
        const double two = gapStopping(2).evaluate(*map, p)[0];
        BOOST_TEST_MESSAGE("holes " << int(hole) << ": eq. 2 " << eq2 << ", depth 1 " << one
                                    << ", depth 2 " << two);
        BOOST_TEST(eq2 >= 5000.0);
        BOOST_TEST(one <= two);
        BOOST_TEST(two <= 400.0 * 3.0);
        BOOST_TEST(two <= 0.1 * eq2);
    }
}

BOOST_AUTO_TEST_CASE(surface_gaps_leave_open_frontiers_and_doors_alone)
{
    // No occupied voxel anywhere: no ray meets a gap, the counts are those of eq. 2 exactly.
    auto open = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 3));
    open->setBox(Box3(Vec3(0, 0, 0), Vec3(7, 12, 3)), VoxelState::Free);
    const Vec3 p(5.05, 6.05, 1.55);
    BOOST_TEST(gapStopping(2).evaluate(*open, p).values() ==
               gapStopping(0).evaluate(*open, p).values());

    // A 1 m door in a wall with the unknown beginning in the doorway itself: only the rays
    // entering the unknown beside the frame (the outer voxel column of the 10) touch two
    // occupied voxels and stop; the rest of the room behind still counts.
    auto door = makeMap(Vec3(0, 0, 0), Vec3(12, 12, 3));
    door->setBox(Box3(Vec3(0, 0, 0), Vec3(7, 12, 3)), VoxelState::Free);
    door->setBox(Box3(Vec3(7.0, 0, 0), Vec3(7.2, 12, 3)), VoxelState::Occupied);
    door->setBox(Box3(Vec3(7.0, 5.5, 0.1), Vec3(7.2, 6.5, 2.1)), VoxelState::Unknown);
    const double eq2 = gapStopping(0).evaluate(*door, p)[0];
    const double stopped = gapStopping(2).evaluate(*door, p)[0];
    BOOST_TEST_MESSAGE("door: eq. 2 " << eq2 << ", stopped " << stopped);
    BOOST_TEST(eq2 > 1000.0);
    BOOST_TEST(stopped >= 0.85 * eq2);

    // The stairwell of a two-floor building: a slab (z in [3.0, 3.2)) with a 3 x 2.5 m opening,
    // the floor above unknown. From 1.5 m below, the camera's 28.5 deg upward limit lets the rays
    // reach the opening only beyond 2.7 m, so many pass it close to its rim: the rim touches
    // them on one face (the slab's edge), no gap, and the floor above keeps its gain. (A first
    // rule, two occupied voxels among the 18 face and edge neighbours, took the rim for a gap:
    // 2 of 10 runs of the two-floor world then ended with the upper floor unexplored.)
    auto slab = makeMap(Vec3(0, 0, 0), Vec3(12, 8, 6));
    slab->setBox(Box3(Vec3(0, 0, 0), Vec3(12, 8, 3.0)), VoxelState::Free);
    slab->setBox(Box3(Vec3(0, 0, 3.0), Vec3(12, 8, 3.2)), VoxelState::Occupied);
    slab->setBox(Box3(Vec3(8, 3, 3.0), Vec3(11, 5.5, 3.2)), VoxelState::Unknown);
    const Vec3 below(5.05, 4.25, 1.55);
    const double up = gapStopping(0).evaluate(*slab, below)[0];
    const double upStopped = gapStopping(2).evaluate(*slab, below)[0];
    BOOST_TEST_MESSAGE("opening: eq. 2 " << up << ", stopped " << upStopped);
    BOOST_TEST(up > 1000.0);
    BOOST_TEST(upStopped >= 0.95 * up);
}
