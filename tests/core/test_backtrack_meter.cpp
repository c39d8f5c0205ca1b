// BacktrackMeter: the length flown back through cells left long ago (IterationRecord's
// backtrack_m), worked out by hand on 1 m cells and a 30 s age.
#define BOOST_TEST_MODULE BacktrackMeter
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>

#include "hire/core/BacktrackMeter.h"

using hire::BacktrackMeter;
using hire::Vec3;

BOOST_AUTO_TEST_CASE(a_flight_out_and_back_counts_only_the_way_back_through_old_cells)
{
    BacktrackMeter m;  // 1 m cells, 30 s
    // Out along x at 0.5 m/s from x = 0.5 to 4.5: cells 0..4, the first visits (t = 0..8 s).
    for (int k = 0; k <= 8; ++k)
        BOOST_TEST(m.add(k, Vec3(0.5 + 0.5 * k, 0.5, 0.5)) == 0.0);
    // Hovering in cell 4 until t = 40 s: the same cell all along, nothing counted.
    for (int k = 9; k <= 40; ++k)
        BOOST_TEST(m.add(k, Vec3(4.5, 0.5, 0.5)) == 0.0);
    // Back at 0.5 m/s: 4.0 (cell 4, just left: 0), 3.5 .. 0.5 (cells 3..0, last in them at
    // t = 6, 4, 2, 0 s, now t >= 42 s): 7 moves of 0.5 m end in those cells, 3.5 m.
    double back = 0.0;
    for (int k = 1; k <= 8; ++k)
        back += m.add(40 + k, Vec3(4.5 - 0.5 * k, 0.5, 0.5));
    BOOST_TEST(std::abs(back - 3.5) < 1e-12);
    BOOST_TEST(std::abs(m.total() - 3.5) < 1e-12);
}

BOOST_AUTO_TEST_CASE(a_return_sooner_than_the_age_is_not_back_tracking)
{
    BacktrackMeter m(1.0, 30.0);
    m.add(0.0, Vec3(0.5, 0.5, 0.5));
    m.add(1.0, Vec3(1.5, 0.5, 0.5));
    BOOST_TEST(m.add(29.0, Vec3(0.5, 0.5, 0.5)) == 0.0);  // cell 0 left at 0 s: 29 s ago
    BOOST_TEST(m.add(60.0, Vec3(1.5, 0.5, 0.5)) == 1.0);  // cell 1 left at 1 s: 59 s ago
    // Negative coordinates are cells of their own (floor, not truncation): x = -0.5 is new.
    BOOST_TEST(m.add(100.0, Vec3(-0.5, 0.5, 0.5)) == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_cell_or_age_is_refused)
{
    BOOST_CHECK_THROW(BacktrackMeter(0.0, 30.0), hire::InvalidInput);
    BOOST_CHECK_THROW(BacktrackMeter(1.0, -1.0), hire::InvalidInput);
    BOOST_CHECK_THROW(BacktrackMeter(std::numeric_limits<double>::quiet_NaN(), 30.0),
                      hire::InvalidInput);
}
