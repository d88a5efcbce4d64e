#ifndef OMPL_GLIDER_TDSP_BRANCHING_SYNTHESIS_
#define OMPL_GLIDER_TDSP_BRANCHING_SYNTHESIS_

#include <cstddef>
#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/tdsp/Synthesis.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Settings of branching synthesis (thesis 6.1.2). */
        struct SynthesisSettings
        {
            /** \brief N: trajectories kept after each stage ("schedule"), or stretches per state line ("policy"). */
            int branches{8};
            /** \brief "policy" (default): best-first over branches, each crossing of any state line s' at t' ranked
                by its predicted arrival t' + T_s'(t') from the solved travel-time functions, so every branch follows
                the optimal policy from where it actually is (loops included); a crossing is dropped when another
                crossed the same one of N stretches of that line earlier in the same time partition. "schedule":
                the thesis's 6.1.2 exactly: follow Lambda line by line, keeping the N arrivals closest to the
                schedule T_Lambda_k. */
            SynthesisMode mode{SynthesisMode::Policy};
            /** \brief w >= 1 in the policy search's ranking t' + w T_s'(t'): the discrete travel times measure from
                line midpoints and are optimistic, so w slightly above 1 trades a little optimality for far fewer
                expansions. */
            double heuristicWeight{1.0};
            /** \brief Branches the policy search may expand before it gives up; 0 (default) sizes the search from
                the graph (policyExpansionLimit) and, should that run out, finishes in schedule mode, so that a
                solved graph gives a continuous plan. */
            std::size_t maxExpansions{0};
            /** \brief Longest time (s) one control is held in a stage; 0 (default) = the graph's longest edge. */
            double maxStageDuration{0.0};
            /** \brief Worker threads (0 = all cores); the result does not depend on it. */
            unsigned threads{0};
        };

        /** \brief The policy search's expansion limit when \a settings leave it at 0: four per (node, partition)
            of \a graph (an expansion costs what a build task does), at least 2,000 and at most 400,000. */
        std::size_t policyExpansionLimit(const FlowGraph &graph, const SynthesisSettings &settings);

        /** \brief Branching synthesis (thesis 6.1.2) in the mode of \a settings: "policy" (default) expands branches
            best first by predicted arrival t' + T_s'(t') over crossings of any state line (roadmap: shots along every
            out-edge at the actual time); "schedule" follows Lambda line by line keeping the N arrivals closest to the
            schedule (roadmap: shots along Lambda). Either way the goal is reached by a final shot when the last
            crossing is not already within its tolerance, and the fastest complete branch wins. In policy mode
            the search starts from \a known, a path that reaches the goal from this departure, when one is given,
            instead of the schedule's path. */
        SynthesisResult synthesiseBranching(const FlowGraph &graph, const DiscreteSolution &discrete,
                                            const SynthesisSettings &settings, const StopRequest &stop = StopRequest(),
                                            const std::optional<SynthesisBranch> &known = std::nullopt);

        /** \brief An ASV's path \a path (from the start) flown again from the start at \a departure: every leg's
            heading held for the leg's duration, checked against the graph's bounds and environment, then finished at
           the goal as a synthesis is (within tolerance, or one more shot). Nothing for a glider, or when the replay
           leaves the domain or the forecast, hits an obstacle or cannot finish. Counts its integrations in \a
            integrations. */
        std::optional<SynthesisBranch> replayAt(const FlowGraph &graph, const SynthesisBranch &path, double departure,
                                                std::size_t &integrations);

        /** \brief One departure of synthesiseDepartures(): the discrete solution and the synthesis. */
        struct DepartureSynthesis
        {
            /** \brief The policy followed from the start at this departure. */
            DiscreteSolution discrete;
            /** \brief Its continuous path (seconds: the wall time of this departure alone). */
            SynthesisResult synthesis;
        };

        /** \brief Branching synthesis for many departures (ascending) on one graph: the policy is solved once
            (solveDiscreteAt). In a steady flow every departure after the first that reached the goal gets that path
            shifted in time, which is exact (the flow does not depend on time). In a time-varying flow each
            departure's policy search (mode "policy") starts from the previous reached departure's path replayed at
            its own departure (replayAt) instead of the schedule's path; it still expands every branch that promises
            to arrive sooner, so the result only gets faster than the replay. Stops between departures when \a stop
            turns true (the result then has fewer entries). */
        std::vector<DepartureSynthesis> synthesiseDepartures(const FlowGraph &graph,
                                                             const std::vector<double> &departures,
                                                             const SynthesisSettings &settings,
                                                             const StopRequest &stop = StopRequest());

    }  // namespace glider
}  // namespace ompl

#endif
