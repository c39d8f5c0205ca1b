#ifndef HIRE_EPISODE_CONFIG_FILE_H
#define HIRE_EPISODE_CONFIG_FILE_H

#include <string>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/episode/Episode.h"

namespace hire::episode
{
    /**
     * One section of a run's YAML configuration file (`hire_explore --config FILE`): its keys are
     * exactly the entries of the parameters structs' tables (ParamTable), bound into
     * EpisodeConfig. The `planner` section is not among them: its keys are the OMPL parameters
     * (ompl::base::ParamSet) the planner named by run.planner declares.
     */
    struct ConfigSection
    {
        std::string name;
        std::string doc;
        ParamTable<EpisodeConfig> table;
    };

    /// The table-backed sections in file order: run, map, robot, sensor, detector, uav,
    /// simulator, world, explorer, trajectory, people, enclosed.
    const std::vector<ConfigSection> &configSections();

    /// One OMPL parameter of a planner: name, value as text, range suggestion as "[lo, hi]".
    struct PlannerParam
    {
        std::string name;
        std::string value;  ///< YAML text: a number, or true / false
        std::string range;  ///< the accepted values
        std::string doc;    ///< its meaning, with the unit
        bool isBool{false};
    };

    /// The OMPL parameters of the planner cfg.planner after cfg.plannerParams, except `seed`
    /// (set from run.seed), sorted by name. Throws InvalidInput for an unknown planner or a
    /// refused parameter.
    std::vector<PlannerParam> plannerParams(const EpisodeConfig &cfg);

    /**
     * Applies a YAML configuration document to a copy of base and returns it. Every key must be
     * a declared parameter of its section and every value of the right type and in range, else
     * InvalidInput names `section.key` and the allowed values (source prefixed); base is never
     * changed. Planner parameters equal to the planner's defaults are dropped, so that a file of
     * defaults applies to any planner (hire-uniform keeps its heuristic_sampling = false).
     */
    EpisodeConfig applyConfigYaml(const std::string &yaml, const EpisodeConfig &base,
                                  const std::string &source = "configuration");

    /// Reads and applies a configuration file (see applyConfigYaml); InvalidInput names the file.
    EpisodeConfig loadConfigFile(const std::string &path,
                                 const EpisodeConfig &base = EpisodeConfig());

    /// The effective configuration as YAML that applyConfigYaml reads back to the same
    /// configuration, each key commented with its range and meaning.
    std::string configToYaml(const EpisodeConfig &cfg);

    /// The parameter reference as Markdown tables (key, default, range, meaning) per section.
    std::string configMarkdown(const EpisodeConfig &cfg = EpisodeConfig());
}  // namespace hire::episode

#endif
