#include "hire/sim/StaticScene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hire::sim
{
    namespace
    {
        /// A point this close to a mesh triangle is on it (StaticScene::isOccupied).
        constexpr double kOnSurface = 1e-9;
    }  // namespace

    void SceneParams::validate() const
    {
        requireInRange(cellSize, 0.05, 100.0, "scene index cell size (m)");
        if (maxIndexCells < 1 || maxIndexCells > (std::size_t(1) << 26))
            throw InvalidInput("scene maxIndexCells must be in [1, 2^26], got " +
                               std::to_string(maxIndexCells));
        if (maxVoxelCells < 1 || maxVoxelCells > (std::size_t(1) << 34))
            throw InvalidInput("scene maxVoxelCells must be in [1, 2^34], got " +
                               std::to_string(maxVoxelCells));
    }

    StaticScene::StaticScene(std::vector<OrientedBox> boxes, const std::vector<Cylinder> &cylinders,
                             bool floor, std::shared_ptr<const VoxelObstacleGrid> voxels,
                             const SceneParams &params,
                             std::shared_ptr<const std::vector<Triangle>> triangles)
        : source_(std::move(boxes)),
          triangles_(triangles ? std::move(triangles)
                               : std::make_shared<const std::vector<Triangle>>()),
          floor_(floor),
          voxels_(std::move(voxels))
    {
        params.validate();
        boxes_.reserve(source_.size());
        for (std::size_t i = 0; i < source_.size(); ++i)
            boxes_.push_back(geom::Obb::fromOriented(
                source_[i], "box " + std::to_string(i) + " '" + source_[i].name + "'"));
        cylinders_.reserve(cylinders.size());
        for (std::size_t i = 0; i < cylinders.size(); ++i)
            cylinders_.push_back(geom::UprightCylinder::fromCylinder(
                cylinders[i], "cylinder " + std::to_string(i) + " '" + cylinders[i].name + "'"));
        if (boxes_.size() + cylinders_.size() + triangles_->size() >=
            std::numeric_limits<std::uint32_t>::max())
            throw InvalidInput("too many static primitives");
        for (const auto &b : boxes_)
            bounds_.push_back(b.bounds());
        for (const auto &c : cylinders_)
            bounds_.push_back(c.bounds());
        for (std::size_t i = 0; i < triangles_->size(); ++i)
        {
            const Triangle &t = (*triangles_)[i];
            if (!t.a.allFinite() || !t.b.allFinite() || !t.c.allFinite())
                throw InvalidInput("mesh triangle " + std::to_string(i) + " is not finite");
            bounds_.push_back(geom::bounds(t));
        }
        buildIndex(params);
    }

    void StaticScene::buildIndex(const SceneParams &params)
    {
        if (bounds_.empty())
            return;
        Box3 all;
        for (const auto &b : bounds_)
            all.extend(b);
        origin_ = all.min().head<2>();
        const Eigen::Vector2d extent = all.max().head<2>() - origin_;
        cell_ = params.cellSize;
        // cell counts in double until they fit: an extent of any finite size cannot overflow
        double cx = 1.0, cy = 1.0;
        while (true)
        {
            cx = std::max(1.0, std::ceil(extent.x() / cell_));
            cy = std::max(1.0, std::ceil(extent.y() / cell_));
            if (cx * cy <= double(params.maxIndexCells))
                break;
            cell_ *= 2.0;
        }
        nx_ = long(cx);
        ny_ = long(cy);
        const std::size_t cells = std::size_t(nx_) * std::size_t(ny_);
        auto cellRange = [&](const Box3 &b, long &x0, long &y0, long &x1, long &y1)
        {
            x0 = std::clamp(long(std::floor((b.min().x() - origin_.x()) / cell_)), 0L, nx_ - 1);
            y0 = std::clamp(long(std::floor((b.min().y() - origin_.y()) / cell_)), 0L, ny_ - 1);
            x1 = std::clamp(long(std::floor((b.max().x() - origin_.x()) / cell_)), 0L, nx_ - 1);
            y1 = std::clamp(long(std::floor((b.max().y() - origin_.y()) / cell_)), 0L, ny_ - 1);
        };
        // f(cell) for each cell an item is listed in: its bounds' cells; for a triangle only
        // those its x-y projection meets (closed, slightly inflated against rounding).
        auto forCellsOf = [&](std::uint32_t item, auto &&f)
        {
            long x0, y0, x1, y1;
            const Box3 &b = bounds_[item];
            cellRange(b, x0, y0, x1, y1);
            const Triangle *t = triangleOf(item);
            const bool single = x0 == x1 && y0 == y1;
            const double pad = 1e-9 * (1.0 + b.max().cwiseAbs().maxCoeff() + cell_);
            for (long y = y0; y <= y1; ++y)
                for (long x = x0; x <= x1; ++x)
                {
                    if (t && !single)
                    {
                        const Vec3 lo(origin_.x() + double(x) * cell_ - pad,
                                      origin_.y() + double(y) * cell_ - pad, b.min().z() - pad);
                        const Vec3 hi(origin_.x() + double(x + 1) * cell_ + pad,
                                      origin_.y() + double(y + 1) * cell_ + pad, b.max().z() + pad);
                        if (!geom::touches(Box3(lo, hi), *t))
                            continue;
                    }
                    f(std::size_t(y) * nx_ + x);
                }
        };
        std::vector<std::uint32_t> count(cells + 1, 0);
        for (std::uint32_t item = 0; item < bounds_.size(); ++item)
            forCellsOf(item, [&](std::size_t c) { ++count[c + 1]; });
        for (std::size_t c = 0; c < cells; ++c)
            count[c + 1] += count[c];
        cellStart_ = count;
        cellItems_.assign(cellStart_.back(), 0);
        for (std::uint32_t item = 0; item < bounds_.size(); ++item)
            forCellsOf(item, [&](std::size_t c) { cellItems_[count[c]++] = item; });
    }

    template <typename F>
    void StaticScene::forItemsIn(double x0, double y0, double x1, double y1, F &&f) const
    {
        if (cellStart_.empty())
            return;
        const double cx0 = std::floor((x0 - origin_.x()) / cell_);
        const double cy0 = std::floor((y0 - origin_.y()) / cell_);
        const double cx1 = std::floor((x1 - origin_.x()) / cell_);
        const double cy1 = std::floor((y1 - origin_.y()) / cell_);
        if (cx1 < 0.0 || cy1 < 0.0 || cx0 >= double(nx_) || cy0 >= double(ny_))
            return;
        const long ix0 = long(std::max(cx0, 0.0)), iy0 = long(std::max(cy0, 0.0));
        const long ix1 = long(std::min(cx1, double(nx_ - 1)));
        const long iy1 = long(std::min(cy1, double(ny_ - 1)));
        for (long y = iy0; y <= iy1; ++y)
            for (long x = ix0; x <= ix1; ++x)
            {
                const std::size_t c = std::size_t(y) * nx_ + x;
                for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
                    if (!f(cellItems_[k]))
                        return;
            }
    }

    void StaticScene::candidates(const Box3 &region, std::vector<std::uint32_t> &items) const
    {
        items.clear();
        forItemsIn(region.min().x(), region.min().y(), region.max().x(), region.max().y(),
                   [&](std::uint32_t item)
                   {
                       items.push_back(item);
                       return true;
                   });
        std::sort(items.begin(), items.end());
        items.erase(std::unique(items.begin(), items.end()), items.end());
    }

    double StaticScene::rayItem(std::uint32_t item, const Vec3 &o, const Vec3 &d) const
    {
        double s = kInfinity;
        if (const Triangle *t = triangleOf(item))
        {
            if (!geom::rayTriangle(o, d, *t, s))
                return kInfinity;
        }
        else if (item < boxes_.size())
        {
            if (!geom::rayObb(o, d, boxes_[item], s))
                return kInfinity;
        }
        else if (!geom::rayCylinder(o, d, cylinders_[item - boxes_.size()], s))
            return kInfinity;
        return s;
    }

    double StaticScene::raycast(const Vec3 &o, const Vec3 &d, double maxRange) const
    {
        double best = kInfinity;
        double s;
        if (floor_ && geom::rayFloor(o, d, s))
            best = s;
        if (voxels_)
            best = std::min(best, voxels_->raycast(o, d, std::min(best, maxRange)));
        const double limit = std::min(best, maxRange);
        if (!cellStart_.empty())
        {
            // 2-D DDA over the x-y cells the ray's footprint crosses, nearest first; stop once
            // the best hit lies before the current cell's exit.
            const double gx = (o.x() - origin_.x()) / cell_, gy = (o.y() - origin_.y()) / cell_;
            double tEnter = 0.0, tExit = limit;
            const double g[2] = {gx, gy};
            const double dd[2] = {d.x() / cell_, d.y() / cell_};
            const long n[2] = {nx_, ny_};
            bool inGrid = true;
            for (int i = 0; i < 2 && inGrid; ++i)
            {
                if (dd[i] == 0.0)
                {
                    inGrid = g[i] >= 0.0 && g[i] <= double(n[i]);
                    continue;
                }
                double t1 = -g[i] / dd[i], t2 = (double(n[i]) - g[i]) / dd[i];
                if (t1 > t2)
                    std::swap(t1, t2);
                tEnter = std::max(tEnter, t1);
                tExit = std::min(tExit, t2);
            }
            if (inGrid && tEnter <= tExit)
            {
                long c[2];
                double tMax[2], tDelta[2];
                long step[2];
                for (int i = 0; i < 2; ++i)
                {
                    c[i] = std::clamp(long(std::floor(g[i] + dd[i] * tEnter)), 0L, n[i] - 1);
                    step[i] = dd[i] > 0.0 ? 1 : (dd[i] < 0.0 ? -1 : 0);
                    tDelta[i] = dd[i] != 0.0 ? std::abs(1.0 / dd[i]) : kInfinity;
                    tMax[i] = dd[i] > 0.0   ? (double(c[i] + 1) - g[i]) / dd[i]
                              : dd[i] < 0.0 ? (double(c[i]) - g[i]) / dd[i]
                                            : kInfinity;
                }
                while (true)
                {
                    const std::size_t cell = std::size_t(c[1]) * nx_ + c[0];
                    for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
                    {
                        const double t = rayItem(cellItems_[k], o, d);
                        if (t < best && t <= limit)
                            best = t;
                    }
                    const int a = tMax[0] < tMax[1] ? 0 : 1;
                    const double cellExit = tMax[a];
                    if (best <= cellExit || cellExit > std::min(limit, tExit))
                        break;
                    c[a] += step[a];
                    if (c[a] < 0 || c[a] >= n[a])
                        break;
                    tMax[a] += tDelta[a];
                }
            }
        }
        return best <= maxRange ? best : kInfinity;
    }

    bool StaticScene::isOccupied(const Vec3 &p) const
    {
        if ((floor_ && p.z() <= 0.0) || (voxels_ && voxels_->isObstacle(p)))
            return true;
        bool hit = false;
        forItemsIn(p.x(), p.y(), p.x(), p.y(),
                   [&](std::uint32_t item)
                   {
                       if (const Triangle *t = triangleOf(item))
                           hit = bounds_[item].exteriorDistance(p) <= kOnSurface &&
                                 geom::pointDistance(p, *t) <= kOnSurface;
                       else
                           hit = item < boxes_.size()
                                     ? geom::containsPoint(boxes_[item], p)
                                     : geom::containsPoint(cylinders_[item - boxes_.size()], p);
                       return !hit;
                   });
        return hit;
    }

    bool StaticScene::collides(const Box3 &box) const
    {
        if ((floor_ && box.min().z() < 0.0) || (voxels_ && voxels_->overlaps(box)))
            return true;
        bool hit = false;
        forItemsIn(box.min().x(), box.min().y(), box.max().x(), box.max().y(),
                   [&](std::uint32_t item)
                   {
                       if (!geom::overlaps(box, bounds_[item]))
                           return true;
                       hit = withItem(
                           item, [&](const auto &shape) { return geom::overlaps(box, shape); });
                       return !hit;
                   });
        return hit;
    }

    double StaticScene::distance(const Box3 &box, double maxDistance) const
    {
        double best = floor_ ? geom::distanceToFloor(box) : kInfinity;
        if (voxels_ && best > 0.0)
            best = std::min(best, voxels_->distance(box, std::min(best, maxDistance)));
        const double pad = std::min(best, maxDistance);
        if (best > 0.0)
            forItemsIn(box.min().x() - pad, box.min().y() - pad, box.max().x() + pad,
                       box.max().y() + pad,
                       [&](std::uint32_t item)
                       {
                           if (geom::distance(box, bounds_[item]) >= best)
                               return true;  // the tight bounds are a lower bound
                           best = std::min(best, withItem(item, [&](const auto &shape)
                                                          { return geom::distance(box, shape); }));
                           return best > 0.0;
                       });
        return best <= maxDistance ? best : kInfinity;
    }
}  // namespace hire::sim
