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

BOOST_AUTO_TEST_CASE(leaves_unexplored_rooms_and_open_unknown_alone)
{
    auto m = knownRoom();
    // A 3 x 3 m room whose walls were seen from outside, with a 1.2 m doorway: 20 m^3 unknown.
    m->setBox(Box3(Vec3(6, 1, 0), Vec3(9.2, 4.2, 2.5)), VoxelState::Occupied);
    m->setBox(Box3(Vec3(6.1, 1.1, 0), Vec3(9.1, 4.1, 2.5)), VoxelState::Unknown);
    m->setBox(Box3(Vec3(6, 2, 0), Vec3(6.1, 3.2, 2.0)), VoxelState::Free);
    // An unexplored end of the corridor bordering free space.
    m->setBox(Box3(Vec3(10, 0, 0), Vec3(12, 6, 2.5)), VoxelState::Unknown);
    exploration::EnclosedUnknownFilter().apply(*m);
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
