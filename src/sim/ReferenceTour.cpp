// The known-map reference tour (ReferenceTour.h): candidate views on a lattice of box-reachable
// centres, ray-cast visibility over the ground truth, greedy set cover, an open tour over the
// box's free space.

#include "hire/sim/ReferenceTour.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

#include "hire/core/OpenTour.h"
#include "hire/core/VoxelTraversal.h"

namespace hire::sim
{
    void ReferenceTourParams::validate() const
    {
        requireInRange(range, 1e-6, 100.0, "ReferenceTourParams::range");
        requireInRange(hfovDeg, 1.0, 179.0, "ReferenceTourParams::hfovDeg");
        requireInRange(vfovDeg, 1.0, 179.0, "ReferenceTourParams::vfovDeg");
        requireInRange(yawBins, 1, 32, "ReferenceTourParams::yawBins");
        requireInRange(viewSpacing, 0.05, 10.0, "ReferenceTourParams::viewSpacing");
        requireInRange(heightSpacing, 0.05, 10.0, "ReferenceTourParams::heightSpacing");
        requireInRange(rayStepDeg, 0.1, 30.0, "ReferenceTourParams::rayStepDeg");
        requireInRange(cellSize, 0.05, 2.0, "ReferenceTourParams::cellSize");
        requireInRange(coverageTarget, 1e-6, 1.0, "ReferenceTourParams::coverageTarget");
        requireInRange(maxTwoOptPasses, 0, 1e6, "ReferenceTourParams::maxTwoOptPasses");
    }

    namespace
    {
        /// Voxels of the ground truth's grid, linearised x fastest.
        struct Grid
        {
            Eigen::Vector3i size;
            std::size_t index(const Eigen::Vector3i &v) const
            {
                return (std::size_t(v.z()) * std::size_t(size.y()) + std::size_t(v.y())) *
                           std::size_t(size.x()) +
                       std::size_t(v.x());
            }
            Eigen::Vector3i coords(std::size_t i) const
            {
                const std::size_t sx = std::size_t(size.x()), sy = std::size_t(size.y());
                return Eigen::Vector3i(int(i % sx), int((i / sx) % sy), int(i / (sx * sy)));
            }
            std::size_t count() const { return std::size_t(size.x()) * size.y() * size.z(); }
            bool inside(const Eigen::Vector3i &v) const
            {
                return (v.array() >= 0).all() && (v.array() < size.array()).all();
            }
        };

        /// Whole voxels nearest a length (at least one).
        int voxels(double length, double res)
        {
            return std::max(1, int(std::lround(length / res)));
        }

        /// What the rays need of the ground truth, one byte a voxel.
        enum Voxel : std::uint8_t
        {
            kFree = 0,
            kViewable = 1,
            kOccupied = 2
        };

        /// The rays of one candidate: unit directions and the yaw bins whose frustum holds each.
        struct RayFan
        {
            std::vector<Vec3> directions;
            std::vector<std::uint32_t> masks;

            explicit RayFan(const ReferenceTourParams &p)
            {
                const double step = p.rayStepDeg * kPi / 180.0;
                const double halfH = 0.5 * p.hfovDeg * kPi / 180.0;
                const double tanHalfV = std::tan(0.5 * p.vfovDeg * kPi / 180.0);
                const int azimuths = std::max(1, int(std::ceil(2 * kPi / step)));
                const int elevations = int(std::ceil(p.vfovDeg * kPi / 180.0 / step)) + 1;
                for (int e = 0; e < elevations; ++e)
                {
                    // The highest ray looks along the frustum's top edge at the image centre.
                    const double el = elevations == 1
                                          ? 0.0
                                          : std::atan(tanHalfV) * (2.0 * e / (elevations - 1) - 1);
                    for (int a = 0; a < azimuths; ++a)
                    {
                        const double az = 2 * kPi * a / azimuths;
                        std::uint32_t mask = 0;
                        for (int b = 0; b < p.yawBins; ++b)
                        {
                            // Azimuth relative to the yaw, in (-pi, pi].
                            double rel = std::remainder(az - 2 * kPi * b / p.yawBins, 2 * kPi);
                            // A pinhole sees elevation el at relative azimuth rel when
                            // |tan el| <= tan(vfov / 2) cos(rel).
                            if (std::abs(rel) <= halfH + 1e-9 &&
                                std::abs(std::tan(el)) <= tanHalfV * std::cos(rel) + 1e-9)
                                mask |= std::uint32_t(1) << b;
                        }
                        if (mask == 0)
                            continue;
                        directions.emplace_back(std::cos(el) * std::cos(az),
                                                std::cos(el) * std::sin(az), std::sin(el));
                        masks.push_back(mask);
                    }
                }
            }
        };

