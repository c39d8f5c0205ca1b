#ifndef HIRE_SIM_PEOPLE_DETECTOR_H
#define HIRE_SIM_PEOPLE_DETECTOR_H

#include <cstdint>
#include <random>

#include "hire/core/DynamicObstacle.h"
#include "hire/core/ParamTable.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    /// Simulated onboard people detector (the paper's flights use the dynamic obstacle detector
    /// of its ref. [dynamic_map]; in Gazebo the authors read people from the simulator). Defaults
    /// match the depth camera's view (paper Table I) with perfect measurements.
    struct PeopleDetectorParams
    {
        double range{5.0};     ///< farthest detected centre (m), range (0, 100]
        double hfovDeg{86.0};  ///< full horizontal field of view (deg), range [1, 179]
        double vfovDeg{57.0};  ///< full vertical field of view (deg), range [1, 179]
        bool occlusion{true};  ///< static geometry on the line of sight hides a person
        /// Points on a person's vertical axis, as fractions of its height from the feet, each
        /// in [0, 1]: the person is detected when any of them is in view and unoccluded (a
        /// detector sees a body part, not only the centre; a drone close above a person sees
        /// the head, not the centre).
        Vec3 bodyFractions{0.5, 0.9, 0.1};
        double positionNoiseStd{0.0};  ///< per-axis Gaussian noise on the centre (m), [0, 10]
        double velocityNoiseStd{0.0};  ///< per-axis Gaussian noise on the velocity (m/s), [0, 10]
        double latency{0.0};           ///< age of a detection when delivered (s), range [0, 10]
        std::uint64_t seed{1};         ///< seed of the noise stream

        /// Throws InvalidInput naming the first field out of range.
        void validate() const;
        static const ParamTable<PeopleDetectorParams> &table();  ///< keys, ranges and meanings
    };

    /**
     * Reports the people a forward camera at the body origin (looking along body x) can see: a
     * person is detected when one of three points on its vertical axis (bodyFractions: centre,
     * head, feet) lies inside the field of view, no farther than `range`, and (with occlusion on)
     * the segment from the camera to that point crosses no static geometry. A detection carries the
     * person's index as id, its box size, and position and velocity measured at stamp = t - latency
     * (nothing is reported before the first measurement, t < latency). Visibility uses the given
     * (current) pose.
     */
    class PeopleDetector
    {
    public:
        /// Throws InvalidInput for out-of-range parameters.
        explicit PeopleDetector(const PeopleDetectorParams &params = PeopleDetectorParams());

        const PeopleDetectorParams &params() const { return params_; }

        /// Detections at simulated time t from body pose T_world_body, ordered by id. Noise is
        /// drawn from the detector's seeded stream. Throws InvalidInput for non-finite input.
        DynamicObstacles detect(const World &world, double t,
                                const Eigen::Isometry3d &T_world_body);

        /// True when the point is inside the view cone and range of a camera at T_world_body.
        bool inView(const Vec3 &point, const Eigen::Isometry3d &T_world_body) const;

    private:
        PeopleDetectorParams params_;
        double tanHalfH_{0.0};
        double tanHalfV_{0.0};
        std::mt19937_64 rng_;
    };
}  // namespace hire::sim

#endif
