#define BOOST_TEST_MODULE MapIo
#include <octomap/OcTree.h>
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "map/MapTestUtil.h"

using namespace hire;
using hire::test::MessageHas;

namespace
{
    std::string tempPath(const std::string &name)
    {
        return std::string(HIRE_BINARY_DIR) + "/test_map_io_" + name;
    }

    MapParams ioParams()
    {
        MapParams p;
        p.bounds = Box3(Vec3(-2, -2, 0), Vec3(2, 2, 2));
        return p;
    }

    std::string readAll(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }

    void writeAll(const std::string &path, const std::string &data)
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << data;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(bt_round_trip_keeps_every_voxel_state)
{
    OccupancyMap map(ioParams());
    test::fillRandom(map, 41, 25);
    // and some insertion results with non-clamped log-odds
    const CameraIntrinsics k = CameraIntrinsics::fromFov(24, 16, 86.0, 57.0);
    map.insertDepthImage(DepthImage(k.width, k.height, 1.3f), k,
                         bodyPose(Vec3(0, 0, 1), 0.7) * opticalToBody(), 0.1, 4.0);
    const std::string path = tempPath("roundtrip.bt");
    map.save(path);
    auto loaded = OccupancyMap::load(path, ioParams());
    BOOST_REQUIRE(loaded);
    BOOST_CHECK_EQUAL(loaded->resolution(), map.resolution());
    BOOST_REQUIRE(loaded->gridSize() == map.gridSize());
    std::size_t diff = 0;
    const Eigen::Vector3i s = map.gridSize();
    for (int z = 0; z < s.z(); ++z)
        for (int y = 0; y < s.y(); ++y)
            for (int x = 0; x < s.x(); ++x)
                diff += map.stateAt({x, y, z}) != loaded->stateAt({x, y, z});
    BOOST_CHECK_EQUAL(diff, 0u);
    BOOST_CHECK_EQUAL(loaded->knownVoxelCount(), map.knownVoxelCount());
    BOOST_CHECK(loaded->takeChanges().empty());  // the loaded state is the baseline
    BOOST_CHECK_EQUAL(test::mirrorMismatches(*loaded), 0u);
    BOOST_CHECK_CLOSE(loaded->distance(Vec3(0.05, 0.05, 1.05)),
                      map.distance(Vec3(0.05, 0.05, 1.05)), 1e-6);
    // bounds from the file when none are given
    MapParams noBounds = ioParams();
    noBounds.bounds = Box3();
    noBounds.resolution = 0.2;  // ignored: the file's resolution wins
    auto fromFile = OccupancyMap::load(path, noBounds);
    BOOST_CHECK_EQUAL(fromFile->resolution(), 0.1);
    BOOST_CHECK(fromFile->bounds().contains(map.knownBounds()));
    // the file's bounds hold every known voxel, also those the rays left the old bounds for
    const double allKnown = map.exploredVolume(Box3(Vec3::Constant(-50), Vec3::Constant(50)));
    BOOST_CHECK_GT(allKnown, map.exploredVolume(map.bounds()));
    BOOST_CHECK_EQUAL(fromFile->knownVoxelCount(), std::size_t(std::lround(allKnown / 1e-3)));
    BOOST_CHECK_EQUAL(fromFile->knownVoxelsOutsideBounds(), 0u);
    // load(path) alone: the file's extent too, whatever MapParams' default bounds are
    auto plain = OccupancyMap::load(path);
    BOOST_CHECK(plain->bounds().contains(map.knownBounds()));
    BOOST_CHECK_EQUAL(plain->knownVoxelCount(), fromFile->knownVoxelCount());
    // bounds asked for crop what the grid holds, and the map says how much it left out
    BOOST_CHECK_EQUAL(loaded->knownVoxelsOutsideBounds(),
                      fromFile->knownVoxelCount() - loaded->knownVoxelCount());
    BOOST_CHECK_GT(loaded->knownVoxelsOutsideBounds(), 0u);
    // a program's own OcTree, copied: the same map as its .bt file gives
    auto copied = OccupancyMap::fromOctree(map.octree(), ioParams());
    BOOST_REQUIRE(copied->gridSize() == loaded->gridSize());
    std::size_t copyDiff = 0;
    for (int z = 0; z < s.z(); ++z)
        for (int y = 0; y < s.y(); ++y)
            for (int x = 0; x < s.x(); ++x)
                copyDiff += copied->stateAt({x, y, z}) != loaded->stateAt({x, y, z});
    BOOST_CHECK_EQUAL(copyDiff, 0u);
    BOOST_CHECK_EQUAL(copied->knownVoxelsOutsideBounds(), loaded->knownVoxelsOutsideBounds());
    std::remove(path.c_str());
}

BOOST_AUTO_TEST_CASE(missing_and_corrupt_files_throw_naming_the_file)
{
    const std::string missing = tempPath("does_not_exist.bt");
    BOOST_CHECK_EXCEPTION(OccupancyMap::load(missing, ioParams()), InvalidInput,
                          MessageHas{missing});

    const std::string garbage = tempPath("garbage.bt");
    std::mt19937_64 rng(1);
    std::string bytes(4096, '\0');
    for (char &c : bytes)
        c = char(rng() & 0xff);
    writeAll(garbage, bytes);
    BOOST_CHECK_EXCEPTION(OccupancyMap::load(garbage, ioParams()), InvalidInput,
                          MessageHas{garbage});

    // a valid file, then truncated at many points, and with flipped body bytes
    OccupancyMap map(ioParams());
    test::fillRandom(map, 42, 10);
    const std::string good = tempPath("good.bt");
    map.save(good);
    const std::string data = readAll(good);
    const std::size_t body = data.find("data\n") + 5;
    BOOST_REQUIRE_LT(body, data.size());
    const std::string bad = tempPath("bad.bt");
    int rejected = 0, cases = 0;
    for (std::size_t cut : {std::size_t(10), body - 3, body, body + 1,
                            body + (data.size() - body) / 2, data.size() - 1})
    {
        writeAll(bad, data.substr(0, cut));
        ++cases;
        try
        {
            OccupancyMap::load(bad, ioParams());
        }
        catch (const InvalidInput &e)
        {
            BOOST_CHECK(std::string(e.what()).find(bad) != std::string::npos);
            ++rejected;
        }
    }
    BOOST_CHECK_EQUAL(rejected, cases);
    // random byte corruption must never crash; a corrupt node stream is rejected
    int corruptRejected = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        std::string d = data;
        for (int j = 0; j < 4; ++j)
            d[body + rng() % (d.size() - body)] = char(rng() & 0xff);
        writeAll(bad, d);
        try
        {
            auto m = OccupancyMap::load(bad, ioParams());
            BOOST_CHECK_EQUAL(test::mirrorMismatches(*m), 0u);
        }
        catch (const InvalidInput &)
        {
            ++corruptRejected;
        }
    }
    BOOST_TEST_MESSAGE(corruptRejected << " of 200 corrupted files rejected");
    BOOST_CHECK_GT(corruptRejected, 100);
    // header problems
    writeAll(bad, "# Octomap OcTree binary file\nid ColorOcTree\nsize 0\nres 0.1\ndata\n");
    BOOST_CHECK_EXCEPTION(OccupancyMap::load(bad, ioParams()), InvalidInput,
                          MessageHas{"ColorOcTree"});
    writeAll(bad, "# Octomap OcTree binary file\nid OcTree\nsize 0\nres -1\ndata\n");
    BOOST_CHECK_EXCEPTION(OccupancyMap::load(bad, ioParams()), InvalidInput,
                          MessageHas{"resolution"});
    writeAll(bad, "# Octomap OcTree binary file\nid OcTree\nsize 0\nres 0.1\ndata\n");
    MapParams noBounds = ioParams();
    noBounds.bounds = Box3();
    BOOST_CHECK_EXCEPTION(OccupancyMap::load(bad, noBounds), InvalidInput, MessageHas{"bounds"});
    BOOST_CHECK_EQUAL(OccupancyMap::load(bad, ioParams())->knownVoxelCount(), 0u);
    const octomap::OcTree empty(0.1);
    BOOST_CHECK_EXCEPTION(OccupancyMap::fromOctree(empty, noBounds), InvalidInput,
                          MessageHas{"fromOctree"});
    BOOST_CHECK_EQUAL(OccupancyMap::fromOctree(empty, ioParams())->knownVoxelCount(), 0u);
    MapParams badSensor = ioParams();
    badSensor.sensor.probHit = 2.0;
    BOOST_CHECK_EXCEPTION(OccupancyMap::load(good, badSensor), InvalidInput, MessageHas{"probHit"});
    // saving somewhere impossible
    BOOST_CHECK_EXCEPTION(map.save("/nonexistent_dir/x.bt"), InvalidInput,
                          MessageHas{"/nonexistent_dir/x.bt"});
    for (const std::string &p : {garbage, good, bad})
        std::remove(p.c_str());
}