        /**
         * Calls f(i, v) for the linear index i and coordinates v of each voxel a ray from the
         * centre of voxel `from` along unit d passes within `reach` voxels (Amanatides & Woo
         * traversal), the first included, up to and excluding the first occupied voxel or the
         * grid's edge.
         */
        template <typename F>
        void castRay(const Grid &g, const std::vector<std::uint8_t> &voxel,
                     const Eigen::Vector3i &from, const Vec3 &d, double reach, F &&f)
        {
            traverseVoxels(from, d, reach, g.size,
                           [&](const Eigen::Vector3i &v)
                           {
                               const std::size_t i = g.index(v);
                               if (v != from && voxel[i] == kOccupied)
                                   return false;
                               f(i, v);
                               return true;
                           });
        }

        /// Distances (m) over the passable cells from cell `from` (26-connected, between
        /// centres), exact at least for the cells `targets` (the search stops once they are
        /// settled); infinity where no path leads.
        std::vector<double> cellDistances(const Grid &cells, const std::vector<char> &passable,
                                          std::size_t from, std::vector<std::size_t> targets,
                                          double edge)
        {
            std::sort(targets.begin(), targets.end());
            targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
            std::size_t pending = targets.size();
            std::vector<double> dist(cells.count(), HUGE_VAL);
            using Item = std::pair<double, std::size_t>;
            std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
            dist[from] = 0.0;
            open.emplace(0.0, from);
            while (!open.empty())
            {
                const auto [d, i] = open.top();
                open.pop();
                if (d > dist[i])
                    continue;
                if (std::binary_search(targets.begin(), targets.end(), i) && --pending == 0)
                    break;
                const Eigen::Vector3i c = cells.coords(i);
                for (int dz = -1; dz <= 1; ++dz)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx)
                        {
                            const Eigen::Vector3i o(dx, dy, dz);
                            const Eigen::Vector3i n = c + o;
                            if (o.isZero() || !cells.inside(n))
                                continue;
                            const std::size_t j = cells.index(n);
                            const double nd = d + edge * std::sqrt(double(o.squaredNorm()));
                            if (passable[j] && nd < dist[j])
                            {
                                dist[j] = nd;
                                open.emplace(nd, j);
                            }
                        }
            }
            return dist;
        }

        /// The ground truth as the tour sees it: one byte a voxel for the rays, and cells of
        /// cellSize with their viewable voxels (the cover's weights) and whether the box reaches
        /// into them (the tour's free space).
        struct TourGrids
        {
            Grid fine, cells;
            std::vector<int> cellAxis[3];  ///< cell of a voxel per axis (no division in rays)
            std::vector<std::uint8_t> voxel;
            std::vector<std::uint32_t> weight;
            std::vector<char> passable;
            std::uint64_t totalWeight{0};
            double cellEdge{0};         ///< a cell's edge (m): whole voxels nearest cellSize
            Vec3 origin{Vec3::Zero()};  ///< the grids' min corner (m)

            std::size_t cellOf(const Eigen::Vector3i &v) const
            {
                return cells.index(Eigen::Vector3i(cellAxis[0][std::size_t(v.x())],
                                                   cellAxis[1][std::size_t(v.y())],
                                                   cellAxis[2][std::size_t(v.z())]));
            }
        };

