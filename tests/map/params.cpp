#define BOOST_TEST_MODULE MapParams
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "map/MapTestUtil.h"

using namespace hire;
using hire::test::MessageHas;

namespace
{
    const double kNaN = std::numeric_limits<double>::quiet_NaN();

    MapParams smallParams()
    {
        MapParams p;
        p.bounds = Box3(Vec3(-1, -1, 0), Vec3(1, 1, 1));
        return p;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(defaults_are_valid_and_match_design)
{
    MapParams p;
    BOOST_CHECK_NO_THROW(p.validate());
    BOOST_CHECK_CLOSE(p.resolution, 0.1, 1e-12);
    BOOST_CHECK_CLOSE(p.sensor.probHit, 0.70, 1e-12);
    BOOST_CHECK_CLOSE(p.sensor.probMiss, 0.35, 1e-12);
    BOOST_CHECK_CLOSE(p.sensor.clampMin, 0.12, 1e-12);
    BOOST_CHECK_CLOSE(p.sensor.clampMax, 0.97, 1e-12);
    BOOST_CHECK_CLOSE(p.sensor.occupancyThreshold, 0.80, 1e-12);
}

BOOST_AUTO_TEST_CASE(bad_resolution_throws_naming_it)
{
    for (double r : {0.0, -0.1, 10.5, kNaN})
    {
        MapParams p = smallParams();
        p.resolution = r;
        BOOST_CHECK_EXCEPTION(p.validate(), InvalidInput, MessageHas{"resolution"});
        BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"resolution"});
    }
}

BOOST_AUTO_TEST_CASE(bad_sensor_model_throws_naming_the_field)
{
    struct Case
    {
        double SensorModel::*field;
        double value;
        const char *name;
    };
    const Case cases[] = {{&SensorModel::probHit, 0.5, "probHit"},
                          {&SensorModel::probHit, 1.0, "probHit"},
                          {&SensorModel::probMiss, 0.5, "probMiss"},
                          {&SensorModel::probMiss, 0.0, "probMiss"},
                          {&SensorModel::clampMin, 0.6, "clampMin"},
                          {&SensorModel::clampMax, 0.4, "clampMax"},
                          {&SensorModel::occupancyThreshold, kNaN, "occupancyThreshold"},
                          {&SensorModel::occupancyThreshold, 0.98, "occupancyThreshold"}};
    for (const Case &c : cases)
    {
        MapParams p = smallParams();
        p.sensor.*c.field = c.value;
        BOOST_CHECK_EXCEPTION(p.sensor.validate(), InvalidInput, MessageHas{c.name});
        BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{c.name});
    }
}

BOOST_AUTO_TEST_CASE(bad_bounds_and_distance_throw)
{
    MapParams p = smallParams();
    p.bounds = Box3();  // empty
    BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"bounds"});
    p.bounds = Box3(Vec3(0, 0, 0), Vec3(1, 1, 0));  // flat
    BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"bounds"});
    p.bounds = Box3(Vec3(0, 0, kNaN), Vec3(1, 1, 1));
    BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"bounds"});
    p.bounds = Box3(Vec3(0, 0, 0), Vec3(4000, 1, 1));  // beyond 3276.8 m at 0.1 m
    BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"bounds"});
    p.bounds = Box3(Vec3(-1000, -1000, 0), Vec3(1000, 1000, 10));  // 4e9 voxels
    BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"maxGridVoxels"});
    p = smallParams();
    p.maxDistance = 0.0;
    BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"maxDistance"});
    p.maxDistance = 25.0;
    BOOST_CHECK_EXCEPTION(OccupancyMap{p}, InvalidInput, MessageHas{"maxDistance"});
}

BOOST_AUTO_TEST_CASE(grid_is_voxel_aligned_and_matches_octree_keys)
{
    MapParams p;
    p.bounds = Box3(Vec3(-1.05, -0.3, 0.0), Vec3(0.95, 0.3, 0.3));
    OccupancyMap map(p);
    // -1.05 is inside voxel [-1.1, -1.0); 0.95 inside [0.9, 1.0); 0.3 is a voxel boundary
    BOOST_CHECK_EQUAL(map.gridSize().x(), 21);
    BOOST_CHECK_EQUAL(map.gridSize().y(), 6);
    BOOST_CHECK_EQUAL(map.gridSize().z(), 3);
    const auto &tree = map.octree();
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    int inside = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const Vec3 q(u(rng), u(rng) * 0.3, 0.15 + u(rng) * 0.15);
        Eigen::Vector3i idx;
        const bool in = map.toIndex(q, idx);
        const octomap::OcTreeKey key = tree.coordToKey(q.x(), q.y(), q.z());
        if (!in)
            continue;
        ++inside;
        // the cell centre is the octree voxel centre of the point's key
        const Vec3 c = map.indexCenter(idx);
        const octomap::point3d kc = tree.keyToCoord(key);
        BOOST_CHECK_SMALL((c - Vec3(kc.x(), kc.y(), kc.z())).norm(), 1e-5);
        BOOST_CHECK_LE((c - q).cwiseAbs().maxCoeff(), 0.05 + 1e-9);
    }
    BOOST_CHECK_GT(inside, 500);
    Eigen::Vector3i idx;
    BOOST_CHECK(!map.toIndex(Vec3(kNaN, 0, 0), idx));
    BOOST_CHECK(!map.toIndex(Vec3(1e300, 0, 0.1), idx));
}
