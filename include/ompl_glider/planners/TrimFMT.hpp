#ifndef OMPL_GLIDER_PLANNERS_TRIM_FMT_
#define OMPL_GLIDER_PLANNERS_TRIM_FMT_

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <ompl/base/Planner.h>
#include <string>
#include <vector>
#include "ompl_glider/base/ShotCache.hpp"
#include "ompl_glider/planners/PlanBuilder.hpp"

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

        /** \brief Parse a grid spacing "dx,dy,dz" (m; commas or spaces). Throws std::invalid_argument for anything but
            three numbers. */
        Eigen::Vector3d parseGridSpacing(const std::string &text);

        /** \brief Trim-based FMT* (thesis 4.2) for energy-optimal glider paths in a static flow.

            Samples (random, the thesis's structured N_p x N_a x 2, or a grid) become nodes; a node may connect to
            every node its trim shot reaches (Definition 4.1), with no radius and no k-nearest. Costs are
            directional: the tree grows along forward shots (Open -> Unvisited) and each new node takes the best
            Open parent among those that reach it, so the forward and backward reachable sets are kept apart.

            A shot's trim and duration depend only on the two positions and the departure time, so shots are made
            and cached once per ordered pair of sample positions, in parallel; the node attitudes enter through the
            change limits and the pinned EnergyModel transitions, which are cheap. Pairs farther apart than the
            shooter's conservative reachBound() are pruned without shooting. Lazy: only the chosen best-parent edge is
           collision-checked (its integrated trajectory against the environment and the bounds); an edge once found
           blocked is no longer a parent candidate. Results do not depend on the number of threads: every parallel step
           writes by index and is reduced in index order, ties broken by node index.

            Departure time: every shot departs at the cache's departure time, which is exact for static flows. */
        class TrimFMT : public ompl::base::Planner
        {
        public:
            /** \brief Build on a SpaceInformation over a GliderTrimStateSpace and the scenario's shot cache (for its
                shooter: model, energy, flow, environment, limits, departure time). */
            TrimFMT(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache);
            ~TrimFMT() override;

            /** \brief Plan until a goal node is the cheapest Open node, the tree cannot grow, or \a ptc. On
                termination it reports the best path to a goal node found so far, else (approximate) the connected
                node nearest the goal. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            /** \brief Forget samples, shots and the tree. */
            void clear() override;
            /** \brief Check the space and the goal type. */
            void setup() override;
            /** \brief The tree: every connected node and its parent edge. */
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief Sampler: "random" (num_samples uniform states), "structured" (num_positions x
                num_angle_pairs x 2) or "grid" (grid_spacing_m, with grid_angles). Throws std::invalid_argument. */
            void setSampler(const std::string &name);
            /** \brief The sampler name. */
            const std::string &getSampler() const { return sampler_; }
            /** \brief N_p, the positions of the structured sampler. */
            void setNumPositions(unsigned int n) { numPositions_ = n; }
            /** \brief N_p. */
            unsigned int getNumPositions() const { return numPositions_; }
            /** \brief N_a, the (|gamma|, phi) pairs per position (structured, and grid with random angles). */
            void setNumAnglePairs(unsigned int n) { numAnglePairs_ = n; }
            /** \brief N_a. */
            unsigned int getNumAnglePairs() const { return numAnglePairs_; }
            /** \brief Total samples of the random sampler. */
            void setNumSamples(unsigned int n) { numSamples_ = n; }
            /** \brief Total samples of the random sampler. */
            unsigned int getNumSamples() const { return numSamples_; }
            /** \brief Grid spacing "dx,dy,dz" (m); the spacing of a degenerate axis is ignored. Throws
                std::invalid_argument for a malformed text. */
            void setGridSpacing(const std::string &text);
            /** \brief The grid spacing as "dx,dy,dz". */
            std::string getGridSpacing() const;
            /** \brief Grid angle states: "connecting" (the attitudes that join grid points up to grid_angle_steps
                cells apart in still water, so that straight grid-to-grid glides start and end in their own trim) or
                "random" (num_angle_pairs uniform pairs at every grid position). */
            void setGridAngles(const std::string &mode);
            /** \brief The grid angle mode. */
            const std::string &getGridAngles() const { return gridAngles_; }
            /** \brief Cells per axis for the connecting grid attitudes. */
            void setGridAngleSteps(unsigned int n) { gridAngleSteps_ = n; }
            /** \brief Cells per axis for the connecting grid attitudes. */
            unsigned int getGridAngleSteps() const { return gridAngleSteps_; }
            /** \brief Longest edge (s); also sets the reach bound used for pruning. */
            void setMaxEdgeDuration(double seconds);
            /** \brief Longest edge (s). */
            double getMaxEdgeDuration() const { return maxEdgeDuration_; }
            /** \brief Worker threads (0 = all cores). */
            void setThreads(unsigned int n) { threads_ = n; }
            /** \brief Worker threads (0 = all cores). */
            unsigned int getThreads() const { return threads_; }
            /** \brief "newton" or "lookup". Throws std::invalid_argument. */
            void setShotMethod(const std::string &name);
            /** \brief The shot method. */
            std::string getShotMethod() const;
            /** \brief Glide angles of the shooter's last-resort seed table (0 disables it: an unreachable target
                then fails fast, at the risk of missing a reachable one that Newton from the closed forms misses). */
            void setShotSeeds(unsigned int n) { shotSeeds_ = n; }
            /** \brief Glide angles of the shooter's seed table. */
            unsigned int getShotSeeds() const { return shotSeeds_; }
            /** \brief Seed of the sample generators. */
            void setSeed(unsigned long seed) { seed_ = seed; }
            /** \brief Seed of the sample generators. */
            unsigned long getSeed() const { return seed_; }
            /** \brief Most goal states drawn from a GoalSampleableRegion. */
            void setGoalSamples(unsigned int n) { goalSamples_ = n; }
            /** \brief Most goal states drawn from a GoalSampleableRegion. */
            unsigned int getGoalSamples() const { return goalSamples_; }

            /** \brief The solution of the last solve(), if any. */
            const std::optional<TrimFMTSolution> &solution() const { return solution_; }
            /** \brief Statistics of the last solve(): samples, positions, nodes_connected, iterations,
                candidate_pairs, pruned, shots, shots_feasible, cache_hits, collision_checks, collisions,
                solve_time_s. */
            const std::map<std::string, double> &statistics() const { return stats_; }

        private:
            struct Impl;
            ShotCachePtr cache_;
            std::string sampler_{"structured"};
            unsigned int numPositions_{200};
            unsigned int numAnglePairs_{4};
            unsigned int numSamples_{1000};
            Eigen::Vector3d gridSpacing_{50.0, 50.0, 10.0};
            std::string gridAngles_{"connecting"};
            unsigned int gridAngleSteps_{2};
            double maxEdgeDuration_;
            unsigned int threads_{0};
            ShotMethod shotMethod_{ShotMethod::Newton};
            unsigned int shotSeeds_;
            unsigned long seed_{1};
            unsigned int goalSamples_{64};
            std::optional<TrimFMTSolution> solution_;
            std::map<std::string, double> stats_;
            std::unique_ptr<Impl> impl_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
