#define BOOST_TEST_MODULE BenchmarkLog
#include <boost/test/unit_test.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hire/core/FileAccess.h"
#include "hire/episode/BenchmarkLog.h"
#include "hire/episode/BenchmarkQueries.h"
#include "hire/episode/BenchmarkResults.h"
#include "hire/episode/BenchmarkSweep.h"
#include "hire/episode/BuildInfo.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

#include <ompl/base/ScopedState.h>

namespace fs = std::filesystem;
using namespace hire::episode;

namespace
{
    /// A fresh temporary directory, removed at scope exit.
    struct TempDir
    {
        fs::path path;
        explicit TempDir(const std::string &name)
            : path(fs::temp_directory_path() / (name + "_" + std::to_string(getpid())))
        {
            fs::remove_all(path);
            fs::create_directories(path);
        }
        ~TempDir() { fs::remove_all(path); }
    };

    EpisodeRecord record(const std::string &planner, int seed, bool completed, double coverage,
                         double time, bool crash = false)
    {
        EpisodeRecord e;
        e.spec = {"corridor", "corridor", planner, seed};
        e.folder = "episodes/corridor/" + planner + "/seed_" + std::to_string(seed);
        e.settings = {
            {"time_limit_s", 600.0}, {"planner_budget_s", nullptr}, {"memory_limit_mb", 0.0}};
        e.process = crash ? ProcessResult{-1, 11, 2.5, 50.0} : ProcessResult{0, 0, 30.0, 100.0};
        e.startedUnix = 1.7e9 + seed;
        e.host = "testhost";
        e.cpu = "Test CPU (1 logical cores)";
        e.command = {"hire_explore", "--world", "corridor"};
        if (!crash)
        {
            e.summary = nlohmann::json{{"completed", completed},
                                       {"coverage", coverage},
                                       {"exploration_time_s", time},
                                       {"trajectory_length_m", time / 2},
                                       {"seed", seed},
                                       {"world", "corridor"},
                                       {"min_clearance_dynamic_m", nullptr},
                                       {"planner_time_ms", {{"median", 12.5}}},
                                       {"time_to_coverage_s", {{"0.5", 40.0}}},
                                       {"replan_reasons", {{"goal reached", seed}}}};
            e.progress = {{0, 0.1, 5, 0}, {1, 0.5, 20, 1}, {1, 0.6, 24, 1.5}, {2, coverage, 30, 2}};
        }
        return e;
    }

    std::string runCapture(const std::vector<std::string> &argv, const fs::path &out)
    {
        const ProcessResult r = runProcess(argv, out.string(), "");
        BOOST_REQUIRE_MESSAGE(r.ok(), argv[0] + " failed: " + r.describe());
        std::ifstream in(out);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    // A stand-in for hire_explore: its build identity is the build.json beside it, copied into
    // each episode folder as the real one writes its own.
    const char *const kFakeExplore = R"(#!/bin/sh
if [ "$1" = --build-info ]; then cat "$(dirname "$0")/build.json"; exit 0; fi
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift;; --seed) seed="$2"; shift;; --planner) planner="$2"; shift;;
  esac
  shift
done
cp "$(dirname "$0")/build.json" "$out/build.json"
if [ "$seed" = 2 ]; then echo "simulated crash" >&2; exit 3; fi
completed=true; cov=0.97
if [ "$seed" = 3 ]; then completed=false; cov=0.5; fi
cat > "$out/summary.json" <<EOF
{"planner": "$planner", "seed": $seed, "completed": $completed, "coverage": $cov,
 "exploration_time_s": 10$seed.5, "trajectory_length_m": 5.25}
EOF
printf 'time_s,coverage,explored_volume_m3,trajectory_length_m\n0,0.1,1,0\n1,%s,2,1\n' $cov \
  > "$out/progress.csv"
)";
}  // namespace

