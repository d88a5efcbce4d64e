#ifndef OMPL_GLIDER_PLANNERS_TRIM_FMT_
#define OMPL_GLIDER_PLANNERS_TRIM_FMT_

#include <Eigen/Core>
#include <atomic>
#include <limits>
#include <memory>
#include <optional>
#include <ompl/base/Planner.h>
#include <string>
#include <vector>
#include "ompl_glider/steer/PlanStats.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"
#include "ompl_glider/steer/PlanBuilder.hpp"
#include "ompl_glider/planners/PlanSource.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The chain a TrimFMT solution flies: node states and the legs between them. */
        struct TrimFMTSolution
        {
            /** \brief Node states from the start to the last node (a goal node unless approximate). */
            std::vector<VehicleState> nodes;
            /** \brief legs[i] joins nodes[i] and nodes[i+1]. */
            std::vector<PlanLeg> legs;
            /** \brief Energy (J) of the chain as the planner summed it. */
            double cost{0.0};
            /** \brief True if the last node satisfies the goal. */
            bool exact{false};
        };

        /** \brief How TrimFMT places its positions. */
        enum class TrimSampler
        {
            /** \brief Uniform horizontal positions on depth levels derived from the vehicle. */
            Auto,
            /** \brief Uniform positions. */
            Random,
            /** \brief A regular grid (grid_spacing_m), nothing else. */
            Grid
        };

        /** \brief The sampler's name in parameters: "auto", "random" or "grid". */
        const char *toString(TrimSampler sampler);

        /** \brief The sampler named \a name; none for any other name. */
        std::optional<TrimSampler> trimSamplerNamed(const std::string &name);

        /** \brief The settings TrimFMT used in its last solve(): the parameters left at 0 (auto) are derived from the
            problem (bounds, vehicle, flow), the others are as set. */
        struct TrimFMTChoices
        {
            /** \brief The glide angle magnitude (rad) that flies a full-band sawtooth for the least energy per metre
                in still water (hotel load against pumping); it sizes the samples and the edges. */
            double economicalGlide{0.0};
            /** \brief Horizontal distance (m) of a full-band glide at economicalGlide. */
            double fullBandGlide{0.0};
            /** \brief Mean horizontal spacing (m) of the first batch's positions on one depth level. */
            double spacing{0.0};
            /** \brief Depth levels of the auto sampler (m); empty for the other samplers. */
            std::vector<double> depthLevels;
            /** \brief Longest edge (s). */
            double maxEdgeDuration{0.0};
            /** \brief Positions of the first batch. */
            unsigned int firstBatch{0};
            /** \brief Positions each later batch adds. */
            unsigned int batchPositions{0};
            /** \brief Width (m) of the corridor along the route that the first batch fills when the domain is too
                large to cover at the spacing (0: the first batch covers the domain). */
            double corridorWidth{0.0};
            /** \brief Horizontal and vertical reach (m) of one edge; farther pairs are never shot. */
            double reachHorizontal{0.0}, reachVertical{0.0};
            /** \brief The smallest |dz| / horizontal distance any single-trim glide can fly in this flow (0 when the
                flow's vertical speed can cancel the glider's sink or climb). */
            double slopeMin{0.0};
            /** \brief The step (s) to which a time-aware search rounds the departure times of its shots. */
            double timeStep{0.0};
            /** \brief The strongest current and |w| (m/s) over the bounds (FlowField::maxSpeedIn()), not over the
                whole forecast file: what the reach, the longest edge and the energy bound allow for. */
            double currentMax{0.0}, verticalMax{0.0};
        };

        /** \brief Trim-based FMT* (thesis 4.2) for energy-optimal glider paths, anytime, in a static flow or in a
            time-varying one as it evolves.

            Positions are sampled in batches; every ordered pair of positions within an edge's reach gets one shot
            (thesis 4.1.2: the trim and duration that fly from one to the other), made when the search first needs
            it and cached for every later batch. The node attitude between two trims is not sampled: the search
            carries the arriving trim in its labels (one label per edge) and chooses, at every node, the cheapest
            attitude within the change limits of both trims (thesis 4.4: 30 deg glide, 45 deg heading at each
            side). A sampled attitude matches the two shot trims it sits between only by chance, which in still
            water, where shot headings are the exact bearings between positions, almost never happens: that, not
            the sample count, is what made the thesis's construction depend on a strong current.

            The search is FMT*'s cost-ordered, lazy wavefront (only an expanded edge is collision-checked) over
            those labels, ordered by cost plus an admissible lower bound on the energy still to pay (hotel load at
            the top ground speed, and the pumping that the depth band and the flattest glide force over the
            remaining distance), so the first goal label taken is the cheapest chain on the batch's samples. Each
            batch adds positions (uniform, and near the best chain so far) and searches again; the best energy never
            grows. Beside the uniform positions (not a grid's), a glide chain flown from the start towards the goal in
            the planning flow joins the first batch: consecutive end points are edges by construction, which a
            current near the glider's speed otherwise leaves uniform positions almost without, and the chain, when
            it reaches the goal, is the first plan; batches without a plan extend one from the reached node nearest
            the goal. In a steady uniform current from which no mix of trims can head into the goal region, solve()
            returns ABORT with a one-line proof (unreachable()) instead of searching. It stops at \a ptc, after
           max_batches, or after stall_batches batches that improve on the best by less than improvement_tolerance.
           Results do not depend on the number of threads.

            Time: by default every edge is shot from its start label's arrival time (the departure plus the
            durations of the chain before it) and every label carries that time, so the chain holds in the flow as it
            evolves. The search shoots a pair once per departure time rounded to time_step_s, so that the many
            labels reaching a position share their shots, and the chain it finds is shot again leg by leg at its true
            times before it becomes a plan (a chain that no longer flies is dropped). Each edge keeps one label, its
            cheapest, so in a time-varying flow this is a label-setting search over (edge, arrival time), not FMT*
            over positions: a dearer label arriving at another time could lead on more cheaply, and the result is
            the cheapest chain among those whose every prefix is the cheapest to its last edge
            (docs/thesis-reproduction.md, "Time-aware TrimFMT"). The lower bounds use the flow's speed bounds over
            its whole window, so they stay admissible. With \c frozen (the thesis's assumption) every shot departs
            at the departure time in the flow frozen there. In a static flow the two are the same search. */
        class TrimFMT : public ompl::base::Planner, public PlanSource
        {
        public:
            /** \brief Build on a SpaceInformation over a GliderTrimStateSpace with the mission's shooter (model,
                energy, flow as forecast, environment, limits), the departure time (s), and \a frozenFlow, the
                shooter's flow seen at the departure, which \c frozen plans in (null for a static flow, where it is
                the shooter's flow itself). */
            TrimFMT(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const TrimShooter> shooter,
                    double departureTime, FlowFieldPtr frozenFlow = nullptr);
            ~TrimFMT() override;

            /** \brief Plan in batches until \a ptc or convergence (see the class). Reports the best exact chain,
                else (approximate) the chain to the reached node nearest the goal. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            /** \brief Forget samples, shots and the search. */
            void clear() override;
            /** \brief Check the space and the goal type. */
            void setup() override;
            /** \brief The search tree of the last batch: every expanded edge and its parent. */
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief Sampler: "auto" (uniform horizontal positions on depth levels derived from the vehicle),
                "random" (uniform positions) or "grid" (grid_spacing_m). Throws std::invalid_argument. */
            void setSampler(const std::string &name);
            /** \brief The sampler's name. */
            std::string getSampler() const { return toString(sampler_); }
            /** \brief The sampler. */
            TrimSampler sampler() const { return sampler_; }
            /** \brief Positions of the first batch of the auto and random samplers (0 = derive). */
            void setNumPositions(unsigned int n) { numPositions_ = n; }
            /** \brief Positions of the first batch (0 = derive). */
            unsigned int getNumPositions() const { return numPositions_; }
            /** \brief Depth levels of the auto sampler (0 = derive). */
            void setDepthLevels(unsigned int n) { depthLevels_ = n; }
            /** \brief Depth levels of the auto sampler (0 = derive). */
            unsigned int getDepthLevels() const { return depthLevels_; }
            /** \brief Grid spacing "dx,dy,dz" (m); the spacing of a degenerate axis is ignored. Throws
                std::invalid_argument for a malformed text. */
            void setGridSpacing(const std::string &text);
            /** \brief The grid spacing as "dx,dy,dz". */
            std::string getGridSpacing() const;
            /** \brief The grid spacing (m) of the grid sampler. */
            const Eigen::Vector3d &gridSpacing() const { return gridSpacing_; }
            /** \brief Longest edge (s; 0 = derive from the vehicle, the depth band and the flow). */
            void setMaxEdgeDuration(double seconds);
            /** \brief Longest edge (s; 0 = derive). */
            double getMaxEdgeDuration() const { return maxEdgeDuration_; }
            /** \brief Positions each batch after the first adds (0 = a quarter of the first, at least 64). */
            void setBatchPositions(unsigned int n) { batchPositions_ = n; }
            /** \brief Positions each later batch adds (0 = derive). */
            unsigned int getBatchPositions() const { return batchPositions_; }
            /** \brief Most batches (0 = no limit but ptc and convergence). */
            void setMaxBatches(unsigned int n) { maxBatches_ = n; }
            /** \brief Most batches (0 = no limit). */
            unsigned int getMaxBatches() const { return maxBatches_; }
            /** \brief Consecutive batches without improvement after which the planner stops (0 = never stop early). */
            void setStallBatches(unsigned int n) { stallBatches_ = n; }
            /** \brief Consecutive batches without improvement after which the planner stops. */
            unsigned int getStallBatches() const { return stallBatches_; }
            /** \brief Growth of the positions since the last improvement (a fraction of the positions then) that
                must also have brought nothing before the planner stops. Throws std::invalid_argument below 0. */
            void setStallGrowth(double growth);
            /** \brief Growth since the last improvement after which the planner stops. */
            double getStallGrowth() const { return stallGrowth_; }
            /** \brief Relative energy improvement a batch must bring to count as one (or, before a solution, relative
                progress towards the goal). */
            void setImprovementTolerance(double tolerance);
            /** \brief Relative improvement a batch must bring. */
            double getImprovementTolerance() const { return improvementTolerance_; }
            /** \brief Weight of the lower bound in the first batch's first search (weighted A*: a first chain within
                this factor of the batch's cheapest, after far fewer shots), which an A* search of the same samples
                then refines; 1 = A* at once. Throws std::invalid_argument below 1. */
            void setFirstWeight(double weight);
            /** \brief Weight of the lower bound until the first solution. */
            double getFirstWeight() const { return firstWeight_; }
            /** \brief Worker threads (0 = all cores). */
            void setThreads(unsigned int n) { threads_ = n; }
            /** \brief Worker threads (0 = all cores). */
            unsigned int getThreads() const { return threads_; }
            /** \brief "newton" or "lookup". Throws std::invalid_argument. */
            void setShotMethod(const std::string &name);
            /** \brief The shot method. */
            std::string getShotMethod() const;
            /** \brief Glide angles of the shooter's last-resort seed table (0, the default, disables it: an
                unreachable target then fails in about 0.5 ms instead of 15 ms, at the risk of missing a reachable one
                that Newton from the closed forms misses, which later batches' other pairs make up for). */
            void setShotSeeds(unsigned int n) { shotSeeds_ = n; }
            /** \brief Glide angles of the shooter's seed table. */
            unsigned int getShotSeeds() const { return shotSeeds_; }
            /** \brief Positions (m) of an earlier plan still ahead (a replan's previous plan, from its new start):
                the first batch includes them beside its own samples, so the replan's search has the old route's
                edges to start from. Not a grid's: a grid is the positions asked for, nothing else. */
            void setWarmStart(std::vector<Eigen::Vector3d> positions) { warmStart_ = std::move(positions); }
            /** \brief The warm start's positions. */
            const std::vector<Eigen::Vector3d> &getWarmStart() const { return warmStart_; }
            /** \brief Seed of the sample generators. */
            void setSeed(unsigned long seed) { seed_ = seed; }
            /** \brief Seed of the sample generators. */
            unsigned long getSeed() const { return seed_; }
            /** \brief Most goal states drawn from a GoalSampleableRegion. */
            void setGoalSamples(unsigned int n) { goalSamples_ = n; }
            /** \brief Most goal states drawn from a GoalSampleableRegion. */
            unsigned int getGoalSamples() const { return goalSamples_; }
            /** \brief The step (s) to which a time-aware search rounds its shots' departure times before it flies
                the chain found again at its true times (0 = half the longest edge). Throws std::invalid_argument
                for a negative or non-finite value. */
            void setTimeStep(double seconds);
            /** \brief The time step (s; 0 = derive). */
            double getTimeStep() const { return timeStep_; }
            /** \brief Plan in the flow frozen at the departure, every shot departing then (the thesis's assumption),
                instead of in the flow as it evolves. */
            void setFrozen(bool frozen) { frozen_ = frozen; }
            /** \brief Whether the planner assumes the flow frozen at the departure. */
            bool getFrozen() const { return frozen_; }
            /** \brief The flow the last solve() planned in (the frozen one, or the shooter's), null before. Its plans
                hold in it: each leg integrated in it from its start time lands on the next node. */
            const FlowFieldPtr &planningFlow() const { return planningFlow_; }

            /** \brief The solution of the last solve(), if any. */
            const std::optional<TrimFMTSolution> &solution() const { return solution_; }
            /** \brief The settings of the last solve(), derived ones included. */
            const TrimFMTChoices &choices() const { return choices_; }
            /** \brief A lower bound (J) on the energy of any plan from the start to the goal region (hotel load at
                the top ground speed, pumping the depth band and the flattest glide force), from the last solve(). */
            double energyLowerBound() const { return lowerBound_; }
            /** \brief Why the last solve() refused the problem (an estimate over the memory budget, say), or empty. */
            std::string refusal() const override { return refusal_; }
            /** \brief The chain of the last solve() built into a Plan in the flow it was planned in (each leg
                integrated from its start time lands on the next node); the refusal, the proof of unreachability
                or "no chain" as its failure otherwise. */
            Plan lastPlan() const override;
            /** \brief The proof, from the model and the flow alone, that the last solve()'s goal cannot be reached, or
                empty. */
            const std::string &unreachable() const { return unreachable_; }
            /** \brief Statistics of the last solve(): samples, positions, batches, candidate_pairs, pruned, shots,
                shots_feasible, cache_hits, collision_checks, collisions, iterations, first_solution_time_s,
                energy_lower_bound_J, the chosen settings (chosen_*), threads, interrupted, time_aware (1 when shots
                departed at their start's arrival time in a time-varying flow), retime_failures (found chains that no
                longer flew at their true times), solve_time_s. */
            const PlanStats &statistics() const { return stats_; }

        private:
            struct Impl;
            /** \brief solve() without the translation of InputError into a refusal. */
            ompl::base::PlannerStatus solveBatches(const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Make impl_ for a solve with \a threads threads: the planning flow, the parts and the lower
                bound's terms. */
            void startSolve(unsigned int threads);
            /** \brief Add the start, bound the energy from it and try the proof that the goal is unreachable; a
                status if the solve ends there. */
            std::optional<ompl::base::PlannerStatus> addStart();
            /** \brief Add the GliderGoal's position, or positions drawn from a sampleable goal region. */
            void addGoalPositions(const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief The guide lattice where the current is strong, and the duration bound of the fastest arrival. */
            void boundArrival(const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief The first batch's positions with the end points of the first glide chain, which becomes the
                first plan when it reaches the goal. */
            std::vector<Eigen::Vector3d> firstBatch(const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Add and search batches, from \a batch, until a stop rule or \a ptc; returns the stop reason. */
            std::string runBatches(std::vector<Eigen::Vector3d> batch,
                                   const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Add the valid positions of \a batch, replacing the invalid ones (a few rounds). */
            void addBatch(std::vector<Eigen::Vector3d> &batch, const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Search the batch (weighted until the first solution, then exact), the best being \a before;
                returns the search's terminal cost. */
            std::optional<double> searchBatch(double before, const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Keep the chain the last search found (\a found its cost) if it beats the best. */
            void adopt(const std::optional<double> &found);
            /** \brief Keep the chain to the last search's node nearest the goal if it is the nearest yet. */
            void keepNearest();
            /** \brief Count the batch towards the stop rule (\a before the best cost before it, \a searchedBefore
                whether a search had found it) and adapt the refinement's spread. */
            void countStall(double before, bool searchedBefore);
            /** \brief Why the batches stop after this one, or nothing. */
            std::optional<std::string> stopRule() const;
            /** \brief The next batch's positions: uniform, glides on from the nearest node, and around the best. */
            std::vector<Eigen::Vector3d> nextBatch(const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Fill stats_ after a solve of \a seconds. */
            void recordStatistics(double seconds);
            /** \brief Hand the best (else the nearest) chain to the problem definition. */
            ompl::base::PlannerStatus publishSolution(const std::string &stopReason, double seconds);
            std::shared_ptr<const TrimShooter> shooter_;
            double departureTime_;
            FlowFieldPtr frozenFlow_;
            bool frozen_{false};
            double timeStep_{0.0};
            FlowFieldPtr planningFlow_;
            TrimSampler sampler_{TrimSampler::Auto};
            std::vector<Eigen::Vector3d> warmStart_;
            unsigned int numPositions_{0};
            unsigned int depthLevels_{0};
            Eigen::Vector3d gridSpacing_{50.0, 50.0, 10.0};
            double maxEdgeDuration_{0.0};
            unsigned int batchPositions_{0};
            unsigned int maxBatches_{0};
            unsigned int stallBatches_{3};
            double improvementTolerance_{1e-3};
            double firstWeight_{5.0};
            double stallGrowth_{0.5};
            unsigned int threads_{0};
            ShotMethod shotMethod_{ShotMethod::Newton};
            unsigned int shotSeeds_{0};
            unsigned long seed_{1};
            unsigned int goalSamples_{64};
            std::optional<TrimFMTSolution> solution_;
            std::string refusal_;
            /** \brief See unreachable(). */
            std::string unreachable_;
            TrimFMTChoices choices_;
            double lowerBound_{0.0};
            /** \brief Best energy so far, read by Benchmark's progress thread. */
            std::atomic<double> bestCost_{std::numeric_limits<double>::infinity()};
            std::atomic<unsigned int> batchesDone_{0};
            PlanStats stats_;
            std::unique_ptr<Impl> impl_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
