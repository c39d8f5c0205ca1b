// Deleting single voxels from an octomap::OcTree (making them unknown again).
//
// OcTreeBaseImpl::deleteNode() cannot be used: when a node loses its last child, the node is
// deleted while its (now empty) child array is still allocated, which trips the assertion in
// ~OcTreeDataNode() of Debian's liboctomap (built with assertions) and leaks otherwise. Here a
// node about to be removed is first made collapsible (eight equal leaf children) and pruned,
// which releases the array through OctoMap's public API, and only then deleted.
#include <array>

#include "MapGrid.h"

namespace hire::grid
{
    bool deleteVoxel(octomap::OcTree &tree, const octomap::OcTreeKey &key)
    {
        octomap::OcTreeNode *root = tree.getRoot();
        if (!root)
            return false;
        const unsigned depth = tree.getTreeDepth();
        std::array<octomap::OcTreeNode *, 17> path{};  // path[d]: node at depth d
        std::array<unsigned, 16> pos{};                // child index taken below depth d
        path[0] = root;
        for (unsigned d = 0; d < depth; ++d)
        {
            octomap::OcTreeNode *node = path[d];
            pos[d] = octomap::computeChildIdx(key, int(depth - 1 - d));
            if (!tree.nodeChildExists(node, pos[d]))
            {
                if (tree.nodeHasChildren(node))
                    return false;       // the voxel is unknown already
                tree.expandNode(node);  // a pruned leaf covering the voxel
            }
            path[d + 1] = tree.getNodeChild(node, pos[d]);
        }
        // path[depth] is a leaf without a child array: deleting it is safe.
        tree.deleteNodeChild(path[depth - 1], pos[depth - 1]);
        unsigned d = depth - 1;
        while (d > 0 && !tree.nodeHasChildren(path[d]))
        {
            // Empty child array left behind: refill with equal leaves and prune to free it.
            octomap::OcTreeNode *node = path[d];
            for (unsigned i = 0; i < 8; ++i)
                tree.createNodeChild(node, i)->setLogOdds(0.0f);
            tree.pruneNode(node);
            tree.deleteNodeChild(path[d - 1], pos[d - 1]);
            --d;
        }
        if (d == 0 && !tree.nodeHasChildren(root))
        {
            tree.clear();  // frees the root and its array; a childless root would read as known
            return true;
        }
        for (unsigned k = d + 1; k-- > 0;)  // fix inner occupancy up to the root
            path[k]->updateOccupancyChildren();
        return true;
    }
}  // namespace hire::grid
