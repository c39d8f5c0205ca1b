// hire_explore: runs one exploration episode in the headless simulator (DESIGN.md §6).
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "hire/episode/ConfigFile.h"
#include "hire/episode/Episode.h"
#include "hire/episode/PlannerVariant.h"
#include "hire/planners/PlannerFactory.h"

namespace
{
    hire::Vec3 parseVec3(const std::string &s, const std::string &what)
    {
        double x, y, z;
        char tail;
        if (std::sscanf(s.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3)
            throw hire::InvalidInput(what + " must be X,Y,Z (got '" + s + "')");
        return hire::Vec3(x, y, z);
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{
        "HIRE exploration episode: explores a world in the headless simulator and writes "
        "summary.json, map.bt, trajectory.csv, progress.csv and pictures. Options given on the "
        "command line override the --config file; --param is applied after it."};
    // Command-line values; each one given replaces the configuration file's.
    hire::episode::EpisodeConfig cli;
    std::string start, plannerNames, configFile;
    for (const auto &n : hire::planners::explorationPlannerNames())
        plannerNames += (plannerNames.empty() ? "" : ", ") + n;
    bool quiet = false, printConfig = false, markdown = false, noPictures = false;
    app.add_option("--config", configFile,
                   "YAML run configuration (sections run, planner, map, robot, sensor, ...; "
                   "config/default.yaml holds the defaults; README \"Configuration\")")
        ->capture_default_str();
    app.add_option("--world", cli.world,
                   "built-in world (corridor, office, maze), SDF .world, OctoMap .bt or YAML world")
        ->capture_default_str();
    app.add_option("--planner", cli.planner, "exploration planner: " + plannerNames)
        ->capture_default_str();
    app.add_option("--seed", cli.seed, "random seed (world generator and planner)")
        ->capture_default_str();
    app.add_option("--start", start, "take-off position X,Y,Z (default: the world's)");
    app.add_option("--out", cli.outDir, "output directory (default: write nothing)")
        ->capture_default_str();
    app.add_option("--time-limit", cli.timeLimit, "simulated mission time limit (s)")
        ->capture_default_str();
    app.add_option("--planner-budget", cli.explorer.plannerTimeBudget,
                   "wall-clock safety net per planning iteration (s); hitting it makes the run "
                   "load-dependent")
        ->capture_default_str();
    app.add_option("--picture-every", cli.pictureEvery,
                   "write a picture every S simulated seconds (0: end only)")
        ->capture_default_str();
    app.add_option("--video-every", cli.videoEvery,
                   "add a video frame (exploration.avi, MJPG) every S simulated seconds (0: no "
                   "video)")
        ->capture_default_str();
    app.add_flag("--no-pictures", noPictures, "write no pictures (default: pictures on)");
    app.add_flag("--quiet", quiet, "print only the summary (default: progress on stderr)");
    std::vector<std::string> modelPaths;
    app.add_option("--model-path", modelPaths,
                   "folder searched first for an SDF world's model:// meshes (repeatable; then "
                   "GAZEBO_MODEL_PATH, SDF_PATH, <world dir>/../models; docs/worlds.md)");
    std::vector<std::string> params;
    app.add_option("--param", params,
                   "planner parameter NAME=VALUE (repeatable, after --config), e.g. alpha=0.6 "
                   "(default: none)");
    app.add_flag("--print-config", printConfig,
                 "print the effective configuration as YAML (loadable by --config) and exit");
    app.add_flag("--markdown", markdown,
                 "with --print-config: the parameter reference as Markdown tables instead");
    CLI11_PARSE(app, argc, argv);

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        hire::episode::EpisodeConfig cfg;
        if (!configFile.empty())
            cfg = hire::episode::loadConfigFile(configFile, cfg);
        auto given = [&](const char *name) { return app.get_option(name)->count() > 0; };
        if (given("--world"))
            cfg.world = cli.world;
        if (given("--planner"))
        {
            const hire::episode::PlannerVariant v =
                hire::episode::PlannerVariant::parse(cli.planner);
            cfg.planner = v.base;
            cfg.plannerLabel = v.params.empty() ? std::string() : v.label();
            cfg.plannerParams.insert(cfg.plannerParams.end(), v.params.begin(), v.params.end());
        }
        if (given("--seed"))
            cfg.seed = cli.seed;
        if (given("--out"))
            cfg.outDir = cli.outDir;
        if (given("--time-limit"))
            cfg.timeLimit = cli.timeLimit;
        if (given("--planner-budget"))
            cfg.explorer.plannerTimeBudget = cli.explorer.plannerTimeBudget;
        if (given("--picture-every"))
            cfg.pictureEvery = cli.pictureEvery;
        if (given("--video-every"))
            cfg.videoEvery = cli.videoEvery;
        if (noPictures)
            cfg.pictures = false;
        if (!start.empty())
            cfg.start = parseVec3(start, "--start");
        cfg.worldOptions.modelPaths.insert(cfg.worldOptions.modelPaths.end(), modelPaths.begin(),
                                           modelPaths.end());
        for (const std::string &p : params)
        {
            const auto eq = p.find('=');
            if (eq == std::string::npos)
                throw hire::InvalidInput("--param must be NAME=VALUE (got '" + p + "')");
            cfg.plannerParams.emplace_back(p.substr(0, eq), p.substr(eq + 1));
        }
        if (printConfig)
        {
            cfg.validate();
            std::cout << (markdown ? hire::episode::configMarkdown(cfg)
                                   : hire::episode::configToYaml(cfg));
            return 0;
        }
        ompl::RNG::setSeed(std::uint_fast32_t(cfg.seed));
        const bool tty = isatty(fileno(stderr)) != 0;
        double lastPrint = -1e9;
        const auto wall0 = std::chrono::steady_clock::now();
        auto progress = [&](const hire::episode::ProgressSample &s, double limit)
        {
            if (quiet)
                return;
            if (tty)
            {
                // ETA at the current real-time factor until the time limit: an upper bound,
                // the planner usually declares completion before.
                const double wall =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
                const int eta = s.time > 0 ? int(wall / s.time * (limit - s.time)) : 0;
                const int width = 30;
                const int filled = int(width * std::min(1.0, s.coverage));
                std::fprintf(stderr,
                             "\r[%.*s%*s] coverage %5.1f%%  sim %6.1f s / %.0f s  flown %6.1f m  "
                             "ETA <= %d:%02d ",
                             filled, "##############################", width - filled, "",
                             100 * s.coverage, s.time, limit, s.trajectoryLength, eta / 60,
                             eta % 60);
            }
            else if (s.time - lastPrint >= 30.0)
            {
                lastPrint = s.time;
                std::fprintf(stderr, "t=%.0f s coverage=%.3f flown=%.1f m\n", s.time, s.coverage,
                             s.trajectoryLength);
            }
        };
        const hire::episode::EpisodeResult r = hire::episode::runEpisode(cfg, progress);
        if (tty && !quiet)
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
    catch (const hire::InvalidInput &e)
    {
        std::cerr << "hire_explore: " << e.what() << std::endl;
        return 2;
    }
}
