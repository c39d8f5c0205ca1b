// The run's YAML configuration file: sections of declared parameters, reading, writing, reference.
#include "hire/episode/ConfigFile.h"

#include <ompl/base/SpaceInformation.h>
#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hire/core/FileAccess.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/planners/PlannerParams.h"
#include "hire/sim/YamlDocument.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

namespace hire::episode
{
    const ParamTable<EpisodeConfig> &EpisodeConfig::table()
    {
        using C = EpisodeConfig;
        using R = ParamRange;
        std::vector<std::pair<std::string, std::string>> planners;
        for (const auto &n : planners::explorationPlannerNames())
            planners.emplace_back(n, n);
        ParamEntry<C> start;
        start.key = "start";
        start.field = "start";
        start.doc = "take-off position x, y, z (m); null: the world's own start";
        start.kind = ParamKind::Vec3;
        start.range = R::closed(-1e6, 1e6);
        start.get = [](const C &c)
        {
            return c.start ? formatNumber(c.start->x()) + ", " + formatNumber(c.start->y()) + ", " +
                                 formatNumber(c.start->z())
                           : std::string();
        };
        start.set = [](C &c, const std::string &text, const std::string &what)
        {
            if (text.empty() || text == "null" || text == "~")
            {
                c.start.reset();
                return;
            }
            struct Holder
            {
                Vec3 v;
            } h;
            ParamTable<Holder>()
                .vec3("start", &Holder::v, R::closed(-1e6, 1e6), "start", "")
                .entries()[0]
                .set(h, text, what);
            c.start = h.v;
        };
        start.check = [](const C &c, const std::string &what)
        {
            if (c.start)
                requireFinite(*c.start, what);
        };
        static const ParamTable<C> t =
            ParamTable<C>()
                .text("world", &C::world, "world",
                      "built-in world (corridor, office, maze), SDF .world, OctoMap .bt or YAML "
                      "world file")
                .choice("planner", &C::planner, planners, "planner", "exploration planner")
                .integer("seed", &C::seed, R::closed(0, 2147483647.0), "seed",
                         "random seed of the world generator and the planner")
                .custom(start)
                .real("time_limit", &C::timeLimit, R::closed(1e-3, 1e6), "time limit (s)",
                      "simulated mission time limit (s)")
                .real("control_period", &C::controlPeriod, R::openClosed(0, 1),
                      "control period (s)", "exploration loop period (s), at least simulator.dt")
                .real("progress_period", &C::progressPeriod, R::closed(0.1, 600),
                      "progress period (s)", "coverage sampling period (s)")
                .real("picture_every", &C::pictureEvery, R::closed(0, 1e6), "picture period (s)",
                      "picture period (simulated s); 0: only at the end")
                .real("video_every", &C::videoEvery, R::closed(0, 1e6), "video frame period (s)",
                      "video frame period (simulated s); 0: no video")
                .real("video_fps", &C::videoFps, R::closed(1, 120), "video frame rate",
                      "frames per second of exploration.avi")
                .text("out", &C::outDir, "out", "output directory; empty: write nothing")
                .flag("pictures", &C::pictures, "pictures", "write pictures")
                .flag("reference_tour", &C::referenceTour, "reference tour",
                      "compute the known-map reference tour (summary.json reference_length_m, "
                      "efficiency)")
                .flag("roadmap_graphml", &C::roadmapGraphml, "roadmap GraphML",
                      "write roadmap.graphml, the planner's final PlannerData as GraphML")
                .real("replay_every", &C::replayEvery, R::closed(0, 600), "replay frame period (s)",
                      "replay.json frame period (simulated s) for the browser replay "
                      "(scripts/view); 0: no replay");
        return t;
    }

    namespace
    {
        using C = EpisodeConfig;

