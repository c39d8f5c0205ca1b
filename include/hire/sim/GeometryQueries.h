#ifndef HIRE_SIM_GEOMETRY_QUERIES_H
#define HIRE_SIM_GEOMETRY_QUERIES_H

#include "hire/core/Types.h"

namespace hire::sim
{
    struct OrientedBox;
    struct Cylinder;
    struct Triangle;
}  // namespace hire::sim

/// Exact geometric predicates of the simulator's ground truth: rays, overlaps and distances
/// between the robot's axis-aligned collision box (paper Table I, 0.5 x 0.5 x 0.3 m) and the
/// world's primitives (oriented boxes, upright cylinders, mesh triangles, the floor, person
/// boxes).
///
/// Conventions used by every function here:
///  - a ray is origin + s * dir for s >= 0; dir need not be unit, s is the ray parameter (the
///    caller scales it); a ray starting inside a solid hits at s = 0; grazing contact is a hit;
///  - "overlap" means the two solids share interior volume: touching faces do not overlap, so a
///    robot resting exactly on a surface is not in collision;
///  - distances are Euclidean between the closest points of the two solids, 0 when they overlap;
///  - a mesh triangle is a surface of zero thickness: it "overlaps" a box when it reaches into
///    the box's interior (a triangle lying in a box face does not), it "touches" a box when it
///    meets the closed box.
namespace hire::sim::geom
{
    /// An oriented box prepared for queries (half extents, world_R_box).
    struct Obb
    {
        Vec3 center{Vec3::Zero()};
        Vec3 half{Vec3::Constant(0.5)};
        Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};
        /// Index of the box axis that is parallel to world z, or -1 when none is. With one, the
        /// box is a prism (rectangle in x-y) x (z interval) and distances take a 2-D fast path.
        int verticalAxis{2};

        /// Validates (finite centre, positive finite size, orthonormal rotation; throws
        /// InvalidInput naming `what` otherwise) and prepares an OrientedBox.
        static Obb fromOriented(const OrientedBox &box, const std::string &what);
        /// An axis-aligned box (a person, the robot).
        static Obb fromAligned(const Box3 &box);
        /// Tight axis-aligned bounds.
        Box3 bounds() const;
        /// Corner k in 0..7 (bit i of k selects the sign of axis i).
        Vec3 corner(int k) const;
    };

    /// An upright cylinder prepared for queries.
    struct UprightCylinder
    {
        Vec3 center{Vec3::Zero()};
        double radius{0.5};
        double halfHeight{0.5};

        /// Validates (finite centre, positive finite radius and height) and prepares.
        static UprightCylinder fromCylinder(const Cylinder &cylinder, const std::string &what);
        Box3 bounds() const;
    };

    /// Ray vs oriented box by the slab method in the box frame. On a hit sets s to the entry
    /// parameter (0 when the origin is inside).
    bool rayObb(const Vec3 &origin, const Vec3 &dir, const Obb &box, double &s);
    /// Ray vs axis-aligned box (slab method).
    bool rayAabb(const Vec3 &origin, const Vec3 &dir, const Box3 &box, double &s);
    /// Ray vs upright cylinder: radial quadratic intersected with the z slab (caps included).
    bool rayCylinder(const Vec3 &origin, const Vec3 &dir, const UprightCylinder &cyl, double &s);
    /// Ray vs the solid ground z <= 0.
    bool rayFloor(const Vec3 &origin, const Vec3 &dir, double &s);

    /// Point inside or on the boundary of the solid.
    bool containsPoint(const Obb &box, const Vec3 &p);
    bool containsPoint(const UprightCylinder &cyl, const Vec3 &p);

    /// Interior overlap of two axis-aligned boxes.
    bool overlaps(const Box3 &a, const Box3 &b);
    /// Interior overlap of an axis-aligned box and an oriented box: the separating-axis test
    /// over the 15 candidate axes (3 + 3 face normals, 9 edge cross products).
    bool overlaps(const Box3 &a, const Obb &b);
    /// Interior overlap of an axis-aligned box and an upright cylinder (z intervals overlap
    /// and the disc reaches into the rectangle).
    bool overlaps(const Box3 &a, const UprightCylinder &c);

    /// Distance between two axis-aligned boxes (per-axis gaps).
    double distance(const Box3 &a, const Box3 &b);
    /// Distance between an axis-aligned box and an oriented box. Upright boxes: exact 2-D
    /// rectangle distance combined with the z gap (both solids are prisms over z). Otherwise the
    /// exact minimum over vertex-solid and edge-edge feature pairs, which contain the closest
    /// pair of two disjoint convex polytopes.
    double distance(const Box3 &a, const Obb &b);
    /// Distance between an axis-aligned box and an upright cylinder (2-D rectangle-disc
    /// distance combined with the z gap).
    double distance(const Box3 &a, const UprightCylinder &c);
    /// Distance from an axis-aligned box to the solid ground z <= 0.
    double distanceToFloor(const Box3 &a);

    /// Tight axis-aligned bounds of a triangle.
    Box3 bounds(const Triangle &t);
    /// Ray vs triangle (Moeller-Trumbore, two-sided; edges and vertices count, a ray in the
    /// triangle's plane misses). On a hit sets s to the ray parameter.
    bool rayTriangle(const Vec3 &origin, const Vec3 &dir, const Triangle &t, double &s);
    /// Point of the triangle nearest to p.
    Vec3 closestPoint(const Vec3 &p, const Triangle &t);
    /// Distance between point p and a triangle.
    double pointDistance(const Vec3 &p, const Triangle &t);
    /// The triangle reaches into the interior of the axis-aligned box (separating-axis test over
    /// the 13 axes: 3 box normals, the triangle normal, 9 edge cross products).
    bool overlaps(const Box3 &a, const Triangle &t);
    /// The triangle meets the closed axis-aligned box (touching counts).
    bool touches(const Box3 &a, const Triangle &t);
    /// Distance between an axis-aligned box and a triangle: 0 when they touch, else the exact
    /// minimum over vertex-solid and edge-edge feature pairs.
    double distance(const Box3 &a, const Triangle &t);

    /// Distance between point p and an oriented box (0 inside).
    double pointDistance(const Vec3 &p, const Obb &box);
    /// Distance between segments [p0, p1] and [q0, q1].
    double segmentDistance(const Vec3 &p0, const Vec3 &p1, const Vec3 &q0, const Vec3 &q1);
}  // namespace hire::sim::geom

#endif
