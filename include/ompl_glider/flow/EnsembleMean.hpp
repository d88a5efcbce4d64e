#ifndef OMPL_GLIDER_FLOW_ENSEMBLE_MEAN_
#define OMPL_GLIDER_FLOW_ENSEMBLE_MEAN_

#include <memory>
#include <string>
#include <vector>
#include "ompl_glider/flow/GriddedFlow.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief "" if \a member lies on \a first's grid (its longitude or x, latitude or y, depth and time axes
            equal within a millionth of their spacing), else which axis differs and how, e.g. "its time axis (17
            values, 0 to 345600 s) differs from member 0's (21 values, 0 to 432000 s)". */
        std::string gridDifference(const GriddedFlow &member, const GriddedFlow &first);

        /** \brief The pointwise mean of \a members, which lie on one grid (gridDifference() ""), as a gridded flow
            on that grid with member 0's mapping and policy beyond its window: each node's velocity averaged over
            the members (in double, then stored as float like any GriddedFlow), land where any member is land or
            fill. Computed once, so a query costs one lookup, not one per member. Throws InputError "NAME: problem"
            for no members or members on different grids. */
        std::shared_ptr<GriddedFlow> ensembleMean(const std::vector<std::shared_ptr<GriddedFlow>> &members,
                                                  const std::string &name);
    }  // namespace glider
}  // namespace ompl

#endif
