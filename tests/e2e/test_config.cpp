// The run configuration file: defaults, round trip, refusals (section.key and range named, nothing
// partial applied), and hire_explore --config / --print-config.
#define BOOST_TEST_MODULE config
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "hire/episode/ConfigFile.h"

using namespace hire;
using namespace hire::episode;
namespace fs = std::filesystem;

namespace
{
    const fs::path kDefault = fs::path(HIRE_SOURCE_DIR) / "config" / "default.yaml";
    const fs::path kTool = fs::path(HIRE_BINARY_DIR) / "demos" / "hire_explore";

    /// Every declared value of every section, plus the planner's overrides, as text.
    std::string fingerprint(const EpisodeConfig &c)
    {
        std::string s;
        for (const ConfigSection &sec : configSections())
            for (const auto &e : sec.table.entries())
                s += sec.name + "." + e.key + "=" + e.get(c) + "\n";
        for (const PlannerParam &p : plannerParams(c))  // the planner's effective values
            s += "planner." + p.name + "=" + p.value + "\n";
        return s;
    }

    /// The InvalidInput message of applying yaml to the defaults ("" when accepted).
    std::string refusal(const std::string &yaml)
    {
        try
        {
            applyConfigYaml(yaml, EpisodeConfig(), "test");
        }
        catch (const InvalidInput &e)
        {
            return e.what();
        }
        return "";
    }

    bool has(const std::string &text, const std::string &word)
    {
        const bool found = text.find(word) != std::string::npos;
        if (!found)
            BOOST_TEST_MESSAGE("'" << word << "' not in: " << text);
        return found;
    }

