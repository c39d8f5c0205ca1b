#include "hire/planners/hire/InformationGain.h"

#include "InformationGainTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace hire::planners
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * M_PI;
        constexpr double kDegToRad = M_PI / 180.0;
    }  // namespace

    struct InformationGain::Table
    {
        double resolution{0.0};
        int margin{0};  ///< voxels a ray may leave the grid by before its cell is abandoned
        std::vector<detail::ViewEntry> entries;
    };

    void InformationGainParams::setCamera(const CameraModel &camera)
    {
        hfovDeg = camera.hfovDeg;
        vfovDeg = camera.vfovDeg;
        range = camera.range;
    }

    const ParamTable<InformationGainParams> &InformationGainParams::table()
    {
        using P = InformationGainParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .integer("yaw_bins", &P::yawBins, R::closed(1, detail::kMaxYawBins),
                         "InformationGainParams::yawBins", "stored view directions B")
                .real("hfov_deg", &P::hfovDeg, R::open(0, 180), "InformationGainParams::hfovDeg",
                      "horizontal field of view of the camera model (deg)")
                .real("vfov_deg", &P::vfovDeg, R::open(0, 180), "InformationGainParams::vfovDeg",
                      "vertical field of view of the camera model (deg)")
                .real("range", &P::range, R::openClosed(0, 100), "InformationGainParams::range",
                      "farthest voxel counted (m)")
                .real("beam_width_voxels", &P::beamWidthVoxels, R::closed(1, 8),
                      "InformationGainParams::beamWidthVoxels",
                      "occlusion beam width: a shadow edge is placed to within it (voxels)")
                .real("ray_jitter", &P::rayJitter, R::closed(0, 0.5),
                      "InformationGainParams::rayJitter",
                      "jitter of the occlusion rays against aliasing (cell widths)")
                .integer("surface_gap_depth", &P::surfaceGapDepth,
                         R::closed(0, detail::kMaxRangeVoxels),
                         "InformationGainParams::surfaceGapDepth",
                         "unknown voxels a ray counts past a hole in a mapped surface; 0 = eq. 2 "
                         "(ours)");
        return t;
    }

    const ParamTable<InformationGainParams> &InformationGainParams::plannerTable()
    {
        // The camera model follows the configured sensor (setCamera), never a planner key.
        static const ParamTable<InformationGainParams> t =
            table().without({"hfov_deg", "vfov_deg", "range"});
        return t;
    }

    void InformationGainParams::validate() const
    {
        table().check(*this);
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
        if (params_.range / resolution > detail::kMaxRangeVoxels)
            throw InvalidInput("InformationGain range / map resolution must be <= " +
                               std::to_string(int(detail::kMaxRangeVoxels)) + " voxels, got " +
                               std::to_string(params_.range / resolution));
        std::lock_guard<std::mutex> lock(mutex_);
        if (table_ && table_->resolution == resolution)
            return table_;
        auto t = std::make_shared<Table>();
        t->resolution = resolution;
        t->margin = int(std::ceil(0.5 * params_.beamWidthVoxels)) + 1;
        t->entries = detail::buildViewTable(params_, resolution);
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

    namespace
    {
        /// What a ray of the walk has crossed, for InformationGainParams::surfaceGapDepth, as
        /// one integer so that the walk updates it without branches: 0 while the last ray voxel
        /// is free (or the camera's), d > 0 d unknown voxels after a gap in a mapped surface,
        /// kOpenUnknown (and above) in unknown space entered away from any surface.
        using RayDepth = int;
        constexpr RayDepth kOpenUnknown = -(1 << 30);

        /// A cell's subtree on the walk's stack: where it ends, the ray's state at its start.
        struct CellFrame
        {
            std::size_t end;
            RayDepth saved;
            std::size_t savedLastFree;
        };

        /// True when voxel v has occupied voxels on at least two of its six faces: it lies in a
        /// hole of a mapped surface (a hole in a face touches the face around it) or in a
        /// corner. The edge of a surface, a wall running into unexplored space or the rim of
        /// an opening in a slab, touches it on one face only.
        bool inSurface(const OccupancyMap &map, const Eigen::Vector3i &v)
        {
            const Eigen::Vector3i n = map.gridSize();
            int occupied = 0;
            for (int k = 0; k < 3; ++k)
                for (int step = -1; step <= 1; step += 2)
                {
                    Eigen::Vector3i w = v;
                    w[k] += step;
                    if (w[k] >= 0 && w[k] < n[k] && map.stateAt(w) == VoxelState::Occupied &&
                        ++occupied == 2)
                        return true;
                }
            return false;
        }

        /// True when a ray that leaves free space into the unknown voxel v does so through a
        /// gap in a mapped surface: v is a hole in it, or the ray's last free voxel is (a hole
        /// left free where a ray of the camera passed).
        bool isSurfaceGap(const OccupancyMap &map, const Eigen::Vector3i &camera,
                          const Eigen::Vector3i &v, const detail::ViewEntry *lastFree)
        {
            if (inSurface(map, v))
                return true;
            return lastFree != nullptr &&
                   inSurface(map,
                             camera + Eigen::Vector3i(lastFree->dx, lastFree->dy, lastFree->dz));
        }
    }  // namespace

    // The table walk shared by evaluate() and unseenInView(): calls visit(entry, cell, state)
    // for every non-occupied grid voxel the camera at cell c sees with some bin. With
    // gapDepth > 0 each ray carries a RayDepth down the cell tree: a stack of the cells entered
    // restores it where a subtree ends (cells are entered at their first ray voxel, and a
    // subtree ends where the next cell begins, so the stack is kept at cell starts only).
    template <typename Visit>
    void InformationGain::walk(const OccupancyMap &map, const Eigen::Vector3i &c, const Table &t,
                               int gapDepth, Visit &&visit)
    {
        if (gapDepth > 0)
            walkTable<true>(map, c, t, gapDepth, visit);
        else
            walkTable<false>(map, c, t, 0, visit);
    }

    template <bool StopAtGaps, typename Visit>
    void InformationGain::walkTable(const OccupancyMap &map, const Eigen::Vector3i &c,
                                    const Table &t, int gapDepth, Visit &visit)
    {
        const int nx = map.gridSize().x(), ny = map.gridSize().y(), nz = map.gridSize().z();
        const detail::ViewEntry *e = t.entries.data();
        const std::size_t size = t.entries.size();
        [[maybe_unused]] std::array<CellFrame, detail::kMaxCellDepth> stack;
        [[maybe_unused]] int top = 0;
        [[maybe_unused]] RayDepth ray = 0;
        // The table index of the ray's last free voxel (size: none yet, the camera's own).
        [[maybe_unused]] std::size_t lastFree = size;
        for (std::size_t i = 0; i < size;)
        {
            const detail::ViewEntry &en = e[i];
            if constexpr (StopAtGaps)
                if (en.flags & detail::kCellStart)
                {
                    while (top > 0 && i >= stack[std::size_t(top - 1)].end)
                    {
                        --top;
                        ray = stack[std::size_t(top)].saved;
                        lastFree = stack[std::size_t(top)].savedLastFree;
                    }
                    stack[std::size_t(top++)] = {std::size_t(en.end), ray, lastFree};
                }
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
                i = out > t.margin || map.stateAt(near) == VoxelState::Occupied
                        ? std::size_t(en.end)
                        : i + 1;
                continue;
            }
            const Eigen::Vector3i v(x, y, z);
            const VoxelState s = map.stateAt(v);
            if (s == VoxelState::Occupied)
            {
                i = std::size_t(en.end);
                continue;
            }
            if constexpr (StopAtGaps)
            {
                // Only ray voxels move the depth; owned voxels share their ray's.
                const int onRay = en.flags & detail::kRayVoxel;
                const bool unknown = s == VoxelState::Unknown;
                if (unknown && onRay && ray == 0) [[unlikely]]
                    ray = isSurfaceGap(map, c, v, lastFree < size ? &e[lastFree] : nullptr)
                              ? 1
                              : kOpenUnknown;
                else
                    ray = unknown ? ray + onRay : ray * (1 - onRay);
                lastFree = onRay && !unknown ? i : lastFree;
                if (ray > gapDepth) [[unlikely]]
                {
                    i = std::size_t(en.end);
                    continue;
                }
            }
            visit(en, v, s);
            ++i;
        }
    }

    std::pair<double, double> InformationGain::bestView(const OccupancyMap &map,
                                                        const Vec3 &position,
                                                        const VoxelMask *unseen) const
    {
        if (!position.allFinite() || !map.bounds().contains(position))
            return {std::numeric_limits<double>::quiet_NaN(), 0.0};
        return evaluate(map, position, unseen).best();
    }

    YawGains InformationGain::evaluate(const OccupancyMap &map, const Vec3 &position,
                                       const VoxelMask *unseen) const
    {
        const Eigen::Vector3i c = cameraCell(map, position);
        const std::shared_ptr<const Table> t = table(map.resolution());
        const int bins = params_.yawBins;
        // A local array: the compiler knows the counting stores cannot alias the map, so the
        // grid's size and data stay in registers.
        std::array<std::int32_t, 2 * detail::kMaxYawBins + 1> diff;
        std::fill_n(diff.begin(), 2 * bins + 1, 0);
        const VoxelMask *skip = unseen != nullptr && !unseen->empty() ? unseen : nullptr;
        walk(map, c, *t, params_.surfaceGapDepth,
             [&](const detail::ViewEntry &en, const Eigen::Vector3i &v, VoxelState s)
             {
                 const std::int32_t unknown =
                     s == VoxelState::Unknown && (skip == nullptr || !skip->contains(v));
                 diff[en.first] += unknown;
                 diff[std::size_t(en.first) + en.count] -= unknown;
             });
        std::vector<double> gains(std::size_t(bins), 0.0);
        std::int64_t acc = 0;
        for (int k = 0; k < 2 * bins; ++k)
        {
            acc += diff[std::size_t(k)];
            gains[std::size_t(k % bins)] += double(acc);
        }
        return YawGains(std::move(gains));
    }

    std::vector<Eigen::Vector3i> InformationGain::unseenInView(const OccupancyMap &map,
                                                               const Vec3 &position, double yaw,
                                                               int marginBins, double reach) const
    {
        if (!std::isfinite(yaw) || !std::isfinite(reach) || marginBins < 0)
            throw InvalidInput(
                "InformationGain::unseenInView: yaw and reach must be finite, "
                "marginBins >= 0");
        const Eigen::Vector3i c = cameraCell(map, position);
        const std::shared_ptr<const Table> t = table(map.resolution());
        const int bins = params_.yawBins;
        const double width = kTwoPi / double(bins);
        // remainder() is exact for any finite yaw: the bin index stays small.
        const double wrapped = std::remainder(yaw, kTwoPi);  // in [-pi, pi]
        const int centre = (int(std::lround(wrapped / width)) % bins + bins) % bins;
        const double reach2 = std::pow(reach / map.resolution(), 2);
        std::vector<Eigen::Vector3i> out;
        walk(map, c, *t, params_.surfaceGapDepth,
             [&](const detail::ViewEntry &en, const Eigen::Vector3i &v, VoxelState s)
             {
                 if (s != VoxelState::Unknown ||
                     double(en.dx * en.dx + en.dy * en.dy + en.dz * en.dz) > reach2)
                     return;
                 for (int k = -marginBins; k <= marginBins; ++k)
                 {
                     const int b = ((centre + k) % bins + bins) % bins;
                     if ((b - int(en.first) + bins) % bins >= int(en.count))
                         return;
                 }
                 out.push_back(v);
             });
        return out;
    }

    Eigen::Vector3i InformationGain::cameraCell(const OccupancyMap &map, const Vec3 &position)
    {
        requireFinite(position, "InformationGain position");
        Eigen::Vector3i c;
        if (!map.toIndex(position, c))
            throw InvalidInput("InformationGain position is outside the map grid");
        return c;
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
