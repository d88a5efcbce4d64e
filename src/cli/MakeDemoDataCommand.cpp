// Placeholder until the issue that owns `ompl_glider make-demo-data` replaces it.
#include <CLI/CLI.hpp>
#include "ompl_glider/cli/Commands.hpp"

namespace ompl
{
    namespace glider
    {
        void addMakeDemoDataCommand(CLI::App &app)
        {
            auto *sub = app.add_subcommand("make-demo-data", "make-demo-data (not yet available)");
            sub->callback([] { throw CLI::RuntimeError("ompl_glider make-demo-data: not yet available", 2); });
        }
    }  // namespace glider
}  // namespace ompl
