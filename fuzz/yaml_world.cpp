// libFuzzer target: the project's YAML world file (parseYamlWorld, docs/worlds.md), then
// placeStart as loadWorld runs it, and the writer (toYaml) on what was read.
// Expected: a World or InvalidInput (the documented error); anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzUtil.h"
#include "hire/sim/YamlWorld.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    hire::sim::WorldOptions opt;
    opt.startSearchRadius = 1.0;  // keeps the start search small: the parser is under test
    try
    {
        hire::sim::World w = hire::sim::parseYamlWorld(text, "fuzz input", opt);
        hire::sim::placeStart(w, opt);
        const std::string again = hire::sim::toYaml(w);  // InvalidInput for tilted boxes etc.
        hire::sim::parseYamlWorld(again, "fuzz input written back", opt);
    }
    catch (const hire::InvalidInput &)
    {
    }
    return 0;
}
