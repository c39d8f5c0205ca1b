#include "hire/planners/PathShortcut.h"

#include <algorithm>
#include <cmath>

namespace hire::planners
{
    std::vector<std::size_t> shortcutPath(std::size_t count, const ShortcutTest &segmentOk)
    {
        std::vector<std::size_t> kept;
        if (count == 0)
            return kept;
        kept.push_back(0);
        std::size_t i = 0;
        while (i + 1 < count)
        {
            std::size_t j = i + 1;
            while (j + 1 < count && segmentOk(i, j + 1))
                ++j;
            kept.push_back(j);
            i = j;
        }
        return kept;
    }

    std::vector<Vec3> shortcutKeepingClearance(
        const std::vector<Vec3> &points, const std::function<double(const Vec3 &)> &clearanceAt,
        double step, const std::function<bool(const Vec3 &, const Vec3 &)> &segmentValid)
    {
        std::vector<double> clear(points.size());
        for (std::size_t k = 0; k < points.size(); ++k)
            clear[k] = clearanceAt(points[k]);
        auto segmentOk = [&](std::size_t i, std::size_t k)
        {
            const double wanted =
                *std::min_element(clear.begin() + long(i), clear.begin() + long(k) + 1);
            return keepsClearance(points[i], points[k], wanted, step, clearanceAt) &&
                   segmentValid(points[i], points[k]);
        };
        std::vector<Vec3> kept;
        for (std::size_t k : shortcutPath(points.size(), segmentOk))
            kept.push_back(points[k]);
        return kept;
    }

    double clearanceInBounds(const OccupancyMap &map, const Vec3 &p, double cap)
    {
        const Box3 &b = map.bounds();
        const double toBounds =
            std::max(0.0, std::min((p - b.min()).minCoeff(), (b.max() - p).minCoeff()));
        return std::min({map.distance(p), toBounds, cap});
    }

    std::vector<Vec3> splitLongSegments(const std::vector<Vec3> &points, double maxSegment)
    {
        std::vector<Vec3> out;
        if (points.empty())
            return out;
        out.push_back(points.front());
        for (std::size_t k = 1; k < points.size(); ++k)
        {
            const Vec3 d = points[k] - points[k - 1];
            const int pieces = std::max(1, int(std::ceil(d.norm() / maxSegment - 1e-9)));
            for (int s = 1; s <= pieces; ++s)
                out.push_back(points[k - 1] + d * (double(s) / pieces));
        }
        return out;
    }

    bool keepsClearance(const Vec3 &a, const Vec3 &b, double wanted, double step,
                        const std::function<double(const Vec3 &)> &clearanceAt)
    {
        const int n = std::max(1, int(std::ceil((b - a).norm() / step)));
        for (int s = 0; s <= n; ++s)
            if (clearanceAt(a + (b - a) * (double(s) / n)) < wanted - 0.5 * step)
                return false;
        return true;
    }
}  // namespace hire::planners
