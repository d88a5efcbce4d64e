#ifndef OMPL_GLIDER_APP_SOLVE_
#define OMPL_GLIDER_APP_SOLVE_

#include <ompl/base/Planner.h>
#include <string>
#include <vector>
#include "ompl_glider/app/Mission.hpp"
#include "ompl_glider/app/Replay.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/steer/Sawtooth.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The termination condition of a solve: \a seconds from now, or SIGINT (interruptRequested()). */
        ompl::base::PlannerTerminationCondition solveTermination(double seconds);

        /** \brief "" if the process-wide registry (PlannerRegistry::global()) knows planner \a name, else the
            problem (for ScenarioLoadOptions::checkPlannerName). */
        std::string checkSolvablePlanner(const std::string &name);

        /** \brief "" if the process-wide registry's planner of \a mission plans it, else the one-line problem naming
            the scenario line: an unknown planner, a vehicle it does not plan for or an objective it does not
            minimise. solveMission() refuses such a mission with it, and `plan --validate-only` reports it. */
        std::string checkMissionPlanner(const Mission &mission);

        /** \brief Plan a mission with its planner, made by the process-wide registry like every other planner
            (`plan`, `benchmark`, Python and the tests alike), within its time limit (counted from this call; SIGINT
            ends it too): the registry's inputs, SpaceInformation and query, the planner with the mission's seed and
            parameters, its solve, its Plan. A goal proven unreachable returns a failed plan without planning. A
            frozen-flow comparison (Mission::frozenFlowTime) is replayed in the true flow (stats replay_*). An
            unknown planner, parameter or value, or a planner's refusal of the problem, throws InputError naming the
            scenario line. A plan that does not reach the goal comes back with solved false (approximate if it is
            the best so far) and a failureReason. \a replay (if not null) gets that replay (left empty in a static flow,
            where it is the plan). */
        Plan solveMission(const Mission &mission, PlanReplay *replay = nullptr);

        /** \brief solveMission(makeMission(scenario, options)). */
        Plan solveScenario(const Scenario &scenario, const SolveOptions &options = SolveOptions());

        /** \brief The consistency check of a plan of solveMission(), independent of the planner's integration: a
            glider plan of trims (TrimFMT, OMPL's planners) by checkPlan() in the planning flow; a time-optimal plan
            (a discrete schedule or an ASV) by its open-loop replay (replayPlan) in the flow it was planned in,
            segment by segment and as a chain, and against the environment. */
        PlanCheckReport checkMissionPlan(const Plan &plan, const Mission &mission);

        /** \brief checkMissionPlan(plan, makeMission(scenario)). */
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
