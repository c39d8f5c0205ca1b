#ifndef HIRE_SPACES_POSITION_CHECKER_H
#define HIRE_SPACES_POSITION_CHECKER_H

#include <ompl/base/SpaceInformation.h>

#include "hire/core/Types.h"

namespace hire::spaces
{
    /**
     * Checks positions and straight moves between them (at yaw 0) with a SpaceInformation on a
     * PositionYawStateSpace, through two states of its own: the planners' roadmaps and grids ask
     * about positions, OMPL's checkers about states.
     *
     * Thread safety: not thread-safe. Each check writes the checker's states, so the checks are
     * non-const; a program that checks from several threads holds one checker per thread. The
     * SpaceInformation's own checkers are only read.
     */
    class PositionChecker
    {
    public:
        /// si must hold a PositionYawStateSpace; the checker shares its ownership.
        explicit PositionChecker(ompl::base::SpaceInformationPtr si);
        ~PositionChecker();
        PositionChecker(const PositionChecker &) = delete;
        PositionChecker &operator=(const PositionChecker &) = delete;

        /// si->isValid of the state at p with yaw 0.
        bool isValid(const Vec3 &p);
        /// si->checkMotion between the states at a and b with yaw 0.
        bool checkMotion(const Vec3 &a, const Vec3 &b);

    private:
        ompl::base::SpaceInformationPtr si_;
        ompl::base::State *from_;
        ompl::base::State *to_;
    };
}  // namespace hire::spaces

#endif
