#ifndef OMPL_GLIDER_APP_MISSION_
#define OMPL_GLIDER_APP_MISSION_

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "ompl_glider/base/GliderProblem.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/model/GliderModel.hpp"
#include "ompl_glider/model/ProblemKind.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"
#include "ompl_glider/tdsp/FlowGraph.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Overrides of a scenario's planner block for one run (the command line's --set, Python's
            params=). */
        struct SolveOptions
        {
            /** \brief Planner name instead of planner.name. */
            std::optional<std::string> planner;
            /** \brief Time limit (s) instead of planner.time_limit_s. */
            std::optional<double> timeLimit;
            /** \brief Planner parameters set after (and over) planner.params; "seed" replaces planner.seed. */
            std::map<std::string, std::string> params;
        };

        /** \brief One planner parameter with the prefix that locates it in messages ("FILE:LINE: key '...': " for
            a scenario key, "planner parameter override: " for an override). */
        struct PlannerSetting
        {
            /** \brief Parameter name. */
            std::string key;
            /** \brief Value as text, for ompl::base::ParamSet. */
            std::string value;
            /** \brief Message prefix. */
            std::string where;
        };

        /** \brief A scenario as a typed planning problem, built once by makeMission(): the query of its OMPL problem
            (vehicle, glider, energy, shooter, the flow as forecast, environment, start, goal, objective and departure;
            query() gives it in the planning flow), and what else the planners, the registry and the checks need, with
            nothing of the file it came from except where its keys were. The objective is the scenario's or, when it
            names none, one its planner minimises (time for PFTDSP, HierarchicalRRT and TimeExpandedDijkstra). */
        struct Mission : GliderQuery
        {
            /** \brief Scenario name (benchmark experiment name). */
            std::string name;
            /** \brief ASV speed through the water (m/s). */
            double asvSpeed{0.5};
            /** \brief The forecast ensemble (the scenario's `flow.ensemble`), if any. */
            std::optional<ForecastEnsemble> ensemble;
            /** \brief How to plan over the ensemble (the scenario's `ensemble` block). */
            EnsembleSpec ensembleSpec;
            /** \brief Arrival deadline (s) on the flow's clock (goal.arrive_by_s), if any. */
            std::optional<double> arriveBy;
            /** \brief Departure window [earliest, latest] (s), if any. */
            std::optional<std::pair<double, double>> departureWindow;
            /** \brief Registry name of the planner. */
            std::string planner{"TrimFMT"};
            /** \brief Time limit (s). */
            double timeLimit{60.0};
            /** \brief Seed of every seeded planner (planner.seed, or a "seed" override). */
            unsigned long seed{1};
            /** \brief Planner parameters in the order they are set: planner.params, then the overrides. */
            std::vector<PlannerSetting> params;
            /** \brief Positions (m) of an earlier plan still ahead, which a replan's TrimFMT starts from
                (TrimFMT::setWarmStart); empty for a first plan. */
            std::vector<Eigen::Vector3d> warmStart;
            /** \brief Plan in the flow frozen at this time instead of the true one (thesis 7.2's static
                comparisons; planner.params.frozen_flow_time_s), then replay the plan in the true flow. */
            std::optional<double> frozenFlowTime;

            /** \brief The energy model of the glider. */
            EnergyModel energyModel() const { return EnergyModel(glider, energy); }
            /** \brief The vehicle a flow graph is built for. */
            FlowGraphVehicle flowGraphVehicle() const;
            /** \brief The query of its OMPL problem, in the planning flow (planningFlow()): not the mission itself as
                a GliderQuery, whose flow is the forecast's. */
            GliderQuery query() const;
            /** \brief The start and goal of the consistency check. */
            PlanCheckTarget checkTarget() const;
            /** \brief The prefix "FILE:LINE: key 'path': " for a scenario key (see Scenario::where). */
            std::string where(const std::string &keyPath) const;

            /** \brief Set by makeMission(): Scenario::where of the source scenario. */
            std::function<std::string(const std::string &)> locate;
        };

        /** \brief The typed problem of \a scenario with \a options applied. Throws InputError naming the key for a
            frozen_flow_time_s or seed that is not a number. */
        Mission makeMission(const Scenario &scenario, const SolveOptions &options = SolveOptions());

        /** \brief The flow a static-flow planner (OMPL's stock planners, TrimFMT with frozen=true) plans in: the
            mission's flow if it is static, else that flow frozen at the departure (thesis 7.1 treats the EAC forecast
            as static). */
        FlowFieldPtr planningFlow(const Mission &mission);

        /** \brief \a flow seen at the one instant \a time. */
        FlowFieldPtr frozenFlow(const FlowFieldPtr &flow, double time);
    }  // namespace glider
}  // namespace ompl

#endif