    int run(const std::string &args, std::string &out)
    {
        FILE *pipe = popen((kTool.string() + " " + args + " 2>&1").c_str(), "r");
        BOOST_REQUIRE(pipe);
        char buf[4096];
        out.clear();
        while (std::fgets(buf, sizeof buf, pipe))
            out += buf;
        const int status = pclose(pipe);
        return WEXITSTATUS(status);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(default_yaml_is_the_built_in_defaults)
{
    const EpisodeConfig builtIn;
    const EpisodeConfig loaded = loadConfigFile(kDefault.string());
    BOOST_TEST(fingerprint(loaded) == fingerprint(builtIn));
    BOOST_TEST(loaded.plannerParams.empty());
    // The file's planner section holds exactly the planner's default values.
    const std::string text = configToYaml(builtIn);
    std::ifstream in(kDefault);
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    BOOST_TEST(file == text, "config/default.yaml differs from hire_explore --print-config");
    for (const PlannerParam &p : plannerParams(builtIn))
        BOOST_TEST(has(file, "  " + p.name + ": " + p.value + "  #"));
    // The paper's and the authors' values (docs/design.md "Defaults and their sources").
    BOOST_TEST(loaded.map.resolution == 0.1);
    BOOST_TEST(loaded.map.sensor.probHit == 0.70);
    BOOST_TEST(loaded.simulator.camera.hfovDeg == 86.0);
    BOOST_TEST(loaded.robot.size.isApprox(Vec3(0.5, 0.5, 0.3)));
}

BOOST_AUTO_TEST_CASE(readme_reference_is_generated)
{
    std::ifstream in(fs::path(HIRE_SOURCE_DIR) / "docs" / "configuration.md");
    const std::string readme((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
    BOOST_TEST(readme.find(configMarkdown()) != std::string::npos,
               "docs/configuration.md's tables differ from hire_explore --print-config --markdown");
}

BOOST_AUTO_TEST_CASE(defaults_apply_to_any_planner)
{
    // A file of hire's defaults, then --planner hire-uniform (as hire_explore applies them): the
    // ablation's heuristic_sampling = false stays.
    EpisodeConfig c = loadConfigFile(kDefault.string());
    c.planner = "hire-uniform";
    for (const PlannerParam &p : plannerParams(c))
        if (p.name == "heuristic_sampling")
            BOOST_TEST(p.value == "false");
}

BOOST_AUTO_TEST_CASE(values_and_round_trip)
{
    const EpisodeConfig c = applyConfigYaml(
        "run: {world: office, seed: 7, start: [1, 2, 1.5], out: \"out dir\"}\n"
        "map: {resolution: 0.2, prob_hit: 0.75, distance_field: false}\n"
        "robot: {size: [0.6, 0.6, 0.4], unknown_space: free}\n"
        "sensor: {width: 128}\nexplorer: {max_velocity: 1.5}\n"
        "trajectory: {people_margin: 0.1}\npeople: {prediction_horizon: 3}\n"
        "planner: {alpha: 0.6, neighbours: 20, heuristic_sampling: false}\n",
        EpisodeConfig(), "test");
    BOOST_TEST(c.world == "office");
    BOOST_TEST(c.seed == 7);
    BOOST_REQUIRE(c.start.has_value());
    BOOST_TEST(c.start->isApprox(Vec3(1, 2, 1.5)));
    BOOST_TEST(c.outDir == "out dir");
    BOOST_TEST(c.map.resolution == 0.2);
    BOOST_TEST(c.map.sensor.probHit == 0.75);
    BOOST_TEST(!c.map.distanceField);
    BOOST_TEST(c.robot.size.isApprox(Vec3(0.6, 0.6, 0.4)));
    BOOST_TEST((c.unknown == UnknownPolicy::Free));
    BOOST_TEST(c.simulator.camera.width == 128);
    BOOST_TEST(c.explorer.maxVelocity == 1.5);
    BOOST_TEST(c.explorer.optimizer.people.margin == 0.1);
    BOOST_TEST(c.explorer.people.check.prediction.horizon == 3.0);
    BOOST_TEST(c.plannerParams.size() == 3u);

    const std::string yaml = configToYaml(c);
    const EpisodeConfig again = applyConfigYaml(yaml, EpisodeConfig(), "printed");
    BOOST_TEST(fingerprint(again) == fingerprint(c));
    BOOST_TEST(configToYaml(again) == yaml);
}

BOOST_AUTO_TEST_CASE(refusals_name_the_key_and_range)
{
    std::string m = refusal("mapp: {resolution: 0.1}\n");
    BOOST_TEST(has(m, "unknown section mapp"));
    BOOST_TEST(has(m, "map, robot"));
    m = refusal("map: {resolutoin: 0.1}\n");
    BOOST_TEST(has(m, "unknown key test: map.resolutoin"));
    BOOST_TEST(has(m, "resolution"));
    m = refusal("map: {resolution: 20}\n");
    BOOST_TEST(has(m, "map.resolution"));
    BOOST_TEST(has(m, "(0, 10]"));
    m = refusal("map: {resolution: fine}\n");
    BOOST_TEST(has(m, "map.resolution must be a number in (0, 10]"));
    m = refusal("sensor: {width: 9.5}\n");
    BOOST_TEST(has(m, "sensor.width must be an integer in [1, 640]"));
    m = refusal("map: {distance_field: maybe}\n");
    BOOST_TEST(has(m, "map.distance_field must be true or false"));
    m = refusal("robot: {size: [0.5, 0.5]}\n");
    BOOST_TEST(has(m, "robot.size must be 3 numbers, each in (0, 10]"));
    m = refusal("robot: {size: [0.5, 0.5, 11]}\n");
    BOOST_TEST(has(m, "robot.size"));
    m = refusal("robot: {unknown_space: maybe}\n");
    BOOST_TEST(has(m, "robot.unknown_space must be occupied or free"));
    m = refusal("map: {resolution: [1, 2]}\n");
    BOOST_TEST(has(m, "map.resolution must be (0, 10], got a list"));
    m = refusal("run: {planner: astar}\n");
    BOOST_TEST(has(m, "run.planner must be hire, hire-paper, hire-uniform"));
    m = refusal("planner: {alpah: 0.5}\n");
    BOOST_TEST(has(m, "unknown key test: planner.alpah"));
    BOOST_TEST(has(m, "alpha"));
    m = refusal("planner: {alpha: 2}\n");
    BOOST_TEST(has(m, "planner.alpha"));
    BOOST_TEST(has(m, "[0, 1]"));
    m = refusal("planner: {neighbours: 1.5}\n");
    BOOST_TEST(has(m, "planner.neighbours must be an integer in [1, 100]"));
    m = refusal("planner: {heuristic_sampling: 3}\n");
    BOOST_TEST(has(m, "planner.heuristic_sampling must be true or false"));
    m = refusal("planner: {seed: 3}\n");
    BOOST_TEST(has(m, "run.seed"));
    m = refusal("map: [1, 2]\n");
    BOOST_TEST(has(m, "section map must be a map"));
    m = refusal("map: {resolution: 0.1\n");
    BOOST_TEST(has(m, "malformed YAML"));
    // Cross-field rules stay in validate().
    m = refusal("map: {occupancy_threshold: 0.98}\n");
    BOOST_TEST(has(m, "clampMax"));
    BOOST_TEST(refusal("map: {resolution: 0.2}\nplanner: {alpha: 0.7}\n").empty());
}

BOOST_AUTO_TEST_CASE(planner_keys_have_their_kind_and_meaning)
{
    // Every planner declares its keys from ParamTables (planners::declareParams): the kind
    // comes from the table, not from the default's text. Real keys whose default is whole
    // (extension_distance 1, max_velocity 1, view_radius_max 2.5 -> 2) took fractions as
    // "must be an integer" before.
    const EpisodeConfig c = applyConfigYaml(
        "planner: {extension_distance: 1.5, max_velocity: 0.75, local_region_z: 2.5}\n",
        EpisodeConfig(), "test");
    BOOST_TEST(c.plannerParams.size() == 3u);
    for (const char *planner : {"hire", "hire-paper", "hire-uniform", "tour", "frontier", "nbvp"})
    {
        EpisodeConfig cfg;
        cfg.planner = planner;
        const std::vector<PlannerParam> params = plannerParams(cfg);
        BOOST_TEST(params.size() >= 4u);
        for (const PlannerParam &q : params)
        {
            BOOST_TEST_INFO(planner << " " << q.name);
            BOOST_TEST(!q.doc.empty());
            BOOST_TEST(q.doc != "OMPL parameter");
            // The camera model follows the sensor section, never a planner key.
            BOOST_TEST(q.name != "hfov_deg");
            BOOST_TEST(q.name != "range");
        }
    }
    // A refused value changes nothing (ParamSet::setParam is false, the old value stays).
    BOOST_TEST(
        has(refusal("planner: {min_node_distance: 3}\n"), "must be in [0.05, 10] (and agree"));
    BOOST_TEST(has(refusal("planner: {extension_distance: 0.01}\n"),
                   "planner.extension_distance must be in [0.05, 20]"));
    BOOST_TEST(has(refusal("run: {planner: tour}\nplanner: {view_radial_steps: 2.5}\n"),
                   "planner.view_radial_steps must be an integer in [1, 100]"));
}

BOOST_AUTO_TEST_CASE(nothing_partial_is_applied)
{
    EpisodeConfig base;
    base.seed = 5;
    const std::string before = fingerprint(base);
    BOOST_CHECK_THROW(
        applyConfigYaml("run: {seed: 9}\nmap: {resolution: 0.2, prob_hit: 2}\n", base, "test"),
        InvalidInput);
    BOOST_CHECK_THROW(
        applyConfigYaml("run: {seed: 9}\nplanner: {alpha: 0.7, beta: 1}\n", base, "test"),
        InvalidInput);
    BOOST_TEST(fingerprint(base) == before);
    BOOST_CHECK_THROW(loadConfigFile("/nonexistent/hire.yaml", base), InvalidInput);
}

BOOST_AUTO_TEST_CASE(validate_uses_the_tables)
{
    MapParams p;
    p.resolution = 0;
    try
    {
        p.validate();
        BOOST_FAIL("resolution 0 accepted");
    }
    catch (const InvalidInput &e)
    {
        BOOST_TEST(has(e.what(), "MapParams::resolution must be in (0, 10]"));
    }
    BOOST_TEST(MapParams::table().find("resolution")->range.text() == "(0, 10]");
}

BOOST_AUTO_TEST_CASE(planning_bounds_keep_the_robot_above_the_floor_and_below_the_top)
{
    sim::World w;
    w.bounds = Box3(Vec3(0, 0, 0), Vec3(10, 5, 2.5));
    w.floor = true;
    EpisodeConfig c;  // robot 0.5 x 0.5 x 0.3 m, floor clearance 0.3 m, planning margin 0.05 m
    const Box3 b = planningBounds(w, c);
    BOOST_TEST(b.min().z() == 0.15 + 0.3, boost::test_tools::tolerance(1e-12));
    // The planner's box (half height 0.15 + 0.05) stays inside the bounds' top.
    BOOST_TEST(b.max().z() == 2.5 - 0.2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(b.max().head<2>().isApprox(w.bounds.max().head<2>()));
    BOOST_TEST(b.min().head<2>().isApprox(w.bounds.min().head<2>()));
    w.floor = false;  // nothing to keep away from
    BOOST_TEST(planningBounds(w, c).min().z() == 0.0);
    w.floor = true;
    c.floorClearance = 3.0;  // no room left: the world's bounds
    BOOST_TEST(planningBounds(w, c).min().z() == 0.0);
    c.floorClearance = -0.1;
    BOOST_CHECK_THROW(c.validate(), InvalidInput);
}

BOOST_AUTO_TEST_CASE(hire_explore_config_and_print_config)
{
    if (!fs::exists(kTool))
    {
        BOOST_TEST_MESSAGE("skipped: " << kTool << " not built");
        return;
    }
    const fs::path dir = fs::path(HIRE_BINARY_DIR) / "test_output" / "config";
    fs::create_directories(dir);
    const fs::path file = dir / "run.yaml";
    std::ofstream(file) << "run: {seed: 4, world: maze}\nplanner: {alpha: 0.6}\n"
                           "map: {resolution: 0.2}\n";
    std::string out;
    // The file, then command-line options, then --param.
    BOOST_TEST(run("--config " + file.string() + " --world office --param alpha=0.7 --print-config",
                   out) == 0);
    BOOST_TEST(has(out, "  world: \"office\""));
    BOOST_TEST(has(out, "  seed: 4  #"));
    BOOST_TEST(has(out, "  resolution: 0.2  #"));
    BOOST_TEST(has(out, "  alpha: 0.7  #"));
    const fs::path printed = dir / "printed.yaml";
    std::ofstream(printed) << out;
    std::string again;
    BOOST_TEST(run("--config " + printed.string() + " --print-config", again) == 0);
    BOOST_TEST(again == out);

    std::ofstream(dir / "bad.yaml") << "map: {resolution: -1}\n";
    BOOST_TEST(run("--config " + (dir / "bad.yaml").string() + " --print-config", out) == 2);
    BOOST_TEST(has(out, "map.resolution"));
    BOOST_TEST(has(out, "(0, 10]"));
    BOOST_TEST(run("--print-config --markdown", out) == 0);
    BOOST_TEST(has(out, "| `resolution` | 0.1 | (0, 10] |"));
    BOOST_TEST(run("--help", out) == 0);
    for (const char *option : {"--config", "--print-config", "--param", "--world", "--seed"})
        BOOST_TEST(has(out, option));
}
