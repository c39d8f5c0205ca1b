#define BOOST_TEST_MODULE BoxSweep
#include <boost/test/unit_test.hpp>

#include "hire/trajectory/BoxSweep.h"
#include "hire/trajectory/MapDistance.h"

using hire::Box3;
using hire::InvalidInput;
using hire::OccupancyMap;
using hire::Vec3;
using hire::VoxelState;
using namespace hire::trajectory;

namespace
{
    /// A known free room with a wall x in [2.0, 2.2] that ends at y = 0.
    struct WallEnd
    {
        WallEnd()
        {
            hire::MapParams mp;
            mp.bounds = Box3(Vec3(0, -3, 0), Vec3(5, 3, 2.5));
            map = std::make_unique<OccupancyMap>(mp);
            map->setBox(mp.bounds, VoxelState::Free);
            map->setBox(Box3(Vec3(2.0, -3, 0), Vec3(2.2, 0, 2.5)), VoxelState::Occupied);
        }
        std::unique_ptr<OccupancyMap> map;
        const Vec3 half{0.25, 0.25, 0.15};  // the paper's 0.5 x 0.5 x 0.3 m robot box
    };

    /// A diagonal pass over the wall's end whose closest point is (2.4, 0.2, 1).
    Trajectory diagonalPast(double startTime = 0.0)
    {
        return Trajectory::fromWaypoints({{1.4, 1.2, 1}, {3.4, -0.8, 1}}, {0.0, 0.0}, 0.0,
                                         startTime);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_box_corner_past_a_wall_end_is_a_contact_the_clearance_sphere_misses)
{
    WallEnd w;
    const Trajectory traj = diagonalPast();
    // the optimiser's hard check passes the closest point: 0.28 m from the corner > 0.25 m...
    const OptimizerParams op;
    BOOST_TEST(mapDistanceFunction(*w.map)(Vec3(2.4, 0.2, 1), nullptr) >= op.staticHardMargin);
    // ...but the box reaches 0.05 m into the wall there
    BOOST_TEST(!w.map->isBoxFree(Vec3(2.4, 0.2, 1), w.half, hire::UnknownPolicy::Free));
    const auto hit = firstBoxContact(traj, *w.map, w.half, 0.0, 0.05, 0.2);
    BOOST_TEST_REQUIRE(hit.has_value());
    const Vec3 p = traj.sample(*hit).position;
    BOOST_TEST(p.x() > 2.0);
    BOOST_TEST(p.x() < 2.4);  // reached before the closest point, from the upper left
    BOOST_TEST(!w.map->isBoxFree(p, w.half, hire::UnknownPolicy::Free));
    // the samples before it were free
    BOOST_TEST(
        w.map->isBoxFree(traj.sample(*hit - 0.05).position, w.half, hire::UnknownPolicy::Free));
}

BOOST_AUTO_TEST_CASE(checks_from_the_given_time_skip_the_start_and_see_only_known_walls)
{
    WallEnd w;
    const Trajectory traj = diagonalPast(100.0);  // local times do not depend on the start
    const auto hit = firstBoxContact(traj, *w.map, w.half, 0.0, 0.05, 0.2);
    BOOST_TEST_REQUIRE(hit.has_value());
    // past the wall's end: nothing left
    BOOST_TEST(!firstBoxContact(traj, *w.map, w.half, traj.duration() - 0.5, 0.05, 0.2));
    // a start exemption covering the contact ignores it
    BOOST_TEST(!firstBoxContact(traj, *w.map, w.half, 0.0, 0.05, 10.0));
    // unknown voxels do not count
    w.map->setBox(Box3(Vec3(2.0, -3, 0), Vec3(2.2, 0, 2.5)), VoxelState::Unknown);
    BOOST_TEST(!firstBoxContact(traj, *w.map, w.half, 0.0, 0.05, 0.2));
    // a smaller box passes the occupied wall
    w.map->setBox(Box3(Vec3(2.0, -3, 0), Vec3(2.2, 0, 2.5)), VoxelState::Occupied);
    BOOST_TEST(!firstBoxContact(traj, *w.map, Vec3(0.1, 0.1, 0.1), 0.0, 0.05, 0.2));
}

BOOST_AUTO_TEST_CASE(bad_input_throws)
{
    WallEnd w;
    const Trajectory traj = diagonalPast();
    BOOST_CHECK_THROW(firstBoxContact(Trajectory(), *w.map, w.half, 0, 0.05, 0), InvalidInput);
    BOOST_CHECK_THROW(firstBoxContact(traj, *w.map, w.half, std::nan(""), 0.05, 0), InvalidInput);
    BOOST_CHECK_THROW(firstBoxContact(traj, *w.map, w.half, -1, 0.05, 0), InvalidInput);
    BOOST_CHECK_THROW(firstBoxContact(traj, *w.map, w.half, 0, 0.0, 0), InvalidInput);
    BOOST_CHECK_THROW(firstBoxContact(traj, *w.map, Vec3(-1, 0, 0), 0, 0.05, 0), InvalidInput);
    BOOST_CHECK_THROW(firstBoxContact(traj, *w.map, w.half, 0, 0.05, -1), InvalidInput);
}
