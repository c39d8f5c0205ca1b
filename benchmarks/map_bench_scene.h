// A synthetic room for the map benchmarks: walls 2-6 m from a camera flying a circle, a few
// pillars and boxes, a window that gives no return, and seeded random drop-outs. Depth images
// are ray cast analytically against axis-aligned boxes.
#ifndef HIRE_BENCHMARKS_MAP_BENCH_SCENE_H
#define HIRE_BENCHMARKS_MAP_BENCH_SCENE_H

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hire/map/OccupancyMap.h"

namespace hire::bench
{
    struct Frame
    {
        Eigen::Isometry3d pose;
        DepthImage image;
    };

    class RoomScene
    {
    public:
        RoomScene()
        {
            // room interior x in [-6, 6], y in [-5, 5], z in [0, 3]; 0.2 m thick walls
            solids_ = {Box3(Vec3(-6.2, -5.2, -0.2), Vec3(6.2, 5.2, 0.0)),  // floor
                       Box3(Vec3(-6.2, -5.2, 3.0), Vec3(6.2, 5.2, 3.2)),   // ceiling
                       Box3(Vec3(-6.2, -5.2, 0.0), Vec3(-6.0, 5.2, 3.0)),  // walls
                       Box3(Vec3(6.0, -5.2, 0.0), Vec3(6.2, 5.2, 3.0)),
                       Box3(Vec3(-6.0, -5.2, 0.0), Vec3(6.0, -5.0, 3.0)),
                       Box3(Vec3(-6.0, 5.0, 0.0), Vec3(6.0, 5.2, 3.0)),
                       Box3(Vec3(2.5, 1.5, 0.0), Vec3(3.0, 2.0, 3.0)),  // pillars
                       Box3(Vec3(-3.0, -2.5, 0.0), Vec3(-2.5, -2.0, 3.0)),
                       Box3(Vec3(-1.0, 2.5, 0.0), Vec3(0.5, 3.5, 0.9)),  // table, crates
                       Box3(Vec3(3.5, -3.5, 0.0), Vec3(4.5, -2.5, 1.2))};
            window_ = Box3(Vec3(6.0, -2.0, 1.0), Vec3(6.0, 1.0, 2.2));  // on the +x wall
        }

        /// Camera pose i of n on a circle of radius 1.5 m at 1.2 m, looking outwards-ish.
        static Eigen::Isometry3d pose(int i, int n)
        {
            const double a = 2.0 * M_PI * i / n;
            const Vec3 p(1.5 * std::cos(a), 1.5 * std::sin(a), 1.2);
            return bodyPose(p, a + 0.6) * opticalToBody();
        }

        /// Depth image from T_world_optical; window pixels and ~3% drop-outs give no return.
        DepthImage render(const CameraIntrinsics &k, const Eigen::Isometry3d &T,
                          std::mt19937_64 &rng) const
        {
            DepthImage img(k.width, k.height);
            std::bernoulli_distribution dropout(0.03);
            const Vec3 o = T.translation();
            for (int v = 0; v < k.height; ++v)
                for (int u = 0; u < k.width; ++u)
                {
                    // optical ray with unit z: the hit parameter is the z-depth
                    const Vec3 d =
                        T.linear() * Vec3((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
                    double t = std::numeric_limits<double>::infinity();
                    for (const Box3 &b : solids_)
                        t = std::min(t, hit(b, o, d));
                    const Vec3 p = o + t * d;
                    const bool inWindow = std::isfinite(t) && std::abs(p.x() - 6.0) < 1e-6 &&
                                          window_.min().y() <= p.y() &&
                                          p.y() <= window_.max().y() &&
                                          window_.min().z() <= p.z() && p.z() <= window_.max().z();
                    img.at(u, v) = inWindow || dropout(rng) || !std::isfinite(t) ? 0.0f : float(t);
                }
            return img;
        }

        std::vector<Frame> frames(const CameraIntrinsics &k, int n, std::uint64_t seed) const
        {
            std::mt19937_64 rng(seed);
            std::vector<Frame> out;
            for (int i = 0; i < n; ++i)
            {
                const Eigen::Isometry3d T = pose(i, n);
                out.push_back({T, render(k, T, rng)});
            }
            return out;
        }

    private:
        /// Entry parameter of the ray o + t d into box b (slab method), infinity on a miss.
        static double hit(const Box3 &b, const Vec3 &o, const Vec3 &d)
        {
            double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
            for (int i = 0; i < 3; ++i)
            {
                if (d[i] == 0.0)
                {
                    if (o[i] < b.min()[i] || o[i] > b.max()[i])
                        return std::numeric_limits<double>::infinity();
                    continue;
                }
                double ta = (b.min()[i] - o[i]) / d[i], tb = (b.max()[i] - o[i]) / d[i];
                if (ta > tb)
                    std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
            }
            return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
        }

        std::vector<Box3> solids_;
        Box3 window_;
    };

    /// The paper's camera (Table I): 86 x 57 deg, 5 m range.
    constexpr double kHfov = 86.0, kVfov = 57.0, kMinRange = 0.1, kMaxRange = 5.0;
    /// The paper's robot collision box 0.5 x 0.5 x 0.3 m (half extents).
    inline Vec3 robotHalfExtents()
    {
        return Vec3(0.25, 0.25, 0.15);
    }
}  // namespace hire::bench

#endif
