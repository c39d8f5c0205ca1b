// Writes the binary seeds of the fuzz corpora: a tiny .bt made by OccupancyMap::save (free and
// occupied voxels, a pruned block) and depth_insert inputs that decode to accepted insertions.
// Usage: fuzz_make_seeds <corpus folder> (fuzz/corpus); the outputs are checked in.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "DepthCase.h"

namespace fs = std::filesystem;

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        std::fprintf(stderr, "usage: %s <corpus folder>\n", argv[0]);
        return 2;
    }
    const fs::path corpus = argv[1];
    fs::create_directories(corpus / "octomap_bt");
    fs::create_directories(corpus / "depth_insert");

    hire::MapParams params;
    params.resolution = 0.25;
    params.bounds = hire::Box3(hire::Vec3(-1, -1, 0), hire::Vec3(1, 1, 1));
    params.distanceField = false;
    hire::OccupancyMap map(params);
    map.setBox(hire::Box3(hire::Vec3(-1, -1, 0), hire::Vec3(1, 1, 1)), hire::VoxelState::Free);
    map.setBox(hire::Box3(hire::Vec3(0.25, 0.25, 0.25), hire::Vec3(0.5, 0.5, 0.5)),
               hire::VoxelState::Occupied);
    map.save((corpus / "octomap_bt" / "tiny.bt").string());

    // Random byte strings until three decode to cases the contract accepts (about one in four).
    std::mt19937 rng(7);
    int written = 0;
    for (int attempt = 0; attempt < 10000 && written < 3; ++attempt)
    {
        std::vector<std::uint8_t> bytes(400);
        for (auto &b : bytes)
            b = std::uint8_t(rng());
        const hire::fuzz::DepthCase c = hire::fuzz::decodeDepthCase(bytes.data(), bytes.size());
        if (!hire::fuzz::acceptable(c) || c.img.depth.size() < 16)
            continue;
        hire::OccupancyMap m(c.params);
        m.insertDepthImage(c.img, c.k, c.T, c.minRange, c.maxRange);
        if (m.knownVoxelCount() == 0)
            continue;
        const fs::path p = corpus / "depth_insert" / ("accepted_" + std::to_string(written++));
        std::ofstream(p, std::ios_base::binary)
            .write(reinterpret_cast<const char *>(bytes.data()), std::streamsize(bytes.size()));
    }
    std::printf("wrote tiny.bt and %d depth_insert seeds\n", written);
    return written == 3 ? 0 : 1;
}
