#ifndef HIRE_EPISODE_BENCHMARK_SWEEP_H
#define HIRE_EPISODE_BENCHMARK_SWEEP_H

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hire/episode/BenchmarkProcess.h"

namespace hire::episode
{
    /// One episode of the sweep: a world, a planner and a seed (world generator and planner).
    struct EpisodeSpec
    {
        std::string world;     ///< as given to hire_explore --world
        std::string worldTag;  ///< file-name-safe tag (worldTag()), names the log file
        std::string planner;
        int seed{1};
        std::size_t ordinal{0};  ///< place in enumerateEpisodes' order (--list, --episode)
        /// Folder of the episode relative to the output directory:
        /// episodes/<world-tag>/<planner>/seed_<k>.
        std::string relativeDir() const;
    };

    /// `--shard i/n`: the sweep's episodes with ordinal k (0-based, canonical order of
    /// enumerateEpisodes) such that (k + floor(k / n)) mod n == i. index in [0, count), count in
    /// [1, 100000]. Each run of n consecutive episodes gives every shard one, and the rotation
    /// by floor(k / n) mixes planners and worlds in every shard (with k mod n, n a multiple of
    /// the planner count gave each shard one planner, and the slow planners' shards ran long).
    struct Shard
    {
        int index{0};
        int count{1};
        /// Parses "i/n"; throws InvalidInput for anything else or i outside [0, n).
        static Shard parse(const std::string &text);
        bool contains(std::size_t ordinal) const
        {
            const std::size_t n = std::size_t(count);
            return int((ordinal + ordinal / n) % n) == index;
        }
        void validate() const;
    };

    /// What hire_benchmark runs (README): planners x worlds x seeds firstSeed..firstSeed+runs-1.
    struct SweepParams
    {
        std::vector<std::string> worlds;    ///< non-empty; tags must be distinct
        std::vector<std::string> planners;  ///< non-empty, distinct, file-name-safe
        int runs{10};                       ///< seeds per planner and world, [1, 100000]
        int firstSeed{1};                   ///< [1, 1e6]; 11 for confirmation seeds 11..20
        double timeLimit{1800.0};           ///< hire_explore --time-limit (simulated s), (0, 1e6]
        /// hire_explore --planner-budget (wall s per iteration), (0, 60]; unset = its default.
        std::optional<double> plannerBudget;
        /// hire_explore --model-path, each (folders of model:// meshes).
        std::vector<std::string> modelPaths;
        /// hire_explore --config for every episode (a base configuration; the planner, seed,
        /// world and time limit of each episode apply over it); empty = none. Its contents are
        /// part of the settings an episode is reused with.
        std::string configFile;
        int jobs{1};  ///< episodes run in parallel child processes, [1, 1024]
        Shard shard;  ///< which slice of the sweep this invocation runs
        /// `--episode k`: only the episode of ordinal k (enumerateEpisodes), instead of a shard;
        /// k below the sweep's episode count.
        std::optional<std::size_t> episode;
        bool rerun{false};  ///< run episodes again even when a finished folder matches
        ProcessLimits limits;
        void validate() const;
    };

    /// File-name-safe tag of a world spec: the file stem of a path, or the built-in name, with
    /// every character outside [A-Za-z0-9_-] replaced by '_'. Throws InvalidInput for "".
    std::string worldTag(const std::string &world);

    /// All episodes in canonical order (world, then seed, then planner), so that any shard, and
    /// any prefix of a running sweep, mixes planners on the same seeds. Validates params.
    std::vector<EpisodeSpec> enumerateEpisodes(const SweepParams &params);

    /// The episodes of a shard (Shard::contains on their ordinals).
    std::vector<EpisodeSpec> shardEpisodes(const std::vector<EpisodeSpec> &all, const Shard &shard);

    /// The episodes this invocation runs: params.episode alone when set (InvalidInput naming
    /// --episode when it is out of range), else the shard's.
    std::vector<EpisodeSpec> selectedEpisodes(const SweepParams &params);

    /// The hire_explore command line of one episode writing into dir.
    std::vector<std::string> exploreCommand(const std::string &exploreBinary,
                                            const SweepParams &params, const EpisodeSpec &episode,
                                            const std::string &dir);

    /// Console progress of a running sweep.
    struct SweepProgress
    {
        std::size_t done{0}, total{0}, failed{0}, reused{0};
        double meanWallS{0};  ///< mean wall time of the episodes run so far (not reused ones)
        double etaS{0};       ///< remaining episodes x mean wall time / parallel jobs
    };
    using SweepCallback = std::function<void(const SweepProgress &, const EpisodeSpec &,
                                             const ProcessResult &, bool reused)>;

    struct SweepOutcome
    {
        std::size_t run{0}, reused{0}, failed{0};
        double wallTimeS{0};
        /// Finished episode folders run again, each "folder: why" (another build, other
        /// settings).
        std::vector<std::string> refused;
    };

    /**
     * Runs the episodes of params.shard, params.jobs at a time, each as a child process of
     * exploreBinary writing into outDir/<EpisodeSpec::relativeDir()>, its stdout and stderr in
     * hire_explore.out / hire_explore.err there. When a child ends, run.json records the episode
     * (world, planner, seed, settings, exit status, wall time, peak memory, command). A folder
     * whose run.json shows a successful run with the same settings, and whose build.json the
     * same build as exploreBinary's (hire_explore --build-info), is reused unless params.rerun;
     * a finished one of another build or settings is run again (SweepOutcome::refused). A failing
     * episode is recorded, not fatal. Throws InvalidInput for bad parameters or when exploreBinary
     * is not executable, and Interrupted when SIGINT or SIGTERM arrives: the running episodes get
     * the signal too and are reaped first.
     */
    SweepOutcome runSweep(const SweepParams &params, const std::string &exploreBinary,
                          const std::string &outDir, const SweepCallback &onEpisode = nullptr);

    /// Why the episode folders a and b hold different runs: the first of run.json's episode and
    /// settings, build.json, or summary.json without its timing fields (wall time, real-time
    /// factor, planner and component times, budget hits) that differs; "" when the same.
    std::string episodeDifference(const std::string &a, const std::string &b);

    /// Copies the episode folders (those holding a run.json) of every source output directory
    /// into outDir/episodes. An episode already in outDir that is the same run
    /// (episodeDifference) is kept; another one throws InvalidInput naming the difference (two
    /// shards ran the same episode differently, or with different builds).
    /// Sources equal to outDir are skipped. Returns the number of folders copied.
    std::size_t mergeEpisodeFolders(const std::vector<std::string> &sources,
                                    const std::string &outDir);
}  // namespace hire::episode

#endif
