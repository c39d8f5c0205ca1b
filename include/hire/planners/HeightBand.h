#ifndef HIRE_PLANNERS_HEIGHT_BAND_H
#define HIRE_PLANNERS_HEIGHT_BAND_H

#include <ompl/base/SpaceInformation.h>
#include <utility>

#include "hire/core/Types.h"

namespace hire::planners
{
    /**
     * The heights (min, max) a baseline samples or searches (NBVP's tree, the frontier planners'
     * lattice): the map's bounds less heightMargin (m) at the floor and at the top, within the
     * state space's position bounds. Where the two leave no height, because the exploration loop
     * raised the planner's floor above that band (exploration::ExplorerParams::overflyClearance:
     * over the people, near the top of the bounds), the state space's own height range: the
     * margin keeps views off floor and ceiling, it must not leave the planner nowhere to plan.
     * si's state space must be a spaces::PositionYawStateSpace.
     */
    std::pair<double, double> heightBand(const Box3 &mapBounds,
                                         const ompl::base::SpaceInformation &si,
                                         double heightMargin);
}  // namespace hire::planners

#endif
