#ifndef OMPL_GLIDER_IO_SOLVE_
#define OMPL_GLIDER_IO_SOLVE_

#include <map>
#include <ompl/base/Planner.h>
#include <optional>
#include <set>
#include <string>
#include <vector>
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/planners/PlanCheck.hpp"
#include "ompl_glider/planners/Sawtooth.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Overrides of a scenario's planner block for one run. */
        struct SolveOptions
        {
            /** \brief Time limit (s) instead of planner.time_limit_s. */
            std::optional<double> timeLimit;
            /** \brief Planner parameters set after (and over) planner.params. */
            std::map<std::string, std::string> params;
        };

        /** \brief The termination condition of a solve: \a seconds from now, or SIGINT (interruptRequested()). */
        ompl::base::PlannerTerminationCondition solveTermination(double seconds);

        /** \brief Set planner.params, then \a options.params (overrides), through \a planner's ParamSet, except the
            keys in \a handled (read by the caller). An unknown key or a refused value throws InputError naming the
            scenario key (or the override) and, for an unknown key, the known ones. */
        void applyPlannerParams(ompl::base::Planner &planner, const Scenario &scenario, const SolveOptions &options,
                                const std::set<std::string> &handled = {});

        /** \brief The names of the planners solveScenario() runs: TrimFMT (energy-optimal, glider) and the
            time-optimal hierarchical planners. */
        std::vector<std::string> solvablePlanners();

        /** \brief "" if solveScenario() can run planner \a name, else the problem (for ScenarioLoadOptions). */
        std::string checkSolvablePlanner(const std::string &name);

        /** \brief The flow a static-flow planner plans in for this scenario: the scenario's flow if it is static,
            else that flow frozen at the departure time (thesis 7.1 treats the EAC forecast as static). Plans of
            solveScenario() are consistent in this flow. */
        FlowFieldPtr planningFlow(const Scenario &scenario);

        /** \brief True for the planners that minimise travel time in the time-varying flow (all but TrimFMT). */
        bool isTimeOptimalPlanner(const std::string &name);

        /** \brief Run the scenario's planner on it, within the time limit (counted from this call, SIGINT ends it
            too). TrimFMT: state space, validity, shot cache and objective from the base layer, the goal as a
            GliderGoal, planner.params then \a options.params through the planner's ParamSet, the seed; then the
            chain becomes a Plan (PlanBuilder) with the planner's statistics. The time-optimal planners go through
            solvePftdspScenario(). An unknown planner, parameter or value throws InputError naming the scenario line.
            A plan that does not reach the goal comes back with solved false (approximate if it is the best so far)
            and a failureReason. */
        Plan solveScenario(const Scenario &scenario, const SolveOptions &options = SolveOptions());

        /** \brief The consistency check of a plan of solveScenario(), independent of the planner's integration:
            TrimFMT plans by checkPlan() in the planning flow; time-optimal plans by their open-loop replay
            (replayPlan) in the flow they were planned in, segment by segment and as a chain, and against the
            environment. */
        PlanCheckReport checkScenarioPlan(const Plan &plan, const Scenario &scenario);

        /** \brief True for a thesis-4.3.4-like scenario: a glider in the xz-plane (degenerate y), start and goal at
            one depth, where regular sawtooth baselines make sense. */
        bool hasSawtoothBaselines(const Scenario &scenario);

        /** \brief The sawtooth table (thesis 4.3.4) of a scenario with hasSawtoothBaselines(): 1 to 5 cycles/km, 7.5
            m depth steps to 150 m, and, when the planner samples a grid, the sawtooths on that grid. */
        std::vector<SawtoothResult> sawtoothBaselines(const Scenario &scenario);
    }  // namespace glider
}  // namespace ompl

#endif
