// hire_benchmark: the exploration benchmark. Runs planners x worlds x seeds S..S+N-1 (--first-seed
// S), each episode a hire_explore child process, and writes OMPL-format logs, the SQLite database
// (ompl_benchmark_statistics), exploration-rate plots and a Markdown report.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ToolMain.h"
#include "hire/core/FileAccess.h"
#include "hire/episode/BenchmarkResults.h"
#include "hire/episode/BenchmarkSweep.h"
#include "hire/episode/ConfigFile.h"
#include "hire/episode/PlannerVariant.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/sim/WorldLoader.h"

namespace fs = std::filesystem;
using namespace hire::episode;

namespace
{
    std::string clock(double s)
    {
        char buf[32];
        const long t = std::lround(std::max(0.0, s));
        if (t >= 3600)
            std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
        else
            std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
        return buf;
    }

    /// "coverage 0.97, complete" from an episode's summary.json, or why there is none.
    std::string episodeNote(const fs::path &dir, const ProcessResult &r)
    {
        std::ifstream in(dir / "summary.json");
        const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
        if (!in || s.is_discarded() || !s.is_object())
            return "no summary (" + r.describe() + ", see " + (dir / "hire_explore.err").string() +
                   ")";
        char buf[160];
        std::snprintf(buf, sizeof buf, "coverage %.3f, %s, %.0f s simulated, %.1f m",
                      s.value("coverage", 0.0),
                      s.value("completed", false) ? "complete" : "time limit",
                      s.value("exploration_time_s", 0.0), s.value("trajectory_length_m", 0.0));
        return buf;
    }

    /// Runs check(item) for each item, naming the item in what it throws: the sweep's inputs
    /// are checked before the first episode, or each episode would fail on its own and the
    /// sweep end with exit code 0.
    template <typename Check>
    void checkEach(const std::vector<std::string> &items, const char *kind, Check &&check)
    {
        for (const std::string &item : items)
        {
            try
            {
                check(item);
            }
            catch (const hire::InvalidInput &e)
            {
                throw hire::InvalidInput(std::string(kind) + " '" + item + "': " + e.what());
            }
        }
    }

    /// Every planner and variant parses and its overrides (the base configuration's, then the
    /// variant's) are parameters the planner takes;
    /// every world loads as hire_explore loads it (seed 1, the --model-path folders).
    void checkSweepInputs(const SweepParams &sp)
    {
        hire::episode::EpisodeConfig base;
        if (!sp.configFile.empty())
            base = hire::episode::loadConfigFile(sp.configFile, base);
        checkEach(sp.planners, "planner",
                  [&](const std::string &p)
                  {
                      const auto v = hire::episode::PlannerVariant::parse(p);
                      hire::episode::EpisodeConfig c = base;
                      c.planner = v.base;
                      c.plannerParams.insert(c.plannerParams.end(), v.params.begin(),
                                             v.params.end());
                      hire::episode::plannerParams(c);
                  });
        hire::sim::WorldOptions opt;
        opt.modelPaths = sp.modelPaths;
        checkEach(sp.worlds, "world", [&](const std::string &w) { hire::sim::loadWorld(w, opt); });
    }

