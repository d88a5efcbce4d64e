// CF-convention NetCDF forecasts (HYCOM, CMEMS, others by override or standard_name) into a GriddedFlow over
// (lon, lat) through the GeoFrame. Conventions handled are listed in docs/flows.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include "ompl_glider/netcdf/NetcdfFile.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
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

            /** A velocity component: an override name, else CF standard names, else the HYCOM/CMEMS names. A required
                one that is missing fails naming what was looked for, and \a partner, the other horizontal component
                when the file has it: then the missing one is most likely in a file of its own (ACCESS-OM2 and NEMO
                output split them), which no variables override can reach. */
            std::optional<int> findComponent(const File &file, const std::string &override, const std::string &key,
                                             const std::vector<std::string> &standardNames,
                                             const std::vector<std::string> &names, bool required,
                                             const std::string &partner = "")
            {
                if (!override.empty())
                {
                    if (auto var = file.findVariable(override))
                        return var;
                    file.fail("variable '" + override + "' (variables." + key + ") not found");
                }
                for (const auto &standard : standardNames)
                    if (auto found = file.variablesWithStandardName(standard); !found.empty())
                        return found.front();
                for (const auto &name : names)
                    if (auto var = file.findVariable(name))
                        return var;
                if (!required)
                    return std::nullopt;
                std::string looked;
                for (const auto &s : standardNames)
                    looked += (looked.empty() ? "standard_name " : ", ") + s;
                for (const auto &n : names)
                    looked += ", '" + n + "'";
                if (!partner.empty())
                    file.fail("no " + key + " velocity variable, only " + partner + " (looked for " + looked +
                              "): if " + key + " is in a separate file, merge the two into one, e.g. cdo merge");
                file.fail("no " + key + " velocity variable (looked for " + looked + "; set variables." + key + ")");
            }

            /** One axis of the velocity variable: its position among the variable's dimensions, its coordinate
                values (unpacked, converted) and the order that sorts them ascending. */
            struct Axis
            {
                int position{-1};
                std::vector<double> values;
                std::vector<std::size_t> order;
                std::size_t size() const { return values.empty() ? 1 : values.size(); }
                /** File index of the k-th ascending value. */
                std::size_t fileIndex(std::size_t k) const { return order.empty() ? 0 : order[k]; }
                std::vector<double> sorted() const
                {
                    std::vector<double> s;
                    for (std::size_t k : order)
                        s.push_back(values[k]);
                    return s;
                }
            };

            void sortAxis(const File &file, Axis &axis, const std::string &name)
            {
                axis.order.resize(axis.values.size());
                std::iota(axis.order.begin(), axis.order.end(), 0);
                std::stable_sort(axis.order.begin(), axis.order.end(),
                                 [&](std::size_t a, std::size_t b) { return axis.values[a] < axis.values[b]; });
                for (std::size_t k = 0; k < axis.order.size(); ++k)
                {
                    if (!std::isfinite(axis.values[axis.order[k]]))
                        file.fail("coordinate '" + name + "' has a non-finite value");
                    if (k > 0 && !(axis.values[axis.order[k]] > axis.values[axis.order[k - 1]]))
                        file.fail("coordinate '" + name + "' has repeated values");
                }
            }

            std::vector<double> coordinateValues(const File &file, int var)
            {
                const auto packing = netcdf::Packing::of(file, var);
                std::vector<double> values = file.read(var);
                for (double &v : values)
                    v = v * packing.scale + packing.offset;
                return values;
            }

            /** A latitude or longitude coordinate must hold positions on the globe: a mutated file with a latitude
                of 1e180 would otherwise reach GeoFrame, whose error cannot name the file. */
            void checkGeographic(const File &file, Role role, const std::string &dimName,
                                 const std::vector<double> &values)
            {
                const bool latitude = role == Role::Latitude;
                const double limit = latitude ? 90.0 : 720.0;
                for (double v : values)
                    if (!(std::abs(v) <= limit))
                    {
                        char text[64];
                        std::snprintf(text, sizeof text, "%.6g", v);
                        file.fail(std::string(latitude ? "latitude" : "longitude") + " coordinate '" + dimName +
                                  "' has the value " + text + ", outside [" + (latitude ? "-90, 90" : "-720, 720") +
                                  "] degrees");
                    }
            }

            void checkVelocityUnits(const File &file, int var)
            {
                const auto units = file.text(var, "units");
                const std::string name = file.variableName(var);
                if (!units)
                    file.fail("variable '" + name + "' has no units attribute (expected m/s)");
                const auto factor = netcdf::velocityUnitFactor(*units);
                if (!factor || *factor != 1.0)
                    file.fail("variable '" + name + "' has units '" + *units + "', expected m/s (or m s-1)");
            }

            struct Layout
            {
                std::vector<int> dims;
                Axis time, depth, lat, lon;
                double timeScale{1.0}, timeEpoch{0.0};
                /** The ensemble-member dimension: its position among dims (-1: none), name and length. */
                int memberPosition{-1};
                std::string memberName;
                std::size_t memberCount{1};
            };

            /** A dimension numbering ensemble members: its coordinate's CF standard_name realization, or the name
                real products give it (CF's realization, member, ensemble, ECMWF's number). */
            bool isMemberDimension(const File &file, int dim)
            {
                static const std::vector<std::string> names{"realization", "member", "ensemble", "number"};
                if (std::find(names.begin(), names.end(), netcdf::lower(file.dimensionName(dim))) != names.end())
                    return true;
                const auto coordinate = file.coordinateVariable(dim);
                return coordinate &&
                       netcdf::lower(file.text(*coordinate, "standard_name").value_or("")) == "realization";
            }

            /** ROMS and CROCO write their native grid: terrain-following s-levels (s_rho, s_w), 2-D lon/lat and
                C-grid staggered u, v (xi_u, eta_v, ...). None of that maps onto the regular lon/lat/z grid here, so
                such a file is refused with what to do instead, before its axes are misread. */
            void refuseNativeModelGrid(const File &file)
            {
                std::string found;
                for (int dim = 0; dim < file.dimensionCount(); ++dim)
                {
                    const std::string name = netcdf::lower(file.dimensionName(dim));
                    if (name == "s_rho" || name == "s_w" || name.rfind("xi_", 0) == 0 || name.rfind("eta_", 0) == 0)
                        found += (found.empty() ? "" : ", ") + file.dimensionName(dim);
                    else if (const auto coordinate = file.coordinateVariable(dim))
                    {
                        const std::string standard =
                            netcdf::lower(file.text(*coordinate, "standard_name").value_or(""));
                        if (standard.rfind("ocean_s_coordinate", 0) == 0 ||
                            standard.rfind("ocean_sigma_coordinate", 0) == 0)
                            found += (found.empty() ? "" : ", ") + file.dimensionName(dim) + " (" + standard + ")";
                    }
                }
                if (!found.empty())
                    file.fail("the file is on a ROMS/CROCO native grid (dimensions " + found +
                              "): s-coordinates, 2-D lon/lat and C-grid staggering are not supported; interpolate "
                              "it to z levels on a regular lon/lat grid first (e.g. xroms or croco_tools, then cdo "
                              "remapbil or xESMF) and load that file");
            }

            Layout layoutOf(const File &file, int var, double lon0)
            {
                Layout layout;
                layout.dims = file.dimensions(var);
                const std::string name = file.variableName(var);
                for (std::size_t i = 0; i < layout.dims.size(); ++i)
                {
                    const int dim = layout.dims[i];
                    const std::string dimName = file.dimensionName(dim);
                    if (isMemberDimension(file, dim))
                    {
                        if (layout.memberPosition >= 0)
                            file.fail("variable '" + name + "' has two ensemble-member dimensions ('" +
                                      layout.memberName + "' and '" + dimName + "')");
                        layout.memberPosition = static_cast<int>(i);
                        layout.memberName = dimName;
                        layout.memberCount = file.dimensionLength(dim);
                        continue;
                    }
                    const auto coordinate = file.coordinateVariable(dim);
                    if (!coordinate)
                    {
                        if (file.dimensionLength(dim) == 1)
                            continue;
                        file.fail("dimension '" + dimName + "' of '" + name + "' has no coordinate variable");
                    }
                    Axis *axis = nullptr;
                    switch (netcdf::roleOf(file, *coordinate))
                    {
                        case Role::Time:
                            axis = &layout.time;
                            break;
                        case Role::Depth:
                            axis = &layout.depth;
                            break;
                        case Role::Latitude:
                            axis = &layout.lat;
                            break;
                        case Role::Longitude:
                            axis = &layout.lon;
                            break;
                        case Role::Unknown:
                            file.fail("cannot tell what dimension '" + dimName + "' of '" + name +
                                      "' is (no CF axis, standard_name or units attribute on its coordinate)");
                    }
                    if (axis->position >= 0)
                        file.fail("variable '" + name + "' has two dimensions of the same kind ('" +
                                  file.dimensionName(layout.dims[static_cast<std::size_t>(axis->position)]) +
                                  "' and '" + dimName + "')");
                    axis->position = static_cast<int>(i);
                    axis->values = coordinateValues(file, *coordinate);
                    if (axis == &layout.lat || axis == &layout.lon)
                    {
                        const Role role = axis == &layout.lat ? Role::Latitude : Role::Longitude;
                        netcdf::requireDegrees(file, *coordinate, role);
                        checkGeographic(file, role, dimName, axis->values);
                    }
                    const std::string units = file.text(*coordinate, "units").value_or("");
                    if (axis == &layout.time)
                    {
                        const auto parsed = netcdf::parseTimeUnits(units);
                        if (!parsed)
                            file.fail("time coordinate '" + dimName + "' has units '" + units +
                                      "', expected 'seconds|minutes|hours|days since YYYY-MM-DD[ hh:mm:ss]'");
                        const std::string calendar =
                            netcdf::lower(file.text(*coordinate, "calendar").value_or("standard"));
                        if (calendar != "standard" && calendar != "gregorian" && calendar != "proleptic_gregorian")
                            file.fail("time coordinate '" + dimName + "' uses calendar '" + calendar +
                                      "'; only the standard (Gregorian) calendar is supported");
                        layout.timeScale = parsed->first;
                        layout.timeEpoch = parsed->second;
                    }
                    else if (axis == &layout.depth)
                    {
                        const auto factor = netcdf::lengthUnitFactor(units);
                        if (!factor)
                            file.fail("depth coordinate '" + dimName + "' has units '" + units + "', expected m");
                        const std::string standard =
                            netcdf::lower(file.text(*coordinate, "standard_name").value_or(""));
                        const std::string positive = netcdf::lower(
                            file.text(*coordinate, "positive")
                                .value_or(standard == "altitude" || standard == "height" ? "up" : "down"));
                        if (positive != "up" && positive != "down")
                            file.fail("depth coordinate '" + dimName + "' has positive='" + positive +
                                      "', expected up or down");
                        for (double &v : axis->values)
                            v *= (positive == "up" ? -1.0 : 1.0) * *factor;
                    }
                    else if (axis == &layout.lon)
                    {
                        // Continuous around the frame's meridian, whatever the file's convention (0-360 or
                        // -180-180); sorting then undoes a wrap inside the file.
                        for (double &v : axis->values)
                            v = lon0 + std::remainder(v - lon0, 360.0);
                    }
                    sortAxis(file, *axis, dimName);
                }
                if (layout.lat.position < 0 || layout.lon.position < 0)
                    file.fail("variable '" + name + "' needs latitude and longitude dimensions (1-D coordinates)");
                return layout;
            }

            /** The file's times as epochs (s since 1970), in the file's order. */
            std::vector<double> timeEpochs(const Layout &layout)
            {
                std::vector<double> epochs;
                for (double value : layout.time.values)
                    epochs.push_back(layout.timeEpoch + value * layout.timeScale);
                return epochs;
            }

            /** Scenario time 0: the given epoch, the ISO departure, or departureTimeS after the file's first time. */
            double departureOf(const NetcdfFlowOptions &options, const std::vector<double> &epochs)
            {
                if (options.departureEpoch)
                    return *options.departureEpoch;
                if (!options.departureIso.empty())
                {
                    const auto parsed = netcdf::parseIsoTime(options.departureIso);
                    if (!parsed)
                        throw InputError("departure_time '" + options.departureIso +
                                         "': not an ISO-8601 date-time (YYYY-MM-DDThh:mm:ssZ)");
                    return *parsed;
                }
                if (!std::isfinite(options.departureTimeS))
                    throw InputError("departure_time_s: must be finite");
                return (epochs.empty() ? 0.0 : *std::min_element(epochs.begin(), epochs.end())) + options.departureTimeS;
            }

            /** The (u, v) variables of a current file, by the override names, CF standard names or known names. */
            std::pair<int, int> horizontalComponents(const File &file, const NetcdfFlowOptions &options)
            {
                const std::vector<std::string> uStandard{"eastward_sea_water_velocity", "sea_water_x_velocity",
                                                         "surface_eastward_sea_water_velocity"},
                    vStandard{"northward_sea_water_velocity", "sea_water_y_velocity",
                              "surface_northward_sea_water_velocity"},
                    uNames{"water_u", "uo"}, vNames{"water_v", "vo"};
                const auto uFound = findComponent(file, options.uName, "u", uStandard, uNames, false);
                const auto vFound = findComponent(file, options.vName, "v", vStandard, vNames, false);
                const int u = uFound ? *uFound
                                     : *findComponent(file, options.uName, "u", uStandard, uNames, true,
                                                      vFound ? "v '" + file.variableName(*vFound) + "'" : "");
                const int v = vFound ? *vFound
                                     : *findComponent(file, options.vName, "v", vStandard, vNames, true,
                                                      "u '" + file.variableName(u) + "'");
                return {u, v};
            }
        }  // namespace

        std::optional<double> isoEpoch(const std::string &iso)
        {
            return netcdf::parseIsoTime(iso);
        }

        std::string isoText(double epoch)
        {
            return netcdf::isoTime(epoch);
        }

        double netcdfDepartureEpoch(const NetcdfFlowOptions &options)
        {
            const File file(options.path);
            refuseNativeModelGrid(file);
            const int u = horizontalComponents(file, options).first;
            return departureOf(options, timeEpochs(layoutOf(file, u, 0.0)));
        }

        namespace
        {
            /** Every member of a current file (one when it has no member dimension; \a ensemble false refuses a
                member dimension), each a gridded flow named by its source: the path, or "PATH[DIM=K]" for member K
                of an ensemble file. */
            NetcdfMembers loadMembers(const NetcdfFlowOptions &options, const GeoFrame &frame, bool ensemble)
            {
                const File file(options.path);
                refuseNativeModelGrid(file);
                const auto [u, v] = horizontalComponents(file, options);
                const auto w = findComponent(file, options.wName, "w", {"upward_sea_water_velocity"},
                                             {"w", "wo", "water_w"}, false);
                std::vector<int> components{u, v};
                if (w)
                    components.push_back(*w);
                const Layout layout = layoutOf(file, u, frame.lon0());
                for (int c : components)
                {
                    checkVelocityUnits(file, c);
                    if (file.dimensions(c) != layout.dims)
                        file.fail("variables '" + file.variableName(u) + "' and '" + file.variableName(c) +
                                  "' have different dimensions");
                }
                const bool members = layout.memberPosition >= 0;
                if (members && !ensemble)
                    file.fail("dimension '" + layout.memberName + "' numbers " + std::to_string(layout.memberCount) +
                              " ensemble members: load the file as an ensemble (flow.ensemble), not as one field");
                if (members && layout.memberCount < 2)
                    file.fail("dimension '" + layout.memberName + "' holds " + std::to_string(layout.memberCount) +
                              " member; an ensemble needs at least 2");

                // Scenario time 0 is the departure epoch.
                const std::vector<double> epochs = timeEpochs(layout);
                const double departure = departureOf(options, epochs);

                GriddedFlow::Grid axes;
                for (std::size_t k = 0; k < layout.time.size(); ++k)
                    axes.times.push_back(epochs.empty() ? 0.0 : epochs[layout.time.fileIndex(k)] - departure);
                axes.depths = layout.depth.values.empty() ? std::vector<double>{0.0} : layout.depth.sorted();
                axes.ys = layout.lat.sorted();
                axes.xs = layout.lon.sorted();
                // One forecast time (the commonest download) is a steady field: it holds at every time, whatever
                // the departure and beyond_forecast, instead of a window of [0 s, 0 s] that every plan leaves at
                // once.
                const bool steady = axes.times.size() == 1;
                const bool hold = options.holdBeyondForecast || steady;
                if (!epochs.empty() && !hold && (axes.times.front() > 0.0 || axes.times.back() < 0.0))
                    file.fail("the departure " + netcdf::isoTime(departure) + " is outside the forecast window " +
                              netcdf::isoTime(departure + axes.times.front()) + " to " +
                              netcdf::isoTime(departure + axes.times.back()) + " (or set beyond_forecast: hold)");

                const std::size_t nt = axes.times.size(), nz = axes.depths.size(), ny = axes.ys.size(),
                                  nx = axes.xs.size(), spatial = nz * ny * nx;
                // Row-major strides of the variable's own dimension order, for one time slab of one member.
                std::vector<std::size_t> count(layout.dims.size()), start(layout.dims.size(), 0),
                    stride(layout.dims.size(), 0);
                std::size_t slab = 1;
                for (std::size_t i = layout.dims.size(); i-- > 0;)
                {
                    const int position = static_cast<int>(i);
                    count[i] = position == layout.time.position || position == layout.memberPosition
                                   ? 1
                                   : file.dimensionLength(layout.dims[i]);
                    stride[i] = slab;
                    slab *= count[i];
                }
                auto strideOf = [&](const Axis &axis)
                { return axis.position < 0 ? 0 : stride[static_cast<std::size_t>(axis.position)]; };
                const std::size_t sz = strideOf(layout.depth), sy = strideOf(layout.lat), sx = strideOf(layout.lon);

                std::shared_ptr<GeographicMapping> mapping;
                NetcdfMembers result;
                std::vector<double> raw(slab);
                for (std::size_t member = 0; member < layout.memberCount; ++member)
                {
                    if (members)
                        start[static_cast<std::size_t>(layout.memberPosition)] = member;
                    GriddedFlow::Grid grid = axes;
                    grid.u.resize(nt * spatial);
                    grid.v.resize(nt * spatial);
                    if (w)
                        grid.w.resize(nt * spatial);
                    grid.land.assign(spatial, 0);
                    std::vector<std::vector<float> *> outputs{&grid.u, &grid.v, &grid.w};
                    for (std::size_t ci = 0; ci < components.size(); ++ci)
                    {
                        const auto packing = netcdf::Packing::of(file, components[ci]);
                        std::vector<float> &out = *outputs[ci];
                        for (std::size_t it = 0; it < nt; ++it)
                        {
                            if (layout.time.position >= 0)
                                start[static_cast<std::size_t>(layout.time.position)] = layout.time.fileIndex(it);
                            file.read(components[ci], start, count, raw.data());
                            for (std::size_t iz = 0; iz < nz; ++iz)
                                for (std::size_t iy = 0; iy < ny; ++iy)
                                {
                                    const std::size_t rowIn =
                                        layout.depth.fileIndex(iz) * sz + layout.lat.fileIndex(iy) * sy;
                                    const std::size_t rowOut = (iz * ny + iy) * nx;
                                    for (std::size_t ix = 0; ix < nx; ++ix)
                                    {
                                        const double value = packing.decode(raw[rowIn + layout.lon.fileIndex(ix) * sx]);
                                        if (std::isnan(value))
                                            grid.land[rowOut + ix] = 1;
                                        out[it * spatial + rowOut + ix] = static_cast<float>(value);
                                    }
                                }
                        }
                    }
                    const std::string name =
                        members ? options.path + "[" + layout.memberName + "=" + std::to_string(member) + "]"
                                : options.path;
                    if (std::all_of(grid.land.begin(), grid.land.end(), [](std::uint8_t l) { return l != 0; }))
                        throw InputError(name + ": every grid node is land or fill");
                    if (!mapping)
                        try
                        {
                            mapping = std::make_shared<GeographicMapping>(frame, grid.xs.front(), grid.xs.back(),
                                                                          grid.ys.front(), grid.ys.back());
                        }
                        catch (const InputError &e)
                        {
                            char extent[160];
                            std::snprintf(extent, sizeof extent, "lon %.6g to %.6g, lat %.6g to %.6g deg",
                                          grid.xs.front(), grid.xs.back(), grid.ys.front(), grid.ys.back());
                            file.fail(std::string("the grid (") + extent +
                                      ") does not fit the scenario's local tangent-plane frame: " + e.what());
                        }
                    result.flows.push_back(std::make_shared<GriddedFlow>(
                        grid, hold ? GriddedFlow::BeyondWindow::Hold : GriddedFlow::BeyondWindow::Error, name, mapping,
                        "netcdf"));
                    result.sources.push_back(name);
                }
                return result;
            }
        }  // namespace

        std::shared_ptr<FlowField> loadNetcdfFlow(const NetcdfFlowOptions &options, const GeoFrame &frame)
        {
            return loadMembers(options, frame, false).flows.front();
        }

        NetcdfMembers loadNetcdfMembers(const NetcdfFlowOptions &options, const GeoFrame &frame)
        {
            return loadMembers(options, frame, true);
        }

        std::pair<double, double> netcdfFlowCenter(const std::string &path)
        {
            const File file(path);
            refuseNativeModelGrid(file);
            std::optional<std::pair<double, double>> lon, lat;
            for (int dim = 0; dim < file.dimensionCount(); ++dim)
            {
                const auto var = file.coordinateVariable(dim);
                if (!var)
                    continue;
                const Role role = netcdf::roleOf(file, *var);
                if ((role != Role::Latitude || lat) && (role != Role::Longitude || lon))
                    continue;
                std::vector<double> values = coordinateValues(file, *var);
                if (values.empty())
                    continue;
                netcdf::requireDegrees(file, *var, role);
                checkGeographic(file, role, file.dimensionName(dim), values);
                if (role == Role::Longitude)
                    for (double &value : values)
                        value = values.front() + std::remainder(value - values.front(), 360.0);
                const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
                (role == Role::Latitude ? lat : lon) = std::make_pair(*lo, *hi);
            }
            if (!lon || !lat)
                file.fail("no 1-D latitude and longitude coordinates");
            return {std::remainder(0.5 * (lon->first + lon->second), 360.0), 0.5 * (lat->first + lat->second)};
        }
    }  // namespace glider
}  // namespace ompl
