#ifndef OMPL_GLIDER_FLOW_DEMO_DATA_
#define OMPL_GLIDER_FLOW_DEMO_DATA_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ompl
{
    namespace glider
    {
        /** \brief The synthetic East Australian Current of the bundled data set (docs/data.md): a southward
            boundary jet along the NSW shelf break that meanders, pulses and separates eastward near 32.6S, and a
            warm-core eddy off Sydney and a cold-core eddy off Coffs Harbour drifting south-west, over a
            shelf-and-slope bathymetry. Not a forecast. Beside it, a truth (the ocean as it "really" was) and daily
            forecasts of it whose errors grow with lead time (docs/data.md, "Truth and forecasts"). */
        namespace demo
        {
            /** \brief Day 0 of the data set (ISO-8601 UTC). */
            const char *epochIso();
            /** \brief Elevation (m, negative below sea level) at (lon, lat) (deg). */
            double elevation(double lon, double lat);

            /** \brief Perturbations of the analytic field: where its eddies, jet and front are and how strong, as a
                forecast may get them wrong. The default (all offsets 0, all factors 1, no noise) is the bundled
                field, current(lon, lat, depth, day) exactly. */
            struct OceanState
            {
                /** \brief Offset of the warm-core eddy's centre (km east, km north). */
                Eigen::Vector2d warmEddyOffsetKm{0.0, 0.0};
                /** \brief Offset of the cold-core eddy's centre (km east, km north). */
                Eigen::Vector2d coldEddyOffsetKm{0.0, 0.0};
                /** \brief Factor on the warm-core eddy's peak speed. */
                double warmEddyStrength{1.0};
                /** \brief Factor on the cold-core eddy's peak speed. */
                double coldEddyStrength{1.0};
                /** \brief Phase offset (rad) of the jet's meander. */
                double meanderPhase{0.0};
                /** \brief Factor on the jet's (and the separated front's) strength. */
                double jetStrength{1.0};
                /** \brief Timing error (days): the jet's pulse, swell and meander and the separation's wander run
                    this much ahead (the eddies' drift has its own error, their offsets). */
                double timeShiftDays{0.0};
                /** \brief Offset (deg, > 0 north) of the separation latitude. */
                double separationOffsetDeg{0.0};
                /** \brief Weight of mesoscaleNoise() in the current: 1 in the truth, what a forecast knows of it
                    (decaying with lead) in a forecast, 0 in the bundled field. */
                double noiseWeight{0.0};
                /** \brief Weight of a noise realization of the state's own (noiseRealization) added to it: an ensemble
                    member's draw of the part of the noise its forecast does not know; 0 elsewhere. */
                double memberNoiseWeight{0.0};
                /** \brief Which realization memberNoiseWeight weighs (> 0): mesoscaleNoise()'s modes with phases
                    drawn from this index, so the same statistics and an independent pattern. */
                int noiseRealization{0};
            };

            /** \brief Current (u east, v north) (m/s) at (lon, lat) (deg), depth (m, down) and day (days after
                epochIso()); defined everywhere, the files mask land and the seabed. */
            Eigen::Vector2d current(double lon, double lat, double depth, double day);
            /** \brief The current of a perturbed ocean \a state (the default state gives current() exactly). */
            Eigen::Vector2d current(double lon, double lat, double depth, double day, const OceanState &state);
            /** \brief The mesoscale variability no forecast fully knows (m/s): a divergence-free sum of Fourier
                modes of a streamfunction, wavelengths 30-150 km, each drifting on its own, decaying with depth. */
            Eigen::Vector2d mesoscaleNoise(double lon, double lat, double depth, double day);

            /** \brief Number of daily forecast issues (days 0 .. forecastIssues - 1, 00:00Z). */
            constexpr int forecastIssues = 12;
            /** \brief How far each forecast reaches past its issue time (days). */
            constexpr double forecastHorizonDays = 5.0;
            /** \brief The truth's state on \a day: the day-0 forecast's (the default state) minus that forecast's
                error at lead \a day. */
            OceanState truthState(double day);
            /** \brief The state forecast on day \a issueDay for \a day: the truth's plus the issue's own error at
                lead day - issueDay (clamped at 0), which grows with lead. Issue 0 is the default state exactly. */
            OceanState forecastState(int issueDay, double day);
            /** \brief The truth's current: current(..., truthState(day)). */
            Eigen::Vector2d truthCurrent(double lon, double lat, double depth, double day);
            /** \brief The current forecast on day \a issueDay: current(..., forecastState(issueDay, day)); issue 0
                is current(lon, lat, depth, day). */
            Eigen::Vector2d forecastCurrent(int issueDay, double lon, double lat, double depth, double day);

            /** \brief Members of the ensemble issued with each forecast. */
            constexpr int ensembleMembers = 10;
            /** \brief Member \a member (0 .. ensembleMembers - 1) of the ensemble issued on day \a issueDay, for
                \a day: that forecast's state perturbed by an independent draw of its error at the same lead, with a
                noise realization of its own for the part of the noise the forecast does not know, so that the truth
                looks like one more member (docs/data.md, "Ensembles"). */
            OceanState memberState(int issueDay, int member, double day);
            /** \brief The current of ensemble member \a member of issue \a issueDay: current(..., memberState()). */
            Eigen::Vector2d memberCurrent(int issueDay, int member, double lon, double lat, double depth, double day);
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

        /** \brief Paths of the files writeDemoForecasts wrote. */
        struct DemoForecastFiles
        {
            /** \brief The truth (hindcast), HYCOM layout, days 0-15. */
            std::string truth;
            /** \brief One forecast per issue day, HYCOM layout, issue time to forecastHorizonDays ahead. */
            std::vector<std::string> forecasts;
            /** \brief Issue time of each forecast (ISO-8601 UTC). */
            std::vector<std::string> issued;
            /** \brief The ensemble issued with each forecast (eac_ensemble_YYYYMMDD.nc: its members along a CF
                realization dimension, on the forecast's grid and times); empty unless asked for. */
            std::vector<std::string> ensembles;
            /** \brief forecasts.yaml: the truth and the forecasts with their issue times (and ensembles), paths
                relative to it. */
            std::string manifest;
        };

        /** \brief Write eac_truth.nc, eac_forecast_YYYYMMDD.nc for every issue and forecasts.yaml into \a directory
            (created if missing), each atomically, on the grid of eac_hycom.nc; with \a ensembles also each issue's
            eac_ensemble_YYYYMMDD.nc (demo::ensembleMembers members). Deterministic. Throws InputError "PATH:
            problem". */
        DemoForecastFiles writeDemoForecasts(const std::string &directory, bool ensembles);
    }  // namespace glider
}  // namespace ompl

#endif