BOOST_AUTO_TEST_CASE(writer_matches_ompl_layout)
{
    ExperimentLog log;
    log.version = "OMPL version 1.5.2";
    log.name = "tiny";
    log.properties = {{"world VARCHAR(16)", "corridor"}};
    log.host = "h";
    log.date = "2024-01-02 03:04:05";
    log.setup = "line one\nline two";
    log.cpuInfo = "cpu\n";
    log.seed = "1";
    log.timeLimit = 600;
    log.memoryLimit = 0;
    log.runCount = 2;
    log.totalTime = 12.5;
    log.enums = {{"status", {"a", "b"}}};
    LogPlannerBlock p;
    p.name = "hire";
    p.common = {{"z", "1"}, {"a", "2"}};
    p.runs = {{{"time REAL", "3.5"}, {"solved BOOLEAN", "1"}}, {{"time REAL", "4"}}};
    p.progressProperties = {"coverage REAL", "time REAL"};
    p.progress = {{{"0.1", "0"}, {"0.2", "1"}}, {}};
    log.planners = {p};
    std::ostringstream os;
    writeOmplLog(os, log);
    const std::string expected =
        "OMPL version 1.5.2\nExperiment tiny\n1 experiment properties\n"
        "world VARCHAR(16) = corridor\nRunning on h\nStarting at 2024-01-02 03:04:05\n"
        "<<<|\nline one\nline two\n|>>>\n<<<|\ncpu\n|>>>\n1 is the random seed\n"
        "600 seconds per run\n0 MB per run\n2 runs per planner\n"
        "12.5 seconds spent to collect the data\n1 enum type\nstatus|a|b\n1 planners\nhire\n"
        "2 common properties\na = 2\nz = 1\n2 properties for each run\nsolved BOOLEAN\n"
        "time REAL\n2 runs\n1; 3.5; \n; 4; \n2 progress properties for each run\n"
        "coverage REAL\ntime REAL\n2 runs\n0.1,0,;0.2,1,;\n\n.\n";
    BOOST_TEST(os.str() == expected);

    LogPlannerBlock bad = p;
    bad.runs[0]["time REAL"] = "1; 2";
    log.planners = {bad};
    std::ostringstream sink;
    BOOST_CHECK_THROW(writeOmplLog(sink, log), hire::InvalidInput);
    log.planners = {p};
    log.name = "two words";
    BOOST_CHECK_THROW(writeOmplLog(sink, log), hire::InvalidInput);
}

