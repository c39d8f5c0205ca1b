#ifndef HIRE_EPISODE_BUILD_INFO_H
#define HIRE_EPISODE_BUILD_INFO_H

#include <nlohmann/json.hpp>
#include <string>

namespace hire::episode
{
    /// The identity of the build this library belongs to, fixed at build time: an episode's
    /// build.json, and what hire_benchmark compares before it reuses an episode folder.
    struct BuildInfo
    {
        std::string version;      ///< the project's version (CMake)
        std::string gitDescribe;  ///< `git describe --always --dirty --tags`; "unknown" without git
        std::string compiler;     ///< compiler id and version
        std::string flags;        ///< C++ flags of the build type
        std::string buildType;    ///< CMAKE_BUILD_TYPE
        /// The fields as build.json holds them (version, git_describe, compiler, flags,
        /// build_type), compared as JSON wherever two builds are.
        nlohmann::json toJson() const;
    };

    /// This build's identity.
    const BuildInfo &buildInfo();
}  // namespace hire::episode

#endif
