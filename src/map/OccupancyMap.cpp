// OccupancyMap core: construction, the dense state mirror kept in step with the octree through
// OctoMap's change detection, the change set of paper Sec. IV-C, setBox, point queries and the
// Euclidean distance field (dynamicEDT3D).
#include "hire/map/OccupancyMap.h"

#include <dynamicEDT3D/dynamicEDTOctomap.h>
#include <octomap/OcTree.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "MapGrid.h"
#include "MapTree.h"

namespace hire
{
    namespace
    {
        /// Voxels per batched tree walk in setBox (bounds its scratch memory to ~10 MB).
        constexpr std::size_t kSetBoxChunk = std::size_t(1) << 18;
    }  // namespace

    OccupancyMap::OccupancyMap(const MapParams &params) : params_(params)
    {
        params.validate();
        initGrid();
        auto tree = std::make_unique<MapTree>(params_.resolution);
        mapTree_ = tree.get();
        tree_ = std::move(tree);
        grid::applySensorModel(*tree_, params_.sensor);
        rebuildFromTree();
    }

    OccupancyMap::OccupancyMap(const MapParams &params, std::unique_ptr<MapTree> tree)
        : params_(params), mapTree_(tree.get())
    {
        tree_ = std::move(tree);
        params.validate();
        initGrid();
        rebuildFromTree();
    }

    OccupancyMap::~OccupancyMap() = default;

    void OccupancyMap::initGrid()
    {
        invRes_ = 1.0 / params_.resolution;
        const Box3 &b = params_.bounds;
        Eigen::Vector3i lo, hi;
        for (int i = 0; i < 3; ++i)
        {
            lo[i] = int(std::floor(b.min()[i] * invRes_ + grid::kSnapCells));
            hi[i] = std::max(lo[i], int(std::ceil(b.max()[i] * invRes_ - grid::kSnapCells)) - 1);
        }
        originCell_ = lo;
        size_ = hi - lo + Eigen::Vector3i::Ones();
        origin_ = lo.cast<double>() * params_.resolution;
        originKey_ = lo + Eigen::Vector3i::Constant(grid::kKeyOffset);
        const std::size_t n = std::size_t(size_.x()) * size_.y() * size_.z();
        if (n > params_.maxGridVoxels)
            throw InvalidInput("MapParams::bounds need " + std::to_string(n) +
                               " voxels, more than MapParams::maxGridVoxels");
    }

    void OccupancyMap::rebuildFromTree()
    {
        const std::size_t n = std::size_t(size_.x()) * size_.y() * size_.z();
        grid_.assign(n, std::uint8_t(VoxelState::Unknown));
        cells_.assign(n, grid::kClampNone);
        epoch_ = 0;
        scan_ = std::make_unique<ScanBuffers>();
        fieldChanges_ = std::make_unique<FieldChanges>();
        knownCount_ = 0;
        pending_.clear();

        const octomap::OcTreeKey kmin = grid::toKey(originKey_);
        const octomap::OcTreeKey kmax = grid::toKey(originKey_ + size_ - Eigen::Vector3i::Ones());
        const unsigned depth = tree_->getTreeDepth();
        for (auto it = tree_->begin_leafs_bbx(kmin, kmax), end = tree_->end_leafs_bbx(); it != end;
             ++it)
        {
            // A pruned leaf covers a cube of 2^(depth - d) voxels starting at its index key.
            const int side = 1 << (depth - it.getDepth());
            const Eigen::Vector3i k0 = grid::fromKey(it.getIndexKey());
            const Eigen::Vector3i lo = keyToIndex(k0).cwiseMax(Eigen::Vector3i::Zero());
            const Eigen::Vector3i hi = keyToIndex(k0 + Eigen::Vector3i::Constant(side - 1))
                                           .cwiseMin(size_ - Eigen::Vector3i::Ones());
            const VoxelState s =
                tree_->isNodeOccupied(*it) ? VoxelState::Occupied : VoxelState::Free;
            const std::uint32_t c = grid::clampFlag(*tree_, it->getLogOdds());
            for (int z = lo.z(); z <= hi.z(); ++z)
                for (int y = lo.y(); y <= hi.y(); ++y)
                    for (int x = lo.x(); x <= hi.x(); ++x)
                    {
                        const std::size_t lin = linear(Eigen::Vector3i(x, y, z));
                        grid_[lin] = std::uint8_t(s);
                        cells_[lin] = c;
                        ++knownCount_;
                    }
        }

        tree_->enableChangeDetection(true);
        tree_->resetChangeDetection();
        edt_.reset();
        if (params_.distanceField)
        {
            const Vec3 cmin = indexCenter(Eigen::Vector3i::Zero());
            const Vec3 cmax = indexCenter(size_ - Eigen::Vector3i::Ones());
            edt_ = std::make_unique<DynamicEDTOctomap>(float(params_.maxDistance), tree_.get(),
                                                       grid::toPoint(cmin), grid::toPoint(cmax),
                                                       params_.unknownAsOccupiedInDistance);
            edt_->update(false);  // the initial field (the constructor only copies occupancy)
        }
    }

