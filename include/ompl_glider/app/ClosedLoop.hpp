#ifndef OMPL_GLIDER_APP_CLOSED_LOOP_
#define OMPL_GLIDER_APP_CLOSED_LOOP_

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/app/Mission.hpp"
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/steer/Flight.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief How `ompl_glider simulate` runs a scenario, over its `simulate` and `replan` keys. */
        struct SimulateOptions
        {
            /** \brief Fly the first plan and never replan (the baseline). */
            bool openLoop{false};
            /** \brief What the vehicle follows, over simulate.follow. */
            std::optional<FollowMode> follow;
            /** \brief Longest time (s) between surfacings, over simulate.surface_every_s. */
            std::optional<double> surfaceEvery;
            /** \brief Correct replans by the measured currents, over replan.assimilate_dac. */
            std::optional<bool> assimilateDac;
            /** \brief Time limit (s) of each replan, over replan.time_limit_s. */
            std::optional<double> replanTimeLimit;
            /** \brief Overrides of the planner block (the first plan's time limit, parameters). */
            SolveOptions solve;
            /** \brief Called with one line per event (first plan, each surfacing), for progress output. */
            std::function<void(const std::string &)> report;
        };

        /** \brief One surfacing of a simulated mission. */
        struct SurfacingRecord
        {
            /** \brief Time (s) of the fix. */
            double t{0.0};
            /** \brief The GPS fix (the true position at the surface) (m). */
            Eigen::Vector3d fix{Eigen::Vector3d::Zero()};
            /** \brief Depth-averaged current measured over the dive before it (m/s). */
            Eigen::Vector2d dac{Eigen::Vector2d::Zero()};
            /** \brief What the forecast flown on said the same current was (m/s). */
            Eigen::Vector2d dacForecast{Eigen::Vector2d::Zero()};
            /** \brief Horizontal distance (m) from the fix to the goal. */
            double goalDistance{0.0};
            /** \brief The forecast the replan used (file, or "scenario flow"), and its issue time (s). */
            std::string forecast;
            /** \brief See forecast. */
            double forecastIssued{0.0};
            /** \brief The replan, when there was one. */
            std::optional<Plan> plan;
            /** \brief Wall time (s) of the replan. */
            double replanSeconds{0.0};
            /** \brief Why the replan was not used, when it was not ("" otherwise). */
            std::string replanProblem;
            /** \brief The Slocum mission files of the replan (what a pilot would send), name -> contents. */
            std::map<std::string, std::string> missionFiles;
            /** \brief result.json of the replan. */
            nlohmann::json result;
        };

        /** \brief A mission flown in the truth. */
        struct SimulationResult
        {
            /** \brief True if the vehicle came within the goal tolerance (horizontally). */
            bool arrived{false};
            /** \brief Why the flight ended. */
            FlightEnd end{FlightEnd::Timeout};
            /** \brief Final horizontal distance to the goal (m). */
            double miss{0.0};
            /** \brief Energy spent (J). */
            EnergyBreakdown energy;
            /** \brief Time (s) from the departure to the end. */
            double duration{0.0};
            /** \brief Replans made (used or not). */
            int replans{0};
            /** \brief The flown track in the truth. */
            std::vector<FlightPoint> track;
            /** \brief Every surfacing. */
            std::vector<SurfacingRecord> surfacings;
            /** \brief The first plan, its result.json document and its Slocum files. */
            Plan firstPlan;
            /** \brief See firstPlan. */
            nlohmann::json firstResult;
            /** \brief See firstPlan. */
            std::map<std::string, std::string> firstMissionFiles;
            /** \brief The settings used, as summary lines ("derived" where the scenario left them out). */
            std::vector<std::string> settings;
            /** \brief Wall time (s) of the whole simulation. */
            double wallSeconds{0.0};
            /** \brief True for an open-loop run. */
            bool openLoop{false};
            /** \brief What the vehicle followed. */
            FollowMode follow{FollowMode::Exports};
        };

        /** \brief Fly \a scenario in its truth (the forecast when it names none), as the vehicle itself would:
            plan on the newest forecast issued by the departure, follow the plan (its Slocum files by dead reckoning,
            or its trims), surface for a GPS fix and a depth-averaged current at the end of each mission chunk or
            every surface_every_s, and replan from the fix on the newest forecast (corrected by the measured
            currents with assimilate_dac), until it arrives, grounds, leaves the bounds or the time runs out.
            Throws InputError for a truth that ends before the first plan's arrival, or a first plan that fails. */
        SimulationResult simulateScenario(const Scenario &scenario, const SimulateOptions &options);

        /** \brief mission.json of a simulation (docs/simulate.md): the pinned top-level keys arrived, miss_m,
            energy_J, duration_s, replans, surfacings, track, and the rest. */
        nlohmann::json simulationToJson(const SimulationResult &result, const Scenario &scenario);

        /** \brief The forecast a plan made at time \a t uses: the newest of scenario.forecasts issued by then, else
            the scenario's flow. Throws InputError when every forecast is issued after \a t. */
        IssuedForecast forecastAt(const Scenario &scenario, double t);
    }  // namespace glider
}  // namespace ompl

#endif
