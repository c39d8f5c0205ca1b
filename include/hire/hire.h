#ifndef HIRE_HIRE_H
#define HIRE_HIRE_H

// Everything an OMPL program needs to plan with HIRE on its own map: the map, the state space,
// validity checking, the planners (HIRE by class, every planner by name), HIRE's goal, sampler
// and objective, and the exploration loop. The simulator (hire/sim/) and the episode and
// benchmark tools (hire/episode/) are not included; neither is OpenCV.

#include "hire/core/Types.h"
#include "hire/exploration/Explorer.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/ExplorationPlanner.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/planners/hire/FrontierValidStateSampler.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/planners/hire/InformationGainRateObjective.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

#endif
