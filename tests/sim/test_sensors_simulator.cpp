#define BOOST_TEST_MODULE SensorsSimulator
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "hire/sim/Simulator.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    /// A 10 x 4 m hall with a wall across it at x = 6 and a person walking across at x = 3.
    World hall()
    {
        World w;
        w.name = "hall";
        w.bounds = Box3(Vec3(0, -2, 0), Vec3(10, 2, 3));
        w.start = Vec3(1, 0, 1);
        OrientedBox b;
        b.name = "wall";
        b.center = Vec3(6, 0, 1.5);
        b.size = Vec3(0.2, 4, 3);
        w.boxes = {b};
        Person p;
        p.waypoints = {Vec3(3, -1.5, 0), Vec3(3, 1.5, 0)};
        w.people = {p};
        return w;
    }

    ReferenceState hover(const Vec3 &p)
    {
        ReferenceState r;
        r.position = p;
        return r;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(clock_and_camera_rate)
{
    Simulator sim(hall());
    BOOST_TEST(sim.time() == 0.0);
    BOOST_TEST(sim.uav().position().isApprox(Vec3(1, 0, 1)));
    int frames = 0;
    for (int i = 0; i < 100; ++i)
    {
        if (sim.cameraDue())
        {
            const DepthImage img = sim.renderDepth();
            BOOST_TEST_REQUIRE(img.width == 96);
            BOOST_TEST_REQUIRE(!sim.cameraDue());
            // On the optical axis: the wall across the hall 4.9 m ahead, or the person's front
            // face 1.75 m ahead while it crosses.
            const float d = img.at(48, 32);
            BOOST_TEST_REQUIRE(std::min(std::abs(d - 4.9f), std::abs(d - 1.75f)) < 1e-5f);
            ++frames;
        }
        sim.step(hover(Vec3(1, 0, 1)));
    }
    BOOST_TEST(sim.steps() == 100);
    BOOST_TEST(sim.time() == 1.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(frames == 10);     // t = 0, 0.1, ..., 0.9
    BOOST_TEST(sim.cameraDue());  // t = 1.0
    BOOST_TEST(sim.uav().position().isApprox(Vec3(1, 0, 1)));
    BOOST_TEST(sim.monitor().staticCollisions() == 0);
    BOOST_TEST(sim.monitor().checks() == 101);
}

BOOST_AUTO_TEST_CASE(flying_into_the_wall_is_one_static_collision)
{
    Simulator sim(hall());
    // Pull towards x = 8 at y = 1.9 (beside the person's path ends): hits the wall at x = 6.
    for (int i = 0; i < 1500; ++i)
        sim.step(hover(Vec3(8, 1.9, 1)));
    BOOST_TEST(sim.monitor().staticCollisions() == 1);
    BOOST_TEST(sim.uav().position().x() > 7.0);  // the model has no contact physics
    BOOST_TEST(sim.uav().flownLength() > 7.0);
}

BOOST_AUTO_TEST_CASE(detections_and_determinism)
{
    SimulatorParams p;
    p.camera.noiseStd = 0.02;
    p.detector.positionNoiseStd = 0.05;
    Simulator a(hall(), p), b(hall(), p);
    for (int i = 0; i < 300; ++i)
    {
        a.step(hover(Vec3(1, 0, 1)));
        b.step(hover(Vec3(1, 0, 1)));
        if (a.cameraDue())
        {
            BOOST_TEST_REQUIRE(b.cameraDue());
            BOOST_TEST_REQUIRE(a.renderDepth().depth == b.renderDepth().depth);
            const DynamicObstacles da = a.detectPeople(), db = b.detectPeople();
            BOOST_TEST_REQUIRE(da.size() == db.size());
            for (std::size_t k = 0; k < da.size(); ++k)
                BOOST_TEST_REQUIRE(da[k].position == db[k].position);
        }
    }
    // At t = 3 s the person is centred at (3, 0) in front of the UAV.
    const DynamicObstacles seen = a.detectPeople();
    BOOST_TEST_REQUIRE(seen.size() == 1u);
    BOOST_TEST((seen[0].position - Vec3(3, 0, 0.9)).norm() < 0.3);
    BOOST_TEST(seen[0].stamp == 3.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(bad_parameters_throw)
{
    SimulatorParams p;
    p.dt = 0;
    BOOST_CHECK_THROW(Simulator(hall(), p), InvalidInput);
    p = SimulatorParams();
    p.robotHalfExtents = Vec3(0.25, 0, 0.15);
    BOOST_CHECK_THROW(Simulator(hall(), p), InvalidInput);
    p = SimulatorParams();
    p.camera.width = 1000;
    BOOST_CHECK_THROW(Simulator(hall(), p), InvalidInput);
    World bad = hall();
    bad.boxes[0].size.x() = -1;
    BOOST_CHECK_THROW(Simulator(bad, SimulatorParams()), InvalidInput);
}
