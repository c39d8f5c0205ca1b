// traverseVoxels and segmentClear: the voxels a ray or a segment between voxel centres passes,
// worked out by hand on small grids.
#define BOOST_TEST_MODULE VoxelTraversal
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "hire/core/VoxelTraversal.h"

using hire::Vec3;
using V = Eigen::Vector3i;

namespace
{
    std::vector<V> visited(const V &from, const Vec3 &d, double reach, const V &size)
    {
        std::vector<V> out;
        hire::traverseVoxels(from, d.normalized(), reach, size,
                             [&](const V &v)
                             {
                                 out.push_back(v);
                                 return true;
                             });
        return out;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_ray_along_an_axis_visits_the_voxels_its_reach_enters)
{
    // From the centre of voxel 1 along +x: voxel k + 1 is entered at k - 0.5 voxels.
    // Reach 2.5 enters voxels 2 (at 0.5), 3 (1.5) and 4 (2.5); 3.4 no more.
    const V size(10, 3, 3);
    std::vector<V> v = visited(V(1, 1, 1), Vec3(1, 0, 0), 2.5, size);
    BOOST_TEST_REQUIRE(v.size() == 4u);
    for (int k = 0; k < 4; ++k)
        BOOST_TEST(v[std::size_t(k)] == V(1 + k, 1, 1));
    BOOST_TEST(visited(V(1, 1, 1), Vec3(1, 0, 0), 3.4, size).size() == 4u);
    // The grid's edge ends it: voxel 9 is the last along x, voxel 0 along -y.
    BOOST_TEST(visited(V(1, 1, 1), Vec3(1, 0, 0), 100, size).back() == V(9, 1, 1));
    BOOST_TEST(visited(V(1, 1, 1), Vec3(0, -1, 0), 100, size).size() == 2u);
}

BOOST_AUTO_TEST_CASE(a_diagonal_ray_steps_one_axis_at_a_time)
{
    // Along (1, 1, 0) from voxel (0, 0, 0) the ray meets the corners of the voxels exactly:
    // x and y faces at the same distances. Ties step y first, then x: (0,0) (0,1) (1,1) (1,2)
    // (2,2), each step to a face neighbour.
    const std::vector<V> v = visited(V(0, 0, 0), Vec3(1, 1, 0), std::sqrt(8.0), V(5, 5, 1));
    const std::vector<V> expected{V(0, 0, 0), V(0, 1, 0), V(1, 1, 0), V(1, 2, 0), V(2, 2, 0)};
    BOOST_TEST_REQUIRE(v.size() >= expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
        BOOST_TEST(v[k] == expected[k], "step " << k);
    for (std::size_t k = 1; k < v.size(); ++k)
        BOOST_TEST((v[k] - v[k - 1]).cwiseAbs().sum() == 1);
}

BOOST_AUTO_TEST_CASE(a_segment_is_clear_unless_a_voxel_on_it_is_blocked)
{
    // A wall at x = 3 with a hole at y = 2: from (0, 2) the hole is in sight of (6, 2) but
    // (6, 0) is not: the segment crosses x = 3 at y = 1.
    const V size(7, 5, 1);
    const auto clear = [](const V &v) { return v.x() != 3 || v.y() == 2; };
    BOOST_TEST(hire::segmentClear(V(0, 2, 0), V(6, 2, 0), size, clear));
    BOOST_TEST(!hire::segmentClear(V(0, 2, 0), V(6, 0, 0), size, clear));
    // Both ends count, and a segment of one voxel is that voxel.
    BOOST_TEST(!hire::segmentClear(V(3, 0, 0), V(5, 0, 0), size, clear));
    BOOST_TEST(!hire::segmentClear(V(0, 0, 0), V(3, 0, 0), size, clear));
    BOOST_TEST(hire::segmentClear(V(3, 2, 0), V(3, 2, 0), size, clear));
    BOOST_TEST(!hire::segmentClear(V(3, 1, 0), V(3, 1, 0), size, clear));
    // It stops at the far end: a blocked voxel beyond it does not matter.
    BOOST_TEST(hire::segmentClear(V(0, 0, 0), V(2, 0, 0), size, clear));
}
