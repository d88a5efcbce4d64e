#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_LABEL_SEARCH_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_LABEL_SEARCH_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <vector>
#include "LowerBound.hpp"
#include "PairGraph.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief The search over edge labels (one per edge: the cheapest arrival by it, with its trim and time):
                FMT*'s cost-ordered, lazy wavefront ordered by cost plus the lower bound, which shoots an edge only
                when its optimistic key comes up and collision-checks only the chains it takes. */
            class LabelSearch
            {
            public:
                /** \brief A search on \a graph of \a problem, ordered with \a bound. */
                LabelSearch(Problem &problem, PairGraph &graph, const LowerBound &bound, Counters &counters)
                    : problem_(problem), graph_(graph), bound_(bound), counters_(counters)
                {
                }

                /** \brief The cheapest collision-free chain on the current pairs: A* that trusts unchecked edges,
                    then checks the chain it found and searches again without the blocked ones (Lazy PRM). Open water
                    needs one pass; after a few blocked chains (dunes, islands) every expanded edge is checked as it
                    is taken. */
                std::optional<double> search(const ompl::base::PlannerTerminationCondition &ptc);

                /** \brief The leg edge \a e's label arrives by. */
                const Leg &labelLegOf(std::size_t e) const { return graph_.legs_[labelLeg_[e]]; }

                /** \brief Per edge label, its cost (J). */
                std::vector<double> cost_;
                /** \brief Per edge label, the leg it arrives by. */
                std::vector<std::uint32_t> labelLeg_;
                /** \brief Per edge label, when it arrives (s). */
                std::vector<double> time_;
                /** \brief Per edge label, the edge before it (-1: the start). */
                std::vector<int> parent_;
                /** \brief Per edge label, whether the last search expanded it. */
                std::vector<std::uint8_t> expanded_;
                /** \brief The cost of the last search's goal label. */
                double terminalCost_{kInf};
                /** \brief The edge of the last search's goal label (-1: none). */
                int terminalEdge_{-1};
                /** \brief The expanded edge nearest the goal (-1: none). */
                int nearestEdge_{-1};
                /** \brief The distance from nearestEdge_'s end to the goal. */
                double nearestDistance_{kInf};
                /** \brief The best chain's energy of earlier batches: the search prunes everything above it. */
                double incumbent_{kInf};
                /** \brief The weight of the lower bound in the search's order (1: A*, the cheapest chain first). */
                double weight_{1.0};
                /** \brief Whether the termination condition ended a search. */
                bool interrupted_{false};

            private:
                /** \brief A queue entry: a label, an unshot edge waiting for its shot, or a goal label. */
                struct Entry
                {
                    enum Kind : std::uint8_t
                    {
                        Label,
                        Pending,
                        Terminal
                    };
                    double f;
                    std::uint32_t id;
                    Kind kind;
                    bool operator>(const Entry &o) const
                    {
                        return f > o.f || (f == o.f && (kind > o.kind || (kind == o.kind && id > o.id)));
                    }
                };
                /** \brief An unshot edge \a edge out of label \a parent (of cost \a parentCost then), by leg \a leg. */
                struct Pending
                {
                    std::uint32_t edge;
                    int parent;
                    double parentCost;
                    std::uint32_t leg;
                };

                /** \brief One A* over edge labels of the current candidate pairs (see the class), checking every
                    expanded edge if \a eager. Returns the terminal cost, or nothing; sets interrupted_ if \a ptc
                    ended it. */
                std::optional<double> searchOnce(const ompl::base::PlannerTerminationCondition &ptc, bool eager);
                /** \brief Reset the labels the last pass touched and grow them to the edges; false if \a ptc fired. */
                bool resetLabels(const ompl::base::PlannerTerminationCondition &ptc);
                /** \brief Nothing at or above the best chain of this search or of earlier batches can improve on
                    it. */
                double bound() const { return std::min(terminalCost_, incumbent_); }
                /** \brief Label edge \a e with cost \a c after label \a parent, by leg \a leg, if it is cheaper and
                    can still beat the bound. */
                void relax(std::size_t e, double c, int parent, std::uint32_t leg);
                /** \brief Offer edge \a next after label \a parent of cost \a g, arriving by \a in (null: the
                    start): queued if its leg is unshot, else relaxed at the cost of the junction. */
                void offer(std::size_t next, double g, int parent, const Leg *in);
                /** \brief offer() every edge out of position \a q. */
                void offerAll(int q, double g, int parent, const Leg *in);
                /** \brief Shoot the run of pending edges at the top of the queue and offer them again; false if \a ptc
                    fired. */
                bool shootPending(const ompl::base::PlannerTerminationCondition &ptc);
                /** \brief Expand the label of queue entry \a top. */
                void expand(const Entry &top, bool eager);
                /** \brief Collision-check the leg of edge \a e's label along its integrated trajectory. */
                void check(std::size_t e);
                /** \brief LowerBound::costToGo() at the end of edge \a e, whose leg is shot. */
                double costToGo(std::size_t e) const;
                /** \brief Whether an edge arriving at \a q in \a trim ends the plan, and the final change's cost. */
                std::optional<double> arrival(int q, const Attitude &trim);
                /** \brief When the search shoots an edge out of label \a parent (-1: the start): the parent's arrival
                    time rounded to the time step from the departure, or the departure in a frozen search. */
                double departureAfter(int parent) const;
                /** \brief Mark the search interrupted; returns nothing. */
                std::optional<double> interrupt();

                Problem &problem_;
                PairGraph &graph_;
                const LowerBound &bound_;
                Counters &counters_;
                /** \brief The edges whose labels the last pass set. */
                std::vector<std::size_t> touched_;
                std::vector<Pending> pending_;
                std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
            };
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
