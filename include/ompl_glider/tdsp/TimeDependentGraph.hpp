#ifndef OMPL_GLIDER_TDSP_TIME_DEPENDENT_GRAPH_
#define OMPL_GLIDER_TDSP_TIME_DEPENDENT_GRAPH_

#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>
#include "ompl_glider/tdsp/PiecewiseConstant.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A time-dependent directed graph (thesis 3.3.1): named nodes, goal nodes, and edges whose travel
            time is a PiecewiseConstant function of the departure time. Self-loops and parallel edges are allowed;
            waiting in place is possible only through an explicit edge. */
        class TimeDependentGraph
        {
        public:
            /** \brief One directed edge. */
            struct Edge
            {
                /** \brief Tail node index. */
                std::size_t from;
                /** \brief Head node index. */
                std::size_t to;
                /** \brief Travel time as a function of departure time (+infinity = not traversable). */
                PiecewiseConstant travelTime;
            };

            /** \brief Add a node and return its index. Throws std::invalid_argument if the name is taken. */
            std::size_t addNode(const std::string &name);

            /** \brief Add an edge and return its index. Throws std::invalid_argument for an unknown node or a
                finite travel time that is not > 0. */
            std::size_t addEdge(std::size_t from, std::size_t to, PiecewiseConstant travelTime);

            /** \brief Mark a node as a goal (travel time 0, no policy). */
            void addGoal(std::size_t node);

            /** \brief Number of nodes. */
            std::size_t numNodes() const { return names_.size(); }

            /** \brief Number of edges. */
            std::size_t numEdges() const { return edges_.size(); }

            /** \brief Edge by index. */
            const Edge &edge(std::size_t e) const { return edges_[e]; }

            /** \brief Indices of the edges leaving \a node, in insertion order. */
            const std::vector<std::size_t> &outEdges(std::size_t node) const { return out_[node]; }

            /** \brief Node name. */
            const std::string &name(std::size_t node) const { return names_[node]; }

            /** \brief Node index by name, if any. */
            std::optional<std::size_t> findNode(const std::string &name) const;

            /** \brief True for goal nodes. */
            bool isGoal(std::size_t node) const { return goal_[node]; }

            /** \brief The goal nodes, in the order they were added. */
            const std::vector<std::size_t> &goals() const { return goals_; }

            /** \brief Smallest finite edge travel time (+infinity if none). */
            double minTravelTime() const;

            /** \brief Latest breakpoint over all edges: from it on every edge is constant (0 without edges). */
            double lastBreakpoint() const;

            /** \brief The graph with every breakpoint rounded to the nearest multiple of \a step and every finite
                travel time rounded up to a positive multiple (pieces that rounding empties disappear). \a step must
                be a power of two (e.g. 64 s or 2^-6 day), so that all later sums stay exact in double and every
                travel-time function has breakpoints only on the lattice: at most (horizon / step + 1) pieces. This
                bounds the solver's work on graphs whose real-valued edge times make the exact functions grow
                combinatorially; the answers are exact for the rounded graph. Throws std::invalid_argument for any
                other step. */
            TimeDependentGraph quantized(double step) const;

            /** \brief Earliest breakpoint over all edges: before it no edge can be taken (0 without edges). */
            double firstBreakpoint() const;

        private:
            std::vector<std::string> names_;
            std::unordered_map<std::string, std::size_t> index_;
            std::vector<Edge> edges_;
            std::vector<std::vector<std::size_t>> out_;
            std::vector<bool> goal_;
            std::vector<std::size_t> goals_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
