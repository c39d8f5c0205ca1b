#include "hire/map/DepthImage.h"

#include <cmath>

namespace hire
{
    CameraIntrinsics CameraIntrinsics::fromFov(int width, int height, double hfovDeg,
                                               double vfovDeg)
    {
        requireInRange(hfovDeg, 1.0, 179.0, "horizontal field of view (deg)");
        requireInRange(vfovDeg, 1.0, 179.0, "vertical field of view (deg)");
        CameraIntrinsics k;
        k.width = width;
        k.height = height;
        k.cx = 0.5 * width;
        k.cy = 0.5 * height;
        k.fx = k.cx / std::tan(0.5 * hfovDeg * M_PI / 180.0);
        k.fy = k.cy / std::tan(0.5 * vfovDeg * M_PI / 180.0);
        k.validate();
        return k;
    }

    void CameraIntrinsics::validate() const
    {
        if (width <= 0 || height <= 0)
            throw InvalidInput("camera image size must be positive, got " + std::to_string(width) +
                               " x " + std::to_string(height));
        if (!(std::isfinite(fx) && std::isfinite(fy) && fx > 0.0 && fy > 0.0))
            throw InvalidInput("camera focal lengths must be positive and finite");
        if (!(std::isfinite(cx) && std::isfinite(cy)))
            throw InvalidInput("camera principal point must be finite");
    }

    Eigen::Isometry3d opticalToBody()
    {
        Eigen::Matrix3d r;
        // columns: optical x (right) = -body y, optical y (down) = -body z, optical z (fwd) = body
        // x
        r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() = r;
        return t;
    }

    Eigen::Isometry3d bodyPose(const Vec3 &position, double yaw)
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
        t.translation() = position;
        return t;
    }
}  // namespace hire
