#define BOOST_TEST_MODULE OctomapValidity
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

using namespace hire;
using spaces::PositionYawStateSpace;
using validity::CollisionBox;

namespace
{
    /// 10 x 6 x 3 m known-free room with a wall slab at x in [4, 4.3] (gap-free), unknown beyond x
    /// = 8.
    struct Fixture
    {
        Fixture()
        {
            MapParams p;
            p.bounds = Box3(Vec3(0, 0, 0), Vec3(10, 6, 3));
            map = std::make_shared<OccupancyMap>(p);
            map->setBox(Box3(Vec3(0, 0, 0), Vec3(8, 6, 3)), VoxelState::Free);
            map->setBox(Box3(Vec3(4.0, 0, 0), Vec3(4.3, 6, 3)), VoxelState::Occupied);
            space = std::make_shared<PositionYawStateSpace>(p.bounds);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            checker = validity::installOctomapValidity(si, map);
            si->setup();
        }
        ompl::base::ScopedState<PositionYawStateSpace> state(const Vec3 &p, double yaw = 0.0) const
        {
            ompl::base::ScopedState<PositionYawStateSpace> s(si);
            PositionYawStateSpace::set(s.get(), p, yaw);
            return s;
        }
        std::shared_ptr<OccupancyMap> map;
        std::shared_ptr<PositionYawStateSpace> space;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<validity::OctomapValidityChecker> checker;
    };
}  // namespace

BOOST_FIXTURE_TEST_CASE(state_validity_follows_the_box_against_the_map, Fixture)
{
    BOOST_TEST(si->isValid(state(Vec3(2, 3, 1)).get()));
    BOOST_TEST(!si->isValid(state(Vec3(4.1, 3, 1)).get()));   // inside the wall
    BOOST_TEST(!si->isValid(state(Vec3(3.85, 3, 1)).get()));  // box edge 3.85 + 0.25 overlaps wall
    BOOST_TEST(si->isValid(state(Vec3(3.6, 3, 1)).get()));    // box ends at 3.85
    BOOST_TEST(!si->isValid(state(Vec3(8.5, 3, 1)).get()));   // unknown space blocks by default
    checker->setUnknownPolicy(UnknownPolicy::Free);
    BOOST_TEST(si->isValid(state(Vec3(8.5, 3, 1)).get()));
    checker->setUnknownPolicy(UnknownPolicy::Occupied);
    BOOST_TEST(!si->isValid(state(Vec3(2, 3, 3.5)).get()));  // outside bounds
    const double nan = std::numeric_limits<double>::quiet_NaN();
    BOOST_TEST(!si->isValid(state(Vec3(nan, 3, 1)).get()));
}

BOOST_FIXTURE_TEST_CASE(validity_agrees_with_the_map_box_query_on_random_states, Fixture)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(0.3, 9.7), uy(0.3, 5.7), uz(0.2, 2.8);
    const Vec3 half = CollisionBox().checkedHalfExtents();
    int disagreements = 0;
    for (int i = 0; i < 1000; ++i)
    {
        const Vec3 p(ux(rng), uy(rng), uz(rng));
        disagreements +=
            si->isValid(state(p).get()) != map->isBoxFree(p, half, UnknownPolicy::Occupied);
    }
    BOOST_TEST(disagreements == 0);
}

// The planning margin (robot.planning_margin, 0.05 m): a box whose face is 0.02 m from the wall
// is free bare but not with the margin; the loop's bare-box checks still see it free.
BOOST_FIXTURE_TEST_CASE(the_planning_margin_keeps_states_off_a_wall_the_bare_box_misses, Fixture)
{
    const Vec3 near(4.0 - 0.25 - 0.02, 3, 1);
    BOOST_TEST(map->isBoxFree(near, CollisionBox().halfExtents(), UnknownPolicy::Occupied));
    BOOST_TEST(!si->isValid(state(near).get()));
    BOOST_TEST(si->isValid(state(Vec3(4.0 - 0.25 - 0.06, 3, 1)).get()));
    BOOST_TEST(!si->checkMotion(state(Vec3(2, 3, 1)).get(), state(near).get()));
    // Control: with no margin the same state is valid.
    CollisionBox bare;
    bare.planningMargin = 0.0;
    auto si2 = std::make_shared<ompl::base::SpaceInformation>(space);
    validity::installOctomapValidity(si2, map, bare);
    si2->setup();
    BOOST_TEST(si2->isValid(state(near).get()));
    bare.planningMargin = 0.6;
    BOOST_CHECK_THROW(validity::installOctomapValidity(si2, map, bare), InvalidInput);
}

