// The one entry point for worlds (W = built-in name, .world, .bt or YAML file),
// OctoMap ground-truth worlds, and the start pose (free for the paper's robot box, Table I).

#include "hire/sim/WorldLoader.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "hire/core/FileAccess.h"
#include "hire/core/ParamTable.h"
#include "hire/map/OctomapFile.h"
#include "hire/sim/ProceduralWorlds.h"
#include "hire/sim/SdfLoader.h"
#include "hire/sim/YamlWorld.h"

namespace hire::sim
{
    namespace
    {
        /// Throws InvalidInput unless lo < value <= hi.
        void requireOpenClosed(double value, double lo, double hi, const std::string &what)
        {
            const ParamRange r = ParamRange::openClosed(lo, hi);
            if (!r.contains(value))
                throw InvalidInput(what + " must be in " + r.text() + ", got " +
                                   formatNumber(value));
        }

        std::string lowerExtension(const std::string &spec)
        {
            std::string ext = std::filesystem::path(spec).extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(),
                           [](unsigned char c) { return char(std::tolower(c)); });
            return ext;
        }

        std::string format(const Vec3 &v)
        {
            char buf[96];
            std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.x(), v.y(), v.z());
            return buf;
        }
    }  // namespace

    const ParamTable<WorldOptions> &WorldOptions::table()
    {
        using W = WorldOptions;
        using R = ParamRange;
        static const ParamTable<W> t =
            ParamTable<W>()
                .real("takeoff_height", &W::takeoffHeight, R::openClosed(0, 20),
                      "WorldOptions::takeoffHeight", "take-off height of the start pose (m)")
                .flag("unknown_is_obstacle", &W::unknownIsObstacle,
                      "WorldOptions::unknownIsObstacle",
                      "OctoMap worlds: unknown voxels are obstacles (else free)")
                .real("start_search_step", &W::startSearchStep, R::openClosed(0, 1),
                      "WorldOptions::startSearchStep",
                      "grid step of the search for a free start (m)")
                .real("start_search_radius", &W::startSearchRadius, R::openClosed(0, 100),
                      "WorldOptions::startSearchRadius", "farthest the start may be moved (m)");
        return t;
    }

    void WorldOptions::validate() const
    {
        table().check(*this);
        if (size)
        {
            requireFinite(*size, "WorldOptions::size");
            if (!(size->minCoeff() > 0.0))
                throw InvalidInput("WorldOptions::size must be > 0 on every axis");
        }
        if (start)
            requireFinite(*start, "WorldOptions::start");
        requireFinite(robotSize, "WorldOptions::robotSize");
        for (int i = 0; i < 3; ++i)
            requireOpenClosed(robotSize[i], 0.0, 5.0, "WorldOptions::robotSize");
    }

    void requireNonEmpty(const World &world, const std::string &what)
    {
        if (world.bounds.isEmpty() || !world.bounds.min().allFinite() ||
            !world.bounds.max().allFinite() || !(world.bounds.sizes().array() > 0.0).all())
            throw InvalidInput(what + ": empty or non-finite bounds");
        if (world.bounds.sizes().maxCoeff() > kMaxWorldExtent)
            throw InvalidInput(what + ": extent " + format(world.bounds.sizes()) +
                               " m exceeds the largest world accepted (" +
                               std::to_string(kMaxWorldExtent) + " m per axis)");
        if (world.boxes.empty() && world.cylinders.empty() && world.meshes.empty() &&
            !world.groundTruth)
            throw InvalidInput(what + ": no static geometry (boxes, cylinders, meshes or octree)");
    }

    World loadOctomapWorld(const std::string &path, const WorldOptions &opt)
    {
        opt.validate();
        const std::string where = "OctoMap world '" + path + "'";
        requireReadableFile(path, "OctoMap world");
        // OctoMap's reader overflows the stack on truncated or corrupt node data: check first
        std::string data;
        try
        {
            data = readOctomapBinary(path);
        }
        catch (const InvalidInput &e)
        {
            throw InvalidInput(where + ": not a valid OctoMap binary (.bt) file (" + e.what() +
                               ")");
        }
        auto tree = std::make_shared<octomap::OcTree>(0.1);  // the file sets the resolution
        std::istringstream in(data);
        if (!tree->readBinary(in))
            throw InvalidInput(where + ": not a valid OctoMap binary (.bt) file");
        if (tree->size() == 0)
            throw InvalidInput(where + ": the octree is empty");
        World w;
        w.name = std::filesystem::path(path).stem().string();
        double x0, y0, z0, x1, y1, z1;
        tree->getMetricMin(x0, y0, z0);
        tree->getMetricMax(x1, y1, z1);
        w.bounds = Box3(Vec3(x0, y0, z0), Vec3(x1, y1, z1));
        w.floor = false;  // the tree holds the floor where it was mapped
        w.unknownIsObstacle = opt.unknownIsObstacle;
        w.groundTruth = tree;
        w.start = Vec3(0.0, 0.0, opt.takeoffHeight);
        requireNonEmpty(w, where);
        return w;
    }

    World loadWorld(const std::string &spec, const WorldOptions &opt)
    {
        opt.validate();
        World w;
        const std::string ext = lowerExtension(spec);
        if (isBuiltinWorld(spec))
            w = makeBuiltinWorld(spec, opt);
        else if (ext == ".world" || ext == ".sdf")
            w = loadSdfWorld(spec, opt);
        else if (ext == ".bt")
            w = loadOctomapWorld(spec, opt);
        else if (ext == ".yaml" || ext == ".yml")
            w = loadYamlWorld(spec, opt);
        else if (ext.empty() && !std::filesystem::exists(spec))
            throw InvalidInput("unknown built-in world '" + spec +
                               "' (known: corridor, office, maze)");
        else
            throw InvalidInput("world '" + spec + "': unsupported file type '" + ext +
                               "' (expected .world, .sdf, .bt, .yaml or .yml)");
        placeStart(w, opt);
        return w;
    }

    namespace
    {
        /// The point of the lattice of `step` around `want`, within `radius`, nearest `want`
        /// where free(p) holds: breadth-first over 6-connected shells; a shell at BFS depth L
        /// is at least L / sqrt(3) steps away, so the search stops once that exceeds the best
        /// hit. Empty when there is none; else the point and its distance (m) on the lattice.
        std::optional<std::pair<Vec3, double>> nearestFreePoint(
            const Vec3 &want, double step, double radius,
            const std::function<bool(const Vec3 &)> &free)
        {
            const int R = int(std::ceil(radius / step));
            const int side = 2 * R + 1;
            std::vector<char> seen(std::size_t(side) * side * side, 0);
            const auto key = [&](const Eigen::Vector3i &o)
            {
                return (std::size_t(o.z() + R) * side + std::size_t(o.y() + R)) * side +
                       std::size_t(o.x() + R);
            };
            std::vector<Eigen::Vector3i> layer{Eigen::Vector3i::Zero()}, next;
            seen[key(layer[0])] = 1;
            double best2 = kInfinity;
            Vec3 best = want;
            const Eigen::Vector3i dirs[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                             {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
            for (int depth = 0; !layer.empty(); ++depth)
            {
                if (double(depth) / std::sqrt(3.0) * step > std::sqrt(best2))
                    break;
                next.clear();
                for (const auto &o : layer)
                {
                    const double d2 = o.cast<double>().squaredNorm() * step * step;
                    const Vec3 p = want + step * o.cast<double>();
                    if (d2 < best2 && free(p))
                    {
                        best2 = d2;
                        best = p;
                    }
                    for (const auto &d : dirs)
                    {
                        const Eigen::Vector3i n = o + d;
                        if (n.cwiseAbs().maxCoeff() > R ||
                            double(n.squaredNorm()) * step * step > radius * radius)
                            continue;
                        if (!seen[key(n)])
                        {
                            seen[key(n)] = 1;
                            next.push_back(n);
                        }
                    }
                }
                layer.swap(next);
            }
            if (!std::isfinite(best2))
                return std::nullopt;
            return std::make_pair(best, std::sqrt(best2));
        }
    }  // namespace

    void placeStart(World &world, const WorldOptions &opt)
    {
        opt.validate();
        const Vec3 want = opt.start ? *opt.start : world.start;
        requireFinite(want, "start");
        const Vec3 half = 0.5 * opt.robotSize;
        const Box3 inner(world.bounds.min() + half, world.bounds.max() - half);
        const auto freeAt = [&](const Vec3 &p)
        { return inner.contains(p) && !world.collidesStatic(p, half, 0.0); };
        if (freeAt(want))
        {
            world.start = want;
            world.startNote.clear();
            return;
        }
        const auto best =
            nearestFreePoint(want, opt.startSearchStep, opt.startSearchRadius, freeAt);
        const bool collides = world.collidesStatic(want, half, 0.0);
        const bool leaves = !inner.contains(want);
        char box[64];
        std::snprintf(box, sizeof box, "the %.2f x %.2f x %.2f m robot box ", opt.robotSize.x(),
                      opt.robotSize.y(), opt.robotSize.z());
        const std::string why = std::string(box) + (leaves ? "leaves the bounds" : "") +
                                (leaves && collides ? " and " : "") +
                                (collides ? "intersects static geometry" : "");
        if (!best)
            throw InvalidInput("world '" + world.name + "': at start " + format(want) + " " + why +
                               ", and no free point lies within " +
                               std::to_string(opt.startSearchRadius) + " m");
        char dist[32];
        std::snprintf(dist, sizeof dist, "%.2f", best->second);
        world.startNote = "at start " + format(want) + " " + why + "; moved " + dist + " m to " +
                          format(best->first);
        world.start = best->first;
    }
}  // namespace hire::sim
