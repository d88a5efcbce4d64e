#include "ompl_glider/app/PlannerRegistry.hpp"

#include <algorithm>
#include <mutex>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/config.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/RandomNumbers.h>
#include "ompl_glider/base/GliderControlSpace.hpp"
#include "ompl_glider/planners/HierarchicalRRT.hpp"
#include "ompl_glider/planners/PFTDSP.hpp"
#include "ompl_glider/planners/PlanSource.hpp"
#include "ompl_glider/steer/PlanBuilder.hpp"
#include "ompl_glider/planners/StockPlannerFixes.hpp"
#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"
#include "ompl_glider/planners/TrimFMT.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::string joined(const std::vector<std::string> &names)
            {
                std::string out;
                for (const auto &n : names)
                    out += (out.empty() ? "" : ", ") + n;
                return out;
            }

            /** The chain as a Plan built in \a flow, with the fields every extractor fills the same way. */
            Plan chainPlan(const PlannerInputs &inputs, const FlowFieldPtr &flow,
                           const std::vector<VehicleState> &nodes, const std::vector<PlanLeg> &legs, bool exact,
                           const std::string &name, std::size_t shots)
            {
                const TrimShooter &shooter = inputs.context().cache->shooter();
                const PlanBuilder builder(shooter.model(), shooter.energyModel(), flow, shooter.settings().integrator);
                Plan plan = builder.build(nodes, legs, inputs.context().cache->departureTime());
                plan.solved = exact;
                plan.approximate = !exact;
                plan.planner = name;
                plan.objective = inputs.mission->objective;
                plan.vehicle = inputs.mission->vehicle;
                plan.stats.set(PlanStat::Shots, static_cast<double>(shots));
                return plan;
            }

            Plan noPlan(const PlannerInputs &inputs, const std::string &name, std::size_t shots,
                        const std::string &reason)
            {
                Plan plan;
                plan.planner = name;
                plan.objective = inputs.mission->objective;
                plan.vehicle = inputs.mission->vehicle;
                plan.departureTime = inputs.mission->departureTime;
                plan.failureReason = reason;
                plan.stats.set(PlanStat::Shots, static_cast<double>(shots));
                return plan;
            }

            /** TrimFMT shoots in the forecast as it evolves; its frozen parameter plans in the context's flow, frozen
               at the departure (or at frozen_flow_time_s, which implies frozen). */
            ompl::base::PlannerPtr makeTrimFmt(const ompl::base::SpaceInformationPtr &si, const PlannerInputs &inputs)
            {
                const Mission &mission = *inputs.mission;
                const auto &shooter = inputs.context().cache->shooterPtr();
                std::shared_ptr<TrimFMT> planner;
                if (!mission.flow->isTimeVarying())
                    planner = std::make_shared<TrimFMT>(si, shooter, mission.departureTime);
                else
                {
                    auto forecast =
                        std::make_shared<const TrimShooter>(shooter->model(), shooter->energyModel(), mission.flow,
                                                            shooter->environment(), shooter->settings());
                    planner = std::make_shared<TrimFMT>(si, forecast, mission.departureTime,
                                                        mission.frozenFlowTime
                                                            ? frozenFlow(mission.flow, *mission.frozenFlowTime)
                                                            : inputs.planningFlow());
                    planner->setFrozen(mission.frozenFlowTime.has_value());
                }
                planner->setWarmStart(mission.warmStart);
                return planner;
            }

            /** The flow a time-optimal planner plans in: the true one, or the one a frozen-flow comparison asks. */
            FlowFieldPtr timeOptimalFlow(const Mission &mission)
            {
                return mission.frozenFlowTime ? frozenFlow(mission.flow, *mission.frozenFlowTime) : mission.flow;
            }

            /** PFTDSP or HierarchicalRRT (a FlowGraphPlanner), built alike. */
            template <typename Hierarchical>
            ompl::base::PlannerPtr makeHierarchical(const ompl::base::SpaceInformationPtr &si,
                                                    const PlannerInputs &inputs)
            {
                const Mission &mission = *inputs.mission;
                auto planner = std::make_shared<Hierarchical>(si, timeOptimalFlow(mission), mission.environment,
                                                              mission.flowGraphVehicle());
                planner->setDeparture(mission.departureTime);
                planner->setDepartureWindow(mission.departureWindow);
                // Its defaults are fitted to the limit (planner.params.time_limit_s overrides it).
                planner->setTimeLimit(mission.timeLimit);
                return planner;
            }

            ompl::base::PlannerPtr makeTimeExpanded(const ompl::base::SpaceInformationPtr &si,
                                                    const PlannerInputs &inputs)
            {
                const Mission &mission = *inputs.mission;
                if (mission.departureWindow)
                    throw InputError(mission.where("departure_window_s") +
                                     "TimeExpandedDijkstra plans one departure; a window needs PFTDSP or "
                                     "HierarchicalRRT");
                auto planner = std::make_shared<TimeExpandedDijkstra>(si, timeOptimalFlow(mission), mission.environment,
                                                                      mission.asvSpeed);
                planner->setDeparture(mission.departureTime);
                return planner;
            }

            PlannerRegistry::Entry stock(const std::string &name, SetupKind kind, PlannerFactory factory,
                                         const std::string &description)
            {
                PlannerRegistry::Entry entry;
                entry.name = name;
                entry.kind = kind;
                entry.factory = std::move(factory);
                entry.description = description;
                return entry;
            }

            /** Which of chooseTimeOptimalDefaults' choices a time-optimal planner takes. */
            enum class ScaleDefaults
            {
                Graph,
                GraphAndTree,
                Lattice
            };

            PlannerRegistry::Entry timeOptimal(const std::string &name, PlannerFactory factory,
                                               std::vector<VehicleKind> vehicles, ScaleDefaults defaults,
                                               const std::string &description)
            {
                PlannerRegistry::Entry entry = stock(name, SetupKind::Geometric, std::move(factory), description);
                entry.vehicles = std::move(vehicles);
                entry.objectives = {ObjectiveKind::Time};
                entry.anyStartAttitude = true;
                entry.scaleDefaults = [defaults](const TimeOptimalDefaults &chosen) {
                    return defaultParameters(chosen, defaults == ScaleDefaults::Lattice,
                                             defaults == ScaleDefaults::GraphAndTree);
                };
                return entry;
            }

            template <typename P>
            PlannerFactory plain()
            {
                return [](const ompl::base::SpaceInformationPtr &si, const PlannerInputs &)
                { return std::make_shared<P>(si); };
            }

            template <typename P>
            PlannerFactory plainControl()
            {
                return [](const ompl::base::SpaceInformationPtr &si, const PlannerInputs &)
                { return std::make_shared<P>(std::static_pointer_cast<ompl::control::SpaceInformation>(si)); };
            }
        }  // namespace

        std::string omplVersion()
        {
#ifdef OMPL_GLIDER_OMPL_VERSION
            return OMPL_GLIDER_OMPL_VERSION;
#else
            return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                   std::to_string(OMPL_PATCH_VERSION);
#endif
        }

        PlannerInputs makePlannerInputs(const Mission &mission)
        {
            return PlannerInputs{&mission, std::make_shared<const GliderProblem>(mission.query())};
        }

        void seedPlanner(ompl::base::Planner &planner, unsigned long seed)
        {
            if (planner.params().hasParam("seed"))
                planner.params().setParam("seed", std::to_string(seed));
        }

        void seedProcessRng(unsigned long seed)
        {
            // OMPL refuses seed 0, and complains of any seed after its first random number.
            static std::once_flag seeded;
            std::call_once(seeded,
                           [seed] { ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed)); });
        }

        Plan planFromGeometricPath(const ompl::base::Planner &planner, const PlannerInputs &inputs)
        {
            const std::size_t shots = inputs.context().cache->misses();
            const auto &pdef = planner.getProblemDefinition();
            if (!pdef || !pdef->hasSolution())
                return noPlan(inputs, planner.getName(), shots, "no solution path");
            const auto *path = dynamic_cast<const ompl::geometric::PathGeometric *>(pdef->getSolutionPath().get());
            if (!path || path->getStateCount() < 2)
                return noPlan(inputs, planner.getName(), shots, "no geometric path of two or more states");
            const GliderTrimStateSpace &space = *inputs.context().space;
            std::vector<VehicleState> nodes{space.toVehicleState(path->getState(0))};
            std::vector<PlanLeg> legs;
            for (std::size_t i = 1; i < path->getStateCount(); ++i)
            {
                const VehicleState next = space.toVehicleState(path->getState(i));
                if (ShotKey(nodes.back(), nodes.back()) == ShotKey(next, next))
                    continue;  // a repeated state is no edge
                const auto shot = inputs.context().cache->get(nodes.back(), next);
                if (!shot->feasible())
                    return noPlan(inputs, planner.getName(), shots,
                                  "edge " + std::to_string(legs.size()) + " is no feasible shot (" +
                                      toString(shot->status) + ")");
                legs.push_back({shot->trim, shot->duration});
                nodes.push_back(next);
            }
            return chainPlan(inputs, inputs.planningFlow(), nodes, legs, pdef->hasExactSolution(), planner.getName(),
                             shots);
        }

        Plan planFromControlPath(const ompl::base::Planner &planner, const PlannerInputs &inputs)
        {
            // The propagator records every propagation step in the cache instead of shooting.
            const std::size_t shots = inputs.context().cache->size();
            const auto &pdef = planner.getProblemDefinition();
            if (!pdef || !pdef->hasSolution())
                return noPlan(inputs, planner.getName(), shots, "no solution path");
            const auto *path = dynamic_cast<const ompl::control::PathControl *>(pdef->getSolutionPath().get());
            if (!path || path->getControlCount() == 0)
                return noPlan(inputs, planner.getName(), shots, "no control path");
            const GliderTrimStateSpace &space = *inputs.context().space;
            std::vector<VehicleState> nodes{space.toVehicleState(path->getState(0))};
            std::vector<PlanLeg> legs;
            for (std::size_t i = 0; i < path->getControlCount(); ++i)
            {
                legs.push_back({GliderControlSpace::toTrim(path->getControl(i)), path->getControlDuration(i)});
                nodes.push_back(space.toVehicleState(path->getState(i + 1)));
            }
            return chainPlan(inputs, inputs.planningFlow(), nodes, legs, pdef->hasExactSolution(), planner.getName(),
                             shots);
        }

        PlannerRegistry PlannerRegistry::withDefaults()
        {
            namespace og = ompl::geometric;
            namespace oc = ompl::control;
            PlannerRegistry registry;
            PlannerRegistry::Entry trimFmt = stock("TrimFMT", SetupKind::Geometric, makeTrimFmt,
                                                   "trim-based FMT* (thesis ch. 4), energy-optimal in a static flow");
            trimFmt.objectives = {ObjectiveKind::Energy};
            registry.add(std::move(trimFmt));
            const std::vector<VehicleKind> both{VehicleKind::Glider, VehicleKind::Asv};
            registry.add(timeOptimal("PFTDSP", makeHierarchical<PFTDSP>, both, ScaleDefaults::Graph,
                                     "PF-TDSP policy and branching synthesis (thesis ch. 5-6), time-optimal in a "
                                     "time-varying flow"));
            registry.add(timeOptimal("HierarchicalRRT", makeHierarchical<HierarchicalRRT>, both,
                                     ScaleDefaults::GraphAndTree,
                                     "the PF-TDSP policy with RRT synthesis (thesis 7.3): routes round obstacles on "
                                     "the discrete path"));
            registry.add(timeOptimal("TimeExpandedDijkstra", makeTimeExpanded, {VehicleKind::Asv},
                                     ScaleDefaults::Lattice,
                                     "the baseline: Dijkstra over a time-expanded lattice, one departure"));
            registry.add(stock(
                "ompl::geometric::RRTstar", SetupKind::Geometric,
                [](const ompl::base::SpaceInformationPtr &si, const PlannerInputs &inputs)
                {
                    auto planner = std::make_shared<og::RRTstar>(si);
                    // OMPL's default range (a fifth of the space's extent, attitude included) gives it few solved
                    // runs in a short budget; a tenth of the bounds' diagonal is a glide of a few cycles.
                    planner->setRange(0.1 * inputs.problem->boundsDiagonal());
                    return planner;
                },
                "OMPL RRT*, range a tenth of the bounds' diagonal"));
            registry.add(stock("ompl::geometric::PRMstar", SetupKind::Geometric, plain<og::PRMstar>(), "OMPL PRM*"));
            registry.add(stock("ompl::geometric::FMT", SetupKind::Geometric, plain<og::FMT>(), "OMPL FMT*"));
            registry.add(stock(
                "ompl::geometric::BITstar", SetupKind::Geometric,
                [](const ompl::base::SpaceInformationPtr &si, const PlannerInputs &)
                {
                    auto planner = std::make_shared<BenchmarkSafeBITstar>(si);
                    // OMPL 1.5.2 defaults to k-nearest (and then calls itself kBITstar); BIT* proper is r-disc.
                    planner->setUseKNearest(false);
                    return planner;
                },
                "OMPL BIT* (r-disc; progress: best cost only)"));
            registry.add(
                stock("ompl::control::SST", SetupKind::Control, plainControl<WitnessFreeingSST>(), "OMPL control SST"));
            registry.add(stock("ompl::control::RRT", SetupKind::Control, plainControl<oc::RRT>(), "OMPL control RRT"));
            registry.add(stock("ompl::control::KPIECE1", SetupKind::Control, plainControl<oc::KPIECE1>(),
                               "OMPL control KPIECE1"));
            return registry;
        }

        PlannerRegistry &PlannerRegistry::global()
        {
            static PlannerRegistry registry = withDefaults();
            return registry;
        }

        void PlannerRegistry::add(Entry entry)
        {
            if (entry.name.empty())
                throw InputError("planner registry: a planner needs a name");
            if (!entry.factory)
                throw InputError("planner registry: planner '" + entry.name + "' has no factory");
            if (entries_.count(entry.name) != 0)
                throw InputError("planner registry: planner '" + entry.name + "' is already registered");
            // Ours are a PlanSource; any other planner's Plan is read from its OMPL path.
            if (!entry.plan)
                entry.plan = [kind = entry.kind](const ompl::base::Planner &planner, const PlannerInputs &inputs)
                {
                    if (const auto *source = dynamic_cast<const PlanSource *>(&planner))
                    {
                        Plan plan = source->lastPlan();
                        plan.objective = inputs.mission->objective;
                        plan.vehicle = inputs.mission->vehicle;
                        return plan;
                    }
                    return kind == SetupKind::Geometric ? planFromGeometricPath(planner, inputs)
                                                        : planFromControlPath(planner, inputs);
                };
            if (!entry.refusal)
                entry.refusal = [](const ompl::base::Planner &planner)
                {
                    const auto *source = dynamic_cast<const PlanSource *>(&planner);
                    return source ? source->refusal() : std::string();
                };
            std::string name = entry.name;
            entries_.emplace(std::move(name), std::move(entry));
        }

        bool PlannerRegistry::contains(const std::string &name) const
        {
            return entries_.count(name) != 0;
        }

        std::string PlannerRegistry::check(const std::string &name) const
        {
            if (contains(name))
                return "";
            return "unknown planner '" + name + "' (known: " + joined(names()) + ")";
        }

        const PlannerRegistry::Entry &PlannerRegistry::at(const std::string &name) const
        {
            const auto it = entries_.find(name);
            if (it == entries_.end())
                throw InputError(check(name));
            return it->second;
        }

        std::vector<std::string> PlannerRegistry::names() const
        {
            std::vector<std::string> out;
            for (const auto &entry : entries_)
                out.push_back(entry.first);
            return out;
        }

        bool PlannerRegistry::Entry::plansFor(VehicleKind vehicle) const
        {
            return std::find(vehicles.begin(), vehicles.end(), vehicle) != vehicles.end();
        }

        bool PlannerRegistry::Entry::minimises(ObjectiveKind objective) const
        {
            return std::find(objectives.begin(), objectives.end(), objective) != objectives.end();
        }

        std::string PlannerRegistry::checkMission(const std::string &name, const Mission &mission) const
        {
            const Entry &entry = at(name);
            if (!entry.plansFor(mission.vehicle))
                return mission.where("vehicle.type") + name + " does not plan for vehicle type " +
                       toString(mission.vehicle);
            if (!entry.minimises(mission.objective))
                return mission.where("objective") + name + " does not minimise " + toString(mission.objective);
            return "";
        }

        ompl::base::PlannerPtr PlannerRegistry::make(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                                     const PlannerInputs &inputs,
                                                     const std::vector<PlannerSetting> &params) const
        {
            const Entry &entry = at(name);
            if (const std::string problem = checkMission(name, *inputs.mission); !problem.empty())
                throw InputError(problem);
            const bool control = dynamic_cast<const ompl::control::SpaceInformation *>(si.get()) != nullptr;
            if (control != (entry.kind == SetupKind::Control))
                throw InputError(inputs.mission->where("planner.name") + "planner '" + name + "' needs a " +
                                 toString(entry.kind) + " SpaceInformation");
            ompl::base::PlannerPtr planner = entry.factory(si, inputs);
            planner->setName(name);
            seedPlanner(*planner, inputs.mission->seed);
            applyParams(*planner, params);
            return planner;
        }

        ompl::base::PlannerAllocator PlannerRegistry::allocator(const std::string &name, const PlannerInputs &inputs,
                                                                const std::vector<PlannerSetting> &params) const
        {
            at(name);  // an unknown name fails now, not when the allocator is called
            return [this, name, inputs, params](const ompl::base::SpaceInformationPtr &si)
            { return make(name, si, inputs, params); };
        }

        ControlPlannerAllocator PlannerRegistry::controlAllocator(const std::string &name, const PlannerInputs &inputs,
                                                                  const std::vector<PlannerSetting> &params) const
        {
            at(name);
            return [this, name, inputs, params](const ompl::control::SpaceInformationPtr &si)
            { return make(name, si, inputs, params); };
        }

        void PlannerRegistry::applyParams(ompl::base::Planner &planner, const std::vector<PlannerSetting> &params)
        {
            for (const auto &[key, value, where] : params)
            {
                if (!planner.params().hasParam(key))
                {
                    std::vector<std::string> known;
                    planner.params().getParamNames(known);
                    throw InputError(where + "planner '" + planner.getName() + "' has no parameter '" + key +
                                     "' (known: " + joined(known) + ")");
                }
                bool ok = false;
                try
                {
                    ok = planner.params().setParam(key, value);
                }
                catch (const std::exception &e)
                {
                    throw InputError(where + "planner '" + planner.getName() + "' parameter '" + key +
                                     "': bad value '" + value + "': " + e.what());
                }
                if (!ok)
                    throw InputError(where + "planner '" + planner.getName() + "' parameter '" + key +
                                     "': bad value '" + value + "'");
            }
        }
    }  // namespace glider
}  // namespace ompl
