#ifndef OMPL_GLIDER_FLOW_ENSEMBLE_MEAN_
#define OMPL_GLIDER_FLOW_ENSEMBLE_MEAN_

#include <memory>
#include <string>
#include <vector>
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief "" if \a member lies on \a first's grid (its longitude or x, latitude or y, depth and time axes
            equal within a millionth of their spacing), else which axis differs and how, e.g. "its time axis (17
            values, 0 to 345600 s) differs from member 0's (21 values, 0 to 432000 s)". */
        std::string gridDifference(const GriddedFlow &member, const GriddedFlow &first);

        /** \brief The weighted pointwise mean of forecast ensemble members, sum_k w_k m_k / sum_k w_k over the
            members of positive weight, computed once where it can be, so that a query costs one look-up:
            - gridded members on one grid (gridDifference() "" and the same time policy) give a GriddedFlow of the
              averaged node values (in double, stored as float), named \a name, with member 0's mapping; a node is
              land where any member has land or fill;
            - uniform members give the uniform flow of their mean;
            - members that are CorrectedFlows with observations at the same places and times and the same settings
              give the CorrectedFlow of their forecasts' mean by the mean innovations: the correction is linear in
              the innovations, so this is their mean exactly, at one correction per query;
            - any other members give a flow that averages their look-ups (land where any is land, the intersection
              of their extents, bounds the weighted sums of theirs).

            Throws std::invalid_argument for no member, a null member, a weight count that differs from the member
            count, a negative or non-finite weight, or no positive weight. */
        std::shared_ptr<FlowField> ensembleMean(const std::vector<FlowFieldPtr> &members,
                                                const std::vector<double> &weights,
                                                const std::string &name = "ensemble mean");

        /** \brief ensembleMean() with equal weights. */
        std::shared_ptr<FlowField> ensembleMean(const std::vector<FlowFieldPtr> &members,
                                                const std::string &name = "ensemble mean");
    }  // namespace glider
}  // namespace ompl

#endif