        std::vector<ConfigSection> makeSections()
        {
            std::vector<ConfigSection> s;
            s.push_back({"run", "what to run and where to write", C::table()});
            s.push_back({"map", "the occupancy map (bounds come from the world)",
                         ParamTable<C>()
                             .include(MapParams::table(), &C::map)
                             .include(ParamTable<MapParams>().include(SensorModel::table(),
                                                                      &MapParams::sensor),
                                      &C::map)});
            s.push_back(
                {"robot", "the robot's collision box and how unknown space is treated",
                 ParamTable<C>()
                     .include(validity::CollisionBox::table(), &C::robot)
                     .choice("unknown_space", &C::unknown,
                             {{"occupied", UnknownPolicy::Occupied}, {"free", UnknownPolicy::Free}},
                             "unknown", "unknown voxels block (occupied) or not (free)")
                     .real("floor_clearance", &C::floorClearance, ParamRange::closed(0, 5),
                           "floorClearance",
                           "planned states keep the robot box this far above the floor (m)")});
            s.push_back({"sensor", "the simulated depth camera",
                         ParamTable<C>().include(
                             ParamTable<sim::SimulatorParams>().include(
                                 sim::DepthCameraParams::table(), &sim::SimulatorParams::camera),
                             &C::simulator)});
            s.push_back({"detector", "the simulated people detector",
                         ParamTable<C>().include(ParamTable<sim::SimulatorParams>().include(
                                                     sim::PeopleDetectorParams::table(),
                                                     &sim::SimulatorParams::detector),
                                                 &C::simulator)});
            s.push_back(
                {"uav", "the simulated UAV's limits and tracking gains",
                 ParamTable<C>().include(ParamTable<sim::SimulatorParams>().include(
                                             sim::UavParams::table(), &sim::SimulatorParams::uav),
                                         &C::simulator)});
            s.push_back({"simulator", "the simulation loop and collision accounting",
                         ParamTable<C>()
                             .include(sim::SimulatorParams::table(), &C::simulator)
                             .include(ParamTable<sim::SimulatorParams>().include(
                                          sim::CollisionMonitorParams::table(),
                                          &sim::SimulatorParams::monitor),
                                      &C::simulator)});
            s.push_back({"world", "loading the world and placing the start",
                         ParamTable<C>().include(sim::WorldOptions::table(), &C::worldOptions)});
            using E = exploration::ExplorerParams;
            s.push_back({"explorer", "the exploration loop",
                         ParamTable<C>().include(E::table(), &C::explorer)});
            // max_vel / max_acc are overwritten by explorer.max_velocity / max_acceleration.
            s.push_back({"trajectory", "the B-spline optimiser (limits: explorer section)",
                         ParamTable<C>().include(
                             ParamTable<E>().include(trajectory::OptimizerParams::table(),
                                                     &E::optimizer, "", {"max_vel", "max_acc"}),
                             &C::explorer)});
            s.push_back(
                {"people", "the dynamic module: people tracks and the hard check",
                 ParamTable<C>().include(
                     ParamTable<E>().include(exploration::PeopleTrackerParams::table(), &E::people),
                     &C::explorer)});
            s.push_back({"enclosed", "the enclosed-unknown filter",
                         ParamTable<C>().include(
                             ParamTable<E>().include(exploration::EnclosedUnknownParams::table(),
                                                     &E::enclosed),
                             &C::explorer)});
            return s;
        }

        /// An allocated planner, to read and check the OMPL parameters it declares.
        struct ProbePlanner
        {
            std::shared_ptr<OccupancyMap> map;
            ompl::base::SpaceInformationPtr si;
            ompl::base::PlannerPtr planner;
            std::map<std::string, std::string> defaults;

            ProbePlanner(const std::string &name, int seed)
            {
                MapParams mp;
                mp.bounds = Box3(Vec3(-1, -1, 0), Vec3(1, 1, 1));
                mp.distanceField = false;
                map = std::make_shared<OccupancyMap>(mp);
                si = std::make_shared<ompl::base::SpaceInformation>(
                    std::make_shared<spaces::PositionYawStateSpace>(mp.bounds));
                validity::installOctomapValidity(si, map);
                si->setup();
                planner = planners::makeExplorationPlanner(name, si, map, seed);
                planner->params().getParams(defaults);
            }

