#define BOOST_TEST_MODULE WorldPerson
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "hire/sim/World.h"

using hire::Vec3;
using hire::sim::Person;

namespace
{
    Person walker(std::vector<Vec3> waypoints, double speed)
    {
        Person p;
        p.name = "walker";
        p.waypoints = std::move(waypoints);
        p.speed = speed;
        return p;
    }

    void checkClose(const Vec3 &a, const Vec3 &b, double tol = 1e-9)
    {
        BOOST_TEST((a - b).norm() <= tol,
                   "got (" << a.transpose() << "), expected (" << b.transpose() << ")");
    }
}  // namespace

// The corridor world's first person: (1, 1) <-> (3, 1) at 0.5 m/s, 1.8 m tall.
BOOST_AUTO_TEST_CASE(two_waypoints_ping_pong)
{
    const Person p = walker({Vec3(1, 1, 0), Vec3(3, 1, 0)}, 0.5);
    checkClose(p.positionAt(0.0), Vec3(1, 1, 0.9));  // centre z = ground + size.z / 2
    checkClose(p.positionAt(2.0), Vec3(2, 1, 0.9));
    checkClose(p.positionAt(4.0), Vec3(3, 1, 0.9));    // the far end
    checkClose(p.positionAt(5.0), Vec3(2.5, 1, 0.9));  // walking back
    checkClose(p.positionAt(8.0), Vec3(1, 1, 0.9));    // home after one period
    checkClose(p.positionAt(9.0), Vec3(1.5, 1, 0.9));
    checkClose(p.positionAt(1000.0 + 5.0), Vec3(2.5, 1, 0.9));  // 125 periods later
    checkClose(p.velocityAt(1.0), Vec3(0.5, 0, 0));
    checkClose(p.velocityAt(5.0), Vec3(-0.5, 0, 0));
    checkClose(p.velocityAt(9.0), Vec3(0.5, 0, 0));
}

BOOST_AUTO_TEST_CASE(polyline_turns_at_both_ends)
{
    // L-shaped path of length 4 at 1 m/s: period 8 s.
    const Person p = walker({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0)}, 1.0);
    checkClose(p.positionAt(1.0), Vec3(1, 0, 0.9));
    checkClose(p.positionAt(3.0), Vec3(2, 1, 0.9));
    checkClose(p.positionAt(4.5), Vec3(2, 1.5, 0.9));  // turned at (2, 2) half a second ago
    checkClose(p.velocityAt(4.5), Vec3(0, -1, 0));
    checkClose(p.positionAt(7.0), Vec3(1, 0, 0.9));
    checkClose(p.velocityAt(7.0), Vec3(-1, 0, 0));
    checkClose(p.positionAt(9.0), Vec3(1, 0, 0.9));
    checkClose(p.velocityAt(9.0), Vec3(1, 0, 0));
    // The speed along the path is constant: 0.1 s apart the centre moved 0.1 m.
    for (double t = 0.05; t < 16.0; t += 0.37)
    {
        const double moved = (p.positionAt(t + 0.01) - p.positionAt(t)).norm();
        BOOST_TEST(moved <= 0.01 + 1e-9);
        BOOST_TEST(std::abs(p.velocityAt(t).norm() - 1.0) < 1e-9);
    }
}

BOOST_AUTO_TEST_CASE(box_and_detector_output)
{
    hire::sim::World w;
    w.people.push_back(walker({Vec3(1, 1, 0), Vec3(3, 1, 0)}, 0.5));
    Person tall = walker({Vec3(5, 0, 0.5), Vec3(5, 4, 0.5)}, 1.0);
    tall.size = Vec3(0.4, 0.6, 2.0);
    w.people.push_back(tall);
    const hire::Box3 b = w.people[1].boxAt(1.0);
    checkClose(b.min(), Vec3(4.8, 0.7, 0.5));
    checkClose(b.max(), Vec3(5.2, 1.3, 2.5));
    const auto obstacles = w.peopleAt(3.0);
    BOOST_TEST(obstacles.size() == 2u);
    BOOST_TEST(obstacles[0].id == 0);
    BOOST_TEST(obstacles[1].id == 1);
    BOOST_TEST(obstacles[1].stamp == 3.0);
    checkClose(obstacles[1].position, Vec3(5, 3, 1.5));
    checkClose(obstacles[1].velocity, Vec3(0, 1, 0));
    checkClose(obstacles[1].size, Vec3(0.4, 0.6, 2.0));
    // Constant-velocity prediction agrees with the walk while no turn happens.
    checkClose(obstacles[1].predict(3.5), w.people[1].positionAt(3.5));
}

BOOST_AUTO_TEST_CASE(standing_people_and_bad_input)
{
    const Person still = walker({Vec3(2, 2, 0)}, 0.5);
    checkClose(still.positionAt(10.0), Vec3(2, 2, 0.9));
    checkClose(still.velocityAt(10.0), Vec3::Zero());
    const Person stopped = walker({Vec3(0, 0, 0), Vec3(1, 0, 0)}, 0.0);
    checkClose(stopped.positionAt(10.0), Vec3(0, 0, 0.9));
    checkClose(stopped.velocityAt(10.0), Vec3::Zero());
    const Person p = walker({Vec3(0, 0, 0), Vec3(1, 0, 0)}, 0.5);
    BOOST_CHECK_THROW(p.positionAt(std::numeric_limits<double>::quiet_NaN()), hire::InvalidInput);
    BOOST_CHECK_THROW(p.velocityAt(std::numeric_limits<double>::infinity()), hire::InvalidInput);
    const Person nobody = walker({}, 0.5);
    BOOST_CHECK_THROW(nobody.positionAt(0.0), hire::InvalidInput);
}
