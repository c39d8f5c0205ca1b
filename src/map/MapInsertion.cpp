// OccupancyMap sensor integration: depth images and point clouds (the map update that precedes
// every planning iteration, paper Sec. IV), with OctoMap's ray casting and sensor model.
#include <octomap/OcTree.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "MapGrid.h"
#include "MapTree.h"
#include "RayTrace.h"
#include "hire/map/OccupancyMap.h"

namespace hire
{
    namespace
    {
        /// Largest deviation of R^T R from identity accepted for a camera pose.
        constexpr double kRigidTolerance = 1e-6;

        /// How far along its ray a hit's end voxel is looked up, in voxel sizes: a surface point
        /// on the face between two voxels belongs to the one the ray enters there, the voxel
        /// behind the surface. Ground truth built of voxels (OctoMap worlds) or of boxes at round
        /// coordinates puts every return on a face, where the float coordinate falls on either
        /// side at random: half the returns would mark the free voxel in front of the surface
        /// occupied, narrowing every opening by a voxel on each side. Well above float
        /// precision at a map's coordinates, far below any sensor's accuracy.
        constexpr double kFaceStep = 1e-3;

        /// p, at range r from origin, moved kFaceStep voxels further along its ray (p itself at
        /// the origin). The callers know r already.
        Vec3 behindFace(const Vec3 &origin, const Vec3 &p, double r, double resolution)
        {
            return r > 0.0 ? Vec3(p + (p - origin) * (kFaceStep * resolution / r)) : p;
        }

        void requireRanges(double minRange, double maxRange)
        {
            if (!(std::isfinite(minRange) && std::isfinite(maxRange)))
                throw InvalidInput("minRange and maxRange must be finite");
            if (!(minRange > 0.0))
                throw InvalidInput("minRange must be positive, got " + std::to_string(minRange));
            if (!(minRange < maxRange))
                throw InvalidInput("minRange (" + std::to_string(minRange) +
                                   ") must be below maxRange (" + std::to_string(maxRange) + ")");
        }

        /// Per pixel (camera-frame surface points pts, NaN where a pixel saw none): whether its
        /// ray meets the surface more obliquely than acos(cosMin) from the normal the pixel and
        /// its right (else left) and lower (else upper) neighbours span. A pixel without such
        /// neighbours sits on a silhouette, where rays skim a surface, and one without a surface
        /// says nothing of what its ray crossed: both count as grazing.
        std::vector<char> grazingPixels(const std::vector<Vec3> &pts, int width, int height,
                                        double cosMin)
        {
            std::vector<char> grazing(pts.size(), 1);
            const auto index = [width](int u, int v)
            { return std::size_t(v) * std::size_t(width) + std::size_t(u); };
            const auto at = [&](int u, int v) -> const Vec3 *
            {
                if (u < 0 || v < 0 || u >= width || v >= height)
                    return nullptr;
                const Vec3 &q = pts[index(u, v)];
                return std::isfinite(q.z()) ? &q : nullptr;
            };
            for (int v = 0; v < height; ++v)
                for (int u = 0; u < width; ++u)
                {
                    const Vec3 *p = at(u, v);
                    if (p == nullptr)
                        continue;
                    const Vec3 *r = at(u + 1, v), *l = at(u - 1, v), *d = at(u, v + 1),
                               *up = at(u, v - 1);
                    if ((r == nullptr && l == nullptr) || (d == nullptr && up == nullptr))
                        continue;
                    const Vec3 a = r != nullptr ? *r - *p : *p - *l;
                    const Vec3 b = d != nullptr ? *d - *p : *p - *up;
                    const Vec3 n = a.cross(b);
                    grazing[index(u, v)] = std::abs(n.dot(*p)) < cosMin * n.norm() * p->norm();
                }
            return grazing;
        }
    }  // namespace

    void OccupancyMap::insertDepthImage(const DepthImage &image, const CameraIntrinsics &k,
                                        const Eigen::Isometry3d &T_world_optical, double minRange,
                                        double maxRange)
    {
        k.validate();
        if (image.width != k.width || image.height != k.height)
            throw InvalidInput("depth image size " + std::to_string(image.width) + " x " +
                               std::to_string(image.height) + " does not match the intrinsics' " +
                               std::to_string(k.width) + " x " + std::to_string(k.height));
        const std::size_t n = std::size_t(k.width) * std::size_t(k.height);
        if (image.depth.size() != n)
            throw InvalidInput("depth image holds " + std::to_string(image.depth.size()) +
                               " depth values, expected width x height = " + std::to_string(n));
        if (!T_world_optical.matrix().allFinite())
            throw InvalidInput("camera pose T_world_optical must be finite (got NaN or infinity)");
        const Eigen::Matrix3d R = T_world_optical.linear();
        if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() >
            kRigidTolerance)
            throw InvalidInput("camera pose T_world_optical must be a rigid transform");
        requireRanges(minRange, maxRange);
        for (std::size_t i = 0; i < n; ++i)
            if (image.depth[i] < 0.0f)
                throw InvalidInput("depth image pixel (" + std::to_string(i % k.width) + ", " +
                                   std::to_string(i / k.width) + ") has negative depth");

