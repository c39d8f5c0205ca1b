#include "hire/sim/GeometryQueries.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hire/sim/World.h"

namespace hire::sim::geom
{
    namespace
    {
        /// |R^T R - I| entries above this make a rotation invalid (loaders write 1e-9 accuracy).
        constexpr double kOrthonormalTolerance = 1e-6;
        /// A box axis whose world z component is within this of +-1 is taken as vertical.
        constexpr double kVerticalTolerance = 1e-12;
        /// Edge cross products shorter than this are parallel edges; the face axes cover them.
        constexpr double kDegenerateAxis = 1e-9;

        /// Slab test of one axis; false when the ray misses the slab [lo, hi].
        inline bool slab(double o, double d, double lo, double hi, double &tEnter, double &tExit)
        {
            if (d == 0.0)
                return o >= lo && o <= hi;
            const double inv = 1.0 / d;
            double t1 = (lo - o) * inv;
            double t2 = (hi - o) * inv;
            if (t1 > t2)
                std::swap(t1, t2);
            tEnter = std::max(tEnter, t1);
            tExit = std::min(tExit, t2);
            return tEnter <= tExit;
        }

        inline bool finish(double tEnter, double tExit, double &s)
        {
            if (tEnter > tExit || tExit < 0.0)
                return false;
            s = std::max(tEnter, 0.0);
            return true;
        }

        inline Vec3 aabbCorner(const Box3 &a, int k)
        {
            return Vec3((k & 1) ? a.max().x() : a.min().x(), (k & 2) ? a.max().y() : a.min().y(),
                        (k & 4) ? a.max().z() : a.min().z());
        }

        /// The 12 edges of a box as corner index pairs (corners differing in one bit).
        constexpr std::array<std::array<int, 2>, 12> kEdges{{{0, 1},
                                                             {2, 3},
                                                             {4, 5},
                                                             {6, 7},
                                                             {0, 2},
                                                             {1, 3},
                                                             {4, 6},
                                                             {5, 7},
                                                             {0, 4},
                                                             {1, 5},
                                                             {2, 6},
                                                             {3, 7}}};

        inline double gap(double aMin, double aMax, double bMin, double bMax)
        {
            return std::max({0.0, aMin - bMax, bMin - aMax});
        }

        /// Distance from 2-D point p to the axis-aligned rectangle [lo, hi].
        inline double pointRect(const Eigen::Vector2d &p, const Eigen::Vector2d &lo,
                                const Eigen::Vector2d &hi)
        {
            const double dx = std::max({0.0, lo.x() - p.x(), p.x() - hi.x()});
            const double dy = std::max({0.0, lo.y() - p.y(), p.y() - hi.y()});
            return std::hypot(dx, dy);
        }
    }  // namespace

    Obb Obb::fromOriented(const OrientedBox &box, const std::string &what)
    {
        requireFinite(box.center, what + " centre");
        requireFinite(box.size, what + " size");
        if (!(box.size.array() > 0.0).all())
            throw InvalidInput(what + " size must be positive in every axis");
        if (!box.rotation.allFinite() ||
            !((box.rotation.transpose() * box.rotation - Eigen::Matrix3d::Identity())
                  .cwiseAbs()
                  .maxCoeff() <= kOrthonormalTolerance))
            throw InvalidInput(what + " rotation must be an orthonormal matrix");
        Obb b;
        b.center = box.center;
        b.half = 0.5 * box.size;
        b.rotation = box.rotation;
        b.verticalAxis = -1;
        for (int k = 0; k < 3; ++k)
            if (std::abs(std::abs(box.rotation(2, k)) - 1.0) <= kVerticalTolerance)
                b.verticalAxis = k;
        return b;
    }

    Obb Obb::fromAligned(const Box3 &box)
    {
        Obb b;
        b.center = box.center();
        b.half = 0.5 * box.sizes();
        b.verticalAxis = 2;
        return b;
    }

    Box3 Obb::bounds() const
    {
        const Vec3 e = rotation.cwiseAbs() * half;
        return Box3(center - e, center + e);
    }

