// `ompl_glider tdsp --graph G.json --out R.json`: solve a time-dependent graph with the PF-TDSP solver and write
// every node's travel time and policy plus the answers to the file's queries (formats: docs/tdsp.md).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include "ompl_glider/cli/Commands.hpp"
#include "ompl_glider/io/TdspJson.hpp"
#include "ompl_glider/tdsp/PfTdspSolver.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"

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
                std::size_t maxBreakpoints{20000000};
                double resolution{0.0};
            };

            void runTdsp(const TdspOptions &options)
            {
                TdspProblem problem = readTdspProblem(options.graph);
                if (options.resolution > 0.0)
                {
                    int exponent = 0;
                    if (std::frexp(options.resolution, &exponent) != 0.5)
                        throw InputError("--resolution " + std::to_string(options.resolution) +
                                         ": must be a power of two (e.g. 64, 1 or 0.015625) so that sums stay exact");
                    problem.graph = problem.graph.quantized(options.resolution);
                }
                PfTdspSolver solver(problem.graph);
                PfTdspSolver::Options solverOptions;
                solverOptions.maxIterations = options.maxIterations;
                solverOptions.maxBreakpoints = options.maxBreakpoints;
                const auto start = std::chrono::steady_clock::now();
                solver.solve(solverOptions);
                const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                if (solver.status() == PfTdspSolver::Status::BreakpointCap)
                    throw InputError(options.graph + ": the travel-time functions outgrew " +
                                     std::to_string(options.maxBreakpoints) + " breakpoints after " +
                                     std::to_string(solver.iterations()) +
                                     " iterations; round the graph's times with --resolution STEP (a power of two, "
                                     "e.g. 64 or 0.015625) or raise --max-breakpoints");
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
            sub->add_option("--max-breakpoints", options->maxBreakpoints,
                            "budget for the pieces of all travel-time functions (about 32 bytes each)")
                ->default_val(options->maxBreakpoints)
                ->check(CLI::PositiveNumber);
            sub->add_option("--resolution", options->resolution,
                            "round breakpoints to and travel times up to multiples of this power of two (same unit "
                            "as the graph's times); default: exact")
                ->check(CLI::PositiveNumber);
            sub->callback([options] { runTdsp(*options); });
        }
    }  // namespace glider
}  // namespace ompl
