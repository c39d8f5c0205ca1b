// planners::heightBand: the heights the baselines sample or search (NBVP's tree, the frontier
// planners' lattice) follow the state space's bounds, the overflight's raised floor included.
#define BOOST_TEST_MODULE HeightBand
#include <ompl/base/SpaceInformation.h>
#include <boost/test/unit_test.hpp>
#include <memory>

#include "hire/planners/HeightBand.h"
#include "hire/spaces/PositionYawStateSpace.h"

using namespace hire;

namespace
{
    const Box3 kMap(Vec3(0, 0, 0), Vec3(10, 5, 2.5));

    ompl::base::SpaceInformation spaceWithin(double zMin, double zMax)
    {
        return ompl::base::SpaceInformation(std::make_shared<spaces::PositionYawStateSpace>(
            Box3(Vec3(0, 0, zMin), Vec3(10, 5, zMax))));
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_margin_band_when_the_state_bounds_are_wider)
{
    const auto [lo, hi] = planners::heightBand(kMap, spaceWithin(0.45, 2.3), 0.5);
    BOOST_TEST(lo == 0.5);
    BOOST_TEST(hi == 2.0);
}

BOOST_AUTO_TEST_CASE(the_state_bounds_cut_the_margin_band)
{
    const auto [lo, hi] = planners::heightBand(kMap, spaceWithin(1.2, 1.8), 0.5);
    BOOST_TEST(lo == 1.2);
    BOOST_TEST(hi == 1.8);
}

// Over the people the state space's floor is raised above the margin band (2.1 m > 2.0 m): the
// planner plans in the state bounds' heights rather than nowhere.
BOOST_AUTO_TEST_CASE(a_floor_above_the_margin_band_gives_the_state_bounds_heights)
{
    const auto [lo, hi] = planners::heightBand(kMap, spaceWithin(2.1, 2.3), 0.5);
    BOOST_TEST(lo == 2.1);
    BOOST_TEST(hi == 2.3);
}
