#ifndef OMPL_GLIDER_PLANNERS_PLANNER_REGISTRY_
#define OMPL_GLIDER_PLANNERS_PLANNER_REGISTRY_

#include <functional>
#include <map>
#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <string>
#include <vector>
#include "ompl_glider/base/GliderSetup.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        struct Scenario;

        /** \brief Which SpaceInformation a planner runs on. */
        enum class SetupKind
        {
            /** \brief ompl::base::SpaceInformation with GliderValidityChecker and TrimMotionValidator (edges are
                shots). */
            Geometric,
            /** \brief ompl::control::SpaceInformation with trims as controls, propagated by the glider ODE. */
            Control
        };

        /** \brief "geometric" or "control". */
        const char *toString(SetupKind kind);

        /** \brief What a planner factory sees besides its SpaceInformation: the scenario (the true flow, the
            departure, the goal) and the context every planner on it shares (state space, environment, one ShotCache).
            The scenario must outlive the planners made from it. */
        struct PlannerInputs
        {
            /** \brief The scenario (never null). */
            const Scenario *scenario{nullptr};
            /** \brief The flow the shot-based planners plan in: planningFlow(*scenario). */
            FlowFieldPtr planningFlow;
            /** \brief The shared context, built over planningFlow. */
            GliderContext context;
        };

        /** \brief Allocate a planner on a SpaceInformation of the entry's kind (a control SpaceInformation for
            SetupKind::Control). */
        using PlannerFactory =
            std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &, const PlannerInputs &)>;

        /** \brief The Plan of a planner's last solve() (solved false and no waypoints when it found none), with
            stats["shots"] the number of trajectories it integrated. */
        using PlanExtractor = std::function<Plan(const ompl::base::Planner &, const PlannerInputs &)>;

        /** \brief The control-side equivalent of ompl::base::PlannerAllocator. */
        using ControlPlannerAllocator =
            std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr &)>;

        /** \brief Build the shared context of a glider scenario: GliderTrimStateSpace over its bounds, a TrimShooter
            over planningFlow(scenario) with its change limits and a longest shot of max(1 h, a fifth of the bounds'
            diagonal at the glider's top horizontal speed), one ShotCache at its departure time. Throws InputError
            for an ASV scenario or one without bounds. */
        PlannerInputs makePlannerInputs(const Scenario &scenario);

        /** \brief The SpaceInformation of a kind on the shared context: makeGeometricSpaceInformation, or
            makeControlSpaceInformation with a propagation step of 1/50 of the bounds' diagonal at the glider's top
            speed (so that a control path has tens of steps on any scenario scale), held 1 to 30 steps. */
        ompl::base::SpaceInformationPtr makeSpaceInformation(SetupKind kind, const PlannerInputs &inputs);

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
                /** \brief Its Plan after a run (default: planFromGeometricPath / planFromControlPath by kind). */
                PlanExtractor plan;
                /** \brief One line for listings. */
                std::string description;
            };

            /** \brief An empty registry. */
            PlannerRegistry() = default;

            /** \brief A registry with ours (TrimFMT, PFTDSP; HierarchicalRRT by name, whose make() throws since it
                is ASV-only and the registry's setups are the glider's) and OMPL's stock planners
               (ompl::geometric::RRTstar, PRMstar, FMT, BITstar; ompl::control::SST, RRT, KPIECE1). */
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

            /** \brief Make planner \a name on \a si (of the entry's kind), named \a name, and set \a params through
                its ParamSet. Throws InputError for an unknown planner, a SpaceInformation of the wrong kind, an
                unknown parameter (listing the known ones) or a bad value; \a where prefixes the messages. */
            ompl::base::PlannerPtr make(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                        const PlannerInputs &inputs,
                                        const std::map<std::string, std::string> &params = {},
                                        const std::string &where = "") const;

            /** \brief make() as an ompl::base::PlannerAllocator (for ompl::tools::Benchmark::addPlannerAllocator or
                SimpleSetup::setPlannerAllocator). \a inputs is copied; the registry must outlive the allocator. */
            ompl::base::PlannerAllocator allocator(const std::string &name, const PlannerInputs &inputs,
                                                   const std::map<std::string, std::string> &params = {}) const;

            /** \brief The same for a control-based planner. */
            ControlPlannerAllocator controlAllocator(const std::string &name, const PlannerInputs &inputs,
                                                     const std::map<std::string, std::string> &params = {}) const;

            /** \brief Set \a params on \a planner through params().setParam(); throws InputError naming the planner
                and the parameter (with the known names when it has none such), prefixed by \a where. */
            static void applyParams(ompl::base::Planner &planner, const std::map<std::string, std::string> &params,
                                    const std::string &where = "");

        private:
            std::map<std::string, Entry> entries_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
