#include "hire/sim/DepthCamera.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hire/sim/GeometryQueries.h"
#include "hire/sim/StaticScene.h"

namespace hire::sim
{
    namespace
    {
        /// Depth (m) of the plane that clips primitives before projection. Any positive value
        /// gives the same images: primitives reaching in front of it are tested on every pixel.
        constexpr double kNearPlane = 0.01;
        /// Relative inflation of the near region, so that touching counts as reaching into it.
        constexpr double kNearInflation = 1.01;
        /// Pixels added around each projected rectangle against rounding at its border.
        constexpr int kRectMargin = 1;

        struct Rect
        {
            int u0{0}, u1{-1}, v0{0}, v1{-1};
            bool empty() const { return u1 < u0 || v1 < v0; }
        };

        /// One frame being rendered: the pose, the z-buffer (z-depth per pixel, +inf = none).
        class Frame
        {
        public:
            Frame(const CameraIntrinsics &k, const std::vector<double> &xn,
                  const std::vector<double> &yn, const std::vector<double> &tMax, double range,
                  const Eigen::Isometry3d &T_world_optical)
                : k_(k),
                  xn_(xn),
                  yn_(yn),
                  tMax_(tMax),
                  range_(range),
                  r_(T_world_optical.linear()),
                  o_(T_world_optical.translation()),
                  buf_(tMax.size(), kInfinity)
            {
                const double ax = std::max(std::abs(xn.front()), std::abs(xn.back()));
                const double ay = std::max(std::abs(yn.front()), std::abs(yn.back()));
                const double n = kNearPlane * kNearInflation;
                nearRegion_ = Box3(Vec3(-n * ax, -n * ay, -n), Vec3(n * ax, n * ay, n));
            }

            /// World-frame ray direction of pixel (u, v) with unit optical z component, so the
            /// ray parameter is the z-depth.
            Vec3 ray(int u, int v) const
            {
                return r_.col(2) + yn_[std::size_t(v)] * r_.col(1) +
                       xn_[std::size_t(u)] * r_.col(0);
            }

            /// Pixels whose rays can hit the box: its projection after near-plane clipping.
            Rect project(const geom::Obb &b) const
            {
                Rect all{0, k_.width - 1, 0, k_.height - 1};
                if (b.bounds().exteriorDistance(o_) > range_)
                    return Rect();
                geom::Obb opt = b;  // the box in the optical frame
                opt.center = r_.transpose() * (b.center - o_);
                opt.rotation = r_.transpose() * b.rotation;
                if (geom::overlaps(nearRegion_, opt))
                    return all;  // hits closer than the near plane are possible: test every ray
                std::array<Vec3, 8> c;
                for (int i = 0; i < 8; ++i)
                    c[std::size_t(i)] = opt.corner(i);
                std::array<Vec3, 20> pts;  // corners in front of the near plane, edge crossings
                std::size_t n = 0;
                for (const Vec3 &p : c)
                    if (p.z() >= kNearPlane)
                        pts[n++] = p;
                for (int i = 0; i < 8; ++i)
                    for (int a = 0; a < 3; ++a)
                    {
                        const int j = i | (1 << a);
                        if (j == i)
                            continue;
                        const Vec3 &p = c[std::size_t(i)], &q = c[std::size_t(j)];
                        if ((p.z() - kNearPlane) * (q.z() - kNearPlane) < 0.0)
                            pts[n++] = p + (kNearPlane - p.z()) / (q.z() - p.z()) * (q - p);
                    }
                return rectOf(pts.data(), n);
            }

            /// Pixels whose rays can hit the triangle: its part between the near plane and
            /// z = range (no ray reaches deeper), projected.
            Rect project(const Triangle &t) const
            {
                const Triangle opt{r_.transpose() * (t.a - o_), r_.transpose() * (t.b - o_),
                                   r_.transpose() * (t.c - o_)};
                if (geom::touches(nearRegion_, opt))
                    return Rect{0, k_.width - 1, 0, k_.height - 1};
                // Sutherland-Hodgman against kNearPlane <= z <= range: at most 5 vertices.
                std::array<Vec3, 8> poly{opt.a, opt.b, opt.c}, next;
                std::size_t n = 3;
                for (const double sign : {1.0, -1.0})
                {
                    const double c = sign > 0.0 ? kNearPlane : -range_;  // sign * z >= c
                    std::size_t m = 0;
                    for (std::size_t i = 0; i < n; ++i)
                    {
                        const Vec3 &p = poly[i], &q = poly[(i + 1) % n];
                        const double dp = sign * p.z() - c, dq = sign * q.z() - c;
                        if (dp >= 0.0)
                            next[m++] = p;
                        if (dp * dq < 0.0)
                            next[m++] = p + dp / (dp - dq) * (q - p);
                    }
                    poly = next;
                    n = m;
                }
                return rectOf(poly.data(), n);
            }

