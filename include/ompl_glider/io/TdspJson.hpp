#ifndef OMPL_GLIDER_IO_TDSP_JSON_
#define OMPL_GLIDER_IO_TDSP_JSON_

#include <cstddef>
#include <string>
#include <vector>
#include "ompl_glider/tdsp/PfTdspSolver.hpp"
#include "ompl_glider/tdsp/TimeDependentGraph.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A path query of a TDSP problem file: start node and departure time. */
        struct TdspQuery
        {
            /** \brief Start node index. */
            std::size_t from;
            /** \brief Departure time (s). */
            double departure;
        };

        /** \brief A best-departure query: start node and the window of admissible departure times. */
        struct TdspWindow
        {
            /** \brief Start node index. */
            std::size_t from;
            /** \brief Earliest departure (s). */
            double earliest;
            /** \brief Latest departure (s). */
            double latest;
        };

        /** \brief A TDSP problem as read from the graph JSON of issue 6 (see docs/tdsp.md). */
        struct TdspProblem
        {
            /** \brief The graph with its goals. */
            TimeDependentGraph graph;
            /** \brief Path queries, in file order. */
            std::vector<TdspQuery> queries;
            /** \brief Departure windows, in file order. */
            std::vector<TdspWindow> windows;
        };

        /** \brief Parse a problem from JSON text; \a source names it in errors. Throws InputError with one line
            "SOURCE: key: problem" naming the edge or node for: syntax errors, missing keys, unknown or duplicate
            nodes, negative, non-finite or non-ascending times, non-positive travel times, length mismatches, no
            goals, and queries or windows from unknown nodes or with bad times. */
        TdspProblem parseTdspProblem(const std::string &text, const std::string &source);

        /** \brief Read and parse a problem file (see parseTdspProblem). */
        TdspProblem readTdspProblem(const std::string &path);

        /** \brief The result JSON of issue 6 for a solved problem: convergence, iterations, solve time, every
            node's travel time and policy from t = 0 on (null = unreachable / no move), then the query and window
            answers in input order. Numbers are written with 15 significant digits, which gives back decimal
            inputs exactly and hides the last-bit noise of binary arithmetic. */
        std::string writeTdspResult(const TdspProblem &problem, const PfTdspSolver &solver, double solveSeconds);
    }  // namespace glider
}  // namespace ompl

#endif
