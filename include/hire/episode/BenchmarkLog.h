#ifndef HIRE_EPISODE_BENCHMARK_LOG_H
#define HIRE_EPISODE_BENCHMARK_LOG_H

#include <ompl/base/PlannerStatus.h>
#include <iosfwd>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hire/episode/BenchmarkProcess.h"
#include "hire/episode/BenchmarkSweep.h"
#include "hire/episode/Episode.h"

namespace hire::episode
{
    /// OMPL's run properties: "<name> <SQL type>" -> value ("" = not measured), as in
    /// ompl::tools::Benchmark::RunProperties.
    using LogRunProperties = std::map<std::string, std::string>;

    /// One planner block of an OMPL benchmark log (Benchmark::PlannerExperiment).
    struct LogPlannerBlock
    {
        std::string name;
        std::vector<std::pair<std::string, std::string>> common;  ///< "name = value" settings
        std::vector<LogRunProperties> runs;
        /// Progress properties ("<name> <type>", one of them "time REAL"), sorted as OMPL does.
        std::vector<std::string> progressProperties;
        /// Per run, per sample, one value per progress property (same order).
        std::vector<std::vector<std::vector<std::string>>> progress;
    };

    /// A whole log file (Benchmark::CompleteExperiment plus the version line).
    struct ExperimentLog
    {
        std::string version;  ///< "OMPL version X.Y.Z": library name and version token
        std::string name;
        std::vector<std::pair<std::string, std::string>> properties;  ///< "name TYPE" -> value
        std::string host;     ///< a single token (the parser keeps the last word)
        std::string date;     ///< "YYYY-MM-DD HH:MM:SS" local time, as ompl::time::as_string
        std::string setup;    ///< multi-line text; no line may start with "|>>>"
        std::string cpuInfo;  ///< multi-line text
        std::string seed;
        double timeLimit{0};    ///< seconds per run
        double memoryLimit{0};  ///< MB per run (0 = no limit)
        int runCount{0};        ///< runs per planner
        double totalTime{0};    ///< seconds spent to collect the data
        /// Enum types: name and value descriptions (index = stored integer).
        std::vector<std::pair<std::string, std::vector<std::string>>> enums;
        std::vector<LogPlannerBlock> planners;
    };

    /// Numbers as the log stores them: 12 significant digits; "nan" / "inf" for non-finite values
    /// (ompl_benchmark_statistics stores those as NULL).
    std::string formatLogReal(double v);

    /// Writes log in the exact layout of OMPL's Benchmark::saveResultsToStream (OMPL 1.5), the
    /// input of ompl_benchmark_statistics. Run properties are the sorted union over the block's
    /// runs; a run lacking one writes an empty field. Throws InvalidInput when a value or name
    /// would break the format (a "; " or newline in a value, a space-free name without type,
    /// progress rows of the wrong width, a setup line starting with "|>>>").
    void writeOmplLog(std::ostream &out, const ExperimentLog &log);

    /// Everything recorded about one episode folder (run.json, summary.json, progress.csv).
    struct EpisodeRecord
    {
        EpisodeSpec spec;
        std::string folder;
        nlohmann::json settings;  ///< run.json "settings" (time limit, planner budget, ...)
        ProcessResult process;
        double startedUnix{0};
        std::string host, cpu;
        std::vector<std::string> command;       ///< the hire_explore command line
        std::optional<nlohmann::json> summary;  ///< absent when hire_explore wrote none
        std::vector<ProgressSample> progress;
        /// The process failed or left no summary: the run counts as "Crash".
        bool crashed() const { return !process.ok() || !summary; }
    };

    /// Reads one episode folder. Throws InvalidInput naming the file when run.json is missing or
    /// malformed, or summary.json / progress.csv exist but are malformed.
    EpisodeRecord readEpisodeFolder(const std::string &dir);

    /// Every episode folder (holding run.json) under outDir/episodes, sorted by world tag,
    /// planner and seed.
    std::vector<EpisodeRecord> collectEpisodes(const std::string &outDir);

    /// Tunables of the exploration log (README).
    struct LogParams
    {
        /// A run is "solved" when the planner declared completion and coverage reached this
        /// fraction of the free volume the robot can reach and see (summary.json
        /// `coverage_viewable`; `coverage` for summaries without it), [0, 1]. Default 0.95 (the
        /// brief's criterion).
        double solvedCoverage{0.95};
        /// Prefixes of summary.json count maps (keys appear only when non-zero): a run lacking
        /// such a key gets 0, not an empty field.
        std::vector<std::string> zeroFilledPrefixes{"replan_reasons_", "planner_statuses_"};
        void validate() const;
    };

    /// summary.json flattened to run properties: nested objects join keys with '_' (e.g.
    /// planner_time_ms_median), arrays append the index, characters outside [A-Za-z0-9_]
    /// become '_'; booleans BOOLEAN, integers INTEGER, other numbers REAL, null "" (REAL);
    /// strings are skipped (they are the experiment's and planner's names).
    LogRunProperties flattenSummary(const nlohmann::json &summary);

    /// The OMPL status of an episode: Crash, Exact solution (= solved), Approximate solution
    /// (completed below the coverage threshold), Timeout (time limit before completion).
    ompl::base::PlannerStatus::StatusType episodeStatus(const EpisodeRecord &e,
                                                        const LogParams &params);

    /**
     * The OMPL log of one world: a planner block per planner, a run per episode. Run properties:
     * `time REAL` = exploration_time_s (simulated mission time: Planner Arena's "best planner"
     * view then ranks by solved fraction, then by how fast the world got explored; the compute
     * cost is in wall_time_s and planner_time_ms_*), `solved BOOLEAN`, `status ENUM`,
     * `memory REAL` (peak MiB of the episode process), exit_code / exit_signal /
     * process_wall_time_s, and every summary.json number. Progress properties: time (simulated
     * s), coverage, explored_volume_m3, trajectory_length_m. Types of a property are unified
     * over all runs (BOOLEAN < INTEGER < REAL). Throws InvalidInput when episodes is empty or
     * mixes world tags.
     */
    ExperimentLog buildWorldLog(const std::vector<EpisodeRecord> &episodes,
                                const LogParams &params = LogParams());
}  // namespace hire::episode

#endif
