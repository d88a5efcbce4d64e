#ifndef OMPL_GLIDER_PLANNERS_HIERARCHICAL_RRT_
#define OMPL_GLIDER_PLANNERS_HIERARCHICAL_RRT_

#include "ompl_glider/planners/FlowGraphPlanner.hpp"
#include "ompl_glider/tdsp/RrtSynthesis.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Hierarchical planning with RRT synthesis (thesis 7.3): FlowGraphPlanner's pipeline (state-line
            graph, policy, departure window, plan assembly and stats) with each stage's continuous path grown by an RRT
            instead of branching, so that it can route around obstacles that block the discrete path (Fig. 7.5b).
            By default the graph ignores the environment's obstacles, as in the thesis, where the discrete solution
            is the obstacle-free one; the synthesis always avoids them. By default (compete_with_branching) PFTDSP's
            branching synthesis runs as well and its path is kept instead when it reaches the goal sooner and avoids
            the environment (stats branching_won, rrt_reached), so that a stage the tree cannot cross (a current
            stronger than the vehicle) does not fail the plan; it does not run where the graph leaves out the
            environment's islands or zones (obstacles_in_graph false), since its path would cross them. Works for an ASV
           on a RealVectorStateSpace of dimension 2 or 3 and for a glider on a GliderTrimStateSpace. */
        class HierarchicalRRT : public FlowGraphPlanner
        {
        public:
            /** \brief Build for a space, a flow, an environment (may be null) and the vehicle. */
            HierarchicalRRT(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow, EnvironmentPtr environment,
                            const FlowGraphVehicle &vehicle);
            ~HierarchicalRRT() override;

            /** \brief RRT synthesis settings; their seed is replaced by the planner's (graphSettings().seed, the
                seed parameter), which seeds graph and tree alike. */
            RrtSynthesisSettings &rrtSettings() { return rrtSettings_; }
            /** \brief If true the graph's edges are checked against the environment too (default false). */
            void setObstaclesInGraph(bool inGraph) { obstaclesInGraph_ = inGraph; }

        protected:
            /** \brief RRT synthesis along the solved graph, competing with branching (compete_with_branching). */
            SynthesisResult synthesise(const FlowGraph &graph, const DiscreteSolution &discrete,
                                       const StopRequest &stop) override;
            /** \brief The environment when obstacles are in the graph, else none. */
            EnvironmentPtr graphEnvironment() const override;

        private:
            RrtSynthesisSettings rrtSettings_;
            bool obstaclesInGraph_{false};
            /** When true (parameter compete_with_branching, default) the policy's branching synthesis runs too
                (unless the graph leaves out islands or zones) and its path wins if it is faster and avoids the
                synthesis environment. */
            bool competeWithBranching_{true};
        };
    }  // namespace glider
}  // namespace ompl

#endif
