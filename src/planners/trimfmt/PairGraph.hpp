#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_PAIR_GRAPH_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_PAIR_GRAPH_

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>
#include <ompl/base/PlannerTerminationCondition.h>
#include "Problem.hpp"
#include "ompl_glider/util/ThreadPool.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief No leg attached to an edge yet. */
            constexpr std::uint32_t kNoLeg = std::numeric_limits<std::uint32_t>::max();

            /** \brief The positions of all batches, the candidate pairs among them (edges) and the cache of their
                shots (legs), one per pair and departure time, kept for every later batch. */
            class PairGraph
            {
            public:
                /** \brief The graph of \a problem, shooting in a pool of \a threads threads. */
                PairGraph(Problem &problem, Counters &counters, unsigned int threads)
                    : problem_(problem), counters_(counters), pool_(threads)
                {
                }

                /** \brief Add a position unless it is invalid or known; returns its index or -1. */
                int addPosition(const Eigen::Vector3d &p);
                /** \brief The candidate pairs of all positions (CSR, each position's targets ascending), legs of
                    earlier batches reattached by merging with the previous lists. Returns false if \a ptc fired.
                    Buckets on the horizontal reach keep it linear in the pairs. */
                bool buildEdges(const ompl::base::PlannerTerminationCondition &ptc);
                /** \brief Give edge \a e (out of position \a p) a new leg departing at \a departure. */
                void attachLeg(int p, std::size_t e, double departure);
                /** \brief The leg of edge \a e (attached) departing at \a departure, made unshot on first request.
                    The key is the departure rounded to the time step (LabelSearch::departureAfter()): every label
                    at a position arrives at its own time, and a key of exact times would shoot every pair again for
                    each of them, the pairs no trim connects above all, most of a batch's shots. A leg shot at the
                    rounded time misses its target at the true one by the flow's change over half a step, so the
                    chain found is flown again at its true times (retimed) before it becomes a plan. */
                std::uint32_t legAt(std::size_t e, double departure);
                /** \brief Shoot the listed legs in parallel; false if \a ptc stopped it (done shots are kept, an
                    unfinished one stays NotShot). */
                bool shootLegs(const std::vector<std::uint32_t> &todo,
                               const ompl::base::PlannerTerminationCondition &ptc);
                /** \brief The distance from position \a q to the goal. */
                double goalDistance(int q) { return problem_.goalDistance(positions_[q]); }

                /** \brief Run \a work(i) for i in [0, n) in the pool; false if \a ptc stopped it (each worker polls
                    it before an item, so a stop costs at most one item per thread). */
                template <typename Work>
                bool runCancellable(std::size_t n, const ompl::base::PlannerTerminationCondition &ptc, const Work &work)
                {
                    return pool_.run(
                        n, [&](std::size_t i) { work(i); }, [&] { return static_cast<bool>(ptc()); });
                }

                /** \brief Threads that shoot. */
                unsigned int threads() const { return pool_.size(); }

                /** \brief The index of the start position, or -1. */
                int start_{-1};
                /** \brief The positions of all batches. */
                std::vector<Eigen::Vector3d> positions_;
                /** \brief Per position, whether it lies in the GliderGoal's region. */
                std::vector<std::uint8_t> goalAt_;
                /** \brief The legs (shots) of all pairs and departure times. */
                std::vector<Leg> legs_;
                /** \brief Per leg, its pair of positions. */
                std::vector<std::pair<int, int>> legEnds_;
                /** \brief Per position, the first of its edges (CSR; one past the last position ends the last). */
                std::vector<std::size_t> begin_;
                /** \brief Per edge, its target position. */
                std::vector<int> to_;
                /** \brief Per edge, its pair's first leg; legs_ and legEnds_ share its indices. */
                std::vector<std::uint32_t> leg_;

            private:
                Problem &problem_;
                Counters &counters_;
                ThreadPool pool_;
                std::map<std::array<double, 3>, int> positionIndex_;
                /** \brief The other departure times' legs of a pair, keyed by (first leg, departure). */
                std::map<std::pair<std::uint32_t, double>, std::uint32_t> timedLegs_;
            };
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
