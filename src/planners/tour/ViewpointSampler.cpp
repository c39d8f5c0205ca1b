#include "hire/planners/tour/ViewpointSampler.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace hire::planners
{
    const ParamTable<ViewpointParams> &ViewpointParams::table()
    {
        using P = ViewpointParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("view_radius_min", &P::radiusMin, R::closed(0, 20),
                      "ViewpointParams::radiusMin",
                      "nearest candidate ring around a cluster's centroid (m)")
                .real("view_radius_max", &P::radiusMax, R::closed(0, 20),
                      "ViewpointParams::radiusMax",
                      "farthest candidate ring, at least view_radius_min (m)")
                .integer("view_radial_steps", &P::radialSteps, R::closed(1, 100),
                         "ViewpointParams::radialSteps", "rings from the nearest to the farthest")
                .real("view_angular_step_deg", &P::angularStepDeg, R::closed(1, 180),
                      "ViewpointParams::angularStepDeg", "candidate spacing on a ring (deg)")
                .integer("view_height_steps", &P::heightSteps, R::closed(0, 20),
                         "ViewpointParams::heightSteps",
                         "candidate heights: the centroid's plus k * view_height_step, |k| <= this")
                .real("view_height_step", &P::heightStep, R::closed(0.05, 5),
                      "ViewpointParams::heightStep", "step of the candidate heights (m)")
                .integer("view_max_samples", &P::maxSamples, R::closed(1, 1e5),
                         "ViewpointParams::maxSamples", "cluster voxels tested per candidate")
                .real("min_visible_voxels", &P::minVisibleVoxels, R::closed(0, 1e6),
                      "ViewpointParams::minVisibleVoxels",
                      "views seeing fewer cluster voxels are dropped")
                .real("hfov_deg", &P::hfovDeg, R::open(0, 180), "ViewpointParams::hfovDeg",
                      "camera horizontal field of view (deg)")
                .real("vfov_deg", &P::vfovDeg, R::open(0, 180), "ViewpointParams::vfovDeg",
                      "camera vertical field of view (deg)")
                .real("range", &P::range, R::openClosed(0, 100), "ViewpointParams::range",
                      "camera range (m)");
        return t;
    }

    const ParamTable<ViewpointParams> &ViewpointParams::plannerTable()
    {
        // The camera follows the configured sensor (ExplorationPlanner::setCameraModel).
        static const ParamTable<ViewpointParams> t =
            table().without({"hfov_deg", "vfov_deg", "range"});
        return t;
    }

    void ViewpointParams::validate() const
    {
        table().check(*this);
        if (radiusMax < radiusMin)
            throw InvalidInput("ViewpointParams::radiusMax must be at least radiusMin");
    }

    ViewpointSampler::ViewpointSampler(const ViewpointParams &params) : params_(params)
    {
        params_.validate();
        tanH_ = std::tan(0.5 * params_.hfovDeg * M_PI / 180.0);
        tanV_ = std::tan(0.5 * params_.vfovDeg * M_PI / 180.0);
    }

    bool ViewpointSampler::lineOfSight(const OccupancyMap &map, const Vec3 &a,
                                       const Eigen::Vector3i &target)
    {
        // Amanatides & Woo voxel traversal from a to the target voxel's centre.
        Eigen::Vector3i cur;
        if (!map.toIndex(a, cur))
            return false;
        const double r = map.resolution();
        const Vec3 d = map.indexCenter(target) - a;
        const Vec3 corner = map.indexCenter(cur) - Vec3::Constant(0.5 * r);
        Eigen::Vector3i step;
        Vec3 tMax, tDelta;
        for (int i = 0; i < 3; ++i)
        {
            if (d[i] > 0)
            {
                step[i] = 1;
                tMax[i] = (corner[i] + r - a[i]) / d[i];
                tDelta[i] = r / d[i];
            }
            else if (d[i] < 0)
            {
                step[i] = -1;
                tMax[i] = (corner[i] - a[i]) / d[i];
                tDelta[i] = -r / d[i];
            }
            else
            {
                step[i] = 0;
                tMax[i] = kInfinity;
                tDelta[i] = kInfinity;
            }
        }
        const Eigen::Vector3i size = map.gridSize();
        while (cur != target)
        {
            int k = 0;
            if (tMax[1] < tMax[k])
                k = 1;
            if (tMax[2] < tMax[k])
                k = 2;
            if (tMax[k] > 1.0)
                break;  // reached the target's centre (numerically next to its voxel)
            cur[k] += step[k];
            tMax[k] += tDelta[k];
            if (cur == target)
                break;
            if ((cur.array() < 0).any() || (cur.array() >= size.array()).any() ||
                map.stateAt(cur) != VoxelState::Free)
                return false;
        }
        return true;
    }

    int ViewpointSampler::countVisible(const OccupancyMap &map, const Vec3 &p, double yaw,
                                       const std::vector<Eigen::Vector3i> &samples) const
    {
        const Vec3 fwd(std::cos(yaw), std::sin(yaw), 0.0), left(-std::sin(yaw), std::cos(yaw), 0.0);
        int seen = 0;
        for (const Eigen::Vector3i &v : samples)
        {
            const Vec3 d = map.indexCenter(v) - p;
            const double f = d.dot(fwd);
            if (f <= 0.0 || d.norm() > params_.range || std::abs(d.dot(left)) > f * tanH_ ||
                std::abs(d.z()) > f * tanV_)
                continue;
            if (lineOfSight(map, p, v))
                ++seen;
        }
        return seen;
    }

    std::optional<Viewpoint> ViewpointSampler::best(const OccupancyMap &map,
                                                    const FreeSpaceGrid &grid,
                                                    const GridSearch &reach,
                                                    const FrontierCluster &cluster) const
    {
        if (cluster.voxels.empty())
            return std::nullopt;
        // Even subsample of the cluster (voxels are in grid order).
        std::vector<Eigen::Vector3i> samples;
        const std::size_t n = cluster.voxels.size();
        const std::size_t m = std::min<std::size_t>(n, std::size_t(params_.maxSamples));
        for (std::size_t k = 0; k < m; ++k)
            samples.push_back(cluster.voxels[k * n / m]);
        const double scale = double(n) / double(m);

        std::optional<Viewpoint> best;
        double bestDistance = 0.0;
        std::unordered_set<FreeSpaceGrid::Cell> tried;
        const int angles = std::max(1, int(std::round(360.0 / params_.angularStepDeg)));
        const auto [zLow, zHigh] = grid.heightLimits();
        for (int h = -params_.heightSteps; h <= params_.heightSteps; ++h)
        {
            // The ring's height, clamped into the valid cells' heights (a candidate below the
            // planner's floor would snap to an invalid cell); where clamped, the rings start where
            // the vertical field of view reaches the centroid from there.
            const double wanted = cluster.centroid.z() + h * params_.heightStep;
            const double z = std::clamp(wanted, zLow, zHigh);
            const double shift =
                z != wanted
                    ? std::max(0.0, std::abs(z - cluster.centroid.z()) / tanV_ - params_.radiusMin)
                    : 0.0;
            for (int ri = 0; ri < params_.radialSteps; ++ri)
            {
                const double rad =
                    shift + (params_.radialSteps == 1
                                 ? params_.radiusMin
                                 : params_.radiusMin + (params_.radiusMax - params_.radiusMin) *
                                                           ri / (params_.radialSteps - 1));
                for (int a = 0; a < angles; ++a)
                {
                    const double phi = 2.0 * M_PI * a / angles;
                    const Vec3 q(cluster.centroid.x() + rad * std::cos(phi),
                                 cluster.centroid.y() + rad * std::sin(phi), z);
                    const FreeSpaceGrid::Cell cell = grid.nearestCell(q);
                    if (!tried.insert(cell).second || !std::isfinite(reach.distance(cell)))
                        continue;
                    const Vec3 p = grid.center(cell);
                    // Yaw toward the mean direction to the cluster's voxels.
                    Vec3 mean = Vec3::Zero();
                    for (const Eigen::Vector3i &v : samples)
                    {
                        const Vec3 d = map.indexCenter(v) - p;
                        if (d.squaredNorm() > 0.0)
                            mean += d.normalized();
                    }
                    const double yaw =
                        mean.head<2>().norm() > 1e-9 ? std::atan2(mean.y(), mean.x()) : phi + M_PI;
                    const double seen = countVisible(map, p, yaw, samples) * scale;
                    if (seen < params_.minVisibleVoxels)
                        continue;
                    // Coverage per unit of path cost factor: a view short of clearance must see
                    // proportionally more to win.
                    const double visible = seen / grid.costFactor(cell);
                    const double dist = (p - cluster.centroid).norm();
                    const bool better =
                        !best || visible > best->score ||
                        (visible == best->score &&
                         (dist < bestDistance || (dist == bestDistance && cell < best->cell)));
                    if (better)
                    {
                        best = Viewpoint{cell, p, yaw, visible, seen};
                        bestDistance = dist;
                    }
                }
            }
        }
        return best;
    }
}  // namespace hire::planners
