#include "ReplayRecorder.h"

#include <ompl/base/PlannerData.h>
#include <cmath>
#include <initializer_list>

#include "hire/core/FileAccess.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::episode
{
    namespace
    {
        /// Millimetres: the replay draws, it does not measure, and short numbers keep it small.
        double mm(double v)
        {
            return std::round(v * 1000.0) / 1000.0;
        }

        /// The values as a JSON array, each to the millimetre.
        nlohmann::json mm(std::initializer_list<double> values)
        {
            nlohmann::json out = nlohmann::json::array();
            for (const double v : values)
                out.push_back(mm(v));
            return out;
        }

        nlohmann::json point(const Vec3 &p)
        {
            return mm({p.x(), p.y(), p.z()});
        }
    }  // namespace

    ReplayRecorder::ReplayRecorder(const OccupancyMap &map, nlohmann::json header)
        : map_(map), header_(std::move(header))
    {
        const Eigen::Vector3i n = map.gridSize();
        occupied_.assign(std::size_t(n.x()) * n.y() * n.z(), 0);
        header_["format"] = "hire-replay";
        header_["version"] = 1;
        header_["resolution"] = map.resolution();
        header_["grid_size"] = {n.x(), n.y(), n.z()};
        header_["grid_origin"] = point(map.indexCenter(Eigen::Vector3i::Zero()));
    }

    void ReplayRecorder::frame(double t, const sim::UavModel &uav, const sim::World &world,
                               const exploration::Explorer &explorer)
    {
        nlohmann::json f;
        f["t"] = mm(t);
        const Vec3 &p = uav.position();
        f["pose"] = mm({p.x(), p.y(), p.z(), uav.yaw()});
        mapChanges(f);
        f["known"] = map_.knownVoxelCount();
        nlohmann::json path = nlohmann::json::array();
        for (const Vec3 &q : explorer.currentPath())
            path.push_back(point(q));
        if (path != path_)
            f["path"] = path_ = std::move(path);
        nlohmann::json circles = nlohmann::json::array();
        if (const auto *hire = dynamic_cast<const planners::HIRE *>(explorer.planner().get()))
            for (const auto &fr : hire->frontiers())
                circles.push_back(mm({fr.center.x(), fr.center.y(), fr.center.z(), fr.radius}));
        if (circles != frontiers_)
            f["frontiers"] = frontiers_ = std::move(circles);
        roadmapChanges(explorer, f);
        if (!world.people.empty())
        {
            nlohmann::json people = nlohmann::json::array();
            for (const DynamicObstacle &o : world.peopleAt(t))
                people.push_back(mm({o.position.x(), o.position.y(), o.position.z(), o.size.x(),
                                     o.size.y(), o.size.z()}));
            f["people"] = std::move(people);
        }
        frames_.push_back(std::move(f));
    }

    /// "add" / "del": grid voxels that became / stopped being occupied since the last frame.
    /// A scan of the dense grid (1.5 M voxels on the built-in office, once a simulated second by
    /// default) rather than OccupancyMap::takeChanges(), whose change set is the planner's.
    void ReplayRecorder::mapChanges(nlohmann::json &f)
    {
        nlohmann::json add = nlohmann::json::array(), del = nlohmann::json::array();
        const Eigen::Vector3i n = map_.gridSize();
        std::size_t lin = 0;  // the grid's linear index: x fastest, then y, then z
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x, ++lin)
                {
                    const std::uint8_t now =
                        map_.stateAt(Eigen::Vector3i(x, y, z)) == VoxelState::Occupied;
                    if (now == occupied_[lin])
                        continue;
                    occupied_[lin] = now;
                    (now ? add : del).push_back(lin);
                }
        occupiedCount_ += add.size();
        occupiedCount_ -= del.size();
        f["add"] = std::move(add);
        f["del"] = std::move(del);
    }

    int ReplayRecorder::nodeId(const Vec3 &p, nlohmann::json &added)
    {
        const std::array<long, 3> key{std::lround(p.x() * 1000), std::lround(p.y() * 1000),
                                      std::lround(p.z() * 1000)};
        const auto [it, isNew] = nodeIds_.emplace(key, int(nodeIds_.size()));
        if (isNew)
            added.push_back({it->second, mm(p.x()), mm(p.y()), mm(p.z())});
        return it->second;
    }

    /// "nodes": positions first seen ([id, x, y, z]); "roadmap_add" / "roadmap_del": the
    /// undirected edges ([id, id]) and lone nodes ([id, id]) gained and lost. Written only when
    /// the roadmap changed.
    void ReplayRecorder::roadmapChanges(const exploration::Explorer &explorer, nlohmann::json &f)
    {
        ompl::base::PlannerData data(explorer.planner()->getSpaceInformation());
        explorer.planner()->getPlannerData(data);
        nlohmann::json added = nlohmann::json::array();
        std::vector<int> ids(data.numVertices());
        std::set<Edge> edges;
        for (unsigned i = 0; i < data.numVertices(); ++i)
        {
            ids[i] = nodeId(spaces::PositionYawStateSpace::position(data.getVertex(i).getState()),
                            added);
            edges.insert({ids[i], ids[i]});  // the node itself, edges or none
        }
        for (unsigned i = 0; i < data.numVertices(); ++i)
        {
            std::vector<unsigned> out;
            data.getEdges(i, out);
            for (unsigned j : out)
                edges.insert({std::min(ids[i], ids[j]), std::max(ids[i], ids[j])});
        }
        if (edges == edges_)
            return;
        nlohmann::json add = nlohmann::json::array(), del = nlohmann::json::array();
        for (const Edge &e : edges)
            if (!edges_.count(e))
                add.push_back({e.first, e.second});
        for (const Edge &e : edges_)
            if (!edges.count(e))
                del.push_back({e.first, e.second});
        edges_ = std::move(edges);
        if (!added.empty())
            f["nodes"] = std::move(added);
        f["roadmap_add"] = std::move(add);
        f["roadmap_del"] = std::move(del);
    }

    void ReplayRecorder::write(const std::string &path) const
    {
        writeFileChecked(path,
                         [&](std::ostream &out)
                         {
                             nlohmann::json j = header_;
                             j["occupied_voxels"] = occupiedCount_;
                             j["frames"] = frames_;
                             out << j.dump() << "\n";
                         });
    }
}  // namespace hire::episode