BOOST_AUTO_TEST_CASE(world_log_runs_status_and_types)
{
    using S = ompl::base::PlannerStatus;
    const std::vector<EpisodeRecord> eps{
        record("hire", 1, true, 0.97, 250.0), record("hire", 2, true, 0.90, 200.0),
        record("hire", 3, false, 0.80, 600.0), record("frontier", 1, true, 0.99, 300.0),
        record("frontier", 2, false, 0, 0, true)};
    const ExperimentLog log = buildWorldLog(eps);
    BOOST_TEST(log.name == "hire-exploration-corridor");
    BOOST_TEST(log.version == "OMPL version 1.5.2");
    BOOST_TEST(log.host == "testhost");
    BOOST_TEST(log.runCount == 3);
    BOOST_TEST(log.timeLimit == 600.0);
    BOOST_TEST(log.totalTime == 4 * 30.0 + 2.5);
    BOOST_REQUIRE(log.planners.size() == 2u);
    const LogPlannerBlock &hire = log.planners[0];
    BOOST_TEST(hire.name == "hire");
    BOOST_REQUIRE(hire.runs.size() == 3u);
    BOOST_TEST(hire.runs[0].at("status ENUM") == std::to_string(int(S::EXACT_SOLUTION)));
    BOOST_TEST(hire.runs[1].at("status ENUM") == std::to_string(int(S::APPROXIMATE_SOLUTION)));
    BOOST_TEST(hire.runs[2].at("status ENUM") == std::to_string(int(S::TIMEOUT)));
    BOOST_TEST(hire.runs[0].at("solved BOOLEAN") == "1");
    BOOST_TEST(hire.runs[1].at("solved BOOLEAN") == "0");
    BOOST_TEST(hire.runs[0].at("time REAL") == "250");
    BOOST_TEST(hire.runs[0].at("planner_time_ms_median REAL") == "12.5");
    BOOST_TEST(hire.runs[0].at("time_to_coverage_s_0_5 REAL") == "40");
    BOOST_TEST(hire.runs[0].at("min_clearance_dynamic_m REAL") == "");
    BOOST_TEST(hire.runs[1].at("replan_reasons_goal_reached INTEGER") == "2");
    BOOST_TEST(hire.runs[0].at("memory REAL") == "100");
    BOOST_TEST(hire.runs[0].count("world VARCHAR") == 0u);  // strings are not run properties
    // equal progress times collapse to the last sample
    BOOST_REQUIRE(hire.progress[0].size() == 3u);
    BOOST_TEST(hire.progress[0][1][0] == "0.6");
    BOOST_TEST(hire.progressProperties[2] == "time REAL");
    const LogPlannerBlock &frontier = log.planners[1];
    BOOST_TEST(frontier.runs[1].at("status ENUM") == std::to_string(int(S::CRASH)));
    BOOST_TEST(frontier.runs[1].at("time REAL") == "");
    BOOST_TEST(frontier.runs[1].at("exit_signal INTEGER") == "11");
    BOOST_TEST(frontier.runs[1].count("replan_reasons_goal_reached INTEGER") == 0u);
    BOOST_TEST(frontier.progress[1].empty());

    std::vector<EpisodeRecord> mixed = eps;
    mixed[1].settings["time_limit_s"] = 300.0;
    BOOST_CHECK_THROW(buildWorldLog(mixed), hire::InvalidInput);
    mixed = eps;
    mixed[1].spec.worldTag = "maze";
    BOOST_CHECK_THROW(buildWorldLog(mixed), hire::InvalidInput);
    BOOST_CHECK_THROW(buildWorldLog({}), hire::InvalidInput);
    LogParams bad;
    bad.solvedCoverage = 1.5;
    BOOST_CHECK_THROW(buildWorldLog(eps, bad), hire::InvalidInput);
    // a lower threshold turns the approximate run into a solved one
    LogParams loose;
    loose.solvedCoverage = 0.9;
    BOOST_TEST(buildWorldLog(eps, loose).planners[0].runs[1].at("solved BOOLEAN") == "1");
}

