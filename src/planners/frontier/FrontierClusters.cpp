#include "hire/planners/frontier/FrontierClusters.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <tuple>

namespace hire::planners
{
    const ParamTable<FrontierClusterParams> &FrontierClusterParams::table()
    {
        using P = FrontierClusterParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .integer("min_cluster_size", &P::minClusterSize, R::closed(1, 1e6),
                         "FrontierClusterParams::minClusterSize",
                         "smaller frontier components are ignored as noise (voxels)")
                .real(
                    "max_cluster_extent", &P::maxClusterExtent, R::closed(0.2, 1000),
                    "FrontierClusterParams::maxClusterExtent",
                    "components reaching farther than half this from their centroid are split (m)")
                .integer("max_goal_visits", &P::maxGoalVisits, R::closed(1, 100),
                         "FrontierClusterParams::maxGoalVisits",
                         "strikes after which a frontier voxel is retired");
        return t;
    }

    void FrontierClusterParams::validate() const
    {
        table().check(*this);
    }

    FrontierClusterer::FrontierClusterer(const FrontierClusterParams &params) : params_(params)
    {
        params_.validate();
    }

    void FrontierClusterer::setParams(const FrontierClusterParams &params)
    {
        params.validate();
        params_ = params;
    }

    void FrontierClusterer::clear()
    {
        strikes_.clear();
        size_.setZero();
        retired_ = 0;
    }

    std::size_t FrontierClusterer::linear(const OccupancyMap &map, const Eigen::Vector3i &idx) const
    {
        const Eigen::Vector3i s = map.gridSize();
        return (std::size_t(idx.z()) * s.y() + idx.y()) * s.x() + idx.x();
    }

    void FrontierClusterer::ensureSize(const OccupancyMap &map)
    {
        if (map.gridSize() != size_)
        {
            size_ = map.gridSize();
            strikes_.assign(std::size_t(size_.x()) * size_.y() * size_.z(), 0);
            retired_ = 0;
        }
    }

