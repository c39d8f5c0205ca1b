#include "hire/planners/frontier/FreeSpaceGrid.h"

#include "hire/planners/HeightBand.h"
#include "hire/planners/PathShortcut.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace hire::planners
{

    const ParamTable<ClearanceParams> &ClearanceParams::table()
    {
        using P = ClearanceParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("height_margin", &P::heightMargin, R::closed(0, 5),
                      "ClearanceParams::heightMargin",
                      "cells this close to the bottom or top of the bounds are invalid (m)")
                .real("min_clearance", &P::minClearance, R::closed(0, 5),
                      "ClearanceParams::minClearance",
                      "cells with less distance-field clearance are invalid (m)")
                .real("clearance", &P::clearance, R::closed(0, 5), "ClearanceParams::clearance",
                      "clearance wanted from mapped obstacles (m)")
                .real("clearance_penalty", &P::penalty, R::closed(0, 100),
                      "ClearanceParams::penalty",
                      "a move costs length * (1 + penalty * max(0, 1 - d / clearance))");
        return t;
    }

    void ClearanceParams::validate() const
    {
        table().check(*this);
    }

    FreeSpaceGrid::FreeSpaceGrid(const ompl::base::SpaceInformationPtr &si, const OccupancyMap &map,
                                 int stride, const ClearanceParams &cost)
        : si_(si), map_(&map), cost_(cost), stride_(stride)
    {
        if (!si_)
            throw InvalidInput("FreeSpaceGrid needs space information");
        requireInRange(stride, 1, 16, "free-space grid stride (voxels)");
        cost_.validate();
        positions_ = std::make_unique<spaces::PositionChecker>(si_);
        spacing_ = stride_ * map.resolution();
        const Eigen::Vector3i voxels = map.gridSize();
        size_ = ((voxels.array() + stride_ - 1) / stride_).matrix().cwiseMax(1);
        // Cell 0 at voxel stride / 2 (clamped into the grid for thin maps).
        const Eigen::Vector3i first =
            Eigen::Vector3i::Constant(stride_ / 2).cwiseMin(voxels - Eigen::Vector3i::Ones());
        origin_ = map.indexCenter(first);
        // The last lattice plane may lie beyond the grid when the grid is not a multiple of the
        // stride; drop it then.
        for (int i = 0; i < 3; ++i)
            while (size_[i] > 1 && first[i] + (size_[i] - 1) * stride_ >= voxels[i])
                --size_[i];
        valid_.assign(std::size_t(size_.x()) * size_.y() * size_.z(), -1);
        std::tie(zMin_, zMax_) = heightBand(map.bounds(), *si_, cost_.heightMargin);
        clearance_.assign(valid_.size(), -1.0f);
        masks_.assign(valid_.size(), kMaskUnknown);
        factor_.assign(valid_.size(), 0.0f);

        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    const Eigen::Vector3i d(dx, dy, dz);
                    if (d.isZero())
                        continue;
                    Move m;
                    m.delta = d;
                    m.length = d.cast<double>().norm() * spacing_;
                    m.offset = (std::int64_t(dz) * size_.y() + dy) * size_.x() + dx;
                    // Every cell of the cube spanned by the move: componentwise subsets of d.
                    for (int sz = 0; sz <= std::abs(dz); ++sz)
                        for (int sy = 0; sy <= std::abs(dy); ++sy)
                            for (int sx = 0; sx <= std::abs(dx); ++sx)
                                if (sx + sy + sz > 0)
                                    m.corners.emplace_back(sx * dx, sy * dy, sz * dz);
                    moves_.push_back(m);
                }
    }

    FreeSpaceGrid::~FreeSpaceGrid() = default;

    Eigen::Vector3i FreeSpaceGrid::coords(Cell c) const
    {
        const int x = int(c % Cell(size_.x()));
        const int y = int((c / Cell(size_.x())) % Cell(size_.y()));
        const int z = int(c / (Cell(size_.x()) * Cell(size_.y())));
        return Eigen::Vector3i(x, y, z);
    }

    FreeSpaceGrid::Cell FreeSpaceGrid::cell(const Eigen::Vector3i &ijk) const
    {
        if ((ijk.array() < 0).any() || (ijk.array() >= size_.array()).any())
            return kNone;
        return Cell((std::size_t(ijk.z()) * size_.y() + ijk.y()) * size_.x() + ijk.x());
    }

    Vec3 FreeSpaceGrid::center(Cell c) const
    {
        return origin_ + coords(c).cast<double>() * spacing_;
    }

    FreeSpaceGrid::Cell FreeSpaceGrid::nearestCell(const Vec3 &p) const
    {
        requireFinite(p, "free-space grid query point");
        Eigen::Vector3i ijk;
        for (int i = 0; i < 3; ++i)
            ijk[i] = int(
                std::clamp(std::round((p[i] - origin_[i]) / spacing_), 0.0, double(size_[i] - 1)));
        // A point at a height limit can round to the level just outside it (levels every 0.2 m
        // from 0.15 m: 2.04 m rounds to 1.95 m, below a floor at 2.04 m).
        const auto [levelMin, levelMax] = indexRange(2, zMin_, zMax_);
        if (levelMin <= levelMax)
            ijk.z() = std::clamp(ijk.z(), levelMin, levelMax);
        return cell(ijk);
    }

    bool FreeSpaceGrid::valid(Cell c) const
    {
        if (c == kNone)
            return false;
        std::int8_t &v = valid_[c];
        if (v < 0)
        {
            const Vec3 p = center(c);
            v = p.z() >= zMin_ && p.z() <= zMax_ && map_->distance(p) >= cost_.minClearance &&
                        positions_->isValid(p)
                    ? 1
                    : 0;
        }
        return v == 1;
    }

    std::uint32_t FreeSpaceGrid::moveMask(Cell c) const
    {
        std::uint32_t &mask = masks_[c];
        if (mask != kMaskUnknown)
            return mask;
        mask = 0;
        if (!valid(c))
            return mask;
        const Eigen::Vector3i a = coords(c);
        for (std::size_t k = 0; k < moves_.size(); ++k)
        {
            const Move &m = moves_[k];
            const Eigen::Vector3i b = a + m.delta;
            if ((b.array() < 0).any() || (b.array() >= size_.array()).any())
                continue;
            bool ok = true;
            for (const Eigen::Vector3i &corner : m.corners)
                if (!valid(cell(a + corner)))
                {
                    ok = false;
                    break;
                }
            if (ok)
                mask |= 1u << k;
        }
        return mask;
    }

    double FreeSpaceGrid::clearanceAt(const Vec3 &p) const
    {
        return clearanceInBounds(*map_, p, cost_.clearance);
    }

    double FreeSpaceGrid::clearance(Cell c) const
    {
        float &v = clearance_[c];
        if (v < 0.0f)
            v = float(clearanceAt(center(c)));
        return double(v);
    }

    double FreeSpaceGrid::computeCostFactor(Cell c) const
    {
        double f = 1.0;
        if (cost_.penalty > 0.0 && cost_.clearance > 0.0)
            f += cost_.penalty * std::max(0.0, 1.0 - clearance(c) / cost_.clearance);
        factor_[c] = float(f);
        return double(factor_[c]);
    }

    std::pair<int, int> FreeSpaceGrid::indexRange(int axis, double a, double b) const
    {
        // A centre within 1e-9 spacings of an end counts as on it (rounding of a and b).
        constexpr double kSlack = 1e-9;
        return {
            std::max(0, int(std::ceil((a - origin_[axis]) / spacing_ - kSlack))),
            std::min(size_[axis] - 1, int(std::floor((b - origin_[axis]) / spacing_ + kSlack)))};
    }

    std::vector<FreeSpaceGrid::Cell> FreeSpaceGrid::cellsWithin(const Vec3 &p, double radius) const
    {
        requireFinite(p, "free-space grid query point");
        std::vector<Cell> out;
        if (!(radius >= 0))
            return out;
        Eigen::Vector3i lo, hi;
        for (int i = 0; i < 3; ++i)
            std::tie(lo[i], hi[i]) = indexRange(i, p[i] - radius, p[i] + radius);
        for (int z = lo.z(); z <= hi.z(); ++z)
            for (int y = lo.y(); y <= hi.y(); ++y)
                for (int x = lo.x(); x <= hi.x(); ++x)
                {
                    const Cell c = cell(Eigen::Vector3i(x, y, z));
                    if ((center(c) - p).squaredNorm() <= radius * radius)
                        out.push_back(c);
                }
        return out;
    }

    std::vector<FreeSpaceGrid::Cell> FreeSpaceGrid::validByDistance(const Vec3 &p,
                                                                    double radius) const
    {
        std::vector<std::pair<double, Cell>> cells;
        for (Cell c : cellsWithin(p, radius))
            if (valid(c))
                cells.emplace_back((center(c) - p).squaredNorm(), c);
        std::sort(cells.begin(), cells.end());
        std::vector<Cell> out;
        out.reserve(cells.size());
        for (const auto &dc : cells)
            out.push_back(dc.second);
        return out;
    }

    FreeSpaceGrid::Cell FreeSpaceGrid::nearestValid(const Vec3 &p, double radius) const
    {
        const std::vector<Cell> cells = validByDistance(p, radius);
        return cells.empty() ? kNone : cells.front();
    }

    FreeSpaceGrid::Cell FreeSpaceGrid::nearestEntry(const Vec3 &p, double radius) const
    {
        for (const Cell c : validByDistance(p, radius))
            if (checkMotion(p, center(c)))
                return c;
        return kNone;
    }

    void FreeSpaceGrid::block(const Vec3 &p, double radius, Cell keep)
    {
        for (Cell c : cellsWithin(p, radius))
            if (c != keep)
                valid_[c] = 0;
        blocked_.emplace_back(p, radius);
        masks_.assign(masks_.size(), kMaskUnknown);
    }

    bool FreeSpaceGrid::checkMotion(const Vec3 &a, const Vec3 &b) const
    {
        return positions_->checkMotion(a, b);
    }

    std::vector<Vec3> FreeSpaceGrid::shortcut(const std::vector<Vec3> &points,
                                              double maxSegment) const
    {
        std::vector<Vec3> kept;
        if (points.empty())
            return kept;
        for (std::size_t i = 1; i < points.size(); ++i)
            if (!checkMotion(points[i - 1], points[i]))
                return kept;
        // A shortcut must also stay out of the blocked spheres.
        auto segmentValid = [this](const Vec3 &a, const Vec3 &b)
        {
            for (const auto &[q, r] : blocked_)
            {
                const Vec3 d = b - a;
                const double t = d.squaredNorm() > 0.0
                                     ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0)
                                     : 0.0;
                if ((a + t * d - q).norm() <= r)
                    return false;
            }
            return checkMotion(a, b);
        };
        kept = shortcutKeepingClearance(
            points, [this](const Vec3 &p) { return clearanceAt(p); }, map_->resolution(),
            segmentValid);
        return splitLongSegments(kept, maxSegment);
    }

    bool GridSearch::run(const FreeSpaceGrid &grid, FreeSpaceGrid::Cell source,
                         const ompl::base::PlannerTerminationCondition &ptc,
                         const std::vector<FreeSpaceGrid::Cell> &targets)
    {
        using Cell = FreeSpaceGrid::Cell;
        const Cell n = grid.cellCount();
        source_ = source;
        dist_.assign(n, std::numeric_limits<float>::infinity());
        parent_.assign(n, FreeSpaceGrid::kNone);
        settled_.assign(n, 0);
        if (source >= n || !grid.valid(source))
            return true;
        std::vector<std::uint8_t> isTarget;
        std::size_t targetsLeft = 0;
        if (!targets.empty())
        {
            isTarget.assign(n, 0);
            for (Cell t : targets)
                if (t < n && !isTarget[t])
                {
                    isTarget[t] = 1;
                    ++targetsLeft;
                }
        }
        using Entry = std::pair<float, Cell>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        dist_[source] = 0.0f;
        open.emplace(0.0f, source);
        std::size_t pops = 0;
        // The termination condition is polled every this many expansions (its check costs a
        // clock read; an expansion costs about a microsecond).
        constexpr std::size_t kPollEvery = 256;
        while (!open.empty())
        {
            if (++pops % kPollEvery == 0 && ptc)
                return false;
            // Not a structured binding: the lambda below captures both (C++17 forbids that).
            const float d = open.top().first;
            const Cell c = open.top().second;
            open.pop();
            if (settled_[c])
                continue;
            settled_[c] = 1;
            if (!isTarget.empty() && isTarget[c] && --targetsLeft == 0)
                return true;
            grid.forEachMove(c,
                             [&](Cell m, double len)
                             {
                                 const float nd = d + float(len);
                                 if (!settled_[m] && nd < dist_[m])
                                 {
                                     dist_[m] = nd;
                                     parent_[m] = c;
                                     open.emplace(nd, m);
                                 }
                             });
        }
        return true;
    }

    std::vector<FreeSpaceGrid::Cell> GridSearch::path(FreeSpaceGrid::Cell target) const
    {
        std::vector<FreeSpaceGrid::Cell> out;
        if (target >= settled_.size() || !settled_[target])
            return out;
        for (FreeSpaceGrid::Cell c = target; c != FreeSpaceGrid::kNone; c = parent_[c])
            out.push_back(c);
        std::reverse(out.begin(), out.end());
        return out;
    }
}  // namespace hire::planners
