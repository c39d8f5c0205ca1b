#ifndef HIRE_TRAJECTORY_PEOPLE_CHECK_H
#define HIRE_TRAJECTORY_PEOPLE_CHECK_H

#include <functional>

#include "hire/core/DynamicObstacle.h"
#include "hire/core/ParamTable.h"
#include "hire/core/Types.h"
#include "hire/trajectory/UniformBSpline.h"

namespace hire::trajectory
{
    /// How far the constant-velocity prediction of a person is trusted (paper IV-D,
    /// docs/design.md).
    struct PredictionParams
    {
        /// Prediction horizon (s) after the obstacle's measurement stamp, range (0, 60]; 2 s.
        double horizon{2.0};
        /// Beyond the horizon: true keeps the person at the last prediction (position at
        /// stamp + horizon), which is exact for people standing still and keeps a person standing
        /// on a far waypoint visible to the optimiser; false ignores the person there (the
        /// exploration loop re-checks at a high rate anyway).
        bool holdBeyondHorizon{true};
        void validate() const;  ///< throws InvalidInput naming the bad field
        static const ParamTable<PredictionParams> &table();  ///< keys, ranges and meanings
    };

    /// Prediction age tau in [0, horizon] at which obstacle o is evaluated for absolute time t,
    /// or a negative value when t is beyond the horizon and holdBeyondHorizon is false. Times
    /// before the stamp use the measured position (tau = 0).
    double predictionAge(const DynamicObstacle &o, double t, const PredictionParams &p);

    /// Signed distance from p to the axis-aligned box centre +/- halfExtents (negative inside);
    /// if grad is given it receives the gradient (unit length; at the exact centre +x).
    double signedDistanceToBox(const Vec3 &p, const Vec3 &centre, const Vec3 &halfExtents,
                               Vec3 *grad = nullptr);

    /// Signed distance from p to the vertical cylinder of the given radius around centre,
    /// spanning centre.z +/- halfHeight (negative inside), with its gradient (at the axis +x).
    /// The optimiser's soft person term uses it with the box's circumscribed radius: unlike a
    /// box, whose gradient in front of a face is the face normal (straight back along the path),
    /// it pushes sideways as soon as the path is off-centre, so the curve can swerve.
    double signedDistanceToCylinder(const Vec3 &p, const Vec3 &centre, double radius,
                                    double halfHeight, Vec3 *grad = nullptr);

    /// The hard check of the robot box against predicted people boxes.
    struct PeopleCheckParams
    {
        /// Robot collision box half extents (m), each in (0, 10]; paper Table I 0.5 x 0.5 x 0.3.
        /// Axis-aligned (yaw is not known to the spline): use the circumscribed extents for a
        /// yaw-independent check.
        Vec3 robotHalfExtents{0.25, 0.25, 0.15};
        /// Required gap (m) between the robot box and a person box, range [0, 10]; 0 = touching
        /// counts as clear. 0.1 m covers the robot's tracking error and what moves between two
        /// samples of the check.
        double margin{0.1};
        /// Sampling interval (s) along the trajectory, range (0, 1]. 0.05 s at 1 m/s walks 5 cm.
        double checkInterval{0.05};
        PredictionParams prediction;
        void validate() const;  ///< throws InvalidInput naming the bad field
        /// Keys, ranges and meanings (prediction included).
        static const ParamTable<PeopleCheckParams> &table();
    };

    /// Where and with whom the first conflict happens.
    struct PeopleConflict
    {
        double time{0.0};  ///< spline time (s) of the first conflict
        int obstacleId{-1};
        std::size_t obstacleIndex{0};
        double gap{0.0};  ///< signed gap (m) between the boxes at that time (< margin)
    };

    /**
     * Checks the remaining part [fromTime, duration] of a spline that started at absolute time
     * startTime against people predicted at constant velocity (PredictionParams). Spline time s
     * is absolute time startTime + s. Returns true when clear; on a conflict returns false and
     * fills conflict (if given). minGap (if given) receives the smallest box gap over all samples
     * (without it the scan stops at the first conflict; +infinity without people).
     * Cheap enough for the exploration loop's replan check at every control cycle: one
     * evaluation per sample and person. Throws InvalidInput on NaN input or bad params.
     */
    bool checkAgainstPeople(const UniformBSpline &spline, double startTime,
                            const DynamicObstacles &people, const PeopleCheckParams &params,
                            double fromTime = 0.0, PeopleConflict *conflict = nullptr,
                            double *minGap = nullptr);

    /// Position of a reference at its local time s in [0, duration].
    using PositionAt = std::function<Vec3(double)>;

    /// The same check over any time-parameterised reference (a polyline, a trajectory with a
    /// lead-in): position(s) for s in [fromTime, duration], absolute time startTime + s.
    bool checkAgainstPeople(const PositionAt &position, double duration, double startTime,
                            const DynamicObstacles &people, const PeopleCheckParams &params,
                            double fromTime = 0.0, PeopleConflict *conflict = nullptr,
                            double *minGap = nullptr);

    /// Throws InvalidInput naming the first obstacle with a NaN field or a non-positive size.
    void validateObstacles(const DynamicObstacles &people);
}  // namespace hire::trajectory

#endif
