// The project's YAML world file (docs/worlds.md). Every key is checked: a typo is an error that
// names it, so a world never silently loses an obstacle.

#include "hire/sim/YamlWorld.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "hire/core/FileAccess.h"
#include "hire/sim/YamlDocument.h"

namespace hire::sim
{
    namespace
    {
        using Keys = std::set<std::string>;

        /// Parsing context: the source name and the key path, for messages.
        struct Ctx
        {
            std::string where;
            [[noreturn]] void fail(const std::string &key, const std::string &problem) const
            {
                throw InvalidInput(where + ": " + key + ": " + problem);
            }
        };

        void checkKeys(const Ctx &c, const YAML::Node &n, const Keys &allowed,
                       const std::string &key)
        {
            if (!n.IsMap())
                c.fail(key, "must be a mapping");
            for (const auto &kv : n)
            {
                const std::string k = kv.first.as<std::string>();
                if (!allowed.count(k))
                    c.fail(key.empty() ? k : key + "." + k, "unknown key");
            }
        }

        double number(const Ctx &c, const YAML::Node &n, const std::string &key)
        {
            double v = 0.0;
            if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
                c.fail(key, "must be a finite number");
            return v;
        }

        double positive(const Ctx &c, const YAML::Node &n, const std::string &key)
        {
            const double v = number(c, n, key);
            if (!(v > 0.0))
                c.fail(key, "must be > 0");
            return v;
        }

        /// A sequence of 3 numbers, or of 2 when allowTwo (z is then NaN).
        Vec3 vec(const Ctx &c, const YAML::Node &n, const std::string &key, bool allowTwo = false)
        {
            if (!n.IsSequence() || !(n.size() == 3 || (allowTwo && n.size() == 2)))
                c.fail(key, allowTwo ? "must be [x, y] or [x, y, z]" : "must be [x, y, z]");
            Vec3 v(0, 0, std::numeric_limits<double>::quiet_NaN());
            for (std::size_t i = 0; i < n.size(); ++i)
                v[int(i)] = number(c, n[i], key + "[" + std::to_string(i) + "]");
            return v;
        }

        Vec3 positiveVec(const Ctx &c, const YAML::Node &n, const std::string &key)
        {
            const Vec3 v = vec(c, n, key);
            if (!(v.minCoeff() > 0.0))
                c.fail(key, "every component must be > 0");
            return v;
        }

        std::string text(const Ctx &c, const YAML::Node &n, const std::string &key)
        {
            if (!n.IsScalar() || n.Scalar().empty())
                c.fail(key, "must be a non-empty string");
            return n.Scalar();
        }

        OrientedBox box(const Ctx &c, const YAML::Node &n, const std::string &key, bool withName)
        {
            checkKeys(
                c, n,
                withName ? Keys{"name", "center", "size", "yaw"} : Keys{"center", "size", "yaw"},
                key);
            OrientedBox b;
            if (withName && n["name"])
                b.name = text(c, n["name"], key + ".name");
            if (!n["center"] || !n["size"])
                c.fail(key, "needs center and size");
            b.center = vec(c, n["center"], key + ".center");
            b.size = positiveVec(c, n["size"], key + ".size");
            const double yaw = n["yaw"] ? number(c, n["yaw"], key + ".yaw") : 0.0;
            b.rotation = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
            return b;
        }

        template <typename F>
        void forEach(const Ctx &c, const YAML::Node &root, const std::string &key, F f)
        {
            if (!root[key])
                return;
            const YAML::Node seq = root[key];
            if (!seq.IsSequence())
                c.fail(key, "must be a sequence");
            for (std::size_t i = 0; i < seq.size(); ++i)
                f(seq[i], key + "[" + std::to_string(i) + "]");
        }

