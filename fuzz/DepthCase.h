// The input format of the depth_insert fuzz target, shared with fuzz_make_seeds: a fuzzed
// depth image, intrinsics, pose and ranges decoded from the bytes, and what the documentation
// of OccupancyMap::insertDepthImage says it accepts.
#ifndef HIRE_FUZZ_DEPTH_CASE_H
#define HIRE_FUZZ_DEPTH_CASE_H

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "hire/map/OccupancyMap.h"

namespace hire::fuzz
{
    /// One call of insertDepthImage on a fresh map.
    struct DepthCase
    {
        MapParams params;
        CameraIntrinsics k;
        DepthImage img;
        Eigen::Isometry3d T{Eigen::Isometry3d::Identity()};
        double minRange{0}, maxRange{0};
    };

    /// A double that is one of the awkward values (NaN, infinities, zero, extremes) now and then,
    /// otherwise uniform in [lo, hi].
    inline double pick(FuzzedDataProvider &in, double lo, double hi)
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        static const double kSpecial[] = {std::nan(""), kInf,   -kInf, 0.0,    -0.0, -1.0, 1e-300,
                                          1e300,        -1e300, 1e-3,  3.4e38, 1.0,  1e4};
        const unsigned sel = in.ConsumeIntegral<std::uint8_t>();
        constexpr unsigned n = sizeof(kSpecial) / sizeof(kSpecial[0]);
        if (sel < n)
            return kSpecial[sel];
        return in.ConsumeFloatingPointInRange(lo, hi);
    }

    /// What the documentation says insertDepthImage accepts (the same checks, written again).
    inline bool acceptable(const DepthImage &img, const CameraIntrinsics &k,
                           const Eigen::Isometry3d &T, double minRange, double maxRange)
    {
        if (k.width <= 0 || k.height <= 0 || !(std::isfinite(k.fx) && k.fx > 0) ||
            !(std::isfinite(k.fy) && k.fy > 0) || !std::isfinite(k.cx) || !std::isfinite(k.cy))
            return false;
        if (img.width != k.width || img.height != k.height ||
            img.depth.size() != std::size_t(k.width) * std::size_t(k.height))
            return false;
        if (!T.matrix().allFinite())
            return false;
        const Eigen::Matrix3d R = T.linear();
        if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-6))
            return false;
        if (!(std::isfinite(minRange) && std::isfinite(maxRange) && minRange > 0 &&
              minRange < maxRange))
            return false;
        for (float d : img.depth)
            if (d < 0.0f)
                return false;
        return true;
    }

    /// Decodes a case from the fuzzer's bytes (FuzzedDataProvider reads integers from the end).
    inline DepthCase decodeDepthCase(const std::uint8_t *data, std::size_t size)
    {
        FuzzedDataProvider in(data, size);
        DepthCase c;
        MapParams &params = c.params;
        CameraIntrinsics &k = c.k;
        DepthImage &img = c.img;
        Eigen::Isometry3d &T = c.T;
        static const double kResolutions[] = {0.1, 0.2, 0.25};
        params.resolution = kResolutions[in.ConsumeIntegralInRange(0, 2)];
        params.bounds = Box3(Vec3(-1.5, -1.5, 0), Vec3(1.5, 1.5, 1.5));
        params.maxDistance = 0.5;
        // the distance field costs ~1 ms per flipped voxel under ASan: one case in four
        params.distanceField = in.ConsumeIntegralInRange(0, 3) == 0;

        k.width = in.ConsumeIntegralInRange(-2, 16);
        k.height = in.ConsumeIntegralInRange(-2, 12);
        k.fx = pick(in, -10, 100);
        k.fy = pick(in, -10, 100);
        k.cx = pick(in, -10, 20);
        k.cy = pick(in, -10, 20);

        const bool sameSize = in.ConsumeIntegralInRange(0, 7) != 0;  // mostly consistent sizes
        img.width = sameSize ? k.width : in.ConsumeIntegralInRange(-2, 16);
        img.height = sameSize ? k.height : in.ConsumeIntegralInRange(-2, 12);
        std::size_t n = img.width > 0 && img.height > 0 ? std::size_t(img.width) * img.height : 0;
        if (in.ConsumeIntegralInRange(0, 15) == 0)
            n = in.ConsumeIntegralInRange<std::size_t>(0, 200);  // depth vector of the wrong length
        img.depth.resize(n);
        for (float &d : img.depth)
            d = float(pick(in, 0.0, 8.0));

        if (in.ConsumeIntegralInRange(0, 7) == 0)
        {
            for (int r = 0; r < 3; ++r)  // an arbitrary (mostly non-rigid) affine part
                for (int col = 0; col < 4; ++col)
                    T.matrix()(r, col) = pick(in, -2, 2);
        }
        else
        {
            Eigen::Vector4d wxyz;  // one by one: argument order is unspecified
            for (int i = 0; i < 4; ++i)
                wxyz[i] = pick(in, -1, 1);
            const Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
            T.linear() =
                q.norm() > 1e-6 ? q.normalized().toRotationMatrix() : Eigen::Matrix3d::Identity();
            if (!q.coeffs().allFinite())
                T.linear() = q.coeffs().x() * Eigen::Matrix3d::Identity();  // NaN or inf
            for (int i = 0; i < 3; ++i)
                T.translation()[i] = pick(in, -3, 3);
        }
        c.minRange = pick(in, 0.0, 1.0);
        c.maxRange = pick(in, 0.0, 12.0);
        return c;
    }

    /// True when the documentation of insertDepthImage says the case is accepted.
    inline bool acceptable(const DepthCase &c)
    {
        return acceptable(c.img, c.k, c.T, c.minRange, c.maxRange);
    }
}  // namespace hire::fuzz

#endif
