// `ompl_glider make-demo-data --out DIR [--forecasts] [--ensembles]`: writes the bundled synthetic EAC data set, with
// --forecasts a truth and daily forecasts of it, with --ensembles also an ensemble per forecast (docs/data.md).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include "ompl_glider/cli/Commands.hpp"
#include "ompl_glider/flow/DemoData.hpp"

namespace ompl
{
    namespace glider
    {
        void addMakeDemoDataCommand(CLI::App &app)
        {
            auto *sub = app.add_subcommand("make-demo-data",
                                           "Write the synthetic East Australian Current data set: eac_hycom.nc "
                                           "(HYCOM layout), eac_cmems.nc (CMEMS layout) and eac_bathymetry.nc "
                                           "(GEBCO layout); deterministic");
            auto out = std::make_shared<std::string>();
            auto forecasts = std::make_shared<bool>(false);
            auto ensembles = std::make_shared<bool>(false);
            sub->add_option("--out", *out, "Directory to write into (created if missing)")->required();
            sub->add_flag("--forecasts", *forecasts,
                          "Also write eac_truth.nc (the ocean as it turned out), eac_forecast_YYYYMMDD.nc (12 daily "
                          "forecasts of it, 5 days each, with errors growing with lead) and forecasts.yaml");
            sub->add_flag("--ensembles", *ensembles,
                          "As --forecasts, and eac_ensemble_YYYYMMDD.nc beside each forecast: 10 members along a "
                          "realization dimension, spread about it as the truth differs from it (about 1 min, 400 MB)");
            sub->callback(
                [out, forecasts, ensembles]
                {
                    std::vector<std::string> paths;
                    const DemoDataFiles files = writeDemoData(*out);
                    paths = {files.hycom, files.cmems, files.bathymetry};
                    if (*forecasts || *ensembles)
                    {
                        const DemoForecastFiles extra = writeDemoForecasts(*out, *ensembles);
                        paths.push_back(extra.truth);
                        paths.insert(paths.end(), extra.forecasts.begin(), extra.forecasts.end());
                        paths.insert(paths.end(), extra.ensembles.begin(), extra.ensembles.end());
                        paths.push_back(extra.manifest);
                    }
                    for (const auto &path : paths)
                        std::cout << "wrote " << path << " (" << std::filesystem::file_size(path) << " bytes)\n";
                });
        }
    }  // namespace glider
}  // namespace ompl
