#include "hire/exploration/IterationRecord.h"

namespace hire::exploration
{
    const char *toString(ReplanReason reason)
    {
        // In the enum's order.
        static const char *const names[] = {"take-off",     "no trajectory",
                                            "goal reached", "person conflict",
                                            "path blocked", "goal no longer informative",
                                            "overfly",      "arriving"};
        return names[int(reason)];
    }

    const char *toString(LoopAction action)
    {
        static const char *const names[] = {"planned", "spin",    "recovery", "completion check",
                                            "climb",   "descent", "flew on",  "completion gate"};
        return names[int(action)];
    }

    std::string IterationRecord::status() const
    {
        return action == LoopAction::Planned ? plannerStatus : toString(action);
    }
}  // namespace hire::exploration
