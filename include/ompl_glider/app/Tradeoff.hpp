#ifndef OMPL_GLIDER_APP_TRADEOFF_
#define OMPL_GLIDER_APP_TRADEOFF_

#include <string>
#include <vector>
#include "ompl_glider/app/Mission.hpp"
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A mission planned with its arrival deadline and departure window: the plan and what result.json
            records beside it. */
        struct MissionOutcome
        {
            /** \brief The plan chosen (least energy meeting the deadline; at the best departure). */
            Plan plan;
            /** \brief Replay track, energy-time front and departures tried. */
            ResultExtras extras;
            /** \brief Lines for the summary: the departures chosen and the deadline search. */
            std::vector<std::string> notes;
            /** \brief The flow the plan was planned in when it is not the mission's (an ensemble's trimmed mean);
                null otherwise. Its consistency is checked there. */
            FlowFieldPtr plannedIn;
        };

        /** \brief Plan \a mission (solveMission) and, for an energy mission, honour goal.arrive_by_s and
            departure_window_s at the mission layer:
            - a **deadline** by Lagrangian relaxation: plan with the hotel load raised by a time price lambda (W),
              so that the planner minimises energy + lambda * duration; recount each plan's energy with the true
              hotel load; grow lambda until a plan arrives in time, then bisect it (in log scale) for the least
              energy arriving in time. Every solve is recorded on the energy-time front (dominated plans dropped).
              When none arrives, the plan is the fastest found, not solved, with failureReason "no plan arrives by
              T; the fastest takes T'".
            - a **departure window** by sampling departures (departureCandidates) and planning each (with the
              deadline, if any); the least energy wins.
            Each solve gets the mission's whole time limit. A mission with a forecast ensemble is planOnEnsemble().
            Other missions are solveMission with the replay track
            recorded. */
        MissionOutcome planMission(const Mission &mission);

        /** \brief The departures a best-departure search for energy tries in the mission's window: evenly spaced at
            the forecast's time step (a gridded flow's smallest field spacing), at most 9 (then spaced window / 8),
            both ends included; the window's start alone for a static flow. \a why (if not null) gets a one-line
            account of the choice. */
        std::vector<double> departureCandidates(const Mission &mission, std::string *why = nullptr);

        /** \brief The points no other point beats in both energy and duration, by increasing duration (so by
            decreasing energy): less time never costs less energy along the result. */
        std::vector<TradeoffPoint> nondominated(std::vector<TradeoffPoint> points);
    }  // namespace glider
}  // namespace ompl

#endif