            ompl::base::ParamSet &params() { return planner->params(); }
        };

        /// What the planner declares of a parameter: every planner of this library declares
        /// ParamTable rows (planners::DescribedParam); another OMPL parameter reads as a number
        /// in its range suggestion.
        const planners::DescribedParam *described(const ompl::base::GenericParam &p)
        {
            return dynamic_cast<const planners::DescribedParam *>(&p);
        }

        bool isBoolParam(const ompl::base::GenericParam &p)
        {
            const auto *d = described(p);
            return d != nullptr ? d->kind() == ParamKind::Bool : p.getRangeSuggestion() == "0,1";
        }

        /// The accepted values ("[lo, hi]", "an integer in [lo, hi]", "true or false").
        std::string rangeText(const ompl::base::GenericParam &p)
        {
            if (const auto *d = described(p))
                return d->allowed();
            const std::string r = p.getRangeSuggestion();
            const auto a = r.find(':'), b = r.rfind(':');
            if (a == std::string::npos || a == b)
                return r;
            return "[" + r.substr(0, a) + ", " + r.substr(b + 1) + "]";
        }

        std::string docText(const ompl::base::GenericParam &p)
        {
            const auto *d = described(p);
            return d != nullptr ? d->doc() : "OMPL parameter";
        }

        /// Sets one planner parameter from YAML text, refusing bad text naming planner.key.
        void setPlannerParam(ProbePlanner &probe, const std::string &key, std::string text,
                             const std::string &where)
        {
            const std::string what = where + "planner." + key;
            if (key == "seed")
                throw InvalidInput(what + " is not a planner-section key: the seed is run.seed");
            if (!probe.params().hasParam(key))
            {
                std::string known;
                for (const auto &[name, value] : probe.defaults)
                    if (name != "seed")
                        known += (known.empty() ? "" : ", ") + name;
                throw InvalidInput("unknown key " + what + " (planner " + probe.planner->getName() +
                                   " declares: " + known + ")");
            }
            const ompl::base::GenericParam &p = *probe.params().getParam(key);
            const std::string allowed = rangeText(p);
            const auto *d = described(p);
            const bool integer = d != nullptr && d->kind() == ParamKind::Integer;
            if (isBoolParam(p))
            {
                if (text == "true" || text == "false")
                    text = text == "true" ? "1" : "0";
                else if (text != "0" && text != "1")
                    throw InvalidInput(what + " must be " + allowed + ", got '" + text + "'");
            }
            else
            {
                double v;
                if (!param_detail::parseNumber(text, v) ||
                    (integer && text.find_first_of(".eE") != std::string::npos))
                    throw InvalidInput(what + " must be " + (integer ? "" : "a number in ") +
                                       allowed + ", got '" + text + "'");
            }
            if (!probe.params().setParam(key, text))
                throw InvalidInput(what + " must be " + (integer ? "" : "in ") + allowed +
                                   " (and agree with the other planner parameters), got " + text);
        }

        /// A probe of cfg's planner with cfg's planner overrides applied (a refused one named
        /// after `where`).
        ProbePlanner probeOf(const EpisodeConfig &cfg, const std::string &where)
        {
            ProbePlanner probe(cfg.planner, cfg.seed);
            for (const auto &[key, value] : cfg.plannerParams)
                setPlannerParam(probe, key, value, where);
            return probe;
        }

        std::string plannerValueText(const ompl::base::GenericParam &p)
        {
            const std::string v = p.getValue();
            if (isBoolParam(p))
                return v == "1" || v == "true" ? "true" : "false";
            double x;
            return param_detail::parseNumber(v, x) ? formatNumber(x) : v;
        }

        /// YAML text of an entry's value.
        std::string yamlValue(const ParamEntry<C> &e, const C &cfg)
        {
            const std::string v = e.get(cfg);
            if (e.kind == ParamKind::Vec3)
                return v.empty() ? "null" : "[" + v + "]";
            if (e.kind == ParamKind::Text)
                return nlohmann::json(v).dump();
            return v;
        }

