// Placeholder until the issue that owns `ompl_glider export` replaces it.
#include <CLI/CLI.hpp>
#include "ompl_glider/cli/Commands.hpp"

namespace ompl
{
    namespace glider
    {
        void addExportCommand(CLI::App &app)
        {
            auto *sub = app.add_subcommand("export", "export (not yet available)");
            sub->callback([] { throw CLI::RuntimeError("ompl_glider export: not yet available", 2); });
        }
    }  // namespace glider
}  // namespace ompl
