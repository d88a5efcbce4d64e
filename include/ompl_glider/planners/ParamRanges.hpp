#ifndef OMPL_GLIDER_PLANNERS_PARAM_RANGES_
#define OMPL_GLIDER_PLANNERS_PARAM_RANGES_

#include <ompl/base/GenericParam.h>
#include <string>
#include <utility>
#include <vector>

namespace ompl
{
    namespace glider
    {
        /** \brief Give each declared parameter of \a params its range suggestion (OMPL's "lo:step:hi" or a
            comma-separated list), for planners that declare their parameters with lambdas, where declareParam takes
            no range. */
        inline void setRangeSuggestions(ompl::base::ParamSet &params,
                                        const std::vector<std::pair<std::string, std::string>> &ranges)
        {
            for (const auto &[name, range] : ranges)
                params[name].setRangeSuggestion(range);
        }
    }  // namespace glider
}  // namespace ompl

#endif