    void OccupancyMap::setGrid(std::size_t lin, VoxelState s)
    {
        const auto old = VoxelState(grid_[lin]);
        if (old == s)
            return;
        auto it = pending_.find(lin);
        if (it == pending_.end())
            pending_.emplace(lin, old);
        else if (it->second == s)
            pending_.erase(it);  // back to the state it had when changes were last taken
        if (old == VoxelState::Unknown)
            ++knownCount_;
        else if (s == VoxelState::Unknown)
            --knownCount_;
        grid_[lin] = std::uint8_t(s);
    }

    void OccupancyMap::syncChanges()
    {
        // Read the keys first: DynamicEDTOctomap::update() consumes and resets them.
        for (auto it = tree_->changedKeysBegin(), end = tree_->changedKeysEnd(); it != end; ++it)
        {
            const Eigen::Vector3i idx = keyToIndex(grid::fromKey(it->first));
            if (!inGrid(idx))
                continue;
            const octomap::OcTreeNode *node = tree_->search(it->first);
            const VoxelState s = !node                         ? VoxelState::Unknown
                                 : tree_->isNodeOccupied(node) ? VoxelState::Occupied
                                                               : VoxelState::Free;
            setGrid(linear(idx), s);
        }
        // The distance field takes them when it is next read (updateDistanceField).
        if (edt_)
        {
            mapTree_->moveChangesTo(fieldChanges_->keys);
            fieldChanges_->pending.store(!fieldChanges_->keys.empty(), std::memory_order_release);
        }
        else
            tree_->resetChangeDetection();
    }

    void OccupancyMap::setBox(const Box3 &box, VoxelState state)
    {
        requireFinite(box.min(), "setBox box min corner");
        requireFinite(box.max(), "setBox box max corner");
        if (box.isEmpty())
            throw InvalidInput("setBox box is empty (min > max on some axis)");
        if (!(state == VoxelState::Unknown || state == VoxelState::Free ||
              state == VoxelState::Occupied))
            throw InvalidInput("setBox state is not a VoxelState");
        Eigen::Vector3i lo, hi;
        if (!grid::centreRange(box, invRes_, lo, hi))
            return;  // no voxel centre inside the box
        for (int i = 0; i < 3; ++i)
            if (lo[i] < -grid::kKeyOffset || hi[i] >= grid::kKeyOffset)
                throw InvalidInput("setBox box reaches beyond the octree's addressable space");
        const Eigen::Array3d span = (hi - lo).cast<double>().array() + 1.0;
        if (span.prod() > double(params_.maxGridVoxels))
            throw InvalidInput("setBox box covers more than MapParams::maxGridVoxels voxels");

        // Batched walks (MapTree) in chunks of bounded memory, instead of a setNodeValue per
        // voxel and a pass over the whole tree for the inner nodes.
        const bool unknown = state == VoxelState::Unknown;
        // For unknown: OctoMap records no change when a node is deleted and DynamicEDTOctomap
        // would search a deleted key, so the known voxels first take the state the distance
        // field gives unknown space, it absorbs that, then they are deleted and the mirror is
        // fixed by hand.
        const bool interimOcc =
            unknown ? params_.unknownAsOccupiedInDistance : state == VoxelState::Occupied;
        const float value =
            interimOcc ? tree_->getClampingThresMaxLog() : tree_->getClampingThresMinLog();
        std::vector<MapTree::Update> ups, scratch;
        auto flush = [&]()
        {
            MapTree::sortByMorton(ups, scratch);
            mapTree_->applySorted(ups);
            syncChanges();
            if (unknown)
                updateDistanceField();  // before the deletion: it would search deleted keys
            for (const MapTree::Update &u : ups)
            {
                if (!unknown)
                    break;
                grid::deleteVoxel(*tree_, u.key);
                if (u.cell)
                {
                    setGrid(std::size_t(u.cell - cells_.data()), VoxelState::Unknown);
                    grid::setClamp(*u.cell, grid::kClampNone);
                }
            }
            ups.clear();
        };
        const Eigen::Vector3i koff = Eigen::Vector3i::Constant(grid::kKeyOffset);
        for (int z = lo.z(); z <= hi.z(); ++z)
            for (int y = lo.y(); y <= hi.y(); ++y)
                for (int x = lo.x(); x <= hi.x(); ++x)
                {
                    const Eigen::Vector3i key = Eigen::Vector3i(x, y, z) + koff;
                    const octomap::OcTreeKey k = grid::toKey(key);
                    if (unknown && !tree_->search(k))
                        continue;  // unknown already
                    const Eigen::Vector3i idx = keyToIndex(key);
                    std::uint32_t *cell = inGrid(idx) ? &cells_[linear(idx)] : nullptr;
                    ups.push_back({MapTree::mortonCode(k), k, false, cell, true, value});
                    if (ups.size() >= kSetBoxChunk)
                        flush();
                }
        flush();
        if (unknown)
            tree_->resetChangeDetection();  // deletions are not tracked; nothing else pending
    }

