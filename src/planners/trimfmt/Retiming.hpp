#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_RETIMING_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_RETIMING_

#include "LabelSearch.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief The chain of \a search that ends with edge \a last (arriving at the goal if \a exact). */
            TrimFMTSolution chainTo(const Problem &problem, const LabelSearch &search, const PairGraph &graph, int last,
                                    bool exact);

            /** \brief \a chain up to its first blocked edge, checking its unchecked ones (an approximate chain comes
                from a search that trusted them). */
            TrimFMTSolution checkedPrefix(const Problem &problem, TrimFMTSolution chain);

            /** \brief \a chain flown at its true times: the search shot each leg at its departure's time step, so
                every leg is shot again from its node at the exact time the chain before it arrives, the node
                attitudes are chosen again between the new trims, and the energy is recomputed. Cut before the first
                leg that no longer flies, no longer joins the one before within the change limits, or collides;
                exact only if all of it stands and the last trim still meets the goal's attitude. A chain that does
                not stand counts as a retime failure if \a searched (it came from the search); a chain that did
                not (a glide chain, flown by construction) keeps its trims and durations instead of being shot again,
                and only its junctions, collisions and goal attitude are checked. */
            TrimFMTSolution retimed(const Problem &problem, Counters &counters, TrimFMTSolution chain,
                                    bool searched = true);

            /** \brief The energy of a chain, leg by leg under \a problem's energy model. */
            double chainEnergy(const Problem &problem, const TrimFMTSolution &chain);
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
