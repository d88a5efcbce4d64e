// Placeholder until the issue that owns `ompl_glider plan` replaces it.
#include <CLI/CLI.hpp>
#include "ompl_glider/cli/Commands.hpp"

namespace ompl
{
    namespace glider
    {
        void addPlanCommand(CLI::App &app)
        {
            auto *sub = app.add_subcommand("plan", "plan (not yet available)");
            sub->callback([] { throw CLI::RuntimeError("ompl_glider plan: not yet available", 2); });
        }
    }  // namespace glider
}  // namespace ompl
