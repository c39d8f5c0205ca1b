// Ground truth for coverage (README "World and output formats"): reachable free voxels of a world
// by flood fill.

#include "hire/sim/GroundTruth.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "hire/core/GridSize.h"
#include "hire/sim/GeometryQueries.h"

namespace hire::sim
{
    namespace
    {
        /// Calls f(idx) for each voxel (grid index, edge res, OctoMap-grid coordinate kmin at
        /// index 0, size voxels per axis) whose closed box the triangle meets. A triangle whose
        /// bounds span many voxels is split in four at its edge midpoints (the pieces cover it
        /// exactly), so the work grows with its area, not with its bounds' volume.
        template <typename F>
        void forVoxelsTouching(const Triangle &t, double res, const Eigen::Vector3i &kmin,
                               const Eigen::Vector3i &size, F &&f, int depth = 0)
        {
            const Box3 b = geom::bounds(t);
            // voxels j with j * res <= max and (j + 1) * res >= min
            const Eigen::Vector3i lo =
                ((b.min() / res).array() - 1.0).ceil().cast<int>().max(kmin.array()) - kmin.array();
            const Eigen::Vector3i hi =
                (b.max() / res).array().floor().cast<int>().min((kmin + size).array() - 1) -
                kmin.array();
            if ((hi.array() < lo.array()).any())
                return;
            const Eigen::Vector3i n = hi - lo + Eigen::Vector3i::Ones();
            if (double(n.x()) * n.y() * n.z() > 64.0 && depth < 40)
            {
                const Vec3 ab = 0.5 * (t.a + t.b), bc = 0.5 * (t.b + t.c), ca = 0.5 * (t.c + t.a);
                for (const Triangle &piece : {Triangle{t.a, ab, ca}, Triangle{ab, t.b, bc},
                                              Triangle{ca, bc, t.c}, Triangle{ab, bc, ca}})
                    forVoxelsTouching(piece, res, kmin, size, f, depth + 1);
                return;
            }
            for (int z = lo.z(); z <= hi.z(); ++z)
                for (int y = lo.y(); y <= hi.y(); ++y)
                    for (int x = lo.x(); x <= hi.x(); ++x)
                    {
                        const Eigen::Vector3i idx(x, y, z);
                        const Vec3 corner = (idx + kmin).cast<double>() * res;
                        if (geom::touches(Box3(corner, corner + Vec3::Constant(res)), t))
                            f(idx);
                    }
        }
    }  // namespace

    void GroundTruthParams::validate() const
    {
        requireInRange(resolution, 0.01, 2.0, "GroundTruthParams::resolution");
        requireInRange(time, 0.0, 1e9, "GroundTruthParams::time");
        // The flood fill's queue holds 32-bit voxel indices.
        requireInRange(double(maxVoxels), 1.0, double(std::numeric_limits<std::uint32_t>::max()),
                       "GroundTruthParams::maxVoxels");
    }

    GroundTruth::GroundTruth(const World &world, const GroundTruthParams &params)
    {
        params.validate();
        requireFinite(world.bounds.min(), "GroundTruth: world bounds");
        requireFinite(world.bounds.max(), "GroundTruth: world bounds");
        res_ = params.resolution;
        requireGridWithin(world.bounds, res_, params.maxVoxels,
                          "GroundTruth: world '" + world.name + "'",
                          "GroundTruthParams::maxVoxels");
        // Voxels whose centres (k + 1/2) * res lie inside the bounds.
        const double eps = 1e-9;
        const Eigen::Vector3d lo = (world.bounds.min() / res_).array() - 0.5 - eps;
        const Eigen::Vector3d hi = (world.bounds.max() / res_).array() - 0.5 + eps;
        kmin_ = lo.array().ceil().cast<int>();
        size_ = (hi.array().floor().cast<int>() - kmin_.array() + 1).max(0);
        if ((size_.array() <= 0).any())
            throw InvalidInput("GroundTruth: the bounds of world '" + world.name +
                               "' hold no voxel centre");
        const double total = double(size_.x()) * size_.y() * size_.z();
        const std::size_t words = (std::size_t(total) + 63) / 64;
        occupied_.assign(words, 0);
        reachable_.assign(words, 0);
        classify(world, params.time);
        floodFill(world.start);
    }

