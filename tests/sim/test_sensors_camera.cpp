#define BOOST_TEST_MODULE SensorsCamera
#include <boost/test/unit_test.hpp>

#include <octomap/OcTree.h>

#include <cmath>
#include <random>

#include "hire/map/OccupancyMap.h"
#include "hire/sim/DepthCamera.h"
#include "hire/sim/World.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    OrientedBox box(const Vec3 &c, const Vec3 &size, double yaw = 0.0, double pitch = 0.0)
    {
        OrientedBox b;
        b.center = c;
        b.size = size;
        b.rotation =
            (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()))
                .toRotationMatrix();
        return b;
    }

    /// World-frame direction of pixel (u, v) with unit optical z (so its parameter is z-depth).
    Vec3 pixelRay(const CameraIntrinsics &k, const Eigen::Isometry3d &T_world_body, int u, int v)
    {
        const Vec3 d((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
        return (T_world_body * opticalToBody()).linear() * d;
    }

    /// The image World::raycast predicts (an independent code path: grid DDA, not rasterising).
    DepthImage raycastImage(const World &w, const DepthCamera &cam, const Eigen::Isometry3d &T,
                            double t)
    {
        const CameraIntrinsics k = cam.intrinsics();
        DepthImage img(k.width, k.height, 0.0f);
        for (int v = 0; v < k.height; ++v)
            for (int u = 0; u < k.width; ++u)
            {
                const Vec3 d = pixelRay(k, T, u, v);
                const double s = w.raycast(T.translation(), d, cam.params().range, t, true);
                if (std::isfinite(s) && s > 0.0)
                    img.at(u, v) = float(s / d.norm());
            }
        return img;
    }

    int countMismatches(const DepthImage &a, const DepthImage &b)
    {
        int bad = 0;
        for (std::size_t i = 0; i < a.depth.size(); ++i)
            bad += std::abs(a.depth[i] - b.depth[i]) > 1e-5f * std::max(1.0f, b.depth[i]);
        return bad;
    }

    World wallWorld(double d)
    {
        World w;
        w.floor = false;
        w.boxes = {box(Vec3(d + 0.5, 0, 0), Vec3(1, 100, 100))};
        return w;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(intrinsics_and_parameter_checks)
{
    DepthCamera cam;
    const CameraIntrinsics k = cam.intrinsics();
    const CameraIntrinsics ref = CameraIntrinsics::fromFov(96, 64, 86, 57);
    BOOST_TEST(k.width == 96);
    BOOST_TEST(k.height == 64);
    BOOST_TEST(k.fx == ref.fx);
    BOOST_TEST(k.fy == ref.fy);
    BOOST_TEST(k.cx == 48.0);
    BOOST_TEST(k.cy == 32.0);
    DepthCameraParams p;
    p.width = 0;
    BOOST_CHECK_THROW(DepthCamera{p}, InvalidInput);
    p = DepthCameraParams();
    p.height = 481;
    BOOST_CHECK_THROW(DepthCamera{p}, InvalidInput);
    p = DepthCameraParams();
    p.range = -1;
    BOOST_CHECK_THROW(DepthCamera{p}, InvalidInput);
    p = DepthCameraParams();
    p.noiseStd = std::nan("");
    BOOST_CHECK_THROW(DepthCamera{p}, InvalidInput);
    p = DepthCameraParams();
    p.hfovDeg = 0.5;
    BOOST_CHECK_THROW(DepthCamera{p}, InvalidInput);
    Eigen::Isometry3d bad = bodyPose(Vec3(0, 0, 1), 0);
    bad.translation().x() = std::nan("");
    BOOST_CHECK_THROW(cam.render(wallWorld(3), 0, bad), InvalidInput);
}

BOOST_AUTO_TEST_CASE(wall_facing_the_camera_gives_exact_depths)
{
    DepthCamera cam;
    const DepthImage img = cam.render(wallWorld(3.0), 0.0, bodyPose(Vec3(0, 0, 1), 0.0));
    BOOST_TEST_REQUIRE(img.width == 96);
    BOOST_TEST_REQUIRE(img.height == 64);
    for (float z : img.depth)
        BOOST_TEST_REQUIRE(std::abs(z - 3.0) <= 1e-6);

    // Yawed 30 deg: z-depth of pixel ray d (unit optical z) hitting x = 3 is 3 / d.x.
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), M_PI / 6);
    const DepthImage yawed = cam.render(wallWorld(3.0), 0.0, T);
    int hits = 0, none = 0;
    for (int v = 0; v < 64; ++v)
        for (int u = 0; u < 96; ++u)
        {
            const Vec3 d = pixelRay(cam.intrinsics(), T, u, v);
            const double z = 3.0 / d.x();
            const double expect = (d.x() > 0 && z * d.norm() <= 5.0) ? z : 0.0;
            BOOST_TEST_REQUIRE(std::abs(yawed.at(u, v) - expect) <= 1e-6 * std::max(1.0, expect));
            hits += expect > 0;
            none += expect == 0;
        }
    BOOST_TEST(hits > 1000);
    BOOST_TEST(none > 100);  // the far side of the wall is out of range

    // Range cut: at 4.9 m a pixel returns iff its range 4.9 |d| is within 5 m.
    const DepthImage far = cam.render(wallWorld(4.9), 0.0, bodyPose(Vec3(0, 0, 1), 0.0));
    for (int v = 0; v < 64; ++v)
        for (int u = 0; u < 96; ++u)
        {
            const double n = pixelRay(cam.intrinsics(), bodyPose(Vec3::Zero(), 0), u, v).norm();
            BOOST_TEST_REQUIRE((far.at(u, v) > 0.0f) == (4.9 * n <= 5.0));
        }
    BOOST_TEST(cam.render(wallWorld(6.0), 0.0, bodyPose(Vec3(0, 0, 1), 0.0)).depth ==
               std::vector<float>(96 * 64, 0.0f));
}

BOOST_AUTO_TEST_CASE(a_wall_beside_the_camera_hides_what_is_behind_it_from_the_map)
{
    // A maze corridor: a 2.5 m wall 2 m to the left of a camera looking along it. Pixels that
    // graze the wall beyond 5 m have no return; the map must clear them only up to 5 m along
    // the ray, which stays on the camera's side (cleared to z-depth 5 m the corner rays ran 7 m
    // and mapped a free band up to 0.8 m deep behind the wall, the maze stall of issue 6).
    World w;
    w.floor = true;
    const double wallY = 2.0, thickness = 0.2;
    w.boxes = {box(Vec3(10, wallY + 0.5 * thickness, 1.25), Vec3(20, thickness, 2.5))};
    MapParams mp;
    mp.bounds = Box3(Vec3(-2, -3, 0), Vec3(12, 5, 2.5));
    OccupancyMap map(mp);
    DepthCamera cam;
    for (double yaw = -0.8; yaw <= 0.8; yaw += 0.1)
    {
        const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), yaw);
        map.insertDepthImage(cam.render(w, 0.0, T), cam.intrinsics(), T * opticalToBody(), 0.1,
                             cam.params().range);
    }
    std::size_t freeNear = 0, freeBehind = 0;
    for (double x = 0.05; x < 12; x += 0.1)
        for (double z = 0.05; z < 2.5; z += 0.1)
        {
            freeNear += map.state(Vec3(x, wallY - 0.15, z)) == VoxelState::Free;
            for (double y = wallY + thickness + 0.05; y < 5; y += 0.1)
                freeBehind += map.state(Vec3(x, y, z)) == VoxelState::Free;
        }
    BOOST_TEST(freeNear > 500u);   // the wall's face was seen...
    BOOST_TEST(freeBehind == 0u);  // ...and nothing behind it
}

