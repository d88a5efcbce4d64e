#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_PROBLEM_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_PROBLEM_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ompl/base/Goal.h>
#include <ompl/base/SpaceInformation.h>
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/planners/TrimFMT.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The parts of TrimFMT (src/planners/trimfmt/), private to the planner. */
        namespace trimfmt
        {
            /** \brief Infinity, the cost of what is not reached. */
            constexpr double kInf = std::numeric_limits<double>::infinity();

            /** \brief Whether a leg was shot and whether a trim flies it. */
            enum ShotStatus : std::uint8_t
            {
                NotShot,
                Feasible,
                Infeasible
            };
            /** \brief Whether a leg's trajectory was collision-checked and how it came out. */
            enum CollisionStatus : std::uint8_t
            {
                Unchecked,
                Free,
                Blocked
            };

            /** \brief A shot between an ordered pair of positions departing at one time, kept for every later
                batch. */
            struct Leg
            {
                /** \brief The trim that flies the shot. */
                Attitude trim;
                /** \brief How long it flies (s). */
                double duration{0.0};
                /** \brief When the shot departs (s). */
                double departure{0.0};
                /** \brief The trim's moving-mass position x_p (m), for pricing changes without the model. */
                double mass{0.0};
                /** \brief A ShotStatus. */
                std::uint8_t status{NotShot};
                /** \brief A CollisionStatus. */
                std::uint8_t collision{Unchecked};
            };

            /** \brief The cheapest node attitude between an arriving and a leaving trim, and its cost. */
            struct Junction
            {
                /** \brief Whether any attitude joins the two trims within the change limits. */
                bool feasible{false};
                /** \brief The energy (J) of the two changes. */
                double cost{0.0};
                /** \brief The node attitude. */
                Attitude node;
            };

            /** \brief The counts that statistics() reports, summed over one solve(). */
            struct Counters
            {
                /** \brief Found chains that no longer flew at their true times. */
                std::size_t retimeFailures{0};
                /** \brief Near pairs out of an edge's reach, of the last edge building. */
                std::size_t pruned{0};
                /** \brief Shots made, and those a trim flies. */
                std::size_t shots{0}, shotsFeasible{0};
                /** \brief Shots asked for that were already made. */
                std::size_t cacheHits{0};
                /** \brief Collision checks, and the blocked ones. */
                std::size_t collisionChecks{0}, collisions{0};
                /** \brief Labels expanded. */
                std::size_t iterations{0};
            };

            /** \brief The problem as every part of the planner sees it (the vehicle, its energy, the planning flow,
                the environment, the goal and the start attitude) and what it asks of a single leg: its shot, its
                collision check and its junctions with the legs beside it. */
            class Problem
            {
            public:
                /** \brief Plan with the model, energy and limits of \a original in \a flow, shooting every edge from
                    its start's arrival time if \a timeAware, else from \a departure. */
                Problem(const ompl::base::SpaceInformationPtr &si, const TrimShooter &original, FlowFieldPtr flow,
                        bool timeAware, ShotMethod method, double maxDuration, unsigned int seeds, double departure);
                ~Problem();
                Problem(const Problem &) = delete;
                Problem &operator=(const Problem &) = delete;

                /** \brief The shooter settings for position-level shots: no environment and no change limits (both
                    are applied per node afterwards), the requested method and longest duration. */
                static ShooterSettings relaxed(ShooterSettings settings, ShotMethod method, double maxDuration,
                                               unsigned int seeds);

                /** \brief Whether one change within the limits takes attitude \a a to \a b. */
                bool compatible(const Attitude &a, const Attitude &b) const
                {
                    return std::abs(b.glideAngle - a.glideAngle) <= maxGlideChange_ &&
                           std::abs(wrapAngle(b.heading - a.heading)) <= maxHeadingChange_;
                }

                /** \brief Whether q -> r can be one edge: within the reach and at a slope some trim flies. */
                bool withinReach(const Eigen::Vector3d &q, const Eigen::Vector3d &r) const
                {
                    const double horizontal = (r - q).head<2>().norm();
                    const double vertical = std::abs(r.z() - q.z());
                    return (horizontal > 0.0 || vertical > 0.0) && horizontal <= reachHorizontal_ &&
                           vertical <= reachVertical_ && vertical >= slopeMin_ * horizontal;
                }

                /** \brief The still-water attitude from p towards q, clamped into the limits: a neutral starting
                    attitude for position-level shots that depends on the positions only. */
                Attitude towards(const Eigen::Vector3d &p, const Eigen::Vector3d &q) const;
                /** \brief Shoot \a leg from \a from to \a to at its departure time: its trim, duration, mass and
                    status. */
                void shoot(const Eigen::Vector3d &from, const Eigen::Vector3d &to, Leg &leg) const;
                /** \brief Whether an integrated leg stays within the bounds and clear of the environment. */
                bool pathFree(const Trajectory &path) const;
                /** \brief pathFree() of \a leg flown from \a from. */
                bool trajectoryFree(const Eigen::Vector3d &from, const Leg &leg) const;
                /** \brief The node between trims \a in and \a out at depth \a depth. The leaving trim itself when both
                    limits allow it, which the triangle inequality of every change cost makes optimal; otherwise the
                    cheapest of the attitudes at the limits of either trim and at the glide-angle bounds, with the
                    heading turned as far towards \a out as the limit from \a in allows. */
                Junction junction(const Leg &in, const Leg &out, double depth) const;
                /** \brief The distance from \a p to the goal region (the GliderGoal's horizontal one when it takes
                    any depth). */
                double goalDistance(const Eigen::Vector3d &p);

                /** \brief The space information planned in. */
                ompl::base::SpaceInformationPtr si_;
                /** \brief Its state space. */
                const GliderTrimStateSpace *space_;
                /** \brief The vehicle. */
                GliderModel model_;
                /** \brief Its energy model. */
                EnergyModel energy_;
                /** \brief The planning flow. */
                FlowFieldPtr flow_;
                /** \brief The environment (seabed, obstacles), if any. */
                EnvironmentPtr env_;
                /** \brief The largest glide-angle change at a node (rad). */
                double maxGlideChange_;
                /** \brief The largest heading change at a node (rad). */
                double maxHeadingChange_;
                /** \brief How legs are integrated. */
                IntegratorSettings integrator_;
                /** \brief The position-level shooter (relaxed()). */
                TrimShooter shooter_;
                /** \brief The departure time (s). */
                double departure_;
                /** \brief Whether shots depart at their start's arrival time (else all at departure_). */
                bool timeAware_;
                /** \brief The rounding of a time-aware search's departure times (s). */
                double timeStep_{1.0};

                /** \brief The problem's goal. */
                const ompl::base::Goal *goal_{nullptr};
                /** \brief The goal as a GliderGoal, or null. */
                const GliderGoal *gliderGoal_{nullptr};
                /** \brief The attitude with which positions are tested as states. */
                Attitude probeAttitude_;
                /** \brief The start's attitude. */
                Attitude startAttitude_;
                /** \brief An edge's reach (m) and the least slope a single trim flies. */
                double reachHorizontal_{0.0}, reachVertical_{0.0}, slopeMin_{0.0};
                /** \brief The depth band (m). */
                double top_{0.0}, bottom_{0.0};
                /** \brief A state to test positions with (single-threaded use only). */
                ompl::base::State *scratch_;
            };
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
