// Reading the episode folders that hire_benchmark's sweep leaves (run.json, summary.json,
// progress.csv) back into EpisodeRecords for the logs.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "hire/core/Types.h"
#include "hire/episode/BenchmarkLog.h"

namespace fs = std::filesystem;

namespace hire::episode
{
    namespace
    {
        nlohmann::json readJson(const fs::path &p)
        {
            std::ifstream in(p);
            if (!in)
                throw InvalidInput("cannot read " + p.string());
            const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
            if (j.is_discarded() || !j.is_object())
                throw InvalidInput(p.string() + " is not a JSON object");
            return j;
        }

        std::vector<ProgressSample> readProgress(const fs::path &p)
        {
            std::ifstream in(p);
            std::string line;
            if (!std::getline(in, line) ||
                line != "time_s,coverage,explored_volume_m3,trajectory_length_m")
                throw InvalidInput(p.string() +
                                   ": header must be "
                                   "time_s,coverage,explored_volume_m3,"
                                   "trajectory_length_m");
            std::vector<ProgressSample> out;
            int lineNo = 1;
            while (std::getline(in, line))
            {
                ++lineNo;
                if (line.empty())
                    continue;
                ProgressSample s;
                char c1 = 0, c2 = 0, c3 = 0;
                std::istringstream ls(line);
                ls >> s.time >> c1 >> s.coverage >> c2 >> s.exploredVolume >> c3 >>
                    s.trajectoryLength;
                if (!ls || c1 != ',' || c2 != ',' || c3 != ',' || !(ls >> std::ws).eof() ||
                    !std::isfinite(s.time) || !std::isfinite(s.coverage) ||
                    (!out.empty() && s.time < out.back().time))
                    throw InvalidInput(p.string() + ":" + std::to_string(lineNo) +
                                       ": expected 4 numbers, time not decreasing");
                out.push_back(s);
            }
            return out;
        }
    }  // namespace

    EpisodeRecord readEpisodeFolder(const std::string &dir)
    {
        const fs::path folder(dir);
        const fs::path runFile = folder / "run.json";
        if (!fs::exists(runFile))
            throw InvalidInput(runFile.string() + " is missing (not an episode folder)");
        const nlohmann::json run = readJson(runFile);
        EpisodeRecord e;
        e.folder = dir;
        try
        {
            e.spec.world = run.at("world").get<std::string>();
            e.spec.worldTag = run.at("world_tag").get<std::string>();
            e.spec.planner = run.at("planner").get<std::string>();
            e.spec.seed = run.at("seed").get<int>();
            e.settings = run.at("settings");
            e.process.exitCode = run.at("exit_code").get<int>();
            e.process.signal = run.at("signal").get<int>();
            e.process.wallTimeS = run.at("wall_time_s").get<double>();
            e.process.maxRssMb = run.at("max_rss_mb").get<double>();
            e.startedUnix = run.at("started_unix").get<double>();
            e.host = run.value("host", "");
            e.cpu = run.value("cpu", "");
            e.command = run.value("command", std::vector<std::string>{});
        }
        catch (const nlohmann::json::exception &ex)
        {
            throw InvalidInput(runFile.string() + ": " + ex.what());
        }
        if (!e.settings.is_object())
            throw InvalidInput(runFile.string() + ": settings must be an object");
        const fs::path summary = folder / "summary.json";
        if (fs::exists(summary))
        {
            nlohmann::json s = readJson(summary);
            for (const char *key : {"completed", "coverage", "exploration_time_s"})
                if (!s.contains(key))
                    throw InvalidInput(summary.string() + " lacks '" + key + "'");
            if (!s["completed"].is_boolean() || !s["coverage"].is_number() ||
                !s["exploration_time_s"].is_number())
                throw InvalidInput(summary.string() +
                                   ": completed must be boolean, coverage and "
                                   "exploration_time_s numbers");
            e.summary = std::move(s);
        }
        const fs::path progress = folder / "progress.csv";
        if (fs::exists(progress))
            e.progress = readProgress(progress);
        return e;
    }

    std::vector<EpisodeRecord> collectEpisodes(const std::string &outDir)
    {
        const fs::path root = fs::path(outDir) / "episodes";
        std::vector<EpisodeRecord> out;
        if (!fs::is_directory(root))
            return out;
        for (const auto &entry : fs::recursive_directory_iterator(root))
            if (entry.is_regular_file() && entry.path().filename() == "run.json")
                out.push_back(readEpisodeFolder(entry.path().parent_path().string()));
        std::sort(out.begin(), out.end(),
                  [](const EpisodeRecord &a, const EpisodeRecord &b)
                  {
                      return std::tie(a.spec.worldTag, a.spec.planner, a.spec.seed) <
                             std::tie(b.spec.worldTag, b.spec.planner, b.spec.seed);
                  });
        return out;
    }
}  // namespace hire::episode
