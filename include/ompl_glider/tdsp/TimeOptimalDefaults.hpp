#ifndef OMPL_GLIDER_TDSP_TIME_OPTIMAL_DEFAULTS_
#define OMPL_GLIDER_TDSP_TIME_OPTIMAL_DEFAULTS_

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "ompl_glider/tdsp/FlowGraph.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The scales of a time-optimal problem that every default size, step and tolerance of the
            time-optimal planners derives from, so that one scenario plans alike at 1 m and at 100 km. */
        struct ProblemScales
        {
            /** \brief Diagonal of the domain's (x, y) extent (m). */
            double domain{0.0};
            /** \brief Horizontal distance from the start to the goal (m). */
            double distance{0.0};
            /** \brief The vehicle's (horizontal) speed through the water (m/s). */
            double vehicleSpeed{0.0};
            /** \brief The largest current met over the domain and the time window (m/s): the flow's bound when it
                is finite and no larger, else the largest of samples over the domain (an unbounded analytic shear
                has no finite bound, but its speed over the domain has one). */
            double currentSpeed{0.0};
            /** \brief The slowest progress assumed towards the goal: V - W, but never below a quarter of V (a
                current stronger than the vehicle still leaves it ways round). */
            double slowestGroundSpeed{0.0};
            /** \brief A generous travel time: twice the distance over the slowest ground speed (s). */
            double travelBound{0.0};
            /** \brief The time the current takes to change by its own size (s): currentSpeed over the largest rate
                of change sampled over the same grid and times (1/omega for a current oscillating at omega);
                +infinity for a steady flow. */
            double flowTimeScale{std::numeric_limits<double>::infinity()};
            /** \brief The forecast's time step (s), for a gridded forecast with more than one time. */
            std::optional<double> forecastStep;
            /** \brief The forecast's last time (s), for a gridded forecast with more than one time. */
            std::optional<double> forecastEnd;
            /** \brief True if the flow varies in time. */
            bool timeVarying{false};
        };

        /** \brief Measure the scales of \a problem for departures from \a t0 on. Samples the flow over the domain
            (positions outside its domain or forecast are skipped). Throws InputError when the vehicle has no
            positive speed. */
        ProblemScales problemScales(const FlowGraphProblem &problem, double t0);

        /** \brief A bound on the current's speed for step sizes (m/s): the flow's own maxSpeedIn() over the
            problem's bounds when finite, else 1.5 times the largest sample over the domain (at least a millionth of
            \a vehicleSpeed, so that it is positive). */
        double currentSpeedBound(const FlowGraphProblem &problem, double t0, double span);

        /** \brief The settings the time-optimal planners take when a scenario leaves them out. Each derives from
            ProblemScales, never from a fixed length or time. */
        struct TimeOptimalDefaults
        {
            /** \brief The scales the choices derive from. */
            ProblemScales scales;
            /** \brief PFTDSP / HierarchicalRRT horizon tH - t0 (s): the departures asked about plus the travel
                bound, cut at the forecast's end (a held forecast is static beyond it, so the last piece covers the
                rest). */
            double horizon{0.0};
            /** \brief Partitions Q: pieces of at most half the forecast step and half a cell crossing at V. */
            int partitions{1};
            /** \brief Grid columns: near-square cells, 16 along the longer side, and at least 8 along the
                start-goal distance. */
            int cellsX{16};
            /** \brief Grid rows. */
            int cellsY{16};
            /** \brief Longest control held for one edge or synthesis stage (s): twice the time to cross an edge's
                two-cell box at the slowest ground speed, at most a quarter of the horizon after the departures. */
            double maxEdgeDuration{0.0};
            /** \brief Shot tolerance (m): a quarter of the goal radius, at most a twentieth of a cell. */
            double shotTolerance{0.0};
            /** \brief HierarchicalRRT's longest tree edge (s): two cell crossings at V (a stage's regions). */
            double rrtEdgeDuration{0.0};
            /** \brief TimeExpandedDijkstra lattice columns: 96 cells along the longer side, at least 24 along the
                distance. */
            int latticeX{96};
            /** \brief Lattice rows. */
            int latticeY{96};
            /** \brief Lattice time bucket (s): one cell crossing at V. */
            double latticeTimeStep{0.0};
            /** \brief Lattice horizon (s): the travel bound. */
            double latticeHorizon{0.0};
            /** \brief Lattice move radius (4: 48 headings). */
            int latticeMoveRadius{4};
        };

        /** \brief Choose the defaults for \a problem, departing at \a t0 or in \a window; with \a cells given
            (columns, rows) the grid is that one and the choices that depend on the cell size follow it. */
        TimeOptimalDefaults chooseTimeOptimalDefaults(
            const FlowGraphProblem &problem, double t0,
            const std::optional<std::pair<double, double>> &window = std::nullopt,
            const std::optional<std::pair<int, int>> &cells = std::nullopt);

        /** \brief The defaults as (planner parameter, value) pairs, in the parameters' units: the graph planners'
            (\a lattice false; with rrt_edge_duration_s when \a rrt) or TimeExpandedDijkstra's (\a lattice true). */
        std::vector<std::pair<std::string, std::string>> defaultParameters(const TimeOptimalDefaults &defaults,
                                                                           bool lattice, bool rrt);

        /** \brief The departures after t0 (s) whose answers a build must settle to plan from \a t0 or in \a window
            (the window's width, or 0), plus a quarter more than the expected trip for the synthesis: 1.25 distance /
            sqrt(V (slowest ground speed)), between the trip without current and the slowest progress's; at most the
            horizon. */
        double expectedSettleSpan(const TimeOptimalDefaults &defaults, double t0,
                                  const std::optional<std::pair<double, double>> &window);

        /** \brief The horizon (s) for \a partitions a scenario fixes while it leaves the horizon to the defaults:
            the defaults' own, but no longer than \a partitions pieces of a quarter of the flow's period
            (pi / 2 ProblemScales::flowTimeScale: four samples of a period), and never shorter than the departures
            plus the expected trip (expectedSettleSpan). Stretched over the generous travel bound, a few partitions
            would each stand for a flow that has changed within them (five over 163 s in a Taylor-Green sweep whose
            cells pass in 31 s). */
        double horizonForPartitions(const TimeOptimalDefaults &defaults, int partitions, double t0,
                                    const std::optional<std::pair<double, double>> &window);

        /** \brief Departure partitions a build of \a partitions over \a horizon evaluates, in chunks of a sixteenth,
            before the answers over \a settleSpan are settled. */
        int partitionsToSettle(int partitions, double horizon, double settleSpan);

        /** \brief The most partitions, at most \a most, whose evaluation until settled (partitionsToSettle) at
            \a partitionSeconds each fits in \a budget (s); when none does, the most that settle in one partition. */
        int partitionsWithin(int most, double horizon, double settleSpan, double partitionSeconds, double budget);

        /** \brief The fewest partitions a build fitted to a time limit keeps over \a horizon: pieces of at most
            half the forecast step (the defaults' own bound from the flow), or, without a forecast step, a quarter of
            \a settleSpan. */
        int fewestPartitions(const TimeOptimalDefaults &defaults, double horizon, double settleSpan);

        /** \brief State lines of a grid of \a cellsX by \a cellsY cells (each a build task per partition). */
        int stateLines(int cellsX, int cellsY);

        /** \brief The grid, in the proportions of \a cellsX by \a cellsY and at least 2 by 2, whose partition costs
            at most \a budget (s) when \a cellsX by \a cellsY costs \a partitionSeconds: a partition's cost is its
            state lines' (stateLines). */
        std::pair<int, int> cellsWithin(int cellsX, int cellsY, double partitionSeconds, double budget);

        /** \brief The scales in words, for summaries: "V 1 m/s, current up to 0.5 m/s, ...". */
        std::string describeScales(const ProblemScales &scales);
    }  // namespace glider
}  // namespace ompl

#endif