        std::vector<Vec3> hits, clears;
        hits.reserve(n);
        const double cosMin = std::cos(params_.sensor.grazingIncidenceDeg * M_PI / 180.0);
        const bool judgeIncidence = params_.sensor.grazingIncidenceDeg < 90.0;
        // camera-frame surface points by pixel (NaN: none), for the incidence of each ray
        std::vector<Vec3> surface(judgeIncidence ? n : 0,
                                  Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
        std::vector<std::size_t> hitPixel, clearPixel;  // each ray's pixel, when judged
        hitPixel.reserve(judgeIncidence ? n : 0);
        const Vec3 origin = T_world_optical.translation();
        for (int v = 0; v < k.height; ++v)
            for (int u = 0; u < k.width; ++u)
            {
                const double d = image.at(u, v);
                // optical ray of the pixel centre at unit z-depth; the ranges bound the distance
                // along it (z-depth times its length): a no-return pixel cleared to z-depth
                // maxRange would reach past the camera's range, through walls it never saw
                const Vec3 ray((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
                const double length = ray.norm();
                const double farDepth = maxRange / length;
                const std::size_t i = std::size_t(v) * std::size_t(k.width) + std::size_t(u);
                // a surface, near or beyond the range (ignored pixels, people's, show none)
                if (judgeIncidence && std::isfinite(d) && d * length >= minRange)
                    surface[i] = ray * d;
                if (!std::isfinite(d) || d == 0.0 || d > farDepth)
                {
                    clears.push_back(T_world_optical * (ray * farDepth));  // no return: clear
                    if (judgeIncidence)
                        clearPixel.push_back(i);
                }
                else if (d * length >= minRange)
                {
                    hits.push_back(behindFace(origin, T_world_optical * (ray * d), d * length,
                                              params_.resolution));
                    if (judgeIncidence)
                        hitPixel.push_back(i);
                }
                // closer than minRange: ignored
            }
        GrazingRays grazing;
        if (judgeIncidence)
        {
            const std::vector<char> byPixel = grazingPixels(surface, k.width, k.height, cosMin);
            for (const std::size_t i : hitPixel)
                grazing.hits.push_back(byPixel[i]);
            for (const std::size_t i : clearPixel)
                grazing.clears.push_back(byPixel[i]);
        }
        integrate(origin, hits, clears, grazing);
    }

    void OccupancyMap::insertPointCloud(const std::vector<Vec3> &points, const Vec3 &origin,
                                        double maxRange)
    {
        requireFinite(origin, "point cloud origin");
        if (!(std::isfinite(maxRange) && maxRange > 0.0))
            throw InvalidInput("point cloud maxRange must be positive and finite, got " +
                               std::to_string(maxRange));
        for (std::size_t i = 0; i < points.size(); ++i)
            requireFinite(points[i], "point cloud point " + std::to_string(i));

        std::vector<Vec3> hits, clears;
        hits.reserve(points.size());
        for (const Vec3 &p : points)
        {
            const double r = (p - origin).norm();
            if (r <= maxRange)
                hits.push_back(behindFace(origin, p, r, params_.resolution));
            else
                clears.push_back(origin + (p - origin) * (maxRange / r));
        }
        integrate(origin, hits, clears);
    }

    namespace
    {
        /// Queues the update of key unless its voxel is already clamped in the update's
        /// direction: OctoMap would leave it unchanged (OccupancyOcTreeBase::updateNode's early
        /// abort).
        inline void queueUpdate(ScanBuffers &buf, const octomap::OcTreeKey &key, bool occ,
                                std::uint32_t *cell)
        {
            if ((*cell & grid::kClampMask) != (occ ? grid::kClampHigh : grid::kClampLow))
                buf.updates.push_back({MapTree::mortonCode(key), key, occ, cell});
        }
    }  // namespace

    void OccupancyMap::integrate(const Vec3 &origin, const std::vector<Vec3> &hits,
                                 const std::vector<Vec3> &clears, const GrazingRays &grazing)
    {
        const std::uint32_t freeTag = beginScan();
        // End cells first: within one scan a voxel that ends some ray is occupied even when
        // other rays pass through it (as OccupancyOcTreeBase::computeUpdate decides).
        markEndCells(hits, freeTag | grid::kOccupiedBit);
        markRays(origin, hits, clears, grazing, freeTag);
        queueOutsideUpdates();
        // One batched tree walk in octree order.
        ScanBuffers &buf = *scan_;
        MapTree::sortByMorton(buf.updates, buf.sortScratch);
        mapTree_->applySorted(buf.updates);
        syncChanges();
    }

    std::uint32_t OccupancyMap::beginScan()
    {
        if (epoch_ >= grid::kMaxEpoch)
        {
            for (std::uint32_t &c : cells_)
                c &= grid::kClampMask;  // forget old scans, keep the clamp cache
            epoch_ = 0;
        }
        ++epoch_;
        ScanBuffers &buf = *scan_;
        buf.updates.clear();
        buf.outsideOcc.clear();
        buf.outsideFree.clear();
        return epoch_ << grid::kEpochShift;
    }

    void OccupancyMap::markEndCells(const std::vector<Vec3> &hits, std::uint32_t occTag)
    {
        ScanBuffers &buf = *scan_;
        for (const Vec3 &p : hits)
        {
            octomap::OcTreeKey key;
            const octomap::point3d q = grid::toPoint(p);
            if (!grid::withinTree(*tree_, q) || !tree_->coordToKeyChecked(q, key))
                continue;
            const Eigen::Vector3i idx = keyToIndex(grid::fromKey(key));
            if (!inGrid(idx))
            {
                if (params_.mapBeyondBounds)
                    buf.outsideOcc.push_back({MapTree::mortonCode(key), key, true, nullptr});
                continue;
            }
            std::uint32_t &cell = cells_[linear(idx)];
            if ((cell & ~grid::kClampMask) != occTag)
            {
                cell = occTag | (cell & grid::kClampMask);
                queueUpdate(buf, key, true, &cell);
            }
        }
    }

    /// Every cell from the origin up to (not including) each ray's end cell is free, but a
    /// grazing ray leaves the cells the map holds occupied as they are.
    void OccupancyMap::markRays(const Vec3 &origin, const std::vector<Vec3> &hits,
                                const std::vector<Vec3> &clears, const GrazingRays &grazing,
                                std::uint32_t freeTag)
    {
        ScanBuffers &buf = *scan_;
        bool freesOccupied = true;  // the ray being traced
        auto visitFree = [&](const octomap::OcTreeKey &key, std::size_t lin)
        {
            if (lin == grid::kOutsideGrid)
            {
                buf.outsideFree.push_back({MapTree::mortonCode(key), key, false, nullptr});
                return;
            }
            std::uint32_t &cell = cells_[lin];
            if ((cell >> grid::kEpochShift) == epoch_)  // seen in this scan
                return;
            if (!freesOccupied && VoxelState(grid_[lin]) == VoxelState::Occupied)
                return;  // another ray of this scan may still free it
            cell = freeTag | (cell & grid::kClampMask);
            queueUpdate(buf, key, false, &cell);
        };
        const grid::GridFrame frame{originKey_, size_};
        const octomap::point3d o = grid::toPoint(origin);
        const bool gridOnly = !params_.mapBeyondBounds;
        const auto trace = [&](const std::vector<Vec3> &ends, const std::vector<char> &flags)
        {
            for (std::size_t i = 0; i < ends.size(); ++i)
            {
                freesOccupied = flags.empty() || !flags[i];
                grid::traceRay(*tree_, o, grid::toPoint(ends[i]), frame, visitFree, gridOnly);
            }
        };
        trace(hits, grazing.hits);
        trace(clears, grazing.clears);
    }

    /// Voxels beyond the grid have no cell words: deduplicated by sorting, an occupied one
    /// taking precedence over a free one of the same key.
    void OccupancyMap::queueOutsideUpdates()
    {
        ScanBuffers &buf = *scan_;
        auto byMorton = [](const MapTree::Update &a, const MapTree::Update &b)
        { return a.morton < b.morton; };
        auto sameKey = [](const MapTree::Update &a, const MapTree::Update &b)
        { return a.morton == b.morton; };
        for (auto *v : {&buf.outsideOcc, &buf.outsideFree})
        {
            MapTree::sortByMorton(*v, buf.sortScratch);  // equal codes: identical updates
            v->erase(std::unique(v->begin(), v->end(), sameKey), v->end());
        }
        for (const MapTree::Update &u : buf.outsideFree)
            if (!std::binary_search(buf.outsideOcc.begin(), buf.outsideOcc.end(), u, byMorton))
                buf.updates.push_back(u);
        buf.updates.insert(buf.updates.end(), buf.outsideOcc.begin(), buf.outsideOcc.end());
    }
}  // namespace hire