    std::vector<VoxelChange> OccupancyMap::takeChanges()
    {
        std::vector<std::pair<std::size_t, VoxelState>> order(pending_.begin(), pending_.end());
        std::sort(order.begin(), order.end(),
                  [](const auto &a, const auto &b) { return a.first < b.first; });
        std::vector<VoxelChange> out;
        out.reserve(order.size());
        const std::size_t sx = std::size_t(size_.x()), sxy = sx * std::size_t(size_.y());
        for (const auto &[lin, prev] : order)
        {
            const Eigen::Vector3i idx(int(lin % sx), int((lin % sxy) / sx), int(lin / sxy));
            out.push_back(VoxelChange{indexCenter(idx), prev, VoxelState(grid_[lin])});
        }
        pending_.clear();
        return out;
    }

    bool OccupancyMap::toIndex(const Vec3 &p, Eigen::Vector3i &idx) const
    {
        bool inside = p.allFinite();
        for (int i = 0; i < 3; ++i)
        {
            // floor first, then shift by the integer origin: exactly OctoMap's key arithmetic
            const double c = inside ? std::floor(p[i] * invRes_) - originCell_[i] : -1.0;
            inside = inside && c >= 0.0 && c < size_[i];
            idx[i] = int(std::clamp(c, -1.0, double(size_[i])));
        }
        return inside;
    }

    Vec3 OccupancyMap::indexCenter(const Eigen::Vector3i &idx) const
    {
        return ((originCell_ + idx).cast<double>().array() + 0.5).matrix() * params_.resolution;
    }

    const std::uint8_t *OccupancyMap::gridLayer(int z) const
    {
        if (z < 0 || z >= size_.z())
            throw InvalidInput("gridLayer z " + std::to_string(z) + " is outside the grid's " +
                               std::to_string(size_.z()) + " layers");
        return &grid_[linear(Eigen::Vector3i(0, 0, z))];
    }

    VoxelState OccupancyMap::state(const Vec3 &p) const
    {
        requireFinite(p, "state query point");
        Eigen::Vector3i idx;
        if (toIndex(p, idx))
            return VoxelState(grid_[linear(idx)]);
        octomap::OcTreeKey key;
        if (!grid::pointToKey(*tree_, p, key))
            return VoxelState::Unknown;
        const octomap::OcTreeNode *node = tree_->search(key);
        if (!node)
            return VoxelState::Unknown;
        return tree_->isNodeOccupied(node) ? VoxelState::Occupied : VoxelState::Free;
    }

    double OccupancyMap::voxelVolume() const
    {
        return std::pow(params_.resolution, 3);
    }

    double OccupancyMap::exploredVolume(const Box3 &region) const
    {
        requireFinite(region.min(), "exploredVolume region min corner");
        requireFinite(region.max(), "exploredVolume region max corner");
        Eigen::Vector3i lo, hi;
        if (region.isEmpty() || !grid::centreRange(region, invRes_, lo, hi))
            return 0.0;
        const double voxel = voxelVolume();
        const Eigen::Vector3i glo = lo - originCell_, ghi = hi - originCell_;
        std::size_t count = 0;
        if (inGrid(glo) && inGrid(ghi))
        {
            for (int z = glo.z(); z <= ghi.z(); ++z)
                for (int y = glo.y(); y <= ghi.y(); ++y)
                {
                    const std::uint8_t *row = &grid_[linear(Eigen::Vector3i(glo.x(), y, z))];
                    for (int x = 0; x <= ghi.x() - glo.x(); ++x)
                        count += row[x] != std::uint8_t(VoxelState::Unknown);
                }
            return double(count) * voxel;
        }
        // Region leaves the mirror: count the octree's leaves voxel by voxel.
        const Eigen::Vector3i koff = Eigen::Vector3i::Constant(grid::kKeyOffset);
        const Eigen::Vector3i kmin = (lo + koff).cwiseMax(0);
        const Eigen::Vector3i kmax = (hi + koff).cwiseMin(2 * grid::kKeyOffset - 1);
        if ((kmin.array() > kmax.array()).any())
            return 0.0;
        const unsigned depth = tree_->getTreeDepth();
        for (auto it = tree_->begin_leafs_bbx(grid::toKey(kmin), grid::toKey(kmax)),
                  end = tree_->end_leafs_bbx();
             it != end; ++it)
        {
            const int side = 1 << (depth - it.getDepth());
            const Eigen::Vector3i k0 = grid::fromKey(it.getIndexKey());
            const Eigen::Vector3i a = k0.cwiseMax(kmin);
            const Eigen::Vector3i b = (k0 + Eigen::Vector3i::Constant(side - 1)).cwiseMin(kmax);
            if ((a.array() <= b.array()).all())
                count += std::size_t((b - a + Eigen::Vector3i::Ones()).cast<long long>().prod());
        }
        return double(count) * voxel;
    }

