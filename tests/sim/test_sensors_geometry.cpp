#define BOOST_TEST_MODULE SensorsGeometry
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "hire/sim/GeometryQueries.h"
#include "hire/sim/World.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    OrientedBox makeBox(const Vec3 &c, const Vec3 &size, double yaw = 0.0, double pitch = 0.0)
    {
        OrientedBox b;
        b.center = c;
        b.size = size;
        b.rotation =
            (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()))
                .toRotationMatrix();
        return b;
    }

    geom::Obb obb(const Vec3 &c, const Vec3 &size, double yaw = 0.0, double pitch = 0.0)
    {
        return geom::Obb::fromOriented(makeBox(c, size, yaw, pitch), "test box");
    }

    /// Upper bound on the box distance by sampling A's surface on a fine grid.
    double sampledDistance(const Box3 &a, const geom::Obb &b, int n)
    {
        double best = 1e300;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                for (int k = 0; k <= n; ++k)
                {
                    if (i != 0 && i != n && j != 0 && j != n && k != 0 && k != n)
                        continue;  // surface points only
                    const Vec3 f(double(i) / n, double(j) / n, double(k) / n);
                    const Vec3 p = a.min() + f.cwiseProduct(a.sizes());
                    best = std::min(best, geom::pointDistance(p, b));
                }
        return best;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(ray_vs_axis_aligned_and_rotated_box)
{
    double s = -1;
    const geom::Obb a = obb(Vec3(5, 0, 0), Vec3(2, 2, 2));
    BOOST_TEST_REQUIRE(geom::rayObb(Vec3::Zero(), Vec3::UnitX(), a, s));
    BOOST_TEST(s == 4.0, boost::test_tools::tolerance(1e-12));
    // A non-unit direction scales the parameter.
    BOOST_TEST_REQUIRE(geom::rayObb(Vec3::Zero(), 2.0 * Vec3::UnitX(), a, s));
    BOOST_TEST(s == 2.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!geom::rayObb(Vec3::Zero(), -Vec3::UnitX(), a, s));
    BOOST_TEST(!geom::rayObb(Vec3(0, 1.01, 0), Vec3::UnitX(), a, s));
    BOOST_TEST_REQUIRE(geom::rayObb(Vec3(5, 0, 0), Vec3::UnitY(), a, s));  // inside
    BOOST_TEST(s == 0.0);

    // Rotated 45 deg about z: the ray along x meets the vertical edge at x = 5 - sqrt(2).
    const geom::Obb r = obb(Vec3(5, 0, 0), Vec3(2, 2, 2), M_PI / 4);
    BOOST_TEST_REQUIRE(geom::rayObb(Vec3::Zero(), Vec3::UnitX(), r, s));
    BOOST_TEST(s == 5.0 - std::sqrt(2.0), boost::test_tools::tolerance(1e-12));
    // At y = 0.5 the ray meets the edge from (5 - sqrt 2, 0) to (5, sqrt 2): x = 5.5 - sqrt 2.
    BOOST_TEST_REQUIRE(geom::rayObb(Vec3(0, 0.5, 0), Vec3::UnitX(), r, s));
    BOOST_TEST(s == 5.5 - std::sqrt(2.0), boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(ray_vs_cylinder_and_floor)
{
    Cylinder c;
    c.center = Vec3(4, 0, 1);
    c.radius = 0.5;
    c.height = 2.0;
    const auto cyl = geom::UprightCylinder::fromCylinder(c, "test cylinder");
    double s;
    BOOST_TEST_REQUIRE(geom::rayCylinder(Vec3(0, 0, 1), Vec3::UnitX(), cyl, s));
    BOOST_TEST(s == 3.5, boost::test_tools::tolerance(1e-12));
    // Chord at y = 0.3: x = 4 - sqrt(0.25 - 0.09) = 3.6.
    BOOST_TEST_REQUIRE(geom::rayCylinder(Vec3(0, 0.3, 1), Vec3::UnitX(), cyl, s));
    BOOST_TEST(s == 3.6, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!geom::rayCylinder(Vec3(0, 0.51, 1), Vec3::UnitX(), cyl, s));
    // Top cap from above, and a ray passing over the top.
    BOOST_TEST_REQUIRE(geom::rayCylinder(Vec3(4.2, 0, 5), -Vec3::UnitZ(), cyl, s));
    BOOST_TEST(s == 3.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!geom::rayCylinder(Vec3(0, 0, 2.01), Vec3::UnitX(), cyl, s));
    BOOST_TEST_REQUIRE(geom::rayCylinder(Vec3(4, 0, 1), Vec3::UnitX(), cyl, s));
    BOOST_TEST(s == 0.0);

    BOOST_TEST_REQUIRE(geom::rayFloor(Vec3(0, 0, 2), Vec3(1, 0, -1), s));
    BOOST_TEST(s == 2.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!geom::rayFloor(Vec3(0, 0, 2), Vec3(1, 0, 0), s));
    BOOST_TEST_REQUIRE(geom::rayFloor(Vec3(0, 0, -1), Vec3(0, 0, 1), s));
    BOOST_TEST(s == 0.0);
}

BOOST_AUTO_TEST_CASE(separating_axis_overlap)
{
    // A 2 x 2 square rotated 45 deg reaches x = sqrt(2) on the x axis.
    const geom::Obb r = obb(Vec3::Zero(), Vec3(2, 2, 2), M_PI / 4);
    BOOST_TEST(geom::overlaps(Box3(Vec3(1.40, -0.1, -0.1), Vec3(2, 0.1, 0.1)), r));
    BOOST_TEST(!geom::overlaps(Box3(Vec3(1.42, -0.1, -0.1), Vec3(2, 0.1, 0.1)), r));
    // Near the corner region, only the edge-edge / rotated face axes separate.
    BOOST_TEST(!geom::overlaps(Box3(Vec3(0.8, 0.8, -0.1), Vec3(1.5, 1.5, 0.1)), r));
    BOOST_TEST(geom::overlaps(Box3(Vec3(0.6, 0.6, -0.1), Vec3(1.5, 1.5, 0.1)), r));
    // Touching faces are not an overlap.
    const geom::Obb a = obb(Vec3(0, 0, 0), Vec3(2, 2, 2));
    BOOST_TEST(!geom::overlaps(Box3(Vec3(1, -1, -1), Vec3(2, 1, 1)), a));
    BOOST_TEST(!geom::overlaps(Box3(Vec3(1, -1, -1), Vec3(2, 1, 1)),
                               Box3(Vec3(-1, -1, -1), Vec3(1, 1, 1))));

    Cylinder c;
    c.center = Vec3(0, 0, 1);
    c.radius = 1.0;
    c.height = 2.0;
    const auto cyl = geom::UprightCylinder::fromCylinder(c, "cylinder");
    const double d = 1.0 / std::sqrt(2.0);
    BOOST_TEST(geom::overlaps(Box3(Vec3(d - 0.01, d - 0.01, 0.5), Vec3(2, 2, 1)), cyl));
    BOOST_TEST(!geom::overlaps(Box3(Vec3(d + 0.01, d + 0.01, 0.5), Vec3(2, 2, 1)), cyl));
    BOOST_TEST(!geom::overlaps(Box3(Vec3(-0.1, -0.1, 2.0), Vec3(0.1, 0.1, 3)), cyl));
}

BOOST_AUTO_TEST_CASE(exact_distances_on_hand_cases)
{
    const Box3 robot(Vec3(-0.25, -0.25, 0.85), Vec3(0.25, 0.25, 1.15));
    BOOST_TEST(geom::distance(robot, Box3(Vec3(3.25, 4.25, 0), Vec3(4, 5, 1))) == 5.0,
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(geom::distance(robot, Box3(Vec3(0, 0, 0), Vec3(1, 1, 2))) == 0.0);
    BOOST_TEST(geom::distanceToFloor(robot) == 0.85, boost::test_tools::tolerance(1e-12));

    Cylinder c;
    c.center = Vec3(3.25, 0, 1);
    c.radius = 0.5;
    c.height = 2;
    BOOST_TEST(geom::distance(robot, geom::UprightCylinder::fromCylinder(c, "c")) == 2.5,
               boost::test_tools::tolerance(1e-12));
    c.center = Vec3(3.25, 4.25, 5.15);  // corner gap (3, 4) minus radius 0.5, z gap 3
    BOOST_TEST(
        geom::distance(robot, geom::UprightCylinder::fromCylinder(c, "c")) == std::hypot(4.5, 3.0),
        boost::test_tools::tolerance(1e-12));

    // Diamond (45 deg) of half-diagonal sqrt(2) centred at x = 3: nearest corner at 3 - sqrt2.
    const geom::Obb r = obb(Vec3(3, 0, 1), Vec3(2, 2, 0.3), M_PI / 4);
    BOOST_TEST(geom::distance(robot, r) == 3.0 - std::sqrt(2.0) - 0.25,
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(geom::segmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1), Vec3(1, 1, 1)) ==
                   std::sqrt(2.0),
               boost::test_tools::tolerance(1e-12));  // parallel
    BOOST_TEST(
        geom::segmentDistance(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 2), Vec3(0, 1, 2)) == 2.0,
        boost::test_tools::tolerance(1e-12));  // skew, crossing
    BOOST_TEST(
        geom::segmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(3, 0, 0)) == 2.0,
        boost::test_tools::tolerance(1e-12));  // point segment
}

BOOST_AUTO_TEST_CASE(general_and_prism_distance_agree_and_match_sampling)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos(-3, 3), size(0.2, 2.0), ang(-M_PI, M_PI);
    for (int trial = 0; trial < 200; ++trial)
    {
        const Vec3 c(pos(rng), pos(rng), pos(rng));
        const Box3 a(c, c + Vec3(size(rng), size(rng), size(rng)));
        // Upright boxes: the 2-D fast path equals the general feature-pair computation.
        geom::Obb b = obb(Vec3(pos(rng), pos(rng), pos(rng)), Vec3(size(rng), size(rng), size(rng)),
                          ang(rng));
        BOOST_TEST_REQUIRE(b.verticalAxis == 2);
        const double fast = geom::distance(a, b);
        geom::Obb general = b;
        general.verticalAxis = -1;
        BOOST_TEST(fast == geom::distance(a, general), boost::test_tools::tolerance(1e-9));
        BOOST_TEST((fast == 0.0) == geom::overlaps(a, b));

        // Tilted boxes: exact distance is a lower bound of, and close to, a sampled one.
        const geom::Obb t = obb(Vec3(pos(rng), pos(rng), pos(rng)),
                                Vec3(size(rng), size(rng), size(rng)), ang(rng), ang(rng));
        BOOST_TEST_REQUIRE(t.verticalAxis == -1);
        const double exact = geom::distance(a, t);
        if (exact > 0.0)
        {
            const double sampled = sampledDistance(a, t, 40);
            BOOST_TEST(exact <= sampled + 1e-12);
            BOOST_TEST(sampled - exact <= 0.1);  // grid spacing <= 2 m / 40 per axis
        }
        else
            BOOST_TEST(geom::overlaps(a, t));
    }
}

BOOST_AUTO_TEST_CASE(bad_primitives_throw)
{
    OrientedBox b = makeBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
    b.center.x() = std::nan("");
    BOOST_CHECK_THROW(geom::Obb::fromOriented(b, "b"), InvalidInput);
    b = makeBox(Vec3(0, 0, 0), Vec3(1, -1, 1));
    BOOST_CHECK_THROW(geom::Obb::fromOriented(b, "b"), InvalidInput);
    b = makeBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
    b.rotation(0, 0) = 2.0;
    BOOST_CHECK_THROW(geom::Obb::fromOriented(b, "b"), InvalidInput);
    Cylinder c;
    c.radius = 0.0;
    BOOST_CHECK_THROW(geom::UprightCylinder::fromCylinder(c, "c"), InvalidInput);
}
