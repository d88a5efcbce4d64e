// The bundled synthetic EAC data set. The field is analytic (demo::current, demo::elevation) and sampled onto
// HYCOM, CMEMS and GEBCO conventions; docs/data.md describes it and data/README.md gives the command. Beside it, a
// truth and daily forecasts that disagree with it the way real ones do (docs/data.md, "Truth and forecasts").
#include "ompl_glider/flow/DemoData.hpp"
#include <boost/math/constants/constants.hpp>
#include <netcdf.h>
#include <netcdf_mem.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <numeric>
#include <vector>
#include "DemoOcean.hpp"
#include "ompl_glider/netcdf/NetcdfFile.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/ThreadPool.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using namespace demo_ocean;

            /** A NetCDF file built in memory and written atomically on close. */
            class Writer
            {
            public:
                explicit Writer(std::string path) : path_(std::move(path))
                {
                    check(nc_create_mem(path_.c_str(), NC_NETCDF4 | NC_CLOBBER, 1 << 20, &id_), "cannot create");
                }
                ~Writer()
                {
                    if (open_)
                    {
                        NC_memio memio;
                        if (nc_close_memio(id_, &memio) == NC_NOERR)
                            std::free(memio.memory);
                    }
                }
                int id() const { return id_; }
                void check(int status, const std::string &what) const
                {
                    if (status != NC_NOERR)
                        throw InputError(path_ + ": " + what + " (" + nc_strerror(status) + ")");
                }
                int dimension(const std::string &name, std::size_t length)
                {
                    int dim;
                    check(nc_def_dim(id_, name.c_str(), length, &dim), "cannot define dimension " + name);
                    return dim;
                }
                int variable(const std::string &name, nc_type type, const std::vector<int> &dims)
                {
                    int var;
                    check(nc_def_var(id_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &var),
                          "cannot define variable " + name);
                    return var;
                }
                /** Shuffle + deflate at \a level (1-9), chunked by horizontal slab. */
                void compress(int var, const std::vector<std::size_t> &chunks, int level)
                {
                    check(nc_def_var_chunking(id_, var, NC_CHUNKED, chunks.data()), "cannot chunk");
                    check(nc_def_var_deflate(id_, var, 1, 1, level), "cannot compress");
                }
                void text(int var, const std::string &name, const std::string &value)
                {
                    check(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()),
                          "cannot write attribute " + name);
                }
                void number(int var, const std::string &name, nc_type type, double value)
                {
                    check(nc_put_att_double(id_, var, name.c_str(), type, 1, &value), "cannot write attribute " + name);
                }
                void endDefinitions() { check(nc_enddef(id_), "cannot end definitions"); }
                void put(int var, const std::vector<double> &values)
                {
                    check(nc_put_var_double(id_, var, values.data()), "cannot write data");
                }
                void put(int var, const std::vector<short> &values)
                {
                    check(nc_put_var_short(id_, var, values.data()), "cannot write data");
                }
                void put(int var, const std::vector<float> &values)
                {
                    check(nc_put_var_float(id_, var, values.data()), "cannot write data");
                }
                /** A hyperslab of values already in the variable's own type (no conversion). */
                template <typename T>
                void put(int var, const std::vector<std::size_t> &start, const std::vector<std::size_t> &count,
                         const std::vector<T> &values)
                {
                    check(nc_put_vara(id_, var, start.data(), count.data(), values.data()), "cannot write data");
                }
                void close()
                {
                    NC_memio memio;
                    open_ = false;
                    check(nc_close_memio(id_, &memio), "cannot finish");
                    const std::string bytes(static_cast<const char *>(memio.memory), memio.size);
                    std::free(memio.memory);
                    writeFileAtomically(path_, bytes);
                }

            private:
                std::string path_;
                int id_{-1};
                bool open_{true};
            };

            std::vector<double> range(double first, double step, std::size_t n)
            {
                std::vector<double> v(n);
                for (std::size_t i = 0; i < n; ++i)
                    v[i] = first + step * static_cast<double>(i);
                return v;
            }

            void globalAttributes(Writer &w, const std::string &title)
            {
                w.text(NC_GLOBAL, "Conventions", "CF-1.6");
                w.text(NC_GLOBAL, "title", title);
                w.text(NC_GLOBAL, "source", "ompl_glider make-demo-data (synthetic, analytic; not a real forecast)");
                w.text(NC_GLOBAL, "comment",
                       "Synthetic East Australian Current for ompl_glider's demo missions; see docs/data.md.");
            }

            void latLonAttributes(Writer &w, int lat, int lon)
            {
                w.text(lat, "standard_name", "latitude");
                w.text(lat, "units", "degrees_north");
                w.text(lat, "axis", "Y");
                w.text(lon, "standard_name", "longitude");
                w.text(lon, "units", "degrees_east");
                w.text(lon, "axis", "X");
            }

            struct ForecastGrid
            {
                std::vector<double> times, depths, lats, lons;  // times in days after the epoch
            };

            /** The ocean a file holds: its state on each day. */
            using StateOfDay = std::function<demo::OceanState(double day)>;

            /** Samples the field at every node and packs it with \a pack, \a fill on land and below the seabed (as
                HYCOM and CMEMS do), one time slice per task in parallel (each writes only its own slice, so the
                values do not depend on the thread count). */
            template <typename T>
            void sample(const ForecastGrid &g, const StateOfDay &stateOf, const std::function<T(double)> &pack, T fill,
                        std::vector<T> &u, std::vector<T> &v)
            {
                const std::size_t nz = g.depths.size(), ny = g.lats.size(), nx = g.lons.size();
                std::vector<DepthFactors> factors;
                for (double depth : g.depths)
                    factors.push_back(depthFactors(depth));
                // Water nodes: below sea level and not below the seabed.
                std::vector<double> seabed(ny * nx);
                for (std::size_t iy = 0; iy < ny; ++iy)
                    for (std::size_t ix = 0; ix < nx; ++ix)
                        seabed[iy * nx + ix] = -demo::elevation(g.lons[ix], g.lats[iy]);
                u.assign(g.times.size() * nz * ny * nx, fill);
                v = u;
                parallelRun(g.times.size(), 0,
                            [&](std::size_t it)
                            {
                                const double day = g.times[it];
                                const demo::OceanState state = stateOf(day);
                                for (std::size_t iy = 0; iy < ny; ++iy)
                                    for (std::size_t ix = 0; ix < nx; ++ix)
                                    {
                                        const Column c = column(g.lons[ix], g.lats[iy], day, state);
                                        for (std::size_t iz = 0; iz < nz; ++iz)
                                        {
                                            if (!(seabed[iy * nx + ix] >= std::max(g.depths[iz], 1e-9)))
                                                continue;
                                            const Eigen::Vector2d value = combine(c, factors[iz]);
                                            const std::size_t n = ((it * nz + iz) * ny + iy) * nx + ix;
                                            u[n] = pack(value.x());
                                            v[n] = pack(value.y());
                                        }
                                    }
                            });
            }

            /** The parts in which the HYCOM and CMEMS layouts differ, and the ocean (or oceans) a file holds;
                everything else is written alike. */
            struct ForecastLayout
            {
                std::string title;
                ForecastGrid grid;
                std::string latName, lonName;
                nc_type coordinateType;  // depth, lat, lon (time is always double)
                std::vector<std::pair<std::string, std::string>> timeAttributes, depthAttributes;
                std::string timeOrigin;                                   // ISO time the "hours since" counts from
                std::array<std::array<std::string, 3>, 2> velocityNames;  // name, long_name, standard_name
                std::string velocityUnits;
                bool packed;  // shorts with a scale factor (HYCOM) or floats (CMEMS)
                // One state: a forecast. More: an ensemble, its members along a leading CF realization dimension.
                std::vector<StateOfDay> members;
                int deflateLevel;
            };

            void writeForecast(const std::string &path, double epoch, const ForecastLayout &layout)
            {
                const ForecastGrid &g = layout.grid;
                Writer w(path);
                globalAttributes(w, layout.title);
                const bool ensemble = layout.members.size() > 1;
                const int dr = ensemble ? w.dimension("realization", layout.members.size()) : -1;
                const int dt = w.dimension("time", g.times.size()), dz = w.dimension("depth", g.depths.size());
                const int dy = w.dimension(layout.latName, g.lats.size());
                const int dx = w.dimension(layout.lonName, g.lons.size());
                const int vt = w.variable("time", NC_DOUBLE, {dt}),
                          vz = w.variable("depth", layout.coordinateType, {dz});
                const int vy = w.variable(layout.latName, layout.coordinateType, {dy});
                const int vx = w.variable(layout.lonName, layout.coordinateType, {dx});
                for (const auto &[name, value] : layout.timeAttributes)
                    w.text(vt, name, value);
                for (const auto &[name, value] : layout.depthAttributes)
                    w.text(vz, name, value);
                latLonAttributes(w, vy, vx);
                const int vr = ensemble ? w.variable("realization", NC_INT, {dr}) : -1;
                if (ensemble)
                {
                    w.text(vr, "standard_name", "realization");
                    w.text(vr, "long_name", "ensemble member");
                    w.text(vr, "units", "1");
                }
                std::vector<int> dims{dt, dz, dy, dx};
                std::vector<std::size_t> chunks{1, 1, g.lats.size(), g.lons.size()};
                if (ensemble)
                {
                    dims.insert(dims.begin(), dr);
                    chunks.insert(chunks.begin(), 1);
                }
                // The stored scale_factor is a float, as in HYCOM: pack with exactly the value readers apply.
                const double scale = static_cast<double>(0.001f);
                const short packedFill = -30000;
                const float floatFill = 1e20f;
                std::vector<int> velocity;
                for (const auto &[name, longName, standard] : layout.velocityNames)
                {
                    const int var = w.variable(name, layout.packed ? NC_SHORT : NC_FLOAT, dims);
                    w.compress(var, chunks, layout.deflateLevel);
                    w.text(var, "long_name", longName);
                    w.text(var, "standard_name", standard);
                    w.text(var, "units", layout.velocityUnits);
                    if (layout.packed)
                    {
                        w.number(var, "_FillValue", NC_SHORT, packedFill);
                        w.number(var, "missing_value", NC_SHORT, packedFill);
                        w.number(var, "scale_factor", NC_FLOAT, 0.001);
                        w.number(var, "add_offset", NC_FLOAT, 0.0);
                    }
                    else
                        w.number(var, "_FillValue", NC_FLOAT, floatFill);
                    velocity.push_back(var);
                }
                w.endDefinitions();
                const double hoursFromOrigin = (epoch - *netcdf::parseIsoTime(layout.timeOrigin)) / 3600.0;
                std::vector<double> hours;
                for (double day : g.times)
                    hours.push_back(hoursFromOrigin + 24.0 * day);
                w.put(vt, hours);
                w.put(vz, g.depths);
                w.put(vy, g.lats);
                w.put(vx, g.lons);
                if (ensemble)
                {
                    std::vector<double> index(layout.members.size());
                    std::iota(index.begin(), index.end(), 0.0);
                    w.put(vr, index);
                }
                // Sample at the coordinates as stored, so that the file's values belong to its nodes.
                ForecastGrid stored = g;
                if (layout.coordinateType == NC_FLOAT)
                    for (auto *axis : {&stored.depths, &stored.lats, &stored.lons})
                        for (double &x : *axis)
                            x = static_cast<float>(x);
                // One member at a time, so that an ensemble needs the memory of one forecast.
                std::vector<std::size_t> start(dims.size(), 0),
                    count{g.times.size(), g.depths.size(), g.lats.size(), g.lons.size()};
                if (ensemble)
                    count.insert(count.begin(), 1);
                auto write = [&](auto pack, auto fill)
                {
                    using T = decltype(fill);
                    std::vector<T> u, v;
                    for (std::size_t k = 0; k < layout.members.size(); ++k)
                    {
                        sample<T>(stored, layout.members[k], pack, fill, u, v);
                        start[0] = ensemble ? k : 0;
                        w.put(velocity[0], start, count, u);
                        w.put(velocity[1], start, count, v);
                    }
                };
                if (layout.packed)
                    write([&](double x) { return static_cast<short>(std::lround(x / scale)); }, packedFill);
                else
                    write([](double x) { return static_cast<float>(x); }, floatFill);
                w.close();
            }

            /** The HYCOM layout and grid of eac_hycom.nc, at \a times (days) of the ocean \a members (one: a
                forecast; more: an ensemble), deflated at \a deflateLevel. */
            void writeHycom(const std::string &path, double epoch, const std::string &title,
                            const std::vector<double> &times, const std::vector<StateOfDay> &members, int deflateLevel)
            {
                ForecastLayout layout;
                layout.title = title;
                layout.grid.times = times;
                layout.grid.depths = range(0.0, 165.0, 7);
                layout.grid.lats = range(-36.0, 0.05, 181);
                layout.grid.lons = range(151.0, 0.035, 101);
                layout.latName = "lat";
                layout.lonName = "lon";
                layout.coordinateType = NC_DOUBLE;
                layout.timeAttributes = {{"long_name", "Valid Time"},
                                         {"units", "hours since 2000-01-01 00:00:00"},
                                         {"calendar", "gregorian"},
                                         {"axis", "T"}};
                layout.depthAttributes = {{"long_name", "Depth"},
                                          {"standard_name", "depth"},
                                          {"units", "m"},
                                          {"positive", "down"},
                                          {"axis", "Z"}};
                layout.timeOrigin = "2000-01-01T00:00:00Z";
                layout.velocityNames = {{{"water_u", "Eastward Water Velocity", "eastward_sea_water_velocity"},
                                         {"water_v", "Northward Water Velocity", "northward_sea_water_velocity"}}};
                layout.velocityUnits = "m/s";
                layout.packed = true;
                layout.members = members;
                layout.deflateLevel = deflateLevel;
                writeForecast(path, epoch, layout);
            }

            /** The bundled field: the default state every day. */
            demo::OceanState bundled(double)
            {
                return {};
            }

            void writeCmems(const std::string &path, double epoch)
            {
                ForecastLayout layout;
                layout.title = "Synthetic EAC forecast, Copernicus Marine (CMEMS) layout (uo/vo float)";
                // Daily means stamped at noon, on the 1/12 degree grid and (a subset of) the depth levels of
                // Copernicus Marine's global analysis and forecast.
                layout.grid.times = range(0.5, 1.0, 16);
                layout.grid.depths = {0.494025, 47.37369, 155.8507, 318.1274, 541.0889, 763.3331, 1045.854};
                layout.grid.lats = range(-36.0, 1.0 / 12.0, 109);
                layout.grid.lons = range(151.0, 1.0 / 12.0, 43);
                layout.latName = "latitude";
                layout.lonName = "longitude";
                layout.coordinateType = NC_FLOAT;
                layout.timeAttributes = {{"standard_name", "time"},
                                         {"units", "hours since 1950-01-01"},
                                         {"calendar", "gregorian"},
                                         {"axis", "T"}};
                layout.depthAttributes = {
                    {"standard_name", "depth"}, {"units", "m"}, {"positive", "down"}, {"axis", "Z"}};
                layout.timeOrigin = "1950-01-01T00:00:00Z";
                layout.velocityNames = {{{"uo", "Eastward velocity", "eastward_sea_water_velocity"},
                                         {"vo", "Northward velocity", "northward_sea_water_velocity"}}};
                layout.velocityUnits = "m s-1";
                layout.packed = false;
                layout.members = {bundled};
                layout.deflateLevel = 9;
                writeForecast(path, epoch, layout);
            }

            void writeBathymetry(const std::string &path)
            {
                // One arc-minute, GEBCO's layout: elevation(lat, lon) as short metres.
                const std::vector<double> lats = range(-36.0, 1.0 / 60.0, 541), lons = range(151.0, 1.0 / 60.0, 211);
                Writer w(path);
                globalAttributes(w, "Synthetic NSW shelf and slope bathymetry, GEBCO layout");
                const int dy = w.dimension("lat", lats.size()), dx = w.dimension("lon", lons.size());
                const int vy = w.variable("lat", NC_DOUBLE, {dy}), vx = w.variable("lon", NC_DOUBLE, {dx});
                latLonAttributes(w, vy, vx);
                const int ve = w.variable("elevation", NC_SHORT, {dy, dx});
                w.compress(ve, {lats.size(), lons.size()}, 9);
                w.text(ve, "long_name", "Elevation relative to sea level");
                w.text(ve, "standard_name", "height_above_mean_sea_level");
                w.text(ve, "units", "m");
                w.number(ve, "_FillValue", NC_SHORT, 32767);
                w.endDefinitions();
                w.put(vy, lats);
                w.put(vx, lons);
                std::vector<short> elevation(lats.size() * lons.size());
                for (std::size_t i = 0; i < lats.size(); ++i)
                    for (std::size_t j = 0; j < lons.size(); ++j)
                        elevation[i * lons.size() + j] =
                            static_cast<short>(std::lround(demo::elevation(lons[j], lats[i])));
                w.put(ve, elevation);
                w.close();
            }
        }  // namespace

        DemoDataFiles writeDemoData(const std::string &directory)
        {
            std::error_code ec;
            std::filesystem::create_directories(directory, ec);
            if (ec)
                throw InputError(directory + ": cannot create the directory (" + ec.message() + ")");
            const std::filesystem::path dir(directory);
            DemoDataFiles files{(dir / "eac_hycom.nc").string(), (dir / "eac_cmems.nc").string(),
                                (dir / "eac_bathymetry.nc").string()};
            const double epoch = *netcdf::parseIsoTime(demo::epochIso());
            writeHycom(files.hycom, epoch,
                       "Synthetic EAC forecast, HYCOM GOFS 3.1 layout (water_u/water_v packed shorts)",
                       range(0.0, 1.0, 16), {bundled}, 9);
            writeCmems(files.cmems, epoch);
            writeBathymetry(files.bathymetry);
            return files;
        }

        DemoForecastFiles writeDemoForecasts(const std::string &directory, bool ensembles)
        {
            std::error_code ec;
            std::filesystem::create_directories(directory, ec);
            if (ec)
                throw InputError(directory + ": cannot create the directory (" + ec.message() + ")");
            const std::filesystem::path dir(directory);
            const double epoch = *netcdf::parseIsoTime(demo::epochIso());
            DemoForecastFiles files;
            files.truth = (dir / "eac_truth.nc").string();
            files.manifest = (dir / "forecasts.yaml").string();
            // Generated, not bundled: deflate level 4 writes them in a third of level 9's time for 7 % more bytes.
            const int level = 4;
            // The truth every 3 hours: a vehicle meets its changes between a forecast's 6-hourly fields.
            writeHycom(files.truth, epoch, "Synthetic EAC truth (hindcast), HYCOM GOFS 3.1 layout",
                       range(0.0, 0.125, 121), {demo::truthState}, level);
            std::string manifest =
                "# written by ompl_glider make-demo-data --forecasts\ntruth: eac_truth.nc\nforecasts:\n";
            for (int issue = 0; issue < demo::forecastIssues; ++issue)
            {
                const std::string issued = netcdf::isoTime(epoch + 86400.0 * issue);
                const std::string date = issued.substr(0, 4) + issued.substr(5, 2) + issued.substr(8, 2);
                const std::string name = "eac_forecast_" + date + ".nc";
                const std::vector<double> times =
                    range(issue, 0.25, static_cast<std::size_t>(4 * demo::forecastHorizonDays) + 1);
                files.forecasts.push_back((dir / name).string());
                files.issued.push_back(issued);
                writeHycom(files.forecasts.back(), epoch,
                           "Synthetic EAC forecast issued " + issued + ", HYCOM GOFS 3.1 layout", times,
                           {[issue](double day) { return demo::forecastState(issue, day); }}, level);
                manifest += "  - {path: " + name + ", issued: \"" + issued + "\"";
                if (ensembles)
                {
                    const std::string ensembleName = "eac_ensemble_" + date + ".nc";
                    std::vector<StateOfDay> members;
                    for (int k = 0; k < demo::ensembleMembers; ++k)
                        members.push_back([issue, k](double day) { return demo::memberState(issue, k, day); });
                    files.ensembles.push_back((dir / ensembleName).string());
                    writeHycom(files.ensembles.back(), epoch,
                               "Synthetic EAC ensemble issued " + issued + ", HYCOM GOFS 3.1 layout", times, members,
                               level);
                    manifest += ", ensemble: " + ensembleName;
                }
                manifest += "}\n";
            }
            writeFileAtomically(files.manifest, manifest);
            return files;
        }
    }  // namespace glider
}  // namespace ompl
