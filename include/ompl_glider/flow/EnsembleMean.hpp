#ifndef OMPL_GLIDER_FLOW_ENSEMBLE_MEAN_
#define OMPL_GLIDER_FLOW_ENSEMBLE_MEAN_

#include <vector>
#include "ompl_glider/flow/FlowField.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The weighted pointwise mean of forecast ensemble members, sum_k w_k m_k / sum_k w_k over the
            members of positive weight.
            - Gridded members on one grid (the same axes and time policy) give a GriddedFlow of the averaged node
              values, as fast to look up as one member; a node is land where any member has land.
            - Analytic members that are all uniform give a uniform flow.
            - Any other members give a flow that averages their look-ups (land where any is land, the
              intersection of their extents, bounds that are the weighted sums of theirs).

            Throws std::invalid_argument for no member, a null member, a weight count that differs from the
            member count, a negative or non-finite weight, or no positive weight. */
        FlowFieldPtr ensembleMean(const std::vector<FlowFieldPtr> &members, const std::vector<double> &weights);

        /** \brief ensembleMean() with equal weights. */
        FlowFieldPtr ensembleMean(const std::vector<FlowFieldPtr> &members);
    }  // namespace glider
}  // namespace ompl

#endif
