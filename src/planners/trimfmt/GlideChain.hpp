#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_GLIDE_CHAIN_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_GLIDE_CHAIN_

#include <cstddef>
#include <optional>
#include <vector>
#include <ompl/base/PlannerTerminationCondition.h>
#include "LowerBound.hpp"
#include "Problem.hpp"
#include "ompl_glider/steer/ArrivalMap.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief One glide of a glide chain: where it ends, and the trim and duration that fly it. */
            struct GlideLeg
            {
                /** \brief Where the glide ends. */
                Eigen::Vector3d end;
                /** \brief The trim and duration that fly it. */
                PlanLeg leg;
            };

            /** \brief Glide chains: glides flown towards the goal in the planning flow, whose consecutive end points
                are edges by construction. */
            class GlideChain
            {
            public:
                /** \brief Chains in \a problem, priced with \a bound's hotel load and pump. */
                GlideChain(Problem &problem, const LowerBound &bound) : problem_(problem), bound_(bound) {}

                /** \brief Lead the chains along \a guide's way (null: the bearing to the goal), aiming \a ahead
                    metres along it. */
                void setGuide(const ArrivalMap *guide, double ahead)
                {
                    guide_ = guide;
                    guideAhead_ = ahead;
                }

                /** \brief The end points of up to \a legs glides flown from \a p at time \a t, arriving in \a first,
                    towards the goal (none without a GliderGoal or a depth band). Each glide takes the trim whose
                    ground velocity in the local flow points at the goal for the least energy per metre of progress
                    (hotel load and its share of a full-band pump) among those the change limits allow from the last
                    leg (turned as far as they allow when the goal's bearing lies beyond them), dives or climbs to the
                    far side of the band (or for the longest edge), and is integrated in the planning flow, so that
                    every pair of consecutive points is an edge some trim flies by construction. Uniform positions
                    join by such an edge only when their ground-frame slope lies in the narrow band a current leaves
                    (see docs/thesis-reproduction.md), so without these chains a current near the glider's speed
                    leaves the graph without a path. A glide that leaves the bounds or meets the seabed or an obstacle
                    on its way is halved (a few times) before the chain stops there. */
                std::vector<GlideLeg> fly(Eigen::Vector3d p, double t, const Attitude &first, std::size_t legs,
                                          const ompl::base::PlannerTerminationCondition &ptc);

            private:
                /** \brief The trim of the next glide, its vertical rate and its progress along the bearing. */
                struct Choice
                {
                    std::optional<Attitude> trim;
                    double rate{0.0};
                    double ground{0.0};
                };

                /** \brief Where a chain at \a p aims: the guide's way on, else the goal. */
                Eigen::Vector2d target(const Eigen::Vector3d &p) const;
                /** \brief The trim of the next glide along \a along in the local \a flow, diving if \a sign < 0,
                    within \a reach times the change limits of \a previous. */
                Choice chooseTrim(const Eigen::Vector2d &along, const Eigen::Vector3d &flow, double sign, double reach,
                                  const Attitude &previous) const;
                /** \brief Where the glide in \a trim from \a p at \a t for \a duration ends, shortened (\a duration and
                    \a turns updated) until it stays in the bounds and the valid water, or nothing. */
                std::optional<Eigen::Vector3d> flyGlide(const Eigen::Vector3d &p, double t, const Attitude &trim,
                                                        double &duration, bool &turns);

                Problem &problem_;
                const LowerBound &bound_;
                /** \brief The earliest-arrival lattice that leads the chains in strong currents, or null. */
                const ArrivalMap *guide_{nullptr};
                /** \brief How far ahead on the guide's way a chain aims (m): about one glide. */
                double guideAhead_{0.0};
            };
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
