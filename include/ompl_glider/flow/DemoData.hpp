#ifndef OMPL_GLIDER_FLOW_DEMO_DATA_
#define OMPL_GLIDER_FLOW_DEMO_DATA_

#include <Eigen/Core>
#include <string>

namespace ompl
{
    namespace glider
    {
        /** \brief The synthetic East Australian Current of the bundled data set (docs/data.md): a southward
            boundary jet along the NSW shelf break that meanders, pulses and separates eastward near 32.6S, and a
            warm-core eddy off Sydney and a cold-core eddy off Coffs Harbour drifting south-west, over a
            shelf-and-slope bathymetry. Not a forecast. */
        namespace demo
        {
            /** \brief Day 0 of the data set (ISO-8601 UTC). */
            const char *epochIso();
            /** \brief Elevation (m, negative below sea level) at (lon, lat) (deg). */
            double elevation(double lon, double lat);
            /** \brief Current (u east, v north) (m/s) at (lon, lat) (deg), depth (m, down) and day (days after
                epochIso()); defined everywhere, the files mask land and the seabed. */
            Eigen::Vector2d current(double lon, double lat, double depth, double day);
        }  // namespace demo

        /** \brief Paths of the files writeDemoData wrote. */
        struct DemoDataFiles
        {
            /** \brief HYCOM-convention forecast (packed shorts). */
            std::string hycom;
            /** \brief CMEMS-convention forecast (float, 1/12 degree). */
            std::string cmems;
            /** \brief GEBCO-style bathymetry. */
            std::string bathymetry;
        };

        /** \brief Write eac_hycom.nc, eac_cmems.nc and eac_bathymetry.nc into \a directory (created if missing),
            each atomically. Deterministic: the same files every time. Throws InputError "PATH: problem". */
        DemoDataFiles writeDemoData(const std::string &directory);
    }  // namespace glider
}  // namespace ompl

#endif
