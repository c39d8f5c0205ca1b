// The OcTree the map owns: an octomap::OcTree (so it reads, writes and is seen as one) with a
// batched update. Sequential OcTree::updateNode() calls each descend 16 levels, search the key
// first, and re-check pruning and inner occupancy at every level; one scan updates tens of
// thousands of voxels that share most of those inner nodes. applySorted() walks the tree once
// in octree (Morton) order instead and re-evaluates every inner node once, with exactly the
// per-voxel semantics of updateNode(key, occupied, lazy_eval = false), or of setNodeValue for
// "set" updates: clamped voxels are left alone, pruned leaves are expanded, new voxels and
// occupancy flips are recorded for change detection, and inner nodes are pruned when possible
// or given their children's maximum.
#ifndef HIRE_SRC_MAP_MAP_TREE_H
#define HIRE_SRC_MAP_MAP_TREE_H

#include <octomap/OcTree.h>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

namespace hire
{
    class MapTree : public octomap::OcTree
    {
    public:
        explicit MapTree(double resolution) : octomap::OcTree(resolution) {}

        /// One voxel update: a scan's hit or pass-through, or a set (setBox).
        struct Update
        {
            std::uint64_t morton;  ///< octree order of key (mortonCode)
            octomap::OcTreeKey key;
            bool occupied;        ///< hit (probHit) or pass-through (probMiss)
            std::uint32_t *cell;  ///< the voxel's OccupancyMap::cells_ word, or null
            bool set{false};      ///< set the log-odds to value instead (setNodeValue)
            float value{0.0f};    ///< log-odds for set, within the clamping thresholds
        };

        /// Interleaves the key bits (z y x, most significant level first): sorting by this code
        /// orders keys as a depth-first walk of the octree.
        static std::uint64_t mortonCode(const octomap::OcTreeKey &key);

        /// Applies updates sorted by morton with distinct keys (see the file comment).
        void applySorted(const std::vector<Update> &updates);
        /// Sorts updates by morton (stable LSD radix sort on bytes, skipping bytes that all codes
        /// share: a scan's keys span a few metres, so most of the 48 bits are constant); scratch
        /// is working space. The order of std::sort for distinct codes (equal ones keep their
        /// order), in linear time.
        static void sortByMorton(std::vector<Update> &updates, std::vector<Update> &scratch);
        /// Moves the keys change detection recorded into pending (merged by key) and resets it.
        void moveChangesTo(octomap::KeyBoolMap &pending)
        {
            if (pending.empty())
                pending.swap(changed_keys);
            else
                pending.insert(changed_keys.begin(), changed_keys.end());
            changed_keys.clear();
        }
        /// Hands pending keys back to change detection (empty before), leaving pending empty.
        void restoreChanges(octomap::KeyBoolMap &pending)
        {
            changed_keys.swap(pending);
            pending.clear();
        }

    private:
        void applyRecurs(octomap::OcTreeNode *node, bool justCreated, unsigned depth,
                         const Update *begin, const Update *end);
        void applyLeaf(octomap::OcTreeNode *node, bool justCreated, const Update &u);
        /// True when the update cannot change a voxel holding node's value.
        bool aborts(const octomap::OcTreeNode *node, const Update &u) const;
    };

    /// Octree keys whose voxels changed (OctoMap change detection) not yet taken by the
    /// distance field.
    struct FieldChanges
    {
        octomap::KeyBoolMap keys;
        std::atomic<bool> pending{false};  ///< keys is not empty (set by writers only)
        std::mutex mutex;                  ///< serialises the deferred update among readers
    };

    /// Scratch space of OccupancyMap::integrate(), kept between scans to avoid reallocation.
    struct ScanBuffers
    {
        std::vector<MapTree::Update> updates, sortScratch;
        /// voxels beyond the dense grid (no stamps there): collected, then sorted and deduplicated
        std::vector<MapTree::Update> outsideOcc, outsideFree;
    };
}  // namespace hire

#endif
