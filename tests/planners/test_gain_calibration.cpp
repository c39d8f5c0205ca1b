// GainCalibration: the share of their predicted gain the last goals got, worked out by hand.
#define BOOST_TEST_MODULE GainCalibration
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "hire/planners/hire/GainCalibration.h"

using hire::planners::GainCalibration;

BOOST_AUTO_TEST_CASE(the_ratio_of_the_window_s_sums_clamped_to_floor_and_one)
{
    GainCalibration c(3, 0.2);
    // Until three outcomes are in: 1.
    c.record(1000, 100);
    c.record(1000, 100);
    BOOST_TEST(c.ratio() == 1.0);
    // (100 + 100 + 400) / (1000 + 1000 + 1000) = 0.2.
    c.record(1000, 400);
    BOOST_TEST(std::abs(c.ratio() - 0.2) < 1e-12);
    // The first leaves the window: (100 + 400 + 1300) / 3000 = 0.6.
    c.record(1000, 1300);
    BOOST_TEST(std::abs(c.ratio() - 0.6) < 1e-12);
    // More seen than predicted (views on the way): at most 1.
    c.record(500, 5000);
    BOOST_TEST(c.ratio() == 1.0);
    // Nothing seen: (0 + 0 + 0) / 3000 = 0, clamped to the floor 0.2.
    for (int i = 0; i < 3; ++i)
        c.record(1000, 0);
    BOOST_TEST(c.ratio() == 0.2);
    // No prediction: ignored; a negative realized volume (voxels forgotten) counts as 0.
    c.record(0, 1e6);
    BOOST_TEST(c.ratio() == 0.2);
    c.record(1000, -50);
    BOOST_TEST(c.ratio() == 0.2);
    c.clear();
    BOOST_TEST(c.ratio() == 1.0);
}

BOOST_AUTO_TEST_CASE(a_window_of_zero_is_off)
{
    GainCalibration c(0, 0.2);
    for (int i = 0; i < 20; ++i)
        c.record(1000, 0);
    BOOST_TEST(c.ratio() == 1.0);
}
