// Gazebo worlds through SDFormat 12 (docs/worlds.md). SDFormat's object model gives geometry and
// model/link/collision poses but ignores the world's <state> section, whose link poses are in
// the world frame and replace model x link poses; that part is read from the element tree.

#include "hire/sim/SdfLoader.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sdf/sdf.hh>
#include <sstream>
#include <stdexcept>

#include "hire/core/FileAccess.h"
#include "hire/sim/GeometryQueries.h"
#include "hire/sim/MeshLoader.h"

namespace hire::sim
{
    namespace
    {
        using Poses = std::map<std::string, Eigen::Isometry3d>;

        /// Link poses of the <state> section, by model name then link name (world frame).
        struct StatePoses
        {
            Poses models;
            std::map<std::string, Poses> links;
        };

        Eigen::Isometry3d toEigen(const ignition::math::Pose3d &p)
        {
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.translation() = Vec3(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
            const auto &q = p.Rot();
            T.linear() =
                Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
            return T;
        }

        std::string errorText(const sdf::Errors &errors)
        {
            std::string text;
            for (const auto &e : errors)
                text += (text.empty() ? "" : "; ") + e.Message();
            return text;
        }

        /// The value text of an element (custom plugin elements keep theirs as a string).
        std::string valueOf(const sdf::ElementPtr &e)
        {
            return e && e->GetValue() ? e->GetValue()->GetAsString() : std::string();
        }

        StatePoses readState(const sdf::ElementPtr &world)
        {
            StatePoses out;
            if (!world || !world->HasElement("state"))
                return out;
            const sdf::ElementPtr state = world->GetElement("state");
            if (!state->HasElement("model"))
                return out;
            for (auto m = state->GetElement("model"); m; m = m->GetNextElement("model"))
            {
                const auto name = m->Get<std::string>("name");
                if (m->HasElement("pose"))
                    out.models[name] = toEigen(m->Get<ignition::math::Pose3d>("pose"));
                if (!m->HasElement("link"))
                    continue;
                for (auto l = m->GetElement("link"); l; l = l->GetNextElement("link"))
                    if (l->HasElement("pose"))
                        out.links[name][l->Get<std::string>("name")] =
                            toEigen(l->Get<ignition::math::Pose3d>("pose"));
            }
            return out;
        }

        /// The person plugin element of a model, or null.
        sdf::ElementPtr personPlugin(const sdf::Model &model, const std::string &file)
        {
            const sdf::ElementPtr e = model.Element();
            if (!e || !e->HasElement("plugin"))
                return nullptr;
            for (auto p = e->GetElement("plugin"); p; p = p->GetNextElement("plugin"))
                if (p->Get<std::string>("filename") == file)
                    return p;
            return nullptr;
        }

        Person readPerson(const sdf::Model &model, const sdf::ElementPtr &plugin,
                          const SdfLoadParams &params, const std::string &where)
        {
            Person p;
            p.name = model.Name();
            p.size = params.defaultPersonSize;
            static const std::regex suffix(
                R"(_([0-9]*\.?[0-9]+)_([0-9]*\.?[0-9]+)_([0-9]*\.?[0-9]+)$)");
            std::smatch m;
            if (std::regex_search(p.name, m, suffix))
                p.size = Vec3(std::strtod(m.str(1).c_str(), nullptr),
                              std::strtod(m.str(2).c_str(), nullptr),
                              std::strtod(m.str(3).c_str(), nullptr));
            // strtod gives +inf for a size beyond double's range (stod would throw out_of_range).
            if (!(p.size.minCoeff() > 0.0) || !p.size.allFinite())
                throw InvalidInput(where + ": person '" + p.name +
                                   "' has a zero or unrepresentable size");
            if (!plugin->HasElement("velocity"))
                throw InvalidInput(where + ": person '" + p.name + "' has no <velocity>");
            std::istringstream v(valueOf(plugin->GetElement("velocity")));
            if (!(v >> p.speed) || !std::isfinite(p.speed) || p.speed < 0.0)
                throw InvalidInput(where + ": person '" + p.name + "' has a bad <velocity>");
            if (!plugin->HasElement("path") || !plugin->GetElement("path")->HasElement("waypoint"))
                throw InvalidInput(where + ": person '" + p.name + "' has no <path><waypoint>");
            const sdf::ElementPtr path = plugin->GetElement("path");
            for (auto w = path->GetElement("waypoint"); w; w = w->GetNextElement("waypoint"))
            {
                std::istringstream in(valueOf(w));
                Vec3 q;
                if (!(in >> q.x() >> q.y() >> q.z()) || !q.allFinite())
                    throw InvalidInput(where + ": person '" + p.name + "' has a bad waypoint '" +
                                       valueOf(w) + "'");
                p.waypoints.push_back(q);
            }
            return p;
        }

        /// Where mesh files come from while one world loads.
        struct MeshContext
        {
            std::vector<std::string> searchPath;  ///< model:// folders (modelSearchPath)
            std::string baseDir;                  ///< the world file's folder
            std::map<std::string, std::vector<Triangle>> files;  ///< read so far, by path
        };

        /// A collision `<mesh>` at world pose T: Assimp's triangles, scaled, then posed.
        TriangleMesh readMesh(const sdf::Mesh &mesh, const Eigen::Isometry3d &T,
                              const std::string &name, const std::string &where, MeshContext &ctx)
        {
            const std::string what = where + ": collision '" + name + "': ";
            if (!mesh.Submesh().empty())
                throw InvalidInput(what + "<submesh> is not supported (mesh '" + mesh.Uri() + "')");
            const auto sc = mesh.Scale();
            const Vec3 scale(sc.X(), sc.Y(), sc.Z());
            if (!scale.allFinite() || !(scale.cwiseAbs().minCoeff() > 0.0))
                throw InvalidInput(what + "mesh '" + mesh.Uri() + "' has a zero or bad <scale>");
            TriangleMesh out;
            out.name = name;
            try
            {
                // a relative URI is relative to the file that holds it (an included model's)
                const std::string base =
                    mesh.FilePath().empty()
                        ? ctx.baseDir
                        : std::filesystem::path(mesh.FilePath()).parent_path().string();
                out.file = resolveMeshUri(mesh.Uri(), ctx.searchPath, base);
                auto it = ctx.files.find(out.file);
                if (it == ctx.files.end())
                    it = ctx.files.emplace(out.file, readMeshFile(out.file)).first;
                out.triangles.reserve(it->second.size());
                const auto place = [&](const Vec3 &v) { return Vec3(T * scale.cwiseProduct(v)); };
                for (const Triangle &t : it->second)
                    out.triangles.push_back(Triangle{place(t.a), place(t.b), place(t.c)});
            }
            catch (const InvalidInput &e)
            {
                throw InvalidInput(what + e.what());
            }
            return out;
        }

        /// A box with a zero extent, as Gazebo's building editor writes for a wall segment of
        /// zero length, has no volume: with one zero extent it is kept as the rectangle it is
        /// (two triangles, a surface like a mesh's), with two it is a line and is skipped; the
        /// world's notes say which. Returns whether geometry was added.
        bool addFlatBox(World &world, const OrientedBox &b, const std::string &where)
        {
            int flat = 0;
            for (int k = 1; k < 3; ++k)
                if (b.size[k] < b.size[flat])
                    flat = k;
            const int i = (flat + 1) % 3, j = (flat + 2) % 3;
            if (b.size[i] == 0.0 || b.size[j] == 0.0)
            {
                world.notes.push_back(where + ": collision '" + b.name +
                                      "' is a box of zero extent in two axes (a line), skipped");
                return false;
            }
            const Vec3 u = 0.5 * b.size[i] * b.rotation.col(i);
            const Vec3 v = 0.5 * b.size[j] * b.rotation.col(j);
            const Vec3 p00 = b.center - u - v, p10 = b.center + u - v, p11 = b.center + u + v,
                       p01 = b.center - u + v;
            world.meshes.push_back(TriangleMesh{b.name, "", {{p00, p10, p11}, {p00, p11, p01}}});
            world.notes.push_back(where + ": collision '" + b.name +
                                  "' is a box of zero thickness, kept as a surface");
            return true;
        }

        /// Adds one collision's geometry at world pose T; returns false for planes (skipped).
        bool addGeometry(World &world, const sdf::Geometry &g, const Eigen::Isometry3d &T,
                         const std::string &name, const std::string &where, MeshContext &meshes)
        {
            OrientedBox b;
            b.name = name;
            b.center = T.translation();
            b.rotation = T.linear();
            const Vec3 up = T.linear().col(2);
            switch (g.Type())
            {
                case sdf::GeometryType::PLANE:
                    return false;
                case sdf::GeometryType::BOX:
                {
                    const auto s = g.BoxShape()->Size();
                    b.size = Vec3(s.X(), s.Y(), s.Z());
                    if (b.size.allFinite() && b.size.minCoeff() == 0.0 && b.size.maxCoeff() > 0.0)
                        return addFlatBox(world, b, where);
                    break;
                }
                case sdf::GeometryType::CYLINDER:
                {
                    const double r = g.CylinderShape()->Radius(), l = g.CylinderShape()->Length();
                    if (std::abs(up.z()) > 1.0 - 1e-9)
                    {
                        world.cylinders.push_back(Cylinder{name, T.translation(), r, l});
                        return true;
                    }
                    b.size = Vec3(2 * r, 2 * r, l);  // tilted: its oriented bounding box
                    break;
                }
                case sdf::GeometryType::SPHERE:
                    b.size = Vec3::Constant(2 * g.SphereShape()->Radius());
                    break;
                case sdf::GeometryType::CAPSULE:
                {
                    const double r = g.CapsuleShape()->Radius();
                    b.size = Vec3(2 * r, 2 * r, g.CapsuleShape()->Length() + 2 * r);
                    break;
                }
                case sdf::GeometryType::ELLIPSOID:
                {
                    const auto s = g.EllipsoidShape()->Radii();
                    b.size = 2.0 * Vec3(s.X(), s.Y(), s.Z());
                    break;
                }
                case sdf::GeometryType::MESH:
                    world.meshes.push_back(readMesh(*g.MeshShape(), T, name, where, meshes));
                    return true;
                default:
                    throw InvalidInput(where + ": collision '" + name +
                                       "' has an unsupported geometry (heightmap or polyline)");
            }
            if (!b.size.allFinite() || !(b.size.minCoeff() > 0.0) || !b.center.allFinite())
                throw InvalidInput(where + ": collision '" + name + "' has a bad size or pose");
            world.boxes.push_back(b);
            return true;
        }

        void addModel(World &world, const sdf::Model &model, const Eigen::Isometry3d &T_world_model,
                      const StatePoses &state, const std::string &where, MeshContext &meshes)
        {
            const auto stateLinks = state.links.find(model.Name());
            const auto stateModel = state.models.find(model.Name());
            for (uint64_t i = 0; i < model.LinkCount(); ++i)
            {
                const sdf::Link &link = *model.LinkByIndex(i);
                ignition::math::Pose3d rel;
                const auto e1 = link.SemanticPose().Resolve(rel);
                if (!e1.empty())
                    throw InvalidInput(where + ": link '" + link.Name() + "': " + errorText(e1));
                Eigen::Isometry3d T_world_link = T_world_model * toEigen(rel);
                if (stateLinks != state.links.end() && stateLinks->second.count(link.Name()))
                    T_world_link = stateLinks->second.at(link.Name());
                else if (stateModel != state.models.end())
                    T_world_link = stateModel->second * toEigen(rel);
                for (uint64_t c = 0; c < link.CollisionCount(); ++c)
                {
                    const sdf::Collision &col = *link.CollisionByIndex(c);
                    ignition::math::Pose3d inLink;
                    const auto e2 = col.SemanticPose().Resolve(inLink, link.Name());
                    if (!e2.empty())
                        throw InvalidInput(where + ": collision '" + col.Name() +
                                           "': " + errorText(e2));
                    addGeometry(world, *col.Geom(), T_world_link * toEigen(inLink),
                                model.Name() + "/" + link.Name() + "/" + col.Name(), where, meshes);
                }
            }
            for (uint64_t i = 0; i < model.ModelCount(); ++i)
            {
                const sdf::Model &child = *model.ModelByIndex(i);
                ignition::math::Pose3d rel;
                if (!child.SemanticPose().Resolve(rel).empty())
                    throw InvalidInput(where + ": nested model '" + child.Name() +
                                       "' has a bad pose");
                addModel(world, child, T_world_model * toEigen(rel), StatePoses(), where, meshes);
            }
        }

        Box3 staticBounds(const World &world)
        {
            Box3 b;
            for (const auto &box : world.boxes)
            {
                const Vec3 half = (box.rotation.cwiseAbs() * box.size) * 0.5;
                b.extend(box.center - half);
                b.extend(box.center + half);
            }
            for (const auto &c : world.cylinders)
            {
                const Vec3 half(c.radius, c.radius, 0.5 * c.height);
                b.extend(c.center - half);
                b.extend(c.center + half);
            }
            for (const auto &m : world.meshes)
                for (const auto &t : m.triangles)
                    b.extend(geom::bounds(t));
            return b;
        }
    }  // namespace

