// Exact predicates between the simulator's mesh triangles and rays, points and axis-aligned boxes
// (GeometryQueries.h conventions; a triangle is a surface of zero thickness).

#include <algorithm>
#include <array>
#include <cmath>

#include "hire/sim/GeometryQueries.h"
#include "hire/sim/World.h"

namespace hire::sim::geom
{
    namespace
    {
        /// Separating-axis test of a triangle and the box centre +- half (Akenine-Moeller's 13
        /// axes). closed: touching counts as overlap; otherwise the triangle must reach into the
        /// box's interior.
        bool triangleBoxSat(const Vec3 &center, const Vec3 &half, const Triangle &t, bool closed)
        {
            const std::array<Vec3, 3> v{t.a - center, t.b - center, t.c - center};
            const std::array<Vec3, 3> e{v[1] - v[0], v[2] - v[1], v[0] - v[2]};
            const auto separated = [&](const Vec3 &axis)
            {
                const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
                const double lo = std::min({p0, p1, p2}), hi = std::max({p0, p1, p2});
                const double r = half.dot(axis.cwiseAbs());
                return closed ? (lo > r || hi < -r) : (lo >= r || hi <= -r);
            };
            for (int i = 0; i < 3; ++i)
                if (separated(Vec3::Unit(i)))
                    return false;
            const Vec3 n = e[0].cross(e[1]);
            if (n.squaredNorm() > 0.0 && separated(n))
                return false;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                {
                    const Vec3 axis = Vec3::Unit(i).cross(e[std::size_t(j)]);
                    if (axis.squaredNorm() > 0.0 && separated(axis))
                        return false;
                }
            return true;
        }
    }  // namespace

    Box3 bounds(const Triangle &t)
    {
        Box3 b(t.a, t.a);
        b.extend(t.b);
        b.extend(t.c);
        return b;
    }

    bool rayTriangle(const Vec3 &o, const Vec3 &d, const Triangle &t, double &s)
    {
        // Moeller-Trumbore; a ray in the triangle's plane (det = 0) misses.
        const Vec3 e1 = t.b - t.a, e2 = t.c - t.a;
        const Vec3 p = d.cross(e2);
        const double det = e1.dot(p);
        if (det == 0.0 || !std::isfinite(det))
            return false;
        const double inv = 1.0 / det;
        const Vec3 tv = o - t.a;
        const double u = tv.dot(p) * inv;
        if (u < 0.0 || u > 1.0)
            return false;
        const Vec3 q = tv.cross(e1);
        const double v = d.dot(q) * inv;
        if (v < 0.0 || u + v > 1.0)
            return false;
        const double hit = e2.dot(q) * inv;
        if (hit < 0.0)
            return false;
        s = hit;
        return true;
    }

    Vec3 closestPoint(const Vec3 &p, const Triangle &t)
    {
        // Ericson, Real-Time Collision Detection 5.1.5: the Voronoi regions of the triangle.
        const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
        const double d1 = ab.dot(ap), d2 = ac.dot(ap);
        if (d1 <= 0.0 && d2 <= 0.0)
            return t.a;
        const Vec3 bp = p - t.b;
        const double d3 = ab.dot(bp), d4 = ac.dot(bp);
        if (d3 >= 0.0 && d4 <= d3)
            return t.b;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
            return t.a + (d1 / (d1 - d3)) * ab;
        const Vec3 cp = p - t.c;
        const double d5 = ab.dot(cp), d6 = ac.dot(cp);
        if (d6 >= 0.0 && d5 <= d6)
            return t.c;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
            return t.a + (d2 / (d2 - d6)) * ac;
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
            return t.b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t.c - t.b);
        const double den = va + vb + vc;
        if (!(den > 0.0))  // degenerate triangle: the nearest of its edges
        {
            Vec3 best = t.a;
            for (const auto &[a, b] : {std::pair{t.a, t.b}, {t.b, t.c}, {t.c, t.a}})
            {
                const Vec3 ab2 = b - a;
                const double l2 = ab2.squaredNorm();
                const double u = l2 > 0.0 ? std::clamp((p - a).dot(ab2) / l2, 0.0, 1.0) : 0.0;
                const Vec3 q = a + u * ab2;
                if ((q - p).squaredNorm() < (best - p).squaredNorm())
                    best = q;
            }
            return best;
        }
        return t.a + ab * (vb / den) + ac * (vc / den);
    }

    double pointDistance(const Vec3 &p, const Triangle &t)
    {
        return (closestPoint(p, t) - p).norm();
    }

    bool overlaps(const Box3 &a, const Triangle &t)
    {
        return triangleBoxSat(a.center(), 0.5 * a.sizes(), t, false);
    }

    bool touches(const Box3 &a, const Triangle &t)
    {
        return triangleBoxSat(a.center(), 0.5 * a.sizes(), t, true);
    }

    double distance(const Box3 &a, const Triangle &t)
    {
        if (touches(a, t))
            return 0.0;
        // Disjoint convex polytopes: the closest pair is vertex-face, face-vertex or edge-edge.
        double best = kInfinity;
        const std::array<Vec3, 3> v{t.a, t.b, t.c};
        for (const Vec3 &p : v)
            best = std::min(best, a.exteriorDistance(p));
        std::array<Vec3, 8> c;
        for (int k = 0; k < 8; ++k)
            c[std::size_t(k)] = a.corner(Box3::CornerType(k));
        for (const Vec3 &p : c)
            best = std::min(best, pointDistance(p, t));
        for (int k = 0; k < 8; ++k)
            for (int axis = 0; axis < 3; ++axis)
            {
                const int j = k | (1 << axis);
                if (j == k)
                    continue;
                for (int e = 0; e < 3; ++e)
                    best = std::min(
                        best, segmentDistance(c[std::size_t(k)], c[std::size_t(j)],
                                              v[std::size_t(e)], v[std::size_t((e + 1) % 3)]));
            }
        return best;
    }
}  // namespace hire::sim::geom
