#ifndef OMPL_GLIDER_BASE_GLIDER_VALIDITY_CHECKER_
#define OMPL_GLIDER_BASE_GLIDER_VALIDITY_CHECKER_

#include <ompl/base/StateValidityChecker.h>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/env/Environment.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A node state is valid if it lies within the space's bounds, its (gamma, m_b) admits a steady glide
            with |gamma| within the model's limits, and the environment (if any) says the position is free. */
        class GliderValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            /** \brief Build for a SpaceInformation over a GliderTrimStateSpace and an optional (null) environment. */
            GliderValidityChecker(const ompl::base::SpaceInformationPtr &si, EnvironmentPtr env);

            /** \brief Bounds, steady glide, free position. */
            bool isValid(const ompl::base::State *state) const override;

            /** \brief Environment clearance (m) at the position (+infinity without environment or obstacles). */
            double clearance(const ompl::base::State *state) const override;

            /** \brief The environment (may be null). */
            const EnvironmentPtr &environment() const { return env_; }

        private:
            const GliderTrimStateSpace *glider_;
            EnvironmentPtr env_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
