#include "InformationGainTable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace hire::planners::detail
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * M_PI;
        constexpr double kDegToRad = M_PI / 180.0;
        /// Azimuth cells at the root of the view partition (22.5 deg each). Only the first few
        /// voxels around the camera belong to root cells, so this only shapes the near field.
        constexpr int kRootAzimuthCells = 16;

        /// SplitMix64's finaliser: a well-mixed 64-bit hash (constants of that generator).
        std::uint64_t mix(std::uint64_t x)
        {
            x += 0x9e3779b97f4a7c15ULL;
            x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
            x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
            return x ^ (x >> 31);
        }

        std::uint64_t bits(double v)
        {
            std::uint64_t b;
            std::memcpy(&b, &v, sizeof b);
            return b;
        }

        /// The top 53 bits of a hash as a double in [0, 1).
        double unit(std::uint64_t h)
        {
            return double(h >> 11) * 0x1.0p-53;
        }

        /// Length of a unit of azimuth at the cell's widest elevation (cos of the elevation
        /// closest to the horizon), so azimuth spans compare with elevation spans.
        double azimuthScale(double e0, double e1)
        {
            return (e0 <= 0.0 && e1 >= 0.0) ? 1.0 : std::cos(std::min(std::abs(e0), std::abs(e1)));
        }

        /// An azimuth x elevation cell of the view partition, owning the voxels whose centre
        /// direction falls inside it at distances [tStart, tSplit) (voxel units).
        struct Cell
        {
            double a0, a1, e0, e1;
            double tStart, tSplit;
            int firstChild{-1};
            int azChildren{0}, elChildren{0};
            std::vector<std::pair<double, int>> owned;  ///< (distance, view index)
            std::size_t subtreeOwned{0};
            double jitterA{0}, jitterE{0};  ///< the ray's offset from the centre, in cell widths
        };

        /// A voxel that some yaw bin sees.
        struct View
        {
            Eigen::Vector3i offset;
            std::uint16_t first, count;
        };

        class TableBuilder
        {
        public:
            TableBuilder(const InformationGainParams &p, double resolution) : p_(p)
            {
                rangeVox_ = p.range / resolution;
                reach_ = int(std::floor(rangeVox_ + 1e-9));
                side_ = 2 * reach_ + 1;
                elevMax_ = 0.5 * p.vfovDeg * kDegToRad;
                rootEl_ =
                    std::max(1, int(std::ceil(2.0 * elevMax_ / (kTwoPi / kRootAzimuthCells))));
                for (int i = 0; i < kRootAzimuthCells; ++i)
                    for (int j = 0; j < rootEl_; ++j)
                        addCell(-M_PI + kTwoPi * i / kRootAzimuthCells,
                                -M_PI + kTwoPi * (i + 1) / kRootAzimuthCells,
                                -elevMax_ + 2.0 * elevMax_ * j / rootEl_,
                                -elevMax_ + 2.0 * elevMax_ * (j + 1) / rootEl_, 0.0);
            }

            std::vector<ViewEntry> build()
            {
                collectViews();
                for (int c = int(cells_.size()) - 1; c >= 0; --c)  // children follow parents
                {
                    Cell &cell = cells_[std::size_t(c)];
                    cell.subtreeOwned += cell.owned.size();
                    for (int k = 0; k < cell.azChildren * cell.elChildren; ++k)
                        cell.subtreeOwned += cells_[std::size_t(cell.firstChild + k)].subtreeOwned;
                }
                onPath_.assign(std::size_t(side_) * side_ * side_, -1);
                for (int r = 0; r < kRootAzimuthCells * rootEl_; ++r)
                    emit(r, Eigen::Vector3i::Zero());
                return std::move(entries_);
            }

        private:
            std::size_t cube(const Eigen::Vector3i &v) const
            {
                return (std::size_t(v.z() + reach_) * side_ + std::size_t(v.y() + reach_)) * side_ +
                       std::size_t(v.x() + reach_);
            }

            int addCell(double a0, double a1, double e0, double e1, double tStart)
            {
                Cell c{a0, a1, e0, e1, tStart, 0.0, -1, 0, 0, {}, 0};
                // Hashed from the seed and the cell's bounds (not drawn in creation order), so a
                // cell gets the same ray whatever else the table holds (e.g. for any yawBins).
                const std::uint64_t h =
                    mix(mix(mix(mix(p_.seed ^ bits(a0)) ^ bits(a1)) ^ bits(e0)) ^ bits(e1));
                c.jitterA = p_.rayJitter * (2.0 * unit(h) - 1.0);
                c.jitterE = p_.rayJitter * (2.0 * unit(mix(h)) - 1.0);
                const double width = std::max((a1 - a0) * azimuthScale(e0, e1), e1 - e0);
                c.tSplit = std::max(tStart, p_.beamWidthVoxels / width);
                cells_.push_back(std::move(c));
                return int(cells_.size()) - 1;
            }

            /// Splits a cell at its tSplit: the wider side always, the other when at least half
            /// as wide, so the cells stay within an aspect ratio of 2.
            void split(int ci)
            {
                const Cell &c = cells_[std::size_t(ci)];
                const double a0 = c.a0, a1 = c.a1, e0 = c.e0, e1 = c.e1, t = c.tSplit;
                const double wa = (a1 - a0) * azimuthScale(e0, e1), we = e1 - e0;
                const double w = std::max(wa, we);
                const int na = wa > 0.5 * w ? 2 : 1, ne = we > 0.5 * w ? 2 : 1;
                const int first = int(cells_.size());
                for (int i = 0; i < na; ++i)  // addCell may reallocate cells_: c is not used
                    for (int j = 0; j < ne; ++j)
                        addCell(a0 + (a1 - a0) * i / na, a0 + (a1 - a0) * (i + 1) / na,
                                e0 + (e1 - e0) * j / ne, e0 + (e1 - e0) * (j + 1) / ne, t);
                Cell &parent = cells_[std::size_t(ci)];
                parent.firstChild = first;
                parent.azChildren = na;
                parent.elChildren = ne;
            }

            /// Every voxel offset within range that some bin sees, with its bins (the exact
            /// frustum test of the class comment), handed to the cell that owns it.
            void collectViews()
            {
                const double tanV = std::tan(elevMax_), halfH = 0.5 * p_.hfovDeg * kDegToRad;
                const double delta = kTwoPi / p_.yawBins;
                for (int z = -reach_; z <= reach_; ++z)
                    for (int y = -reach_; y <= reach_; ++y)
                        for (int x = -reach_; x <= reach_; ++x)
                        {
                            const double rho = std::hypot(double(x), double(y));
                            const double dist = std::sqrt(rho * rho + double(z) * z);
                            if (rho == 0.0 || dist > rangeVox_ || std::abs(z) > rho * tanV)
                                continue;
                            const double w = std::min(
                                halfH, std::acos(std::min(1.0, std::abs(z) / (rho * tanV))));
                            const double theta = std::atan2(double(y), double(x));
                            const long first = long(std::ceil((theta - w) / delta));
                            const long last = long(std::floor((theta + w) / delta));
                            if (last < first)
                                continue;
                            const long b = p_.yawBins;
                            views_.push_back({Eigen::Vector3i(x, y, z),
                                              std::uint16_t(((first % b) + b) % b),
                                              std::uint16_t(last - first + 1)});
                            assign(theta >= M_PI ? theta - kTwoPi : theta,
                                   std::atan2(double(z), rho), dist, int(views_.size()) - 1);
                        }
            }

            void assign(double az, double el, double dist, int view)
            {
                const int i = std::clamp(int((az + M_PI) / (kTwoPi / kRootAzimuthCells)), 0,
                                         kRootAzimuthCells - 1);
                const int j =
                    std::clamp(int((el + elevMax_) / (2.0 * elevMax_ / rootEl_)), 0, rootEl_ - 1);
                int c = i * rootEl_ + j;
                while (dist >= cells_[std::size_t(c)].tSplit)
                {
                    if (cells_[std::size_t(c)].firstChild < 0)
                        split(c);
                    const Cell &cell = cells_[std::size_t(c)];
                    const int ia = cell.azChildren == 2 && az >= 0.5 * (cell.a0 + cell.a1);
                    const int je = cell.elChildren == 2 && el >= 0.5 * (cell.e0 + cell.e1);
                    c = cell.firstChild + ia * cell.elChildren + je;
                }
                cells_[std::size_t(c)].owned.emplace_back(dist, view);
            }

            /// Appends a cell's entries in pre-order: the voxels its (jittered) ray crosses in
            /// [tStart, tSplit) (these occlude) merged by distance with the voxels it owns, then
            /// its sub-cells; an occluding entry jumps past the whole subtree.
            void emit(int ci, Eigen::Vector3i lastVoxel, int depth = 1)
            {
                if (cells_[std::size_t(ci)].subtreeOwned == 0)
                    return;
                if (depth > kMaxCellDepth)
                    throw std::logic_error("InformationGain view table nests cells too deeply");
                const Cell &c = cells_[std::size_t(ci)];  // no cell is added while emitting
                struct Item
                {
                    double key;
                    Eigen::Vector3i v;
                    bool occludes;
                    int view;  ///< -1 when not counted here
                };
                std::vector<Item> items;
                const double a = c.a0 + (0.5 + c.jitterA) * (c.a1 - c.a0);
                const double e = c.e0 + (0.5 + c.jitterE) * (c.e1 - c.e0);
                const Eigen::Vector3d dir(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a),
                                          std::sin(e));
                traverse(dir, c.tStart, std::min(c.tSplit, rangeVox_),
                         [&](const Eigen::Vector3i &v)
                         {
                             if (v == lastVoxel || v.isZero())
                                 return;
                             lastVoxel = v;
                             const std::size_t k = cube(v);
                             onPath_[k] = ci;
                             items.push_back({v.cast<double>().norm(), v, true, -1});
                         });
                for (const auto &o : c.owned)
                {
                    const View &view = views_[std::size_t(o.second)];
                    if (onPath_[cube(view.offset)] == ci)
                    {
                        for (Item &it : items)
                            if (it.occludes && it.v == view.offset)
                                it.view = o.second;
                        continue;
                    }
                    items.push_back({o.first, view.offset, false, o.second});
                }
                std::stable_sort(items.begin(), items.end(),
                                 [](const Item &x, const Item &y) { return x.key < y.key; });
                const std::size_t start = entries_.size();
                bool first = true;
                for (const Item &it : items)
                {
                    std::uint8_t flags = 0;
                    if (it.occludes)
                    {
                        flags = first ? kRayVoxel | kCellStart : kRayVoxel;
                        first = false;
                    }
                    ViewEntry en{std::int8_t(it.v.x()),
                                 std::int8_t(it.v.y()),
                                 std::int8_t(it.v.z()),
                                 flags,
                                 0,
                                 0,
                                 it.occludes ? 0 : std::int32_t(entries_.size() + 1)};
                    if (it.view >= 0)
                    {
                        en.first = views_[std::size_t(it.view)].first;
                        en.count = views_[std::size_t(it.view)].count;
                    }
                    entries_.push_back(en);
                }
                for (int k = 0; k < c.azChildren * c.elChildren; ++k)
                    emit(c.firstChild + k, lastVoxel, depth + 1);
                for (std::size_t i = start; i < start + items.size(); ++i)
                    if (entries_[i].end == 0)
                        entries_[i].end = std::int32_t(entries_.size());
            }

            /// Voxels (voxel units, camera voxel centred at the origin) crossed by the ray
            /// t * dir for t in [t0, t1), in order (Amanatides-Woo traversal).
            template <typename Visit>
            void traverse(const Eigen::Vector3d &dir, double t0, double t1, Visit visit) const
            {
                const Eigen::Vector3d p = dir * t0;
                Eigen::Vector3i v((p.array() + 0.5).floor().cast<int>());
                Eigen::Vector3i step;
                Eigen::Vector3d tMax, tDelta;
                for (int k = 0; k < 3; ++k)
                {
                    step[k] = dir[k] > 0 ? 1 : (dir[k] < 0 ? -1 : 0);
                    tDelta[k] = step[k] ? 1.0 / std::abs(dir[k]) : HUGE_VAL;
                    tMax[k] = step[k] ? t0 + (v[k] + 0.5 * step[k] - p[k]) / dir[k] : HUGE_VAL;
                }
                for (double t = t0; t < t1;)
                {
                    if ((v.array().abs() <= reach_).all())
                        visit(v);
                    int k = 0;
                    if (tMax[1] < tMax[k])
                        k = 1;
                    if (tMax[2] < tMax[k])
                        k = 2;
                    t = tMax[k];
                    v[k] += step[k];
                    tMax[k] += tDelta[k];
                }
            }

            const InformationGainParams &p_;
            double rangeVox_{0}, elevMax_{0};
            int reach_{0}, side_{0}, rootEl_{1};
            std::vector<Cell> cells_;
            std::vector<View> views_;
            std::vector<int> onPath_;  ///< per cube voxel: last cell whose ray crossed it
            std::vector<ViewEntry> entries_;
        };
    }  // namespace

    std::vector<ViewEntry> buildViewTable(const InformationGainParams &params, double resolution)
    {
        return TableBuilder(params, resolution).build();
    }
}  // namespace hire::planners::detail
