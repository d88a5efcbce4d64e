// `ompl_glider plan [SCENARIO] --out DIR [--quiet] [--validate-only]`: load and validate a scenario, print its
// summary, plan it (app/Solve.hpp), check the plan's consistency, write DIR/result.json and print energy, duration,
// distance and inversions (and, for a thesis-4.3.4-like scenario, the sawtooth baselines).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include "ompl_glider/cli/CommandSupport.hpp"
#include "ompl_glider/cli/Commands.hpp"
#include <ompl/util/Console.h>
#include "ompl_glider/app/Ensemble.hpp"
#include "ompl_glider/app/ScenarioSummary.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/app/Tradeoff.hpp"
#include "ompl_glider/io/Plots.hpp"
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"
#include "ompl_glider/util/Interrupt.hpp"
#include "ompl_glider/util/Progress.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            struct PlanOptions
            {
                std::string scenario;
                std::string out;
                bool quiet{false};
                bool validateOnly{false};
                bool noPlots{false};
                bool noPage{false};
                double timeLimit{0.0};
                std::vector<std::string> params;
            };

            /** The figures a pilot reads first, and the consistency verdict. */
            std::string planSummary(const Plan &plan, const PlanCheckReport &check)
            {
                std::string out = "plan (" + plan.planner + "): ";
                out += plan.solved ? "reaches the goal\n"
                                   : (plan.approximate ? "APPROXIMATE, misses the goal: " : "FAILED: ") +
                                         plan.failureReason + "\n";
                const EnergyBreakdown &e = plan.energy;
                out += "  energy      " + formatNumber("%.4f J", e.total()) + "  (buoyancy " +
                       formatNumber("%.4f", e.buoyancy) + ", moving mass " + formatNumber("%.4f", e.movingMass) +
                       ", heading " + formatNumber("%.4f", e.heading) + ", hotel " + formatNumber("%.4f", e.hotel) +
                       ")\n";
                out += "  duration    " + formatNumber("%.1f s", plan.duration()) +
                       formatNumber(" (%.2f h)\n", plan.duration() / 3600);
                out += "  distance    " + formatNumber("%.1f m", plan.length()) + " along the trajectory\n";
                out += "  inversions  " + std::to_string(plan.inversions()) + "\n";
                out += "  waypoints   " + std::to_string(plan.waypoints.size()) + "\n";
                auto stat = [&plan](PlanStat key) { return plan.stats.get(key, 0.0); };
                if (plan.stats.has(PlanStat::TeCellsX))
                    out += "  lattice     " + formatNumber("%.0f x ", stat(PlanStat::TeCellsX)) +
                           formatNumber("%.0f cells, ", stat(PlanStat::TeCellsY)) +
                           formatNumber("%.3g s buckets, ", stat(PlanStat::TeTimeStep)) +
                           formatNumber("%.0f labels settled; ", stat(PlanStat::TeSettled)) +
                           formatNumber("search estimate %.3f s, ", stat(PlanStat::TeTravelTime)) +
                           formatNumber("executed %.3f s ", stat(PlanStat::TeExecutedTime)) +
                           formatNumber("(%.0f moves shot, ", stat(PlanStat::TeShots)) +
                           formatNumber("%.0f open loop); ", stat(PlanStat::TeOpenLoopMoves)) +
                           formatNumber("%.2f s\n", stat(PlanStat::SolveTime));
                else if (!plan.discrete)
                    out += "  search      " + formatNumber("%.0f samples", stat(PlanStat::Samples)) +
                           formatNumber(" at %.0f positions, ", stat(PlanStat::Positions)) +
                           formatNumber("%.0f shots", stat(PlanStat::Shots)) +
                           formatNumber(" (%.0f feasible), ", stat(PlanStat::ShotsFeasible)) +
                           formatNumber("%.0f pairs pruned by reach, ", stat(PlanStat::Pruned)) +
                           formatNumber("%.0f collision checks, ", stat(PlanStat::CollisionChecks)) +
                           formatNumber("%.2f s", stat(PlanStat::SolveTime)) +
                           formatNumber(" on %.0f threads\n", stat(PlanStat::Threads));
                if (plan.stats.has(PlanStat::ChosenMaxEdgeDuration))
                {
                    out += "  settings    " +
                           formatNumber("edges up to %.0f s", stat(PlanStat::ChosenMaxEdgeDuration)) +
                           formatNumber(" (reach %.0f m), ", stat(PlanStat::ChosenReach)) +
                           formatNumber("first batch %.0f positions", stat(PlanStat::ChosenFirstBatch)) +
                           formatNumber(" %.0f m apart", stat(PlanStat::ChosenSpacing)) +
                           formatNumber(" on %.0f depth levels", stat(PlanStat::ChosenDepthLevels)) +
                           (stat(PlanStat::ChosenCorridorWidth) > 0.0
                                ? formatNumber(" in a %.0f m corridor along the route, ",
                                               stat(PlanStat::ChosenCorridorWidth))
                                : std::string(", ")) +
                           formatNumber("%.0f more per batch; ", stat(PlanStat::ChosenBatchPositions)) +
                           formatNumber("economical glide %.2f deg; ", stat(PlanStat::ChosenEconomicalGlide)) +
                           formatNumber("%.0f batches", stat(PlanStat::Batches)) +
                           (plan.stats.has(PlanStat::FirstSolutionTime)
                                ? formatNumber(", first solution after %.2f s\n", stat(PlanStat::FirstSolutionTime))
                                : std::string("\n"));
                    // A deadline plan's planner bound is on its priced cost, so it has none (time_price_w).
                    if (plan.stats.has(PlanStat::EnergyLowerBound))
                    {
                        const double bound = stat(PlanStat::EnergyLowerBound);
                        out +=
                            "  bound       energy >= " + formatNumber("%.1f J", bound) +
                            " (hotel load at the top ground speed, the pumping the depth band and the flattest glide "
                            "force, or the hotel load over " +
                            formatNumber("%.2f h", stat(PlanStat::DurationLowerBound) / 3600.0) +
                            ", the least time the currents near a route allow)" +
                            (plan.solved && bound > 0.0
                                 ? formatNumber("; plan / bound = %.3f\n", plan.energy.total() / bound)
                                 : std::string("\n"));
                    }
                }
                if (plan.discrete)
                {
                    out += "  discrete    T_Lambda " + formatNumber("%.3f s", plan.discrete->travelTimeS) +
                           ", T_sigma " + formatNumber("%.3f s", plan.duration()) +
                           formatNumber(" from t0 = %.3f s", plan.departureTime) + ", " +
                           std::to_string(plan.discrete->nodes.size()) + " nodes\n";
                    out += "  graph       " + formatNumber("%.0f nodes, ", stat(PlanStat::GraphNodes)) +
                           formatNumber("%.0f edges, ", stat(PlanStat::GraphEdges)) +
                           formatNumber("%.0f partitions; ", stat(PlanStat::GraphPartitions)) +
                           formatNumber("build %.2f s, ", stat(PlanStat::BuildTime)) +
                           formatNumber("solve %.3f s, ", stat(PlanStat::TdspSolveTime)) +
                           formatNumber("synthesis %.2f s", stat(PlanStat::SynthesisTime)) +
                           (plan.stats.has(PlanStat::GraphBuildBudget)
                                ? formatNumber("; fitted to the time limit: build budget %.1f s",
                                               stat(PlanStat::GraphBuildBudget)) +
                                      formatNumber(", about %.2f s a partition measured",
                                                   stat(PlanStat::GraphPartitionCost)) +
                                      formatNumber(", %.0f partitions evaluated\n",
                                                   stat(PlanStat::GraphPartitionsEvaluated))
                                : std::string("\n"));
                }
                if (plan.stats.has(PlanStat::ReplayGoalDistance))
                    out +=
                        "  replay      open loop in the true time-varying flow from the departure: ends " +
                        formatNumber("%.1f m from the goal", stat(PlanStat::ReplayGoalDistance)) +
                        (stat(PlanStat::ReplayGrounded) > 0.0
                             ? formatNumber(", aground at t = %.1f s", stat(PlanStat::ReplayGroundedAt))
                             : std::string(", never aground")) +
                        (plan.stats.has(PlanStat::TimeAware)
                             ? (stat(PlanStat::TimeAware) > 0.0 ? std::string(" (planned in that flow)")
                                                                : std::string(" (planned in a frozen snapshot of it)"))
                             : std::string()) +
                        "\n";
                if (plan.waypoints.size() > 1)
                    out += "  consistency " + check.summary() +
                           formatNumber(" (worst landing error %.3g m)\n", check.worstLandingError);
                return out;
            }

            /** The energy-time front of an arrival deadline, one line a plan. */
            std::string frontSummary(const ResultExtras &extras)
            {
                if (extras.front.empty())
                    return "";
                std::string out = "  front       energy against duration (time price, energy, duration):\n";
                for (const TradeoffPoint &p : extras.front)
                    out += formatNumber("              %8.3g W", p.priceW) + formatNumber("  %12.1f J", p.energyJ) +
                           formatNumber("  %8.2f h", p.durationS / 3600.0) +
                           (extras.arriveBy && p.arrivalS <= *extras.arriveBy ? "  in time\n" : "  late\n");
                return out;
            }

            void runPlan(const PlanOptions &options)
            {
                if (options.quiet)
                {
                    Progress::setDefaultQuiet(true);
                    // A failure reaches the user as the command's error message, not as OMPL's log.
                    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
                }
                const std::string path = options.scenario.empty() ? defaultScenarioPath() : options.scenario;
                ScenarioLoadOptions load;
                load.checkPlannerName = checkSolvablePlanner;
                const Scenario scenario = loadScenario(path, load);
                // Validation covers the planner's fit too, which planning would otherwise find only after loading.
                if (options.validateOnly)
                    if (const std::string problem = checkMissionPlanner(makeMission(scenario)); !problem.empty())
                        throw InputError(problem);
                const std::string summary = summarizeScenario(scenario);
                if (!options.quiet)
                    std::cout << summary << std::flush;
                const std::filesystem::path out(options.out);
                if (options.validateOnly)
                {
                    if (!options.out.empty())
                        writeFileAtomically((out / "summary.txt").string(), summary);
                    return;
                }

                const Mission mission = makeMission(scenario, solveOverrides(options.params, options.timeLimit));
                const MissionOutcome outcome = planMission(mission);
                const Plan &plan = outcome.plan;
                Mission planned = mission;
                if (outcome.plannedIn)
                    planned.flow = outcome.plannedIn;
                const PlanCheckReport check = checkMissionPlan(plan, planned);
                std::string report;
                for (const std::string &note : outcome.notes)
                    report += note + "\n";
                report += planSummary(plan, check) + frontSummary(outcome.extras);
                if (outcome.extras.ensemble)
                    report += ensembleTable(*outcome.extras.ensemble);
                if (hasSawtoothBaselines(scenario))
                {
                    const auto table = sawtoothBaselines(scenario);
                    report += "\nregular sawtooth baselines (thesis 4.3.4):\n" +
                              (table.empty() ? std::string("none: no frequency of the table gives a whole number of "
                                                           "cycles over the track\n")
                                             : formatSawtoothTable(table));
                    if (const auto best = cheapestSawtooth(table, true))
                        report += "cheapest sawtooth on the planner's grid: " +
                                  formatNumber("%.4f J", best->plan.energy.total()) +
                                  formatNumber(" (%.0f cycles/km", best->cyclesPerKm) +
                                  formatNumber(", %.3f m); plan ", best->depth) +
                                  formatNumber("%+.4f J\n", plan.energy.total() - best->plan.energy.total());
                    const double bound =
                        inversionLowerBound(scenario.gliderModel(), scenario.energy,
                                            (scenario.goal.position - scenario.start.position).head<2>().norm());
                    report += "physical lower bound on pumping: " + formatNumber("%.2f J", bound) + "; plan " +
                              formatNumber("%.2f J above it\n", plan.energy.total() - bound);
                }
                if (!options.quiet)
                    std::cout << "\n" << report << std::flush;
                if (!options.out.empty())
                {
                    writeResultJson(plan, scenario, (out / "result.json").string(), outcome.extras);
                    writeFileAtomically((out / "summary.txt").string(), summary + "\n" + report);
                    // Pictures are a convenience: a missing Python or matplotlib never fails the plan, and an
                    // interrupted run stops at once rather than spend seconds drawing.
                    const PlotOutcome plots =
                        interruptRequested() ? PlotOutcome{false, false, {}, "plots skipped (interrupted)"}
                        : options.noPlots    ? PlotOutcome{false, false, {}, "plots skipped (--no-plots)"}
                                             : plotResult((out / "result.json").string(), out.string());
                    const PlotOutcome page =
                        interruptRequested() ? PlotOutcome{false, false, {}, "page skipped (interrupted)"}
                        : options.noPage     ? PlotOutcome{false, false, {}, "page skipped (--no-page)"}
                                             : writeMissionPage(out.string());
                    if (!options.quiet)
                        printOutcomes({plots, page});
                }
                if (interruptRequested())
                    throw CLI::RuntimeError(
                        std::string("ompl_glider plan: interrupted; ") +
                            (plan.waypoints.empty()
                                 ? "no solution had been found yet"
                                 : std::string("kept the best solution so far (") +
                                       (plan.solved ? "it reaches the goal)" : "it does not reach the goal)")) +
                            (options.out.empty() ? "" : "; wrote " + (out / "result.json").string()),
                        130);
                if (!plan.solved)
                    throw CLI::RuntimeError("ompl_glider plan: " + (plan.failureReason.empty() ? std::string("no plan")
                                                                                               : plan.failureReason),
                                            3);
            }
        }  // namespace

        void addPlanCommand(CLI::App &app)
        {
            auto options = std::make_shared<PlanOptions>();
            auto *sub = app.add_subcommand("plan", "Plan a scenario and write DIR/result.json");
            sub->add_option("scenario", options->scenario,
                            "Scenario file (YAML or JSON; see docs/scenario.md). Default: the bundled "
                            "scenarios/default.yaml (Newcastle to Sydney on the demo EAC forecast)");
            sub->add_option(
                "--out", options->out,
                "Output directory (created if missing); gets result.json, flow_samples.json and summary.txt");
            sub->add_flag("--quiet", options->quiet, "Print nothing on success");
            sub->add_flag("--no-plots", options->noPlots,
                          "Write result.json, summary.txt and flow_samples.json but no PNG plots (batch runs)");
            sub->add_flag("--no-page", options->noPage, "Write no mission.html / mission_view.json map page");
            sub->add_flag("--validate-only", options->validateOnly,
                          "Only load, validate and summarise the scenario (no planning)");
            sub->add_option("--time-limit", options->timeLimit,
                            "Planner time limit (s), instead of planner.time_limit_s")
                ->check(CLI::PositiveNumber);
            sub->add_option("--set", options->params,
                            "Planner parameter KEY=VALUE over planner.params (repeatable), e.g. --set threads=2");
            sub->callback([options] { runPlan(*options); });
        }
    }  // namespace glider
}  // namespace ompl
