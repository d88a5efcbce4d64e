#ifndef OMPL_GLIDER_TDSP_FLOW_GRAPH_
#define OMPL_GLIDER_TDSP_FLOW_GRAPH_

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/model/GliderModel.hpp"
#include "ompl_glider/model/ProblemKind.hpp"
#include "ompl_glider/steer/Integrate.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief An edge travel time as a piecewise-constant function in the pinned convention of issue 6:
            values[i] holds for times[i] <= t < times[i+1], the last value for t >= times.back(), undefined before
            times[0]; an empty optional means "not traversable when departing during this piece". */
        struct EdgeProfile
        {
            /** \brief Strictly ascending breakpoints (s). */
            std::vector<double> times;
            /** \brief Travel time (s, > 0) per piece, or nothing when unreachable. */
            std::vector<std::optional<double>> values;
        };

        /** \brief The vehicle a flow graph is built for, with the controls its edges and syntheses enumerate. */
        struct FlowGraphVehicle
        {
            /** \brief An ASV (constant speed, heading control, z ignored) or a glider (trims with a sawtooth). */
            VehicleKind kind{VehicleKind::Asv};
            /** \brief ASV speed through the water (m/s). */
            double asvSpeed{0.5};
            /** \brief Glider model with its glide-angle limits. */
            GliderModel glider;
            /** \brief Energy coefficients of the pinned model (glider inversions, heading changes, hotel). */
            EnergyCoefficients energy;
            /** \brief Shallowest depth (m) of the glider's sawtooth: a climb inverts to a dive here. */
            double depthMin{0.0};
            /** \brief Deepest depth (m) of the glider's sawtooth: a dive inverts to a climb here. */
            double depthMax{0.0};
            /** \brief Number of uniformly spaced headings in the control set (Phi for edges, U for synthesis). */
            int headings{72};
            /** \brief The |gamma| values (rad) a glider may hold; empty = 3 values spread over the model's limits. */
            std::vector<double> glideAngles;
            /** \brief True for a glider. */
            bool isGlider() const { return kind == VehicleKind::Glider; }
        };

        /** \brief One control held between state lines: a heading and, for a glider, |gamma| (the sign follows the
            sawtooth phase: diving until depthMax, climbing until depthMin). */
        struct FlowControl
        {
            /** \brief Heading (rad, from +x towards +y). */
            double heading{0.0};
            /** \brief |gamma| (rad); 0 for an ASV. */
            double glideAngle{0.0};
        };

        /** \brief Where the vehicle is while following a flow graph: position, time and sawtooth phase. */
        struct FlowVehicleState
        {
            /** \brief Position (m). */
            Eigen::Vector3d p{Eigen::Vector3d::Zero()};
            /** \brief Time (s). */
            double t{0.0};
            /** \brief Glider sawtooth phase: true while diving (full ballast). Ignored for an ASV. */
            bool diving{true};
        };

        /** \brief One constant-trim (or constant-heading) piece of a propagation, as a plan segment holds it. */
        struct FlowLeg
        {
            /** \brief Start time (s). */
            double startTime{0.0};
            /** \brief Duration (s). */
            double duration{0.0};
            /** \brief The trim held (signed glide angle, heading, ballast; ASV: heading only). */
            Attitude trim;
            /** \brief The integrated trajectory of this leg, both ends included. */
            Trajectory trajectory;
        };

        /** \brief The result of holding one control from a node until the vehicle leaves that node's box. */
        struct FlowCrossing
        {
            /** \brief True if the vehicle left the box through a state line within the time limit, staying valid. */
            bool crossed{false};
            /** \brief Index of the node whose state line was crossed (-1 if none). */
            int node{-1};
            /** \brief The state on arrival (position on or just past the line, time, phase). */
            FlowVehicleState arrival;
            /** \brief The legs (one for an ASV; one per sawtooth leg for a glider, split at the depth limits). */
            std::vector<FlowLeg> legs;
        };

        /** \brief The result of holding one control until a stopping surface, a time limit or a failure. */
        struct FlowHold
        {
            /** \brief True if the vehicle reached the stopping surface (not a depth limit) within the time limit. */
            bool stopped{false};
            /** \brief True if the flow's domain or forecast ended the integration. */
            bool failed{false};
            /** \brief Where and when it ended, with the sawtooth phase then. */
            FlowVehicleState end;
            /** \brief The legs held (a glider's split at the depth limits), not checked against any environment. */
            std::vector<FlowLeg> legs;
        };

        /** \brief A rectangular region of the state-line grid (section 6.1.1). */
        struct FlowGraphRegion
        {
            /** \brief Lower corner (x, y) (m). */
            Eigen::Vector2d lower{Eigen::Vector2d::Zero()};
            /** \brief Upper corner (x, y) (m). */
            Eigen::Vector2d upper{Eigen::Vector2d::Zero()};
            /** \brief Column index. */
            int ix{0};
            /** \brief Row index. */
            int iy{0};
        };

        /** \brief A node of a flow graph, with the geometry synthesis and plots need. */
        struct FlowGraphNode
        {
            /** \brief Unique name: "s<k>" for grid states and roadmap samples, "start" and "goal" for added ends. */
            std::string name;
            /** \brief The node's position (m): a state line's midpoint, a roadmap sample, the start or the goal. */
            Eigen::Vector3d position{Eigen::Vector3d::Zero()};
            /** \brief True if the node sits on a state line (grid states). */
            bool hasLine{false};
            /** \brief State-line endpoints (x, y) (m), when hasLine. */
            Eigen::Vector2d lineA{Eigen::Vector2d::Zero()};
            /** \brief See lineA. */
            Eigen::Vector2d lineB{Eigen::Vector2d::Zero()};
            /** \brief Indices (into FlowGraph::regions()) of the regions adjoining the line or holding the point. */
            std::vector<int> regions;
        };

        /** \brief A directed edge with its travel-time profile. */
        struct FlowGraphEdge
        {
            /** \brief Source node index. */
            int from{0};
            /** \brief Target node index. */
            int to{0};
            /** \brief Travel time as a function of departure time. */
            EdgeProfile travelTime;
        };

        /** \brief The graph over a problem: state lines (thesis 6.1.1) or a PRM* roadmap with shot edges (5.4.2). */
        enum class GraphKind
        {
            /** \brief State lines between the regions of a grid. */
            Grid,
            /** \brief A PRM* roadmap of sampled nodes. */
            Roadmap
        };

        /** \brief The kind's name in scenarios, params and result.json: "grid" or "prm". */
        const char *graphKindName(GraphKind kind);

        /** \brief The kind named \a name ("grid" or "prm"); none for any other name. */
        std::optional<GraphKind> graphKindFromName(const std::string &name);

        /** \brief Settings of the graph builders. */
        struct FlowGraphSettings
        {
            /** \brief State lines or a roadmap. */
            GraphKind kind{GraphKind::Grid};
            /** \brief Reference time t0 (s): the first partition starts here. */
            double t0{0.0};
            /** \brief Horizon length tH - t0 (s); Q partitions of it, the last value holds beyond tH. */
            double horizon{60.0};
            /** \brief Number Q of uniform time partitions (eq. 5.23). */
            int partitions{120};
            /** \brief Grid columns (x); 0 (with cellsY 0) = auto: near-square regions, 16 along the longer side. */
            int cellsX{0};
            /** \brief Grid rows (y); 0 = auto. */
            int cellsY{0};
            /** \brief Roadmap samples N in free space (start and goal come on top). */
            int samples{200};
            /** \brief PRM* connection radius (m); 0 = eq. 3.4, r = beta (log N / N)^(1/d). */
            double radius{0.0};
            /** \brief beta of eq. 3.4; 0 = PRM*'s bound 2 (1 + 1/d)^(1/d) (mu(X_free) / zeta_d)^(1/d). */
            double beta{0.0};
            /** \brief Seed of the roadmap sampler. */
            unsigned long seed{1};
            /** \brief Longest time (s) a control is held for one edge. */
            double maxEdgeDuration{120.0};
            /** \brief With more than one partition, edge times are rounded up to a multiple of this (s); 0 = a
                sixteenth of a partition. Exact PF arithmetic shifts breakpoints by sums of edge times, so
                incommensurate real-valued times multiply breakpoints without bound along loops (the solver's
                functions reached 10^5 pieces on a 42-state graph with only two partitions); on a common lattice every
                breakpoint stays on it. Rounding up keeps the discrete times conservative. */
            double timeResolution{0.0};
            /** \brief Neighbouring pieces whose values differ by at most this (s) are merged (0 = only equal ones). */
            double mergeTolerance{0.0};
            /** \brief Worker threads (0 = all cores). The graph does not depend on it. */
            unsigned threads{0};
            /** \brief Shooting settings for roadmap edges and goal legs (tolerance, integrator). */
            ShooterSettings shooter;
            /** \brief Integrator settings for propagating controls across regions. The largest step defaults to
                infinity, which leaves it to stepFraction: a fixed step in seconds is a million steps across a
                thesis-7.2 ocean and too coarse in a 1 m tank. */
            IntegratorSettings integrator{1e-6, 1e-6, 1.0, std::numeric_limits<double>::infinity(), false};
            /** \brief Crossings are looked for, and samples kept for the environment, on the dense output at most
                this fraction of the smallest feature a crossing can hide in (a region, the depth band, a roadmap's
                connection radius) apart in time at the fastest ground speed (IntegratorSettings::sampleStep); the
                steps themselves may span a whole feature where the tolerances allow. */
            double stepFraction{0.2};
            /** \brief Stop each propagation of a (state, departure) once it runs longer than the slowest of the
                fastest arrivals found so far at every line of its box: it can no longer improve any edge, so the
                graph is the same, and a loitering control no longer runs for the whole maxEdgeDuration. */
            bool pruneByBound{true};
            /** \brief When buildFlowGraph is given a SettledBefore, evaluate the departure partitions in time order
                only until its answer is settled; false evaluates every partition regardless (the policy for every
                departure of the horizon). */
            bool untilSettled{true};
            /** \brief With a SettledBefore: once its answer is reachable, a next chunk of partitions that would end
                (at the pace of the slowest chunk so far) more than this many seconds after the build began is not
                started, and the answer is that of the partitions evaluated (stats().budgetStopped). Infinity: only
                the answer's settling ends the build early. */
            double buildBudget{std::numeric_limits<double>::infinity()};
        };

        /** \brief The planning problem a graph is built over. */
        struct FlowGraphProblem
        {
            /** \brief The current field. */
            FlowFieldPtr flow;
            /** \brief Obstacles and land (may be null). */
            EnvironmentPtr environment;
            /** \brief Domain lower corner (m); the grid spans its x, y. */
            Eigen::Vector3d lower{Eigen::Vector3d::Zero()};
            /** \brief Domain upper corner (m). */
            Eigen::Vector3d upper{Eigen::Vector3d::Zero()};
            /** \brief The vehicle and its controls. */
            FlowGraphVehicle vehicle;
            /** \brief Start position (m). */
            Eigen::Vector3d start{Eigen::Vector3d::Zero()};
            /** \brief Goal position (m). */
            Eigen::Vector3d goal{Eigen::Vector3d::Zero()};
            /** \brief Goal radius (m). */
            double goalTolerance{0.5};
            /** \brief If true only (x, y) count for the goal (a glider reaching the goal at any depth). */
            bool goalAnyDepth{false};
        };

        /** \brief Counters of a build. */
        struct FlowGraphStats
        {
            /** \brief Wall time of the build (s). */
            double buildSeconds{0.0};
            /** \brief Control propagations and shots integrated. */
            std::size_t integrations{0};
            /** \brief Pieces before merging equal (or near-equal) neighbours. */
            std::size_t piecesBeforeMerge{0};
            /** \brief Pieces after merging. */
            std::size_t piecesAfterMerge{0};
            /** \brief Unreachable pieces after merging. */
            std::size_t nullPieces{0};
            /** \brief The time lattice edge times were rounded up to (s); 0 for one partition (no rounding). */
            double timeResolution{0.0};
            /** \brief The merge tolerance used (s). */
            double mergeTolerance{0.0};
            /** \brief The PRM* connection radius used (m); 0 for a grid. */
            double radius{0.0};
            /** \brief Threads used. */
            unsigned threads{1};
            /** \brief False if the deadline stopped the build before every edge was evaluated. */
            bool complete{true};
            /** \brief Departure partitions evaluated: all of them unless the build stopped once its answer was
                settled (then the later ones are unreachable on every edge). */
            std::size_t partitionsEvaluated{0};
            /** \brief True if the build budget, not the settling of the answer, ended the evaluation. */
            bool budgetStopped{false};
        };

        /** \brief What a sample of a build's tasks cost: the basis for sizing a graph before it is built. */
        struct FlowGraphCost
        {
            /** \brief Expected wall time of one departure partition (s): the mean task's wall time times the tasks
                of a partition over the threads. */
            double partitionSeconds{0.0};
            /** \brief Tasks per partition: the grid's source nodes or the roadmap's candidate pairs. */
            std::size_t tasksPerPartition{0};
            /** \brief Tasks timed to completion. */
            std::size_t sampled{0};
            /** \brief Threads the tasks ran on. */
            unsigned threads{1};
            /** \brief Wall time of the whole measurement, the geometry included (s). */
            double seconds{0.0};
            /** \brief True if the caller's stop, not the time cap, ended it. */
            bool stopped{false};
        };

        /** \brief Returns true when work must stop (a deadline or a planner termination condition). */
        using StopRequest = std::function<bool()>;

        class FlowGraph;

        /** \brief For a graph whose edges are evaluated only for the departure partitions before some time (later
            ones unreachable), the time (s) before which the answer the caller wants is settled, such as the
            arrival of its query; +infinity while there is none. Edges departing at or after that time cannot
            change it, for every edge time is positive. */
        using SettledBefore = std::function<double(const FlowGraph &)>;

        /** \brief A time-dependent graph over a flow field (thesis 5.4.2 and 6.1.1): nodes with their geometry and
            directed edges carrying travel-time profiles, plus the propagation primitive that defines grid edges and
            that branching synthesis reuses, so that a synthesised path obeys exactly the rules the edges were
            computed with. Plain C++, no OMPL; immutable once built and safe for concurrent const use. */
        class FlowGraph
        {
        public:
            /** \brief State lines or a roadmap. */
            GraphKind kind() const { return settings_.kind; }
            /** \brief The nodes. */
            const std::vector<FlowGraphNode> &nodes() const { return nodes_; }
            /** \brief The edges, sorted by (from, to). */
            const std::vector<FlowGraphEdge> &edges() const { return edges_; }
            /** \brief The grid regions (empty for a roadmap). */
            const std::vector<FlowGraphRegion> &regions() const { return regions_; }
            /** \brief The partition start times t0 + a (tH - t0) / Q, a = 0..Q-1 (s). */
            const std::vector<double> &partitionTimes() const { return partitionTimes_; }
            /** \brief Index of the start node. */
            int startNode() const { return start_; }
            /** \brief Index of the goal node. */
            int goalNode() const { return goal_; }
            /** \brief The settings it was built with. */
            const FlowGraphSettings &settings() const { return settings_; }
            /** \brief The problem it was built over. */
            const FlowGraphProblem &problem() const { return problem_; }
            /** \brief Build counters. */
            const FlowGraphStats &stats() const { return stats_; }
            /** \brief Node index by name, or -1. */
            int nodeIndex(const std::string &name) const;
            /** \brief Index of the region holding (x, y) (the lower-left one on a shared edge), or -1 outside. */
            int regionAt(double x, double y) const;

            /** \brief The (x, y) box a control from this node runs in: the union of its regions (grid only). */
            std::pair<Eigen::Vector2d, Eigen::Vector2d> box(int node) const;

            /** \brief The controls an edge or a synthesis stage enumerates: every heading, times every |gamma| for a
                glider. */
            std::vector<FlowControl> controls() const;

            /** \brief Hold a control from state \a from inside the box of grid node \a node until the vehicle leaves
                the box; a glider inverts at the depth limits. Reports which state line it crossed (none when it
                leaves the domain, runs aground, exceeds \a maxDuration or the forecast). */
            FlowCrossing propagate(int node, const FlowVehicleState &from, const FlowControl &control,
                                   double maxDuration) const;

            /** \brief Hold a control from state \a from for at most \a maxDuration until \a stopAt (a signed
                distance, positive on the starting side) changes sign; a glider inverts at the depth limits. The
                primitive under propagate() and RRT synthesis, with this graph's integrator settings or \a integrator
                when given. */
            FlowHold hold(const FlowVehicleState &from, const FlowControl &control, double maxDuration,
                          const std::function<double(const Eigen::Vector3d &)> &stopAt,
                          const IntegratorSettings *integrator = nullptr) const;

            /** \brief Steer from a state to node \a target with one shot: a heading (ASV) or a trim (glider). For
                the goal node with any depth allowed, a glider aims along its current glide phase. Returns the leg, or
                nothing if no shot reaches the node (or the goal region) within the shooter's tolerance. */
            std::optional<FlowLeg> shoot(const FlowVehicleState &from, int target) const;

            /** \brief An ASV's heading shot from a state to \a target held for up to \a maxDuration (s) instead of
                the longest edge, with the graph's shooter settings otherwise (a shortcut across many regions).
                Nothing for a glider or when no shot lands within the shooter's tolerance. */
            std::optional<FlowLeg> shootFar(const FlowVehicleState &from, const Eigen::Vector3d &target,
                                            double maxDuration) const;

            /** \brief True if \a p counts as reaching the goal. */
            bool atGoal(const Eigen::Vector3d &p) const;

        private:
            friend FlowGraph buildFlowGraph(const FlowGraphProblem &, const FlowGraphSettings &, const StopRequest &,
                                            const SettledBefore &);
            friend FlowGraphCost measureBuildCost(const FlowGraphProblem &, const FlowGraphSettings &, double, double,
                                                  const StopRequest &);
            struct Builder;

            FlowGraphSettings settings_;
            FlowGraphProblem problem_;
            std::vector<FlowGraphNode> nodes_;
            std::vector<FlowGraphEdge> edges_;
            std::vector<FlowGraphRegion> regions_;
            std::vector<double> partitionTimes_;
            /** Node index of vertical line (i, j) at [j * (cellsX - 1) + i - 1] and of horizontal line (i, j) at
                [(j - 1) * cellsX + i]; -1 where the line's midpoint is not free. */
            std::vector<int> verticalLines_;
            std::vector<int> horizontalLines_;
            int start_{-1};
            int goal_{-1};
            FlowGraphStats stats_;
            ShooterSettings shooterSettings_;
            std::shared_ptr<const HeadingShooter> headingShooter_;
            std::shared_ptr<const TrimShooter> trimShooter_;
        };

        /** \brief Build a state-line grid or a PRM* roadmap (settings.kind) over the problem, evaluating edges in
            parallel (deterministic: independent of the thread count) and honouring \a stop (then stats().complete
            is false). With \a settledBefore (and settings.untilSettled) the departure partitions are evaluated in time
           order, a sixteenth of them at a time, until every partition starting before settledBefore(graph so far) is
           evaluated: the answer it describes is then that of the whole graph, at a fraction of the work when it arrives
           early in the horizon (stats().partitionsEvaluated tells how many). Throws InputError for bad settings (no
            partitions, empty grid, start or goal outside the domain). */
        FlowGraph buildFlowGraph(const FlowGraphProblem &problem, const FlowGraphSettings &settings,
                                 const StopRequest &stop = StopRequest(),
                                 const SettledBefore &settledBefore = SettledBefore());

        /** \brief Time a sample of the tasks a build of \a settings consists of (a few per thread, spread over the
            sources and over departures in [t0, t0 + \a span)), on the build's threads and under whatever load the
            machine carries, for at most \a maxSeconds (a task still running then counts as taking all of it) or
            until \a stop. Builds the geometry as buildFlowGraph does; throws InputError for the same bad settings. */
        FlowGraphCost measureBuildCost(const FlowGraphProblem &problem, const FlowGraphSettings &settings, double span,
                                       double maxSeconds, const StopRequest &stop = StopRequest());

        /** \brief Run task(i) for i in [0, n) on \a threads workers (0 = all cores). Each index runs exactly once
            unless \a stop turns true, after which no new index starts; returns false if it stopped early. Tasks must
            write only to their own slots, so results do not depend on the thread count. An exception thrown by a
            task stops new indices from starting and, once every worker has finished, the one of the lowest index is
            rethrown in the calling thread (never escaping a worker). */
        bool parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)> &task,
                         const StopRequest &stop = StopRequest());

        /** \brief Where a constant-heading shot onto a goal disc should aim once a shot at its centre has been
            made (from \a start, holding the water velocity \a water (m/s) for \a duration (s), ending at \a end): the
            reachable set of a drifting vehicle is a disc round start + drift, which first touches the goal disc on
            the side facing that centre, so aim nine tenths of \a radius from \a goal towards it (horizontal). */
        Eigen::Vector3d nearSideOfGoal(const Eigen::Vector3d &start, const Eigen::Vector3d &end,
                                       const Eigen::Vector3d &water, double duration, const Eigen::Vector3d &goal,
                                       double radius);

        /** \brief Merge neighbouring pieces of a profile whose values are equal, or within \a tolerance of the
            first value of their run (both unreachable also counts as equal). */
        EdgeProfile mergePieces(const EdgeProfile &profile, double tolerance);
    }  // namespace glider
}  // namespace ompl

#endif
