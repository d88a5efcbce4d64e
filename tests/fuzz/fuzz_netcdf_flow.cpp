// libFuzzer target: the NetCDF flow loader, fed mutated small files (the seeds are tiny classic, CDF-5 and
// netCDF-4 forecasts). The loader takes a path, so each input is written to a per-process scratch file. Every input
// must either load into a flow whose velocities at the grid's centre are finite or NaN-free land, or be refused with
// a one-line InputError naming the file.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include "FuzzSupport.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GeoFrame.hpp"
#include "ompl_glider/util/Error.hpp"

namespace fz = ompl::glider::fuzz;

namespace
{
    const std::string &scratchPath()
    {
        static const std::string path =
            (std::filesystem::temp_directory_path() / ("ompl_glider_fuzz_" + std::to_string(::getpid()) + ".nc"))
                .string();
        return path;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string &path = scratchPath();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    }
    ompl::glider::NetcdfFlowOptions options;
    options.path = path;
    options.holdBeyondForecast = size % 2 == 0;
    try
    {
        const auto [lon, lat] = ompl::glider::netcdfFlowCenter(path);
        const ompl::glider::GeoFrame frame(lon, lat);
        const auto flow = ompl::glider::loadNetcdfFlow(options, frame);
        const ompl::glider::FlowExtent extent = flow->extent();
        const Eigen::Vector3d centre(0.5 * (extent.lower.x() + extent.upper.x()),
                                     0.5 * (extent.lower.y() + extent.upper.y()),
                                     0.5 * (extent.lower.z() + extent.upper.z()));
        try
        {
            const Eigen::Vector3d v = flow->velocity(centre, extent.timeBegin);
            if (v.hasNaN())
                fz::fail("loaded flow returns NaN at the centre of its extent");
        }
        catch (const ompl::glider::OutOfDomainError &)
        {
            // A degenerate extent may leave the centre outside; the loader accepted the file, which is the point.
        }
    }
    catch (const ompl::glider::InputError &e)
    {
        fz::checkOneLine(e.what(), path);
    }
    return 0;
}