        /// The grids, and the candidate views: per block of viewSpacing x viewSpacing x
        /// heightSpacing, the box-reachable voxel nearest the block's centre.
        TourGrids classify(const GroundTruth &truth, const ReferenceTourParams &p,
                           std::vector<Eigen::Vector3i> &candidates)
        {
            const double res = truth.resolution();
            const int k = voxels(p.cellSize, res);
            TourGrids g;
            g.fine = Grid{truth.gridSize()};
            g.cells = Grid{(truth.gridSize().array() + k - 1) / k};
            g.cellEdge = k * res;
            g.origin = truth.voxelCenter(Eigen::Vector3i::Zero()) - Vec3::Constant(0.5 * res);
            for (int a = 0; a < 3; ++a)
                for (int x = 0; x < g.fine.size[a]; ++x)
                    g.cellAxis[a].push_back(x / k);
            g.voxel.assign(g.fine.count(), kFree);
            g.weight.assign(g.cells.count(), 0);
            g.passable.assign(g.cells.count(), 0);
            const Eigen::Vector3i block(voxels(p.viewSpacing, res), voxels(p.viewSpacing, res),
                                        voxels(p.heightSpacing, res));
            const Grid blocks{(g.fine.size.array() + block.array() - 1) / block.array()};
            std::vector<std::pair<double, Eigen::Vector3i>> best(
                blocks.count(), {HUGE_VAL, Eigen::Vector3i::Zero()});
            for (int z = 0; z < g.fine.size.z(); ++z)
                for (int y = 0; y < g.fine.size.y(); ++y)
                    for (int x = 0; x < g.fine.size.x(); ++x)
                    {
                        const Eigen::Vector3i v(x, y, z);
                        const std::size_t i = g.fine.index(v);
                        if (truth.occupiedAt(v))
                            g.voxel[i] = kOccupied;
                        else if (truth.viewableAt(v))
                        {
                            g.voxel[i] = kViewable;
                            ++g.weight[g.cellOf(v)];
                            ++g.totalWeight;
                        }
                        if (!truth.boxReachableAt(v))
                            continue;
                        g.passable[g.cellOf(v)] = 1;
                        const Eigen::Vector3i b = v.array() / block.array();
                        const Vec3 centre =
                            (b.cast<double>().array() + 0.5) * block.cast<double>().array() - 0.5;
                        const double d = (v.cast<double>() - centre).squaredNorm();
                        auto &slot = best[blocks.index(b)];
                        if (d < slot.first)  // scan order breaks ties: the lower index
                            slot = {d, v};
                    }
            for (const auto &[d, v] : best)
                if (d < HUGE_VAL)
                    candidates.push_back(v);
            return g;
        }

        /// Per candidate c, the cells it sees with the yaw bins that see them: entries
        /// [first[c], first[c + 1]) of entryCell / entryMask.
        struct Visibility
        {
            std::vector<std::size_t> first{0};
            std::vector<std::uint32_t> entryCell, entryMask;
        };

        Visibility visibility(const TourGrids &g, const std::vector<Eigen::Vector3i> &candidates,
                              const ReferenceTourParams &p, double res)
        {
            const RayFan fan(p);
            const double reach = p.range / res;
            Visibility vis;
            std::vector<std::uint32_t> stamp(g.cells.count(),
                                             std::numeric_limits<std::uint32_t>::max());
            std::vector<std::uint32_t> slot(g.cells.count(), 0);
            for (std::size_t c = 0; c < candidates.size(); ++c)
            {
                for (std::size_t r = 0; r < fan.directions.size(); ++r)
                    castRay(g.fine, g.voxel, candidates[c], fan.directions[r], reach,
                            [&](std::size_t i, const Eigen::Vector3i &v)
                            {
                                if (g.voxel[i] != kViewable)
                                    return;
                                const std::size_t cell = g.cellOf(v);
                                if (stamp[cell] != c)
                                {
                                    stamp[cell] = std::uint32_t(c);
                                    slot[cell] = std::uint32_t(vis.entryCell.size());
                                    vis.entryCell.push_back(std::uint32_t(cell));
                                    vis.entryMask.push_back(0);
                                }
                                vis.entryMask[slot[cell]] |= fan.masks[r];
                            });
                vis.first.push_back(vis.entryCell.size());
            }
            return vis;
        }

        /// Greedy set cover over views (candidate, yaw bin) until `target` of the weight is
        /// seen, lazily re-evaluated: a view's gain only shrinks as cells are covered. The views
        /// in the order chosen; `seen`, the weight they see.
        std::vector<std::size_t> greedyCover(const TourGrids &g, const Visibility &vis,
                                             std::size_t candidates, std::size_t bins,
                                             double target, std::uint64_t &seen)
        {
            std::vector<char> covered(g.cells.count(), 0);
            const auto gainOf = [&](std::size_t view)
            {
                const std::size_t c = view / bins;
                const std::uint32_t bit = std::uint32_t(1) << (view % bins);
                std::uint64_t gain = 0;
                for (std::size_t e = vis.first[c]; e < vis.first[c + 1]; ++e)
                    if ((vis.entryMask[e] & bit) && !covered[vis.entryCell[e]])
                        gain += g.weight[vis.entryCell[e]];
                return gain;
            };
            // Highest gain first, then the lowest view.
            using Item = std::pair<std::uint64_t, std::int64_t>;  // gain, -view
            std::priority_queue<Item> heap;
            for (std::size_t view = 0; view < candidates * bins; ++view)
                if (const std::uint64_t gain = gainOf(view))
                    heap.emplace(gain, -std::int64_t(view));
            seen = 0;
            std::vector<std::size_t> chosen;
            while (double(seen) < target - 1e-9 && !heap.empty())
            {
                const std::size_t view = std::size_t(-heap.top().second);
                heap.pop();
                const std::uint64_t gain = gainOf(view);
                if (gain == 0)
                    continue;
                if (!heap.empty() && Item(gain, -std::int64_t(view)) < heap.top())
                {
                    heap.emplace(gain, -std::int64_t(view));
                    continue;
                }
                chosen.push_back(view);
                seen += gain;
                const std::size_t c = view / bins;
                const std::uint32_t bit = std::uint32_t(1) << (view % bins);
                for (std::size_t e = vis.first[c]; e < vis.first[c + 1]; ++e)
                    if (vis.entryMask[e] & bit)
                        covered[vis.entryCell[e]] = 1;
            }
            return chosen;
        }