        WorldEvent event(const Ctx &c, const YAML::Node &n, const std::string &key)
        {
            checkKeys(c, n, Keys{"time", "kind", "target", "box"}, key);
            WorldEvent e;
            if (!n["time"] || !n["kind"])
                c.fail(key, "needs time and kind");
            e.time = number(c, n["time"], key + ".time");
            if (e.time < 0.0)
                c.fail(key + ".time", "must be >= 0");
            const std::string kind = text(c, n["kind"], key + ".kind");
            if (kind == "move")
                e.kind = WorldEvent::Kind::Move;
            else if (kind == "add")
                e.kind = WorldEvent::Kind::Add;
            else if (kind == "remove")
                e.kind = WorldEvent::Kind::Remove;
            else
                c.fail(key + ".kind", "must be move, add or remove (got '" + kind + "')");
            const bool needsTarget = e.kind != WorldEvent::Kind::Add;
            const bool needsBox = e.kind != WorldEvent::Kind::Remove;
            if (needsTarget != bool(n["target"]))
                c.fail(key + ".target",
                       needsTarget ? "required for " + kind : "not allowed for add");
            if (needsBox != bool(n["box"]))
                c.fail(key + ".box", needsBox ? "required for " + kind : "not allowed for remove");
            if (needsTarget)
                e.target = text(c, n["target"], key + ".target");
            if (needsBox)
            {
                e.box = box(c, n["box"], key + ".box", e.kind == WorldEvent::Kind::Add);
                if (e.kind == WorldEvent::Kind::Add && e.box.name.empty())
                    c.fail(key + ".box.name", "required for add");
                if (e.kind == WorldEvent::Kind::Move)
                    e.box.name = e.target;
            }
            return e;
        }

        /// Sorts events by time and checks that every move/remove names a box existing then.
        void checkEvents(const Ctx &c, World &w)
        {
            std::stable_sort(w.events.begin(), w.events.end(),
                             [](const WorldEvent &a, const WorldEvent &b)
                             { return a.time < b.time; });
            std::multiset<std::string> names;
            for (const auto &b : w.boxes)
                names.insert(b.name);
            for (const auto &e : w.events)
            {
                if (e.kind == WorldEvent::Kind::Add)
                    names.insert(e.box.name);
                else if (!names.count(e.target))
                    c.fail("events", "event at t=" + std::to_string(e.time) +
                                         " targets unknown box '" + e.target + "'");
                else if (e.kind == WorldEvent::Kind::Remove)
                    names.erase(names.find(e.target));
            }
        }

        Box3 bounds(const Ctx &c, const YAML::Node &root)
        {
            if (!root["bounds"])
                c.fail("bounds", "required");
            checkKeys(c, root["bounds"], Keys{"min", "max"}, "bounds");
            if (!root["bounds"]["min"] || !root["bounds"]["max"])
                c.fail("bounds", "needs min and max");
            const Box3 b(vec(c, root["bounds"]["min"], "bounds.min"),
                         vec(c, root["bounds"]["max"], "bounds.max"));
            if (!(b.min().array() < b.max().array()).all())
                c.fail("bounds", "empty (min must be below max on every axis)");
            return b;
        }

        /// The start: the bounds' centre at the take-off height unless given (a missing or
        /// NaN z is the take-off height).
        void start(const Ctx &c, const YAML::Node &root, const WorldOptions &opt, World &w)
        {
            const Vec3 centre = w.bounds.center();
            w.start = Vec3(centre.x(), centre.y(), opt.takeoffHeight);
            if (!root["start"])
                return;
            checkKeys(c, root["start"], Keys{"position", "yaw"}, "start");
            if (!root["start"]["position"])
                c.fail("start.position", "required");
            w.start = vec(c, root["start"]["position"], "start.position", true);
            if (std::isnan(w.start.z()))
                w.start.z() = opt.takeoffHeight;
            if (root["start"]["yaw"])
                w.startYaw = number(c, root["start"]["yaw"], "start.yaw");
        }