    Vec3 Obb::corner(int k) const
    {
        const Vec3 s((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                     (k & 4) ? half.z() : -half.z());
        return center + rotation * s;
    }

    UprightCylinder UprightCylinder::fromCylinder(const Cylinder &cylinder, const std::string &what)
    {
        requireFinite(cylinder.center, what + " centre");
        if (!(std::isfinite(cylinder.radius) && cylinder.radius > 0.0))
            throw InvalidInput(what + " radius must be positive and finite");
        if (!(std::isfinite(cylinder.height) && cylinder.height > 0.0))
            throw InvalidInput(what + " height must be positive and finite");
        UprightCylinder c;
        c.center = cylinder.center;
        c.radius = cylinder.radius;
        c.halfHeight = 0.5 * cylinder.height;
        return c;
    }

    Box3 UprightCylinder::bounds() const
    {
        const Vec3 e(radius, radius, halfHeight);
        return Box3(center - e, center + e);
    }

    bool rayObb(const Vec3 &origin, const Vec3 &dir, const Obb &box, double &s)
    {
        const Vec3 o = box.rotation.transpose() * (origin - box.center);
        const Vec3 d = box.rotation.transpose() * dir;
        double tEnter = -kInfinity, tExit = kInfinity;
        for (int i = 0; i < 3; ++i)
            if (!slab(o[i], d[i], -box.half[i], box.half[i], tEnter, tExit))
                return false;
        return finish(tEnter, tExit, s);
    }

    bool rayAabb(const Vec3 &origin, const Vec3 &dir, const Box3 &box, double &s)
    {
        double tEnter = -kInfinity, tExit = kInfinity;
        for (int i = 0; i < 3; ++i)
            if (!slab(origin[i], dir[i], box.min()[i], box.max()[i], tEnter, tExit))
                return false;
        return finish(tEnter, tExit, s);
    }

    bool rayCylinder(const Vec3 &origin, const Vec3 &dir, const UprightCylinder &cyl, double &s)
    {
        double tEnter = -kInfinity, tExit = kInfinity;
        if (!slab(origin.z(), dir.z(), cyl.center.z() - cyl.halfHeight,
                  cyl.center.z() + cyl.halfHeight, tEnter, tExit))
            return false;
        const double px = origin.x() - cyl.center.x(), py = origin.y() - cyl.center.y();
        const double a = dir.x() * dir.x() + dir.y() * dir.y();
        const double c = px * px + py * py - cyl.radius * cyl.radius;
        if (a == 0.0)
        {
            if (c > 0.0)
                return false;
        }
        else
        {
            const double b = px * dir.x() + py * dir.y();  // half of the linear coefficient
            const double disc = b * b - a * c;
            if (disc < 0.0)
                return false;
            // Numerically stable roots: q = -(b + sign(b) sqrt(disc)), roots q / a and c / q.
            const double q = -(b + std::copysign(std::sqrt(disc), b));
            double t1 = q / a;
            double t2 = (q != 0.0) ? c / q : t1;
            if (t1 > t2)
                std::swap(t1, t2);
            tEnter = std::max(tEnter, t1);
            tExit = std::min(tExit, t2);
        }
        return finish(tEnter, tExit, s);
    }

    bool rayFloor(const Vec3 &origin, const Vec3 &dir, double &s)
    {
        if (origin.z() <= 0.0)
        {
            s = 0.0;
            return true;
        }
        if (dir.z() >= 0.0)
            return false;
        s = -origin.z() / dir.z();
        return true;
    }

    bool containsPoint(const Obb &box, const Vec3 &p)
    {
        const Vec3 l = box.rotation.transpose() * (p - box.center);
        return (l.cwiseAbs().array() <= box.half.array()).all();
    }

    bool containsPoint(const UprightCylinder &cyl, const Vec3 &p)
    {
        const double dx = p.x() - cyl.center.x(), dy = p.y() - cyl.center.y();
        return std::abs(p.z() - cyl.center.z()) <= cyl.halfHeight &&
               dx * dx + dy * dy <= cyl.radius * cyl.radius;
    }

    bool overlaps(const Box3 &a, const Box3 &b)
    {
        return (a.min().array() < b.max().array()).all() &&
               (b.min().array() < a.max().array()).all();
    }

    bool overlaps(const Box3 &a, const Obb &b)
    {
        const Vec3 ha = 0.5 * a.sizes();
        const Vec3 t = b.center - a.center();
        const Eigen::Matrix3d &r = b.rotation;
        auto separatedAlong = [&](const Vec3 &l)
        {
            const double ra = ha.dot(l.cwiseAbs());
            const double rb = b.half.x() * std::abs(l.dot(r.col(0))) +
                              b.half.y() * std::abs(l.dot(r.col(1))) +
                              b.half.z() * std::abs(l.dot(r.col(2)));
            return std::abs(t.dot(l)) >= ra + rb;
        };
        for (int i = 0; i < 3; ++i)
            if (separatedAlong(Vec3::Unit(i)) || separatedAlong(r.col(i)))
                return false;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
            {
                const Vec3 l = Vec3::Unit(i).cross(r.col(j));
                if (l.squaredNorm() > kDegenerateAxis * kDegenerateAxis && separatedAlong(l))
                    return false;
            }
        return true;
    }

    bool overlaps(const Box3 &a, const UprightCylinder &c)
    {
        if (!(a.min().z() < c.center.z() + c.halfHeight &&
              c.center.z() - c.halfHeight < a.max().z()))
            return false;
        const double dx = std::max({0.0, a.min().x() - c.center.x(), c.center.x() - a.max().x()});
        const double dy = std::max({0.0, a.min().y() - c.center.y(), c.center.y() - a.max().y()});
        return dx * dx + dy * dy < c.radius * c.radius;
    }

    double distance(const Box3 &a, const Box3 &b)
    {
        double sq = 0.0;
        for (int i = 0; i < 3; ++i)
        {
            const double g = gap(a.min()[i], a.max()[i], b.min()[i], b.max()[i]);
            sq += g * g;
        }
        return std::sqrt(sq);
    }

    double distance(const Box3 &a, const Obb &b)
    {
        if (overlaps(a, b))
            return 0.0;
        if (b.verticalAxis >= 0)
        {
            // Prism case: the box is a rectangle (axes u, v in x-y) times a z interval.
            const int k = b.verticalAxis;
            const int i = (k + 1) % 3, j = (k + 2) % 3;
            const Eigen::Vector2d u = b.rotation.col(i).head<2>().normalized();
            const Eigen::Vector2d v = b.rotation.col(j).head<2>().normalized();
            const double hu = b.half[i], hv = b.half[j], hz = b.half[k];
            const Eigen::Vector2d c = b.center.head<2>();
            const Eigen::Vector2d lo = a.min().head<2>(), hi = a.max().head<2>();
            const Eigen::Vector2d ac = 0.5 * (lo + hi), ah = 0.5 * (hi - lo);
            const Eigen::Vector2d t = c - ac;
            // 2-D separating axes: x, y, u, v.
            auto separated = [&](const Eigen::Vector2d &l)
            {
                const double ra = ah.x() * std::abs(l.x()) + ah.y() * std::abs(l.y());
                const double rb = hu * std::abs(l.dot(u)) + hv * std::abs(l.dot(v));
                return std::abs(t.dot(l)) > ra + rb;
            };
            double d2 = 0.0;
            if (separated(Eigen::Vector2d::UnitX()) || separated(Eigen::Vector2d::UnitY()) ||
                separated(u) || separated(v))
            {
                // Disjoint convex polygons: the closest pair includes a vertex of one of them.
                d2 = kInfinity;
                for (int s = 0; s < 4; ++s)
                {
                    const double su = (s & 1) ? hu : -hu, sv = (s & 2) ? hv : -hv;
                    d2 = std::min(d2, pointRect(c + su * u + sv * v, lo, hi));
                    const Eigen::Vector2d p((s & 1) ? hi.x() : lo.x(), (s & 2) ? hi.y() : lo.y());
                    const Eigen::Vector2d q = p - c;
                    const double du = std::max(0.0, std::abs(q.dot(u)) - hu);
                    const double dv = std::max(0.0, std::abs(q.dot(v)) - hv);
                    d2 = std::min(d2, std::hypot(du, dv));
                }
            }
            const double dz = gap(a.min().z(), a.max().z(), b.center.z() - hz, b.center.z() + hz);
            return std::hypot(d2, dz);
        }
        double best = kInfinity;
        std::array<Vec3, 8> ca, cb;
        for (int k = 0; k < 8; ++k)
        {
            ca[k] = aabbCorner(a, k);
            cb[k] = b.corner(k);
            best = std::min(best, pointDistance(ca[k], b));
            best = std::min(best, a.exteriorDistance(cb[k]));
        }
        for (const auto &ea : kEdges)
            for (const auto &eb : kEdges)
                best = std::min(best, segmentDistance(ca[ea[0]], ca[ea[1]], cb[eb[0]], cb[eb[1]]));
        return best;
    }

    double distance(const Box3 &a, const UprightCylinder &c)
    {
        const double radial = std::max(
            0.0, pointRect(c.center.head<2>(), a.min().head<2>(), a.max().head<2>()) - c.radius);
        const double dz =
            gap(a.min().z(), a.max().z(), c.center.z() - c.halfHeight, c.center.z() + c.halfHeight);
        return std::hypot(radial, dz);
    }

    double distanceToFloor(const Box3 &a)
    {
        return std::max(0.0, a.min().z());
    }

    double pointDistance(const Vec3 &p, const Obb &box)
    {
        const Vec3 l = box.rotation.transpose() * (p - box.center);
        return (l.cwiseAbs() - box.half).cwiseMax(0.0).norm();
    }

    double segmentDistance(const Vec3 &p0, const Vec3 &p1, const Vec3 &q0, const Vec3 &q1)
    {
        // Closest points of two segments (minimise |p0 + s d1 - q0 - t d2| over [0,1]^2).
        const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
        const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
        double s = 0.0, t = 0.0;
        if (a == 0.0 && e == 0.0)
            return r.norm();
        if (a == 0.0)
            t = std::clamp(f / e, 0.0, 1.0);
        else
        {
            const double c = d1.dot(r);
            if (e == 0.0)
                s = std::clamp(-c / a, 0.0, 1.0);
            else
            {
                const double b = d1.dot(d2);
                const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
                s = (denom > 0.0) ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
                t = (b * s + f) / e;
                if (t < 0.0)
                {
                    t = 0.0;
                    s = std::clamp(-c / a, 0.0, 1.0);
                }
                else if (t > 1.0)
                {
                    t = 1.0;
                    s = std::clamp((b - c) / a, 0.0, 1.0);
                }
            }
        }
        return (p0 + s * d1 - q0 - t * d2).norm();
    }
}  // namespace hire::sim::geom
