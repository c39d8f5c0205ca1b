#ifndef HIRE_PLANNERS_HIRE_FRONTIER_VALID_STATE_SAMPLER_H
#define HIRE_PLANNERS_HIRE_FRONTIER_VALID_STATE_SAMPLER_H

#include <ompl/base/StateSampler.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/util/RandomNumbers.h>
#include <memory>
#include <vector>

#include "hire/planners/hire/FrontierRegion.h"

namespace hire::planners
{
    /**
     * Weighted sampling inside the heuristic frontier regions (paper IV-B,
     * "weightedSampleInFrontiers"): a circle is drawn with probability proportional to its weight
     * (blob size squared, docs/design.md), a point uniformly inside the disc at the circle's
     * height, a yaw uniformly. As an OMPL ValidStateSampler only valid states are returned, so
     * plain PRM can use it through SpaceInformation::setValidStateSamplerAllocator (see
     * allocator()).
     */
    class FrontierValidStateSampler : public ompl::base::ValidStateSampler
    {
    public:
        /// regions is shared: the owner may refresh it (e.g. after each map update).
        FrontierValidStateSampler(const ompl::base::SpaceInformation *si,
                                  std::shared_ptr<const std::vector<FrontierRegion>> regions);

        bool sample(ompl::base::State *state) override;
        bool sampleNear(ompl::base::State *state, const ompl::base::State *near,
                        double distance) override;

        /// One raw (not validity-checked) point of the weighted frontier distribution; regions must
        /// not be empty.
        static Vec3 samplePoint(const std::vector<FrontierRegion> &regions, ompl::RNG &rng);

        /// An allocator for SpaceInformation::setValidStateSamplerAllocator.
        static ompl::base::ValidStateSamplerAllocator allocator(
            std::shared_ptr<const std::vector<FrontierRegion>> regions);

    private:
        std::shared_ptr<const std::vector<FrontierRegion>> regions_;
        ompl::base::StateSamplerPtr fallback_;
        ompl::RNG rng_;
    };
}  // namespace hire::planners

#endif
