#include "hire/episode/BuildInfo.h"

#include "HireBuildInfoData.h"  // generated at build time (cmake/HireBuildInfo.cmake)

namespace hire::episode
{
    nlohmann::json BuildInfo::toJson() const
    {
        return {{"version", version},
                {"git_describe", gitDescribe},
                {"compiler", compiler},
                {"flags", flags},
                {"build_type", buildType}};
    }

    const BuildInfo &buildInfo()
    {
        static const BuildInfo info{HIRE_BUILD_VERSION, HIRE_BUILD_GIT_DESCRIBE,
                                    HIRE_BUILD_COMPILER, HIRE_BUILD_FLAGS, HIRE_BUILD_TYPE};
        return info;
    }
}  // namespace hire::episode
