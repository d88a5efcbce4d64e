// Placeholder until the issue that owns `ompl_glider benchmark` replaces it.
#include <CLI/CLI.hpp>
#include "ompl_glider/cli/Commands.hpp"

namespace ompl
{
    namespace glider
    {
        void addBenchmarkCommand(CLI::App &app)
        {
            auto *sub = app.add_subcommand("benchmark", "benchmark (not yet available)");
            sub->callback([] { throw CLI::RuntimeError("ompl_glider benchmark: not yet available", 2); });
        }
    }  // namespace glider
}  // namespace ompl
