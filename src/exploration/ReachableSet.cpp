#include "hire/exploration/ReachableSet.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hire::exploration
{
    namespace
    {
        constexpr double kTimeRounding = 1e-9;  ///< s, far below any step
        constexpr double kCellRounding = 1e-9;  ///< cells: cap an exact multiple of the cell
    }                                           // namespace

    ReachableSet::Axis ReachableSet::makeAxis(double speed, double cap, double step, int maxCells)
    {
        Axis a;
        if (speed == 0.0)
        {
            a.time = kInfinity;  // no growth on this axis: the origin's cell only
            return a;
        }
        a.cell = std::max(speed * step, cap / maxCells);
        a.half = int(std::ceil(cap / a.cell - kCellRounding));
        a.time = a.cell / speed;
        return a;
    }

    ReachableSet::ReachableSet(const Vec3 &origin, double stamp, const Vec3 &speed, double cap,
                               double step, int maxCells)
        : origin_(origin), stamp_(stamp), speed_(speed), cap_(cap)
    {
        requireFinite(origin, "reachable set origin");
        requireFinite(speed, "reachable set speed");
        if (!std::isfinite(stamp))
            throw InvalidInput("reachable set stamp must be finite");
        if (!(speed.x() >= 0.0 && speed.y() >= 0.0))
            throw InvalidInput("reachable set speeds must not be negative");
        if (!(cap > 0.0 && std::isfinite(cap)) || !(step > 0.0 && std::isfinite(step)) ||
            maxCells < 1)
            throw InvalidInput(
                "reachable set cap and step must be positive and finite, "
                "maxCells at least 1 (got cap " +
                std::to_string(cap) + ", step " + std::to_string(step) + ", maxCells " +
                std::to_string(maxCells) + ")");
        x_ = makeAxis(speed.x(), cap, step, maxCells);
        y_ = makeAxis(speed.y(), cap, step, maxCells);
        nx_ = std::size_t(2 * x_.half + 1);
        ny_ = std::size_t(2 * y_.half + 1);
        // A cell's centre stands for the cell: the cell is possible from one cell's walk before
        // its centre is reached (plus rounding: the next cell's walk is exactly that long).
        slack_ = 0.0;
        for (const Axis *a : {&x_, &y_})
            if (a->half > 0)
                slack_ = std::max(slack_, a->time);
        slack_ += kTimeRounding;
        // With nothing seen yet the set is the box model's: arrival at the walking metric.
        arrival_.resize(nx_ * ny_);
        for (int j = -y_.half; j <= y_.half; ++j)
            for (int i = -x_.half; i <= x_.half; ++i)
                arrival_[index(i + x_.half, j + y_.half)] =
                    stamp_ + std::max(i == 0 ? 0.0 : std::abs(i) * x_.time,
                                      j == 0 ? 0.0 : std::abs(j) * y_.time);
    }

    Vec3 ReachableSet::cellCentre(int i, int j) const
    {
        return origin_ + Vec3((i - x_.half) * x_.cell, (j - y_.half) * y_.cell, 0.0);
    }

    Vec3 ReachableSet::modelGrowth(double t) const
    {
        const double age = std::max(0.0, t - stamp_);
        return Vec3(std::min(speed_.x() * age, cap_), std::min(speed_.y() * age, cap_), 0.0);
    }

    bool ReachableSet::clear(double t, const std::function<bool(const Vec3 &)> &seen)
    {
        const std::size_t n = arrival_.size();
        // Seeds: the cells the person can be in at t and that were not seen empty.
        std::vector<double> d(n, kInfinity);
        bool changed = false;
        for (int j = 0; j < int(ny_); ++j)
            for (int i = 0; i < int(nx_); ++i)
            {
                const std::size_t k = index(i, j);
                if (!possible(k, t))
                    continue;
                if (seen(cellCentre(i, j)))
                    changed = true;
                else
                    d[k] = 0.0;
            }
        if (!changed)
            return false;
        // Walking times from the seeds: two chamfer passes over the eight neighbours (exact for
        // the grid's metric when the cells are one step long on both axes, an underestimate
        // otherwise).
        const double cx = x_.time, cy = y_.time, cd = std::min(cx, cy);
        auto relax = [&](std::size_t k, int i, int j, double cost)
        {
            if (i >= 0 && j >= 0 && i < int(nx_) && j < int(ny_))
                d[k] = std::min(d[k], d[index(i, j)] + cost);
        };
        for (int j = 0; j < int(ny_); ++j)
            for (int i = 0; i < int(nx_); ++i)
            {
                const std::size_t k = index(i, j);
                relax(k, i - 1, j, cx);
                relax(k, i - 1, j - 1, cd);
                relax(k, i, j - 1, cy);
                relax(k, i + 1, j - 1, cd);
            }
        for (int j = int(ny_) - 1; j >= 0; --j)
            for (int i = int(nx_) - 1; i >= 0; --i)
            {
                const std::size_t k = index(i, j);
                relax(k, i + 1, j, cx);
                relax(k, i + 1, j + 1, cd);
                relax(k, i, j + 1, cy);
                relax(k, i - 1, j + 1, cd);
            }
        // Both are lower bounds of the true arrival: keep the later.
        for (std::size_t k = 0; k < n; ++k)
            arrival_[k] = std::max(arrival_[k], t + d[k]);
        return true;
    }

    bool ReachableSet::empty(double t) const
    {
        for (std::size_t k = 0; k < arrival_.size(); ++k)
            if (possible(k, t))
                return false;
        return true;
    }

    Box3 ReachableSet::centreBounds(double t) const
    {
        Box3 box;
        const Vec3 half(0.5 * x_.cell, 0.5 * y_.cell, 0.0);
        for (int j = 0; j < int(ny_); ++j)
            for (int i = 0; i < int(nx_); ++i)
                if (possible(index(i, j), t))
                {
                    const Vec3 c = cellCentre(i, j);
                    box.extend(c - half);
                    box.extend(c + half);
                }
        if (box.isEmpty())
            return box;
        const Vec3 g = modelGrowth(t);
        return box.intersection(Box3(origin_ - g, origin_ + g));
    }
}  // namespace hire::exploration