            /// The pixel rectangle of optical-frame points in front of the near plane (empty
            /// for none).
            Rect rectOf(const Vec3 *pts, std::size_t n) const
            {
                double umin = kInfinity, umax = -kInfinity, vmin = kInfinity, vmax = -kInfinity;
                for (std::size_t i = 0; i < n; ++i)
                {
                    const Vec3 &p = pts[i];
                    const double u = k_.fx * p.x() / p.z() + k_.cx,
                                 v = k_.fy * p.y() / p.z() + k_.cy;
                    umin = std::min(umin, u);
                    umax = std::max(umax, u);
                    vmin = std::min(vmin, v);
                    vmax = std::max(vmax, v);
                }
                if (umin > umax)
                    return Rect();  // entirely behind the near plane and out of the near region
                auto lo = [](double x, int n)
                { return int(std::clamp(std::ceil(x - 0.5) - kRectMargin, 0.0, double(n))); };
                auto hi = [](double x, int n)
                { return int(std::clamp(std::floor(x - 0.5) + kRectMargin, -1.0, double(n - 1))); };
                return Rect{lo(umin, k_.width), hi(umax, k_.width), lo(vmin, k_.height),
                            hi(vmax, k_.height)};
            }

            void keep(int u, int v, double t)
            {
                const std::size_t i = std::size_t(v) * std::size_t(k_.width) + std::size_t(u);
                if (t < buf_[i] && t <= tMax_[i])
                    buf_[i] = t;
            }

            void drawBox(const geom::Obb &b)
            {
                const Rect rect = project(b);
                if (rect.empty())
                    return;
                // Rays in the box frame: origin ob, direction m * (xn, yn, 1).
                const Eigen::Matrix3d m = b.rotation.transpose() * r_;
                const Vec3 ob = b.rotation.transpose() * (o_ - b.center);
                const Box3 local(-b.half, b.half);
                for (int v = rect.v0; v <= rect.v1; ++v)
                {
                    const Vec3 base = m.col(2) + yn_[std::size_t(v)] * m.col(1);
                    for (int u = rect.u0; u <= rect.u1; ++u)
                    {
                        double t;
                        if (geom::rayAabb(ob, base + xn_[std::size_t(u)] * m.col(0), local, t))
                            keep(u, v, t);
                    }
                }
            }

            void drawCylinder(const geom::UprightCylinder &c)
            {
                const Rect rect = project(geom::Obb::fromAligned(c.bounds()));
                for (int v = rect.v0; v <= rect.v1; ++v)
                    for (int u = rect.u0; u <= rect.u1; ++u)
                    {
                        double t;
                        if (geom::rayCylinder(o_, ray(u, v), c, t))
                            keep(u, v, t);
                    }
            }

            void drawTriangle(const Triangle &t)
            {
                if (geom::pointDistance(o_, t) > range_)
                    return;
                const Rect rect = project(t);
                for (int v = rect.v0; v <= rect.v1; ++v)
                    for (int u = rect.u0; u <= rect.u1; ++u)
                    {
                        double s;
                        if (geom::rayTriangle(o_, ray(u, v), t, s))
                            keep(u, v, s);
                    }
            }

            void drawFloor()
            {
                for (int v = 0; v < k_.height; ++v)
                    for (int u = 0; u < k_.width; ++u)
                    {
                        double t;
                        if (geom::rayFloor(o_, ray(u, v), t))
                            keep(u, v, t);
                    }
            }

            /// Voxel traversal per pixel, no farther than the nearest hit found so far.
            void traceVoxels(const VoxelObstacleGrid &g)
            {
                for (int v = 0; v < k_.height; ++v)
                    for (int u = 0; u < k_.width; ++u)
                    {
                        const std::size_t i =
                            std::size_t(v) * std::size_t(k_.width) + std::size_t(u);
                        const Vec3 d = ray(u, v);
                        const double n = d.norm();
                        const double s = g.raycast(o_, d / n, std::min(buf_[i], tMax_[i]) * n);
                        if (std::isfinite(s))
                            keep(u, v, s / n);
                    }
            }

            const std::vector<double> &buffer() const { return buf_; }

