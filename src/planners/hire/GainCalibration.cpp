#include "hire/planners/hire/GainCalibration.h"

#include <algorithm>

namespace hire::planners
{
    GainCalibration::GainCalibration(int window, double floor)
        : window_(std::size_t(std::max(0, window))), floor_(floor)
    {
    }

    void GainCalibration::record(double predicted, double realized)
    {
        if (window_ == 0 || !(predicted > 0.0))
            return;
        outcomes_.push_back({predicted, std::max(0.0, realized)});
        if (outcomes_.size() > window_)
            outcomes_.pop_front();
    }

    double GainCalibration::ratio() const
    {
        if (window_ == 0 || outcomes_.size() < window_)
            return 1.0;
        double predicted = 0.0, realized = 0.0;
        for (const Outcome &o : outcomes_)
        {
            predicted += o.predicted;
            realized += o.realized;
        }
        return std::clamp(realized / predicted, floor_, 1.0);
    }
}  // namespace hire::planners
