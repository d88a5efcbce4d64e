// `ompl_glider benchmark SCENARIO --out DIR [--shard i/N]`: the scenario's benchmark block run with
// ompl::tools::Benchmark, one Benchmark (and one log) per setup kind, so that ompl_benchmark_statistics turns the logs
// into Planner Arena's database. Every run also records what a glider pilot compares: the energy and travel time of
// the plan re-built from the planner's solution, its shots and inversions, and whether it re-integrates consistently.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <ompl/base/ScopedState.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <optional>
#include <sstream>
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/app/RunColumns.hpp"
#include "ompl_glider/cli/Commands.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Memory.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            struct Shard
            {
                unsigned index{0};
                unsigned count{1};
                /** Runs of \a total that fall to this shard: run r belongs to shard r mod count. */
                unsigned runs(unsigned total) const { return total / count + (index < total % count ? 1 : 0); }
            };

            Shard parseShard(const std::string &text)
            {
                Shard shard;
                if (text.empty())
                    return shard;
                const auto slash = text.find('/');
                try
                {
                    std::size_t used = 0;
                    if (slash == std::string::npos)
                        throw std::invalid_argument("no slash");
                    const std::string i = text.substr(0, slash), n = text.substr(slash + 1);
                    const unsigned long index = std::stoul(i, &used);
                    if (used != i.size())
                        throw std::invalid_argument("trailing text");
                    const unsigned long count = std::stoul(n, &used);
                    if (used != n.size() || count == 0 || index >= count)
                        throw std::invalid_argument("out of range");
                    shard.index = static_cast<unsigned>(index);
                    shard.count = static_cast<unsigned>(count);
                }
                catch (const std::exception &)
                {
                    throw InputError("--shard '" + text + "': expected i/N with 0 <= i < N (e.g. 0/4)");
                }
                return shard;
            }

            /** Debian's libompl reports an empty version in the log's first line; put the one built against there. */
            std::string withOmplVersion(const std::string &log)
            {
                const std::string prefix = "OMPL version";
                const auto end = log.find('\n');
                if (log.compare(0, prefix.size(), prefix) != 0 || end == std::string::npos)
                    return "OMPL version " + omplVersion() + "\n" + log;
                return "OMPL version " + omplVersion() + log.substr(end);
            }

            /** The glider properties of one finished run. */
            void recordPlan(const PlannerRegistry &registry, const PlannerInputs &inputs,
                            const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
            {
                const Mission &mission = *inputs.mission;
                try
                {
                    const Plan plan = registry.at(planner->getName()).plan(*planner, inputs);
                    run[runProperty(RunColumn::Shots)] =
                        std::to_string(static_cast<long long>(plan.stats.get(PlanStat::Shots)));
                    if (plan.waypoints.size() < 2)
                    {
                        // Benchmark silences the planners' own messages during a run; a refusal (an estimate over
                        // benchmark.memory_limit_mb, say) must still reach the user.
                        if (!plan.failureReason.empty())
                            std::cerr << planner->getName() << ": " << plan.failureReason << "\n";
                        return;
                    }
                    std::ostringstream number;
                    number.precision(17);
                    number << plan.energy.total();
                    run[runProperty(RunColumn::Energy)] = number.str();
                    number.str("");
                    number << plan.duration();
                    run[runProperty(RunColumn::TravelTime)] = number.str();
                    run[runProperty(RunColumn::Inversions)] = std::to_string(plan.inversions());
                    // Checked in the scenario's own flow: a plan made in the frozen flow of a time-varying scenario
                    // fails here exactly when the vehicle would not fly it.
                    const PlanCheckReport report =
                        checkPlan(plan, *mission.flow, mission.glider, mission.energyModel(), mission.checkTarget());
                    run[runProperty(RunColumn::PlanConsistent)] = report.ok() ? "1" : "0";
                    number.str("");
                    number << report.goalDistance;
                    run[runProperty(RunColumn::GoalDistance)] = number.str();
                }
                catch (const std::exception &e)
                {
                    OMPL_ERROR("%s: could not record the plan: %s", planner->getName().c_str(), e.what());
                }
            }

            struct Options
            {
                std::string scenario;
                std::string out;
                std::string shard;
                std::optional<unsigned> runs;
                std::optional<double> timeLimit;
                bool verbose{false};
            };

            /** Run the planners of one setup kind on \a ss (a geometric or control SimpleSetup) and write its log. */
            template <typename SetupT>
            void runKind(SetupT &ss, SetupKind kind, const std::vector<std::string> &planners,
                         const PlannerInputs &inputs, const Options &options, const Shard &shard, unsigned runs,
                         const BenchmarkSpec &spec)
            {
                const Mission &mission = *inputs.mission;
                const PlannerRegistry &registry = PlannerRegistry::global();
                const auto si = ss.getSpaceInformation();
                // One query for every planner: any start attitude only when each of them chooses its first trim.
                bool anyStartAttitude = true;
                for (const auto &name : planners)
                    anyStartAttitude = anyStartAttitude && registry.at(name).anyStartAttitude;
                ss.getProblemDefinition() = inputs.problem->problemDefinition(si, anyStartAttitude);

                ompl::tools::Benchmark benchmark(ss, mission.name);
                benchmark.addExperimentParameter("scenario", "TEXT", mission.name);
                benchmark.addExperimentParameter("flow_type", "TEXT", mission.flow->typeName());
                benchmark.addExperimentParameter("objective", "TEXT", toString(mission.objective));
                benchmark.addExperimentParameter("setup_kind", "TEXT", toString(kind));
                benchmark.addExperimentParameter("ompl_version", "TEXT", omplVersion());
                benchmark.addExperimentParameter("shard", "TEXT",
                                                 std::to_string(shard.index) + "/" + std::to_string(shard.count));
                for (const auto &name : planners)
                    benchmark.addPlanner(registry.make(
                        name, si, inputs, name == mission.planner ? mission.params : std::vector<PlannerSetting>{}));
                // Each run starts without the shots of earlier runs, or later runs would be timed on cache hits.
                // Planners with their own seed (ours) get seed + global run index, so that run r is the same
                // whichever shard runs it; OMPL's stock planners draw from OMPL's RNG, seeded per shard.
                auto runIndex = std::make_shared<unsigned>(0);
                benchmark.setPlannerSwitchEvent([runIndex](const ompl::base::PlannerPtr &) { *runIndex = 0; });
                benchmark.setPreRunEvent(
                    [&inputs, &mission, runIndex, shard](const ompl::base::PlannerPtr &planner)
                    {
                        if (inputs.context().cache)
                            inputs.context().cache->clear();
                        seedPlanner(*planner, mission.seed + shard.index + shard.count * (*runIndex)++);
                    });
                benchmark.setPostRunEvent([&registry, &inputs](const ompl::base::PlannerPtr &planner,
                                                               ompl::tools::Benchmark::RunProperties &run)
                                          { recordPlan(registry, inputs, planner, run); });

                // OMPL's monitor stops a run that grows past the limit; the planners' own estimates refuse a graph
                // that could not fit before allocating it.
                setMemoryLimitMb(spec.memoryLimitMb);
                ompl::tools::Benchmark::Request request(options.timeLimit.value_or(spec.timeLimit), spec.memoryLimitMb,
                                                        runs);
                request.displayProgress = false;
                request.saveConsoleOutput = false;
                // The planners are compared on what they return; simplification would re-shoot stock paths only.
                request.simplify = false;
                benchmark.benchmark(request);

                std::string file = mission.name + "." + toString(kind);
                if (shard.count > 1)
                    file += ".shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
                const std::string path = (std::filesystem::path(options.out) / (file + ".log")).string();
                std::ostringstream log;
                if (!benchmark.saveResultsToStream(log))
                    throw InputError(path + ": the benchmark recorded no data");
                writeFileAtomically(path, withOmplVersion(log.str()));
                std::cout << path << ": " << planners.size() << " planner(s) x " << runs << " run(s)\n";
            }

            void run(const Options &options)
            {
                const PlannerRegistry &registry = PlannerRegistry::global();
                ScenarioLoadOptions load;
                load.checkPlannerName = [&registry](const std::string &name) { return registry.check(name); };
                const Scenario scenario = loadScenario(options.scenario, load);
                if (scenario.benchmark.planners.empty())
                    throw InputError(scenario.where("benchmark") + "no benchmark.planners to run");
                if (options.runs && *options.runs == 0)
                    throw InputError("--runs: must be at least 1");
                if (options.timeLimit && !(*options.timeLimit > 0.0))
                    throw InputError("--time-limit: must be > 0");
                const Shard shard = parseShard(options.shard);
                const unsigned runs = shard.runs(options.runs.value_or(scenario.benchmark.runs));
                if (runs == 0)
                {
                    std::cout << "shard " << options.shard << ": no runs fall to this shard\n";
                    return;
                }
                if (!options.verbose)
                    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
                // Before anything draws a random number; each shard draws its own sequence.
                seedProcessRng(scenario.planner.seed + shard.index);
                std::filesystem::create_directories(options.out);

                const Mission mission = makeMission(scenario);
                const PlannerInputs inputs = makePlannerInputs(mission);
                std::vector<std::string> geometric, control;
                for (const auto &name : scenario.benchmark.planners)
                    (registry.at(name).kind == SetupKind::Geometric ? geometric : control).push_back(name);
                if (!geometric.empty())
                {
                    ompl::geometric::SimpleSetup ss(inputs.problem->spaceInformation(SetupKind::Geometric));
                    runKind(ss, SetupKind::Geometric, geometric, inputs, options, shard, runs, scenario.benchmark);
                }
                if (!control.empty())
                {
                    auto si = std::static_pointer_cast<ompl::control::SpaceInformation>(
                        inputs.problem->spaceInformation(SetupKind::Control));
                    ompl::control::SimpleSetup ss(si);
                    runKind(ss, SetupKind::Control, control, inputs, options, shard, runs, scenario.benchmark);
                }
            }
        }  // namespace

        void addBenchmarkCommand(CLI::App &app)
        {
            auto options = std::make_shared<Options>();
            auto *sub =
                app.add_subcommand("benchmark",
                                   "run the scenario's benchmark block with ompl::tools::Benchmark and write OMPL logs "
                                   "(load them with ompl_benchmark_statistics)");
            sub->add_option("scenario", options->scenario, "scenario file (YAML or JSON) with a benchmark block")
                ->required();
            sub->add_option("--out", options->out, "directory for the .log files (one per setup kind)")->required();
            sub->add_option("--shard", options->shard,
                            "run only share i of N of the runs (0 <= i < N), e.g. $SLURM_ARRAY_TASK_ID/$N");
            sub->add_option("--runs", options->runs, "runs per planner instead of benchmark.runs");
            sub->add_option("--time-limit", options->timeLimit, "seconds per run instead of benchmark.time_limit_s");
            sub->add_flag("--verbose", options->verbose, "show OMPL's information and debug messages");
            sub->callback([options] { run(*options); });
        }
    }  // namespace glider
}  // namespace ompl