    void GroundTruth::classify(const World &world, double time)
    {
        // World::isOccupied is exact but loops over all primitives; only voxels inside a
        // primitive's axis-aligned bounds (or below the floor, or anywhere when an octree is the
        // truth) can be occupied, so only those are asked.
        const std::size_t n = voxelTotal();
        std::vector<char> candidate(world.groundTruth ? 0 : n, 0);
        const auto mark = [&](const Vec3 &lo, const Vec3 &hi)
        {
            const Eigen::Vector3i a =
                (((lo / res_).array() - 0.5 - 1e-6).ceil().cast<int>() - kmin_.array()).max(0);
            const Eigen::Vector3i b =
                (((hi / res_).array() - 0.5 + 1e-6).floor().cast<int>() - kmin_.array())
                    .min(size_.array() - 1);
            for (int z = a.z(); z <= b.z(); ++z)
                for (int y = a.y(); y <= b.y(); ++y)
                    for (int x = a.x(); x <= b.x(); ++x)
                        candidate[linear(x, y, z)] = 1;
        };
        if (!world.groundTruth)
        {
            for (const auto &box : world.boxesAt(time))
            {
                const Vec3 half = 0.5 * (box.rotation.cwiseAbs() * box.size);
                mark(box.center - half, box.center + half);
            }
            for (const auto &c : world.cylinders)
            {
                const Vec3 half(c.radius, c.radius, 0.5 * c.height);
                mark(c.center - half, c.center + half);
            }
            if (world.floor)
                mark(world.bounds.min(), Vec3(world.bounds.max().x(), world.bounds.max().y(), 0.0));
        }
        for (int z = 0; z < size_.z(); ++z)
            for (int y = 0; y < size_.y(); ++y)
                for (int x = 0; x < size_.x(); ++x)
                {
                    const std::size_t i = linear(x, y, z);
                    if ((world.groundTruth || candidate[i]) &&
                        world.isOccupied(voxelCenter(Eigen::Vector3i(x, y, z)), time))
                    {
                        set(occupied_, i);
                        ++occupiedCount_;
                    }
                }
        // A mesh is a surface with no inside (docs/worlds.md): its voxels are those a triangle
        // meets (surface voxelisation), so a wall thinner than a voxel, or lying between voxel
        // centres, still separates the free space on its two sides.
        for (const TriangleMesh &m : world.meshes)
            for (const Triangle &t : m.triangles)
                forVoxelsTouching(t, res_, kmin_, size_,
                                  [&](const Eigen::Vector3i &idx)
                                  {
                                      const std::size_t i = linear(idx.x(), idx.y(), idx.z());
                                      if (!bit(occupied_, i))
                                      {
                                          set(occupied_, i);
                                          ++occupiedCount_;
                                      }
                                  });
    }

    void GroundTruth::floodFill(const Vec3 &start)
    {
        Eigen::Vector3i s;
        if (!toIndex(start, s))
            throw InvalidInput("GroundTruth: start is outside the world bounds");
        const std::size_t first = linear(s.x(), s.y(), s.z());
        if (bit(occupied_, first))
            throw InvalidInput("GroundTruth: start is inside static geometry");
        std::vector<std::uint32_t> queue{std::uint32_t(first)};
        set(reachable_, first);
        for (std::size_t head = 0; head < queue.size(); ++head)
            forEachNeighbour(queue[head],
                             [&](std::size_t j)
                             {
                                 if (!bit(occupied_, j) && !bit(reachable_, j))
                                 {
                                     set(reachable_, j);
                                     queue.push_back(std::uint32_t(j));
                                 }
                             });
        reachableCount_ = queue.size();
        runs_ = runsOf(reachable_);
    }

    std::vector<GroundTruth::Run> GroundTruth::runsOf(const std::vector<std::uint64_t> &b) const
    {
        std::vector<Run> runs;
        for (int z = 0; z < size_.z(); ++z)
            for (int y = 0; y < size_.y(); ++y)
                for (int x = 0; x < size_.x();)
                {
                    if (!bit(b, linear(x, y, z)))
                    {
                        ++x;
                        continue;
                    }
                    int x1 = x;
                    while (x1 + 1 < size_.x() && bit(b, linear(x1 + 1, y, z)))
                        ++x1;
                    runs.push_back(Run{x, y, z, x1 - x + 1});
                    x = x1 + 1;
                }
        return runs;
    }

    bool GroundTruth::toIndex(const Vec3 &p, Eigen::Vector3i &idx) const
    {
        if (!p.allFinite())
            return false;
        idx = (p / res_).array().floor().cast<int>().matrix() - kmin_;
        return (idx.array() >= 0).all() && (idx.array() < size_.array()).all();
    }

    bool GroundTruth::isReachable(const Vec3 &p) const
    {
        Eigen::Vector3i i;
        return toIndex(p, i) && bit(reachable_, linear(i.x(), i.y(), i.z()));
    }

    bool GroundTruth::isOccupied(const Vec3 &p) const
    {
        Eigen::Vector3i i;
        return toIndex(p, i) && bit(occupied_, linear(i.x(), i.y(), i.z()));
    }

    std::size_t GroundTruth::knownReachableCount(const OccupancyMap &map) const
    {
        return knownCount(map, runs_);
    }

