// `ompl_glider make-demo-data --out DIR`: writes the bundled synthetic EAC data set (docs/data.md).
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
            sub->add_option("--out", *out, "Directory to write into (created if missing)")->required();
            sub->callback(
                [out]
                {
                    const DemoDataFiles files = writeDemoData(*out);
                    for (const auto &path : {files.hycom, files.cmems, files.bathymetry})
                        std::cout << "wrote " << path << " (" << std::filesystem::file_size(path) << " bytes)\n";
                });
        }
    }  // namespace glider
}  // namespace ompl