BOOST_AUTO_TEST_CASE(solved_is_judged_on_the_viewable_coverage_where_there_is_one)
{
    // A real-sensor map: coverage 0.91 of all free voxels, 0.985 of what the robot can map.
    EpisodeRecord e = record("hire", 1, true, 0.91, 100);
    BOOST_TEST(episodeStatus(e, LogParams()) == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    (*e.summary)["coverage_viewable"] = 0.985;
    BOOST_TEST(episodeStatus(e, LogParams()) == ompl::base::PlannerStatus::EXACT_SOLUTION);
    (*e.summary)["coverage_viewable"] = 0.94;
    BOOST_TEST(episodeStatus(e, LogParams()) == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
}

BOOST_AUTO_TEST_CASE(statistics_script_builds_database)
{
    ResultsParams rp;
    if (!fs::exists(rp.statisticsScript) || !isExecutable(rp.python))
    {
        BOOST_TEST_MESSAGE("skipped: " << rp.statisticsScript << " or " << rp.python
                                       << " absent (Debian package ompl-demos)");
        return;
    }
    TempDir dir("hire_bench_db");
    const std::vector<EpisodeRecord> eps{
        record("hire", 1, true, 0.97, 250.0), record("hire", 2, true, 0.90, 200.0),
        record("frontier", 1, true, 0.99, 300.0), record("frontier", 2, false, 0, 0, true)};
    const std::string logPath = (dir.path / "corridor.log").string();
    {
        std::ofstream out(logPath);
        writeOmplLog(out, buildWorldLog(eps));
    }
    const std::string db = (dir.path / "results.db").string();
    const ProcessResult r = runOmplStatistics({logPath}, db, rp);
    BOOST_REQUIRE_MESSAGE(r.ok(), "ompl_benchmark_statistics: " + r.describe());
    const std::string query =
        "import sqlite3; c = sqlite3.connect('" + db +
        "'); q = lambda s: c.execute(s).fetchall(); "
        "print(q('select count(*) from runs')[0][0], q('select count(*) from progress')[0][0], "
        "q('select count(*) from runs where solved = 1')[0][0], "
        "q('select count(*) from bestPlannerConfigs')[0][0], "
        "q('select count(*) from enums where name = \"status\"')[0][0], "
        "q('select count(*) from runs where time is null')[0][0])";
    std::istringstream answer(runCapture({rp.python, "-c", query}, dir.path / "q.txt"));
    int runs = -1, progress = -1, solved = -1, best = -1, enums = -1, nullTime = -1;
    answer >> runs >> progress >> solved >> best >> enums >> nullTime;
    BOOST_TEST(runs == 4);
    BOOST_TEST(progress == 3 * 3);  // 3 distinct times per finished run, none for the crash
    BOOST_TEST(solved == 2);
    BOOST_TEST(best == 2);
    BOOST_TEST(enums == ompl::base::PlannerStatus::TYPE_COUNT);
    BOOST_TEST(nullTime == 1);
}

BOOST_AUTO_TEST_CASE(shards_cover_every_episode_once)
{
    SweepParams sp;
    sp.worlds = {"corridor", "/some/where/maze.world"};
    sp.planners = {"hire", "hire-uniform", "tour"};
    sp.runs = 5;
    const std::vector<EpisodeSpec> all = enumerateEpisodes(sp);
    BOOST_REQUIRE(all.size() == 2u * 3u * 5u);
    BOOST_TEST(all[0].planner == "hire");
    BOOST_TEST(all[1].planner == "hire-uniform");  // planners interleave on one seed
    BOOST_TEST(all.back().worldTag == "maze");
    BOOST_TEST(all.back().relativeDir() == "episodes/maze/tour/seed_5");
    for (int n = 1; n <= 8; ++n)
    {
        std::multiset<std::string> seen;
        std::size_t smallest = all.size(), largest = 0;
        for (int i = 0; i < n; ++i)
        {
            const auto mine =
                shardEpisodes(all, Shard::parse(std::to_string(i) + "/" + std::to_string(n)));
            smallest = std::min(smallest, mine.size());
            largest = std::max(largest, mine.size());
            for (const auto &e : mine)
                seen.insert(e.relativeDir());
        }
        BOOST_TEST(seen.size() == all.size());
        for (const auto &e : all)
            BOOST_TEST(seen.count(e.relativeDir()) == 1u);
        BOOST_TEST(largest - smallest <= 1u);
    }
    // As many shards as planners: each shard still runs every planner (k mod 3 gave each one).
    for (int i = 0; i < 3; ++i)
    {
        std::set<std::string> planners;
        for (const auto &e : shardEpisodes(all, Shard{i, 3}))
            planners.insert(e.planner);
        BOOST_TEST(planners.size() == 3u, "shard " << i);
    }
    // --episode k: that episode alone, k in range.
    SweepParams one = sp;
    one.episode = 7;
    BOOST_REQUIRE(selectedEpisodes(one).size() == 1u);
    BOOST_TEST(selectedEpisodes(one).front().relativeDir() == all[7].relativeDir());
    one.episode = all.size();
    BOOST_CHECK_THROW(selectedEpisodes(one), hire::InvalidInput);
    for (const char *bad : {"2/2", "-1/3", "1/0", "a/b", "1/2x", "1"})
        BOOST_CHECK_THROW(Shard::parse(bad), hire::InvalidInput);
    SweepParams dup = sp;
    dup.planners = {"hire", "hire"};
    BOOST_CHECK_THROW(enumerateEpisodes(dup), hire::InvalidInput);
    dup = sp;
    dup.worlds = {"maze", "/x/maze.world"};
    BOOST_CHECK_THROW(enumerateEpisodes(dup), hire::InvalidInput);
    dup = sp;
    dup.runs = 0;
    BOOST_CHECK_THROW(enumerateEpisodes(dup), hire::InvalidInput);
    // A confirmation sweep: seeds 11..15, the same canonical order, nothing of seeds 1..10.
    SweepParams later = sp;
    later.firstSeed = 11;
    const std::vector<EpisodeSpec> confirm = enumerateEpisodes(later);
    BOOST_REQUIRE(confirm.size() == all.size());
    BOOST_TEST(confirm.front().seed == 11);
    BOOST_TEST(confirm.back().relativeDir() == "episodes/maze/tour/seed_15");
    later.firstSeed = 0;
    BOOST_CHECK_EXCEPTION(
        enumerateEpisodes(later), hire::InvalidInput,
        [](const hire::InvalidInput &e)
        { return std::string(e.what()) == "first seed must be in [1, 1000000], got 0"; });
    BOOST_TEST(worldTag("/a/b/corridor_dynamic 9.world") == "corridor_dynamic_9");
}

BOOST_AUTO_TEST_CASE(episodes_get_the_model_paths)
{
    SweepParams sp;
    sp.worlds = {"/w/tunnel.world"};
    sp.planners = {"hire"};
    sp.runs = 1;
    sp.modelPaths = {"/models/a", "/models/b"};
    const std::vector<EpisodeSpec> all = enumerateEpisodes(sp);
    BOOST_REQUIRE(all.size() == 1u);
    const std::vector<std::string> cmd = exploreCommand("/bin/x", sp, all[0], "/out/e");
    const std::vector<std::string> tail(cmd.end() - 4, cmd.end());
    const std::vector<std::string> want{"--model-path", "/models/a", "--model-path", "/models/b"};
    BOOST_TEST(tail == want, boost::test_tools::per_element());
    sp.modelPaths.clear();
    const std::vector<std::string> plain = exploreCommand("/bin/x", sp, all[0], "/out/e");
    BOOST_TEST(std::count(plain.begin(), plain.end(), std::string("--model-path")) == 0);
}

BOOST_AUTO_TEST_CASE(sweep_runs_children_in_parallel_and_merges_shards)
{
    TempDir dir("hire_bench_sweep");
    const fs::path fake = dir.path / "fake_explore";
    std::ofstream(fake) << kFakeExplore;
    fs::permissions(fake, fs::perms::owner_all);
    const auto setBuild = [&](const std::string &describe)
    {
        hire::episode::BuildInfo b = hire::episode::buildInfo();
        b.gitDescribe = describe;
        std::ofstream(dir.path / "build.json") << b.toJson().dump();
    };
    setBuild("v1");
    SweepParams sp;
    sp.worlds = {"corridor"};
    sp.planners = {"hire", "tour"};
    sp.runs = 3;
    sp.jobs = 2;
    sp.timeLimit = 60;
    std::vector<SweepProgress> seen;
    auto onEpisode = [&](const SweepProgress &p, const EpisodeSpec &, const ProcessResult &, bool)
    { seen.push_back(p); };
    const fs::path out = dir.path / "all";
    const SweepOutcome o = runSweep(sp, fake.string(), out.string(), onEpisode);
    BOOST_TEST(o.run == 6u);
    BOOST_TEST(o.failed == 2u);  // seed 2 "crashes" for both planners
    BOOST_REQUIRE(seen.size() == 6u);
    BOOST_TEST(seen.back().done == 6u);
    BOOST_TEST(seen.back().etaS == 0.0);
    BOOST_TEST(seen.front().etaS > 0.0);

    const std::vector<EpisodeRecord> eps = collectEpisodes(out.string());
    BOOST_REQUIRE(eps.size() == 6u);
    BOOST_TEST(eps[1].spec.planner == "hire");
    BOOST_TEST(eps[1].spec.seed == 2);
    BOOST_TEST(eps[1].crashed());
    BOOST_TEST(eps[1].process.exitCode == 3);
    const ExperimentLog log = buildWorldLog(eps);
    using S = ompl::base::PlannerStatus;
    BOOST_TEST(log.planners[0].runs[0].at("status ENUM") == std::to_string(int(S::EXACT_SOLUTION)));
    BOOST_TEST(log.planners[0].runs[1].at("status ENUM") == std::to_string(int(S::CRASH)));
    BOOST_TEST(log.planners[0].runs[2].at("status ENUM") == std::to_string(int(S::TIMEOUT)));
    BOOST_TEST(log.planners[0].runs[0].at("time REAL") == "101.5");

    // Finished folders with the same settings are reused; failed ones run again.
    const SweepOutcome again = runSweep(sp, fake.string(), out.string());
    BOOST_TEST(again.reused == 4u);
    BOOST_TEST(again.run == 2u);

    // Two shards into separate folders merge into the same set of episodes.
    const fs::path merged = dir.path / "merged";
    for (int i = 0; i < 2; ++i)
    {
        SweepParams s = sp;
        s.shard = Shard{i, 2};
        runSweep(s, fake.string(), (dir.path / ("shard" + std::to_string(i))).string());
    }
    BOOST_TEST(mergeEpisodeFolders({(dir.path / "shard0").string(), (dir.path / "shard1").string()},
                                   merged.string()) == 6u);
    BOOST_TEST(collectEpisodes(merged.string()).size() == 6u);
    // merging again is a no-op, and so is a duplicate run of the same episodes (other wall
    // times and hosts in run.json, the same mission); a different result is refused, named
    BOOST_TEST(mergeEpisodeFolders({(dir.path / "shard0").string()}, merged.string()) == 0u);
    BOOST_TEST(mergeEpisodeFolders({out.string()}, merged.string()) == 0u);
    const fs::path changed = out / "episodes/corridor/tour/seed_1/summary.json";
    std::string text = hire::readFileText(changed.string(), "summary.json");
    text.replace(text.find("0.97"), 4, "0.96");
    std::ofstream(changed) << text;
    BOOST_CHECK_EXCEPTION(
        mergeEpisodeFolders({out.string()}, merged.string()), hire::InvalidInput,
        [](const hire::InvalidInput &e)
        { return std::string(e.what()).find("coverage 0.97 != 0.96") != std::string::npos; });

    // An episode of another build is not reused: run again, the difference named.
    setBuild("v2");
    const SweepOutcome rebuilt = runSweep(sp, fake.string(), out.string());
    BOOST_TEST(rebuilt.reused == 0u);
    BOOST_TEST(rebuilt.run == 6u);
    BOOST_REQUIRE(rebuilt.refused.size() ==
                  4u);  // the four finished ones; failed ones rerun anyway
    BOOST_TEST(rebuilt.refused.front().find("git_describe v1 != v2") != std::string::npos,
               rebuilt.refused.front());
    BOOST_TEST(runSweep(sp, fake.string(), out.string()).reused == 4u);  // now this build's

    // A base configuration (--config) goes to every episode and is part of its settings: an
    // edited file makes the finished episodes run again.
    const fs::path base = dir.path / "base.yaml";
    std::ofstream(base) << "run:\n  progress_period: 2\n";
    sp.configFile = base.string();
    const std::vector<std::string> cmd =
        exploreCommand(fake.string(), sp, enumerateEpisodes(sp)[0], "/out/e");
    BOOST_TEST(std::count(cmd.begin(), cmd.end(), std::string("--config")) == 1);
    BOOST_TEST(runSweep(sp, fake.string(), out.string()).reused == 0u);  // none had it
    BOOST_TEST(runSweep(sp, fake.string(), out.string()).reused == 4u);
    std::ofstream(base) << "run:\n  progress_period: 3\n";
    const SweepOutcome edited = runSweep(sp, fake.string(), out.string());
    BOOST_TEST(edited.reused == 0u);
    BOOST_REQUIRE(!edited.refused.empty());
    BOOST_TEST(edited.refused.front().find("config_fnv1a") != std::string::npos);

    BOOST_CHECK_THROW(runSweep(sp, (dir.path / "missing").string(), out.string()),
                      hire::InvalidInput);
}

BOOST_AUTO_TEST_CASE(malformed_episode_folders_throw)
{
    TempDir dir("hire_bench_bad");
    BOOST_CHECK_THROW(readEpisodeFolder(dir.path.string()), hire::InvalidInput);
    std::ofstream(dir.path / "run.json") << "{\"world\": 1}";
    BOOST_CHECK_THROW(readEpisodeFolder(dir.path.string()), hire::InvalidInput);
    std::ofstream(dir.path / "run.json")
        << R"({"world":"corridor","world_tag":"corridor","planner":"hire","seed":1,
              "settings":{},"exit_code":0,"signal":0,"wall_time_s":1,"max_rss_mb":1,
              "started_unix":0})";
    BOOST_TEST(readEpisodeFolder(dir.path.string()).crashed());  // no summary.json
    std::ofstream(dir.path / "summary.json") << R"({"completed": true, "coverage": 0.9,
        "exploration_time_s": 3})";
    BOOST_TEST(!readEpisodeFolder(dir.path.string()).crashed());
    std::ofstream(dir.path / "progress.csv")
        << "time_s,coverage,explored_volume_m3,trajectory_length_m\n0,0.1,1\n";
    BOOST_CHECK_THROW(readEpisodeFolder(dir.path.string()), hire::InvalidInput);
    std::ofstream(dir.path / "progress.csv")
        << "time_s,coverage,explored_volume_m3,trajectory_length_m\n2,0.1,1,0\n1,0.2,1,0\n";
    BOOST_CHECK_THROW(readEpisodeFolder(dir.path.string()), hire::InvalidInput);
    std::ofstream(dir.path / "summary.json") << "{\"completed\": 1}";
    BOOST_CHECK_THROW(readEpisodeFolder(dir.path.string()), hire::InvalidInput);
}

