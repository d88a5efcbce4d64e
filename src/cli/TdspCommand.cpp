// `ompl_glider tdsp --graph G.json --out R.json`: solve a time-dependent graph with the PF-TDSP solver and write
// every node's travel time and policy plus the answers to the file's queries (formats: docs/tdsp.md).
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>
#include "ompl_glider/cli/Commands.hpp"
#include "ompl_glider/io/TdspJson.hpp"
#include "ompl_glider/tdsp/PfTdspSolver.hpp"
#include "ompl_glider/util/AtomicFile.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            struct TdspOptions
            {
                std::string graph;
                std::string out;
                std::size_t maxIterations{100000};
            };

            void runTdsp(const TdspOptions &options)
            {
                const TdspProblem problem = readTdspProblem(options.graph);
                PfTdspSolver solver(problem.graph);
                const auto start = std::chrono::steady_clock::now();
                solver.solve(options.maxIterations);
                const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                writeFileAtomically(options.out, writeTdspResult(problem, solver, seconds));
                std::cout << "tdsp: " << problem.graph.numNodes() << " nodes, " << problem.graph.numEdges()
                          << " edges: " << (solver.converged() ? "converged" : "NOT converged") << " after "
                          << solver.iterations() << " iterations, " << solver.totalBreakpoints() << " breakpoints, "
                          << seconds << " s -> " << options.out << "\n";
                if (!solver.converged())
                    std::cerr << "ompl_glider tdsp: warning: iteration cap " << options.maxIterations
                              << " reached; travel times are upper bounds\n";
            }
        }  // namespace

        void addTdspCommand(CLI::App &app)
        {
            auto options = std::make_shared<TdspOptions>();
            auto *sub = app.add_subcommand(
                "tdsp", "Time-optimal policies on a time-dependent graph with piecewise-constant edge times (PF-TDSP)");
            sub->add_option("--graph", options->graph, "graph JSON (nodes, goals, edges, queries, departure_windows)")
                ->required();
            sub->add_option("--out", options->out, "result JSON to write")->required();
            sub->add_option("--max-iterations", options->maxIterations, "iteration cap")
                ->default_val(options->maxIterations)
                ->check(CLI::PositiveNumber);
            sub->callback([options] { runTdsp(*options); });
        }
    }  // namespace glider
}  // namespace ompl
