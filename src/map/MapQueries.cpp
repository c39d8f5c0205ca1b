// OccupancyMap collision queries on the dense mirror: the robot box (paper Table I, 0.5 x 0.5 x
// 0.3 m) at a roadmap node and swept along a roadmap edge (paper Alg. 1 validity checks).
//
// Voxel k of an axis is the half-open cell [k r, (k + 1) r) (OctoMap's floor(x / r) keys). A
// voxel overlaps the closed box c +/- h when it contains at least one point of that box, i.e.
// floor((c - h) / r) <= k <= floor((c + h) / r) on every axis. The swept box overlaps exactly the
// voxels that the box overlaps at some t in [0, 1] while its centre moves from a to b.
#include <algorithm>
#include <array>
#include <cmath>

#include "MapGrid.h"
#include "hire/map/OccupancyMap.h"

namespace hire
{
    namespace
    {
        void requireQuery(const Vec3 &h)
        {
            requireFinite(h, "query box half extents");
            if (!(h.array() >= 0.0).all())
                throw InvalidInput("query box half extents must be non-negative");
        }

        /// One moving face of the swept box: its cell index changes at integer crossings of
        /// s0 + t (s1 - s0) (world cells), one step at a time, until it reaches its end cell.
        struct FaceTracker
        {
            int cell{0};        ///< current grid cell of the face
            int end{0};         ///< grid cell at t = 1
            int step{0};        ///< +1, -1 or 0
            bool grows{false};  ///< a step adds a slab of cells (leading face) or removes one
            double s0{0.0}, ds{0.0};
            int originCell{0};
            double t{kInfinity};

            void schedule()
            {
                if (cell == end)
                {
                    t = kInfinity;
                    return;
                }
                // moving up: enter cell + 1 at its lower boundary; down: leave at own boundary
                const double boundary = double(originCell + cell + (step > 0 ? 1 : 0));
                t = (boundary - s0) / ds;
            }
        };

        /// The part [pa, pb] of segment a-b inside the box [gmin, gmax] (slab clipping); false
        /// when the segment misses it.
        bool clipSegment(const Vec3 &a, const Vec3 &b, const Vec3 &gmin, const Vec3 &gmax, Vec3 &pa,
                         Vec3 &pb)
        {
            const Vec3 d = b - a;
            double t0 = 0.0, t1 = 1.0;
            for (int i = 0; i < 3; ++i)
            {
                if (d[i] == 0.0)
                {
                    if (a[i] < gmin[i] || a[i] > gmax[i])
                        return false;
                    continue;
                }
                double ta = (gmin[i] - a[i]) / d[i], tb = (gmax[i] - a[i]) / d[i];
                if (ta > tb)
                    std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
            }
            if (t0 > t1)
                return false;
            pa = a + t0 * d;
            pb = a + t1 * d;
            return true;
        }

        /**
         * Sweeps the box of voxel range [lo, hi] face by face, each face from its cell to its
         * end on its own schedule (faces[f]: the lower face of axis f for f < 3, else the upper
         * of axis f - 3): each time a face grows the box into a new voxel layer, the slab it
         * enters must be free (free(slabLo, slabHi)).
         */
        template <typename RangeFree>
        bool sweepFree(std::array<FaceTracker, 6> &faces, Eigen::Vector3i lo, Eigen::Vector3i hi,
                       RangeFree &&free)
        {
            for (;;)
            {
                // Earliest crossing; at equal times shrink before growing, so simultaneous
                // crossings check exactly the union of the ranges before and after them.
                int next = -1;
                for (int f = 0; f < 6; ++f)
                {
                    const FaceTracker &ft = faces[f];
                    if (ft.cell == ft.end)
                        continue;
                    if (next < 0 || ft.t < faces[next].t ||
                        (ft.t == faces[next].t && !ft.grows && faces[next].grows))
                        next = f;
                }
                if (next < 0)
                    return true;
                FaceTracker &ft = faces[next];
                const int i = next % 3;
                ft.cell += ft.step;
                ft.schedule();
                (next < 3 ? lo : hi)[i] = ft.cell;
                if (!ft.grows)
                    continue;
                Eigen::Vector3i slabLo = lo, slabHi = hi;
                slabLo[i] = slabHi[i] = ft.cell;
                if (!free(slabLo, slabHi))
                    return false;
            }
        }
    }  // namespace

