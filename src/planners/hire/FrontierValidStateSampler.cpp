#include "hire/planners/hire/FrontierValidStateSampler.h"

#include <ompl/base/SpaceInformation.h>
#include <cmath>

#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    FrontierValidStateSampler::FrontierValidStateSampler(
        const ompl::base::SpaceInformation *si,
        std::shared_ptr<const std::vector<FrontierRegion>> regions)
        : ompl::base::ValidStateSampler(si),
          regions_(std::move(regions)),
          fallback_(si->allocStateSampler())
    {
        name_ = "frontier";
        if (!regions_)
            throw InvalidInput("FrontierValidStateSampler needs a frontier region list");
    }

    Vec3 FrontierValidStateSampler::samplePoint(const std::vector<FrontierRegion> &regions,
                                                ompl::RNG &rng)
    {
        double total = 0.0;
        for (const FrontierRegion &r : regions)
            total += r.weight;
        double pick = rng.uniformReal(0.0, total);
        const FrontierRegion *chosen = &regions.back();
        for (const FrontierRegion &r : regions)
        {
            if (pick < r.weight)
            {
                chosen = &r;
                break;
            }
            pick -= r.weight;
        }
        // Uniform in the disc: radius ~ R sqrt(u).
        const double rho = chosen->radius * std::sqrt(rng.uniform01());
        const double theta = rng.uniformReal(-M_PI, M_PI);
        return chosen->center + Vec3(rho * std::cos(theta), rho * std::sin(theta), 0.0);
    }

    bool FrontierValidStateSampler::sample(ompl::base::State *state)
    {
        for (unsigned int attempt = 0; attempt < attempts_; ++attempt)
        {
            if (regions_->empty())
                fallback_->sampleUniform(state);
            else
            {
                // The yaw first, as GCC's builds drew it (see uniformInBox).
                const double yaw = rng_.uniformReal(-M_PI, M_PI);
                PositionYawStateSpace::set(state, samplePoint(*regions_, rng_), yaw);
            }
            if (si_->satisfiesBounds(state) && si_->isValid(state))
                return true;
        }
        return false;
    }

    bool FrontierValidStateSampler::sampleNear(ompl::base::State *state,
                                               const ompl::base::State *near, double distance)
    {
        for (unsigned int attempt = 0; attempt < attempts_; ++attempt)
        {
            fallback_->sampleUniformNear(state, near, distance);
            if (si_->isValid(state))
                return true;
        }
        return false;
    }

    ompl::base::ValidStateSamplerAllocator FrontierValidStateSampler::allocator(
        std::shared_ptr<const std::vector<FrontierRegion>> regions)
    {
        return [regions](const ompl::base::SpaceInformation *si)
        { return std::make_shared<FrontierValidStateSampler>(si, regions); };
    }
}  // namespace hire::planners