        /// The passable cell whose centre is nearest `start`.
        std::size_t startCell(const TourGrids &g, const Vec3 &start)
        {
            std::size_t best = 0;
            double nearest = HUGE_VAL;
            for (std::size_t i = 0; i < g.cells.count(); ++i)
            {
                const Vec3 centre =
                    g.origin +
                    (g.cells.coords(i).cast<double>().array() + 0.5).matrix() * g.cellEdge;
                const double d = (centre - start).squaredNorm();
                if (g.passable[i] && d < nearest)
                {
                    nearest = d;
                    best = i;
                }
            }
            return best;
        }

        /// Path lengths (m) over the passable cells between every two of `nodeCells`.
        Eigen::MatrixXd tourCosts(const TourGrids &g, const std::vector<std::size_t> &nodeCells)
        {
            const int n = int(nodeCells.size());
            Eigen::MatrixXd cost(n, n);
            cost.setZero();
            for (int a = 0; a + 1 < n; ++a)
            {
                const std::vector<std::size_t> later(nodeCells.begin() + a + 1, nodeCells.end());
                const std::vector<double> dist = cellDistances(
                    g.cells, g.passable, nodeCells[std::size_t(a)], later, g.cellEdge);
                for (int b = a + 1; b < n; ++b)
                    cost(a, b) = cost(b, a) = dist[nodeCells[std::size_t(b)]];
            }
            // Box-reachable centres are 6-connected, so their cells are connected too.
            if (!cost.allFinite())
                throw std::logic_error("ReferenceTour: a view's cell is cut off from the start");
            return cost;
        }
    }  // namespace

    ReferenceTour::ReferenceTour(const GroundTruth &truth, const Vec3 &start,
                                 const ReferenceTourParams &p)
    {
        p.validate();
        if (truth.viewableCount() == 0 || truth.boxReachableCount() == 0)
            return;
        const double res = truth.resolution();
        std::vector<Eigen::Vector3i> candidates;
        const TourGrids g = classify(truth, p, candidates);
        candidates_ = candidates.size();
        const Visibility vis = visibility(g, candidates, p, res);
        const std::size_t bins = std::size_t(p.yawBins);
        std::uint64_t seen = 0;
        const std::vector<std::size_t> chosen = greedyCover(
            g, vis, candidates.size(), bins, p.coverageTarget * double(g.totalWeight), seen);
        coverage_ = g.totalWeight > 0 ? double(seen) / double(g.totalWeight) : 0.0;
        if (chosen.empty())
            return;

        // Tour nodes: the start's cell (the passable cell nearest it), then each chosen
        // position once, in the order chosen.
        std::vector<std::size_t> nodes{0};  // candidate index + 1; 0 is the start
        for (const std::size_t view : chosen)
            if (std::find(nodes.begin(), nodes.end(), view / bins + 1) == nodes.end())
                nodes.push_back(view / bins + 1);
        std::vector<std::size_t> nodeCells;
        for (const std::size_t node : nodes)
            nodeCells.push_back(node == 0 ? startCell(g, start) : g.cellOf(candidates[node - 1]));
        const Eigen::MatrixXd cost = tourCosts(g, nodeCells);
        const std::vector<int> order = OpenTour::solve(cost, p.maxTwoOptPasses);
        length_ = OpenTour::length(cost, order);
        for (const int o : order)
        {
            if (o == 0)
                continue;
            const std::size_t c = nodes[std::size_t(o)] - 1;
            for (std::size_t b = 0; b < bins; ++b)
                if (std::find(chosen.begin(), chosen.end(), c * bins + b) != chosen.end())
                    views_.push_back({truth.voxelCenter(candidates[c]), 2 * kPi * b / bins});
        }
    }
}  // namespace hire::sim
