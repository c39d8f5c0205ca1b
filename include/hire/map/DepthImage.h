#ifndef HIRE_MAP_DEPTH_IMAGE_H
#define HIRE_MAP_DEPTH_IMAGE_H

#include <vector>

#include "hire/core/Types.h"

namespace hire
{
    /// Pinhole camera intrinsics. Optical frame convention: x right, y down, z forward.
    struct CameraIntrinsics
    {
        int width{96};
        int height{64};
        double fx{0.0};
        double fy{0.0};
        double cx{0.0};
        double cy{0.0};

        /// Intrinsics of a width x height image with the given full horizontal / vertical fields of
        /// view (degrees), principal point at the image centre (paper Table I: 86 x 57 deg).
        static CameraIntrinsics fromFov(int width, int height, double hfovDeg, double vfovDeg);

        /// Throws InvalidInput unless size and focal lengths are positive and finite.
        void validate() const;
    };

    /// A depth image: z-depth along the optical axis in metres, row-major (v * width + u).
    /// A value of 0, NaN or infinity means "no return".
    struct DepthImage
    {
        int width{0};
        int height{0};
        std::vector<float> depth;

        DepthImage() = default;
        DepthImage(int w, int h, float fill = 0.0f)
            : width(w), height(h), depth(std::size_t(w) * h, fill)
        {
        }
        float &at(int u, int v) { return depth[std::size_t(v) * width + u]; }
        float at(int u, int v) const { return depth[std::size_t(v) * width + u]; }
    };

    /// Rotation from the optical frame (x right, y down, z forward) to a body frame (x forward,
    /// y left, z up): a forward-facing camera at the body origin has T_world_optical =
    /// T_world_body * opticalToBody().
    Eigen::Isometry3d opticalToBody();

    /// Body pose (position + yaw about z) as an isometry.
    Eigen::Isometry3d bodyPose(const Vec3 &position, double yaw);
}  // namespace hire

#endif
