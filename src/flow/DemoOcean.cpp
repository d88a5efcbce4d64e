// The analytic ocean of the bundled synthetic EAC data set (docs/data.md): coast, shelf, the jet and its separation,
// two drifting eddies, mesoscale noise, and the forecasts' errors against the truth.
#include "DemoOcean.hpp"

#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ompl
{
    namespace glider
    {
        namespace demo_ocean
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

            /** e-folding depth (m) of the mesoscale noise: surface-intensified like the eddy kinetic energy. */
            constexpr double noiseDepthScale = 400.0;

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

            /** The noise at the surface. Realization 0 is the truth's; any other has the same modes (wavelengths,
                directions, drifts, amplitudes: the same statistics) with phases of its own, so it is an independent
                draw of the variability no forecast knows, as an ensemble member's own noise is. */
            Eigen::Vector2d surfaceNoise(double lon, double lat, double day, int realization)
            {
                const double x = (lon - noiseLon0) * kmPerDegreeLonEquator * std::cos(noiseLat0 * degree);
                const double y = (lat - noiseLat0) * kmPerDegreeLat;
                Draws phases(0x7068617365ULL ^ (static_cast<std::uint64_t>(realization) << 32));  // "phase"
                Eigen::Vector2d v(0.0, 0.0);
                for (const NoiseMode &m : noiseModes())
                {
                    const double phase = realization == 0 ? m.phase : twoPi * phases.uniform();
                    const double s =
                        m.amplitude / std::hypot(m.kx, m.ky) * std::sin(m.kx * x + m.ky * y - m.omega * day + phase);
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
                c.hasNoise = state.noiseWeight != 0.0 || state.memberNoiseWeight != 0.0;
                c.noise = state.noiseWeight != 0.0 ? Eigen::Vector2d(state.noiseWeight * surfaceNoise(lon, lat, day, 0))
                                                   : Eigen::Vector2d(0.0, 0.0);
                if (state.memberNoiseWeight != 0.0)
                    c.noise += state.memberNoiseWeight * surfaceNoise(lon, lat, day, state.noiseRealization);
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

            /** The error of forecast \a issue (member 0 is the deterministic forecast; the members of its ensemble
                are further draws of the same distribution, member k draw k + 1) at \a lead days: each part
                a + b errorGrowth(lead), in a direction (or with a sign) and a size factor (0.85-1.15) drawn once per
                issue, so that the error grows steadily along one direction as real ones do and every issue's error
                is of the calibrated size (docs/data.md, "Truth and forecasts"). */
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
        }  // namespace demo_ocean

        namespace demo
        {
            using namespace demo_ocean;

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
                return surfaceNoise(lon, lat, day, 0) * std::exp(-depth / noiseDepthScale);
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

            OceanState memberState(int issueDay, int member, double day)
            {
                // The spread about the forecast is drawn as the truth's difference from it is: the error model's
                // state error at the same lead, and the noise the forecast does not know, as a realization of its
                // own (one per issue and member).
                const double lead = std::max(day - issueDay, 0.0);
                OceanState state =
                    perturbed(forecastState(issueDay, day), forecastError(issueDay, member + 1, lead), 1.0);
                state.memberNoiseWeight = 1.0 - state.noiseWeight;
                state.noiseRealization = 1 + issueDay * ensembleMembers + member;
                return state;
            }

            Eigen::Vector2d truthCurrent(double lon, double lat, double depth, double day)
            {
                return current(lon, lat, depth, day, truthState(day));
            }

            Eigen::Vector2d forecastCurrent(int issueDay, double lon, double lat, double depth, double day)
            {
                return current(lon, lat, depth, day, forecastState(issueDay, day));
            }

            Eigen::Vector2d memberCurrent(int issueDay, int member, double lon, double lat, double depth, double day)
            {
                return current(lon, lat, depth, day, memberState(issueDay, member, day));
            }
        }  // namespace demo
    }      // namespace glider
}  // namespace ompl
