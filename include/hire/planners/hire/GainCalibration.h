#ifndef HIRE_PLANNERS_HIRE_GAIN_CALIBRATION_H
#define HIRE_PLANNERS_HIRE_GAIN_CALIBRATION_H

#include <cstddef>
#include <deque>

namespace hire::planners
{
    /**
     * How much of its predicted gain a mission's goals have been getting (ours, beyond the
     * paper): eq. 2 counts every unknown voxel a view's rays reach, also those inside walls and
     * behind holes that no camera turns known, and late in a mission such voxels are most of
     * what is left. The planner records, per selection, the goal's predicted gain and the
     * volume the map turned known until the next selection; ratio() is their sums' quotient
     * over the last `window` selections, clamped to [floor, 1], and 1 until `window` are in.
     * HIRE divides its candidate threshold by it: a view predicted at 3 m^3 where the last
     * goals got a tenth of their prediction is worth what a 0.3 m^3 view was. Deterministic;
     * not thread-safe.
     */
    class GainCalibration
    {
    public:
        /// window >= 0 (0: always 1), floor in (0, 1].
        GainCalibration(int window, double floor);

        /// A selection's goal predicted `predicted` voxels; the map turned `realized` known
        /// until the next one. Ignored when predicted <= 0.
        void record(double predicted, double realized);
        double ratio() const;
        void clear() { outcomes_.clear(); }

    private:
        struct Outcome
        {
            double predicted, realized;
        };
        std::size_t window_;
        double floor_;
        std::deque<Outcome> outcomes_;
    };
}  // namespace hire::planners

#endif
