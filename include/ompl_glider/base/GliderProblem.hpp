#ifndef OMPL_GLIDER_BASE_GLIDER_PROBLEM_
#define OMPL_GLIDER_BASE_GLIDER_PROBLEM_

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <Eigen/Core>
#include <optional>
#include "ompl_glider/base/GliderSetup.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/model/GliderModel.hpp"
#include "ompl_glider/model/ProblemKind.hpp"
#include "ompl_glider/model/VehicleState.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Which SpaceInformation a planner runs on. */
        enum class SetupKind
        {
            /** \brief ompl::base::SpaceInformation with GliderValidityChecker and TrimMotionValidator (edges are
                shots). */
            Geometric,
            /** \brief ompl::control::SpaceInformation with trims as controls, propagated by the glider ODE. */
            Control
        };

        /** \brief "geometric" or "control". */
        const char *toString(SetupKind kind);

        /** \brief A planning query in plain terms, for a glider or a surface vessel: what a GliderProblem is built
            from. */
        struct GliderQuery
        {
            /** \brief The vehicle. */
            VehicleKind vehicle{VehicleKind::Glider};
            /** \brief The glider model with its glide-angle limits (unused for a surface vessel). */
            GliderModel glider;
            /** \brief Energy coefficients. */
            EnergyCoefficients energy;
            /** \brief Change limits and integration of the shots; its longest shot is a floor (see GliderProblem). */
            ShooterSettings shooter;
            /** \brief The flow the shots are integrated in (the planning flow). */
            FlowFieldPtr flow;
            /** \brief Bounds, seabed, islands, zones and land (never null). */
            EnvironmentPtr environment;
            /** \brief Start state (a surface vessel's at its depth). */
            VehicleState start;
            /** \brief Goal region. */
            GoalRegion goal;
            /** \brief What the plan minimises. */
            ObjectiveKind objective{ObjectiveKind::Energy};
            /** \brief Departure time (s) on the flow's clock. */
            double departureTime{0.0};
        };

        /** \brief A query's OMPL problem, built in one place for glider and vessel alike: the shared context (the
            state space, one ShotCache over the query's flow), and on it the SpaceInformation of either kind and
            the problem definition with its goal and objective. Plain data once built; planners made on its
            SpaceInformation share its cache. */
        class GliderProblem
        {
        public:
            /** \brief Build the shared context. For a glider: GliderTrimStateSpace over the bounds and a TrimShooter
                whose longest shot is at least a fifth of the bounds' diagonal at the top horizontal speed (an
                hour's glide is a tenth of a 1 km domain but 2% of a 100 km one, and long-edge planners would be
                capped on large domains). A surface vessel has no context. */
            explicit GliderProblem(GliderQuery query);

            /** \brief The query it was built from. */
            const GliderQuery &query() const { return query_; }
            /** \brief The shared context (no state space for a surface vessel). */
            const GliderContext &context() const { return context_; }
            /** \brief The diagonal (m) of the planning bounds. */
            double boundsDiagonal() const;

            /** \brief A set-up SpaceInformation of \a kind. Glider: makeGeometricSpaceInformation on the context, or
                makeControlSpaceInformation with a propagation step of 1/50 of the bounds' diagonal at the glider's
                top speed (so that a control path has tens of steps on any scale), held 1 to 30 steps. Surface
                vessel: the RealVectorStateSpace(2) of makeAsvQuery (geometric only; InputError for control). */
            ompl::base::SpaceInformationPtr spaceInformation(SetupKind kind) const;

            /** \brief The query on \a si: its start state, its goal (a GliderGoal with the goal's radius, depth rule
                and attitude; a vessel's goal disc) and, for a glider, the objective on the shared cache. With \a
                anyStartAttitude a start attitude the glider cannot hold steadily is replaced by the steepest
                full-ballast dive (for planners that choose the first trim themselves). */
            ompl::base::ProblemDefinitionPtr problemDefinition(const ompl::base::SpaceInformationPtr &si,
                                                               bool anyStartAttitude = false) const;

        private:
            GliderQuery query_;
            GliderContext context_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
