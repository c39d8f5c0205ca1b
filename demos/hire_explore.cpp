// hire_explore: runs one exploration episode in the headless simulator.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "ToolMain.h"
#include "hire/episode/BuildInfo.h"
#include "hire/episode/ConfigFile.h"
#include "hire/episode/Episode.h"
#include "hire/episode/PlannerVariant.h"
#include "hire/planners/PlannerFactory.h"

namespace
{
    using hire::episode::EpisodeConfig;

    /// What the command line says; each option given replaces the configuration file's value.
    struct CommandLine
    {
        EpisodeConfig values;
        std::string start, configFile;
        std::vector<std::string> modelPaths, params;
        bool quiet{false}, printConfig{false}, markdown{false}, noPictures{false}, buildInfo{false},
            roadmapGraphml{false}, replay{false};
    };

    hire::Vec3 parseVec3(const std::string &s, const std::string &what)
    {
        double x, y, z;
        char tail;
        if (std::sscanf(s.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3)
            throw hire::InvalidInput(what + " must be X,Y,Z (got '" + s + "')");
        return hire::Vec3(x, y, z);
    }

    void addOptions(CLI::App &app, CommandLine &c)
    {
        EpisodeConfig &v = c.values;
        std::string plannerNames;
        for (const auto &n : hire::planners::explorationPlannerNames())
            plannerNames += (plannerNames.empty() ? "" : ", ") + n;
        app.add_option("--config", c.configFile,
                       "YAML run configuration (sections run, planner, map, robot, sensor, ...; "
                       "config/default.yaml holds the defaults; README \"Configuration\")")
            ->capture_default_str();
        app.add_option("--world", v.world,
                       "built-in world (corridor, office, maze), SDF .world, OctoMap .bt or YAML "
                       "world")
            ->capture_default_str();
        app.add_option("--planner", v.planner, "exploration planner: " + plannerNames)
            ->capture_default_str();
        app.add_option("--seed", v.seed, "random seed (world generator and planner)")
            ->capture_default_str();
        app.add_option("--start", c.start, "take-off position X,Y,Z (default: the world's)");
        app.add_option("--out", v.outDir, "output directory (default: write nothing)")
            ->capture_default_str();
        app.add_option("--time-limit", v.timeLimit, "simulated mission time limit (s)")
            ->capture_default_str();
        app.add_option("--planner-budget", v.explorer.plannerTimeBudget,
                       "wall-clock safety net per planning iteration (s); hitting it makes the "
                       "run load-dependent")
            ->capture_default_str();
        app.add_option("--picture-every", v.pictureEvery,
                       "write a picture every S simulated seconds (0: end only)")
            ->capture_default_str();
        app.add_option("--video-every", v.videoEvery,
                       "add a video frame (exploration.avi, MJPG) every S simulated seconds (0: "
                       "no video)")
            ->capture_default_str();
        app.add_flag("--no-pictures", c.noPictures, "write no pictures (default: pictures on)");
        app.add_flag("--roadmap-graphml", c.roadmapGraphml,
                     "also write roadmap.graphml, the planner's final PlannerData (GraphML)");
        app.add_flag("--replay", c.replay,
                     "also write replay.json, a frame every run.replay_every simulated seconds "
                     "(1 unless configured) for the browser replay: scripts/view OUT");
        app.add_flag("--quiet", c.quiet, "print only the summary (default: progress on stderr)");
        app.add_option("--model-path", c.modelPaths,
                       "folder searched first for an SDF world's model:// meshes (repeatable; "
                       "then GAZEBO_MODEL_PATH, SDF_PATH, <world dir>/../models; docs/worlds.md)");
        app.add_option("--param", c.params,
                       "planner parameter NAME=VALUE (repeatable, after --config), e.g. "
                       "alpha=0.6 (default: none)");
        app.add_flag("--print-config", c.printConfig,
                     "print the effective configuration as YAML (loadable by --config) and exit");
        app.add_flag("--markdown", c.markdown,
                     "with --print-config: the parameter reference as Markdown tables instead");
        app.add_flag("--build-info", c.buildInfo,
                     "print this build's identity as JSON (as each episode's build.json) and exit");
    }

    /// The configuration file, then the command-line options, then --param.
    EpisodeConfig effectiveConfig(const CLI::App &app, const CommandLine &c)
    {
        EpisodeConfig cfg;
        if (!c.configFile.empty())
            cfg = hire::episode::loadConfigFile(c.configFile, cfg);
        const EpisodeConfig &v = c.values;
        auto given = [&](const char *name) { return app.get_option(name)->count() > 0; };
        if (given("--world"))
            cfg.world = v.world;
        if (given("--planner"))
        {
            const auto variant = hire::episode::PlannerVariant::parse(v.planner);
            cfg.planner = variant.base;
            cfg.plannerLabel = variant.params.empty() ? std::string() : variant.label();
            cfg.plannerParams.insert(cfg.plannerParams.end(), variant.params.begin(),
                                     variant.params.end());
        }
        if (given("--seed"))
            cfg.seed = v.seed;
        // An empty --out would write into the current folder on some paths and nowhere on
        // others: refused; without --out nothing is written.
        if (given("--out") && v.outDir.empty())
            throw hire::InvalidInput("--out is empty (name a folder; '.' is the current one)");
        if (given("--out"))
            cfg.outDir = v.outDir;
        if (given("--time-limit"))
            cfg.timeLimit = v.timeLimit;
        if (given("--planner-budget"))
            cfg.explorer.plannerTimeBudget = v.explorer.plannerTimeBudget;
        if (given("--picture-every"))
            cfg.pictureEvery = v.pictureEvery;
        if (given("--video-every"))
            cfg.videoEvery = v.videoEvery;
        if (c.noPictures)
            cfg.pictures = false;
        if (c.roadmapGraphml)
            cfg.roadmapGraphml = true;
        if (c.replay && cfg.replayEvery == 0)
            cfg.replayEvery = 1.0;
        if (!c.start.empty())
            cfg.start = parseVec3(c.start, "--start");
        cfg.worldOptions.modelPaths.insert(cfg.worldOptions.modelPaths.end(), c.modelPaths.begin(),
                                           c.modelPaths.end());
        for (const std::string &p : c.params)
        {
            const auto eq = p.find('=');
            if (eq == std::string::npos)
                throw hire::InvalidInput("--param must be NAME=VALUE (got '" + p + "')");
            cfg.plannerParams.emplace_back(p.substr(0, eq), p.substr(eq + 1));
        }
        return cfg;
    }

    /// Progress on stderr: a bar on a terminal, a line every 30 simulated s elsewhere.
    hire::episode::ProgressCallback progressPrinter(bool quiet)
    {
        if (quiet)
            return nullptr;
        const bool tty = isatty(fileno(stderr)) != 0;
        const auto wall0 = std::chrono::steady_clock::now();
        return [tty, wall0, lastPrint = -1e9](const hire::episode::ProgressSample &s,
                                              double limit) mutable
        {
            if (!tty)
            {
                if (s.time - lastPrint < 30.0)
                    return;
                lastPrint = s.time;
                std::fprintf(stderr, "t=%.0f s coverage=%.3f flown=%.1f m\n", s.time, s.coverage,
                             s.trajectoryLength);
                return;
            }
            // ETA at the current real-time factor until the time limit: an upper bound, the
            // planner usually declares completion before.
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            const int eta = s.time > 0 ? int(wall / s.time * (limit - s.time)) : 0;
            const int width = 30;
            const int filled = int(width * std::min(1.0, s.coverage));
            std::fprintf(stderr,
                         "\r[%.*s%*s] coverage %5.1f%%  sim %6.1f s / %.0f s  flown %6.1f m  "
                         "ETA <= %d:%02d ",
                         filled, "##############################", width - filled, "",
                         100 * s.coverage, s.time, limit, s.trajectoryLength, eta / 60, eta % 60);
        };
    }

    int explore(const EpisodeConfig &cfg, bool quiet)
    {
        ompl::RNG::setSeed(std::uint_fast32_t(cfg.seed));
        const hire::episode::EpisodeResult r =
            hire::episode::runEpisode(cfg, progressPrinter(quiet));
        if (!quiet && isatty(fileno(stderr)) != 0)
            std::fprintf(stderr, "\n");
        std::cout << r.summary.dump(2) << std::endl;
        if (!cfg.outDir.empty() && !quiet)
            std::cerr << "wrote " << cfg.outDir
                      << "/{summary.json,map.bt,trajectory.csv,progress.csv,iterations.csv"
                      << (r.summary["min_clearance_dynamic_m"].is_null() ? "" : ",people.csv")
                      << (cfg.pictures ? ",map.png,coverage.png" : "")
                      << (cfg.videoEvery > 0 ? ",exploration.avi" : "") << "}" << std::endl;
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{
        "HIRE exploration episode: explores a world in the headless simulator and writes "
        "summary.json, map.bt, trajectory.csv, progress.csv and pictures. Options given on the "
        "command line override the --config file; --param is applied after it."};
    CommandLine c;
    addOptions(app, c);
    return hire::tools::runTool("hire_explore", app, argc, argv,
                                [&]
                                {
                                    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
                                    if (c.buildInfo)
                                    {
                                        std::cout << hire::episode::buildInfo().toJson().dump(2)
                                                  << "\n";
                                        return 0;
                                    }
                                    const EpisodeConfig cfg = effectiveConfig(app, c);
                                    if (!c.printConfig)
                                        return explore(cfg, c.quiet);
                                    cfg.validate();
                                    std::cout << (c.markdown ? hire::episode::configMarkdown(cfg)
                                                             : hire::episode::configToYaml(cfg));
                                    return 0;
                                });
}
