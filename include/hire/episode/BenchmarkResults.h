#ifndef HIRE_EPISODE_BENCHMARK_RESULTS_H
#define HIRE_EPISODE_BENCHMARK_RESULTS_H

#include <string>
#include <vector>

#include "hire/episode/BenchmarkLog.h"

namespace hire::episode
{
    /// Where the tools that turn logs into a database, plots and a report live.
    struct ResultsParams
    {
        LogParams log;
        /// OMPL's log parser (Debian package ompl-demos); skipped with a message when absent.
        std::string statisticsScript{"/usr/bin/ompl_benchmark_statistics"};
        /// Interpreter for both scripts: Debian's python3 carries matplotlib (the python3 first
        /// on PATH may not).
        std::string python{"/usr/bin/python3"};
        /// scripts/plot_benchmark.py; "" = skip plots and report with a message.
        std::string plotScript;
    };

    struct ResultsOutcome
    {
        std::vector<std::string> logs;      ///< DIR/<world-tag>.log written
        std::string database;               ///< DIR/results.db, "" when not built
        bool plotted{false};                ///< plots and report.md written
        std::vector<std::string> messages;  ///< what was skipped or failed, and why
    };

    /// Runs ompl_benchmark_statistics on logs into database (replacing it). Returns how the
    /// script ended; its console output goes to database + ".txt".
    ProcessResult runOmplStatistics(const std::vector<std::string> &logs,
                                    const std::string &database, const ResultsParams &params);

    /// True when params.python can import matplotlib.
    bool havePlotting(const ResultsParams &params);

    /**
     * (Re)builds everything from the episode folders of outDir (README): one OMPL log per
     * world (buildWorldLog, DIR/<world-tag>.log), DIR/results.db through
     * ompl_benchmark_statistics, and the exploration-rate plots and DIR/report.md through
     * plot_benchmark.py. Missing tools are skipped with a message; a tool that fails is reported
     * in messages. Throws InvalidInput when there is no episode or an episode folder is malformed.
     */
    ResultsOutcome buildResults(const std::string &outDir, const ResultsParams &params);

    /// scripts/plot_benchmark.py for a tool installed or built from this source tree:
    /// $HIRE_PLOT_SCRIPT, <exe dir>/plot_benchmark.py, the installed
    /// <exe dir>/../share/hire/scripts/plot_benchmark.py, or the source tree named in the build
    /// tree's CMakeCache.txt; "" if none exists.
    std::string findPlotScript(const std::string &executable);
}  // namespace hire::episode

#endif
