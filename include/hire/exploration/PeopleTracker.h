#ifndef HIRE_EXPLORATION_PEOPLE_TRACKER_H
#define HIRE_EXPLORATION_PEOPLE_TRACKER_H

#include <functional>
#include <optional>
#include <vector>

#include "hire/core/DynamicObstacle.h"
#include "hire/exploration/ReachableSet.h"
#include "hire/map/DepthImage.h"
#include "hire/trajectory/PeopleCheck.h"
#include "hire/trajectory/Trajectory.h"

namespace hire::exploration
{
    /// Tunables of the dynamic-obstacle side of the loop (paper IV-D, "dynamic module").
    struct PeopleTrackerParams
    {
        /// A track unseen for trackTimeout (s), [0, 60], is dropped. Out of view it is a reachable
        /// set (below), at its 3 m cap after about 4 s; 4 s dropped walkers that the robot then
        /// met, 12 s halved the contacts for missions 5 % longer.
        double trackTimeout{12.0};
        double blockedStep{
            0.5};  ///< spacing of predicted points that block waypoints (s), [0.05, 10]
        /// Roadmap nodes this close to a blocked point are avoided (m), [0, 10].
        double blockedRadius{0.9};
        /// The robot hovers at a trajectory's end at least while the next one is planned: the
        /// check covers arrivalHold (s), [0, 10], at the end point too (a goal in a person's way
        /// is refused before it is flown to, not escaped from after arrival).
        double arrivalHold{1.0};
        /// A person not detected for staleAfter (s), [0, 60], is out of view. Its constant-
        /// velocity prediction is no longer trusted (it may have turned at the end of its walk):
        /// it becomes a reachable set, a box at its last detected position that grows along
        /// each axis at its last speed on that axis plus staleGrowth (m/s), [0, 10], in both
        /// directions, at most maxStaleGrowth (m), [0, 10], on each side. The 3 m cap is what
        /// a 0.5 m/s walker's box (0.7 m/s) reaches in about 4 s; a walker out of view longer may
        /// be outside it (the track is kept, at the cap, until trackTimeout). With 1.5 m, people
        /// walked out of their boxes after 2 s and into hovering robots (floorplan2_dynamic_5 seeds
        /// 3, 5).
        double staleAfter{0.3};
        double staleGrowth{0.2};
        double maxStaleGrowth{3.0};
        /// Negative information (ReachableSet): an out-of-view person's box shrinks to the
        /// places the camera has not seen empty. A place counts as seen when a person centred
        /// there is in the depth image, unoccluded and no farther than observeRange (m),
        /// [0, 50] (0: off, the boxes only grow); 4.5 m, the people detector's 5 m range (paper
        /// Table I camera) less a margin, is the value to use. Off by default: it measured
        /// neutral in the people worlds.
        double observeRange{0.0};
        /// The set's cells are reachStep (s), [0.05, 5], of walking long on each axis, at most
        /// reachMaxCells, [1, 1000], on each side of the last detection.
        double reachStep{0.25};
        int reachMaxCells{100};
        double mapMaskMargin{
            0.3};  ///< depth points this close to a person box are not mapped (m), [0, 2]
        /// A goal a tracked person walks into while the robot hovers there is refused: the
        /// hard check predicts people over its 2 s horizon, a goal is reached up to ~15 s
        /// later. The person's own box is followed at constant velocity for up to
        /// arrivalHorizon (s), [0, 60] (0: no such check), after its last detection: a goal on
        /// a pacing walker's line 7 m ahead of it is reached as the walker gets there.
        double arrivalHorizon{20.0};
        trajectory::PeopleCheckParams
            check;  ///< robot box, margin and prediction of the hard check
        void validate() const;
        /// Keys, ranges and meanings (the hard check's included).
        static const ParamTable<PeopleTrackerParams> &table();
    };

    /**
     * Keeps the people an onboard detector reports (by track id, dropping stale tracks), predicts
     * those in view at constant velocity and those out of view as reachable sets (shrunk by what
     * the depth camera sees empty, observe), and answers the
     * loop's safety questions: does the remaining trajectory conflict with someone, which points
     * are blocked (for path re-selection), which depth points belong to a person (so people never
     * become map obstacles).
     */
    class PeopleTracker
    {
    public:
        explicit PeopleTracker(const PeopleTrackerParams &params = PeopleTrackerParams());

        /// Merges detections (stamped) into the tracks; drops tracks older than trackTimeout at
        /// now.
        void update(const DynamicObstacles &detections, double now);
        /// Negative information from a depth image taken at time t (see observeRange): the
        /// reachable sets of the people out of view lose the places the image shows empty; a
        /// track whose set empties is dropped. No-return pixels are free out to cameraRange
        /// (m), as the map takes them. An image that does not match the intrinsics changes
        /// nothing.
        void observe(const DepthImage &image, const CameraIntrinsics &intrinsics,
                     const Eigen::Isometry3d &T_world_optical, double t, double cameraRange);
        const DynamicObstacles &people() const { return people_; }
        /// The latest detection of each person (constant-velocity, not grown).
        const DynamicObstacles &tracks() const { return tracks_; }
        /// The people in view: those of people() predicted at constant velocity (not grown).
        const DynamicObstacles &inView() const { return inView_; }
        bool empty() const { return people_.empty(); }
        /// people() with those in view made turnable: each a box at its position that grows like
        /// an out-of-view person's (its speed along each horizontal axis plus staleGrowth, both
        /// directions, at most maxStaleGrowth), wherever it would walk on. For moves that last
        /// longer than a walker takes to turn at the end of its walk.
        DynamicObstacles turnable() const;

        /// True when the trajectory from absolute time t on, followed by a hover of arrivalHold at
        /// its end, comes closer to a predicted person box than the check margin.
        bool conflicts(const trajectory::Trajectory &trajectory, double t) const;
        /// The same against the given people (e.g. tracks(): each person's own box); on a
        /// conflict, where (if given) receives the trajectory's position at the first one.
        bool conflicts(const trajectory::Trajectory &trajectory, double t,
                       const DynamicObstacles &people, Vec3 *where = nullptr) const;
        /// True when the robot box hovering at goal over [arrival, arrival + arrivalHold]
        /// (absolute times) comes within the check margin of a tracked person followed at
        /// constant velocity (see arrivalHorizon).
        bool inWayAtArrival(const Vec3 &goal, double arrival) const;
        /// Current and predicted positions (every blockedStep over the prediction horizon).
        std::vector<Vec3> blockedPoints(double t) const;
        /// True when p lies within mapMaskMargin of a tracked person's box at its constant-
        /// velocity prediction for time t (not an out-of-view person's reachable set, which grows
        /// to metres and would keep whole regions unmapped).
        bool isOnPerson(const Vec3 &p, double t) const;

        const PeopleTrackerParams &params() const { return params_; }

    private:
        /// An out-of-view person's model (see staleGrowth): a growing box, no velocity.
        void makeTurnable(DynamicObstacle &p) const;
        /// people_ and inView_ from the tracks at now.
        void rebuild(double now);
        /// Keeps the tracks (and their sets) whose index keep accepts, in order.
        void keepTracks(const std::function<bool(std::size_t)> &keep);

        PeopleTrackerParams params_;
        DynamicObstacles tracks_;  ///< latest detection per person
        /// Where each person of tracks_ out of view can be (empty while in view).
        std::vector<std::optional<ReachableSet>> reach_;
        DynamicObstacles people_;  ///< tracks_, those out of view as growing boxes
        DynamicObstacles inView_;  ///< the members of people_ in view
    };
}  // namespace hire::exploration

#endif
