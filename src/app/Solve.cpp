#include "ompl_glider/app/Solve.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ompl/base/ProblemDefinition.h>
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/app/Reachability.hpp"
#include "ompl_glider/app/Replay.hpp"
#include "ompl_glider/steer/PlanBuilder.hpp"
#include "ompl_glider/planners/TrimFMT.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"
#include "ompl_glider/util/Interrupt.hpp"

namespace ompl
{
    namespace glider
    {
        ompl::base::PlannerTerminationCondition solveTermination(double seconds)
        {
            return ompl::base::plannerOrTerminationCondition(
                ompl::base::timedPlannerTerminationCondition(seconds),
                ompl::base::PlannerTerminationCondition([] { return interruptRequested(); }));
        }

        std::string checkSolvablePlanner(const std::string &name)
        {
            return PlannerRegistry::global().check(name);
        }

        std::string checkMissionPlanner(const Mission &mission)
        {
            const PlannerRegistry &registry = PlannerRegistry::global();
            if (const std::string unknown = registry.check(mission.planner); !unknown.empty())
                return mission.where("planner.name") + unknown;
            return registry.checkMission(mission.planner, mission);
        }

        Plan solveMission(const Mission &mission, PlanReplay *replayOut)
        {
            const PlannerRegistry &registry = PlannerRegistry::global();
            if (const std::string problem = checkMissionPlanner(mission); !problem.empty())
                throw InputError(problem);
            const PlannerRegistry::Entry &entry = registry.at(mission.planner);
            seedProcessRng(mission.seed);
            // The clock starts here, so that building the context and the planner's setup count against the limit.
            const ompl::base::PlannerTerminationCondition ptc = solveTermination(mission.timeLimit);
            const auto started = std::chrono::steady_clock::now();
            auto elapsed = [&started]
            { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
            Plan plan;
            // Planning in a frozen or held flow would otherwise "reach" a goal the forecast does not cover.
            if (const std::string proof = provenUnreachable(mission); !proof.empty())
            {
                plan.departureTime = mission.departureTime;
                plan.planner = mission.planner;
                plan.objective = mission.objective;
                plan.vehicle = mission.vehicle;
                plan.stats.set(PlanStat::TimeLimit, mission.timeLimit);
                plan.failureReason = "goal unreachable: " + proof;
                plan.provenUnreachable = true;
                return plan;
            }
            const PlannerInputs inputs = makePlannerInputs(mission);
            const ompl::base::SpaceInformationPtr si = inputs.problem->spaceInformation(entry.kind);
            const ompl::base::ProblemDefinitionPtr pdef = inputs.problem->problemDefinition(si, entry.anyStartAttitude);
            const ompl::base::PlannerPtr planner = registry.make(mission.planner, si, inputs, mission.params);
            planner->setProblemDefinition(pdef);
            planner->setup();
            const double setup = elapsed();
            planner->solve(ptc);
            if (entry.refusal)
                if (const std::string refused = entry.refusal(*planner); !refused.empty())
                    throw InputError(refused);
            plan = entry.plan(*planner, inputs);
            plan.planner = mission.planner;
            plan.objective = mission.objective;
            plan.vehicle = mission.vehicle;
            plan.stats.set(PlanStat::TimeLimit, mission.timeLimit);
            if (!plan.stats.has(PlanStat::SolveTime))
                plan.stats.set(PlanStat::SolveTime, elapsed() - setup);
            if (!plan.solved && interruptRequested())
                plan.failureReason = "interrupted (SIGINT): " + plan.failureReason;
            if (mission.frozenFlowTime)
                plan.stats.set(PlanStat::FrozenFlowTime, *mission.frozenFlowTime);
            // What a pilot would see: the segments flown open loop in the forecast as it evolves (in a static
            // flow that is the plan itself).
            if (plan.waypoints.size() > 1 && (mission.frozenFlowTime || mission.flow->isTimeVarying()))
            {
                PlanReplay replay = replayPlan(plan, *mission.flow, mission);
                plan.stats.set(PlanStat::ReplayGoalDistance, replay.goalDistance);
                plan.stats.set(PlanStat::ReplayGrounded, replay.grounded ? 1.0 : 0.0);
                if (replay.grounded)
                    plan.stats.set(PlanStat::ReplayGroundedAt, replay.groundedAt);
                if (replayOut)
                    *replayOut = std::move(replay);
            }
            const bool cutShort = interruptRequested() || plan.stats.get(PlanStat::Interrupted, 0.0) > 0.0 ||
                                  elapsed() >= mission.timeLimit;
            // Only a search that ran to completion says anything about reachability.
            if (!plan.solved && !cutShort && !plan.provenUnreachable)
                if (const std::string why = unreachableReason(mission); !why.empty())
                    plan.failureReason = "goal unreachable: " + why + "; " + plan.failureReason;
            return plan;
        }

        Plan solveScenario(const Scenario &scenario, const SolveOptions &options)
        {
            return solveMission(makeMission(scenario, options));
        }

        PlanCheckReport checkMissionPlan(const Plan &plan, const Mission &mission)
        {
            PlanCheckReport check;
            if (plan.waypoints.empty())
                return check;
            // A plan holds in the flow it was planned in: frozen at a comparison's time; for a glider plan of trims
            // (TrimFMT, OMPL's planners) the forecast as it evolves when it was time-aware, else frozen at the
            // departure; for a time-optimal plan the true time-varying flow.
            const bool trims = !plan.discrete && plan.vehicle == VehicleKind::Glider;
            const FlowFieldPtr planned = [&]() -> FlowFieldPtr
            {
                if (plan.stats.has(PlanStat::FrozenFlowTime))
                    return frozenFlow(mission.flow, plan.stats.get(PlanStat::FrozenFlowTime));
                if (!trims || plan.stats.get(PlanStat::TimeAware, 0.0) > 0.0)
                    return mission.flow;
                return planningFlow(mission);
            }();
            if (trims)
                return checkPlan(plan, *planned, mission.glider, mission.energyModel(), mission.checkTarget());
            // An ASV has no trims for checkPlan, and a schedule's legs are controls: their check is the open-loop
            // replay with independent integration.
            const PlanReplay replay = replayPlan(plan, *planned, mission);
            check.worstLandingError = replay.worstLandingError;
            check.goalDistance = replay.goalDistance;
            const double allowance = arrivalAllowance(plan);
            if (!(replay.worstLandingError <= allowance))
                check.problems.push_back(
                    formatNumber("a segment re-integrates %.3g m from its end", replay.worstLandingError));
            if (plan.solved && replay.goalDistance > mission.goal.tolerance + allowance)
                check.problems.push_back(
                    formatNumber("the replayed chain ends %.3g m from the goal", replay.goalDistance));
            if (replay.grounded)
                check.problems.push_back(
                    formatNumber("the replayed chain leaves the water at t = %.1f s", replay.groundedAt));
            return check;
        }

        PlanCheckReport checkScenarioPlan(const Plan &plan, const Scenario &scenario)
        {
            return checkMissionPlan(plan, makeMission(scenario));
        }

        bool hasSawtoothBaselines(const Scenario &scenario)
        {
            return scenario.vehicle == VehicleKind::Glider && scenario.environment &&
                   scenario.environment->isDegenerate(1) &&
                   std::abs(scenario.start.position.z() - scenario.goal.position.z()) < 1e-9 &&
                   (scenario.goal.position - scenario.start.position).head<2>().norm() > 0.0;
        }

        std::vector<SawtoothResult> sawtoothBaselines(const Scenario &scenario)
        {
            const Mission mission = makeMission(scenario);
            const GliderModel &model = mission.glider;
            const EnergyModel energy = mission.energyModel();
            const FlowFieldPtr flow = planningFlow(mission);
            const ShooterSettings &settings = mission.shooter;
            const TrimShooter shooter(model, energy, flow, scenario.environment, settings);
            const PlanBuilder builder(model, energy, flow, settings.integrator);
            const VehicleState goal{scenario.goal.position, scenario.goal.attitude.value_or(scenario.start.attitude)};
            const SawtoothBaseline baseline(shooter, builder, scenario.start, goal, scenario.departureTime);
            // The table shares TrimFMT's grid when the mission plans on one, as the planner itself parsed it.
            SawtoothTableSettings table;
            const PlannerRegistry &registry = PlannerRegistry::global();
            if (registry.contains(mission.planner))
            {
                const PlannerRegistry::Entry &entry = registry.at(mission.planner);
                const PlannerInputs inputs = makePlannerInputs(mission);
                const auto planner = std::dynamic_pointer_cast<TrimFMT>(registry.make(
                    mission.planner, inputs.problem->spaceInformation(entry.kind), inputs, mission.params));
                if (planner && planner->sampler() == TrimSampler::Grid)
                    table.grid = Eigen::Vector2d(planner->gridSpacing().x(), planner->gridSpacing().z());
            }
            return baseline.table(table);
        }
    }  // namespace glider
}  // namespace ompl
