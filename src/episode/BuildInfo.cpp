#include "hire/episode/BuildInfo.h"

#include <array>
#include <utility>

#include "HireBuildInfoData.h"  // generated at build time (cmake/HireBuildInfo.cmake)
#include "hire/core/Types.h"

namespace hire::episode
{
    namespace
    {
        using Field = std::pair<const char *, std::string BuildInfo::*>;
        constexpr std::array<Field, 5> kFields{{{"version", &BuildInfo::version},
                                                {"git_describe", &BuildInfo::gitDescribe},
                                                {"compiler", &BuildInfo::compiler},
                                                {"flags", &BuildInfo::flags},
                                                {"build_type", &BuildInfo::buildType}}};
    }  // namespace

    nlohmann::json BuildInfo::toJson() const
    {
        nlohmann::json j = nlohmann::json::object();
        for (const auto &[key, member] : kFields)
            j[key] = this->*member;
        return j;
    }

    BuildInfo BuildInfo::fromJson(const nlohmann::json &j)
    {
        BuildInfo b;
        for (const auto &[key, member] : kFields)
        {
            if (!j.is_object() || !j.contains(key) || !j.at(key).is_string())
                throw InvalidInput(std::string("build identity: field '") + key +
                                   "' missing or not a string");
            b.*member = j.at(key).get<std::string>();
        }
        return b;
    }

    bool BuildInfo::operator==(const BuildInfo &o) const
    {
        return difference(o).empty();
    }

    std::string BuildInfo::difference(const BuildInfo &o) const
    {
        for (const auto &[key, member] : kFields)
            if (this->*member != o.*member)
                return std::string(key) + " " + this->*member + " != " + o.*member;
        return "";
    }

    const BuildInfo &buildInfo()
    {
        static const BuildInfo info{HIRE_BUILD_VERSION, HIRE_BUILD_GIT_DESCRIBE,
                                    HIRE_BUILD_COMPILER, HIRE_BUILD_FLAGS, HIRE_BUILD_TYPE};
        return info;
    }
}  // namespace hire::episode
