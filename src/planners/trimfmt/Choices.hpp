#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_CHOICES_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_CHOICES_

#include <string>
#include <ompl/base/ProblemDefinition.h>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/planners/TrimFMT.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief TrimFMT's parameters that choose its settings, each 0 to derive it. */
            struct ChoiceRequest
            {
                /** \brief The sampler. */
                TrimSampler sampler{TrimSampler::Auto};
                /** \brief Positions of the first batch. */
                unsigned int numPositions{0};
                /** \brief Depth levels of the auto sampler. */
                unsigned int depthLevels{0};
                /** \brief Longest edge (s). */
                double maxEdgeDuration{0.0};
                /** \brief Positions each later batch adds. */
                unsigned int batchPositions{0};
                /** \brief The rounding of a time-aware search's departure times (s). */
                double timeStep{0.0};
                /** \brief The departure time (s). */
                double departureTime{0.0};
            };

            /** \brief The settings of a solve() on \a pdef in \a space with \a shooter: \a request's, each one left
                at 0 derived from the bounds, the vehicle and the flow. */
            TrimFMTChoices chooseSettings(const GliderTrimStateSpace &space, const TrimShooter &shooter,
                                          const ompl::base::ProblemDefinition &pdef, const ChoiceRequest &request);
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
