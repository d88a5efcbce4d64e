#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_LOWER_BOUND_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_LOWER_BOUND_

#include <optional>
#include <string>
#include "Problem.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief A lower bound on the energy per metre of horizontal progress of any stretch between two pumps.
                A half-yo of depth span d at glide angle gamma advances at most d (V cos + c) / (V sin - w) and takes
                at least d / (V sin - w); its share of the pump at the bottom z is eta g m_b z / 2, and z / (z - top)
                is smallest at the bottom of the band. So every metre costs at least
                min over gamma of [hotel + eta g m_b bottom (V sin - w) / (2 band)] / (V cos + c). */
            double pairedCostPerMetre(const GliderModel &model, const EnergyCoefficients &c, double top, double bottom,
                                      double current, double vertical);

            /** \brief A one-line proof that no plan reaches the goal, or "": in a steady uniform current c every
                plan's mean horizontal ground velocity lies in the disk of radius u around c, u the top horizontal
                speed through the water over the trims the model allows (a dense scan, 1 % above its maximum), since
                each leg flies one such trim. The goal region is seen from the start within the cone of half-angle
                asin(tolerance / distance) about its bearing; if the disk stays at least u from that cone, no mix of
                trims, durations and headings ends there. Other flows get no proof. */
            std::string uniformCurrentProof(const FlowField &flow, const GliderModel &model,
                                            const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                                            double tolerance);

            /** \brief The admissible lower bound on the energy still to pay (hotel load at the top ground speed, and
                the pumping that the depth band and the flattest glide force over the remaining distance). */
            class LowerBound
            {
            public:
                /** \brief A bound on \a problem's goal, its depth band and its least slope. */
                explicit LowerBound(const Problem &problem) : problem_(problem) {}

                /** \brief The admissible lower bound on the energy from position \a p, arriving in a dive if \a
                    diving, to the goal (0 without a GliderGoal). */
                double costToGo(const Eigen::Vector3d &p, bool diving) const;

                /** \brief The hotel load (W). */
                double hotelW_{0.0};
                /** \brief The top horizontal ground speed (m/s): top speed through the water plus the strongest
                    current. */
                double groundSpeed_{1.0};
                /** \brief The top vertical speed over the ground (m/s). */
                double verticalSpeed_{1.0};
                /** \brief The top speed over the ground (m/s). */
                double speedMax_{1.0};
                /** \brief pairedCostPerMetre() (J/m). */
                double perMetre_{0.0};
                /** \brief The pump's energy per metre of depth (J/m). */
                double pumpPerDepth_{0.0};
                /** \brief The top horizontal speed through the water (m/s). */
                double horizontalMax_{0.0};
                /** \brief The horizontal current of a steady uniform flow (which tightens the bound), else
                    nothing. */
                std::optional<Eigen::Vector2d> uniformCurrent_;

            private:
                const Problem &problem_;
            };
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
