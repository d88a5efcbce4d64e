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
#include <vector>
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
            constexpr double degree = boost::math::double_constants::degree;
            constexpr double kmPerDegreeLat = 110.574;
            constexpr double kmPerDegreeLonEquator = 111.320;

            double smoothstep(double s)
            {
                s = std::clamp(s, 0.0, 1.0);
                return s * s * (3.0 - 2.0 * s);
            }

            /** The coastline's longitude every half degree of latitude from 37S to 26S: the NSW and south
                Queensland coast, simplified (and kept west of the mission end points). */
            constexpr double coastLat0 = -37.0, coastStep = 0.5;
            constexpr std::array<double, 23> coastLon = {149.95, 150.05, 150.15, 150.35, 150.75, 150.92, 151.18, 151.40,
                                                         151.72, 152.20, 152.52, 152.88, 153.02, 153.10, 153.22, 153.35,
                                                         153.50, 153.62, 153.52, 153.45, 153.42, 153.15, 153.10};

            /** Catmull-Rom spline of the coastline: longitude and d(lon)/d(lat) at a latitude. */
            std::pair<double, double> coast(double lat)
            {
                const double s = std::clamp((lat - coastLat0) / coastStep, 0.0, coastLon.size() - 1.0 - 1e-12);
                const std::size_t i = static_cast<std::size_t>(s);
                const double f = s - static_cast<double>(i);
                auto at = [](std::ptrdiff_t k)
                {
                    return coastLon[static_cast<std::size_t>(
                        std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(coastLon.size()) - 1))];
                };
                const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(i);
                const double p0 = at(k - 1), p1 = at(k), p2 = at(k + 1), p3 = at(k + 2);
                const double m1 = 0.5 * (p2 - p0), m2 = 0.5 * (p3 - p1);
                const double f2 = f * f, f3 = f2 * f;
                const double value =
                    (2 * f3 - 3 * f2 + 1) * p1 + (f3 - 2 * f2 + f) * m1 + (-2 * f3 + 3 * f2) * p2 + (f3 - f2) * m2;
                const double slope =
                    (6 * f2 - 6 * f) * p1 + (3 * f2 - 4 * f + 1) * m1 + (-6 * f2 + 6 * f) * p2 + (3 * f2 - 2 * f) * m2;
                return {value, slope / coastStep};
            }

            /** Distance offshore (km, negative inland) normal to the coast, and the coast's southward unit tangent
                (east, north). */
            struct CoastFrame
            {
                double distance;
                Eigen::Vector2d south;
            };

            CoastFrame coastFrame(double lon, double lat)
            {
                const auto [lonCoast, dLonDLat] = coast(lat);
                const double kmPerDegreeLon = kmPerDegreeLonEquator * std::cos(lat * degree);
                const Eigen::Vector2d north(dLonDLat * kmPerDegreeLon, kmPerDegreeLat);
                const double cosAngle = north.y() / north.norm();
                return {(lon - lonCoast) * kmPerDegreeLon * cosAngle, -north.normalized()};
            }

            /** Shelf width (km): about 22 km off northern NSW widening to 32 km off Sydney. */
            double shelfWidth(double lat)
            {
                return 22.0 + 10.0 * smoothstep((-30.0 - lat) / 3.0);
            }

            /** An eddy drifting linearly: centre, radius (km), peak speed (m/s, > 0 counter-clockwise), e-folding
                depth (m). */
            struct Eddy
            {
                double lon0, lat0, lonRate, latRate;  // deg, deg per day
                double radius, speed, depthScale;
            };

            // Warm-core (anticyclonic: counter-clockwise in the southern hemisphere) eddy off Sydney and cold-core
            // (cyclonic: clockwise) eddy off Coffs Harbour, both drifting south-west at about 5 km/day, as EAC
            // eddies do.
            const Eddy warmEddy{153.10, -34.10, -0.045, -0.030, 75.0, 1.0, 700.0};
            const Eddy coldEddy{153.95, -30.40, -0.035, -0.035, 45.0, -0.5, 400.0};

            /** An eddy's velocity above the depth decay: v = s (-dy, dx) with s = scale * exp(-depth / depthScale). */
            struct EddyPart
            {
                double scale, dx, dy;  // 1/s-like (m/s per km), km
            };

            EddyPart eddyPart(const Eddy &e, double lon, double lat, double day, const Eigen::Vector2d &offsetKm,
                              double strength)
            {
                const double lonC =
                    e.lon0 + e.lonRate * day + offsetKm.x() / (kmPerDegreeLonEquator * std::cos(e.lat0 * degree));
                const double latC = e.lat0 + e.latRate * day + offsetKm.y() / kmPerDegreeLat;
                const double dx = (lon - lonC) * kmPerDegreeLonEquator * std::cos(latC * degree);
                const double dy = (lat - latC) * kmPerDegreeLat;
                const double r2 = (dx * dx + dy * dy) / (e.radius * e.radius);
                // Gaussian eddy: tangential speed peaks (at e.speed) on r = radius.
                return {e.speed * strength * std::exp(0.5 * (1.0 - r2)) / e.radius, dx, dy};
            }

            constexpr double twoPi = boost::math::double_constants::two_pi;

            /** The jet's strength relative to its day-0 value: a 15-day swell and a 5-day pulse (EAC transport
                varies on both scales), 0.73-1.27. */
            double jetStrength(double day)
            {
                return 1.0 + 0.14 * std::sin(twoPi * day / 15.0) + 0.2 * std::sin(twoPi * day / 5.0);
            }

            /** Offshore displacement (km) of the jet core: a meander of 25 km amplitude and 2.8 degrees of latitude
                wavelength travelling south at 0.47 degrees/day (one period in 6 days). */
            double jetMeander(double lat, double day, double phase)
            {
                return 25.0 * std::sin(twoPi * (lat / 2.8 + day / 6.0) + phase);
            }

            /** Latitude (deg) where the EAC separates from the coast: it wanders 0.3 degrees either side of 32.6S
                over 11 days. */
            double separationLatitude(double day)
            {
                return -32.6 + 0.3 * std::sin(twoPi * day / 11.0);
            }

            /** Everything of the current at (lon, lat, day) but its decay with depth, so that a column of nodes
                costs one evaluation; combine() adds the depth decay in the order current() always has, so that
                the bundled field is bit-for-bit what it was. */
            struct Column
            {
                Eigen::Vector2d south;  // the coast's southward tangent, the jet's direction
                double jet, front;      // m/s at the surface
                EddyPart warm, cold;
                Eigen::Vector2d noise;  // weighted mesoscale noise at the surface (m/s)
                bool hasNoise;
            };

            /** e-folding depth (m) of the mesoscale noise: surface-intensified like the eddy kinetic energy. */
            constexpr double noiseDepthScale = 400.0;

            /** The depth decay of each part of the field at one depth. */
            struct DepthFactors
            {
                double jet, front, warm, cold, noise;
            };

            DepthFactors depthFactors(double depth)
            {
                return {std::exp(-depth / 420.0), std::exp(-depth / 400.0), std::exp(-depth / warmEddy.depthScale),
                        std::exp(-depth / coldEddy.depthScale), std::exp(-depth / noiseDepthScale)};
            }

            Eigen::Vector2d combine(const Column &c, const DepthFactors &f)
            {
                const double jet = c.jet * f.jet;
                Eigen::Vector2d v = jet * c.south;
                v.x() += c.front * f.front;
                const double warm = c.warm.scale * f.warm, cold = c.cold.scale * f.cold;
                v += Eigen::Vector2d(-warm * c.warm.dy, warm * c.warm.dx);
                v += Eigen::Vector2d(-cold * c.cold.dy, cold * c.cold.dx);
                if (c.hasNoise)
                    v += c.noise * f.noise;
                return v;
            }

            // ------------------------------------------------------------------ deterministic random numbers

            /** splitmix64: a portable generator (std::normal_distribution differs between standard libraries, and
                the files must be the same everywhere). */
            class Draws
            {
            public:
                explicit Draws(std::uint64_t seed) : state_(seed) {}
                double uniform()
                {
                    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
                    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
                    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
                    z ^= z >> 31;
                    return static_cast<double>(z >> 11) * 0x1.0p-53;
                }
                /** -1 or +1. */
                double sign() { return uniform() < 0.5 ? -1.0 : 1.0; }
                /** A unit vector in a uniformly random direction. */
                Eigen::Vector2d direction()
                {
                    const double angle = twoPi * uniform();
                    return {std::cos(angle), std::sin(angle)};
                }

            private:
                std::uint64_t state_;
            };

            // ------------------------------------------------------------------ mesoscale noise

            /** One Fourier mode of the noise's streamfunction psi = (amplitude / |k|) cos(k.x - omega t + phase), so
                its velocity (-dpsi/dy, dpsi/dx) has peak speed amplitude and no divergence. */
            struct NoiseMode
            {
                double kx, ky;     // rad/km
                double amplitude;  // m/s
                double omega;      // rad/day: k . c for the mode's own drift velocity c
                double phase;      // rad
            };

            /** rms surface speed (m/s) of the noise. */
            constexpr double noiseRms = 0.08;
            /** Tangent-plane origin of the noise (the grid's centre), so that it is divergence-free in km. */
            constexpr double noiseLon0 = 152.75, noiseLat0 = -31.5;

            const std::vector<NoiseMode> &noiseModes()
            {
                static const std::vector<NoiseMode> modes = []
                {
                    Draws draws(0x6e6f697365ULL);  // "noise"
                    std::vector<NoiseMode> m(24);
                    double energy = 0.0;
                    for (NoiseMode &mode : m)
                    {
                        // Wavelengths 30-150 km, log-uniform; any direction; each drifting 2-10 km/day its own way,
                        // so the pattern deforms and decorrelates over days instead of only translating.
                        const double wavelength = 30.0 * std::pow(5.0, draws.uniform());
                        const Eigen::Vector2d k = (twoPi / wavelength) * draws.direction();
                        const Eigen::Vector2d drift = (2.0 + 8.0 * draws.uniform()) * draws.direction();
                        mode.kx = k.x();
                        mode.ky = k.y();
                        mode.omega = k.dot(drift);
                        mode.phase = twoPi * draws.uniform();
                        mode.amplitude = 0.5 + draws.uniform();
                        energy += 0.5 * mode.amplitude * mode.amplitude;
                    }
                    // Scale to the chosen rms speed (a mode's mean square speed is amplitude^2 / 2).
                    for (NoiseMode &mode : m)
                        mode.amplitude *= noiseRms / std::sqrt(energy);
                    return m;
                }();
                return modes;
            }

            Eigen::Vector2d surfaceNoise(double lon, double lat, double day)
            {
                const double x = (lon - noiseLon0) * kmPerDegreeLonEquator * std::cos(noiseLat0 * degree);
                const double y = (lat - noiseLat0) * kmPerDegreeLat;
                Eigen::Vector2d v(0.0, 0.0);
                for (const NoiseMode &m : noiseModes())
                {
                    const double s =
                        m.amplitude / std::hypot(m.kx, m.ky) * std::sin(m.kx * x + m.ky * y - m.omega * day + m.phase);
                    v += Eigen::Vector2d(m.ky * s, -m.kx * s);
                }
                return v;
            }

            Column column(double lon, double lat, double day, const demo::OceanState &state)
            {
                const CoastFrame frame = coastFrame(lon, lat);
                const double shelf = shelfWidth(lat);
                const double clock = day + state.timeShiftDays;
                // The EAC: a southward jet 25 km outside the shelf break (meandering +-25 km), 1.4 m/s on day 0
                // (1.0-1.8 m/s as it pulses), weakening to 30% south of its separation.
                const double core = shelf + 25.0 + jetMeander(lat, clock, state.meanderPhase);
                const double separated = separationLatitude(clock) + state.separationOffsetDeg;
                const double attached = 0.3 + 0.7 * smoothstep((lat - separated + 0.6) / 1.2);
                const double strength = jetStrength(clock) * state.jetStrength;
                Column c;
                c.south = frame.south;
                c.jet = 1.4 * strength * attached * std::exp(-std::pow((frame.distance - core) / 22.0, 2));
                // The separated EAC turning east (the Tasman Front), offshore of the jet core.
                c.front = 0.7 * strength * std::exp(-std::pow((lat - separated) / 0.25, 2)) *
                          smoothstep((frame.distance - core) / 40.0);
                c.warm = eddyPart(warmEddy, lon, lat, day, state.warmEddyOffsetKm, state.warmEddyStrength);
                c.cold = eddyPart(coldEddy, lon, lat, day, state.coldEddyOffsetKm, state.coldEddyStrength);
                c.hasNoise = state.noiseWeight != 0.0;
                c.noise = c.hasNoise ? Eigen::Vector2d(state.noiseWeight * surfaceNoise(lon, lat, day))
                                     : Eigen::Vector2d(0.0, 0.0);
                return c;
            }

            // ------------------------------------------------------------------ forecast errors

            /** How a forecast's parameters are wrong at one lead time: additive errors of every OceanState field. */
            struct StateError
            {
                Eigen::Vector2d warmKm, coldKm;
                double warmStrength, coldStrength, meanderPhase, jetStrength, timeShiftDays, separationDeg;
            };

            /** Error growth with lead (days): linear at first (a drift or propagation-speed error displaces a
                feature in proportion to time), saturating over errorSaturationDays as a forecast loses its skill
                (so that the truth, which carries the day-0 forecast's error over 15 days, stays an EAC). */
            constexpr double errorSaturationDays = 4.0;

            double errorGrowth(double lead)
            {
                return errorSaturationDays * std::tanh(lead / errorSaturationDays);
            }

            /** The error of forecast \a issue (member 0 is the deterministic forecast; an ensemble's further members
                would be further draws of the same distribution) at \a lead days: each part a + b errorGrowth(lead), in
                a direction (or with a sign) and a size factor (0.85-1.15) drawn once per issue, so that the error grows
                steadily along one direction as real ones do and every issue's error is of the calibrated size
                (docs/data.md, "Truth and forecasts"). */
            StateError forecastError(int issue, int member, double lead)
            {
                Draws draws(0x666f726563617374ULL ^ (static_cast<std::uint64_t>(issue) << 32) ^
                            static_cast<std::uint64_t>(member));
                const double g = errorGrowth(std::max(lead, 0.0));
                auto size = [&](double a, double b) { return (0.85 + 0.3 * draws.uniform()) * (a + b * g); };
                StateError e;
                // Placement and timing grow; strengths grow little (forecasts misplace features more than they
                // misjudge them, and a growing strength error would push the truth's jet past an EAC's 2.2 m/s).
                // Eddy centres: 8 km at analysis (about a tenth of the warm eddy's radius), +6 km/day.
                e.warmKm = size(8.0, 6.0) * draws.direction();
                e.coldKm = size(8.0, 6.0) * draws.direction();
                e.warmStrength = size(0.04, 0.01) * draws.sign();
                e.coldStrength = size(0.04, 0.01) * draws.sign();
                // The meander: 0.22 rad (5.5 km of core position) at analysis, +0.13 rad/day.
                e.meanderPhase = size(0.22, 0.13) * draws.sign();
                e.jetStrength = size(0.03, 0.005) * draws.sign();
                // The jet's pulse, meander and separation mistimed by 0.1 day + 0.11 day/day.
                e.timeShiftDays = size(0.1, 0.11) * draws.sign();
                // The separation latitude: 0.08 deg (9 km) + 0.06 deg/day.
                e.separationDeg = size(0.08, 0.06) * draws.sign();
                return e;
            }

            demo::OceanState perturbed(demo::OceanState s, const StateError &e, double sign)
            {
                s.warmEddyOffsetKm += sign * e.warmKm;
                s.coldEddyOffsetKm += sign * e.coldKm;
                s.warmEddyStrength += sign * e.warmStrength;
                s.coldEddyStrength += sign * e.coldStrength;
                s.meanderPhase += sign * e.meanderPhase;
                s.jetStrength += sign * e.jetStrength;
                s.timeShiftDays += sign * e.timeShiftDays;
                s.separationOffsetDeg += sign * e.separationDeg;
                return s;
            }

            /** What a forecast knows of the truth's mesoscale noise: the analysis assimilated part of it, and the
                model loses it over a few days. */
            constexpr double noiseKnownAtAnalysis = 0.5, noiseMemoryDays = 1.5;

            // ---------------------------------------------------------------------------------- writing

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

            /** The parts in which the HYCOM and CMEMS layouts differ; everything else is written alike. */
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
                StateOfDay state;
                int deflateLevel;
            };

            void writeForecast(const std::string &path, double epoch, const ForecastLayout &layout)
            {
                const ForecastGrid &g = layout.grid;
                Writer w(path);
                globalAttributes(w, layout.title);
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
                // The stored scale_factor is a float, as in HYCOM: pack with exactly the value readers apply.
                const double scale = static_cast<double>(0.001f);
                const short packedFill = -30000;
                const float floatFill = 1e20f;
                std::vector<int> velocity;
                for (const auto &[name, longName, standard] : layout.velocityNames)
                {
                    const int var = w.variable(name, layout.packed ? NC_SHORT : NC_FLOAT, {dt, dz, dy, dx});
                    w.compress(var, {1, 1, g.lats.size(), g.lons.size()}, layout.deflateLevel);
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
                // Sample at the coordinates as stored, so that the file's values belong to its nodes.
                ForecastGrid stored = g;
                if (layout.coordinateType == NC_FLOAT)
                    for (auto *axis : {&stored.depths, &stored.lats, &stored.lons})
                        for (double &x : *axis)
                            x = static_cast<float>(x);
                if (layout.packed)
                {
                    std::vector<short> u, v;
                    sample<short>(
                        stored, layout.state, [&](double x) { return static_cast<short>(std::lround(x / scale)); },
                        packedFill, u, v);
                    w.put(velocity[0], u);
                    w.put(velocity[1], v);
                }
                else
                {
                    std::vector<float> u, v;
                    sample<float>(
                        stored, layout.state, [](double x) { return static_cast<float>(x); }, floatFill, u, v);
                    w.put(velocity[0], u);
                    w.put(velocity[1], v);
                }
                w.close();
            }

            /** The HYCOM layout and grid of eac_hycom.nc, at \a times (days) of the ocean \a state, deflated at
                \a deflateLevel. */
            void writeHycom(const std::string &path, double epoch, const std::string &title,
                            const std::vector<double> &times, const StateOfDay &state, int deflateLevel)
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
                layout.state = state;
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
                layout.state = bundled;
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

        namespace demo
        {
            const char *epochIso()
            {
                return "2024-01-01T00:00:00Z";
            }

            double elevation(double lon, double lat)
            {
                const double d = coastFrame(lon, lat).distance;
                if (d <= 0.0)
                    return std::min(1200.0, 15.0 + 8.0 * -d);  // a coastal plain rising to the ranges
                const double shelf = shelfWidth(lat);
                if (d <= shelf)
                    return -(10.0 + 140.0 * d / shelf);  // 150 m at the shelf break
                // The slope falls to the Tasman abyssal plain (~4800 m), with gentle canyons along it.
                const double slope = 4650.0 * std::tanh((d - shelf) / 45.0);
                return -(150.0 + slope * (1.0 + 0.04 * std::sin(twoPi * lat / 0.7)));
            }

            Eigen::Vector2d current(double lon, double lat, double depth, double day)
            {
                return current(lon, lat, depth, day, OceanState{});
            }

            Eigen::Vector2d current(double lon, double lat, double depth, double day, const OceanState &state)
            {
                return combine(column(lon, lat, day, state), depthFactors(depth));
            }

            Eigen::Vector2d mesoscaleNoise(double lon, double lat, double depth, double day)
            {
                return surfaceNoise(lon, lat, day) * std::exp(-depth / noiseDepthScale);
            }

            OceanState truthState(double day)
            {
                OceanState truth;
                truth.noiseWeight = 1.0;
                return perturbed(truth, forecastError(0, 0, day), -1.0);
            }

            OceanState forecastState(int issueDay, double day)
            {
                // Issue 0 is the bundled field itself; the truth is defined from it (truthState).
                if (issueDay == 0)
                    return {};
                const double lead = std::max(day - issueDay, 0.0);
                OceanState forecast = perturbed(truthState(day), forecastError(issueDay, 0, lead), 1.0);
                forecast.noiseWeight = noiseKnownAtAnalysis * std::exp(-lead / noiseMemoryDays);
                return forecast;
            }

            Eigen::Vector2d truthCurrent(double lon, double lat, double depth, double day)
            {
                return current(lon, lat, depth, day, truthState(day));
            }

            Eigen::Vector2d forecastCurrent(int issueDay, double lon, double lat, double depth, double day)
            {
                return current(lon, lat, depth, day, forecastState(issueDay, day));
            }
        }  // namespace demo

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
                       range(0.0, 1.0, 16), bundled, 9);
            writeCmems(files.cmems, epoch);
            writeBathymetry(files.bathymetry);
            return files;
        }

        DemoForecastFiles writeDemoForecasts(const std::string &directory)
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
                       range(0.0, 0.125, 121), demo::truthState, level);
            std::string manifest =
                "# written by ompl_glider make-demo-data --forecasts\ntruth: eac_truth.nc\nforecasts:\n";
            for (int issue = 0; issue < demo::forecastIssues; ++issue)
            {
                const std::string issued = netcdf::isoTime(epoch + 86400.0 * issue);
                const std::string name =
                    "eac_forecast_" + issued.substr(0, 4) + issued.substr(5, 2) + issued.substr(8, 2) + ".nc";
                files.forecasts.push_back((dir / name).string());
                files.issued.push_back(issued);
                writeHycom(
                    files.forecasts.back(), epoch,
                    "Synthetic EAC forecast issued " + issued + ", HYCOM GOFS 3.1 layout",
                    range(issue, 0.25, static_cast<std::size_t>(4 * demo::forecastHorizonDays) + 1),
                    [issue](double day) { return demo::forecastState(issue, day); }, level);
                manifest += "  - {path: " + name + ", issued: \"" + issued + "\"}\n";
            }
            writeFileAtomically(files.manifest, manifest);
            return files;
        }
    }  // namespace glider
}  // namespace ompl
