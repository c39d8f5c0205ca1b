#include "hire/episode/BenchmarkSweep.h"

#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "hire/core/FileAccess.h"
#include "hire/core/Fnv1a.h"
#include "hire/core/Types.h"
#include "hire/episode/Episode.h"
#include "hire/episode/PlannerVariant.h"

namespace fs = std::filesystem;

namespace hire::episode
{
    namespace
    {
        std::string readFile(const fs::path &p)
        {
            std::ifstream in(p);
            std::stringstream ss;
            ss << in.rdbuf();
            return ss.str();
        }

        /// The settings that make two runs of one episode comparable; a base configuration by
        /// its path and its contents' FNV-1a hash (an edited file makes other episodes).
        nlohmann::json settingsJson(const SweepParams &params)
        {
            nlohmann::json j = {
                {"time_limit_s", params.timeLimit},
                {"planner_budget_s", params.plannerBudget ? nlohmann::json(*params.plannerBudget)
                                                          : nlohmann::json(nullptr)},
                {"memory_limit_mb", params.limits.memoryMb}};
            if (!params.configFile.empty())
            {
                Fnv1a hash;
                hash.mixBytes(readFile(params.configFile));
                char hex[17];
                std::snprintf(hex, sizeof hex, "%016llx",
                              static_cast<unsigned long long>(hash.value()));
                j["config_file"] = params.configFile;
                j["config_fnv1a"] = hex;
            }
            return j;
        }

        /// The 1-minute load average (/proc/loadavg), -1 when unreadable: an episode that hits a
        /// wall-clock safety net (summary budget_hits) depends on load, so it is part of the
        /// record.
        double loadAverage()
        {
            std::ifstream in("/proc/loadavg");
            double load = -1.0;
            if (!(in >> load))
                return -1.0;
            return load;
        }

        /// The explore binary's build identity (hire_explore --build-info); null when it gives
        /// none (a binary without the option), and then only folders without build.json match.
        nlohmann::json exploreBuild(const std::string &exploreBinary)
        {
            const fs::path out = fs::temp_directory_path() /
                                 ("hire_build_info_" + std::to_string(::getpid()) + ".json");
            const ProcessResult r = runProcess({exploreBinary, "--build-info"}, out.string());
            nlohmann::json j = nlohmann::json::parse(readFile(out), nullptr, false);
            std::error_code ec;
            fs::remove(out, ec);
            return r.exitCode == 0 && r.signal == 0 && j.is_object() ? j : nlohmann::json();
        }

        /// The JSON object in file, null when it is missing or not an object.
        nlohmann::json readJsonObject(const fs::path &file)
        {
            if (!fs::exists(file))
                return nlohmann::json();
            nlohmann::json j = nlohmann::json::parse(readFile(file), nullptr, false);
            return j.is_object() ? j : nlohmann::json();
        }

        /// A JSON value as a message shows it: strings bare, the rest as JSON.
        std::string shown(const nlohmann::json &v)
        {
            return v.is_string() ? v.get<std::string>() : v.dump();
        }

        /// "key a != b" for the first key whose values differ in two JSON objects (a's keys
        /// first, then those only b has; a missing key is null); whole values when either is
        /// not an object; "" when equal.
        std::string firstDifference(const nlohmann::json &a, const nlohmann::json &b)
        {
            if (a == b)
                return "";
            if (!a.is_object() || !b.is_object())
                return shown(a) + " != " + shown(b);
            const auto at = [](const nlohmann::json &j, const std::string &key)
            { return j.contains(key) ? j.at(key) : nlohmann::json(); };
            for (const auto &[key, value] : a.items())
                if (value != at(b, key))
                    return key + " " + shown(value) + " != " + shown(at(b, key));
            for (const auto &[key, value] : b.items())
                if (!a.contains(key))
                    return key + " null != " + shown(value);
            return "";
        }

        /// Whether dir holds a successful run of episode with these settings by this build;
        /// refusal says why a finished run there is not (another build or other settings).
        struct Reuse
        {
            bool ok{false};
            std::string refusal;
        };
        Reuse reusable(const fs::path &dir, const EpisodeSpec &e, const nlohmann::json &settings,
                       const nlohmann::json &build)
        {
            const nlohmann::json run = readJsonObject(dir / "run.json");
            if (run.is_null() || !fs::exists(dir / "summary.json") ||
                run.value("exit_code", -1) != 0 || run.value("signal", -1) != 0 ||
                run.value("world", "") != e.world || run.value("planner", "") != e.planner ||
                run.value("seed", -1) != e.seed)
                return {};
            const nlohmann::json used = run.value("settings", nlohmann::json());
            if (used != settings)
                return {false, "settings " + used.dump() + " != " + settings.dump()};
            const std::string why = firstDifference(readJsonObject(dir / "build.json"), build);
            return why.empty() ? Reuse{true, ""} : Reuse{false, "build " + why};
        }

