// Regression (issue 7 fuzzing): loadOctomapWorld handed .bt files straight to OctoMap's reader,
// which overflows the stack on a truncated or corrupt node stream; such files must throw
// InvalidInput naming the file instead.
#define BOOST_TEST_MODULE WorldBtCorrupt
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "hire/map/OccupancyMap.h"
#include "hire/sim/WorldLoader.h"

namespace fs = std::filesystem;

namespace
{
    std::string writeFile(const fs::path &p, const std::string &bytes)
    {
        std::ofstream(p, std::ios_base::binary | std::ios_base::trunc) << bytes;
        return p.string();
    }

    /// A small valid .bt: free space with an occupied block.
    std::string validTree(const fs::path &dir)
    {
        hire::MapParams params;
        params.resolution = 0.25;
        params.bounds = hire::Box3(hire::Vec3(-1, -1, 0), hire::Vec3(1, 1, 1));
        params.distanceField = false;
        hire::OccupancyMap map(params);
        map.setBox(params.bounds, hire::VoxelState::Free);
        map.setBox(hire::Box3(hire::Vec3(0.25, 0.25, 0.25), hire::Vec3(0.5, 0.5, 0.5)),
                   hire::VoxelState::Occupied);
        const fs::path p = dir / "valid.bt";
        map.save(p.string());
        std::ifstream in(p, std::ios_base::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }

    bool throwsNamingFile(const std::string &path)
    {
        try
        {
            hire::sim::loadOctomapWorld(path);
        }
        catch (const hire::InvalidInput &e)
        {
            return std::string(e.what()).find(path) != std::string::npos;
        }
        return false;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(truncated_and_corrupt_node_streams_throw_invalid_input)
{
    const fs::path dir = fs::temp_directory_path() / "hire_test_world_bt_corrupt";
    fs::create_directories(dir);
    const std::string valid = validTree(dir);
    const std::size_t body = valid.find("data\n") + 5;
    BOOST_REQUIRE(body > 5 && body < valid.size());

    const hire::sim::World w = hire::sim::loadOctomapWorld(writeFile(dir / "ok.bt", valid));
    BOOST_TEST(w.groundTruth != nullptr);

    // cut inside the node stream (the crash the fuzzer found) and inside the header
    for (std::size_t cut : {body, body + 1, body + 2, body + 7, valid.size() - 1, body - 3})
        BOOST_TEST(throwsNamingFile(writeFile(dir / "cut.bt", valid.substr(0, cut))),
                   "cut at " << cut);
    // every child marked "has children", down past the leaf level
    BOOST_TEST(throwsNamingFile(
        writeFile(dir / "ff.bt", valid.substr(0, body) + std::string(4000, '\xff'))));
    BOOST_CHECK_THROW(hire::sim::loadWorld(writeFile(dir / "ff2.bt", valid.substr(0, body + 3))),
                      hire::InvalidInput);
    fs::remove_all(dir);
}