BOOST_AUTO_TEST_CASE(shared_box_world_loads)
{
    const std::string path = std::string(HIRE_SHARED_WORLDS) + "/octomap/box.bt";
    if (!std::ifstream(path).good())
    {
        BOOST_TEST_MESSAGE("skipped: " << path << " is absent");
        return;
    }
    MapParams p;
    p.bounds = Box3();
    auto map = OccupancyMap::load(path, p);
    BOOST_CHECK_CLOSE(map->resolution(), 0.1, 1e-9);
    const Vec3 extent = map->bounds().sizes();
    BOOST_TEST_MESSAGE("box.bt bounds " << map->bounds().min().transpose() << " .. "
                                        << map->bounds().max().transpose() << ", known voxels "
                                        << map->knownVoxelCount());
    // box.bt holds a 23 x 18 x 4 m space (known voxels reach a little beyond it)
    BOOST_CHECK(extent.x() >= 23.0 && extent.x() < 26.0);
    BOOST_CHECK(extent.y() >= 18.0 && extent.y() < 21.0);
    BOOST_CHECK(extent.z() >= 4.0 && extent.z() < 7.0);
    BOOST_CHECK_GT(map->knownVoxelCount(), 10000u);
    BOOST_CHECK_EQUAL(test::mirrorMismatches(*map), 0u);
    std::size_t occupied = 0;
    const Eigen::Vector3i s = map->gridSize();
    for (int z = 0; z < s.z(); ++z)
        for (int y = 0; y < s.y(); ++y)
            for (int x = 0; x < s.x(); ++x)
                occupied += map->stateAt({x, y, z}) == VoxelState::Occupied;
    BOOST_CHECK_GT(occupied, 1000u);
}
