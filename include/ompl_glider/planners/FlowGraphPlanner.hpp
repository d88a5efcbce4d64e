#ifndef OMPL_GLIDER_PLANNERS_FLOW_GRAPH_PLANNER_
#define OMPL_GLIDER_PLANNERS_FLOW_GRAPH_PLANNER_

#include <ompl/base/Planner.h>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include "ompl_glider/planners/PlanSource.hpp"
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/tdsp/BranchingSynthesis.hpp"
#include "ompl_glider/tdsp/FlowGraph.hpp"
#include "ompl_glider/tdsp/Synthesis.hpp"
#include "ompl_glider/tdsp/TimeOptimalDefaults.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The pipeline the hierarchical time-optimal planners share (thesis ch. 5-7): build a time-dependent
            graph over the flow (state-line grid or PRM* roadmap), solve the exact optimal travel-time policy for
            every departure, let the derived planner's synthesis turn it into an executable path, and assemble the
            plan. Works on a GliderTrimStateSpace (glider, sawtooth between the depth limits) or on a
            RealVectorStateSpace of dimension 2 or 3 (ASV, x y [z]); the problem's goal must be a GoalRegion whose
            samples give the goal position, its threshold the tolerance. It declares the graph's, the vehicle's
            controls', the departure's and the threads' parameters; the settings that depend on the problem's size
            (horizon_s, partitions, cells, max_edge_duration_s, shot_tolerance_m) start at 0 or "auto" and are then
            chosen from the scenario's scales by chooseTimeOptimalDefaults and, given the time limit (time_limit_s),
           fitted to it from the measured cost of the build's tasks; the plan's stats record what was used. A failure
           anywhere in the pipeline (a worker thread's included) is returned as the plan's failure reason, never thrown.
         */
        class FlowGraphPlanner : public ompl::base::Planner, public PlanSource
        {
        public:
            ~FlowGraphPlanner() override;

            /** \brief Build, solve, synthesise; honours \a ptc in each phase. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            /** \brief Forget the graph and the plan. */
            void clear() override;
            /** \brief The graph's nodes as vertices and its edges (weighted by their first piece). */
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief The last plan (empty before solve()). */
            const Plan &plan() const { return plan_; }
            /** \brief The last plan under the planner's name, its shots the graph's and the synthesis's
                integrations. */
            Plan lastPlan() const override;
            /** \brief The last graph (null before solve()). */
            const std::shared_ptr<const FlowGraph> &graph() const { return graph_; }
            /** \brief The last discrete solution. */
            const DiscreteSolution &discrete() const { return discrete_; }

            /** \brief Graph builder settings (the declared parameters write into them); its seed is the planner's. */
            FlowGraphSettings &graphSettings() { return graphSettings_; }
            /** \brief Settings of the branching synthesis: PFTDSP's synthesis, and HierarchicalRRT's competitor
                (threads and max_edge_duration_s write into them for both). */
            SynthesisSettings &branchingSettings() { return branching_; }
            /** \brief Departure time t0 (s). */
            void setDeparture(double t) { departure_ = t; }
            /** \brief Departure time t0 (s). */
            double getDeparture() const { return departure_; }
            /** \brief Departure window [earliest, latest] (s): plan for the policy's best departure in it. */
            void setDepartureWindow(const std::optional<std::pair<double, double>> &window) { window_ = window; }
            /** \brief The time limit solve()'s termination condition stands for (s), which OMPL's condition does not
                tell; 0 (default) = unknown. When known, the graph's partitions and cells that are left to the defaults
                are fitted so that the build ends within buildFraction() of it (see solve()). */
            void setTimeLimit(double seconds) { timeLimit_ = seconds; }
            /** \brief The time limit the build is fitted to (s); 0 = unknown. */
            double getTimeLimit() const { return timeLimit_; }
            /** \brief The share of the time limit the graph's build may take (the rest is the policy's, the
                synthesis's and the plan's). */
            double buildFraction() const { return buildFraction_; }
            /** \brief If true a glider reaches the goal at any depth (also when the goal is a GliderGoal that says
                so). */
            void setGoalAnyDepth(bool anyDepth) { goalAnyDepth_ = anyDepth; }

        protected:
            /** \brief Declare the synthesis's "branches" (N, at least 1) and "synthesis" (policy or schedule)
                parameters, writing into \a branches and \a mode, which must outlive the planner's parameters. */
            void declareSynthesisParams(int &branches, SynthesisMode &mode);

            /** \brief Which graphs a synthesis can work on. */
            enum class Graphs
            {
                /** \brief The state-line grid or the PRM* roadmap (parameters samples, radius and beta). */
                GridOrRoadmap,
                /** \brief Only the state-line grid. */
                GridOnly
            };

            /** \brief Build for a space, a flow (throws InputError if null), an environment (may be null) and the
                vehicle with its controls, under \a name, for a synthesis that works on \a graphs. */
            FlowGraphPlanner(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow, EnvironmentPtr environment,
                             const FlowGraphVehicle &vehicle, const std::string &name, Graphs graphs);

            /** \brief The continuous-path synthesis over the solved graph. It must poll \a stop and, cut short,
                report the path as not reaching the goal. */
            virtual SynthesisResult synthesise(const FlowGraph &graph, const DiscreteSolution &discrete,
                                               const StopRequest &stop) = 0;

            /** \brief The environment the graph's edges are checked against (the planner's by default). */
            virtual EnvironmentPtr graphEnvironment() const { return environment_; }

            /** \brief The environment the planner was given (may be null). */
            const EnvironmentPtr &environment() const { return environment_; }

        private:
            /** \brief Declare the parameters of the graph's kind and shape, and the vehicle's headings, glide angles
             * and depth band. */
            void declareShapeParams();
            /** \brief Declare the parameters of the roadmap, time resolution, edge integration and shooting of the
             * graph's build. */
            void declareBuildParams();
            /** \brief Declare the parameters of threads, seed, time limit, departure and goal rule of a solve. */
            void declareRunParams();
            /** Choose the defaults, build, solve and synthesise for \a problem; may throw (solve() turns any exception
                into the plan's failure reason). */
            ompl::base::PlannerStatus solveProblem(const FlowGraphProblem &problem,
                                                   const ompl::base::PlannerTerminationCondition &ptc,
                                                   std::chrono::steady_clock::time_point begin);

            FlowFieldPtr flow_;
            EnvironmentPtr environment_;
            FlowGraphVehicle vehicle_;
            Graphs graphs_;
            FlowGraphSettings graphSettings_;
            SynthesisSettings branching_;
            double departure_{0.0};
            std::optional<std::pair<double, double>> window_;
            bool goalAnyDepth_{false};
            /** Fit what is left to the defaults (partitions if \a partitionsFree, cells if \a cellsFree, the
                headings unless set) in \a settings and \a problem to the time limit: time a sample of the build's
                tasks, then coarsen the partitions to their floor, the headings to 24 and the cells, in that order,
                until the build's expected time fits. Returns the choice and its reason in words. */
            std::string fitToTimeLimit(FlowGraphProblem &problem, FlowGraphSettings &settings,
                                       TimeOptimalDefaults &defaults, bool partitionsFree, bool cellsFree,
                                       std::chrono::steady_clock::time_point begin, const StopRequest &stop);

            double timeLimit_{0.0};
            bool headingsSet_{false};
            double buildFraction_{0.4};
            /** Measured by the last fit (0 when none ran). */
            double partitionSeconds_{0.0};
            /** Parameter shortcut: try shortcutToGoal on the synthesised path. */
            bool shortcut_{true};
            std::shared_ptr<const FlowGraph> graph_;
            DiscreteSolution discrete_;
            Plan plan_;
        };

    }  // namespace glider
}  // namespace ompl

#endif
