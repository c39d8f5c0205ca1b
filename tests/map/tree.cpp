#define BOOST_TEST_MODULE MapTree
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <map>
#include <random>

#include "../src/map/MapTree.h"
#include "../src/map/RayTrace.h"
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
            MapTree::Update u{MapTree::mortonCode(k), k, occ, nullptr};
            if (round % 4 == 1 && round < 32 && i % 3 == 0)  // some rounds also set (setBox)
            {
                u.set = true;
                u.value = i % 2 ? seq.getClampingThresMinLog() : seq.getClampingThresMaxLog();
            }
            unique[u.morton] = u;
        }
        std::vector<MapTree::Update> ups;
        for (const auto &e : unique)
            ups.push_back(e.second);
        std::shuffle(ups.begin(), ups.end(), rng);
        for (const auto &u : ups)  // OctoMap's order does not matter: keys are distinct
        {
            if (u.set)
                seq.setNodeValue(u.key, u.value, false);
            else
                seq.updateNode(u.key, u.occupied, false);
        }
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

BOOST_AUTO_TEST_CASE(trace_ray_visits_exactly_the_keys_of_compute_ray_keys)
{
    octomap::OcTree tree(0.1);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<float> u(-20.0f, 20.0f), s(-1.0f, 1.0f);
    std::uniform_int_distribution<int> cell(-100, 100);
    octomap::KeyRay ray;
    std::size_t total = 0, inGrid = 0;
    // a grid covering part of the rays' space, [-5, 5) x [-4, 6) x [0, 3) m
    const hire::grid::GridFrame frame{Eigen::Vector3i(32768 - 50, 32768 - 40, 32768),
                                      Eigen::Vector3i(100, 100, 30)};
    for (int i = 0; i < 20000; ++i)
    {
        octomap::point3d a(u(rng), u(rng), u(rng)), b;
        switch (i % 5)
        {
            case 0:  // random
                b = octomap::point3d(u(rng), u(rng), u(rng));
                break;
            case 1:  // along an axis
                b = a;
                b(i % 3) += s(rng) * 5.0f;
                break;
            case 2:  // on voxel boundaries and centres
                a = octomap::point3d(cell(rng) * 0.1f, cell(rng) * 0.1f, cell(rng) * 0.05f);
                b = octomap::point3d(cell(rng) * 0.1f, cell(rng) * 0.05f, cell(rng) * 0.1f);
                break;
            case 3:  // short
                b = a + octomap::point3d(s(rng), s(rng), s(rng)) * 0.15f;
                break;
            default:  // beyond the tree (3276.8 m) or degenerate
                b = i % 1000 == 4 ? octomap::point3d(4000.0f, 0.0f, 0.0f) : a;  // OctoMap warns
        }
        std::vector<octomap::OcTreeKey> got;
        const bool okGot = hire::grid::traceRay(
            tree, a, b, frame,
            [&](const octomap::OcTreeKey &k, std::size_t lin)
            {
                got.push_back(k);
                // the linear index tracked along the ray is the key's cell in the frame
                const Eigen::Vector3i idx = Eigen::Vector3i(k[0], k[1], k[2]) - frame.originKey;
                const bool in =
                    (idx.array() >= 0).all() && (idx.array() < frame.size.array()).all();
                const std::size_t expect =
                    in ? std::size_t((idx.z() * frame.size.y() + idx.y()) * frame.size.x() +
                                     idx.x())
                       : hire::grid::kOutsideGrid;
                BOOST_REQUIRE_EQUAL(lin, expect);
                inGrid += in;
            });
        const bool okRef = tree.computeRayKeys(a, b, ray);
        BOOST_REQUIRE_EQUAL(okGot, okRef);
        if (!okRef)
            continue;
        const std::vector<octomap::OcTreeKey> ref(ray.begin(), ray.end());
        BOOST_REQUIRE_EQUAL(got.size(), ref.size());
        for (std::size_t j = 0; j < ref.size(); ++j)
            BOOST_REQUIRE(got[j] == ref[j]);
        total += ref.size();
    }
    BOOST_CHECK_GT(total, 100000u);
    BOOST_CHECK_GT(inGrid, 10000u);
    BOOST_CHECK_LT(inGrid, total);
}

BOOST_AUTO_TEST_CASE(radix_sort_by_morton_is_the_stable_sort)
{
    // Keys around the tree's centre (a scan's few metres: most code bytes shared) with repeats,
    // in sizes below and above the radix threshold; the cell pointer tags the input order.
    std::mt19937_64 rng(41);
    for (std::size_t n : {0u, 1u, 200u, 5000u, 60000u})
    {
        std::uniform_int_distribution<int> k(32768 - 60, 32768 + 60);
        std::vector<MapTree::Update> ups, scratch;
        std::vector<std::uint32_t> tags(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const octomap::OcTreeKey key(k(rng), k(rng), k(rng));
            ups.push_back({MapTree::mortonCode(key), key, i % 2 == 0, &tags[i]});
        }
        std::vector<MapTree::Update> expected = ups;
        std::stable_sort(expected.begin(), expected.end(),
                         [](const auto &a, const auto &b) { return a.morton < b.morton; });
        MapTree::sortByMorton(ups, scratch);
        BOOST_REQUIRE_EQUAL(ups.size(), n);
        bool same = true;
        for (std::size_t i = 0; i < n; ++i)
            same = same && ups[i].morton == expected[i].morton && ups[i].cell == expected[i].cell;
        BOOST_TEST(same, "n = " << n);
    }
}