    World loadSdfWorld(const std::string &path, const WorldOptions &opt,
                       const SdfLoadParams &params)
    {
        opt.validate();
        requireFinite(params.defaultPersonSize, "SdfLoadParams::defaultPersonSize");
        for (int i = 0; i < 3; ++i)
            requireInRange(params.defaultPersonSize[i], 1e-6, 10.0,
                           "SdfLoadParams::defaultPersonSize");
        const std::string where = "SDF world '" + path + "'";
        requireReadableFile(path, "SDF world");
        MeshContext meshes;
        meshes.searchPath = modelSearchPath(opt.modelPaths, path);
        meshes.baseDir = std::filesystem::absolute(path).parent_path().string();
        // <include><uri>model://NAME</uri> finds its model in the same folders.
        sdf::ParserConfig config = sdf::ParserConfig::GlobalConfig();
        for (const std::string &dir : meshes.searchPath)
            config.AddURIPath("model://", dir);
        sdf::Root root;
        sdf::Errors errors;
        try
        {
            errors = root.Load(path, config);
        }
        catch (const std::exception &e)  // SDFormat's own parsers throw on some bad text
        {
            // e.g. <sdf version='x1.7'>: ignition::math::SemanticVersion's std::stoi (found by
            // the sdf_world fuzz target)
            throw InvalidInput(where + ": malformed SDF (" + e.what() + ")");
        }
        if (!errors.empty())
            throw InvalidInput(where + ": malformed SDF: " + errorText(errors));
        if (root.WorldCount() == 0)
            throw InvalidInput(where + ": no <world> element");
        const sdf::World &sdfWorld = *root.WorldByIndex(0);
        const StatePoses state = readState(sdfWorld.Element());

        World world;
        world.name = sdfWorld.Name();
        world.floor = true;
        for (uint64_t i = 0; i < sdfWorld.ModelCount(); ++i)
        {
            const sdf::Model &model = *sdfWorld.ModelByIndex(i);
            if (const sdf::ElementPtr plugin = personPlugin(model, params.personPlugin))
            {
                world.people.push_back(readPerson(model, plugin, params, where));
                continue;
            }
            ignition::math::Pose3d pose;
            const auto e = model.SemanticPose().Resolve(pose, "world");
            if (!e.empty())
                throw InvalidInput(where + ": model '" + model.Name() + "': " + errorText(e));
            addModel(world, model, toEigen(pose), state, where, meshes);
        }
        const std::string stem = std::filesystem::path(path).stem().string();
        if (world.name.empty() || world.name == "default")
            world.name = stem;
        const Box3 geometry = staticBounds(world);
        if (geometry.isEmpty())
            throw InvalidInput(where + ": no static geometry (only planes or people)");
        world.bounds = Box3(Vec3(geometry.min().x(), geometry.min().y(), 0.0),
                            Vec3(geometry.max().x(), geometry.max().y(), geometry.max().z()));
        requireNonEmpty(world, where);
        world.start = Vec3(0.0, 0.0, opt.takeoffHeight);
        world.startYaw = 0.0;
        return world;
    }
}  // namespace hire::sim
