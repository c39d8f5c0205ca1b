#include "MapTree.h"

#include <algorithm>
#include <array>
#include <utility>

#include "MapGrid.h"

namespace hire
{
    std::uint64_t MapTree::mortonCode(const octomap::OcTreeKey &key)
    {
        // spread 16 bits to every third position
        auto spread = [](std::uint64_t v)
        {
            v &= 0xffffULL;
            v = (v | (v << 16)) & 0x0000ff0000ffULL;
            v = (v | (v << 8)) & 0x00f00f00f00fULL;
            v = (v | (v << 4)) & 0x0c30c30c30c3ULL;
            v = (v | (v << 2)) & 0x249249249249ULL;
            return v;
        };
        return spread(key[0]) | (spread(key[1]) << 1) | (spread(key[2]) << 2);
    }

    void MapTree::sortByMorton(std::vector<Update> &updates, std::vector<Update> &scratch)
    {
        constexpr int kDigitBits = 8, kDigits = 6;  // morton codes of 16-bit keys: 48 bits
        constexpr std::size_t kBuckets = std::size_t(1) << kDigitBits;
        constexpr std::size_t kRadixFrom = 256;  // below this, comparison sorting is as fast
        if (updates.size() < kRadixFrom)
        {
            std::sort(updates.begin(), updates.end(),
                      [](const Update &a, const Update &b) { return a.morton < b.morton; });
            return;
        }
        std::array<std::array<std::size_t, kBuckets>, kDigits> count{};
        for (const Update &u : updates)
            for (int d = 0; d < kDigits; ++d)
                ++count[d][(u.morton >> (kDigitBits * d)) & (kBuckets - 1)];
        scratch.resize(updates.size());
        for (int d = 0; d < kDigits; ++d)
        {
            auto &c = count[d];
            if (std::any_of(c.begin(), c.end(), [&](std::size_t k) { return k == updates.size(); }))
                continue;  // every code has the same byte here
            std::size_t offset = 0;
            for (std::size_t &k : c)
                offset += std::exchange(k, offset);
            for (const Update &u : updates)
                scratch[c[(u.morton >> (kDigitBits * d)) & (kBuckets - 1)]++] = u;
            updates.swap(scratch);
        }
    }

    bool MapTree::aborts(const octomap::OcTreeNode *node, const Update &u) const
    {
        const float v = node->getLogOdds();
        if (u.set)
            return v == u.value;
        // OccupancyOcTreeBase::updateNode's early abort: no change once clamped
        return u.occupied ? v >= clamping_thres_max : v <= clamping_thres_min;
    }

    void MapTree::applySorted(const std::vector<Update> &updates)
    {
        if (updates.empty())
            return;
        bool createdRoot = false;
        if (!root)
        {
            root = new octomap::OcTreeNode();
            ++tree_size;
            createdRoot = true;
        }
        applyRecurs(root, createdRoot, 0, updates.data(), updates.data() + updates.size());
    }

    void MapTree::applyLeaf(octomap::OcTreeNode *node, bool justCreated, const Update &u)
    {
        if (!justCreated && !u.set && aborts(node, u))
            return;
        const bool occBefore = isNodeOccupied(node);
        if (u.set)
            node->setLogOdds(u.value);
        else
            updateNodeLogOdds(node, u.occupied ? prob_hit_log : prob_miss_log);
        if (u.cell)
            grid::setClamp(*u.cell, grid::clampFlag(*this, node->getLogOdds()));
        if (!use_change_detection)
            return;
        // the bookkeeping of OccupancyOcTreeBase::updateNodeRecurs
        if (justCreated)
            changed_keys.insert(std::make_pair(u.key, true));
        else if (occBefore != isNodeOccupied(node))
        {
            auto it = changed_keys.find(u.key);
            if (it == changed_keys.end())
                changed_keys.insert(std::make_pair(u.key, false));
            else if (!it->second)
                changed_keys.erase(it);
        }
    }

    void MapTree::applyRecurs(octomap::OcTreeNode *node, bool justCreated, unsigned depth,
                              const Update *begin, const Update *end)
    {
        if (depth == tree_depth)
        {
            applyLeaf(node, justCreated, *begin);  // keys are distinct: one update per leaf
            return;
        }
        if (!justCreated && !nodeHasChildren(node))
        {
            // A pruned leaf covering all these voxels: untouched if no update can change its
            // value (updateNode would find it and stop; setNodeValue would expand, set the same
            // value and prune again), otherwise expanded.
            bool all = true;
            for (const Update *u = begin; u != end && all; ++u)
                all = aborts(node, *u);
            if (all)
                return;
            expandNode(node);
        }
        const unsigned shift = 3 * (tree_depth - 1 - depth);
        for (const Update *b = begin; b != end;)
        {
            const unsigned pos = unsigned(b->morton >> shift) & 7u;
            const Update *e = b;
            while (e != end && (unsigned(e->morton >> shift) & 7u) == pos)
                ++e;
            bool created = false;
            if (!nodeChildExists(node, pos))
            {
                createNodeChild(node, pos);
                created = true;
            }
            applyRecurs(getNodeChild(node, pos), created, depth + 1, b, e);
            b = e;
        }
        if (!pruneNode(node))
            node->updateOccupancyChildren();
    }
}  // namespace hire
