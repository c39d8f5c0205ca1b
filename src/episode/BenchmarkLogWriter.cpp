// The OMPL benchmark log text (Benchmark::saveResultsToStream layout, OMPL 1.5).
#include <algorithm>
#include <ostream>
#include <set>
#include <sstream>

#include "hire/core/Types.h"
#include "hire/episode/BenchmarkLog.h"

namespace hire::episode
{
    namespace
    {
        void requireSafe(const std::string &value, const char *forbidden, const std::string &what)
        {
            if (value.find('\n') != std::string::npos ||
                (forbidden != nullptr && value.find(forbidden) != std::string::npos))
                throw InvalidInput(what + " '" + value + "' would break the OMPL log format");
        }

        void requireTyped(const std::string &nameAndType, const std::string &what)
        {
            const auto space = nameAndType.rfind(' ');
            if (space == std::string::npos || space == 0 || space + 1 == nameAndType.size())
                throw InvalidInput(what + " '" + nameAndType + "' must be '<name> <SQL type>'");
            requireSafe(nameAndType, nullptr, what);
        }

        void writeBlockText(std::ostream &out, const std::string &text, const std::string &what)
        {
            std::istringstream lines(text);
            std::string line;
            while (std::getline(lines, line))
                if (line.rfind("|>>>", 0) == 0)
                    throw InvalidInput(what + " has a line starting with |>>>");
            out << "<<<|\n" << text;
            if (!text.empty() && text.back() != '\n')
                out << '\n';
            out << "|>>>\n";
        }

        /// Everything before the planner blocks: version, experiment, properties, host, date,
        /// setup, CPU, seed, limits and enums.
        void writeHeader(std::ostream &out, const ExperimentLog &log)
        {
            requireSafe(log.version, nullptr, "version line");
            if (log.name.empty() || log.name.find_first_of(" \t\n") != std::string::npos)
                throw InvalidInput("experiment name '" + log.name + "' must be one word");
            if (log.host.empty() || log.host.find_first_of(" \t\n") != std::string::npos)
                throw InvalidInput("host '" + log.host + "' must be one word");
            out << log.version << "\n";
            out << "Experiment " << log.name << "\n";
            out << log.properties.size() << " experiment properties\n";
            for (const auto &[key, value] : log.properties)
            {
                requireTyped(key, "experiment property");
                requireSafe(value, " = ", "experiment property value");
                out << key << " = " << value << "\n";
            }
            out << "Running on " << log.host << "\n";
            requireSafe(log.date, nullptr, "date");
            out << "Starting at " << log.date << "\n";
            writeBlockText(out, log.setup, "setup text");
            writeBlockText(out, log.cpuInfo, "CPU information");
            requireSafe(log.seed, " ", "seed");
            out << log.seed << " is the random seed\n";
            out << formatLogReal(log.timeLimit) << " seconds per run\n";
            out << formatLogReal(log.memoryLimit) << " MB per run\n";
            out << log.runCount << " runs per planner\n";
            out << formatLogReal(log.totalTime) << " seconds spent to collect the data\n";
            out << log.enums.size() << (log.enums.size() == 1 ? " enum type\n" : " enum types\n");
            for (const auto &[name, values] : log.enums)
            {
                out << name;
                for (const std::string &v : values)
                {
                    requireSafe(v, "|", "enum value");
                    out << '|' << v;
                }
                out << "\n";
            }
        }

        /// A block's run properties (the sorted union over its runs) and one row per run.
        void writeRuns(std::ostream &out, const LogPlannerBlock &p)
        {
            std::set<std::string> names;
            for (const auto &run : p.runs)
                for (const auto &kv : run)
                {
                    requireTyped(kv.first, "run property");
                    requireSafe(kv.second, "; ", "run property value");
                    names.insert(kv.first);
                }
            out << names.size() << " properties for each run\n";
            for (const std::string &n : names)
                out << n << "\n";
            out << p.runs.size() << " runs\n";
            for (const auto &run : p.runs)
            {
                for (const std::string &n : names)
                {
                    const auto it = run.find(n);
                    if (it != run.end())
                        out << it->second;
                    out << "; ";
                }
                out << "\n";
            }
        }

        /// A block's progress properties and one line of samples per run (none when empty).
        void writeProgress(std::ostream &out, const LogPlannerBlock &p)
        {
            if (p.progress.empty())
                return;
            if (p.progress.size() != p.runs.size())
                throw InvalidInput("planner " + p.name + ": progress rows for " +
                                   std::to_string(p.progress.size()) + " runs, " +
                                   std::to_string(p.runs.size()) + " runs");
            out << p.progressProperties.size() << " progress properties for each run\n";
            for (const std::string &n : p.progressProperties)
            {
                requireTyped(n, "progress property");
                out << n << "\n";
            }
            out << p.progress.size() << " runs\n";
            for (const auto &run : p.progress)
            {
                for (const auto &sample : run)
                {
                    if (sample.size() != p.progressProperties.size())
                        throw InvalidInput("planner " + p.name +
                                           ": progress sample of the wrong width");
                    for (const std::string &v : sample)
                    {
                        if (v.find_first_of(",;\n") != std::string::npos)
                            throw InvalidInput("progress value '" + v + "' has , or ;");
                        out << v << ',';
                    }
                    out << ';';
                }
                out << "\n";
            }
        }
    }  // namespace

    void writeOmplLog(std::ostream &out, const ExperimentLog &log)
    {
        writeHeader(out, log);
        out << log.planners.size() << " planners\n";
        for (const LogPlannerBlock &p : log.planners)
        {
            requireSafe(p.name, nullptr, "planner name");
            out << p.name << "\n";
            std::vector<std::pair<std::string, std::string>> common = p.common;
            std::sort(common.begin(), common.end());
            out << common.size() << " common properties\n";
            for (const auto &[key, value] : common)
            {
                requireSafe(key + value, nullptr, "common property");
                out << key << " = " << value << "\n";
            }
            writeRuns(out, p);
            writeProgress(out, p);
            out << ".\n";
        }
    }
}  // namespace hire::episode
