#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_IMPL_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_IMPL_

#include <chrono>
#include <memory>
#include <optional>
#include <vector>
#include "GlideChain.hpp"
#include "LabelSearch.hpp"
#include "LowerBound.hpp"
#include "PairGraph.hpp"
#include "Problem.hpp"
#include "Retiming.hpp"
#include "Sampler.hpp"
#include "ompl_glider/planners/TrimFMT.hpp"
#include "ompl_glider/steer/ArrivalMap.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The parts of one solve() (src/planners/trimfmt/) and the state of its batches. */
        struct TrimFMT::Impl
        {
            /** \brief Plan with the model, energy and limits of \a original in \a flow, shooting every edge from its
                start's arrival time if \a timeAware, else from \a departure. */
            Impl(const ompl::base::SpaceInformationPtr &si, const TrimShooter &original, FlowFieldPtr flow,
                 bool timeAware, ShotMethod method, double maxDuration, unsigned int seeds, double departure,
                 unsigned int threads)
                : problem_(si, original, std::move(flow), timeAware, method, maxDuration, seeds, departure),
                  bound_(problem_),
                  graph_(problem_, counters_, threads),
                  search_(problem_, graph_, bound_, counters_),
                  glides_(problem_, bound_)
            {
            }

            ~Impl()
            {
                for (ompl::base::State *s : states_)
                    si().freeState(s);
            }

            /** \brief The space information planned in. */
            const ompl::base::SpaceInformation &si() const { return *problem_.si_; }

            /** \brief \a v as an OMPL state, owned by the Impl. */
            const ompl::base::State *state(const VehicleState &v)
            {
                states_.push_back(si().allocState());
                problem_.space_->fromVehicleState(v, states_.back());
                return states_.back();
            }

            /** \brief The start position. */
            const Eigen::Vector3d &start() const { return graph_.positions_[graph_.start_]; }

            /** \brief The chain the last search found to the goal, or to the reached node nearest it. */
            TrimFMTSolution chainTo(int last, bool exact) const
            {
                return trimfmt::chainTo(problem_, search_, graph_, last, exact);
            }

            /** \brief The counts of statistics(). */
            trimfmt::Counters counters_;
            /** \brief The problem as the parts see it. */
            trimfmt::Problem problem_;
            /** \brief The energy lower bound. */
            trimfmt::LowerBound bound_;
            /** \brief The positions, pairs and shots. */
            trimfmt::PairGraph graph_;
            /** \brief The search over edge labels. */
            trimfmt::LabelSearch search_;
            /** \brief The glide chains. */
            trimfmt::GlideChain glides_;
            /** \brief The batches' positions, made once the settings are chosen. */
            std::optional<trimfmt::Sampler> batchSampler_;
            /** \brief The earliest-arrival lattice that leads the glide chains and the route's samples in strong
                currents; none where the straight route serves. */
            std::unique_ptr<ArrivalMap> guide_;
            /** \brief The states handed to OMPL (the path, the planner data). */
            std::vector<ompl::base::State *> states_;

            /** \brief When the solve started. */
            std::chrono::steady_clock::time_point started_;
            /** \brief The bound on the duration (s) from the fastest arrival, or 0. */
            double durationBound_{0.0};
            /** \brief Glides a glide chain may fly (0: none, on a grid). */
            std::size_t chainLegs_{0};
            /** \brief Positions drawn, batches done, batches in a row without improvement, and the positions at the
                last improvement. */
            std::size_t sampled_{0}, batches_{0}, stall_{0}, positionsAtImprovement_{0};
            /** \brief The refinement's spread (a fraction of the spacing), and the nearest distance to the goal
                before the last batch. */
            double spread_{1.0}, nearestBefore_{trimfmt::kInf};
            /** \brief The nearest distance to the goal of a kept chain, and when the first solution came (s; -1:
                none). */
            double bestNearest_{trimfmt::kInf}, firstSolution_{-1.0};
            /** \brief The best chain to the goal, and the chain to the reached node nearest it. */
            std::optional<TrimFMTSolution> best_, nearest_;
            /** \brief Whether a search found the best chain (else it is the glide chain, or none). */
            bool searched_{false};

            /** \brief Seconds since the solve started. */
            double elapsed() const
            {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
            }
        };
    }  // namespace glider
}  // namespace ompl

#endif
