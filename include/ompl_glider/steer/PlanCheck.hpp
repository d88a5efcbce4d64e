#ifndef OMPL_GLIDER_STEER_PLAN_CHECK_
#define OMPL_GLIDER_STEER_PLAN_CHECK_

#include <string>
#include <vector>
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/model/GliderModel.hpp"
#include "ompl_glider/steer/Integrate.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Where a plan must start and end. */
        struct PlanCheckTarget
        {
            /** \brief The start position (m). */
            Eigen::Vector3d start{Eigen::Vector3d::Zero()};
            /** \brief The goal position (m). */
            Eigen::Vector3d goal{Eigen::Vector3d::Zero()};
            /** \brief Goal radius (m). */
            double goalTolerance{1.0};
            /** \brief If true, only x and y are compared with the goal. */
            bool goalAnyDepth{false};
        };

        /** \brief Tolerances of the consistency check, and its own integrator (deliberately tighter than a
            planner's, so that the check does not share the planner's integration error). */
        struct PlanCheckSettings
        {
            /** \brief Integration used to re-simulate every segment. */
            IntegratorSettings integrator{1e-9, 1e-9, 0.5, 10.0};
            /** \brief A segment lands within max(landingAbs, landingRel * its length) of its 'to' (m, -). */
            double landingAbs{1.0};
            /** \brief See landingAbs. */
            double landingRel{0.005};
            /** \brief Largest gap in space (m) between consecutive pieces of the chain. */
            double gapTolerance{1e-6};
            /** \brief Largest gap in time (s) between consecutive pieces of the chain. */
            double timeTolerance{1e-6};
            /** \brief Largest difference (J) between the plan's energy terms and their recomputation, plus this
                fraction of the total. */
            double energyAbs{1e-6};
            /** \brief See energyAbs. */
            double energyRel{1e-9};
        };

        /** \brief What the check found. */
        struct PlanCheckReport
        {
            /** \brief One line per violation; empty when the plan is consistent. */
            std::vector<std::string> problems;
            /** \brief Largest landing error of a re-integrated segment over its allowance (<= 1 passes). */
            double worstLandingRatio{0.0};
            /** \brief Largest landing error (m). */
            double worstLandingError{0.0};
            /** \brief Distance from the last waypoint to the goal (m, horizontal when any depth counts). */
            double goalDistance{0.0};
            /** \brief The energy recomputed transition by transition from the waypoints and segments. */
            EnergyBreakdown recomputedEnergy;
            /** \brief True if no problem was found. */
            bool ok() const { return problems.empty(); }
            /** \brief The problems joined by "; ", or "consistent". */
            std::string summary() const;
        };

        /** \brief The consistency check of a glider plan (issue 5): every segment re-integrated in \a flow from its
            'from' at its start time lands within the allowance of its 'to'; segments chain without gaps in space or
            time through the waypoints; every trim admits a steady glide; the plan starts at the start and ends within
            the goal tolerance; and energy recomputed from the chain (each transition and the hotel load separately)
            matches the plan's breakdown. */
        PlanCheckReport checkPlan(const Plan &plan, const FlowField &flow, const GliderModel &model,
                                  const EnergyModel &energy, const PlanCheckTarget &target,
                                  const PlanCheckSettings &settings = PlanCheckSettings());
    }  // namespace glider
}  // namespace ompl

#endif
