#include "hire/episode/BenchmarkLog.h"

#include <ompl/config.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>

#include "hire/core/Types.h"

namespace hire::episode
{
    namespace
    {
        std::string sanitize(const std::string &key)
        {
            std::string s = key;
            for (char &c : s)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
                    c = '_';
            return s;
        }

        void flattenInto(const nlohmann::json &v, const std::string &key, LogRunProperties &out)
        {
            switch (v.type())
            {
                case nlohmann::json::value_t::object:
                    for (const auto &item : v.items())
                        flattenInto(
                            item.value(),
                            key.empty() ? sanitize(item.key()) : key + "_" + sanitize(item.key()),
                            out);
                    break;
                case nlohmann::json::value_t::array:
                    for (std::size_t i = 0; i < v.size(); ++i)
                        flattenInto(v[i], key + "_" + std::to_string(i), out);
                    break;
                case nlohmann::json::value_t::boolean:
                    out[key + " BOOLEAN"] = v.get<bool>() ? "1" : "0";
                    break;
                case nlohmann::json::value_t::number_integer:
                case nlohmann::json::value_t::number_unsigned:
                    out[key + " INTEGER"] = v.dump();
                    break;
                case nlohmann::json::value_t::number_float:
                    out[key + " REAL"] = formatLogReal(v.get<double>());
                    break;
                case nlohmann::json::value_t::null:
                    out[key + " REAL"] = "";
                    break;
                default:  // strings and binary: names, notes
                    break;
            }
        }

        int typeRank(const std::string &type)
        {
            return type == "BOOLEAN" ? 0 : type == "INTEGER" ? 1 : 2;
        }

        std::pair<std::string, std::string> splitKey(const std::string &key)
        {
            const auto space = key.rfind(' ');
            return {key.substr(0, space), key.substr(space + 1)};
        }

        /// One type per property name over all runs of the log (a column of the runs table has
        /// one type; OMPL's parser adds it once): BOOLEAN < INTEGER < REAL.
        void unifyTypes(std::vector<LogPlannerBlock> &blocks)
        {
            std::map<std::string, std::string> typeOf;
            for (const auto &b : blocks)
                for (const auto &run : b.runs)
                    for (const auto &kv : run)
                    {
                        const auto [name, type] = splitKey(kv.first);
                        if (kv.second.empty())
                            continue;  // a null must not decide the type of its column
                        auto it = typeOf.find(name);
                        if (it == typeOf.end())
                            typeOf[name] = type;
                        else if (typeRank(type) > typeRank(it->second))
                            it->second = type;
                    }
            for (auto &b : blocks)
                for (auto &run : b.runs)
                {
                    LogRunProperties fixed;
                    for (const auto &kv : run)
                    {
                        const std::string name = splitKey(kv.first).first;
                        const auto it = typeOf.find(name);
                        fixed[name + " " + (it == typeOf.end() ? "REAL" : it->second)] = kv.second;
                    }
                    run = std::move(fixed);
                }
        }

        std::string settingText(const nlohmann::json &settings, const char *key)
        {
            const nlohmann::json v = settings.value(key, nlohmann::json(nullptr));
            return v.is_number() ? formatLogReal(v.get<double>()) : std::string("default");
        }
    }  // namespace

    std::string formatLogReal(double v)
    {
        if (std::isnan(v))
            return "nan";
        if (std::isinf(v))
            return "inf";
        std::ostringstream os;
        os << std::setprecision(12) << v;
        return os.str();
    }

    void LogParams::validate() const
    {
        requireInRange(solvedCoverage, 0.0, 1.0, "solved coverage threshold");
    }

    LogRunProperties flattenSummary(const nlohmann::json &summary)
    {
        if (!summary.is_object())
            throw InvalidInput("summary must be a JSON object");
        LogRunProperties out;
        flattenInto(summary, "", out);
        return out;
    }

    ompl::base::PlannerStatus::StatusType episodeStatus(const EpisodeRecord &e,
                                                        const LogParams &params)
    {
        using S = ompl::base::PlannerStatus;
        if (e.crashed())
            return S::CRASH;
        const bool completed = e.summary->value("completed", false);
        if (!completed)
            return S::TIMEOUT;
        // Of what the robot could map, where the summary says (a real-sensor map's free space
        // includes rays of free voxels no camera can look along).
        const double coverage =
            e.summary->value("coverage_viewable", e.summary->value("coverage", 0.0));
        return coverage >= params.solvedCoverage ? S::EXACT_SOLUTION : S::APPROXIMATE_SOLUTION;
    }

