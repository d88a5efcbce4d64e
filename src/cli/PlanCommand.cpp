// `ompl_glider plan [SCENARIO] --out DIR [--quiet]`: load and validate a scenario and print its summary. The
// planning engineer extends runPlan() to plan; the loading, the default-scenario lookup and the summary stay here.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include "ompl_glider/cli/Commands.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/io/ScenarioSummary.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            struct PlanOptions
            {
                std::string scenario;
                std::string out;
                bool quiet{false};
            };

            /** The bundled default mission: in the source tree (a build), else in the install's share directory. */
            std::string defaultScenarioPath()
            {
                namespace fs = std::filesystem;
                std::vector<fs::path> candidates{fs::path(OMPL_GLIDER_SOURCE_DIR) / "scenarios" / "default.yaml"};
                std::error_code ec;
                const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
                if (!ec)
                    candidates.push_back(exe.parent_path().parent_path() / "share" / "ompl_glider" / "scenarios" /
                                         "default.yaml");
                std::string tried;
                for (const auto &c : candidates)
                {
                    if (fs::is_regular_file(c, ec))
                        return c.string();
                    tried += (tried.empty() ? "" : ", ") + c.string();
                }
                throw InputError("no scenario given and the default scenario is missing (looked in " + tried + ")");
            }

            void runPlan(const PlanOptions &options)
            {
                const std::string path = options.scenario.empty() ? defaultScenarioPath() : options.scenario;
                const Scenario scenario = loadScenario(path);
                const std::string summary = summarizeScenario(scenario);
                if (!options.quiet)
                    std::cout << summary << std::flush;
                if (!options.out.empty())
                    writeFileAtomically((std::filesystem::path(options.out) / "summary.txt").string(), summary);
            }
        }  // namespace

        void addPlanCommand(CLI::App &app)
        {
            auto options = std::make_shared<PlanOptions>();
            auto *sub = app.add_subcommand("plan", "Load and validate a scenario and print its summary");
            sub->add_option("scenario", options->scenario,
                            "Scenario file (YAML or JSON; see docs/scenario.md). Default: the bundled "
                            "scenarios/default.yaml (Newcastle to Sydney on the demo EAC forecast)");
            sub->add_option("--out", options->out, "Output directory (created if missing); gets summary.txt");
            sub->add_flag("--quiet", options->quiet, "Print nothing on success");
            sub->callback([options] { runPlan(*options); });
        }
    }  // namespace glider
}  // namespace ompl