BOOST_AUTO_TEST_CASE(rotated_box_and_cylinder_hits)
{
    DepthCamera cam;
    const CameraIntrinsics k = cam.intrinsics();
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), 0.0);
    // A unit cube yawed 45 deg at x = 4: near faces are the lines x - (4 - r) = |y|, r = sqrt .5.
    World w;
    w.floor = false;
    w.boxes = {box(Vec3(4, 0, 1), Vec3(1, 1, 1), M_PI / 4)};
    const DepthImage img = cam.render(w, 0.0, T);
    const double r = std::sqrt(0.5);
    for (int u = 44; u < 52; ++u)
        for (int v = 28; v < 36; ++v)
        {
            const Vec3 d = pixelRay(k, T, u, v);  // (1, a, b)
            const double expect = (4.0 - r) / (1.0 - std::abs(d.y()));
            BOOST_TEST_REQUIRE(std::abs(img.at(u, v) - expect) <= 1e-5);
        }
    BOOST_TEST(img.at(0, 0) == 0.0f);

    // Cylinder r = 0.5 at x = 3: (t - 3)^2 + a^2 t^2 = 0.25, nearest root.
    World c;
    c.floor = false;
    Cylinder cyl;
    cyl.center = Vec3(3, 0, 1);
    cyl.radius = 0.5;
    cyl.height = 2.0;
    c.cylinders = {cyl};
    const DepthImage ci = cam.render(c, 0.0, T);
    for (int u = 40; u < 56; ++u)
    {
        const Vec3 d = pixelRay(k, T, u, 32);
        const double a = 1.0 + d.y() * d.y();
        const double expect = (6.0 - std::sqrt(36.0 - 4.0 * a * 8.75)) / (2.0 * a);
        BOOST_TEST_REQUIRE(std::abs(ci.at(u, 32) - expect) <= 1e-5);
    }
    BOOST_TEST(ci.at(0, 32) == 0.0f);
}

