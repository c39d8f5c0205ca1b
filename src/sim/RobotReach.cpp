// The part of the ground truth's free space the robot could map: where its box fits, and what lies
// within camera range of that (GroundTruth::computeRobotReach).

#include <algorithm>
#include <cmath>

#include "hire/core/VoxelTraversal.h"
#include "hire/sim/GroundTruth.h"

namespace hire::sim
{
    void RobotReachParams::validate() const
    {
        requireFinite(halfExtents, "RobotReachParams::halfExtents");
        for (int k = 0; k < 3; ++k)
            requireInRange(halfExtents[k], 1e-6, 10.0, "RobotReachParams::halfExtents");
        requireInRange(range, 1e-6, 100.0, "RobotReachParams::range");
        requireInRange(vfovDeg, 1.0, 180.0, "RobotReachParams::vfovDeg");
    }

    namespace
    {
        /// Along one axis of an nx x ny x nz grid (x fastest): out[i] = 1 when some voxel of
        /// in within offsets [-lo, hi] of i along the axis is set, or the window leaves the grid
        /// and outside counts as set.
        std::vector<char> windowAny(const std::vector<char> &in, const Eigen::Vector3i &n, int axis,
                                    int lo, int hi, bool outsideSet)
        {
            const std::size_t stride =
                axis == 0 ? 1 : (axis == 1 ? std::size_t(n.x()) : std::size_t(n.x()) * n.y());
            const int len = n[axis];
            std::vector<char> out(in.size(), 0);
            std::vector<int> prefix(std::size_t(len) + 1);
            for (std::size_t base = 0; base < in.size(); ++base)
            {
                // base runs over the first voxel of every line along the axis.
                if ((base / stride) % std::size_t(len) != 0)
                    continue;
                prefix[0] = 0;
                for (int k = 0; k < len; ++k)
                    prefix[std::size_t(k) + 1] = prefix[std::size_t(k)] + in[base + k * stride];
                for (int k = 0; k < len; ++k)
                {
                    const int a = k - lo, b = k + hi;
                    if (outsideSet && (a < 0 || b >= len))
                    {
                        out[base + k * stride] = 1;
                        continue;
                    }
                    const int sum = prefix[std::size_t(std::min(b, len - 1)) + 1] -
                                    prefix[std::size_t(std::max(a, 0))];
                    out[base + k * stride] = sum > 0;
                }
            }
            return out;
        }
    }  // namespace

    bool GroundTruth::isViewable(const Vec3 &p) const
    {
        Eigen::Vector3i i;
        return !viewable_.empty() && toIndex(p, i) && bit(viewable_, linear(i.x(), i.y(), i.z()));
    }

    std::vector<char> GroundTruth::boxCentresBlocked(const Eigen::Vector3i &reach) const
    {
        const std::size_t n = voxelTotal();
        std::vector<char> blocked(n);
        for (std::size_t i = 0; i < n; ++i)
            blocked[i] = bit(occupied_, i);
        for (int axis = 0; axis < 3; ++axis)
            blocked = windowAny(blocked, size_, axis, reach[axis], reach[axis], true);
        return blocked;
    }

    std::vector<char> GroundTruth::openSpace() const
    {
        const std::size_t n = voxelTotal();
        std::vector<char> open(n);
        for (std::size_t i = 0; i < n; ++i)
            open[i] = !bit(reachable_, i);
        for (int axis = 0; axis < 3; ++axis)
            open = windowAny(open, size_, axis, 1, 1, true);
        for (std::size_t i = 0; i < n; ++i)
            open[i] = !open[i];  // eroded
        for (int axis = 0; axis < 3; ++axis)
            open = windowAny(open, size_, axis, 1, 1, false);
        return open;
    }

    void GroundTruth::computeRobotReach(const Vec3 &start, const RobotReachParams &p)
    {
        p.validate();
        viewableRuns_.clear();
        viewable_.clear();
        boxReachable_.clear();
        viewableCount_ = boxReachableCount_ = 0;
        const std::size_t n = voxelTotal();
        // Voxels a box of half extent h centred on a voxel centre overlaps: offsets k with
        // k * res < h + res / 2.
        Eigen::Vector3i reach;
        for (int k = 0; k < 3; ++k)
            reach[k] = std::max(0, int(std::ceil(p.halfExtents[k] / res_ + 0.5 - 1e-9)) - 1);
        const std::vector<char> blocked = boxCentresBlocked(reach);
        const std::size_t seed = reachSeed(start, blocked, p.centreBounds);
        if (seed == n)
            return;
        std::vector<char> body = boxCentresFrom(seed, blocked, p.centreBounds);
        for (int axis = 0; axis < 3; ++axis)
            body = windowAny(body, size_, axis, reach[axis], reach[axis], false);
        // Open space: reachable free voxels in some free 3 x 3 x 3 block (a morphological
        // opening). A camera cannot look along a ray of free voxels one or two wide (a real
        // sensor's rays through holes in walls and floors), and the walk does not pass
        // through them.
        walkViewable(body, openSpace(), p);
    }

