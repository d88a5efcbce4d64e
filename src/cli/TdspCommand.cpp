// Placeholder until the issue that owns `ompl_glider tdsp` replaces it.
#include <CLI/CLI.hpp>
#include "ompl_glider/cli/Commands.hpp"

namespace ompl
{
    namespace glider
    {
        void addTdspCommand(CLI::App &app)
        {
            auto *sub = app.add_subcommand("tdsp", "tdsp (not yet available)");
            sub->callback([] { throw CLI::RuntimeError("ompl_glider tdsp: not yet available", 2); });
        }
    }  // namespace glider
}  // namespace ompl
