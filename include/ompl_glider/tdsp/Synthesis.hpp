#ifndef OMPL_GLIDER_TDSP_SYNTHESIS_
#define OMPL_GLIDER_TDSP_SYNTHESIS_

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/tdsp/FlowGraph.hpp"
#include "ompl_glider/util/Clock.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief How a synthesis follows the discrete solution. */
        enum class SynthesisMode
        {
            /** \brief Each branch follows the solved policy from where and when it actually is. */
            Policy,
            /** \brief The thesis exactly: follow Lambda stage by stage, keeping the arrivals nearest its schedule. */
            Schedule
        };

        /** \brief The mode's name in params and result.json: "policy" or "schedule". */
        const char *synthesisModeName(SynthesisMode mode);

        /** \brief The mode named \a name ("policy" or "schedule"); none for any other name. */
        std::optional<SynthesisMode> synthesisModeFromName(const std::string &name);

        /** \brief The discrete answer of the PF-TDSP solver for one departure: the node sequence Lambda and its
            schedule. */
        struct DiscreteSolution
        {
            /** \brief True if the goal is reachable from the start at this departure. */
            bool reachable{false};
            /** \brief Departure time t0 (s); the policy's exact best one when a window was given. */
            double departure{0.0};
            /** \brief Node indices into FlowGraph::nodes(), start first, goal last. */
            std::vector<int> nodes;
            /** \brief Time at each node (s, absolute): departure, then the scheduled arrivals T_Lambda_k + t0. */
            std::vector<double> times;
            /** \brief T_Lambda (s). */
            double travelTime{0.0};
            /** \brief Solver iterations. */
            std::size_t iterations{0};
            /** \brief True if the solver reached its fixed point. */
            bool converged{false};
            /** \brief True if the stop request ended the solve (then nothing is reachable). */
            bool stopped{false};
            /** \brief Total breakpoints of the travel-time functions. */
            std::size_t breakpoints{0};
            /** \brief Solve wall time (s). */
            double solveSeconds{0.0};
            /** \brief T_s for every node (pinned PF convention; empty = goal unreachable in that piece). */
            std::vector<EdgeProfile> travelTimes;
        };

        /** \brief Solve the flow graph's policy with PfTdspSolver and follow it from the start node: at
            \a departure, or at the exact best departure in \a window when one is given (Problems 2 and 4). */
        DiscreteSolution solveDiscrete(const FlowGraph &graph, double departure,
                                       const std::optional<std::pair<double, double>> &window = std::nullopt,
                                       const StopRequest &stop = StopRequest());

        /** \brief Solve the flow graph's policy once and follow it from the start node at every one of \a
            departures: the same solutions as solveDiscrete at each, for one solve (solveSeconds, iterations and
            travel times are the shared solve's). */
        std::vector<DiscreteSolution> solveDiscreteAt(const FlowGraph &graph, const std::vector<double> &departures,
                                                      const StopRequest &stop = StopRequest());

        /** \brief A partial continuous path during synthesis: where it is and how it got there. */
        struct SynthesisBranch
        {
            /** \brief Current state. */
            FlowVehicleState state;
            /** \brief Legs so far. */
            std::vector<FlowLeg> legs;
        };

        /** \brief The continuous path of a synthesis with its counters. */
        struct SynthesisResult
        {
            /** \brief True if a branch reached the goal within its tolerance. */
            bool reached{false};
            /** \brief The fastest complete branch (or the one that got furthest, when none completed). */
            SynthesisBranch best;
            /** \brief Stages completed (state lines crossed in order). */
            std::size_t stages{0};
            /** \brief Control propagations and shots integrated. */
            std::size_t integrations{0};
            /** \brief Why it failed, when it did. */
            std::string failure;
            /** \brief Wall time (s). */
            double seconds{0.0};
            /** \brief Method-specific figures the plan's stats report (e.g. samples per stage). */
            PlanStats stats;
        };

        /** \brief Which of \a stretches equal stretches of \a node's state line the point \a p lies across (0 for
            a node without a line): syntheses keep branches crossing at different places apart by it. */
        long lineStretch(const FlowGraphNode &node, const Eigen::Vector3d &p, long stretches);

        /** \brief A profile's value at t: nothing before its first breakpoint or in an unreachable piece. */
        std::optional<double> profileAt(const EdgeProfile &profile, double t);

        /** \brief Shortcut an ASV's synthesised path that reaches the goal: from the start of each leg, one heading
            shot straight to the goal, and the earliest arrival that also avoids \a environment (may be null)
            replaces the rest of the path. In a current uniform in space the fastest path holds one heading (Zermelo),
            which the shot from the start finds; elsewhere a shot can only cut corners, and a glider's sawtooth is
            left alone. Polls \a stop between legs (cut short, the best shortcut found so far stands). Returns the time
            saved (s). */
        double shortcutToGoal(const FlowGraph &graph, SynthesisBranch &branch, const EnvironmentPtr &environment,
                              const StopRequest &stop = StopRequest());

        /** \brief The pinned Plan of a synthesised path: a waypoint at every control change (state-line crossings
            and sawtooth inversions), one segment per leg, the joined trajectory, the EnergyModel energy over the
            chain, and the discrete block (node names, schedule, T_Lambda). */
        Plan assembleFlowPlan(const FlowGraph &graph, const DiscreteSolution &discrete, const SynthesisBranch &branch,
                              bool reached, const std::string &plannerName);

        /** \brief The state at the end of \a leg, in the sawtooth phase \a diving (an ASV always "dives"). */
        FlowVehicleState stateAfter(const FlowLeg &leg, bool diving);

    }  // namespace glider
}  // namespace ompl

#endif
