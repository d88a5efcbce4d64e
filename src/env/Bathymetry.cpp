// GEBCO-style elevation(lat, lon) NetCDF into a gridded seabed in the local frame.
#include "ompl_glider/env/Bathymetry.hpp"
#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <cmath>
#include "ompl_glider/netcdf/NetcdfFile.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using netcdf::File;
            using netcdf::Role;

            /** The elevation variable, the sign that turns its values into elevation, and whether it is GMT's "z"
                (which grdcut and friends write without units). GEBCO's name first, else a CF standard name (depth
                below sea level is negated), else "z". */
            struct Elevation
            {
                int var;
                double sign;
                bool gmt;
            };

            Elevation findElevation(const File &file)
            {
                if (auto var = file.findVariable("elevation"))
                    return {*var, 1.0, false};
                for (const char *standard : {"height_above_mean_sea_level", "height_above_reference_ellipsoid",
                                             "altitude", "surface_altitude"})
                    if (auto found = file.variablesWithStandardName(standard); !found.empty())
                        return {found.front(), 1.0, false};
                if (auto found = file.variablesWithStandardName("sea_floor_depth_below_sea_level"); !found.empty())
                    return {found.front(), -1.0, false};
                if (auto var = file.findVariable("z"))
                    return {*var, 1.0, true};
                file.fail(
                    "no elevation variable (looked for 'elevation', standard_name "
                    "height_above_mean_sea_level / sea_floor_depth_below_sea_level, and 'z')");
            }

            struct Coordinate
            {
                int position{-1};
                std::vector<double> values;
            };

            /** First and last index (inclusive) of an ascending or descending axis covering [lo, hi], widened by
                one node so interpolation has both neighbours; throws if the axis does not cover the range. */
            std::pair<std::size_t, std::size_t> window(const File &file, const std::vector<double> &axis, double lo,
                                                       double hi, const std::string &what)
            {
                const auto [mn, mx] = std::minmax_element(axis.begin(), axis.end());
                const double tolerance = 1e-9 * std::max(1.0, std::abs(*mx));
                if (lo < *mn - tolerance || hi > *mx + tolerance)
                    file.fail("the bathymetry covers " + what + " " + std::to_string(*mn) + " to " +
                              std::to_string(*mx) + ", the domain needs " + std::to_string(lo) + " to " +
                              std::to_string(hi));
                std::size_t first = axis.size(), last = 0;
                for (std::size_t i = 0; i < axis.size(); ++i)
                    if (axis[i] >= lo - tolerance && axis[i] <= hi + tolerance)
                    {
                        first = std::min(first, i);
                        last = std::max(last, i);
                    }
                if (first == axis.size())
                {
                    // The range falls between two nodes: take the bracketing pair.
                    for (std::size_t i = 0; i + 1 < axis.size(); ++i)
                        if ((axis[i] - lo) * (axis[i + 1] - lo) <= 0.0)
                        {
                            first = i;
                            last = i + 1;
                        }
                }
                return {first > 0 ? first - 1 : 0, std::min(last + 1, axis.size() - 1)};
            }

            /** Nodes spanning [lo, hi] at about \a step; a degenerate axis gets two nodes around it. */
            std::vector<double> nodes(double lo, double hi, double step)
            {
                if (!(hi > lo))
                    return {lo - 1.0, lo + 1.0};
                const std::size_t n = static_cast<std::size_t>(std::ceil((hi - lo) / step)) + 1;
                std::vector<double> v(n);
                for (std::size_t i = 0; i < n; ++i)
                    v[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
                return v;
            }

            /** The latitude and longitude coordinates of the 2-D variable \a var (which dimension is which, and
                their values in degrees, the longitudes within 180 of the frame's origin), checked monotonic. */
            std::pair<Coordinate, Coordinate> readCoordinates(const File &file, int var, const GeoFrame &frame)
            {
                const std::string name = file.variableName(var);
                const auto dims = file.dimensions(var);
                if (dims.size() != 2)
                    file.fail("variable '" + name + "' has " + std::to_string(dims.size()) +
                              " dimensions, expected 2 (lat, lon)");
                Coordinate lat, lon;
                for (std::size_t i = 0; i < 2; ++i)
                {
                    const auto coordinate = file.coordinateVariable(dims[i]);
                    if (!coordinate)
                        file.fail("dimension '" + file.dimensionName(dims[i]) + "' of '" + name +
                                  "' has no coordinate variable");
                    const Role role = netcdf::roleOf(file, *coordinate);
                    Coordinate *c = role == Role::Latitude ? &lat : role == Role::Longitude ? &lon : nullptr;
                    if (!c || c->position >= 0)
                        file.fail("dimension '" + file.dimensionName(dims[i]) + "' of '" + name +
                                  "' is not a latitude or longitude");
                    c->position = static_cast<int>(i);
                    netcdf::requireDegrees(file, *coordinate, role);
                    const auto packing = netcdf::Packing::of(file, *coordinate);
                    c->values = file.read(*coordinate);
                    for (double &v : c->values)
                        v = v * packing.scale + packing.offset;
                }
                if (lat.position < 0 || lon.position < 0)
                    file.fail("variable '" + name + "' needs latitude and longitude dimensions");
                for (double &v : lon.values)
                    v = frame.lon0() + std::remainder(v - frame.lon0(), 360.0);
                for (const auto *c : {&lat.values, &lon.values})
                    for (std::size_t i = 1; i < c->size(); ++i)
                        if (((*c)[i] - (*c)[i - 1]) * ((*c)[1] - (*c)[0]) <= 0.0)
                            file.fail("the coordinates of '" + name + "' are not monotonic");
                if (lat.values.size() < 2 || lon.values.size() < 2)
                    file.fail("variable '" + name + "' needs at least two latitudes and two longitudes");
                return {lat, lon};
            }

            /** A lon/lat box (deg). */
            struct GeoBox
            {
                double lonMin, lonMax, latMin, latMax;
            };

            /** The lon/lat box round the outline of the local box [lower, upper]: which part of a file to read. */
            GeoBox outline(const GeoFrame &frame, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper)
            {
                double lonMin = 1e300, lonMax = -1e300, latMin = 1e300, latMax = -1e300;
                const double xs[2] = {lower.x(), upper.x()}, ys[2] = {lower.y(), upper.y()};
                for (int i = 0; i <= 64; ++i)
                {
                    const double s = i / 64.0;
                    for (const Eigen::Vector2d &q : {Eigen::Vector2d(xs[0] + s * (xs[1] - xs[0]), ys[0]),
                                                     Eigen::Vector2d(xs[0] + s * (xs[1] - xs[0]), ys[1]),
                                                     Eigen::Vector2d(xs[0], ys[0] + s * (ys[1] - ys[0])),
                                                     Eigen::Vector2d(xs[1], ys[0] + s * (ys[1] - ys[0]))})
                    {
                        const Eigen::Vector2d g = frame.toGeographic(q.x(), q.y());
                        lonMin = std::min(lonMin, g.x());
                        lonMax = std::max(lonMax, g.x());
                        latMin = std::min(latMin, g.y());
                        latMax = std::max(latMax, g.y());
                    }
                }
                return {lonMin, lonMax, latMin, latMax};
            }
        }  // namespace

        SeabedSpec loadNetcdfBathymetry(const std::string &path, const GeoFrame &frame, const Eigen::Vector3d &lower,
                                        const Eigen::Vector3d &upper, std::vector<std::string> *notes)
        {
            if (!lower.allFinite() || !upper.allFinite() || (upper.head<2>().array() < lower.head<2>().array()).any())
                throw InputError(path + ": the bathymetry needs finite bounds with lower <= upper");
            const File file(path);
            const auto [var, sign, gmt] = findElevation(file);
            const std::string name = file.variableName(var);
            const auto units = file.text(var, "units");
            double factor = sign;
            if (!units && gmt)
            {
                if (notes)
                    notes->push_back(path + ": GMT grid '" + name + "' has no units attribute; read as metres");
            }
            else if (!units || !netcdf::lengthUnitFactor(*units))
                file.fail("variable '" + name + "' has units '" + units.value_or("") + "', expected m");
            else
                factor *= *netcdf::lengthUnitFactor(*units);
            const auto [lat, lon] = readCoordinates(file, var, frame);
            const auto [lonMin, lonMax, latMin, latMax] = outline(frame, lower, upper);
            const auto [i0, i1] = window(file, lat.values, latMin, latMax, "latitude");
            const auto [j0, j1] = window(file, lon.values, lonMin, lonMax, "longitude");
            const std::size_t nLat = i1 - i0 + 1, nLon = j1 - j0 + 1;
            std::vector<std::size_t> start(2), count(2);
            start[static_cast<std::size_t>(lat.position)] = i0;
            start[static_cast<std::size_t>(lon.position)] = j0;
            count[static_cast<std::size_t>(lat.position)] = nLat;
            count[static_cast<std::size_t>(lon.position)] = nLon;
            std::vector<double> raw(nLat * nLon);
            file.read(var, start, count, raw.data());
            const auto packing = netcdf::Packing::of(file, var);
            // Elevation as [lat index][lon index] of the window, NaN at fill.
            std::vector<double> elevation(nLat * nLon);
            for (std::size_t a = 0; a < nLat; ++a)
                for (std::size_t b = 0; b < nLon; ++b)
                {
                    const std::size_t in = lat.position == 0 ? a * nLon + b : b * nLat + a;
                    elevation[a * nLon + b] = packing.decode(raw[in]) * factor;
                }

            // Resample at about the source spacing (at most 1024 nodes a side) in local metres.
            const double latStep = std::abs(lat.values[1] - lat.values[0]) * 110574.0;
            const double lonStep = std::abs(lon.values[1] - lon.values[0]) * 111320.0 *
                                   std::cos(frame.lat0() * boost::math::double_constants::degree);
            const double span = std::max(upper.x() - lower.x(), upper.y() - lower.y());
            const double step = std::max({std::min(latStep, lonStep), span / 1023.0, 1e-3});
            SeabedSpec seabed;
            seabed.type = SeabedType::Grid;
            seabed.gridX = nodes(lower.x(), upper.x(), step);
            seabed.gridY = nodes(lower.y(), upper.y(), step);
            seabed.gridDepth.resize(seabed.gridX.size() * seabed.gridY.size());
            const GeographicMapping mapping(frame, lonMin, lonMax, latMin, latMax);
            // Ascending copies of the window (some products store latitude north to south).
            std::vector<double> latWindow(lat.values.begin() + static_cast<std::ptrdiff_t>(i0),
                                          lat.values.begin() + static_cast<std::ptrdiff_t>(i1) + 1);
            std::vector<double> lonWindow(lon.values.begin() + static_cast<std::ptrdiff_t>(j0),
                                          lon.values.begin() + static_cast<std::ptrdiff_t>(j1) + 1);
            if (latWindow.back() < latWindow.front())
            {
                std::reverse(latWindow.begin(), latWindow.end());
                for (std::size_t a = 0; a < nLat / 2; ++a)
                    std::swap_ranges(elevation.begin() + static_cast<std::ptrdiff_t>(a * nLon),
                                     elevation.begin() + static_cast<std::ptrdiff_t>((a + 1) * nLon),
                                     elevation.begin() + static_cast<std::ptrdiff_t>((nLat - 1 - a) * nLon));
            }
            if (lonWindow.back() < lonWindow.front())
            {
                std::reverse(lonWindow.begin(), lonWindow.end());
                for (std::size_t a = 0; a < nLat; ++a)
                    std::reverse(elevation.begin() + static_cast<std::ptrdiff_t>(a * nLon),
                                 elevation.begin() + static_cast<std::ptrdiff_t>((a + 1) * nLon));
            }
            auto bracket = [](const std::vector<double> &axis, double q, std::size_t &i, double &f)
            {
                const auto it = std::upper_bound(axis.begin(), axis.end(), q);
                i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - axis.begin(), 1) - 1, axis.size() - 2);
                f = std::clamp((q - axis[i]) / (axis[i + 1] - axis[i]), 0.0, 1.0);
            };
            for (std::size_t iy = 0; iy < seabed.gridY.size(); ++iy)
                for (std::size_t ix = 0; ix < seabed.gridX.size(); ++ix)
                {
                    const Eigen::Vector2d g = mapping.toGrid(seabed.gridX[ix], seabed.gridY[iy]);
                    std::size_t a, b;
                    double fa, fb;
                    bracket(latWindow, g.y(), a, fa);
                    bracket(lonWindow, g.x(), b, fb);
                    double value = 0.0;
                    bool fill = false;
                    for (int c = 0; c < 4; ++c)
                    {
                        const double w = ((c & 1) ? fb : 1.0 - fb) * ((c & 2) ? fa : 1.0 - fa);
                        if (w == 0.0)
                            continue;
                        const double e = elevation[(a + ((c & 2) ? 1 : 0)) * nLon + b + (c & 1)];
                        if (std::isnan(e))
                            fill = true;
                        value += w * e;
                    }
                    // Fill (no data) is treated as land, never as deep water.
                    seabed.gridDepth[iy * seabed.gridX.size() + ix] = fill ? 0.0 : -value;
                }
            return seabed;
        }
    }  // namespace glider
}  // namespace ompl
