#include "hire/planners/hire/InformationGain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace hire::planners
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * M_PI;
        constexpr double kDegToRad = M_PI / 180.0;
        /// Azimuth cells at the root of the view partition (22.5 deg each). Only the first few
        /// voxels around the camera belong to root cells, so this only shapes the near field.
        constexpr int kRootAzimuthCells = 16;
        /// Largest range / resolution (voxels) a table is built for: the table grows with its
        /// cube (about 8 M entries, 130 MB, at this limit).
        constexpr double kMaxRangeVoxels = 160.0;
        /// Upper end of InformationGainParams::yawBins (sizes evaluate()'s local counters).
        constexpr int kMaxYawBins = 4096;

        /// One voxel read of evaluate(), in visiting order (camera voxel excluded).
        struct Entry
        {
            std::int16_t dx, dy, dz;  ///< offset from the camera voxel
            std::uint16_t first;      ///< first yaw bin that sees the voxel
            std::uint16_t count;      ///< number of consecutive bins (circular) that see it
            std::uint16_t unused;
            std::int32_t end;  ///< where to continue when the voxel is occupied (its shadow ends)
        };
    }  // namespace

    struct InformationGain::Table
    {
        double resolution{0.0};
        int margin{0};  ///< voxels a ray may leave the grid by before its cell is abandoned
        std::vector<Entry> entries;
    };

    void InformationGainParams::validate() const
    {
        if (yawBins < 1 || yawBins > kMaxYawBins)
            throw InvalidInput("InformationGain yawBins must be in [1, 4096], got " +
                               std::to_string(yawBins));
        if (!(hfovDeg > 0.0 && hfovDeg < 180.0))
            throw InvalidInput("InformationGain hfovDeg must be in (0, 180), got " +
                               std::to_string(hfovDeg));
        if (!(vfovDeg > 0.0 && vfovDeg < 180.0))
            throw InvalidInput("InformationGain vfovDeg must be in (0, 180), got " +
                               std::to_string(vfovDeg));
        if (!(range > 0.0 && range <= 100.0))
            throw InvalidInput("InformationGain range must be in (0, 100], got " +
                               std::to_string(range));
        requireInRange(beamWidthVoxels, 1.0, 8.0, "InformationGain beamWidthVoxels");
    }

    // ---------------------------------------------------------------- YawGains

    double YawGains::interpolate(const std::vector<double> &values, double yaw)
    {
        if (!std::isfinite(yaw))
            throw InvalidInput("YawGains yaw must be finite");
        const std::size_t b = values.size();
        if (b == 0)
            return 0.0;
        double u = yaw / (kTwoPi / double(b));
        u -= std::floor(u / double(b)) * double(b);  // u in [0, b)
        std::size_t i0 = std::size_t(std::floor(u));
        const double f = u - std::floor(u);
        i0 %= b;
        return values[i0] * (1.0 - f) + values[(i0 + 1) % b] * f;
    }

    std::pair<double, double> YawGains::best(const std::vector<double> &values)
    {
        if (values.empty())
            return {0.0, 0.0};
        const std::size_t i =
            std::size_t(std::max_element(values.begin(), values.end()) - values.begin());
        double yaw = double(i) * kTwoPi / double(values.size());
        if (yaw > M_PI)
            yaw -= kTwoPi;
        return {yaw, values[i]};
    }

    // ---------------------------------------------------------------- table construction

    namespace
    {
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

            std::vector<Entry> build()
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
                const double cosE =
                    (e0 <= 0.0 && e1 >= 0.0) ? 1.0 : std::cos(std::min(std::abs(e0), std::abs(e1)));
                const double width = std::max((a1 - a0) * cosE, e1 - e0);
                c.tSplit = std::max(tStart, p_.beamWidthVoxels / width);
                cells_.push_back(std::move(c));
                return int(cells_.size()) - 1;
            }

            /// Splits a cell at its tSplit: the wider side always, the other when at least half
            /// as wide, so the cells stay within an aspect ratio of 2.
            void split(int ci)
            {
                const Cell c = cells_[std::size_t(ci)];
                const double cosE = (c.e0 <= 0.0 && c.e1 >= 0.0)
                                        ? 1.0
                                        : std::cos(std::min(std::abs(c.e0), std::abs(c.e1)));
                const double wa = (c.a1 - c.a0) * cosE, we = c.e1 - c.e0, w = std::max(wa, we);
                const int na = wa > 0.5 * w ? 2 : 1, ne = we > 0.5 * w ? 2 : 1;
                const int first = int(cells_.size());
                for (int i = 0; i < na; ++i)
                    for (int j = 0; j < ne; ++j)
                        addCell(c.a0 + (c.a1 - c.a0) * i / na, c.a0 + (c.a1 - c.a0) * (i + 1) / na,
                                c.e0 + (c.e1 - c.e0) * j / ne, c.e0 + (c.e1 - c.e0) * (j + 1) / ne,
                                c.tSplit);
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

            /// Appends a cell's entries in pre-order: the voxels its central ray crosses in
            /// [tStart, tSplit) (these occlude) merged by distance with the voxels it owns, then
            /// its sub-cells; an occluding entry jumps past the whole subtree.
            void emit(int ci, Eigen::Vector3i lastVoxel)
            {
                if (cells_[std::size_t(ci)].subtreeOwned == 0)
                    return;
                const Cell &c = cells_[std::size_t(ci)];  // no cell is added while emitting
                struct Item
                {
                    double key;
                    Eigen::Vector3i v;
                    bool occludes;
                    int view;  ///< -1 when not counted here
                };
                std::vector<Item> items;
                const double a = 0.5 * (c.a0 + c.a1), e = 0.5 * (c.e0 + c.e1);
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
                for (const Item &it : items)
                {
                    Entry en{std::int16_t(it.v.x()),
                             std::int16_t(it.v.y()),
                             std::int16_t(it.v.z()),
                             0,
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
                    emit(c.firstChild + k, lastVoxel);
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
            std::vector<Entry> entries_;
        };
    }  // namespace

    // ---------------------------------------------------------------- InformationGain

    InformationGain::InformationGain(const InformationGainParams &params) : params_(params)
    {
        params_.validate();
    }

    InformationGain::~InformationGain() = default;

    std::shared_ptr<const InformationGain::Table> InformationGain::table(double resolution) const
    {
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw InvalidInput("InformationGain map resolution must be positive and finite");
        if (params_.range / resolution > kMaxRangeVoxels)
            throw InvalidInput("InformationGain range / map resolution must be <= " +
                               std::to_string(int(kMaxRangeVoxels)) + " voxels, got " +
                               std::to_string(params_.range / resolution));
        std::lock_guard<std::mutex> lock(mutex_);
        if (table_ && table_->resolution == resolution)
            return table_;
        auto t = std::make_shared<Table>();
        t->resolution = resolution;
        t->margin = int(std::ceil(0.5 * params_.beamWidthVoxels)) + 1;
        t->entries = TableBuilder(params_, resolution).build();
        table_ = t;
        return table_;
    }

    void InformationGain::prepare(double resolution) const
    {
        table(resolution);
    }

    std::size_t InformationGain::tableSize(double resolution) const
    {
        return table(resolution)->entries.size();
    }

    YawGains InformationGain::evaluate(const OccupancyMap &map, const Vec3 &position) const
    {
        requireFinite(position, "InformationGain position");
        Eigen::Vector3i c;
        if (!map.toIndex(position, c))
            throw InvalidInput("InformationGain position is outside the map grid");
        const std::shared_ptr<const Table> t = table(map.resolution());
        const int bins = params_.yawBins;
        // A local array: the compiler knows the counting stores cannot alias the map, so the
        // grid's size and data stay in registers.
        std::array<std::int32_t, 2 * kMaxYawBins + 1> diff;
        std::fill_n(diff.begin(), 2 * bins + 1, 0);
        const int nx = map.gridSize().x(), ny = map.gridSize().y(), nz = map.gridSize().z();
        const Entry *e = t->entries.data();
        const std::size_t size = t->entries.size();
        for (std::size_t i = 0; i < size;)
        {
            const Entry &en = e[i];
            const int x = c.x() + en.dx, y = c.y() + en.dy, z = c.z() + en.dz;
            if ((unsigned(x) >= unsigned(nx)) | (unsigned(y) >= unsigned(ny)) |
                (unsigned(z) >= unsigned(nz)))
            {
                // Outside the grid: never counted. A ray that has left the grid by more than
                // the margin ends its cell (it does not come back: the grid is a box); closer
                // to the grid it stands for segments that run just inside, so it takes the
                // state of the nearest grid voxel (a wall reaching the bound still occludes).
                const int out = std::max({-x, x - nx + 1, -y, y - ny + 1, -z, z - nz + 1});
                const Eigen::Vector3i near(std::clamp(x, 0, nx - 1), std::clamp(y, 0, ny - 1),
                                           std::clamp(z, 0, nz - 1));
                i = out > t->margin || map.stateAt(near) == VoxelState::Occupied
                        ? std::size_t(en.end)
                        : i + 1;
                continue;
            }
            const VoxelState s = map.stateAt(Eigen::Vector3i(x, y, z));
            if (s == VoxelState::Occupied)
            {
                i = std::size_t(en.end);
                continue;
            }
            const std::int32_t unknown = s == VoxelState::Unknown;
            diff[en.first] += unknown;
            diff[std::size_t(en.first) + en.count] -= unknown;
            ++i;
        }
        std::vector<double> gains(std::size_t(bins), 0.0);
        std::int64_t acc = 0;
        for (int k = 0; k < 2 * bins; ++k)
        {
            acc += diff[std::size_t(k)];
            gains[std::size_t(k % bins)] += double(acc);
        }
        return YawGains(std::move(gains));
    }

    std::size_t InformationGain::bruteForce(const OccupancyMap &map, const Vec3 &position,
                                            double yaw) const
    {
        requireFinite(position, "InformationGain position");
        if (!std::isfinite(yaw))
            throw InvalidInput("InformationGain yaw must be finite");
        Eigen::Vector3i start;
        if (!map.toIndex(position, start))
            throw InvalidInput("InformationGain position is outside the map grid");
        const double res = map.resolution(), r = params_.range;
        const double tanH = std::tan(0.5 * params_.hfovDeg * kDegToRad);
        const double tanV = std::tan(0.5 * params_.vfovDeg * kDegToRad);
        const Vec3 fwd(std::cos(yaw), std::sin(yaw), 0.0), left(-std::sin(yaw), std::cos(yaw), 0.0);
        const Eigen::Vector3i n = map.gridSize();
        const Vec3 gridMin = map.indexCenter(Eigen::Vector3i::Zero()) - Vec3::Constant(0.5 * res);
        const Vec3 a = (position - gridMin) / res;  // grid coordinates of the camera
        Eigen::Vector3i lo, hi;
        for (int k = 0; k < 3; ++k)
        {
            lo[k] = std::max(0, int(std::floor(a[k] - r / res)) - 1);
            hi[k] = std::min(n[k] - 1, int(std::floor(a[k] + r / res)) + 1);
        }
        std::size_t count = 0;
        for (int z = lo.z(); z <= hi.z(); ++z)
            for (int y = lo.y(); y <= hi.y(); ++y)
                for (int x = lo.x(); x <= hi.x(); ++x)
                {
                    const Eigen::Vector3i target(x, y, z);
                    if (target == start || map.stateAt(target) != VoxelState::Unknown)
                        continue;
                    const Vec3 d = map.indexCenter(target) - position;
                    const double f = d.dot(fwd), l = d.dot(left);
                    if (d.norm() > r || f <= 0.0 || std::abs(l) > f * tanH ||
                        std::abs(d.z()) > f * tanV)
                        continue;
                    // Exact traversal of the voxels strictly between the camera and the target.
                    const Vec3 dir = d / res;
                    Eigen::Vector3i v = start, step;
                    Vec3 tMax, tDelta;
                    for (int k = 0; k < 3; ++k)
                    {
                        step[k] = dir[k] > 0 ? 1 : (dir[k] < 0 ? -1 : 0);
                        tDelta[k] = step[k] ? 1.0 / std::abs(dir[k]) : HUGE_VAL;
                        tMax[k] =
                            step[k] ? (v[k] + (step[k] > 0 ? 1.0 : 0.0) - a[k]) / dir[k] : HUGE_VAL;
                    }
                    bool visible = true;
                    while (true)
                    {
                        int k = 0;
                        if (tMax[1] < tMax[k])
                            k = 1;
                        if (tMax[2] < tMax[k])
                            k = 2;
                        if (tMax[k] >= 1.0)
                            break;
                        v[k] += step[k];
                        tMax[k] += tDelta[k];
                        if (v == target)
                            break;
                        if (map.stateAt(v) == VoxelState::Occupied)
                        {
                            visible = false;
                            break;
                        }
                    }
                    count += visible;
                }
        return count;
    }
}  // namespace hire::planners
