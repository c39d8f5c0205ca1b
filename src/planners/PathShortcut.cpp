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