    /// word quoted for a POSIX shell when it holds anything beyond [A-Za-z0-9_./=:,+-].
    std::string shellQuoted(const std::string &word)
    {
        const bool plain =
            !word.empty() && word.find_first_not_of(
                                 "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                 "0123456789_./=:,+-") == std::string::npos;
        if (plain)
            return word;
        std::string q = "'";
        for (char c : word)
            q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    }

    /// --list: a line per episode of the selection, "ordinal<TAB>folder<TAB>hire_explore
    /// command", the folder and command as the sweep would run them.
    int listEpisodes(const SweepParams &sp, const std::string &exploreBinary,
                     const std::string &outDir)
    {
        for (const EpisodeSpec &e : selectedEpisodes(sp))
        {
            const std::string dir = (fs::path(outDir) / e.relativeDir()).string();
            std::string cmd;
            for (const std::string &w : exploreCommand(exploreBinary, sp, e, dir))
                cmd += (cmd.empty() ? "" : " ") + shellQuoted(w);
            std::cout << e.ordinal << "\t" << dir << "\t" << cmd << "\n";
        }
        return 0;
    }

    int buildAndPrint(const std::string &outDir, const ResultsParams &rp)
    {
        const ResultsOutcome out = buildResults(outDir, rp);
        for (const std::string &l : out.logs)
            std::cout << "log      " << l << "\n";
        if (!out.database.empty())
            std::cout << "database " << out.database << "\n";
        if (out.plotted)
            std::cout << "report   " << (fs::path(outDir) / "report.md").string() << "\n";
        for (const std::string &m : out.messages)
            std::cout << "note     " << m << "\n";
        return 0;
    }
    /// Runs the sweep, a line per episode, then the report unless results is null or the sweep
    /// is a shard. SIGINT or SIGTERM ends it with 128 + the signal once the episodes are reaped.
    int sweep(const SweepParams &sp, const std::string &exploreBinary, const std::string &outDir,
              const ResultsParams *results)
    {
        const std::size_t total = selectedEpisodes(sp).size();
        std::cout << "hire_benchmark: " << total << " episodes (" << sp.worlds.size()
                  << " worlds x " << sp.planners.size() << " planners x " << sp.runs
                  << " seeds, shard " << sp.shard.index << "/" << sp.shard.count << "), " << sp.jobs
                  << " parallel, machine " << cpuDescription() << std::endl;
        const auto onEpisode =
            [&](const SweepProgress &p, const EpisodeSpec &e, const ProcessResult &r, bool reused)
        {
            const fs::path dir = fs::path(outDir) / e.relativeDir();
            std::printf("[%zu/%zu] %s %s seed %d: %s%s | mean %.0f s/episode, ETA %s\n", p.done,
                        p.total, e.worldTag.c_str(), e.planner.c_str(), e.seed,
                        reused ? "reused, " : "", episodeNote(dir, r).c_str(), p.meanWallS,
                        clock(p.etaS).c_str());
            std::fflush(stdout);
        };
        SweepOutcome done;
        try
        {
            done = runSweep(sp, exploreBinary, outDir, onEpisode);
        }
        catch (const Interrupted &e)
        {
            std::cerr << "hire_benchmark: " << e.what() << std::endl;
            return e.exitCode();
        }
        std::cout << "ran " << done.run << " episodes (" << done.failed << " failed), reused "
                  << done.reused << ", wall " << clock(done.wallTimeS) << std::endl;
        for (const std::string &r : done.refused)
            std::cout << "not reused (ran again): " << r << "\n";
        if (results == nullptr || sp.shard.count > 1 || sp.episode)
        {
            std::cout << "no report for "
                      << (results == nullptr ? "--no-report"
                                             : (sp.episode ? "one episode" : "a shard"))
                      << "; build it with: hire_benchmark --merge --out DIR " << outDir
                      << " [other shard dirs]\n";
            return 0;
        }
        return buildAndPrint(outDir, *results);
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{
        "HIRE exploration benchmark: runs planners x worlds x seeds S..S+N-1 as hire_explore child "
        "processes into DIR/episodes/<world>/<planner>/seed_<k>/, then writes one OMPL benchmark "
        "log per world (DIR/<world>.log), DIR/results.db (ompl_benchmark_statistics, for Planner "
        "Arena), DIR/exploration_rate_<world>.png and DIR/report.md."};
    SweepParams sp;
    sp.worlds = {"corridor"};
    sp.planners = hire::planners::explorationPlannerNames();
    std::string outDir, shard = "0/1", exploreBinary, plotScript;
    double budget = 0.0;
    bool merge = false, noReport = false;
    std::vector<std::string> sources;
    ResultsParams rp;
    app.add_option("--worlds", sp.worlds, "comma-separated worlds (built-in name or file)")
        ->delimiter(',')
        ->capture_default_str();
    std::string plannerList;
    for (const std::string &p : sp.planners)
        plannerList += (plannerList.empty() ? "" : ",") + p;
    app.add_option("--planners", plannerList,
                   "comma-separated exploration planners; a variant is written "
                   "planner[name=value,...], e.g. 'hire,hire[tour_order=0],tour'")
        ->capture_default_str();
    app.add_option("--runs", sp.runs, "runs per planner and world (seeds S..S+N-1)")
        ->capture_default_str();
    app.add_option("--first-seed", sp.firstSeed,
                   "first seed S, e.g. 11 with --runs 10 for a confirmation sweep on seeds 11-20")
        ->capture_default_str();
    app.add_option("--out", outDir, "output directory")->required();
    app.add_option("--jobs", sp.jobs, "episodes run in parallel processes")->capture_default_str();
    app.add_option("--shard", shard,
                   "run only episodes k with k mod N == I (I/N, 0-based; canonical order world, "
                   "seed, planner)")
        ->capture_default_str();
    std::size_t episode = 0;
    bool list = false;
    app.add_option("--episode", episode,
                   "run only episode K (0-based ordinal of --list), e.g. one GNU parallel or Slurm "
                   "array task; no report (--merge builds it)");
    app.add_flag("--list", list,
                 "print a line per episode (ordinal, folder, hire_explore command) and run none");
    app.add_option("--time-limit", sp.timeLimit, "simulated time limit per episode (s)")
        ->capture_default_str();
    app.add_option("--planner-budget", budget,
                   "wall-clock budget per planning iteration (s); default: hire_explore's");
    app.add_option("--memory-limit", sp.limits.memoryMb,
                   "address-space limit per episode process (MiB); 0 = none")
        ->capture_default_str();
    app.add_option("--solved-coverage", rp.log.solvedCoverage,
                   "coverage a completed run needs to count as solved")
        ->capture_default_str();
    app.add_flag("--rerun", sp.rerun, "run episodes again even when a finished folder matches");
    app.add_flag("--no-report", noReport, "run the episodes only (no logs, database, report)");
    std::string configFile;
    app.add_option("--config", configFile,
                   "YAML configuration every episode starts from (hire_explore --config; the "
                   "sweep's planner, seed, world and time limit apply over it)");
    std::vector<std::string> modelPaths;
    app.add_option("--model-path", modelPaths,
                   "folder of model:// meshes, passed to each hire_explore (repeatable)");
    app.add_option("--explore-binary", exploreBinary, "hire_explore (default: next to this tool)");
    app.add_option("--plot-script", plotScript, "scripts/plot_benchmark.py (default: found)");
    app.add_flag("--merge", merge,
                 "copy the episode folders of the SOURCE output directories into --out and "
                 "(re)build logs, database, plots and report there; no episode is run");
    app.add_option("sources", sources, "merge: output directories of shards");
    return hire::tools::runTool(
        "hire_benchmark", app, argc, argv,
        [&]
        {
            hire::requireWritableFolder(outDir, "--out");
            const std::string self = currentExecutable();
            rp.plotScript = plotScript.empty() ? findPlotScript(self) : plotScript;
            if (merge)
            {
                fs::create_directories(outDir);
                const std::size_t n = mergeEpisodeFolders(sources, outDir);
                std::cout << "merged " << n << " episode folders into " << outDir << "\n";
                return buildAndPrint(outDir, rp);
            }
            if (!sources.empty())
                throw hire::InvalidInput("positional arguments are only for --merge");
            sp.planners = hire::episode::splitPlannerList(plannerList);
            sp.shard = Shard::parse(shard);
            if (app.count("--planner-budget") > 0)
                sp.plannerBudget = budget;
            for (const std::string &dir : modelPaths)  // children may resolve from elsewhere
                sp.modelPaths.push_back(fs::absolute(dir).string());
            if (!configFile.empty())
            {
                hire::requireReadableFile(configFile, "--config");
                sp.configFile = fs::absolute(configFile).string();
            }
            if (app.count("--episode") > 0)
                sp.episode = episode;
            checkSweepInputs(sp);
            if (exploreBinary.empty())
                exploreBinary = (fs::path(self).parent_path() / "hire_explore").string();
            if (list)
                return listEpisodes(sp, exploreBinary, outDir);
            return sweep(sp, exploreBinary, outDir, noReport ? nullptr : &rp);
        });
}