// OccupancyMap sensor integration: depth images and point clouds (the map update that precedes
// every planning iteration, paper Sec. IV), with OctoMap's ray casting and sensor model.
#include <octomap/OcTree.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "MapGrid.h"
#include "MapTree.h"
#include "hire/map/OccupancyMap.h"

namespace hire
{
    namespace
    {
        /// Largest deviation of R^T R from identity accepted for a camera pose.
        constexpr double kRigidTolerance = 1e-6;
        constexpr std::size_t kOutside = std::numeric_limits<std::size_t>::max();

        struct KeyCell
        {
            octomap::OcTreeKey key;
            std::size_t lin;  ///< grid cell, kOutside when the voxel lies outside the mirror
        };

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
        const Vec3 origin = T_world_optical.translation();
        for (int v = 0; v < k.height; ++v)
            for (int u = 0; u < k.width; ++u)
            {
                const double d = image.at(u, v);
                // optical ray of the pixel centre at unit z-depth
                const Vec3 ray((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
                if (!std::isfinite(d) || d == 0.0 || d > maxRange)
                    clears.push_back(T_world_optical * (ray * maxRange));  // no return: clear
                else if (d >= minRange)
                    hits.push_back(T_world_optical * (ray * d));
                // closer than minRange: ignored
            }
        integrate(origin, hits, clears);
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
                hits.push_back(p);
            else
                clears.push_back(origin + (p - origin) * (maxRange / r));
        }
        integrate(origin, hits, clears);
    }

    void OccupancyMap::integrate(const Vec3 &origin, const std::vector<Vec3> &hits,
                                 const std::vector<Vec3> &clears)
    {
        // Scan stamps: epoch_ marks "free this scan", epoch_ + 1 "occupied this scan".
        if (epoch_ >= std::numeric_limits<std::uint32_t>::max() - 2)
        {
            std::fill(stamp_.begin(), stamp_.end(), 0u);
            epoch_ = 0;
        }
        epoch_ += 2;
        const std::uint32_t freeMark = epoch_, occMark = epoch_ + 1;

        auto cellOf = [this](const octomap::OcTreeKey &key)
        {
            const Eigen::Vector3i idx = keyToIndex(grid::fromKey(key));
            return inGrid(idx) ? linear(idx) : kOutside;
        };

        std::vector<KeyCell> occupied, free;
        octomap::KeySet outsideOcc, outsideFree;  // voxels beyond the mirror: hashed
        for (const Vec3 &p : hits)
        {
            octomap::OcTreeKey key;
            if (!tree_->coordToKeyChecked(grid::toPoint(p), key))
                continue;
            const std::size_t lin = cellOf(key);
            if (lin == kOutside)
                outsideOcc.insert(key);
            else if (stamp_[lin] != occMark)
            {
                stamp_[lin] = occMark;
                occupied.push_back({key, lin});
            }
        }

        // OctoMap's 3-D DDA, as in OccupancyOcTreeBase::computeUpdate: the origin cell and every
        // cell up to (not including) the end cell are observed free.
        const octomap::point3d o = grid::toPoint(origin);
        octomap::KeyRay ray;
        auto traverse = [&](const Vec3 &end)
        {
            if (!tree_->computeRayKeys(o, grid::toPoint(end), ray))
                return;
            for (const octomap::OcTreeKey &key : ray)
            {
                const std::size_t lin = cellOf(key);
                if (lin == kOutside)
                {
                    if (!outsideOcc.count(key))
                        outsideFree.insert(key);
                }
                else if (stamp_[lin] < freeMark)  // not yet seen in this scan
                {
                    stamp_[lin] = freeMark;
                    free.push_back({key, lin});
                }
            }
        };
        for (const Vec3 &p : hits)
            traverse(p);
        for (const Vec3 &p : clears)
            traverse(p);

        // One batched tree walk in octree order. Voxels already clamped in the update's
        // direction are dropped here: OctoMap would leave them unchanged anyway.
        std::vector<MapTree::Update> updates;
        updates.reserve(free.size() + occupied.size() + outsideFree.size() + outsideOcc.size());
        auto add = [&](const octomap::OcTreeKey &key, bool occ, std::uint8_t *clamp)
        {
            if (!clamp || *clamp != (occ ? grid::kClampHigh : grid::kClampLow))
                updates.push_back({MapTree::mortonCode(key), key, occ, clamp});
        };
        for (const KeyCell &c : free)
            add(c.key, false, &clamp_[c.lin]);
        for (const KeyCell &c : occupied)
            add(c.key, true, &clamp_[c.lin]);
        for (const octomap::OcTreeKey &key : outsideFree)
            add(key, false, nullptr);
        for (const octomap::OcTreeKey &key : outsideOcc)
            add(key, true, nullptr);
        std::sort(updates.begin(), updates.end(),
                  [](const MapTree::Update &a, const MapTree::Update &b)
                  { return a.morton < b.morton; });
        mapTree_->applySorted(updates);
        syncChanges();
    }
}  // namespace hire
