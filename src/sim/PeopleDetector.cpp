#include "hire/sim/PeopleDetector.h"

#include <cmath>

namespace hire::sim
{
    namespace
    {
        /// Three draws of d as a vector, z first, in statements of their own: the order of a
        /// call's arguments is unspecified (GCC evaluates them last to first, clang first to
        /// last); z-y-x is the order GCC's builds drew in.
        Vec3 drawZYX(std::normal_distribution<double> &d, std::mt19937_64 &rng)
        {
            const double z = d(rng);
            const double y = d(rng);
            const double x = d(rng);
            return Vec3(x, y, z);
        }
    }  // namespace

    const ParamTable<PeopleDetectorParams> &PeopleDetectorParams::table()
    {
        using P = PeopleDetectorParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("range", &P::range, R::openClosed(0, 100), "people detector range",
                      "farthest detected person centre (m)")
                .real("hfov_deg", &P::hfovDeg, R::closed(1, 179), "people detector hfovDeg",
                      "full horizontal field of view (deg)")
                .real("vfov_deg", &P::vfovDeg, R::closed(1, 179), "people detector vfovDeg",
                      "full vertical field of view (deg)")
                .flag("occlusion", &P::occlusion, "people detector occlusion",
                      "static geometry on the line of sight hides a person")
                .vec3("body_fractions", &P::bodyFractions, R::closed(0, 1),
                      "people detector bodyFractions",
                      "points on the body axis (fractions of height) any of which seen detects")
                .real("position_noise_std", &P::positionNoiseStd, R::closed(0, 10),
                      "people detector positionNoiseStd", "per-axis noise on the centre (m)")
                .real("velocity_noise_std", &P::velocityNoiseStd, R::closed(0, 10),
                      "people detector velocityNoiseStd", "per-axis noise on the velocity (m/s)")
                .real("latency", &P::latency, R::closed(0, 10), "people detector latency",
                      "age of a detection when delivered (s)")
                .integer("seed", &P::seed, R::closed(0, 4294967295.0), "people detector seed",
                         "seed of the noise stream");
        return t;
    }

    void PeopleDetectorParams::validate() const
    {
        table().check(*this);
    }

    PeopleDetector::PeopleDetector(const PeopleDetectorParams &params)
        : params_(params), rng_(params.seed)
    {
        params_.validate();
        tanHalfH_ = std::tan(0.5 * params_.hfovDeg * M_PI / 180.0);
        tanHalfV_ = std::tan(0.5 * params_.vfovDeg * M_PI / 180.0);
    }

    bool PeopleDetector::inView(const Vec3 &point, const Eigen::Isometry3d &T_world_body) const
    {
        // Body frame: x forward, y left, z up (the camera's optical axis is body x).
        const Vec3 p = T_world_body.inverse() * point;
        if (!(p.x() > 0.0) || p.norm() > params_.range)
            return false;
        return std::abs(p.y()) <= tanHalfH_ * p.x() && std::abs(p.z()) <= tanHalfV_ * p.x();
    }

    DynamicObstacles PeopleDetector::detect(const World &world, double t,
                                            const Eigen::Isometry3d &T_world_body)
    {
        if (!std::isfinite(t))
            throw InvalidInput("people detector: time must be finite");
        if (!T_world_body.matrix().allFinite())
            throw InvalidInput("people detector: body pose must be finite");
        DynamicObstacles out;
        const double stamp = t - params_.latency;
        if (stamp < 0.0)
            return out;
        const Vec3 camera = T_world_body.translation();
        std::normal_distribution<double> posNoise(0.0, params_.positionNoiseStd);
        std::normal_distribution<double> velNoise(0.0, params_.velocityNoiseStd);
        for (std::size_t i = 0; i < world.people.size(); ++i)
        {
            const Person &person = world.people[i];
            const Vec3 centre = person.positionAt(stamp);
            // Seen when a visible part of the body is in the image: the points at
            // bodyFractions of its height on its vertical axis (feet, centre, head by default).
            bool seen = false;
            for (int k = 0; k < 3; ++k)
            {
                const double f = params_.bodyFractions[k];
                const Vec3 q = centre + Vec3(0.0, 0.0, (f - 0.5) * person.size.z());
                if (!inView(q, T_world_body))
                    continue;
                const Vec3 ray = q - camera;
                const double dist = ray.norm();
                if (params_.occlusion && dist > 0.0 &&
                    world.raycast(camera, ray / dist, dist, stamp, false) < dist)
                    continue;
                seen = true;
                break;
            }
            if (!seen)
                continue;
            DynamicObstacle o;
            o.id = int(i);
            o.position = centre;
            o.velocity = person.velocityAt(stamp);
            o.size = person.size;
            o.stamp = stamp;
            if (params_.positionNoiseStd > 0.0)
                o.position += drawZYX(posNoise, rng_);
            if (params_.velocityNoiseStd > 0.0)
                o.velocity += drawZYX(velNoise, rng_);
            out.push_back(o);
        }
        return out;
    }
}  // namespace hire::sim
