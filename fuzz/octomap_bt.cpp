// libFuzzer target: OctoMap binary (.bt) files, through both readers: OccupancyMap::load (the
// map of record) and loadOctomapWorld (a ground-truth world, via loadWorld's ".bt" branch).
// Expected: a map / world or InvalidInput naming the file; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "FuzzUtil.h"
#include "hire/map/OccupancyMap.h"
#include "hire/sim/StaticScene.h"
#include "hire/sim/WorldLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = hire::fuzz::writeInput(data, size, ".bt");
    hire::MapParams params;
    params.bounds = hire::Box3();     // from the file's tree
    params.maxGridVoxels = 1u << 20;  // larger trees are refused with InvalidInput: keeps it fast
    params.maxDistance = 0.5;
    try
    {
        const auto map = hire::OccupancyMap::load(path, params);
        (void)map->knownVoxelCount();
        (void)map->knownBounds();
        (void)map->state(map->bounds().center());
        (void)map->distance(map->bounds().center());
    }
    catch (const hire::InvalidInput &)
    {
    }
    try
    {
        hire::sim::World w = hire::sim::loadOctomapWorld(path);
        hire::sim::SceneParams scene;
        scene.maxVoxelCells = 1u << 22;  // larger trees are refused with InvalidInput
        w.prepare(scene);
        (void)w.isOccupied(w.bounds.center(), 0.0);
    }
    catch (const hire::InvalidInput &)
    {
    }
    return 0;
}