BOOST_FIXTURE_TEST_CASE(motion_through_the_wall_is_invalid_and_stops_before_it, Fixture)
{
    auto a = state(Vec3(1, 3, 1)), b = state(Vec3(3.5, 3, 1)), c = state(Vec3(6, 3, 1));
    BOOST_TEST(si->checkMotion(a.get(), b.get()));
    BOOST_TEST(!si->checkMotion(a.get(), c.get()));
    ompl::base::ScopedState<PositionYawStateSpace> last(si);
    std::pair<ompl::base::State *, double> lastValid(last.get(), 0.0);
    BOOST_TEST(!si->getMotionValidator()->checkMotion(a.get(), c.get(), lastValid));
    const double x = PositionYawStateSpace::position(last.get()).x();
    BOOST_TEST(x < 4.0 - 0.25 + 1e-9);  // the box front stays out of the wall
    BOOST_TEST(x > 4.0 - 0.25 - 0.3);   // ... and the walk stopped within a few voxel steps of it
    BOOST_TEST(lastValid.second > 0.0);
    BOOST_TEST(lastValid.second < 1.0);
}

BOOST_FIXTURE_TEST_CASE(clearance_is_distance_minus_half_diagonal, Fixture)
{
    const Vec3 p(2.0, 3.0, 1.5);
    const double expected =
        std::max(0.0, map->distance(p) - CollisionBox().checkedHalfExtents().norm());
    BOOST_TEST(std::abs(checker->clearance(state(p).get()) - expected) < 1e-9);
    BOOST_TEST(checker->clearance(state(Vec3(4.1, 3, 1)).get()) == 0.0);
}

namespace
{
    /// The column over x in [1, 2] below z = 1.5.
    class Column : public validity::ExclusionRegion
    {
    public:
        bool contains(const Vec3 &p) const override
        {
            return p.x() >= 1.0 && p.x() <= 2.0 && p.z() < 1.5;
        }
        bool crosses(const Vec3 &a, const Vec3 &b) const override
        {
            for (int k = 0; k <= 100; ++k)
                if (contains(a + (b - a) * (k / 100.0)))
                    return true;
            return false;
        }
    };
}  // namespace

BOOST_FIXTURE_TEST_CASE(an_exclusion_region_refuses_its_states_and_the_moves_through_it, Fixture)
{
    const auto low = state(Vec3(1.5, 3, 1)), high = state(Vec3(1.5, 3, 2));
    const auto left = state(Vec3(0.5, 3, 1)), right = state(Vec3(2.5, 3, 1));
    const auto rightHigh = state(Vec3(2.5, 3, 2));
    BOOST_TEST(si->isValid(low.get()));  // free space: valid without a region
    BOOST_TEST(si->checkMotion(left.get(), right.get()));
    checker->setExclusion(std::make_shared<Column>());
    BOOST_TEST(!si->isValid(low.get()));
    BOOST_TEST(si->isValid(high.get()));  // above the region
    BOOST_TEST(si->isValid(left.get()));
    BOOST_TEST(si->isValid(right.get()));
    BOOST_TEST(!si->checkMotion(left.get(), right.get()));  // both ends valid, the middle not
    BOOST_TEST(si->checkMotion(high.get(), rightHigh.get()));
    std::pair<ompl::base::State *, double> last(si->allocState(), 0.0);
    BOOST_TEST(!si->checkMotion(left.get(), right.get(), last));
    // The last valid state lies before x = 1 (the walk steps at the 0.1 m resolution).
    BOOST_TEST(PositionYawStateSpace::position(last.first).x() < 1.0);
    BOOST_TEST(last.second < 0.25);
    si->freeState(last.first);
    checker->setExclusion(nullptr);
    BOOST_TEST(si->isValid(low.get()));
}

BOOST_AUTO_TEST_CASE(bad_collision_boxes_and_missing_maps_are_refused)
{
    auto space = std::make_shared<PositionYawStateSpace>(Box3(Vec3(0, 0, 0), Vec3(1, 1, 1)));
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    auto map = std::make_shared<OccupancyMap>();
    CollisionBox bad;
    bad.size = Vec3(0.5, -0.1, 0.3);
    BOOST_CHECK_THROW(validity::OctomapValidityChecker(si, map, bad), InvalidInput);
    BOOST_CHECK_THROW(validity::OctomapValidityChecker(si, nullptr), InvalidInput);
    BOOST_CHECK_THROW(validity::OctomapMotionValidator(si, nullptr), InvalidInput);
}