        Cylinder cylinder(const Ctx &c, const YAML::Node &n, const std::string &k,
                          std::size_t index)
        {
            checkKeys(c, n, Keys{"name", "center", "radius", "height"}, k);
            if (!n["center"] || !n["radius"] || !n["height"])
                c.fail(k, "needs center, radius and height");
            Cylinder cyl;
            cyl.name =
                n["name"] ? text(c, n["name"], k + ".name") : "cylinder" + std::to_string(index);
            cyl.center = vec(c, n["center"], k + ".center");
            cyl.radius = positive(c, n["radius"], k + ".radius");
            cyl.height = positive(c, n["height"], k + ".height");
            return cyl;
        }

        Person person(const Ctx &c, const YAML::Node &n, const std::string &k, std::size_t index)
        {
            checkKeys(c, n, Keys{"name", "waypoints", "speed", "size"}, k);
            Person p;
            p.name = n["name"] ? text(c, n["name"], k + ".name") : "person" + std::to_string(index);
            if (!n["waypoints"] || !n["waypoints"].IsSequence() || n["waypoints"].size() == 0)
                c.fail(k + ".waypoints", "must be a non-empty sequence of [x, y, z]");
            for (std::size_t i = 0; i < n["waypoints"].size(); ++i)
                p.waypoints.push_back(
                    vec(c, n["waypoints"][i], k + ".waypoints[" + std::to_string(i) + "]"));
            if (n["speed"])
                p.speed = number(c, n["speed"], k + ".speed");
            if (p.speed < 0.0)
                c.fail(k + ".speed", "must be >= 0");
            if (n["size"])
                p.size = positiveVec(c, n["size"], k + ".size");
            return p;
        }
    }  // namespace

    World parseYamlWorld(const std::string &source, const std::string &where,
                         const WorldOptions &opt)
    {
        opt.validate();
        const Ctx c{where};
        const YAML::Node root = loadYamlDocument(source, where);
        if (!root.IsMap())
            throw InvalidInput(where + ": malformed world: the document must be a mapping");
        World w;
        try
        {
            checkKeys(
                c, root,
                Keys{"name", "bounds", "floor", "start", "boxes", "cylinders", "people", "events"},
                "");
            w.name = root["name"] ? text(c, root["name"], "name") : "";
            w.bounds = bounds(c, root);
            if (root["floor"] &&
                (!root["floor"].IsScalar() || !YAML::convert<bool>::decode(root["floor"], w.floor)))
                c.fail("floor", "must be true or false");
            start(c, root, opt, w);
            forEach(c, root, "boxes",
                    [&](const YAML::Node &n, const std::string &k)
                    {
                        w.boxes.push_back(box(c, n, k, true));
                        if (w.boxes.back().name.empty())
                            w.boxes.back().name = "box" + std::to_string(w.boxes.size() - 1);
                    });
            forEach(c, root, "cylinders",
                    [&](const YAML::Node &n, const std::string &k)
                    { w.cylinders.push_back(cylinder(c, n, k, w.cylinders.size())); });
            forEach(c, root, "people",
                    [&](const YAML::Node &n, const std::string &k)
                    { w.people.push_back(person(c, n, k, w.people.size())); });
            forEach(c, root, "events",
                    [&](const YAML::Node &n, const std::string &k)
                    { w.events.push_back(event(c, n, k)); });
            checkEvents(c, w);
        }
        catch (const YAML::Exception &e)
        {
            throw InvalidInput(where + ": malformed world: " + e.what());
        }
        requireNonEmpty(w, where);
        return w;
    }

    World loadYamlWorld(const std::string &path, const WorldOptions &opt)
    {
        World w =
            parseYamlWorld(readFileText(path, "YAML world"), "YAML world '" + path + "'", opt);
        if (w.name.empty())
            w.name = std::filesystem::path(path).stem().string();
        return w;
    }
}  // namespace hire::sim