        void writeRunJson(const fs::path &dir, const EpisodeSpec &e, const SweepParams &params,
                          const nlohmann::json &settings, const std::vector<std::string> &command,
                          const ProcessResult &r, std::time_t started, double loadAtStart)
        {
            nlohmann::json j;
            j["world"] = e.world;
            j["world_tag"] = e.worldTag;
            j["planner"] = e.planner;
            j["seed"] = e.seed;
            j["settings"] = settings;
            j["exit_code"] = r.exitCode;
            j["signal"] = r.signal;
            j["result"] = r.describe();
            j["wall_time_s"] = r.wallTimeS;
            j["max_rss_mb"] = r.maxRssMb;
            j["started_unix"] = double(started);
            j["parallel_jobs"] = params.jobs;
            j["load_average_at_start"] = loadAtStart;
            j["host"] = hostName();
            j["cpu"] = cpuDescription();
            j["command"] = command;
            writeFileChecked((dir / "run.json").string(),
                             [&](std::ostream &out) { out << j.dump(2) << "\n"; });
        }
    }  // namespace

    std::string EpisodeSpec::relativeDir() const
    {
        return "episodes/" + worldTag + "/" + PlannerVariant::parse(planner).tag() + "/seed_" +
               std::to_string(seed);
    }

    Shard Shard::parse(const std::string &text)
    {
        Shard s;
        char tail = 0;
        if (std::sscanf(text.c_str(), "%d/%d%c", &s.index, &s.count, &tail) != 2)
            throw InvalidInput("shard must be I/N with 0 <= I < N (got '" + text + "')");
        s.validate();
        return s;
    }

    void Shard::validate() const
    {
        if (count < 1 || count > 100000 || index < 0 || index >= count)
            throw InvalidInput("shard I/N needs 1 <= N <= 100000 and 0 <= I < N (got " +
                               std::to_string(index) + "/" + std::to_string(count) + ")");
    }

    void SweepParams::validate() const
    {
        if (worlds.empty())
            throw InvalidInput("the sweep needs at least one world");
        if (planners.empty())
            throw InvalidInput("the sweep needs at least one planner");
        std::set<std::string> seen;
        for (const std::string &p : planners)
            if (!seen.insert(PlannerVariant::parse(p).tag()).second)
                throw InvalidInput("planner '" + p +
                                   "' listed twice (or two variants share a folder)");
        requireInRange(runs, 1, 100000, "runs per planner and world");
        requireInRange(firstSeed, 1, 1000000, "first seed");
        requireInRange(timeLimit, 1e-3, 1e6, "time limit (simulated s)");
        if (plannerBudget)
            requireInRange(*plannerBudget, 1e-3, 60, "planner budget (s)");
        requireInRange(jobs, 1, 1024, "parallel jobs");
        shard.validate();
        limits.validate();
    }

    std::string worldTag(const std::string &world)
    {
        if (world.empty())
            throw InvalidInput("empty world name");
        std::string tag = fs::path(world).stem().string();
        if (tag.empty())
            tag = world;
        for (char &c : tag)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
                c = '_';
        return tag;
    }

    std::vector<EpisodeSpec> enumerateEpisodes(const SweepParams &params)
    {
        params.validate();
        std::map<std::string, std::string> tags;
        std::vector<EpisodeSpec> all;
        for (const std::string &w : params.worlds)
        {
            const std::string tag = worldTag(w);
            const auto [it, fresh] = tags.emplace(tag, w);
            if (!fresh)
                throw InvalidInput("worlds '" + it->second + "' and '" + w +
                                   "' have the same tag '" + tag + "'");
            for (int seed = params.firstSeed; seed < params.firstSeed + params.runs; ++seed)
                for (const std::string &p : params.planners)
                    all.push_back({w, tag, p, seed, all.size()});
        }
        return all;
    }

    std::vector<EpisodeSpec> shardEpisodes(const std::vector<EpisodeSpec> &all, const Shard &shard)
    {
        shard.validate();
        std::vector<EpisodeSpec> mine;
        for (std::size_t k = 0; k < all.size(); ++k)
            if (shard.contains(k))
                mine.push_back(all[k]);
        return mine;
    }

