// Bad input to the command-line tools (issue 33, items 4 and 5): each is refused before any work
// with exit code 2 and a message naming the field or file, and nothing is written.
#define BOOST_TEST_MODULE bad_input
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/SimTestUtil.h"

namespace fs = std::filesystem;

namespace
{
    const fs::path kDemos = fs::path(HIRE_BINARY_DIR) / "demos";

    struct Outcome
    {
        int code;
        std::string err;  ///< standard error
    };

    Outcome run(const std::string &tool, const std::string &args)
    {
        std::string err;
        const int code = hire::test::runCommand(
            (kDemos / tool).string() + " " + args + " 2>&1 >/dev/null </dev/null", err);
        return {code, err};
    }

    /// An empty folder of this test's own.
    fs::path scratch(const std::string &name)
    {
        const fs::path dir = fs::path(HIRE_BINARY_DIR) / "test_output" / "bad_input" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    std::size_t entries(const fs::path &dir)
    {
        return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
    }

    void write(const fs::path &file, const std::string &text)
    {
        std::ofstream(file) << text;
    }

    /// Exit code 2 and named in the message.
    void checkRefused(const Outcome &o, const std::string &named)
    {
        BOOST_TEST(o.code == 2, "exit " << o.code << ": " << o.err);
        BOOST_TEST(o.err.find(named) != std::string::npos, "'" << named << "' not in: " << o.err);
    }

    /// hire_explore writing into out, with a short mission.
    std::string explore(const fs::path &out, const std::string &more = "",
                        const std::string &world = "corridor")
    {
        return "--world " + world + " --time-limit 5 --quiet --no-pictures --out " + out.string() +
               " " + more;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(summary_json_that_cannot_be_written_is_refused_at_the_start)
{
    const fs::path out = scratch("summary_full");
    fs::create_symlink("/dev/full", out / "summary.json");
    checkRefused(run("hire_explore", explore(out)), "summary.json");
    BOOST_TEST(entries(out) == 1u);  // the link alone: no map.bt, no csv
}

BOOST_AUTO_TEST_CASE(a_folder_named_trajectory_csv_is_refused_at_the_start)
{
    const fs::path out = scratch("trajectory_folder");
    fs::create_directory(out / "trajectory.csv");
    checkRefused(run("hire_explore", explore(out)), "trajectory.csv");
    BOOST_TEST(entries(out) == 1u);
}

// The optional outputs too: a roadmap.graphml that cannot be written would fail the mission's
// last step, after all its work.
BOOST_AUTO_TEST_CASE(a_folder_named_roadmap_graphml_is_refused_at_the_start)
{
    const fs::path out = scratch("graphml_folder");
    fs::create_directory(out / "roadmap.graphml");
    checkRefused(run("hire_explore", explore(out, "--roadmap-graphml")), "roadmap.graphml");
    BOOST_TEST(entries(out) == 1u);
}

BOOST_AUTO_TEST_CASE(an_out_folder_that_cannot_be_created_is_refused)
{
    const fs::path dir = scratch("out_under_file");
    write(dir / "file", "x");
    for (const fs::path &out :
         {dir / "file" / "sub", fs::path("/proc/hire_test_out"), fs::path("/sys/hire_test_out")})
    {
        checkRefused(run("hire_explore", explore(out)), out.string());
        BOOST_TEST(!fs::exists(out));
    }
    BOOST_TEST(entries(dir) == 1u);
}

BOOST_AUTO_TEST_CASE(an_empty_out_is_refused_by_every_tool)
{
    // Short missions: before the fix the first two ran one into the current folder.
    checkRefused(run("hire_explore", "--world corridor --time-limit 5 --out ''"), "--out");
    checkRefused(run("hire_benchmark", "--worlds corridor --runs 1 --time-limit 5 --out ''"),
                 "--out");
    checkRefused(run("hire_roadmap_benchmark", "--out ''"), "--out");
}

BOOST_AUTO_TEST_CASE(a_start_the_planner_cannot_use_is_refused)
{
    const fs::path out = scratch("start_below_floor") / "out";
    const Outcome o = run("hire_explore", explore(out, "--start 5,0,-0.5"));
    checkRefused(o, "--start");
    BOOST_TEST(o.err.find("below the lowest height") != std::string::npos, o.err);
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(a_config_that_is_a_folder_is_refused)
{
    const fs::path dir = scratch("config_folder");
    fs::create_directory(dir / "run.yaml");
    checkRefused(
        run("hire_explore", explore(dir / "out", "--config " + (dir / "run.yaml").string())),
        "run.yaml");
    BOOST_TEST(!fs::exists(dir / "out"));
}

namespace
{
    /// hire_explore --config with text in the file name: refused, the message holding named.
    void checkConfigRefused(const std::string &name, const std::string &text,
                            const std::string &named)
    {
        const fs::path file = scratch("config") / name;
        write(file, text);
        checkRefused(run("hire_explore", "--print-config --config " + file.string()),
                     name + ": " + named);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(duplicated_config_keys_and_sections_are_refused)
{
    checkConfigRefused("keys.yaml", "run:\n  seed: 3\n  seed: 4\n",
                       "duplicate key run.seed (line 3)");
    checkConfigRefused("sections.yaml", "run: {seed: 3}\nmap: {resolution: 0.2}\nrun: {seed: 5}\n",
                       "duplicate key run (line 3)");
}

BOOST_AUTO_TEST_CASE(a_config_key_that_is_not_a_name_is_refused)
{
    checkConfigRefused("run.yaml", "[1]: 2\n", "a key of the document is not a plain name");
    checkConfigRefused("nested.yaml", "run:\n  {a: 1}: 2\n", "a key of run is not a plain name");
}

BOOST_AUTO_TEST_CASE(a_folder_as_a_world_or_map_file_is_refused_by_every_tool)
{
    const fs::path dir = scratch("world_folder");
    const std::string bt = (dir / "x.bt").string();
    fs::create_directory(bt);
    checkRefused(run("hire_explore", explore(dir / "out", "", bt)), bt);
    checkRefused(run("hire_world", bt), bt);
    checkRefused(run("hire_roadmap_benchmark", "--map " + bt + " --out " + (dir / "out").string()),
                 bt);
    BOOST_TEST(!fs::exists(dir / "out"));
}

BOOST_AUTO_TEST_CASE(a_world_too_large_for_memory_is_refused_at_once)
{
    const fs::path dir = scratch("huge_world");
    write(dir / "km.yaml",
          "bounds: {min: [0, 0, 0], max: [1000, 1000, 2.5]}\nfloor: true\n"
          "start: {position: [5, 5, 1], yaw: 0}\n"
          "boxes:\n  - {name: b, center: [500, 500, 1], size: [1, 1, 2]}\n");
    const std::string world = (dir / "km.yaml").string();
    const auto t0 = std::chrono::steady_clock::now();
    checkRefused(run("hire_explore", explore(dir / "out", "", world)), "map.max_grid_voxels");
    checkRefused(run("hire_world", world), "--max-grid-voxels");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    BOOST_TEST(seconds < 10.0);  // not bad_alloc after minutes
    BOOST_TEST(!fs::exists(dir / "out"));
}

BOOST_AUTO_TEST_CASE(command_line_conversion_errors_exit_2)
{
    // Out of an int's range for the first two; the others' seeds are 64-bit.
    const std::vector<std::pair<std::string, std::string>> numbers{
        {"hire_explore", "--seed 99999999999"},
        {"hire_benchmark --out x", "--runs 99999999999"},
        {"hire_world corridor", "--seed abc"},
        {"hire_roadmap_benchmark --out x", "--seed 1.5"}};
    for (const auto &[tool, option] : numbers)
    {
        const std::string name = option.substr(0, option.find(' '));
        checkRefused(run(tool, name + " abc"), name);
        checkRefused(run(tool, option), name);
    }
    // A negative seed into an unsigned one wrapped round (hire_world), or was refused only
    // after the exploration that builds the map (hire_roadmap_benchmark's planner seed).
    for (const auto &[tool, option] : std::vector<std::pair<std::string, std::string>>{
             {"hire_world corridor", "--seed -1"},
             {"hire_roadmap_benchmark --out x", "--seed -1"},
             {"hire_roadmap_benchmark --out x", "--world-seed -1"}})
        checkRefused(run(tool, option), option.substr(0, option.find(' ')));
    BOOST_TEST(!fs::exists("x"));
    BOOST_TEST(run("hire_explore", "--help").code == 0);
}

BOOST_AUTO_TEST_CASE(the_benchmark_checks_every_world_before_the_first_episode)
{
    const fs::path dir = scratch("benchmark_missing_world");
    const std::string missing = (dir / "missing.world").string();
    const Outcome o = run("hire_benchmark", "--worlds corridor," + missing +
                                                " --planners hire --runs 1 --time-limit 5 --out " +
                                                (dir / "out").string());
    checkRefused(o, missing);
    BOOST_TEST(!fs::exists(dir / "out"));
}

namespace
{
    /// The pids of the live processes whose parent is parent (/proc/<pid>/stat, field 4).
    std::vector<pid_t> childrenOf(pid_t parent)
    {
        std::vector<pid_t> kids;
        for (const auto &entry : fs::directory_iterator("/proc"))
        {
            const std::string name = entry.path().filename().string();
            if (name.find_first_not_of("0123456789") != std::string::npos)
                continue;
            std::ifstream stat(entry.path() / "stat");
            std::string line;
            std::getline(stat, line);
            const auto close = line.rfind(')');  // the command may hold spaces
            char state = 0;
            int ppid = 0;
            if (close != std::string::npos &&
                std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) == 2 &&
                ppid == parent && state != 'Z')
                kids.push_back(pid_t(std::stoi(name)));
        }
        return kids;
    }

    /// True while pid is a hire_explore (not a process that reused the pid).
    bool episodeAlive(pid_t pid)
    {
        std::ifstream cmdline("/proc/" + std::to_string(pid) + "/cmdline");
        std::string argv0;
        std::getline(cmdline, argv0, '\0');
        return argv0.find("hire_explore") != std::string::npos;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(sigterm_to_the_benchmark_stops_its_episodes)
{
    const fs::path dir = scratch("benchmark_sigterm");
    const std::string tool = (kDemos / "hire_benchmark").string(), out = (dir / "out").string();
    const pid_t bench = fork();
    BOOST_REQUIRE(bench >= 0);
    if (bench == 0)
    {
        freopen("/dev/null", "w", stdout);
        execl(tool.c_str(), tool.c_str(), "--worlds", "corridor", "--planners", "hire,tour",
              "--runs", "1", "--jobs", "2", "--time-limit", "1000", "--out", out.c_str(), nullptr);
        _exit(127);
    }
    std::vector<pid_t> episodes;
    for (int k = 0; k < 100 && episodes.size() < 2; ++k)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        episodes = childrenOf(bench);
    }
    BOOST_REQUIRE_MESSAGE(episodes.size() == 2u, "the benchmark started no two episodes");
    kill(bench, SIGTERM);
    int status = 0;
    waitpid(bench, &status, 0);
    BOOST_TEST((WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM));
    bool left = false;
    for (int k = 0; k < 30; ++k)
    {
        left = false;
        for (const pid_t p : episodes)
            left = left || episodeAlive(p);
        if (!left)
            break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    BOOST_TEST(!left, "hire_explore children outlived the benchmark");
    for (const pid_t p : episodes)
        if (episodeAlive(p))
            kill(p, SIGKILL);  // before the fix they run on for 1000 simulated s
}
