#ifndef OMPL_GLIDER_APP_ENSEMBLE_
#define OMPL_GLIDER_APP_ENSEMBLE_

#include <string>
#include <vector>
#include "ompl_glider/app/Mission.hpp"
#include "ompl_glider/app/Replay.hpp"
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A mission planned across its forecast ensemble: the plan chosen and the search's record. */
        struct EnsembleOutcome
        {
            /** \brief The plan chosen, as planned in its basis's mean flow. */
            Plan plan;
            /** \brief The flow it was planned in: the mean of its basis members. */
            FlowFieldPtr plannedIn;
            /** \brief Members, candidates and each one's replay in every member. */
            EnsembleReport report;
            /** \brief Summary lines: the settings chosen and the outcome. */
            std::vector<std::string> notes;
        };

        /** \brief \a plan flown open loop in \a member (replayPlan), as a MemberReplay: a replay that leaves the
            member's time window counts as a miss at an unknown distance (NaN). */
        MemberReplay replayInMember(const Plan &plan, const FlowField &member, const Mission &mission);

        /** \brief The summary's table of \a report: each member's role and source, and whether the chosen plan and
            the mean plan arrive there open loop, with the miss. */
        std::string ensembleTable(const EnsembleReport &report);

        /** \brief Plan \a mission (which has an ensemble) for the most members, by trimmed means: plan in the mean
            of the planning members (the baseline); replay the plan open loop in every member; while some planning
            member is missed, drop from the mean the member missed farthest (a grounding is the farthest) and plan
            again. Each plan gets an equal share of what is left of the mission's time limit.
            - Choice: with ensemble.min_arrival > 0, the least-energy plan (least duration for a time objective) that
              arrives in at least that fraction of the planning members; otherwise, or when none does, the plan
              arriving in the most planning members, ties broken by energy (duration) and, when none arrives
              anywhere, by the median miss.
            - In a uniform-current ensemble a plan's end in member k is its through-water displacement plus c_k T,
              so the members one plan serves are those whose c_k lie in a disc of radius tolerance / T: the mean of
              such a cluster, once the members outside it are dropped, serves all of it.

            Throws InputError for a mission without an ensemble, with an arrival deadline or a departure window
            (not searched across members), or with ensemble.plan_members beyond the member count. */
        EnsembleOutcome planOnEnsemble(const Mission &mission);
    }  // namespace glider
}  // namespace ompl

#endif
