// Shared helpers of the map tests: reference computations that use the octree (the map of
// record) directly, never the dense mirror, plus random map builders.
#ifndef HIRE_TESTS_MAP_MAP_TEST_UTIL_H
#define HIRE_TESTS_MAP_MAP_TEST_UTIL_H

#include <octomap/OcTree.h>

#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "hire/map/OccupancyMap.h"

namespace hire::test
{
    /// Predicate for BOOST_CHECK_EXCEPTION: the message mentions word.
    struct MessageHas
    {
        std::string word;
        bool operator()(const InvalidInput &e) const
        {
            return std::string(e.what()).find(word) != std::string::npos;
        }
    };

    /// State of the voxel with octree key k, straight from the octree.
    inline VoxelState treeState(const octomap::OcTree &tree, const octomap::OcTreeKey &k)
    {
        const octomap::OcTreeNode *n = tree.search(k);
        if (!n)
            return VoxelState::Unknown;
        return tree.isNodeOccupied(n) ? VoxelState::Occupied : VoxelState::Free;
    }

    /// State of the voxel containing p according to the octree, Unknown outside bounds (the
    /// map's contract for queries), for bounds that are multiples of the resolution.
    inline VoxelState referenceState(const OccupancyMap &map, const Vec3 &p)
    {
        const Box3 &b = map.bounds();
        if ((p.array() < b.min().array()).any() || (p.array() >= b.max().array()).any())
            return VoxelState::Unknown;
        return treeState(map.octree(), map.octree().coordToKey(p.x(), p.y(), p.z()));
    }

    /// Everything observable about a map without mutating it (for "unchanged after throw").
    struct Snapshot
    {
        std::size_t known{0};
        std::size_t treeNodes{0};
        std::vector<std::uint8_t> states;
        double d0{0.0};

        explicit Snapshot(const OccupancyMap &m)
            : known(m.knownVoxelCount()),
              treeNodes(m.octree().size()),
              d0(m.distance(Vec3(0, 0, 1)))
        {
            const Eigen::Vector3i s = m.gridSize();
            for (int z = 0; z < s.z(); ++z)
                for (int y = 0; y < s.y(); ++y)
                    for (int x = 0; x < s.x(); ++x)
                        states.push_back(std::uint8_t(m.stateAt(Eigen::Vector3i(x, y, z))));
        }
        bool operator==(const Snapshot &o) const
        {
            return known == o.known && treeNodes == o.treeNodes && states == o.states && d0 == o.d0;
        }
    };

    /// Number of grid cells whose mirror state differs from the octree's state.
    inline std::size_t mirrorMismatches(const OccupancyMap &m)
    {
        std::size_t bad = 0, known = 0;
        const Eigen::Vector3i s = m.gridSize();
        for (int z = 0; z < s.z(); ++z)
            for (int y = 0; y < s.y(); ++y)
                for (int x = 0; x < s.x(); ++x)
                {
                    const Eigen::Vector3i idx(x, y, z);
                    const Vec3 c = m.indexCenter(idx);
                    const VoxelState t =
                        treeState(m.octree(), m.octree().coordToKey(c.x(), c.y(), c.z()));
                    bad += t != m.stateAt(idx);
                    known += t != VoxelState::Unknown;
                }
        return bad + (known != m.knownVoxelCount() ? 1 : 0);
    }

    /// Distance at every grid cell centre, in grid order.
    inline std::vector<double> fieldAtAllCells(const OccupancyMap &m)
    {
        std::vector<double> out;
        const Eigen::Vector3i n = m.gridSize();
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x)
                    out.push_back(m.distance(m.indexCenter(Eigen::Vector3i(x, y, z))));
        return out;
    }

    /// Seeded scans of random depths (0.2-6 m) from random poses 1 m above [-1.5, 1.5]^2.
    struct RandomScans
    {
        explicit RandomScans(std::uint64_t seed) : rng(seed) {}
        /// Inserts the next scan into each of maps.
        void insertInto(std::initializer_list<OccupancyMap *> maps)
        {
            DepthImage img(k.width, k.height);
            for (float &x : img.depth)
                x = float(d(rng));
            const auto pose = bodyPose(Vec3(pos(rng), pos(rng), 1.0), yaw(rng)) * opticalToBody();
            for (OccupancyMap *m : maps)
                m->insertDepthImage(img, k, pose, 0.3, 4.0);
        }
        const CameraIntrinsics k = CameraIntrinsics::fromFov(20, 14, 86.0, 57.0);
        std::mt19937_64 rng;
        std::uniform_real_distribution<double> d{0.2, 6.0}, yaw{-M_PI, M_PI}, pos{-1.5, 1.5};
    };

    /// A seeded random map: a free region with occupied and unknown boxes cut into it.
    inline void fillRandom(OccupancyMap &map, std::uint64_t seed, int obstacles = 40)
    {
        std::mt19937_64 rng(seed);
        const Box3 &b = map.bounds();
        std::uniform_real_distribution<double> ux(b.min().x(), b.max().x()),
            uy(b.min().y(), b.max().y()), uz(b.min().z(), b.max().z()), us(0.05, 0.6);
        // free everywhere except a margin band, so queries meet unknown space too
        map.setBox(Box3(b.min() + Vec3::Constant(0.3), b.max() - Vec3(0.3, 0.3, 0.1)),
                   VoxelState::Free);
        for (int i = 0; i < obstacles; ++i)
        {
            const Vec3 c(ux(rng), uy(rng), uz(rng)), h(us(rng), us(rng), us(rng));
            map.setBox(Box3(c - h, c + h), i % 4 == 3 ? VoxelState::Unknown : VoxelState::Occupied);
        }
    }
}  // namespace hire::test

#endif
