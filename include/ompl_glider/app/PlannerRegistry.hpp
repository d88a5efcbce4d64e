#ifndef OMPL_GLIDER_APP_PLANNER_REGISTRY_
#define OMPL_GLIDER_APP_PLANNER_REGISTRY_

#include <functional>
#include <map>
#include <memory>
#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <string>
#include <utility>
#include <vector>
#include "ompl_glider/app/Mission.hpp"
#include "ompl_glider/base/GliderProblem.hpp"
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/tdsp/TimeOptimalDefaults.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief What a planner factory sees besides its SpaceInformation: the mission (the true flow, the
            departure, the goal) and its OMPL problem, whose context (state space, environment, one ShotCache) every
            planner on it shares. The mission must outlive the planners made from it. */
        struct PlannerInputs
        {
            /** \brief The mission (never null). */
            const Mission *mission{nullptr};
            /** \brief The mission's OMPL problem over its planning flow (never null). */
            std::shared_ptr<const GliderProblem> problem;
            /** \brief The flow the shot-based planners plan in: planningFlow(*mission). */
            const FlowFieldPtr &planningFlow() const { return problem->query().flow; }
            /** \brief The shared context (a glider mission's; an ASV mission has no state space). */
            const GliderContext &context() const { return problem->context(); }
        };

        /** \brief The inputs of \a mission's planners: its GliderProblem, built once from Mission::query(). */
        PlannerInputs makePlannerInputs(const Mission &mission);

        /** \brief Allocate a planner on a SpaceInformation of the entry's kind (a control SpaceInformation for
            SetupKind::Control). */
        using PlannerFactory =
            std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &, const PlannerInputs &)>;

        /** \brief The Plan of a planner's last solve() (solved false and no waypoints when it found none), with
            stats PlanStat::Shots the number of trajectories it integrated. */
        using PlanExtractor = std::function<Plan(const ompl::base::Planner &, const PlannerInputs &)>;

        /** \brief The control-side equivalent of ompl::base::PlannerAllocator. */
        using ControlPlannerAllocator =
            std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr &)>;

        /** \brief Seed \a planner through its "seed" parameter, when it declares one (ours do). */
        void seedPlanner(ompl::base::Planner &planner, unsigned long seed);

        /** \brief Seed OMPL's process-wide RNG, which OMPL's stock planners draw from, once per process and before
            anything draws from it: the first call wins, later ones are ignored (OMPL takes no seed after its first
            random number). */
        void seedProcessRng(unsigned long seed);

        /** \brief The OMPL version built against, "MAJOR.MINOR.PATCH" (Debian's ompl::OMPL_VERSION is empty). */
        std::string omplVersion();

        /** \brief The Plan of a geometric path whose edges are shots of the shared cache (PlanBuilder over the
            cached trims and durations); shots = the cache's misses. */
        Plan planFromGeometricPath(const ompl::base::Planner &planner, const PlannerInputs &inputs);

        /** \brief The Plan of a control path: each control a trim held for its duration; shots = the shots the
            propagator recorded in the cache (one per propagation step). */
        Plan planFromControlPath(const ompl::base::Planner &planner, const PlannerInputs &inputs);

        /** \brief Planner names -> allocators, for our planners and OMPL's stock ones alike, so that plan and
            benchmark set every planner up on the same scenario the same way. Downstream code adds its own planners
            with add(). */
        class PlannerRegistry
        {
        public:
            /** \brief One registered planner. */
            struct Entry
            {
                /** \brief Registry name, e.g. "TrimFMT" or "ompl::geometric::RRTstar"; also the planner's name in
                    benchmark logs. */
                std::string name;
                /** \brief The SpaceInformation it needs. */
                SetupKind kind{SetupKind::Geometric};
                /** \brief Makes the planner with the registry's default settings. */
                PlannerFactory factory;
                /** \brief Its Plan after a run (default: a PlanSource's lastPlan(), else planFromGeometricPath /
                    planFromControlPath by kind). */
                PlanExtractor plan;
                /** \brief One line for listings. */
                std::string description;
                /** \brief The vehicles it plans for. */
                std::vector<VehicleKind> vehicles{VehicleKind::Glider};
                /** \brief The objectives it minimises. */
                std::vector<ObjectiveKind> objectives{ObjectiveKind::Energy, ObjectiveKind::Time};
                /** \brief True if it chooses the first trim itself, so that any start attitude will do (see
                    makeProblemDefinition). */
                bool anyStartAttitude{false};
                /** \brief After a solve, the planner's refusal of the problem (a bad input, e.g. a graph over the
                    memory limit) or "" (default: a PlanSource's refusal(), else none). */
                std::function<std::string(const ompl::base::Planner &)> refusal;
                /** \brief For planners whose size-dependent settings default to values chosen from the scenario's
                    scales (chooseTimeOptimalDefaults): those settings as (parameter, value) pairs, for the summary;
                    unset for the others. */
                std::function<std::vector<std::pair<std::string, std::string>>(const TimeOptimalDefaults &)>
                    scaleDefaults;

                /** \brief True if it plans for \a vehicle. */
                bool plansFor(VehicleKind vehicle) const;
                /** \brief True if it minimises \a objective. */
                bool minimises(ObjectiveKind objective) const;
            };

            /** \brief An empty registry. */
            PlannerRegistry() = default;

            /** \brief A registry with ours (TrimFMT; PFTDSP, HierarchicalRRT and TimeExpandedDijkstra, time-optimal)
                and OMPL's stock planners (ompl::geometric::RRTstar, PRMstar, FMT, BITstar; ompl::control::SST, RRT,
                KPIECE1) for gliders. */
            static PlannerRegistry withDefaults();

            /** \brief The process-wide registry (withDefaults() on first use) that the ompl_glider commands use;
                add to it to make a planner available to them. Not thread-safe while being modified. */
            static PlannerRegistry &global();

            /** \brief Register a planner. Throws InputError for an empty name, a missing factory or a name already
                taken. An empty plan extractor gets the default of its kind. */
            void add(Entry entry);

            /** \brief True if \a name is registered. */
            bool contains(const std::string &name) const;
            /** \brief The entry of \a name; throws InputError "unknown planner 'X' (known: ...)". */
            const Entry &at(const std::string &name) const;
            /** \brief "" if \a name is registered, else "unknown planner 'X' (known: A, B, ...)" (for
                ScenarioLoadOptions::checkPlannerName). */
            std::string check(const std::string &name) const;
            /** \brief Registered names, sorted. */
            std::vector<std::string> names() const;
            /** \brief "" if planner \a name plans \a mission's vehicle and objective, else the problem prefixed by
                the mission's planner.name key. Throws InputError for an unknown name. */
            std::string checkMission(const std::string &name, const Mission &mission) const;

            /** \brief Make planner \a name on \a si (of the entry's kind), named \a name, seeded with the
                mission's seed, and set \a params through its ParamSet. Throws InputError for an unknown planner, a
                SpaceInformation of the wrong kind, an unknown parameter (listing the known ones) or a bad value, each
                message prefixed by the setting's where. */
            ompl::base::PlannerPtr make(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                        const PlannerInputs &inputs,
                                        const std::vector<PlannerSetting> &params = {}) const;

            /** \brief make() as an ompl::base::PlannerAllocator (for ompl::tools::Benchmark::addPlannerAllocator or
                SimpleSetup::setPlannerAllocator). \a inputs is copied; the registry must outlive the allocator. */
            ompl::base::PlannerAllocator allocator(const std::string &name, const PlannerInputs &inputs,
                                                   const std::vector<PlannerSetting> &params = {}) const;

            /** \brief The same for a control-based planner. */
            ControlPlannerAllocator controlAllocator(const std::string &name, const PlannerInputs &inputs,
                                                     const std::vector<PlannerSetting> &params = {}) const;

            /** \brief Set \a params on \a planner through params().setParam(); throws InputError naming the planner
                and the parameter (with the known names when it has none such), prefixed by the setting's where. */
            static void applyParams(ompl::base::Planner &planner, const std::vector<PlannerSetting> &params);

        private:
            std::map<std::string, Entry> entries_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
