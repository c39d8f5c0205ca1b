#define BOOST_TEST_MODULE EnclosedUnknownFilter
#include <boost/test/unit_test.hpp>

#include "hire/exploration/EnclosedUnknownFilter.h"

using namespace hire;

namespace
{
    std::unique_ptr<OccupancyMap> knownRoom()
    {
        MapParams p;
        p.bounds = Box3(Vec3(0, 0, 0), Vec3(12, 6, 2.5));
        p.distanceField = false;
        auto m = std::make_unique<OccupancyMap>(p);
        m->setBox(p.bounds, VoxelState::Free);
        return m;
    }
    /// An observed box surface (one voxel thick) with unknown inside and a gap in one face.
    void hollowBox(OccupancyMap &m, const Box3 &b, bool gap)
    {
        m.setBox(b, VoxelState::Occupied);
        const Vec3 r = Vec3::Constant(m.resolution());
        m.setBox(Box3(b.min() + r, b.max() - r), VoxelState::Unknown);
        if (gap)
            m.setBox(Box3(Vec3(b.min().x(), b.center().y() - 0.05, 1.0),
                          Vec3(b.min().x() + 0.1, b.center().y() + 0.05, 1.1)),
                     VoxelState::Free);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(fills_the_inside_of_an_observed_box_even_through_a_surface_gap)
{
    auto m = knownRoom();
    hollowBox(*m, Box3(Vec3(2, 2, 0), Vec3(3.8, 3, 2)), true);
    BOOST_TEST((m->state(Vec3(2.9, 2.5, 1.0)) == VoxelState::Unknown));
    const std::size_t filled = exploration::EnclosedUnknownFilter().apply(*m);
    BOOST_TEST(filled > 1000u);
    BOOST_TEST((m->state(Vec3(2.9, 2.5, 1.0)) == VoxelState::Occupied));
    BOOST_TEST((m->state(Vec3(6, 4, 1)) == VoxelState::Free));  // the room is untouched
}

BOOST_AUTO_TEST_CASE(fills_a_box_one_of_whose_long_faces_is_mapped_free)
{
    // Rays grazing a face free the voxel layer it cuts: here all of one long side (288 of the
    // inside's 1120 boundary faces; 74 % occupied).
    auto make = []
    {
        auto m = knownRoom();
        const Box3 b(Vec3(2, 2, 0), Vec3(3.8, 3, 2));
        hollowBox(*m, b, false);
        m->setBox(Box3(Vec3(2.1, 2, 0.1), Vec3(3.7, 2.1, 1.9)), VoxelState::Free);
        return m;
    };
    auto m = make();
    BOOST_TEST(exploration::EnclosedUnknownFilter().apply(*m) == 16u * 8u * 18u);
    BOOST_TEST((m->state(Vec3(2.9, 2.5, 1.0)) == VoxelState::Occupied));
    BOOST_TEST((m->state(Vec3(2.9, 2.05, 1.0)) == VoxelState::Free));  // the face stays free
    exploration::EnclosedUnknownParams strict;
    strict.minOccupiedBoundary = 0.75;
    m = make();
    BOOST_TEST(exploration::EnclosedUnknownFilter(strict).apply(*m) == 0u);
}

BOOST_AUTO_TEST_CASE(fills_a_cabinet_seen_from_two_sides_and_leaves_the_space_under_a_table)
{
    // A 1.6 x 0.8 x 2 m cabinet on the floor whose west and north faces were seen; its south
    // and east faces and its top were not, and rays passing by freed the voxels in front of
    // them. The unknown inside (15 x 7 x 20 voxels) has 7 x 20 + 15 x 20 = 440 occupied
    // boundary faces of 440 + 440 + 105 = 985 (the floor is the map's bound and counts neither
    // way): 0.45, filled by the default 0.4, not by 0.5.
    auto make = []
    {
        auto m = knownRoom();
        m->setBox(Box3(Vec3(2.0, 2.0, 0), Vec3(3.6, 2.8, 2.0)), VoxelState::Unknown);
        m->setBox(Box3(Vec3(2.0, 2.0, 0), Vec3(2.1, 2.8, 2.0)), VoxelState::Occupied);
        m->setBox(Box3(Vec3(2.0, 2.7, 0), Vec3(3.6, 2.8, 2.0)), VoxelState::Occupied);
        // A table's top (1 x 1 m, 0.1 m thick) over unknown down to the floor: 100 occupied
        // faces of 100 + 4 x 70 = 380, 0.26; the space is open from the sides.
        m->setBox(Box3(Vec3(7.0, 2.0, 0), Vec3(8.0, 3.0, 0.7)), VoxelState::Unknown);
        m->setBox(Box3(Vec3(7.0, 2.0, 0.7), Vec3(8.0, 3.0, 0.8)), VoxelState::Occupied);
        return m;
    };
    auto m = make();
    BOOST_TEST(exploration::EnclosedUnknownFilter().apply(*m) == 15u * 7u * 20u);
    BOOST_TEST((m->state(Vec3(3.0, 2.35, 1.0)) == VoxelState::Occupied));
    BOOST_TEST((m->state(Vec3(7.5, 2.5, 0.35)) == VoxelState::Unknown));
    exploration::EnclosedUnknownParams half;
    half.minOccupiedBoundary = 0.5;
    m = make();
    BOOST_TEST(exploration::EnclosedUnknownFilter(half).apply(*m) == 0u);
}

BOOST_AUTO_TEST_CASE(leaves_unexplored_rooms_and_open_unknown_alone)
{
    auto m = knownRoom();
    // A 3 x 3 m room whose walls were seen from outside, with a 1.2 m doorway: 20 m^3 unknown.
    m->setBox(Box3(Vec3(6, 1, 0), Vec3(9.2, 4.2, 2.5)), VoxelState::Occupied);
    m->setBox(Box3(Vec3(6.1, 1.1, 0), Vec3(9.1, 4.1, 2.5)), VoxelState::Unknown);
    m->setBox(Box3(Vec3(6, 2, 0), Vec3(6.1, 3.2, 2.0)), VoxelState::Free);
    // An unexplored end of the corridor bordering free space.
    m->setBox(Box3(Vec3(10, 0, 0), Vec3(12, 6, 2.5)), VoxelState::Unknown);
    // A nook beside a box, seen into from above only: 1.0 x 0.5 x 1 m unknown on the floor, the
    // box on one side (14 % of its faces occupied), free space on the others.
    m->setBox(Box3(Vec3(0, 4, 0), Vec3(1.0, 6, 2.5)), VoxelState::Occupied);
    m->setBox(Box3(Vec3(1.0, 5.0, 0), Vec3(2.0, 5.5, 1.0)), VoxelState::Unknown);
    exploration::EnclosedUnknownFilter().apply(*m);
    BOOST_TEST((m->state(Vec3(1.5, 5.25, 0.5)) == VoxelState::Unknown));
    BOOST_TEST((m->state(Vec3(7.5, 2.5, 1.0)) == VoxelState::Unknown));
    BOOST_TEST((m->state(Vec3(11, 3, 1)) == VoxelState::Unknown));
}

BOOST_AUTO_TEST_CASE(bad_parameters_are_refused)
{
    exploration::EnclosedUnknownParams p;
    p.minOccupiedBoundary = 0.2;
    BOOST_CHECK_THROW(exploration::EnclosedUnknownFilter{p}, InvalidInput);
    p = exploration::EnclosedUnknownParams();
    p.maxVolume = -1;
    BOOST_CHECK_THROW(exploration::EnclosedUnknownFilter{p}, InvalidInput);
}