BOOST_AUTO_TEST_CASE(floor_and_sky)
{
    DepthCamera cam;
    World w;  // floor only
    // Nose 60 deg up: every ray rises, no return anywhere.
    Eigen::Isometry3d up = bodyPose(Vec3(0, 0, 1), 0.3);
    up.linear() = up.linear() * Eigen::AngleAxisd(-M_PI / 3, Vec3::UnitY()).toRotationMatrix();
    BOOST_TEST(cam.render(w, 0, up).depth == std::vector<float>(96 * 64, 0.0f));
    // Nose 20 deg down: lower rows hit the floor at -z / d.z when within range.
    Eigen::Isometry3d down = bodyPose(Vec3(0, 0, 1), 0.3);
    down.linear() = down.linear() * Eigen::AngleAxisd(M_PI / 9, Vec3::UnitY()).toRotationMatrix();
    const DepthImage img = cam.render(w, 0, down);
    int hits = 0, none = 0;
    for (int v = 0; v < 64; ++v)
        for (int u = 0; u < 96; ++u)
        {
            const Vec3 d = pixelRay(cam.intrinsics(), down, u, v);
            const double z = d.z() < 0 ? -1.0 / d.z() : 0.0;
            const double expect = (z > 0 && z * d.norm() <= 5.0) ? z : 0.0;
            BOOST_TEST_REQUIRE(std::abs(img.at(u, v) - expect) <= 1e-6 * std::max(1.0, expect));
            hits += expect > 0;
            none += expect == 0;
        }
    BOOST_TEST(hits > 500);
    BOOST_TEST(none > 500);
}

BOOST_AUTO_TEST_CASE(people_are_rendered_at_their_time)
{
    DepthCamera cam;
    World w;
    w.floor = false;
    Person p;
    p.waypoints = {Vec3(3, -1, 0), Vec3(3, 1, 0)};
    p.speed = 0.5;
    w.people = {p};
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), 0.0);
    BOOST_TEST(cam.render(w, 2.0, T).at(48, 32) == 2.75f);  // centred at t = 2
    BOOST_TEST(cam.render(w, 0.0, T).at(48, 32) == 0.0f);   // still at y = -1
}

BOOST_AUTO_TEST_CASE(rasteriser_matches_raycasts_in_cluttered_worlds)
{
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> xy(0, 12), z(0, 3), sz(0.1, 2.5), ang(-M_PI, M_PI);
    // Every draw in a statement of its own, so that both compilers build the same scene (the
    // order of a call's arguments is unspecified: GCC evaluates them last to first).
    const auto draw = [&rng](auto &dx, auto &dy, auto &dz)
    {
        const double x = dx(rng), y = dy(rng), zz = dz(rng);
        return Vec3(x, y, zz);
    };
    World w;
    for (int i = 0; i < 120; ++i)
    {
        const Vec3 centre = draw(xy, xy, z), size = draw(sz, sz, sz);
        const double yaw = ang(rng), tilt = i % 3 == 0 ? ang(rng) : 0.0;
        w.boxes.push_back(box(centre, size, yaw, tilt));
    }
    for (int i = 0; i < 20; ++i)
    {
        Cylinder c;
        c.center = draw(xy, xy, z);
        c.radius = 0.3 * sz(rng);
        c.height = sz(rng);
        w.cylinders.push_back(c);
    }
    for (int i = 0; i < 5; ++i)
    {
        Person p;
        const double ax = xy(rng), ay = xy(rng), bx = xy(rng), by = xy(rng);
        p.waypoints = {Vec3(ax, ay, 0), Vec3(bx, by, 0)};
        w.people.push_back(p);
    }
    DepthCamera cam;
    int compared = 0;
    for (int pose = 0; pose < 40; ++pose)
    {
        const Vec3 at = draw(xy, xy, z);
        Eigen::Isometry3d T = bodyPose(Vec3(at.x(), at.y(), 0.2 + at.z()), ang(rng));
        if (pose % 4 == 0)  // some tilted views
            T.linear() =
                T.linear() * Eigen::AngleAxisd(0.5 * ang(rng), Vec3::UnitY()).toRotationMatrix();
        const double t = 0.5 * pose;
        const DepthImage got = cam.render(w, t, T);
        const DepthImage want = raycastImage(w, cam, T, t);
        BOOST_TEST_REQUIRE(countMismatches(got, want) == 0);
        for (float d : want.depth)
            compared += d > 0.0f;
    }
    BOOST_TEST(compared > 40 * 2000);  // 40 images of 96 x 64 pixels, most of them hitting
}