BOOST_AUTO_TEST_CASE(queries_stay_in_the_reachable_free_component)
{
    // Two free rooms separated by a 0.2 m band of unknown voxels (blocking): only the room of
    // the origin is reachable.
    hire::MapParams mp;
    mp.bounds = hire::Box3(hire::Vec3(0, 0, 0), hire::Vec3(6, 4, 2));
    auto map = std::make_shared<hire::OccupancyMap>(mp);
    map->setBox(hire::Box3(hire::Vec3(0, 0, 0), hire::Vec3(2.9, 4, 2)), hire::VoxelState::Free);
    map->setBox(hire::Box3(hire::Vec3(3.1, 0, 0), hire::Vec3(6, 4, 2)), hire::VoxelState::Free);
    auto space = std::make_shared<hire::spaces::PositionYawStateSpace>(mp.bounds);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    hire::validity::installOctomapValidity(si, map);
    si->setup();
    QueryParams qp;
    qp.count = 20;
    qp.minDistance = 1.5;
    const std::vector<hire::Vec3> reach = reachableFreePositions(si, hire::Vec3(1, 2, 1), qp);
    BOOST_REQUIRE(reach.size() > 100u);
    ompl::base::ScopedState<> st(space);
    for (const hire::Vec3 &p : reach)
    {
        BOOST_TEST(p.x() < 2.9);
        hire::spaces::PositionYawStateSpace::set(st.get(), p, 0.0);
        BOOST_TEST(si->isValid(st.get()));
    }
    const auto q1 = makePointQueries(reach, qp), q2 = makePointQueries(reach, qp);
    BOOST_REQUIRE(q1.size() == 20u);
    for (std::size_t k = 0; k < q1.size(); ++k)
    {
        BOOST_TEST((q1[k].start - q1[k].goal).norm() >= 1.5);
        BOOST_TEST(q1[k].start == q2[k].start);  // same seed, same queries
        BOOST_TEST(q1[k].goalYaw == q2[k].goalYaw);
    }
    QueryParams other = qp;
    other.seed = 2;
    BOOST_TEST(!(makePointQueries(reach, other)[0].start == q1[0].start));

    QueryParams tight = qp;
    tight.originSearchRadius = 0.05;
    BOOST_CHECK_THROW(reachableFreePositions(si, hire::Vec3(3.0, 2, 1), tight), hire::InvalidInput);
    tight = qp;
    tight.minDistance = 100;  // farther than the room allows
    tight.attemptsPerQuery = 50;
    BOOST_CHECK_THROW(makePointQueries(reach, tight), hire::InvalidInput);
    tight = qp;
    tight.gridStep = 2.0;
    BOOST_CHECK_THROW(reachableFreePositions(si, hire::Vec3(1, 2, 1), tight), hire::InvalidInput);
}
