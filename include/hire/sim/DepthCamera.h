#ifndef HIRE_SIM_DEPTH_CAMERA_H
#define HIRE_SIM_DEPTH_CAMERA_H

#include <cstdint>
#include <random>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/map/DepthImage.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    /// Simulated forward depth camera (paper Table I: 86 x 57 deg field of view, 5 m range; the
    /// D435i of the flight tests). Image size is a speed / fidelity trade-off.
    struct DepthCameraParams
    {
        int width{96};          ///< pixels, range [1, 640]
        int height{64};         ///< pixels, range [1, 480]
        double hfovDeg{86.0};   ///< full horizontal field of view (deg), range [1, 179]
        double vfovDeg{57.0};   ///< full vertical field of view (deg), range [1, 179]
        double range{5.0};      ///< farthest return along a ray (m), range (0, 100]
        double rateHz{10.0};    ///< frames per simulated second, range (0, 1000]
        double noiseStd{0.0};   ///< std. dev. of Gaussian noise added to each depth (m), [0, 1]
        std::uint64_t seed{1};  ///< seed of the noise stream

        /// Throws InvalidInput naming the first field out of range.
        void validate() const;
        static const ParamTable<DepthCameraParams> &table();  ///< keys, ranges and meanings
    };

    /**
     * Renders exact z-depth images of a World: pixel (u, v) looks along the ray through
     * (u + 0.5, v + 0.5) of the pinhole model; its value is the depth along the optical axis of
     * the first surface (static geometry or person) hit within `range` along the ray, 0 for no
     * return. The camera sits at the body origin looking along body x (T_world_optical =
     * T_world_body * opticalToBody()).
     *
     * Rendering is a z-buffer rasteriser with exact per-pixel ray tests: each primitive within
     * range is projected (clipped at a near plane) to a pixel rectangle and only the rays in that
     * rectangle are tested against it; an octree ground truth is traversed per pixel up to the
     * nearest primitive hit. One 96 x 64 frame of a corridor or maze takes well under 1 ms.
     */
    class DepthCamera
    {
    public:
        /// Throws InvalidInput for out-of-range parameters.
        explicit DepthCamera(const DepthCameraParams &params = DepthCameraParams());

        const DepthCameraParams &params() const { return params_; }
        /// Pinhole intrinsics of the images (CameraIntrinsics::fromFov).
        CameraIntrinsics intrinsics() const { return intrinsics_; }

        /// The depth image at simulated time t from body pose T_world_body. Noise (when
        /// noiseStd > 0) is drawn from the camera's seeded stream, so the sequence of frames is
        /// reproducible. Throws InvalidInput for a non-finite time or pose.
        DepthImage render(const World &world, double t, const Eigen::Isometry3d &T_world_body);

    private:
        DepthCameraParams params_;
        CameraIntrinsics intrinsics_;
        std::vector<double> xn_;    ///< normalised image x of each column's pixel centre
        std::vector<double> yn_;    ///< normalised image y of each row's pixel centre
        std::vector<double> tMax_;  ///< per pixel: largest z-depth within range
        std::mt19937_64 rng_;
        std::vector<std::uint32_t> candidates_;  ///< scratch: primitives near the camera
    };
}  // namespace hire::sim

#endif