    std::size_t GroundTruth::knownCount(const OccupancyMap &map, const std::vector<Run> &runs) const
    {
        std::size_t known = 0;
        // Offset from our grid to the map's dense grid when both share OctoMap's voxel grid.
        bool aligned = std::abs(map.resolution() - res_) <= 1e-9 * res_;
        Eigen::Vector3i offset = Eigen::Vector3i::Zero();
        if (aligned)
        {
            aligned = false;
            for (const Run &r : runs)
            {
                const Eigen::Vector3i mine(r.x0, r.y, r.z);
                const Vec3 c = voxelCenter(mine);
                Eigen::Vector3i theirs;
                if (map.toIndex(c, theirs) && (map.indexCenter(theirs) - c).norm() < 1e-6 * res_)
                {
                    offset = theirs - mine;
                    aligned = true;
                    break;
                }
            }
        }
        const Eigen::Vector3i mapSize = map.gridSize();
        for (const Run &r : runs)
        {
            int inLo = r.x0,
                inHi = r.x0 - 1;  // [inLo, inHi]: the part of the run inside the map grid
            const int my = r.y + offset.y(), mz = r.z + offset.z();
            if (aligned && my >= 0 && my < mapSize.y() && mz >= 0 && mz < mapSize.z())
            {
                inLo = std::max(r.x0, -offset.x());
                inHi = std::min(r.x0 + r.length - 1, mapSize.x() - 1 - offset.x());
            }
            for (int x = inLo; x <= inHi; ++x)
                known +=
                    map.stateAt(Eigen::Vector3i(x + offset.x(), my, mz)) != VoxelState::Unknown;
            for (int x = r.x0; x < r.x0 + r.length; ++x)
                if (x < inLo || x > inHi)
                    known +=
                        map.state(voxelCenter(Eigen::Vector3i(x, r.y, r.z))) != VoxelState::Unknown;
        }
        return known;
    }

    double GroundTruth::coverage(const OccupancyMap &map) const
    {
        return reachableCount_ ? double(knownReachableCount(map)) / double(reachableCount_) : 0.0;
    }

    double GroundTruth::viewableCoverage(const OccupancyMap &map) const
    {
        return viewableCount_ ? double(knownCount(map, viewableRuns_)) / double(viewableCount_)
                              : 0.0;
    }

    std::vector<UnseenRegion> GroundTruth::unseenViewableRegions(const OccupancyMap &map,
                                                                 std::size_t maxRegions) const
    {
        std::vector<UnseenRegion> regions;
        if (viewable_.empty())
            return regions;
        std::vector<std::uint64_t> unseen(viewable_.size(), 0);
        Eigen::Vector3i idx;
        for (const Run &r : viewableRuns_)
            for (int x = r.x0; x < r.x0 + r.length; ++x)
                if (!map.toIndex(voxelCenter(Eigen::Vector3i(x, r.y, r.z)), idx) ||
                    map.stateAt(idx) == VoxelState::Unknown)
                    set(unseen, linear(x, r.y, r.z));
        const Vec3 half = Vec3::Constant(0.5 * res_);
        std::vector<std::size_t> stack;
        // Runs go in linear order, so regions are found by their lowest voxel index.
        for (const Run &r : viewableRuns_)
            for (int x = r.x0; x < r.x0 + r.length; ++x)
            {
                const std::size_t first = linear(x, r.y, r.z);
                if (!bit(unseen, first))
                    continue;
                UnseenRegion region;
                Vec3 sum = Vec3::Zero();
                unset(unseen, first);
                stack.push_back(first);
                while (!stack.empty())
                {
                    const std::size_t i = stack.back();
                    stack.pop_back();
                    const Vec3 c = voxelCenter(coordsOf(i));
                    ++region.voxels;
                    sum += c;
                    region.bounds.extend(Box3(c - half, c + half));
                    forEachNeighbour(i,
                                     [&](std::size_t j)
                                     {
                                         if (bit(unseen, j))
                                         {
                                             unset(unseen, j);
                                             stack.push_back(j);
                                         }
                                     });
                }
                region.centroid = sum / double(region.voxels);
                regions.push_back(region);
            }
        std::stable_sort(regions.begin(), regions.end(),
                         [](const UnseenRegion &a, const UnseenRegion &b)
                         { return a.voxels > b.voxels; });
        if (regions.size() > maxRegions)
            regions.resize(maxRegions);
        return regions;
    }

    double GroundTruth::exploredVolume(const OccupancyMap &map) const
    {
        return double(knownReachableCount(map)) * res_ * res_ * res_;
    }

    std::size_t GroundTruth::falseFreeCount(const OccupancyMap &map) const
    {
        std::size_t falseFree = 0;
        Eigen::Vector3i idx;
        for (std::size_t i = 0; i < voxelTotal(); ++i)
            if (bit(occupied_, i) && map.toIndex(voxelCenter(coordsOf(i)), idx) &&
                map.stateAt(idx) == VoxelState::Free)
                ++falseFree;
        return falseFree;
    }

    bool GroundTruth::exportBt(const std::string &path) const
    {
        octomap::OcTree tree(res_);
        const float occupied = tree.getClampingThresMaxLog(), free = tree.getClampingThresMinLog();
        for (int z = 0; z < size_.z(); ++z)
            for (int y = 0; y < size_.y(); ++y)
                for (int x = 0; x < size_.x(); ++x)
                {
                    const Vec3 c = voxelCenter(Eigen::Vector3i(x, y, z));
                    octomap::OcTreeKey key;
                    if (!tree.coordToKeyChecked(c.x(), c.y(), c.z(), key))
                        return false;
                    tree.setNodeValue(key, bit(occupied_, linear(x, y, z)) ? occupied : free, true);
                }
        tree.updateInnerOccupancy();
        tree.prune();
        return tree.writeBinary(path);
    }
}  // namespace hire::sim
