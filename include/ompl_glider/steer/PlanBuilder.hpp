#ifndef OMPL_GLIDER_STEER_PLAN_BUILDER_
#define OMPL_GLIDER_STEER_PLAN_BUILDER_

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
        /** \brief One leg of a chain of node states: the trim held and for how long. */
        struct PlanLeg
        {
            /** \brief The trim (glide angle, heading, ballast) held throughout the leg. */
            Attitude trim;
            /** \brief How long the trim is held (s). */
            double duration{0.0};
        };

        /** \brief Turns a chain node 0 -> leg 0 -> node 1 -> ... into a Plan: waypoints at the node states and times,
            segments from node i to node i+1 holding leg i's trim, the trajectory integrated segment by segment in the
            flow, and the energy of the whole chain under the pinned EnergyModel (EnergyModel::edge per segment). */
        class PlanBuilder
        {
        public:
            /** \brief Build for a glider model, the energy model, the flow the plan was made in, and the settings of
                the integration that produces the trajectory. */
            PlanBuilder(const GliderModel &model, const EnergyModel &energy, FlowFieldPtr flow,
                        const IntegratorSettings &settings = IntegratorSettings());

            /** \brief The plan of a chain departing at \a departureTime (s). Requires nodes.size() == legs.size() + 1
                (throws std::invalid_argument otherwise). Segment i starts at node i's position and its 'to' is node
                i+1's position; the trajectory is the integration of each leg, which lands on 'to' to within the
                shooter's tolerance. Fields other than the chain, energy and trajectory (solved, planner, stats, ...)
                are left for the caller. */
            Plan build(const std::vector<VehicleState> &nodes, const std::vector<PlanLeg> &legs,
                       double departureTime) const;

        private:
            GliderModel model_;
            EnergyModel energy_;
            FlowFieldPtr flow_;
            IntegratorSettings settings_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
