#define BOOST_TEST_MODULE ReferenceTour
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "hire/sim/GroundTruth.h"
#include "hire/sim/ReferenceTour.h"
#include "hire/sim/YamlWorld.h"

using hire::Box3;
using hire::InvalidInput;
using hire::Vec3;
using hire::sim::GroundTruth;
using hire::sim::ReferenceTour;
using hire::sim::ReferenceTourParams;
using hire::sim::RobotReachParams;
using hire::sim::World;

namespace
{
    /// A closed corridor 20 m long (x), 1 m wide (y), 1 m high (z) between the bounds and an
    /// east end wall at x in [20, 20.2]; start at x = 1.
    World corridor()
    {
        return hire::sim::parseYamlWorld(
            "bounds: {min: [0, 0, 0], max: [20.2, 1, 1]}\n"
            "start: {position: [1, 0.5, 0.5]}\n"
            "boxes:\n"
            "  - {name: end, center: [20.1, 0.5, 0.5], size: [0.2, 1, 1]}\n",
            "corridor.yaml");
    }

    /// The robot box of RobotReachParams' default (0.3 x 0.3 x 0.2 m half extents) with its
    /// centre kept in z [0.4, 0.6]: in the 1 m corridor the box's centre has y in [0.35, 0.65],
    /// so every candidate (the box-reachable voxel nearest the centre of its 1 m block: y = z
    /// = 0.45, ties to the lower index) lies on one line along x.
    RobotReachParams reach(const World &w, double range)
    {
        RobotReachParams r;
        r.centreBounds = Box3(Vec3(w.bounds.min().x(), w.bounds.min().y(), 0.4),
                              Vec3(w.bounds.max().x(), w.bounds.max().y(), 0.6));
        r.range = range;
        return r;
    }