    std::vector<EpisodeSpec> selectedEpisodes(const SweepParams &params)
    {
        const std::vector<EpisodeSpec> all = enumerateEpisodes(params);
        if (!params.episode)
            return shardEpisodes(all, params.shard);
        if (*params.episode >= all.size())
            throw InvalidInput("--episode " + std::to_string(*params.episode) +
                               ": the sweep has episodes 0.." + std::to_string(all.size() - 1));
        return {all[*params.episode]};
    }

    std::vector<std::string> exploreCommand(const std::string &exploreBinary,
                                            const SweepParams &params, const EpisodeSpec &e,
                                            const std::string &dir)
    {
        auto num = [](double v)
        {
            std::ostringstream os;
            os.precision(17);
            os << v;
            return os.str();
        };
        std::vector<std::string> cmd{exploreBinary,
                                     "--world",
                                     e.world,
                                     "--planner",
                                     e.planner,
                                     "--seed",
                                     std::to_string(e.seed),
                                     "--out",
                                     dir,
                                     "--time-limit",
                                     num(params.timeLimit),
                                     "--quiet"};
        if (params.plannerBudget)
        {
            cmd.push_back("--planner-budget");
            cmd.push_back(num(*params.plannerBudget));
        }
        if (!params.configFile.empty())
        {
            cmd.push_back("--config");
            cmd.push_back(params.configFile);
        }
        for (const std::string &dir : params.modelPaths)
        {
            cmd.push_back("--model-path");
            cmd.push_back(dir);
        }
        return cmd;
    }

    namespace
    {
        /// One sweep's episodes: those reused, then the others run params.jobs at a time as
        /// hire_explore children, each recorded in its run.json and reported as it ends.
        class SweepRunner
        {
        public:
            SweepRunner(const SweepParams &params, const std::string &exploreBinary,
                        const std::string &outDir, const SweepCallback &onEpisode)
                : params_(params),
                  binary_(exploreBinary),
                  outDir_(outDir),
                  onEpisode_(onEpisode),
                  build_(exploreBuild(exploreBinary)),
                  settings_(settingsJson(params))
            {
            }

            SweepOutcome run(const std::vector<EpisodeSpec> &episodes)
            {
                const auto wall0 = std::chrono::steady_clock::now();
                progress_.total = episodes.size();
                for (const EpisodeSpec &e : episodes)
                    reuseOrQueue(e);
                // A sweep stopped by SIGINT or SIGTERM stops its episodes too (Interrupted).
                ProcessPool pool(true);
                while (!queue_.empty() || !running_.empty())
                {
                    while (!queue_.empty() && int(running_.size()) < params_.jobs)
                        start(pool);
                    const auto [pid, result] = pool.waitAny();
                    finish(pid, result);
                }
                pool.throwIfInterrupted();
                outcome_.wallTimeS =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
                return outcome_;
            }

        private:
            struct Running
            {
                EpisodeSpec episode;
                std::vector<std::string> command;
                std::time_t started;
                double load;
            };

            fs::path folder(const EpisodeSpec &e) const
            {
                return fs::path(outDir_) / e.relativeDir();
            }

            void reuseOrQueue(const EpisodeSpec &e)
            {
                const Reuse reuse =
                    params_.rerun ? Reuse{} : reusable(folder(e), e, settings_, build_);
                if (!reuse.refusal.empty())
                    outcome_.refused.push_back(e.relativeDir() + ": " + reuse.refusal);
                if (!reuse.ok)
                {
                    queue_.push_back(e);
                    return;
                }
                ++outcome_.reused;
                ++progress_.reused;
                report(e, ProcessResult{0, 0, 0.0, 0.0}, true);
            }

            void start(ProcessPool &pool)
            {
                const EpisodeSpec e = queue_.front();
                queue_.pop_front();
                const fs::path dir = folder(e);
                fs::create_directories(dir);
                // A stale result must never survive a failed rerun.
                for (const char *stale : {"run.json", "summary.json", "progress.csv"})
                    fs::remove(dir / stale);
                const std::vector<std::string> cmd =
                    exploreCommand(binary_, params_, e, dir.string());
                const pid_t pid = pool.start(cmd, (dir / "hire_explore.out").string(),
                                             (dir / "hire_explore.err").string(), params_.limits);
                running_.emplace(pid, Running{e, cmd, std::time(nullptr), loadAverage()});
            }