        private:
            const CameraIntrinsics &k_;
            const std::vector<double> &xn_, &yn_, &tMax_;
            double range_;
            Eigen::Matrix3d r_;  ///< world_R_optical
            Vec3 o_;
            std::vector<double> buf_;
            Box3 nearRegion_;  ///< optical frame box holding every ray point with z < kNearPlane
        };
    }  // namespace

    const ParamTable<DepthCameraParams> &DepthCameraParams::table()
    {
        using P = DepthCameraParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .integer("width", &P::width, R::closed(1, 640), "depth camera width",
                         "image width (pixels)")
                .integer("height", &P::height, R::closed(1, 480), "depth camera height",
                         "image height (pixels)")
                .real("hfov_deg", &P::hfovDeg, R::closed(1, 179), "depth camera hfovDeg",
                      "full horizontal field of view (deg)")
                .real("vfov_deg", &P::vfovDeg, R::closed(1, 179), "depth camera vfovDeg",
                      "full vertical field of view (deg)")
                .real("range", &P::range, R::openClosed(0, 100), "depth camera range",
                      "farthest return along a ray (m)")
                .real("rate_hz", &P::rateHz, R::openClosed(0, 1000), "depth camera rateHz",
                      "frames per simulated second")
                .real("noise_std", &P::noiseStd, R::closed(0, 1), "depth camera noiseStd",
                      "std. dev. of Gaussian depth noise (m)")
                .integer("seed", &P::seed, R::closed(0, 4294967295.0), "depth camera seed",
                         "seed of the noise stream");
        return t;
    }

    void DepthCameraParams::validate() const
    {
        table().check(*this);
    }

    DepthCamera::DepthCamera(const DepthCameraParams &params) : params_(params), rng_(params.seed)
    {
        params_.validate();
        intrinsics_ = CameraIntrinsics::fromFov(params_.width, params_.height, params_.hfovDeg,
                                                params_.vfovDeg);
        for (int u = 0; u < params_.width; ++u)
            xn_.push_back((u + 0.5 - intrinsics_.cx) / intrinsics_.fx);
        for (int v = 0; v < params_.height; ++v)
            yn_.push_back((v + 0.5 - intrinsics_.cy) / intrinsics_.fy);
        for (int v = 0; v < params_.height; ++v)
            for (int u = 0; u < params_.width; ++u)
                tMax_.push_back(params_.range /
                                Vec3(xn_[std::size_t(u)], yn_[std::size_t(v)], 1.0).norm());
    }

    DepthImage DepthCamera::render(const World &world, double t,
                                   const Eigen::Isometry3d &T_world_body)
    {
        if (!std::isfinite(t))
            throw InvalidInput("depth camera: time must be finite");
        if (!T_world_body.matrix().allFinite())
            throw InvalidInput("depth camera: body pose must be finite");
        const std::shared_ptr<const StaticScene> scene = world.sceneAt(t);
        Frame frame(intrinsics_, xn_, yn_, tMax_, params_.range, T_world_body * opticalToBody());
        if (scene->hasFloor())
            frame.drawFloor();
        // Only primitives listed near the camera can be within range.
        const Vec3 o = T_world_body.translation();
        scene->candidates(
            Box3(o - Vec3::Constant(params_.range), o + Vec3::Constant(params_.range)),
            candidates_);
        const std::size_t nb = scene->boxes().size(), nc = scene->cylinders().size();
        for (const std::uint32_t item : candidates_)
            if (item < nb)
                frame.drawBox(scene->boxes()[item]);
            else if (item < nb + nc)
                frame.drawCylinder(scene->cylinders()[item - nb]);
            else
                frame.drawTriangle(scene->triangles()[item - nb - nc]);
        for (const Person &p : world.people)
            frame.drawBox(geom::Obb::fromAligned(p.boxAt(t)));
        if (scene->voxels())
            frame.traceVoxels(*scene->voxels());

        DepthImage image(params_.width, params_.height, 0.0f);
        std::normal_distribution<double> noise(0.0, params_.noiseStd);
        const std::vector<double> &buf = frame.buffer();
        for (std::size_t i = 0; i < buf.size(); ++i)
        {
            if (!std::isfinite(buf[i]) || buf[i] <= 0.0)
                continue;  // no return (a camera inside a solid sees nothing either)
            double z = buf[i];
            if (params_.noiseStd > 0.0)
                z += noise(rng_);
            image.depth[i] = z > 0.0 ? float(z) : 0.0f;
        }
        return image;
    }
}  // namespace hire::sim