        /// The node as the text ParamEntry::set reads: scalars as they are, sequences of three
        /// scalars as "x, y, z", null as "". Throws naming what for other shapes.
        std::string nodeText(const YAML::Node &node, ParamKind kind, const std::string &what,
                             const std::string &allowed)
        {
            if (node.IsNull())
            {
                if (kind == ParamKind::Vec3 || kind == ParamKind::Text)
                    return "";
                throw InvalidInput(what + " must be " + allowed + ", got null");
            }
            if (kind == ParamKind::Vec3 && node.IsSequence())
            {
                std::string s;
                for (std::size_t i = 0; i < node.size(); ++i)
                {
                    if (!node[i].IsScalar())
                        throw InvalidInput(what + " must be " + allowed + ", got a nested value");
                    s += (i == 0 ? "" : ", ") + node[i].Scalar();
                }
                return s.empty() ? "[]" : s;
            }
            if (!node.IsScalar() || kind == ParamKind::Vec3)
                throw InvalidInput(what + " must be " + allowed + ", got a " +
                                   (node.IsSequence() ? "list"
                                    : node.IsMap()    ? "map"
                                                      : "value"));
            return node.Scalar();
        }
    }  // namespace

    const std::vector<ConfigSection> &configSections()
    {
        static const std::vector<ConfigSection> sections = makeSections();
        return sections;
    }

    std::vector<PlannerParam> plannerParams(const EpisodeConfig &cfg)
    {
        ProbePlanner probe = probeOf(cfg, "");
        std::vector<PlannerParam> out;
        std::vector<std::string> names;
        probe.params().getParamNames(names);
        std::sort(names.begin(), names.end());
        for (const std::string &n : names)
            if (n != "seed")
            {
                const ompl::base::GenericParam &p = *probe.params().getParam(n);
                out.push_back({n, plannerValueText(p), rangeText(p), docText(p), isBoolParam(p)});
            }
        return out;
    }

    namespace
    {
        const ConfigSection &findSection(const std::string &name, const std::string &where)
        {
            std::string known = "planner";
            for (const ConfigSection &s : configSections())
            {
                if (s.name == name)
                    return s;
                known += ", " + s.name;
            }
            throw InvalidInput(where + "unknown section " + name + " (sections: " + known + ")");
        }

        /// One section's keys onto cfg, each checked against the section's table.
        void applySection(const ConfigSection &section, const YAML::Node &node,
                          const std::string &where, EpisodeConfig &cfg)
        {
            if (node.IsNull())
                return;
            if (!node.IsMap())
                throw InvalidInput(where + "section " + section.name + " must be a map of keys");
            for (const auto &kv : node)
            {
                const std::string key = kv.first.as<std::string>();
                const std::string what = where + section.name + "." + key;
                const ParamEntry<C> *e = section.table.find(key);
                if (e == nullptr)
                {
                    std::string keys;
                    for (const auto &k : section.table.entries())
                        keys += (keys.empty() ? "" : ", ") + k.key;
                    throw InvalidInput("unknown key " + what + " (" + section.name +
                                       " keys: " + keys + ")");
                }
                e->set(cfg, nodeText(kv.second, e->kind, what, e->allowed()), what);
            }
        }

        /// The planner section: each key set on a probe of cfg's planner (refused ones named),
        /// kept as an override unless it equals the planner's default.
        void applyPlannerSection(const YAML::Node &node, const std::string &where,
                                 EpisodeConfig &cfg)
        {
            if (!node || node.IsNull())
                return;
            if (!node.IsMap())
                throw InvalidInput(where + "section planner must be a map of keys");
            ProbePlanner probe = probeOf(cfg, where);
            for (const auto &kv : node)
            {
                const std::string key = kv.first.as<std::string>();
                const std::string what = where + "planner." + key;
                const std::string text =
                    nodeText(kv.second, ParamKind::Real, what, "a number or true / false");
                setPlannerParam(probe, key, text, where);
                auto &pp = cfg.plannerParams;
                pp.erase(std::remove_if(pp.begin(), pp.end(),
                                        [&](const auto &p) { return p.first == key; }),
                         pp.end());
                if (probe.params().getParam(key)->getValue() != probe.defaults[key])
                    pp.emplace_back(key, text);
            }
        }
    }  // namespace