    namespace
    {
        /// The episodes of one world log, by planner (in order of first appearance), with what
        /// the log's header sums over them.
        struct WorldEpisodes
        {
            std::vector<std::string> plannerOrder;
            std::map<std::string, std::vector<const EpisodeRecord *>> byPlanner;
            std::set<std::string> hosts, cpus;
            double started{0.0}, totalWallTime{0.0};
            int minSeed{0}, crashed{0};
        };

        /// Groups episodes by planner; throws InvalidInput if they are of several worlds or ran
        /// with different settings.
        WorldEpisodes groupEpisodes(const std::vector<EpisodeRecord> &episodes)
        {
            const EpisodeRecord &first = episodes.front();
            WorldEpisodes w;
            w.started = first.startedUnix;
            w.minSeed = first.spec.seed;
            for (const EpisodeRecord &e : episodes)
            {
                if (e.spec.worldTag != first.spec.worldTag || e.spec.world != first.spec.world)
                    throw InvalidInput("episodes of several worlds in one log: " + first.folder +
                                       " and " + e.folder);
                if (e.settings != first.settings)
                    throw InvalidInput("episodes " + first.folder + " and " + e.folder +
                                       " ran with different settings (" + first.settings.dump() +
                                       " vs " + e.settings.dump() + "); rerun or remove one");
                if (w.byPlanner.find(e.spec.planner) == w.byPlanner.end())
                    w.plannerOrder.push_back(e.spec.planner);
                w.byPlanner[e.spec.planner].push_back(&e);
                w.hosts.insert(e.host.empty() ? "UNKNOWN" : e.host);
                if (!e.cpu.empty())
                    w.cpus.insert(e.cpu);
                w.started = std::min(w.started, e.startedUnix);
                w.totalWallTime += e.process.wallTimeS;
                w.minSeed = std::min(w.minSeed, e.spec.seed);
                w.crashed += e.crashed();
            }
            return w;
        }

        /// The log's header: version, host, date, limits, properties and the status enum.
        void fillHeader(ExperimentLog &log, const EpisodeRecord &first, const WorldEpisodes &w,
                        std::size_t episodeCount, const LogParams &params)
        {
            // Debian's ompl/config.h leaves OMPL_VERSION empty; the numeric macros are reliable.
            log.version = "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                          std::to_string(OMPL_MINOR_VERSION) + "." +
                          std::to_string(OMPL_PATCH_VERSION);
            log.name = "hire-exploration-" + first.spec.worldTag;
            for (const std::string &h : w.hosts)
                log.host += (log.host.empty() ? "" : ",") + h;
            const std::time_t t0 = std::time_t(w.started);
            std::ostringstream date;
            date << std::put_time(std::localtime(&t0), "%F %T");
            log.date = date.str();
            for (const std::string &c : w.cpus)
                log.cpuInfo += c + "\n";
            log.seed = std::to_string(w.minSeed);
            log.timeLimit = first.settings.value("time_limit_s", 0.0);
            log.memoryLimit = first.settings.value("memory_limit_mb", 0.0);
            log.totalTime = w.totalWallTime;
            log.properties = {{"world VARCHAR(1024)", first.spec.world},
                              {"world_tag VARCHAR(256)", first.spec.worldTag},
                              {"solved_coverage REAL", formatLogReal(params.solvedCoverage)},
                              {"episodes INTEGER", std::to_string(episodeCount)},
                              {"crashed_episodes INTEGER", std::to_string(w.crashed)}};
            std::vector<std::string> statusNames;
            for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
                statusNames.push_back(
                    ompl::base::PlannerStatus(ompl::base::PlannerStatus::StatusType(i)).asString());
            log.enums = {{"status", statusNames}};
        }

        /// The log's setup text: what a run, its time, its status and its properties mean.
        std::string setupText(const EpisodeRecord &first,
                              const std::vector<std::string> &plannerOrder, const LogParams &params)
        {
            std::ostringstream setup;
            setup << "HIRE exploration benchmark (hire_benchmark): one run = one hire_explore "
                     "episode.\n"
                  << "world: " << first.spec.world << " (tag " << first.spec.worldTag << ")\n"
                  << "planners:";
            for (const std::string &p : plannerOrder)
                setup << ' ' << p;
            setup << "\nseeds: world generator and planner seed of each run (run property seed)\n"
                  << "time = exploration_time_s, the simulated mission time (s); wall-clock cost "
                     "is wall_time_s and planner_time_ms_*\n"
                  << "solved = planner declared exploration complete and coverage >= "
                  << formatLogReal(params.solvedCoverage) << "\n"
                  << "status: Exact solution = solved; Approximate solution = complete below the "
                     "coverage threshold; Timeout = time limit reached first; Crash = hire_explore "
                     "failed (exit_code, exit_signal)\n"
                  << "memory = peak resident memory of the episode process (MiB)\n"
                  << "progress: coverage, explored_volume_m3, trajectory_length_m over simulated "
                     "time\n"
                  << "settings: " << first.settings.dump() << "\n"
                  << "example command:";
            for (const std::string &a : first.command)
                setup << ' ' << a;
            setup << "\n";
            return setup.str();
        }

