#include "hire/exploration/PeopleZone.h"

#include <algorithm>
#include <cmath>

namespace hire::exploration
{
    PeopleZone::PeopleZone(const Box3 &bounds, double cellSize, double radius)
        : bounds_(bounds), cell_(cellSize), radius_(radius)
    {
        if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite())
            throw InvalidInput("PeopleZone needs finite, non-empty bounds");
        if (!(cellSize > 0.0) || !std::isfinite(cellSize))
            throw InvalidInput("PeopleZone cell size must be positive");
        if (!(radius >= 0.0) || !std::isfinite(radius))
            throw InvalidInput("PeopleZone radius must be finite and >= 0");
        nx_ = std::max(1, int(std::ceil(bounds.sizes().x() / cell_)));
        ny_ = std::max(1, int(std::ceil(bounds.sizes().y() / cell_)));
        cells_.assign(std::size_t(nx_) * std::size_t(ny_), 0);
    }

    void PeopleZone::mark(const Vec3 &p, double extra)
    {
        if (!p.allFinite() || !std::isfinite(extra))
            return;
        const double r = radius_ + std::max(0.0, extra);
        const auto index = [&](double v, double lo, int n)
        { return std::clamp(int(std::floor((v - lo) / cell_)), 0, n - 1); };
        const int x0 = index(p.x() - r, bounds_.min().x(), nx_);
        const int x1 = index(p.x() + r, bounds_.min().x(), nx_);
        const int y0 = index(p.y() - r, bounds_.min().y(), ny_);
        const int y1 = index(p.y() + r, bounds_.min().y(), ny_);
        for (int j = y0; j <= y1; ++j)
            for (int i = x0; i <= x1; ++i)
            {
                const double cx = bounds_.min().x() + (i + 0.5) * cell_;
                const double cy = bounds_.min().y() + (j + 0.5) * cell_;
                std::uint8_t &c = cells_[std::size_t(j) * std::size_t(nx_) + std::size_t(i)];
                if (c == 0 && std::hypot(cx - p.x(), cy - p.y()) <= r)
                {
                    c = 1;
                    ++marked_;
                }
            }
    }

    bool PeopleZone::cellMarked(double x, double y) const
    {
        const double fx = std::floor((x - bounds_.min().x()) / cell_);
        const double fy = std::floor((y - bounds_.min().y()) / cell_);
        if (!(fx >= 0.0 && fx < nx_ && fy >= 0.0 && fy < ny_))
            return false;
        return cells_[std::size_t(fy) * std::size_t(nx_) + std::size_t(fx)] != 0;
    }

    bool PeopleZone::contains(const Vec3 &p) const
    {
        return p.z() < ceiling_ && cellMarked(p.x(), p.y());
    }

    bool PeopleZone::crosses(const Vec3 &a, const Vec3 &b) const
    {
        if (marked_ == 0 || (a.z() >= ceiling_ && b.z() >= ceiling_))
            return false;
        const int n = std::max(1, int(std::ceil((b - a).norm() / (0.5 * cell_))));
        for (int k = 0; k <= n; ++k)
            if (contains(a + (b - a) * (double(k) / n)))
                return true;
        return false;
    }
}  // namespace hire::exploration
