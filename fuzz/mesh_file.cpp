// libFuzzer target: a collision mesh file through Assimp (readMeshFile, docs/worlds.md). The
// first byte picks the file's extension (.stl, .obj, .dae: Assimp chooses its importer by it and
// by the content), the rest is the file.
// Expected: triangles with finite vertices, or InvalidInput naming the file; anything else is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzUtil.h"
#include "hire/sim/MeshLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    static const char *const kSuffixes[] = {".stl", ".obj", ".dae"};
    const std::string path = hire::fuzz::writeInput(data + 1, size - 1, kSuffixes[data[0] % 3]);
    try
    {
        for (const hire::sim::Triangle &t : hire::sim::readMeshFile(path))
            if (!t.a.allFinite() || !t.b.allFinite() || !t.c.allFinite())
                hire::fuzz::finding("a mesh with a non-finite vertex was accepted");
    }
    catch (const hire::InvalidInput &)
    {
    }
    return 0;
}
