#ifndef OMPL_GLIDER_PLANNERS_HIERARCHICAL_RRT_
#define OMPL_GLIDER_PLANNERS_HIERARCHICAL_RRT_

#include <ompl/base/Planner.h>
#include <memory>
#include "ompl_glider/planners/PFTDSP.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Settings of RRT synthesis along a discrete solution (thesis 7.3). */
        struct RrtSynthesisSettings
        {
            /** \brief N: trajectories kept after each stage, those arriving closest to the schedule T_Lambda_k. */
            int branches{8};
            /** \brief M: samples drawn per stage. */
            int samplesPerStage{500};
            /** \brief Longest time (s) one constant-heading edge of the tree is held. */
            double maxEdgeDuration{4.0};
            /** \brief Probability that a sample lies on the stage's target (the next state line, or the goal). */
            double goalBias{0.25};
            /** \brief Seed of the stage samplers (each stage seeds its own from it, so results are reproducible). */
            unsigned long seed{1};
        };

        /** \brief RRT synthesis on a state-line grid: for every stage k the N branches on l_sk root a forest that
            grows inside the union of the regions adjoining l_sk and l_sk+1 by constant-heading edges of bounded
            duration integrated through the (time-varying) flow, each edge checked against the environment; the N
            arrivals on l_sk+1 closest to the schedule go on, and the fastest branch reaching the goal wins. Edges are
            checked against \a environment (may be null), which need not be the one the graph was built with. ASV
            only (heading control); the graph must be a grid. */
        SynthesisResult synthesiseRrt(const FlowGraph &graph, const DiscreteSolution &discrete,
                                      const RrtSynthesisSettings &settings, const EnvironmentPtr &environment,
                                      const StopRequest &stop = StopRequest());

        /** \brief Hierarchical planning with RRT synthesis (thesis 7.3): the PF-TDSP state-line graph and schedule
            of PFTDSP, with each stage's continuous path grown by an RRT instead of branching, so that it can route
            around obstacles that block the discrete path (Fig. 7.5b). By default the graph ignores the
            environment's obstacles, as in the thesis, where the discrete solution is the obstacle-free one; the
            synthesis always avoids them. Works on a RealVectorStateSpace of dimension 2 or 3 (ASV). */
        class HierarchicalRRT : public ompl::base::Planner
        {
        public:
            /** \brief Build for an ASV space, a flow, an environment (may be null) and the vehicle. */
            HierarchicalRRT(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow, EnvironmentPtr environment,
                            const FlowGraphVehicle &vehicle);
            ~HierarchicalRRT() override;

            /** \brief Build the graph, solve its policy, synthesise by RRT; honours \a ptc in each phase. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            /** \brief Forget the graph and the plan. */
            void clear() override;

            /** \brief The last plan (empty before solve()). */
            const Plan &plan() const { return plan_; }
            /** \brief The last graph (null before solve()). */
            const std::shared_ptr<const FlowGraph> &graph() const { return graph_; }
            /** \brief The last discrete solution. */
            const DiscreteSolution &discrete() const { return discrete_; }
            /** \brief Graph builder settings (kind is always "grid"). */
            FlowGraphSettings &graphSettings() { return graphSettings_; }
            /** \brief RRT synthesis settings. */
            RrtSynthesisSettings &synthesisSettings() { return synthesisSettings_; }
            /** \brief Departure time t0 (s). */
            void setDeparture(double t) { departure_ = t; }
            /** \brief If true the graph's edges are checked against the environment too (default false). */
            void setObstaclesInGraph(bool inGraph) { obstaclesInGraph_ = inGraph; }

        private:
            FlowFieldPtr flow_;
            EnvironmentPtr environment_;
            FlowGraphVehicle vehicle_;
            FlowGraphSettings graphSettings_;
            RrtSynthesisSettings synthesisSettings_;
            double departure_{0.0};
            bool obstaclesInGraph_{false};
            std::shared_ptr<const FlowGraph> graph_;
            DiscreteSolution discrete_;
            Plan plan_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