        /// One run's properties: the flattened summary, then the log's own columns over it.
        LogRunProperties runProperties(const EpisodeRecord &e, const LogParams &params)
        {
            LogRunProperties run;
            if (e.summary)
                run = flattenSummary(*e.summary);
            const auto status = episodeStatus(e, params);
            const auto [time, solved] =
                e.crashed() ? std::pair<std::string, bool>{"", false}
                            : std::pair<std::string, bool>{
                                  formatLogReal(e.summary->value("exploration_time_s", NAN)),
                                  status == ompl::base::PlannerStatus::EXACT_SOLUTION};
            for (const char *own : {"time", "solved", "status", "memory", "seed", "exit_code",
                                    "exit_signal", "process_wall_time_s"})
                for (const char *type : {" REAL", " INTEGER", " BOOLEAN", " ENUM"})
                    run.erase(own + std::string(type));
            run["time REAL"] = time;
            run["solved BOOLEAN"] = solved ? "1" : "0";
            run["status ENUM"] = std::to_string(int(status));
            run["memory REAL"] = formatLogReal(e.process.maxRssMb);
            run["seed INTEGER"] = std::to_string(e.spec.seed);
            run["exit_code INTEGER"] = std::to_string(e.process.exitCode);
            run["exit_signal INTEGER"] = std::to_string(e.process.signal);
            run["process_wall_time_s REAL"] = formatLogReal(e.process.wallTimeS);
            return run;
        }

        /// One run's progress rows (coverage, explored volume, time, length).
        std::vector<std::vector<std::string>> progressRows(const EpisodeRecord &e)
        {
            std::vector<std::vector<std::string>> samples;
            for (std::size_t k = 0; k < e.progress.size(); ++k)
            {
                const ProgressSample &s = e.progress[k];
                // progress rows are keyed by (run, time): keep the last of equal times
                if (k + 1 < e.progress.size() && e.progress[k + 1].time == s.time)
                    continue;
                samples.push_back({formatLogReal(s.coverage), formatLogReal(s.exploredVolume),
                                   formatLogReal(s.time), formatLogReal(s.trajectoryLength)});
            }
            return samples;
        }

        /// Count maps list only non-zero keys: a run without one counted zero of it.
        void zeroFillCounts(ExperimentLog &log, const WorldEpisodes &w, const LogParams &params)
        {
            std::set<std::string> all;
            for (const auto &b : log.planners)
                for (const auto &run : b.runs)
                    for (const auto &kv : run)
                        all.insert(kv.first);
            for (auto &b : log.planners)
                for (std::size_t r = 0; r < b.runs.size(); ++r)
                    for (const std::string &key : all)
                        for (const std::string &prefix : params.zeroFilledPrefixes)
                            if (key.rfind(prefix, 0) == 0 && !b.runs[r].count(key) &&
                                !w.byPlanner.at(b.name)[r]->crashed())
                                b.runs[r][key] = "0";
        }
    }  // namespace

    ExperimentLog buildWorldLog(const std::vector<EpisodeRecord> &episodes, const LogParams &params)
    {
        params.validate();
        if (episodes.empty())
            throw InvalidInput("no episodes to log");
        const EpisodeRecord &first = episodes.front();
        const WorldEpisodes w = groupEpisodes(episodes);
        ExperimentLog log;
        fillHeader(log, first, w, episodes.size(), params);
        log.setup = setupText(first, w.plannerOrder, params);
        for (const std::string &name : w.plannerOrder)
        {
            LogPlannerBlock block;
            block.name = name;
            block.common = {{"planner", name},
                            {"time_limit_s", settingText(first.settings, "time_limit_s")},
                            {"planner_budget_s", settingText(first.settings, "planner_budget_s")},
                            {"memory_limit_mb", settingText(first.settings, "memory_limit_mb")},
                            {"solved_coverage", formatLogReal(params.solvedCoverage)}};
            block.progressProperties = {"coverage REAL", "explored_volume_m3 REAL", "time REAL",
                                        "trajectory_length_m REAL"};
            for (const EpisodeRecord *e : w.byPlanner.at(name))
            {
                block.runs.push_back(runProperties(*e, params));
                block.progress.push_back(progressRows(*e));
            }
            log.runCount = std::max(log.runCount, int(block.runs.size()));
            log.planners.push_back(std::move(block));
        }
        unifyTypes(log.planners);
        zeroFillCounts(log, w, params);
        return log;
    }
}  // namespace hire::episode
