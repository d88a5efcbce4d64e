#ifndef OMPL_GLIDER_PLANNERS_PARAM_RANGES_
#define OMPL_GLIDER_PLANNERS_PARAM_RANGES_

#include <ompl/base/GenericParam.h>
#include <string>
#include <utility>

namespace ompl
{
    namespace glider
    {
        /** \brief Declare parameter \a name of \a params with its \a range suggestion (OMPL's "lo:step:hi" or a
            comma-separated list), setter and getter in one call, for planners that declare parameters with lambdas:
            ompl::base::ParamSet::declareParam takes no range, and a range listed apart from its parameter drifts
            from it. */
        template <typename T, typename Setter, typename Getter>
        void declareRangedParam(ompl::base::ParamSet &params, const std::string &name, const std::string &range,
                                Setter &&setter, Getter &&getter)
        {
            params.declareParam<T>(name, std::forward<Setter>(setter), std::forward<Getter>(getter));
            params[name].setRangeSuggestion(range);
        }
    }  // namespace glider
}  // namespace ompl

#endif
