// PeopleZone: the columns within a radius of where people were detected, below a ceiling (the
// planners' exclusion once the overflight is released, ExplorerParams::peopleZoneRadius).
#define BOOST_TEST_MODULE PeopleZone
#include <boost/test/unit_test.hpp>
#include <limits>

#include "hire/exploration/PeopleZone.h"

using namespace hire;
using exploration::PeopleZone;

namespace
{
    /// 10 x 6 m, 0.2 m cells, 1 m radius.
    PeopleZone zone()
    {
        return PeopleZone(Box3(Vec3(0, 0, 0), Vec3(10, 6, 3)), 0.2, 1.0);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_detection_marks_a_disc_of_columns_below_the_ceiling)
{
    PeopleZone z = zone();
    z.mark(Vec3(5, 3, 0.9), 0.25);           // a person 0.5 m wide: radius 1 + 0.25
    BOOST_TEST(!z.contains(Vec3(5, 3, 1)));  // no ceiling yet: nothing is in it
    z.setCeiling(2.1);
    BOOST_TEST(z.contains(Vec3(5, 3, 1)));
    BOOST_TEST(z.contains(Vec3(6.1, 3, 0.2)));   // 1.1 m away: the cell centre at 6.1 is inside
    BOOST_TEST(!z.contains(Vec3(6.5, 3, 0.2)));  // 1.5 m away
    BOOST_TEST(!z.contains(Vec3(5, 3, 2.1)));    // at the ceiling: above it
    BOOST_TEST(!z.contains(Vec3(5.9, 3.9, 1)));  // 1.27 m diagonally
    // The disc of radius 1.25 holds about pi 1.25^2 / 0.04 = 123 cells.
    BOOST_TEST(z.markedCells() > 100u);
    BOOST_TEST(z.markedCells() < 150u);
}

BOOST_AUTO_TEST_CASE(a_segment_crosses_when_any_point_of_it_is_inside)
{
    PeopleZone z = zone();
    z.mark(Vec3(5, 3, 0.9));
    z.setCeiling(2.0);
    BOOST_TEST(z.crosses(Vec3(2, 3, 1), Vec3(8, 3, 1)));       // through the middle, both ends out
    BOOST_TEST(!z.crosses(Vec3(2, 3, 2.5), Vec3(8, 3, 2.5)));  // over it
    BOOST_TEST(z.crosses(Vec3(2, 3, 2.5), Vec3(8, 3, 0.5)));   // descending into it
    BOOST_TEST(!z.crosses(Vec3(2, 0.5, 1), Vec3(8, 0.5, 1)));  // beside it, 2.5 m from the centre
}

BOOST_AUTO_TEST_CASE(detections_outside_the_bounds_mark_the_part_inside_and_bad_ones_nothing)
{
    PeopleZone z = zone();
    z.setCeiling(2.0);
    z.mark(Vec3(-0.5, 3, 0.9));  // 0.5 m beyond the west edge: the cells within 1 m inside
    BOOST_TEST(z.contains(Vec3(0.1, 3, 1)));
    BOOST_TEST(!z.contains(Vec3(0.7, 3, 1)));
    const std::size_t before = z.markedCells();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    z.mark(Vec3(nan, 3, 0.9));
    z.mark(Vec3(50, 50, 0.9));
    BOOST_TEST(z.markedCells() == before);
    BOOST_CHECK_THROW(PeopleZone(Box3(), 0.2, 1.0), InvalidInput);
    BOOST_CHECK_THROW(PeopleZone(Box3(Vec3::Zero(), Vec3::Ones()), 0.0, 1.0), InvalidInput);
    BOOST_CHECK_THROW(PeopleZone(Box3(Vec3::Zero(), Vec3::Ones()), 0.2, -1.0), InvalidInput);
}