    namespace
    {
        const Eigen::Vector3i kFaces[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                           {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

        bool inGrid(const Eigen::Vector3i &i, const Eigen::Vector3i &s)
        {
            return (i.array() >= 0).all() && (i.array() < s.array()).all();
        }
    }  // namespace

    bool FrontierClusterer::isFrontier(const OccupancyMap &map, const Eigen::Vector3i &idx) const
    {
        const Eigen::Vector3i s = map.gridSize();
        if (!inGrid(idx, s) || map.stateAt(idx) != VoxelState::Free)
            return false;
        if (s == size_ && strikes_[linear(map, idx)] >= params_.maxGoalVisits)
            return false;
        for (const Eigen::Vector3i &f : kFaces)
        {
            const Eigen::Vector3i n = idx + f;
            if (inGrid(n, s) && map.stateAt(n) == VoxelState::Unknown)
                return true;
        }
        return false;
    }

    bool FrontierClusterer::detect(const OccupancyMap &map,
                                   const ompl::base::PlannerTerminationCondition &ptc,
                                   std::vector<FrontierCluster> &clusters)
    {
        ensureSize(map);
        clusters.clear();
        const Eigen::Vector3i s = size_;
        // 0 not frontier, 1 frontier, 2 already in a component.
        std::vector<std::uint8_t> mark(strikes_.size(), 0);
        for (int z = 0; z < s.z(); ++z)
        {
            if (ptc)
                return false;
            for (int y = 0; y < s.y(); ++y)
                for (int x = 0; x < s.x(); ++x)
                {
                    const Eigen::Vector3i idx(x, y, z);
                    if (isFrontier(map, idx))
                        mark[linear(map, idx)] = 1;
                }
        }
        // 26-connected components by breadth-first search, in grid order (deterministic).
        std::vector<Eigen::Vector3i> component, queue;
        for (int z = 0; z < s.z(); ++z)
        {
            if (ptc)
                return false;
            for (int y = 0; y < s.y(); ++y)
                for (int x = 0; x < s.x(); ++x)
                {
                    const Eigen::Vector3i seed(x, y, z);
                    if (mark[linear(map, seed)] != 1)
                        continue;
                    component.clear();
                    queue.assign(1, seed);
                    mark[linear(map, seed)] = 2;
                    while (!queue.empty())
                    {
                        const Eigen::Vector3i c = queue.back();
                        queue.pop_back();
                        component.push_back(c);
                        for (int dz = -1; dz <= 1; ++dz)
                            for (int dy = -1; dy <= 1; ++dy)
                                for (int dx = -1; dx <= 1; ++dx)
                                {
                                    const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
                                    if (!inGrid(n, s))
                                        continue;
                                    std::uint8_t &m = mark[linear(map, n)];
                                    if (m == 1)
                                    {
                                        m = 2;
                                        queue.push_back(n);
                                    }
                                }
                    }
                    if (int(component.size()) >= params_.minClusterSize)
                        split(map, component, clusters);
                }
        }
        return true;
    }

    FrontierCluster FrontierClusterer::summarise(const OccupancyMap &map,
                                                 std::vector<Eigen::Vector3i> voxels) const
    {
        FrontierCluster c;
        // Grid order, so that equal voxel sets give equal clusters whatever the search order.
        std::sort(voxels.begin(), voxels.end(),
                  [](const Eigen::Vector3i &a, const Eigen::Vector3i &b) {
                      return std::make_tuple(a.z(), a.y(), a.x()) <
                             std::make_tuple(b.z(), b.y(), b.x());
                  });
        Vec3 out = Vec3::Zero();
        const Eigen::Vector3i s = map.gridSize();
        for (const Eigen::Vector3i &v : voxels)
        {
            c.centroid += map.indexCenter(v);
            for (const Eigen::Vector3i &f : kFaces)
                if (inGrid(v + f, s) && map.stateAt(v + f) == VoxelState::Unknown)
                    out += f.cast<double>();
        }
        c.centroid /= double(std::max<std::size_t>(1, voxels.size()));
        c.outward = out.norm() > 1e-9 ? Vec3(out.normalized()) : Vec3::Zero();
        c.voxels = std::move(voxels);
        return c;
    }

    void FrontierClusterer::split(const OccupancyMap &map, std::vector<Eigen::Vector3i> voxels,
                                  std::vector<FrontierCluster> &out) const
    {
        FrontierCluster c = summarise(map, std::move(voxels));
        double reach = 0.0;
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const Eigen::Vector3i &v : c.voxels)
        {
            const Vec3 d = map.indexCenter(v) - c.centroid;
            reach = std::max(reach, d.norm());
            cov += d * d.transpose();
        }
        if (reach <= 0.5 * params_.maxClusterExtent || c.voxels.size() < 2)
        {
            out.push_back(std::move(c));
            return;
        }
        // Across the principal axis (largest eigenvalue; Eigen sorts them ascending).
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        const Vec3 axis = eig.eigenvectors().col(2);
        std::vector<Eigen::Vector3i> a, b;
        for (const Eigen::Vector3i &v : c.voxels)
            ((map.indexCenter(v) - c.centroid).dot(axis) < 0.0 ? a : b).push_back(v);
        if (a.empty() || b.empty())
        {
            out.push_back(std::move(c));
            return;
        }
        split(map, std::move(a), out);
        split(map, std::move(b), out);
    }

    void FrontierClusterer::strike(const OccupancyMap &map, const FrontierCluster &cluster)
    {
        ensureSize(map);
        for (const Eigen::Vector3i &v : cluster.voxels)
        {
            if (!isFrontier(map, v))
                continue;
            std::uint8_t &k = strikes_[linear(map, v)];
            if (++k >= params_.maxGoalVisits)
                ++retired_;
        }
    }

    void FrontierClusterer::retire(const OccupancyMap &map, const FrontierCluster &cluster)
    {
        ensureSize(map);
        for (const Eigen::Vector3i &v : cluster.voxels)
        {
            if (!inGrid(v, size_))
                continue;
            std::uint8_t &k = strikes_[linear(map, v)];
            if (k < params_.maxGoalVisits)
            {
                k = std::uint8_t(params_.maxGoalVisits);
                ++retired_;
            }
        }
    }
}  // namespace hire::planners
