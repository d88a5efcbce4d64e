#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_GLIDES_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_GLIDES_

#include "ompl_glider/model/GliderModel.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief Calls fn(|gamma|, sign, V) over a dense scan of the admissible glides of both signs. */
            template <typename Fn>
            void scanGlides(const GliderModel &model, const Fn &fn)
            {
                constexpr int samples = 512;
                for (int i = 0; i <= samples; ++i)
                {
                    const double gamma =
                        model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * i / samples;
                    for (double sign : {1.0, -1.0})
                        if (const auto v = model.glideSpeed(sign * gamma, model.ballastFor(sign * gamma)))
                            fn(gamma, sign, *v);
                }
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
