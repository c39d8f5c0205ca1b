// Shared helpers of the libFuzzer targets: the loaders under test read files, so each input is
// written to a per-process temporary file first.
#ifndef HIRE_FUZZ_FUZZ_UTIL_H
#define HIRE_FUZZ_FUZZ_UTIL_H

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace hire::fuzz
{
    /// Writes the input to <tmp>/hire_fuzz_<pid><suffix> (the suffix picks the loader by
    /// extension) and returns the path; the same file is reused for every input of a run.
    inline std::string writeInput(const std::uint8_t *data, std::size_t size,
                                  const std::string &suffix)
    {
        static const std::string dir = std::filesystem::temp_directory_path().string();
        const std::string path = dir + "/hire_fuzz_" + std::to_string(getpid()) + suffix;
        std::ofstream out(path, std::ios_base::binary | std::ios_base::trunc);
        out.write(reinterpret_cast<const char *>(data), std::streamsize(size));
        out.close();
        if (!out)
        {
            std::fprintf(stderr, "cannot write the fuzz input to %s\n", path.c_str());
            std::abort();
        }
        return path;
    }

    /// A contract violation the sanitizers cannot see (e.g. bad input accepted): report, abort.
    [[noreturn]] inline void finding(const char *what)
    {
        std::fprintf(stderr, "FUZZ FINDING: %s\n", what);
        std::abort();
    }
}  // namespace hire::fuzz

#endif
