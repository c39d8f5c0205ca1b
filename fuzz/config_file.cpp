// libFuzzer target: the run configuration file (applyConfigYaml, docs/configuration.md), then
// what configToYaml writes of the result, read back.
// Expected: a configuration or InvalidInput naming the key; and a written configuration reads
// back to the same text. Anything else (a crash, another exception, a written configuration
// refused or read back to another) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzUtil.h"
#include "hire/episode/ConfigFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using hire::episode::applyConfigYaml;
    using hire::episode::configToYaml;
    using hire::episode::EpisodeConfig;
    const std::string text(reinterpret_cast<const char *>(data), size);
    std::string written;
    try
    {
        written = configToYaml(applyConfigYaml(text, EpisodeConfig(), "fuzz input"));
    }
    catch (const hire::InvalidInput &)
    {
        return 0;
    }
    try
    {
        if (configToYaml(applyConfigYaml(written, EpisodeConfig(), "written")) != written)
            hire::fuzz::finding("a written configuration reads back to another");
    }
    catch (const hire::InvalidInput &)
    {
        hire::fuzz::finding("a written configuration is refused");
    }
    return 0;
}
