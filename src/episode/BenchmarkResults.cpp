#include "hire/episode/BenchmarkResults.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "hire/core/Types.h"

namespace fs = std::filesystem;

namespace hire::episode
{
    ProcessResult runOmplStatistics(const std::vector<std::string> &logs,
                                    const std::string &database, const ResultsParams &params)
    {
        if (logs.empty())
            throw InvalidInput("no log files for ompl_benchmark_statistics");
        std::error_code ec;
        fs::remove(database, ec);
        std::vector<std::string> cmd{params.python, params.statisticsScript};
        cmd.insert(cmd.end(), logs.begin(), logs.end());
        cmd.push_back("-d");
        cmd.push_back(database);
        const std::string console = database + ".txt";
        return runProcess(cmd, console, console);
    }

    bool havePlotting(const ResultsParams &params)
    {
        if (!isExecutable(params.python))
            return false;
        return runProcess({params.python, "-c", "import matplotlib, numpy"}, "/dev/null",
                          "/dev/null")
            .ok();
    }

    ResultsOutcome buildResults(const std::string &outDir, const ResultsParams &params)
    {
        params.log.validate();
        const std::vector<EpisodeRecord> episodes = collectEpisodes(outDir);
        if (episodes.empty())
            throw InvalidInput("no episode folders under " + outDir + "/episodes");
        std::map<std::string, std::vector<EpisodeRecord>> byWorld;
        for (const EpisodeRecord &e : episodes)
            byWorld[e.spec.worldTag].push_back(e);

        ResultsOutcome outcome;
        for (const auto &[tag, list] : byWorld)
        {
            const ExperimentLog log = buildWorldLog(list, params.log);
            const std::string path = (fs::path(outDir) / (tag + ".log")).string();
            std::ofstream out(path);
            if (!out)
                throw InvalidInput("cannot write " + path);
            writeOmplLog(out, log);
            outcome.logs.push_back(path);
        }

        const std::string db = (fs::path(outDir) / "results.db").string();
        if (!fs::exists(params.statisticsScript) || !isExecutable(params.python))
            outcome.messages.push_back("skipped results.db: " + params.statisticsScript + " or " +
                                       params.python + " is missing (Debian package ompl-demos)");
        else
        {
            const ProcessResult r = runOmplStatistics(outcome.logs, db, params);
            if (r.ok())
                outcome.database = db;
            else
                outcome.messages.push_back("ompl_benchmark_statistics failed (" + r.describe() +
                                           "), see " + db + ".txt");
        }

        if (params.plotScript.empty() || !fs::exists(params.plotScript))
            outcome.messages.push_back("skipped plots and report.md: plot_benchmark.py not found");
        else if (!havePlotting(params))
            outcome.messages.push_back("skipped plots and report.md: " + params.python +
                                       " cannot import matplotlib and numpy");
        else
        {
            const std::string console = (fs::path(outDir) / "plot_benchmark.txt").string();
            const ProcessResult r =
                runProcess({params.python, params.plotScript, outDir, "--solved-coverage",
                            std::to_string(params.log.solvedCoverage)},
                           console, console);
            outcome.plotted = r.ok();
            if (!r.ok())
                outcome.messages.push_back("plot_benchmark.py failed (" + r.describe() + "), see " +
                                           console);
        }
        return outcome;
    }

    std::string findPlotScript(const std::string &executable)
    {
        const char *env = std::getenv("HIRE_PLOT_SCRIPT");
        if (env != nullptr && fs::exists(env))
            return env;
        const fs::path dir = fs::path(executable).parent_path();
        // Next to the tool, or installed: <prefix>/bin/<tool> and
        // <prefix>/share/hire/scripts/plot_benchmark.py (cmake/HireInstall.cmake).
        for (const fs::path &p : {dir / "plot_benchmark.py",
                                  dir / ".." / "share" / "hire" / "scripts" / "plot_benchmark.py"})
            if (fs::exists(p))
                return fs::weakly_canonical(p).string();
        // Build tree: <build>/demos/<tool>; the cache names the source directory.
        std::ifstream cache(dir / ".." / "CMakeCache.txt");
        const std::string key = "hire_SOURCE_DIR:STATIC=";
        std::string line;
        while (std::getline(cache, line))
            if (line.rfind(key, 0) == 0)
            {
                const fs::path p =
                    fs::path(line.substr(key.size())) / "scripts" / "plot_benchmark.py";
                if (fs::exists(p))
                    return p.string();
            }
        return "";
    }
}  // namespace hire::episode
