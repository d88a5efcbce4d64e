#ifndef OMPL_GLIDER_PLANNERS_PFTDSP_
#define OMPL_GLIDER_PLANNERS_PFTDSP_

#include "ompl_glider/planners/FlowGraphPlanner.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief PF-TDSP planning (thesis ch. 5-6): FlowGraphPlanner's pipeline (state-line grid or PRM* roadmap,
            the exact optimal travel-time policy for every departure, plan assembly) with branching synthesis
            (synthesiseBranching), which keeps to the discrete policy. Time-optimal; a static flow gives one-piece
            profiles. Besides the pipeline's parameters it declares the synthesis's: branches, synthesis (policy or
            schedule), heuristic_weight, max_expansions and max_stage_duration_s. */
        class PFTDSP : public FlowGraphPlanner
        {
        public:
            /** \brief Build for a space, a flow, an environment (may be null) and the vehicle with its controls. */
            PFTDSP(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow, EnvironmentPtr environment,
                   const FlowGraphVehicle &vehicle);
            ~PFTDSP() override;

        protected:
            /** \brief Branching synthesis with branchingSettings(). */
            SynthesisResult synthesise(const FlowGraph &graph, const DiscreteSolution &discrete,
                                       const StopRequest &stop) override;
        };
    }  // namespace glider
}  // namespace ompl

#endif