    ReferenceTourParams camera(double range)
    {
        ReferenceTourParams p;
        p.range = range;
        return p;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(corridor_tour_is_the_known_line_tour)
{
    const World w = corridor();
    GroundTruth gt(w);
    const double r = 3.0, L = 20.0;
    gt.computeRobotReach(w.start, reach(w, r));
    // Every free voxel is within 3 m of the box's centre line, so all 200 x 10 x 10 are viewable.
    BOOST_TEST(gt.viewableCount() == 20000u);
    const ReferenceTour tour(gt, w.start, camera(r));
    BOOST_TEST(tour.candidateCount() == 20u);  // one per 1 m block along x
    BOOST_TEST_MESSAGE("corridor: " << tour.views().size() << " views, " << tour.length()
                                    << " m, coverage " << tour.coverage());
    BOOST_TEST(tour.coverage() >= 0.95);
    BOOST_TEST(tour.coverage() <= 1.0);
    BOOST_REQUIRE(!tour.views().empty());
    double xmin = L, xmax = 0;
    for (const auto &v : tour.views())
    {
        BOOST_TEST(std::abs(v.position.y() - 0.45) < 1e-9);
        BOOST_TEST(std::abs(v.position.z() - 0.45) < 1e-9);
        xmin = std::min(xmin, v.position.x());
        xmax = std::max(xmax, v.position.x());
    }
    // Lower bound: a ray enters voxels only within r of its view, and a 0.3 m cell counts as
    // seen once one of its voxels is, so a view's seen cells lie within r + 0.3 of it along x.
    // The viewable voxels are spread evenly along x (100 a 0.1 m slice), so seeing 95 % of
    // them needs views spanning xmax - xmin >= 0.95 L - 2 (r + 0.3) = 12.4 m; the tour runs
    // between cell centres, each end at most 0.15 m off: length >= 12.4 - 0.3 = 12.1 m.
    BOOST_TEST(xmax - xmin >= 0.95 * L - 2 * (r + 0.3) - 1e-9);
    BOOST_TEST(tour.length() >= 0.95 * L - 2 * (r + 0.3) - 0.3);
    // Upper bound: the best open tour from x = 1 through points on a line goes to the nearer
    // end, then to the far one: (1 - xmin) + (xmax - xmin) when the start is nearer xmin, at
    // most (1 - 0.45) + (19.45 - 0.45) = 19.55 m <= L; 0.3 m of cell rounding again.
    const double best =
        std::min(std::abs(w.start.x() - xmin), std::abs(xmax - w.start.x())) + (xmax - xmin);
    BOOST_TEST(tour.length() <= best + 0.3);
    BOOST_TEST(tour.length() <= L);
}

BOOST_AUTO_TEST_CASE(two_rooms_tour_visits_both)
{
    // Two 3 x 3 x 1 m rooms (x in [0, 3] and [9, 12]) joined by a 1 m wide corridor along y in
    // [1, 2]; start in the west room's middle (x = 1.5); range 2 m. Viewable: 9 + 6 + 9 = 24 m^3,
    // so the 5 % left unseen is at most 1.2 m^3. The east room's last two cells in x (x in
    // [11.4, 12], 1.8 m^3) hold more, so one is seen: a ray enters x = 11.4 within 2 m of its
    // view, so some view has x >= 9.4 and the tour is at least 9.4 - 1.5 - 0.3 (cell rounding)
    // = 7.6 m long. Likewise the west room's first two cells (x in [0, 0.6]) need a view at
    // x <= 2.6, in the west room.
    const World w = hire::sim::parseYamlWorld(
        "bounds: {min: [0, 0, 0], max: [12, 3, 1]}\n"
        "start: {position: [1.5, 1.5, 0.5]}\n"
        "boxes:\n"
        "  - {name: south, center: [6, 0.5, 0.5], size: [6, 1, 1]}\n"
        "  - {name: north, center: [6, 2.5, 0.5], size: [6, 1, 1]}\n",
        "rooms.yaml");
    GroundTruth gt(w);
    gt.computeRobotReach(w.start, reach(w, 2.0));
    const ReferenceTour tour(gt, w.start, camera(2.0));
    BOOST_TEST_MESSAGE("two rooms: " << tour.views().size() << " views, " << tour.length()
                                     << " m, coverage " << tour.coverage());
    BOOST_TEST(tour.coverage() >= 0.95);
    BOOST_TEST(tour.length() >= 9.4 - 1.5 - 0.3);
    bool west = false, east = false;
    for (const auto &v : tour.views())
    {
        west = west || v.position.x() <= 2.6;
        east = east || v.position.x() >= 9.4;
    }
    BOOST_TEST(west);
    BOOST_TEST(east);
    // Upper bound: out to the east room's far side and round it, well under twice the span.
    BOOST_TEST(tour.length() <= 2 * 12.0);
}

BOOST_AUTO_TEST_CASE(same_input_same_tour)
{
    const World w = corridor();
    GroundTruth gt(w);
    gt.computeRobotReach(w.start, reach(w, 3.0));
    const ReferenceTour a(gt, w.start, camera(3.0)), b(gt, w.start, camera(3.0));
    BOOST_TEST(a.length() == b.length());
    BOOST_TEST(a.coverage() == b.coverage());
    BOOST_REQUIRE(a.views().size() == b.views().size());
    for (std::size_t i = 0; i < a.views().size(); ++i)
    {
        BOOST_TEST((a.views()[i].position - b.views()[i].position).norm() == 0.0);
        BOOST_TEST(a.views()[i].yaw == b.views()[i].yaw);
    }
}

BOOST_AUTO_TEST_CASE(empty_before_robot_reach_and_bad_parameters_throw)
{
    const World w = corridor();
    GroundTruth gt(w);
    // Nothing is viewable before computeRobotReach: an empty tour.
    const ReferenceTour none(gt, w.start);
    BOOST_TEST(none.length() == 0.0);
    BOOST_TEST(none.coverage() == 0.0);
    BOOST_TEST(none.views().empty());
    const auto throwsNaming = [&](ReferenceTourParams p, const std::string &field)
    {
        try
        {
            ReferenceTour(gt, w.start, p);
        }
        catch (const InvalidInput &e)
        {
            return std::string(e.what()).find(field) != std::string::npos;
        }
        return false;
    };
    ReferenceTourParams p;
    p.yawBins = 0;
    BOOST_TEST(throwsNaming(p, "ReferenceTourParams::yawBins"));
    p = ReferenceTourParams();
    p.coverageTarget = 1.5;
    BOOST_TEST(throwsNaming(p, "ReferenceTourParams::coverageTarget"));
    p = ReferenceTourParams();
    p.range = -1;
    BOOST_TEST(throwsNaming(p, "ReferenceTourParams::range"));
    p = ReferenceTourParams();
    p.cellSize = std::nan("");
    BOOST_TEST(throwsNaming(p, "ReferenceTourParams::cellSize"));
}