    std::size_t GroundTruth::reachSeed(const Vec3 &start, const std::vector<char> &blocked,
                                       const Box3 &centreBounds) const
    {
        // The valid centre nearest the start (the start is placed for the bare box; the
        // planner's margin may not fit exactly there).
        const std::size_t n = voxelTotal();
        Eigen::Vector3i s;
        if (!toIndex(start, s))
            return n;
        std::size_t seed = n;
        double best = HUGE_VAL;
        const int r = 5;
        for (int dz = -r; dz <= r; ++dz)
            for (int dy = -r; dy <= r; ++dy)
                for (int dx = -r; dx <= r; ++dx)
                {
                    const Eigen::Vector3i v = s + Eigen::Vector3i(dx, dy, dz);
                    if ((v.array() < 0).any() || (v.array() >= size_.array()).any())
                        continue;
                    const std::size_t i = linear(v.x(), v.y(), v.z());
                    const double d = Eigen::Vector3i(dx, dy, dz).squaredNorm();
                    if (d < best && centreOk(i, blocked, centreBounds))
                    {
                        best = d;
                        seed = i;
                    }
                }
        return seed;
    }

    std::vector<char> GroundTruth::boxCentresFrom(std::size_t seed,
                                                  const std::vector<char> &blocked,
                                                  const Box3 &centreBounds)
    {
        // Flood fill of the box's centre; fills boxReachable_ and its count.
        const std::size_t n = voxelTotal();
        std::vector<char> centres(n, 0);
        std::vector<std::uint32_t> queue{std::uint32_t(seed)};
        centres[seed] = 1;
        for (std::size_t head = 0; head < queue.size(); ++head)
            forEachNeighbour(queue[head],
                             [&](std::size_t j)
                             {
                                 if (!centres[j] && centreOk(j, blocked, centreBounds))
                                 {
                                     centres[j] = 1;
                                     queue.push_back(std::uint32_t(j));
                                 }
                             });
        boxReachableCount_ = queue.size();
        boxReachable_.assign(reachable_.size(), 0);
        for (const std::uint32_t i : queue)
            set(boxReachable_, i);
        return centres;
    }

    bool GroundTruth::inSight(const Eigen::Vector3i &from, const Eigen::Vector3i &to) const
    {
        return segmentClear(from, to, size_,
                            [&](const Eigen::Vector3i &v)
                            { return !bit(occupied_, linear(v.x(), v.y(), v.z())); });
    }

    bool GroundTruth::levelCameraSees(const std::vector<char> &body, const Eigen::Vector3i &source,
                                      const Eigen::Vector3i &target, double range,
                                      double tanHalf) const
    {
        // Half a voxel of slack: the camera sees a voxel when part of it lies in the frustum.
        const auto inView = [&](const Eigen::Vector3i &from)
        {
            const Eigen::Vector3i d = target - from;
            return std::abs(d.z()) - 0.5 <= tanHalf * std::hypot(double(d.x()), double(d.y()));
        };
        if (inView(source))
            return true;
        const double needed = std::max(1.0, (std::abs(target.z() - source.z()) - 0.5) / tanHalf);
        constexpr double kAzimuthStep = kPi / 4;
        for (const double factor : {1.0, 1.5, 2.0, 3.0})
            for (int k = 0; k < 8; ++k)
            {
                const double a = k * kAzimuthStep, r = factor * needed;
                const Eigen::Vector3i from(int(std::lround(target.x() + r * std::cos(a))),
                                           int(std::lround(target.y() + r * std::sin(a))),
                                           source.z());
                if ((from.array() < 0).any() || (from.array() >= size_.array()).any() ||
                    !body[linear(from.x(), from.y(), from.z())])
                    continue;
                if (double((target - from).squaredNorm()) <= range * range && inView(from) &&
                    inSight(from, target))
                    return true;
            }
        return false;
    }

    void GroundTruth::walkViewable(const std::vector<char> &body, const std::vector<char> &open,
                                   const RobotReachParams &p)
    {
        // Breadth-first walk through open space from the body set; each voxel carries the body
        // voxel its walk started from and is walked on when it lies within range of it and in
        // its sight. A voxel that fails either stays open to the walk from another body voxel.
        // A walked voxel is viewable when a level camera sees it (levelCameraSees); the walk
        // goes on through the others, which a camera elsewhere may look past.
        const std::size_t n = body.size();
        std::vector<std::uint64_t> viewable(reachable_.size(), 0);
        std::vector<char> seen(n, 0);
        std::vector<std::pair<std::uint32_t, std::uint32_t>> walk;  // voxel, source
        for (std::size_t i = 0; i < n; ++i)
            if (body[i] && open[i])
            {
                walk.emplace_back(std::uint32_t(i), std::uint32_t(i));
                seen[i] = 1;
            }
        const double range = p.range / res_, limit = range * range;
        const double tanHalf = std::tan(p.vfovDeg * kPi / 360.0);
        std::size_t count = 0;
        for (std::size_t head = 0; head < walk.size(); ++head)
        {
            const auto [i, source] = walk[head];
            const Eigen::Vector3i from = coordsOf(source);
            if (p.vfovDeg >= 180.0 || levelCameraSees(body, from, coordsOf(i), range, tanHalf))
            {
                set(viewable, i);
                ++count;
            }
            forEachNeighbour(
                i,
                [&, source = source](std::size_t j)
                {
                    if (seen[j] || !open[j])
                        return;
                    const Eigen::Vector3i to = coordsOf(j);
                    if (double((to - from).squaredNorm()) > limit || !inSight(from, to))
                        return;
                    seen[j] = 1;
                    walk.emplace_back(std::uint32_t(j), source);
                });
        }
        viewableCount_ = count;
        viewableRuns_ = runsOf(viewable);
        viewable_ = std::move(viewable);
    }
}  // namespace hire::sim
