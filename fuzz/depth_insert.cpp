// libFuzzer target: OccupancyMap::insertDepthImage with fuzzed image size, depth values,
// intrinsics, pose and ranges (DepthCase.h). Expected: the image is integrated, or InvalidInput
// with the map unchanged (the documented contract: non-finite or non-rigid pose, invalid
// intrinsics, a size mismatch, a negative depth, bad ranges). Accepting such input, any other
// exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>

#include "DepthCase.h"
#include "FuzzUtil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const hire::fuzz::DepthCase c = hire::fuzz::decodeDepthCase(data, size);
    hire::OccupancyMap map(c.params);
    try
    {
        map.insertDepthImage(c.img, c.k, c.T, c.minRange, c.maxRange);
    }
    catch (const hire::InvalidInput &)
    {
        if (map.knownVoxelCount() != 0 || !map.takeChanges().empty())
            hire::fuzz::finding("insertDepthImage threw but changed the map");
        return 0;
    }
    if (!hire::fuzz::acceptable(c))
        hire::fuzz::finding("insertDepthImage accepted input its contract rejects");
    for (const hire::VoxelChange &ch : map.takeChanges())
        if (map.state(ch.center) != ch.current)
            hire::fuzz::finding("change set disagrees with the map");
    (void)map.distance(hire::Vec3(0, 0, 1));
    return 0;
}
