// libFuzzer target: the SDF world loader (loadSdfWorld), then placeStart as loadWorld runs it.
// Expected: a World or InvalidInput (the documented error); anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "FuzzUtil.h"
#include "hire/sim/SdfLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = hire::fuzz::writeInput(data, size, ".world");
    hire::sim::WorldOptions opt;
    opt.startSearchRadius = 1.0;  // keeps the start search small: the loader is under test
    try
    {
        hire::sim::World w = hire::sim::loadSdfWorld(path, opt);
        hire::sim::placeStart(w, opt);
    }
    catch (const hire::InvalidInput &)
    {
    }
    return 0;
}