    void OccupancyMap::boxRange(const Vec3 &c, const Vec3 &h, Eigen::Vector3i &lo,
                                Eigen::Vector3i &hi) const
    {
        for (int i = 0; i < 3; ++i)
        {
            lo[i] = grid::floorCell((c[i] - h[i]) * invRes_) - originCell_[i];
            hi[i] = grid::floorCell((c[i] + h[i]) * invRes_) - originCell_[i];
        }
    }

    bool OccupancyMap::rangeFree(const Eigen::Vector3i &lo, const Eigen::Vector3i &hi,
                                 UnknownPolicy policy) const
    {
        const bool unknownBlocks = policy == UnknownPolicy::Occupied;
        if (unknownBlocks && ((lo.array() < 0).any() || (hi.array() >= size_.array()).any()))
            return false;  // part of the range lies outside the mirror: unknown
        const Eigen::Vector3i a = lo.cwiseMax(Eigen::Vector3i::Zero());
        const Eigen::Vector3i b = hi.cwiseMin(size_ - Eigen::Vector3i::Ones());
        if ((a.array() > b.array()).any())
            return true;
        const int n = b.x() - a.x() + 1;
        const auto freeState = std::uint8_t(VoxelState::Free);
        const auto occState = std::uint8_t(VoxelState::Occupied);
        for (int z = a.z(); z <= b.z(); ++z)
            for (int y = a.y(); y <= b.y(); ++y)
            {
                const std::uint8_t *row = &grid_[linear(Eigen::Vector3i(a.x(), y, z))];
                if (unknownBlocks)
                {
                    for (int x = 0; x < n; ++x)
                        if (row[x] != freeState)
                            return false;
                }
                else
                {
                    for (int x = 0; x < n; ++x)
                        if (row[x] == occState)
                            return false;
                }
            }
        return true;
    }

    bool OccupancyMap::isBoxFree(const Vec3 &center, const Vec3 &halfExtents,
                                 UnknownPolicy policy) const
    {
        requireFinite(center, "isBoxFree center");
        requireQuery(halfExtents);
        Eigen::Vector3i lo, hi;
        boxRange(center, halfExtents, lo, hi);
        return rangeFree(lo, hi, policy);
    }

    bool OccupancyMap::isSegmentFree(const Vec3 &a, const Vec3 &b, const Vec3 &h,
                                     UnknownPolicy policy) const
    {
        requireFinite(a, "isSegmentFree start");
        requireFinite(b, "isSegmentFree end");
        requireQuery(h);
        Vec3 pa = a, pb = b;
        if (policy == UnknownPolicy::Free)
        {
            // Only the part of the segment whose box can reach the mirror matters (and clipping
            // keeps the sweep finite for far-away endpoints): clip to the grid grown by h + r.
            const Vec3 margin = h + Vec3::Constant(params_.resolution);
            const Vec3 gmin = origin_ - margin;
            const Vec3 gmax = origin_ + size_.cast<double>() * params_.resolution + margin;
            if (!clipSegment(a, b, gmin, gmax, pa, pb))
                return true;
        }

        Eigen::Vector3i lo, hi, loEnd, hiEnd;
        boxRange(pa, h, lo, hi);
        boxRange(pb, h, loEnd, hiEnd);
        // The swept volume is the hull of the two end boxes and the grid is a box, so under the
        // blocking policy both end boxes must lie inside the mirror.
        if (policy == UnknownPolicy::Occupied &&
            !(rangeFree(lo, hi, policy) && rangeFree(loEnd, hiEnd, policy)))
            return false;
        if (policy == UnknownPolicy::Free && !rangeFree(lo, hi, policy))
            return false;

        // Trackers 0..2: lower faces (x, y, z); 3..5: upper faces.
        std::array<FaceTracker, 6> faces;
        for (int f = 0; f < 6; ++f)
        {
            const int i = f % 3;
            const double sign = f < 3 ? -1.0 : 1.0;
            FaceTracker &ft = faces[f];
            ft.cell = f < 3 ? lo[i] : hi[i];
            ft.end = f < 3 ? loEnd[i] : hiEnd[i];
            ft.step = ft.end > ft.cell ? 1 : (ft.end < ft.cell ? -1 : 0);
            ft.grows = (f < 3) == (ft.step < 0);
            ft.s0 = (pa[i] + sign * h[i]) * invRes_;
            ft.ds = (pb[i] + sign * h[i]) * invRes_ - ft.s0;
            ft.originCell = originCell_[i];
            ft.schedule();
        }
        return sweepFree(faces, lo, hi,
                         [&](const Eigen::Vector3i &slabLo, const Eigen::Vector3i &slabHi)
                         { return rangeFree(slabLo, slabHi, policy); });
    }
}  // namespace hire
