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
        nlohmann::json toJson() const;
        /// Throws InvalidInput naming the first missing or non-string field.
        static BuildInfo fromJson(const nlohmann::json &j);
        bool operator==(const BuildInfo &o) const;
        bool operator!=(const BuildInfo &o) const { return !(*this == o); }
        /// "git describe a != b" for the first field that differs; "" when equal.
        std::string difference(const BuildInfo &o) const;
    };

    /// This build's identity.
    const BuildInfo &buildInfo();
}  // namespace hire::episode

#endif
