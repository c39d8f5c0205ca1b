#define BOOST_TEST_MODULE MapTree
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <map>
#include <random>

#include "../src/map/MapTree.h"
#include "map/MapTestUtil.h"

using hire::MapTree;

namespace
{
    /// Every leaf (key at its depth -> log-odds) and every change-detection entry.
    struct TreeDump
    {
        std::map<std::tuple<int, int, int, int>, float> leaves;
        std::map<std::tuple<int, int, int>, bool> changes;
        std::size_t nodes{0};

        explicit TreeDump(const octomap::OcTree &t) : nodes(t.size())
        {
            for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it)
            {
                const auto k = it.getIndexKey();
                leaves[{k[0], k[1], k[2], int(it.getDepth())}] = it->getLogOdds();
            }
            for (auto it = t.changedKeysBegin(), end = t.changedKeysEnd(); it != end; ++it)
                changes[{it->first[0], it->first[1], it->first[2]}] = it->second;
        }
        bool operator==(const TreeDump &o) const
        {
            return leaves == o.leaves && changes == o.changes && nodes == o.nodes;
        }
    };

    void configure(octomap::OcTree &t)
    {
        t.setProbHit(0.7);
        t.setProbMiss(0.35);
        t.setClampingThresMin(0.12);
        t.setClampingThresMax(0.97);
        t.setOccupancyThres(0.8);
        t.enableChangeDetection(true);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(morton_order_is_octree_child_order)
{
    std::mt19937_64 rng(1);
    for (int i = 0; i < 1000; ++i)
    {
        const octomap::OcTreeKey k{octomap::key_type(rng()), octomap::key_type(rng()),
                                   octomap::key_type(rng())};
        const std::uint64_t m = MapTree::mortonCode(k);
        for (int level = 0; level < 16; ++level)
            BOOST_REQUIRE_EQUAL(unsigned(m >> (3 * level)) & 7u,
                                unsigned(octomap::computeChildIdx(k, level)));
    }
}

BOOST_AUTO_TEST_CASE(batched_update_equals_sequential_update_node)
{
    // Rounds of random updates in a small block (so siblings fill, prune and expand again),
    // applied with OcTree::updateNode one by one and with MapTree::applySorted as one batch.
    octomap::OcTree seq(0.1);
    MapTree batch(0.1);
    configure(seq);
    configure(batch);
    std::mt19937_64 rng(2);
    std::uniform_int_distribution<int> coord(32760, 32775);
    std::bernoulli_distribution hit(0.3);
    for (int round = 0; round < 40; ++round)
    {
        std::map<std::uint64_t, MapTree::Update> unique;
        const int n = round < 20 ? 600 : 3000;  // later rounds saturate: clamps and pruning
        for (int i = 0; i < n; ++i)
        {
            const octomap::OcTreeKey k(octomap::key_type(coord(rng)), octomap::key_type(coord(rng)),
                                       octomap::key_type(coord(rng)));
            // mixed rounds, then saturating misses (clamp, prune), hits (expand), misses again
            const bool occ = round < 20 ? hit(rng) : (round >= 28 && round < 32);
            unique[MapTree::mortonCode(k)] = {MapTree::mortonCode(k), k, occ, nullptr};
        }
        std::vector<MapTree::Update> ups;
        for (const auto &e : unique)
            ups.push_back(e.second);
        std::shuffle(ups.begin(), ups.end(), rng);
        for (const auto &u : ups)  // OctoMap's order does not matter: keys are distinct
            seq.updateNode(u.key, u.occupied, false);
        std::sort(ups.begin(), ups.end(),
                  [](const auto &a, const auto &b) { return a.morton < b.morton; });
        batch.applySorted(ups);
        BOOST_REQUIRE(TreeDump(seq) == TreeDump(batch));
        if (round % 5 == 4)
        {
            seq.resetChangeDetection();
            batch.resetChangeDetection();
        }
    }
    // the rounds ended with pruned leaves above the voxel level
    int pruned = 0;
    for (auto it = batch.begin_leafs(), end = batch.end_leafs(); it != end; ++it)
        pruned += it.getDepth() < batch.getTreeDepth();
    BOOST_CHECK_GT(pruned, 0);
}