    EpisodeConfig applyConfigYaml(const std::string &yaml, const EpisodeConfig &base,
                                  const std::string &source)
    {
        const std::string where = source + ": ";
        const YAML::Node root = sim::loadYamlDocument(yaml, source);
        EpisodeConfig cfg = base;
        if (root.IsNull())
            return cfg;
        if (!root.IsMap())
            throw InvalidInput(where + "a configuration is a map of sections");
        // The planner section last: its keys belong to the planner the run section names.
        YAML::Node plannerNode;
        for (const auto &sectionKv : root)
        {
            const std::string name = sectionKv.first.as<std::string>();
            if (name == "planner")
                plannerNode = sectionKv.second;
            else
                applySection(findSection(name, where), sectionKv.second, where, cfg);
        }
        applyPlannerSection(plannerNode, where, cfg);
        try
        {
            cfg.validate();
        }
        catch (const InvalidInput &e)
        {
            throw InvalidInput(where + e.what());
        }
        return cfg;
    }

    EpisodeConfig loadConfigFile(const std::string &path, const EpisodeConfig &base)
    {
        return applyConfigYaml(readFileText(path, "configuration file"), base, path);
    }

    std::string configToYaml(const EpisodeConfig &cfg)
    {
        std::ostringstream out;
        out << "# HIRE run configuration (hire_explore --config FILE); each key: value  # allowed "
               "values, meaning\n";
        auto line = [&](const std::string &key, const std::string &value,
                        const std::string &allowed, const std::string &doc)
        { out << "  " << key << ": " << value << "  # " << allowed << "; " << doc << "\n"; };
        bool plannerDone = false;
        for (const ConfigSection &s : configSections())
        {
            out << "\n" << s.name << ":  # " << s.doc << "\n";
            for (const auto &e : s.table.entries())
                line(e.key, yamlValue(e, cfg), e.allowed(), e.doc);
            if (!plannerDone)
            {
                plannerDone = true;
                out << "\nplanner:  # OMPL parameters of run.planner (" << cfg.planner
                    << "); its seed is run.seed\n";
                for (const PlannerParam &p : plannerParams(cfg))
                    line(p.name, p.value, p.range, p.doc);
            }
        }
        return out.str();
    }

    std::string configMarkdown(const EpisodeConfig &cfg)
    {
        std::ostringstream out;
        auto header = [&](const std::string &name, const std::string &doc)
        {
            out << "\n`" << name << "`: " << doc << "\n\n"
                << "| key | default | range | meaning |\n| --- | --- | --- | --- |\n";
        };
        auto row = [&](const std::string &key, const std::string &value, const std::string &allowed,
                       const std::string &doc)
        { out << "| `" << key << "` | " << value << " | " << allowed << " | " << doc << " |\n"; };
        bool plannerDone = false;
        for (const ConfigSection &s : configSections())
        {
            header(s.name, s.doc);
            for (const auto &e : s.table.entries())
            {
                std::string v = yamlValue(e, cfg);
                row(e.key, v == "\"\"" ? "\"\"" : v, e.allowed(), e.doc);
            }
            if (!plannerDone)
            {
                plannerDone = true;
                header("planner", "OMPL parameters of the planner `" + cfg.planner +
                                      "` (`ompl::base::ParamSet`; other planners declare "
                                      "their own; the seed is `run.seed`)");
                for (const PlannerParam &p : plannerParams(cfg))
                    row(p.name, p.value, p.range, p.doc);
            }
        }
        return out.str();
    }
}  // namespace hire::episode