    Box3 OccupancyMap::knownBounds() const
    {
        if (!tree_->getRoot())
            return Box3();
        Vec3 lo, hi;
        tree_->getMetricMin(lo.x(), lo.y(), lo.z());
        tree_->getMetricMax(hi.x(), hi.y(), hi.z());
        return Box3(lo, hi);
    }

    std::size_t OccupancyMap::knownVoxelsOutsideBounds() const
    {
        const unsigned depth = tree_->getTreeDepth();
        std::size_t inTree = 0;
        for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it)
            inTree += std::size_t(1) << (3 * (depth - it.getDepth()));
        return inTree - knownCount_;
    }

    void OccupancyMap::updateDistanceField() const
    {
        // Deferred from every scan to the next read: one incremental update per planning round
        // absorbs the changes of many scans (a voxel that changed in several counts once, and
        // the wavefronts of neighbouring changes are propagated together). The field is the
        // same. Double-checked under a lock so that concurrent const readers stay safe.
        FieldChanges &fc = *fieldChanges_;
        if (!edt_ || !fc.pending.load(std::memory_order_acquire))
            return;
        const std::lock_guard<std::mutex> lock(fc.mutex);
        if (!fc.pending.load(std::memory_order_relaxed))
            return;
        mapTree_->restoreChanges(fc.keys);
        // Squared cell distances only: the square root is taken per query in distance().
        edt_->update(false);
        fc.pending.store(false, std::memory_order_release);
    }

    double OccupancyMap::distance(const Vec3 &p) const
    {
        requireFinite(p, "distance query point");
        updateDistanceField();
        Eigen::Vector3i idx;
        if (!edt_ || !toIndex(p, idx))
            return params_.maxDistance;
        return fieldDistance(idx);
    }

    double OccupancyMap::fieldDistance(const Eigen::Vector3i &idx) const
    {
        const int sq = edt_->getSquaredDistanceInCells(grid::toPoint(indexCenter(idx)));
        if (sq < 0)  // DynamicEDTOctomap's "outside the map" value
            return params_.maxDistance;
        return std::min(std::sqrt(double(sq)) * params_.resolution, params_.maxDistance);
    }

    void OccupancyMap::distanceStencil(const Vec3 &p, double c[2][2][2], Vec3 &f) const
    {
        requireFinite(p, "distance query point");
        updateDistanceField();
        const Vec3 u = p / params_.resolution - Vec3::Constant(0.5);
        const Vec3 base = u.array().floor();
        f = u - base;
        // Voxel floor(u) as a grid cell: toIndex of its centre (floor((k + 1/2)) = k exactly).
        // (Clamped first: far outside the grid, the int conversion would overflow.)
        const double far = double(std::numeric_limits<int>::max() / 2);
        const Eigen::Vector3i first =
            base.cwiseMax(Vec3::Constant(-far)).cwiseMin(Vec3::Constant(far)).cast<int>() -
            originCell_;
        for (int ix = 0; ix < 2; ++ix)
            for (int iy = 0; iy < 2; ++iy)
                for (int iz = 0; iz < 2; ++iz)
                {
                    const Eigen::Vector3i idx = first + Eigen::Vector3i(ix, iy, iz);
                    const bool inside =
                        (idx.array() >= 0).all() && (idx.array() < size_.array()).all();
                    c[ix][iy][iz] = edt_ && inside ? fieldDistance(idx) : params_.maxDistance;
                }
    }

    Vec3 OccupancyMap::distanceGradient(const Vec3 &p) const
    {
        requireFinite(p, "distance gradient query point");
        const double h = params_.resolution;
        Vec3 g;
        for (int i = 0; i < 3; ++i)
        {
            const Vec3 e = Vec3::Unit(i) * h;
            g[i] = (distance(p + e) - distance(p - e)) / (2.0 * h);
        }
        return g;
    }
}  // namespace hire