BOOST_AUTO_TEST_CASE(octree_world_matches_raycasts)
{
    // A 6 x 6 x 3 m room of known space with occupied walls, a pillar, and unknown outside.
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    for (int i = 0; i < 60; ++i)
        for (int j = 0; j < 60; ++j)
            for (int k = 0; k < 30; ++k)
            {
                const bool wall = i == 0 || j == 0 || i == 59 || j == 59 || k == 0 || k == 29;
                const bool pillar = i >= 30 && i < 35 && j >= 20 && j < 26;
                tree->updateNode(
                    octomap::point3d(0.1f * i + 0.05f, 0.1f * j + 0.05f, 0.1f * k + 0.05f),
                    wall || pillar);
            }
    World w;
    w.floor = false;
    w.groundTruth = tree;
    w.boxes = {box(Vec3(1.5, 4, 1), Vec3(0.5, 0.5, 2), 0.4)};
    DepthCamera cam;
    for (int pose = 0; pose < 8; ++pose)
    {
        const Eigen::Isometry3d T =
            bodyPose(Vec3(1.0 + 0.5 * pose, 1.5 + 0.3 * pose, 1.2), 0.8 * pose);
        const DepthImage got = cam.render(w, 0.0, T);
        BOOST_TEST_REQUIRE(countMismatches(got, raycastImage(w, cam, T, 0.0)) == 0);
        int returns = 0;
        for (float d : got.depth)
            returns += d > 0.0f;
        BOOST_TEST(returns > 3000);  // a closed room: most rays meet a surface in range
    }
}

BOOST_AUTO_TEST_CASE(noise_is_seeded_and_gaussian)
{
    DepthCameraParams p;
    p.noiseStd = 0.05;
    p.seed = 42;
    DepthCamera a(p), b(p);
    p.seed = 43;
    DepthCamera c(p);
    const World w = wallWorld(3.0);
    const Eigen::Isometry3d T = bodyPose(Vec3(0, 0, 1), 0.0);
    const DepthImage ia = a.render(w, 0, T), ib = b.render(w, 0, T), ic = c.render(w, 0, T);
    BOOST_TEST(ia.depth == ib.depth);
    BOOST_TEST(ia.depth != ic.depth);
    BOOST_TEST(a.render(w, 0, T).depth != ia.depth);  // the stream moves on
    double sum = 0, sq = 0;
    for (float z : ia.depth)
    {
        sum += z - 3.0;
        sq += (z - 3.0) * (z - 3.0);
    }
    const double n = double(ia.depth.size());
    BOOST_TEST(std::abs(sum / n) < 0.003);
    BOOST_TEST(std::sqrt(sq / n) == 0.05, boost::test_tools::tolerance(0.05));
}

BOOST_AUTO_TEST_CASE(mesh_triangles_render_as_raycasts_predict)
{
    // A 4 x 4 m square tube along x of 30 m long triangles (walls y = +-2, ceiling z = 4, the
    // floor below), closed by an end wall at x = 30, with a tilted triangle inside.
    TriangleMesh m;
    const auto quad = [&](const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &d)
    {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
    };
    const double L = 30.0;
    quad(Vec3(-1, -2, 0), Vec3(L, -2, 0), Vec3(L, -2, 4), Vec3(-1, -2, 4));
    quad(Vec3(-1, 2, 0), Vec3(L, 2, 0), Vec3(L, 2, 4), Vec3(-1, 2, 4));
    quad(Vec3(-1, -2, 4), Vec3(L, -2, 4), Vec3(L, 2, 4), Vec3(-1, 2, 4));
    quad(Vec3(L, -2, 0), Vec3(L, 2, 0), Vec3(L, 2, 4), Vec3(L, -2, 4));
    m.triangles.push_back({Vec3(5, -1, 1), Vec3(6, 1, 1.5), Vec3(5.5, 0, 3)});
    World w;
    w.meshes = {m};
    DepthCamera cam;
    // facing the end wall from 3 m: every pixel that meets it reads z-depth 3
    const DepthImage wall = cam.render(w, 0.0, bodyPose(Vec3(L - 3, 0, 2), 0.0));
    BOOST_TEST(wall.at(48, 32) == 3.0f);
    BOOST_TEST(wall.at(0, 32) > 0.0f);  // the side walls fill the image's edges
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(0, 29), y(-1.5, 1.5), z(0.5, 3.5), yaw(-M_PI, M_PI);
    for (int pose = 0; pose < 40; ++pose)
    {
        const Eigen::Isometry3d T = bodyPose(Vec3(x(rng), y(rng), z(rng)), yaw(rng));
        BOOST_TEST_REQUIRE(countMismatches(cam.render(w, 0.0, T), raycastImage(w, cam, T, 0.0)) ==
                           0);
    }
}