            void finish(pid_t pid, const ProcessResult &result)
            {
                const auto it = running_.find(pid);
                const Running done = it->second;
                running_.erase(it);
                writeRunJson(folder(done.episode), done.episode, params_, settings_, done.command,
                             result, done.started, done.load);
                ++outcome_.run;
                wallSum_ += result.wallTimeS;
                if (!result.ok())
                {
                    ++outcome_.failed;
                    ++progress_.failed;
                }
                report(done.episode, result, false);
            }

            /// The progress after an episode, with the mean wall time of those run and the time
            /// left at that rate over the lanes still busy.
            void report(const EpisodeSpec &e, const ProcessResult &r, bool reused)
            {
                ++progress_.done;
                const std::size_t remaining = progress_.total - progress_.done;
                progress_.meanWallS = outcome_.run > 0 ? wallSum_ / double(outcome_.run) : 0.0;
                const std::size_t lanes = std::max<std::size_t>(
                    1, std::min<std::size_t>(std::size_t(params_.jobs), remaining));
                progress_.etaS = progress_.meanWallS * double(remaining) / double(lanes);
                if (onEpisode_)
                    onEpisode_(progress_, e, r, reused);
            }

            const SweepParams &params_;
            const std::string &binary_, &outDir_;
            const SweepCallback &onEpisode_;
            const nlohmann::json build_, settings_;
            SweepOutcome outcome_;
            SweepProgress progress_;
            double wallSum_{0.0};
            std::deque<EpisodeSpec> queue_;
            std::map<pid_t, Running> running_;
        };
    }  // namespace

    SweepOutcome runSweep(const SweepParams &params, const std::string &exploreBinary,
                          const std::string &outDir, const SweepCallback &onEpisode)
    {
        const std::vector<EpisodeSpec> mine = selectedEpisodes(params);
        if (!isExecutable(exploreBinary))
            throw InvalidInput("hire_explore binary '" + exploreBinary + "' is not executable");
        return SweepRunner(params, exploreBinary, outDir, onEpisode).run(mine);
    }

    std::string episodeDifference(const std::string &a, const std::string &b)
    {
        const fs::path pa(a), pb(b);
        // The episode and its settings from run.json, not its machine, time or command.
        const auto episodeOf = [](const nlohmann::json &run)
        {
            nlohmann::json j = nlohmann::json::object();
            for (const char *key : {"world", "planner", "seed", "settings", "exit_code", "signal"})
                j[key] = run.is_object() ? run.value(key, nlohmann::json()) : nullptr;
            return j;
        };
        std::string why = firstDifference(episodeOf(readJsonObject(pa / "run.json")),
                                          episodeOf(readJsonObject(pb / "run.json")));
        if (!why.empty())
            return "run.json " + why;
        why = firstDifference(readJsonObject(pa / "build.json"), readJsonObject(pb / "build.json"));
        if (!why.empty())
            return "build.json " + why;
        nlohmann::json sa = readJsonObject(pa / "summary.json"),
                       sb = readJsonObject(pb / "summary.json");
        if (!sa.is_object() || !sb.is_object())
            return sa == sb ? "" : "summary.json missing or unreadable";
        for (const std::string &key : machineFields())
        {
            sa.erase(key);
            sb.erase(key);
        }
        why = firstDifference(sa, sb);
        return why.empty() ? "" : "summary.json " + why;
    }

    std::size_t mergeEpisodeFolders(const std::vector<std::string> &sources,
                                    const std::string &outDir)
    {
        const fs::path dest = fs::weakly_canonical(fs::path(outDir));
        std::size_t copied = 0;
        for (const std::string &src : sources)
        {
            const fs::path root = fs::weakly_canonical(fs::path(src));
            if (!fs::is_directory(root / "episodes"))
                throw InvalidInput("merge source '" + src + "' has no episodes/ folder");
            if (root == dest)
                continue;
            for (const auto &entry : fs::recursive_directory_iterator(root / "episodes"))
            {
                if (!entry.is_regular_file() || entry.path().filename() != "run.json")
                    continue;
                const fs::path folder = entry.path().parent_path();
                const fs::path target = dest / fs::relative(folder, root);
                if (fs::exists(target / "run.json"))
                {
                    const std::string why = episodeDifference(target, folder);
                    if (why.empty())
                        continue;  // the same episode, run twice: one copy is kept
                    throw InvalidInput("episode " + fs::relative(folder, root).string() +
                                       " is in several sources with different results (" + src +
                                       "): " + why);
                }
                fs::create_directories(target);
                fs::copy(folder, target,
                         fs::copy_options::recursive | fs::copy_options::overwrite_existing);
                ++copied;
            }
        }
        return copied;
    }
}  // namespace hire::episode
