#ifndef OMPL_GLIDER_TDSP_RRT_SYNTHESIS_
#define OMPL_GLIDER_TDSP_RRT_SYNTHESIS_

#include <string>
#include "ompl_glider/tdsp/Synthesis.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Settings of RRT synthesis along a discrete solution (thesis 7.3). */
        struct RrtSynthesisSettings
        {
            /** \brief N: trajectories kept after each stage, those ranked best (see mode). 16 keeps still-water and
                uniform-current plans within 3% of Zermelo's optimum (8 gave up to 3.1%; the thesis's 7.3 uses 8). */
            int branches{16};
            /** \brief M: samples drawn per stage. */
            int samplesPerStage{500};
            /** \brief Longest time (s) one constant-control edge of the tree is held; 0 (default) = two crossings
                of the grid's smaller cell side at the vehicle's speed (a stage spans two cells), so the tree's reach
                scales with the domain. */
            double maxEdgeDuration{0.0};
            /** \brief Probability that a sample lies on the stage's target (the next state line, or the goal). */
            double goalBias{0.25};
            /** \brief Seed of the stage samplers (each stage seeds its own from it, so results are reproducible). */
            unsigned long seed{1};
            /** \brief "policy" (default): each kept branch's next state line is the solved policy's move from where
                and when it actually crossed, and arrivals are ranked by their predicted arrival t' + T_s'(t'), so a
                branch that falls behind the schedule is routed as the policy would route it (a late branch skips a
                loop it no longer needs). "schedule": the thesis's 7.3 exactly: follow Lambda stage by stage and keep
                the N arrivals closest to the schedule T_Lambda_k. */
            SynthesisMode mode{SynthesisMode::Policy};
            /** \brief Headings tried per extension besides the one steered at the sample (evenly spaced from it);
                the one ending closest to the sample is kept. Steering alone fails where the current is stronger
                than the vehicle. */
            int extendHeadings{8};
            /** \brief Absolute and relative tolerance of the tree edges' integration, tighter than the graph's:
                the plan is executed open loop, and a saddle of the flow can amplify a micrometre of integration
                error ten-thousandfold before the goal. */
            double integratorTolerance{1e-9};
        };

        /** \brief RRT synthesis on a state-line grid: each stage's kept branches, on one state line, root a forest
            that grows inside the union of the regions adjoining that line and the next one by constant-control
            edges of bounded duration (a heading for an ASV; a heading and |gamma| for a glider, sawing between its
            depth limits in 3-D) integrated through the (time-varying) flow, each edge checked against
            \a environment (may be null; it need not be the one the graph was built with). The N best arrivals go
            on (see RrtSynthesisSettings::mode); the goal is reached by an edge into its region or by a final shot,
            and the fastest branch reaching it wins. The graph must be a grid. */
        SynthesisResult synthesiseRrt(const FlowGraph &graph, const DiscreteSolution &discrete,
                                      const RrtSynthesisSettings &settings, const EnvironmentPtr &environment,
                                      const StopRequest &stop = StopRequest());

    }  // namespace glider
}  // namespace ompl

#endif
