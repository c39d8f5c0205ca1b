// Writes a World in the YAML world format of docs/worlds.md (the inverse of parseYamlWorld).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "hire/sim/YamlWorld.h"

namespace hire::sim
{
    namespace
    {
        void emitVec(YAML::Emitter &out, const Vec3 &v)
        {
            out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
        }

        /// Yaw of a rotation about z; throws for a tilted box (the format has yaw only).
        double yawOf(const OrientedBox &b)
        {
            if (std::abs(b.rotation(2, 2) - 1.0) > 1e-9)
                throw InvalidInput(
                    "toYaml: box '" + b.name +
                    "' is tilted (the YAML world format rotates boxes about z only)");
            return std::atan2(b.rotation(1, 0), b.rotation(0, 0));
        }

        void emitBox(YAML::Emitter &out, const OrientedBox &b, bool withName)
        {
            out << YAML::BeginMap;
            if (withName)
                out << YAML::Key << "name" << YAML::Value << b.name;
            out << YAML::Key << "center" << YAML::Value;
            emitVec(out, b.center);
            out << YAML::Key << "size" << YAML::Value;
            emitVec(out, b.size);
            out << YAML::Key << "yaw" << YAML::Value << yawOf(b);
            out << YAML::EndMap;
        }

        const char *kindName(WorldEvent::Kind k)
        {
            switch (k)
            {
                case WorldEvent::Kind::Move:
                    return "move";
                case WorldEvent::Kind::Add:
                    return "add";
                case WorldEvent::Kind::Remove:
                    return "remove";
            }
            return "move";
        }

        void emitCylinders(YAML::Emitter &out, const std::vector<Cylinder> &cylinders)
        {
            if (cylinders.empty())
                return;
            out << YAML::Key << "cylinders" << YAML::Value << YAML::BeginSeq;
            for (const auto &c : cylinders)
            {
                out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name;
                out << YAML::Key << "center" << YAML::Value;
                emitVec(out, c.center);
                out << YAML::Key << "radius" << YAML::Value << c.radius;
                out << YAML::Key << "height" << YAML::Value << c.height << YAML::EndMap;
            }
            out << YAML::EndSeq;
        }

        void emitPeople(YAML::Emitter &out, const std::vector<Person> &people)
        {
            if (people.empty())
                return;
            out << YAML::Key << "people" << YAML::Value << YAML::BeginSeq;
            for (const auto &p : people)
            {
                out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name;
                out << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
                for (const auto &q : p.waypoints)
                    emitVec(out, q);
                out << YAML::EndSeq << YAML::Key << "speed" << YAML::Value << p.speed;
                out << YAML::Key << "size" << YAML::Value;
                emitVec(out, p.size);
                out << YAML::EndMap;
            }
            out << YAML::EndSeq;
        }

        void emitEvents(YAML::Emitter &out, const std::vector<WorldEvent> &events)
        {
            if (events.empty())
                return;
            out << YAML::Key << "events" << YAML::Value << YAML::BeginSeq;
            for (const auto &e : events)
            {
                out << YAML::BeginMap << YAML::Key << "time" << YAML::Value << e.time;
                out << YAML::Key << "kind" << YAML::Value << kindName(e.kind);
                if (e.kind != WorldEvent::Kind::Add)
                    out << YAML::Key << "target" << YAML::Value << e.target;
                if (e.kind != WorldEvent::Kind::Remove)
                {
                    out << YAML::Key << "box" << YAML::Value;
                    emitBox(out, e.box, e.kind == WorldEvent::Kind::Add);
                }
                out << YAML::EndMap;
            }
            out << YAML::EndSeq;
        }
    }  // namespace

    std::string toYaml(const World &w)
    {
        if (w.groundTruth)
            throw InvalidInput("toYaml: world '" + w.name +
                               "' has a ground-truth octree (save it as .bt)");
        if (!w.meshes.empty())
            throw InvalidInput("toYaml: world '" + w.name +
                               "' has meshes, which YAML worlds cannot hold");
        requireNonEmpty(w, "toYaml: world '" + w.name + "'");
        YAML::Emitter out;
        out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
        out << YAML::BeginMap;
        if (!w.name.empty())
            out << YAML::Key << "name" << YAML::Value << w.name;
        out << YAML::Key << "bounds" << YAML::Value << YAML::BeginMap << YAML::Key << "min"
            << YAML::Value;
        emitVec(out, w.bounds.min());
        out << YAML::Key << "max" << YAML::Value;
        emitVec(out, w.bounds.max());
        out << YAML::EndMap;
        out << YAML::Key << "floor" << YAML::Value << w.floor;
        out << YAML::Key << "start" << YAML::Value << YAML::BeginMap << YAML::Key << "position"
            << YAML::Value;
        emitVec(out, w.start);
        out << YAML::Key << "yaw" << YAML::Value << w.startYaw << YAML::EndMap;
        if (!w.boxes.empty())
        {
            out << YAML::Key << "boxes" << YAML::Value << YAML::BeginSeq;
            for (const auto &b : w.boxes)
                emitBox(out, b, true);
            out << YAML::EndSeq;
        }
        emitCylinders(out, w.cylinders);
        emitPeople(out, w.people);
        emitEvents(out, w.events);
        out << YAML::EndMap;
        return std::string(out.c_str()) + "\n";
    }

    void saveYamlWorld(const World &world, const std::string &path)
    {
        const std::string text = toYaml(world);
        std::ofstream file(path);
        if (!(file << text) || !file.flush())
            throw InvalidInput("saveYamlWorld: cannot write '" + path + "'");
    }
}  // namespace hire::sim
