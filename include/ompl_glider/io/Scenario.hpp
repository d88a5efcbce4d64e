#ifndef OMPL_GLIDER_IO_SCENARIO_
#define OMPL_GLIDER_IO_SCENARIO_

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/flow/GeoFrame.hpp"
#include "ompl_glider/steer/Flight.hpp"
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/model/ProblemKind.hpp"
#include "ompl_glider/model/VehiclePreset.hpp"
#include "ompl_glider/model/VehicleState.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The goal region. */
        struct GoalSpec : GoalRegion
        {
            /** \brief Arrival deadline (s, scenario clock): the least-energy plan arriving by it (goal.arrive_by_s). */
            std::optional<double> arriveBy;
        };

        /** \brief The planner block. */
        struct PlannerSpec
        {
            /** \brief Registry name, e.g. "TrimFMT". */
            std::string name{"TrimFMT"};
            /** \brief Time limit (s). */
            double timeLimit{60.0};
            /** \brief Random seed. */
            unsigned long seed{1};
            /** \brief Planner parameters, passed to ompl::base::ParamSet::setParams as strings. */
            std::map<std::string, std::string> params;
        };

        /** \brief The benchmark block. */
        struct BenchmarkSpec
        {
            /** \brief Planner registry names. */
            std::vector<std::string> planners;
            /** \brief Runs per planner. */
            unsigned int runs{10};
            /** \brief Time limit per run (s). */
            double timeLimit{10.0};
            /** \brief Memory limit (MB). */
            double memoryLimitMb{4096.0};
        };

        /** \brief A forecast ensemble: members on one grid and their mean (`flow.ensemble`, docs/scenario.md). */
        struct ForecastEnsemble
        {
            /** \brief The members, in file order (and along each file's member dimension). */
            std::vector<std::shared_ptr<FlowField>> members;
            /** \brief Where each member came from: "FILE[realization=K]" (K 0-based along the file's member
                dimension) or the file. */
            std::vector<std::string> sources;
            /** \brief The pointwise mean of the members on their grid (land where any member is land), computed once
                at load. */
            std::shared_ptr<FlowField> mean;
        };

        /** \brief Options of the planner that plans over an ensemble (the `ensemble` block). */
        struct EnsembleSpec
        {
            /** \brief Least fraction of members a plan must arrive in ([0, 1]); 0: the plan that arrives in the most
                members. */
            double minArrival{0.0};
            /** \brief Members planned on: 0 all, else the first N plan and the rest are held out to measure it. */
            std::size_t planMembers{0};
        };

        /** \brief A forecast issued during a mission (`flow.forecasts`): a replan at or after its issue time uses
            the newest one, as a forecast aggregation serves them. */
        struct IssuedForecast
        {
            /** \brief The file. */
            std::string path;
            /** \brief Issue time (s, scenario clock). */
            double issued{0.0};
            /** \brief The field, on the scenario's clock; held beyond its last time (persistence past the horizon). */
            std::shared_ptr<FlowField> flow;
            /** \brief The ensemble issued with it (the entry's `ensemble`), on the same clock and held alike. */
            std::optional<ForecastEnsemble> ensemble;
        };

        /** \brief How `ompl_glider simulate` flies a mission (`simulate` and `replan` blocks; docs/simulate.md). */
        struct SimulationSpec
        {
            /** \brief What the vehicle follows. */
            FollowMode follow{FollowMode::Exports};
            /** \brief Longest time (s) between surfacings; unset: the vehicle preset's. */
            std::optional<double> surfaceEvery;
            /** \brief Time (s) at the surface for a fix and the call. */
            double surfaceInterval{600.0};
            /** \brief Integration step (s) of the simulated vehicle. */
            double step{10.0};
            /** \brief Mission time limit (s) from the departure; unset: derived from the first plan. */
            std::optional<double> timeout;
            /** \brief Time limit (s) of each replan; unset: derived from the mission. */
            std::optional<double> replanTimeLimit;
            /** \brief Correct each replan's forecast by the depth-averaged currents measured so far. */
            bool assimilateDac{false};
        };

        /** \brief A loaded and validated scenario: the built flow, environment and vehicle, start, goal, planner. */
        struct Scenario
        {
            /** \brief Scenario name. */
            std::string name;
            /** \brief The file it was loaded from ("" for an in-memory scenario). */
            std::string path;
            /** \brief Free text (`description`). */
            std::string description;
            /** \brief The vehicle. */
            VehicleKind vehicle{VehicleKind::Glider};
            /** \brief ASV speed through the water (m/s). */
            double asvSpeed{0.5};
            /** \brief The vehicle preset (`vehicle.preset`); Thesis when none is named. */
            VehiclePreset vehiclePreset{VehiclePreset::Thesis};
            /** \brief Glider parameters (table A.1 with overrides, or the preset's). */
            GliderParams gliderParams;
            /** \brief Glide-angle limits (rad) [min |gamma|, max |gamma|]. */
            double glideAngleMin{0.0};
            /** \brief See glideAngleMin. */
            double glideAngleMax{0.0};
            /** \brief Largest change of glide angle between node and trim (rad). */
            double maxGlideChange{0.5235987755982988};
            /** \brief Largest change of heading between node and trim (rad). */
            double maxHeadingChange{0.7853981633974483};
            /** \brief Energy coefficients. */
            EnergyCoefficients energy;
            /** \brief The flow (type name in flow->typeName()). */
            std::shared_ptr<FlowField> flow;
            /** \brief The forecast ensemble (`flow.ensemble`); with no `flow.path`, flow is its mean. */
            std::optional<ForecastEnsemble> ensemble;
            /** \brief Options of planning over an ensemble (`ensemble`). */
            EnsembleSpec ensembleSpec;
            /** \brief Forecasts issued during the mission, by issue time (`flow.forecasts`); empty: the one flow. */
            std::vector<IssuedForecast> forecasts;
            /** \brief The field the vehicle really meets (`truth`); null: the forecast. */
            std::shared_ptr<FlowField> truth;
            /** \brief Where the truth came from (a file, or the analytic type), for messages and outputs. */
            std::string truthSource;
            /** \brief The closed-loop simulation's settings. */
            SimulationSpec simulation;
            /** \brief The environment (bounds, seabed, islands, zones, land). */
            std::shared_ptr<Environment> environment;
            /** \brief Geographic frame, when the scenario is geographic. */
            std::optional<GeoFrame> geo;
            /** \brief Start state. */
            VehicleState start;
            /** \brief Goal. */
            GoalSpec goal;
            /** \brief Departure time (s) on the flow's clock: departure_time_s for an analytic flow; 0 for a NetCDF
                flow, whose clock starts at the departure epoch. */
            double departureTime{0.0};
            /** \brief The departure epoch as given (ISO-8601 UTC), or "". */
            std::string departureIso;
            /** \brief Optional departure window [earliest, latest] (s). */
            std::optional<std::pair<double, double>> departureWindow;
            /** \brief What the plan minimises. */
            ObjectiveKind objective{ObjectiveKind::Energy};
            /** \brief Planner block. */
            PlannerSpec planner;
            /** \brief Benchmark block (empty planners when absent). */
            BenchmarkSpec benchmark;
            /** \brief The whole scenario as JSON text, for recording in outputs. */
            std::string sourceJson;
            /** \brief The name used in messages (the file path, or the origin of in-memory text). */
            std::string origin;
            /** \brief Line (1-based) of every key read, by path ("planner.name", "environment.islands[0]"). */
            std::map<std::string, int> keyLines;
            /** \brief Things that are allowed but probably not meant (e.g. bounds beyond the flow's extent). */
            std::vector<std::string> warnings;

            /** \brief The message prefix "FILE:LINE: key 'path': " for a key, so that checks made after loading
                (planner names, planner parameters) point at the right line; the line of the nearest recorded parent
                key when the key itself is absent. */
            std::string where(const std::string &keyPath) const;

            /** \brief A glider model with this scenario's parameters and limits. */
            GliderModel gliderModel() const;
            /** \brief The energy model. */
            EnergyModel energyModel() const;
        };

        /** \brief The prefix "ORIGIN:LINE: key 'path': " of \a keyPath, at the line of the key or of its nearest
            recorded parent in \a keyLines (line 1 when none is recorded). */
        std::string locateKey(const std::string &origin, const std::map<std::string, int> &keyLines,
                              const std::string &keyPath);

        /** \brief Checks the loader cannot make itself because they belong to higher layers. */
        struct ScenarioLoadOptions
        {
            /** \brief The planner registry's check of a planner name: "" if known, else the problem (e.g. "unknown
                planner 'X' (known: ...)"). Applied to planner.name and every benchmark.planners entry. Unset: names
                are not checked here. */
            std::function<std::string(const std::string &)> checkPlannerName;
            /** \brief A truth file (NetCDF) over the scenario's `truth` key (`simulate --truth`); "" keeps it. */
            std::string truthPath;
            /** \brief A forecasts manifest over `flow.forecasts` (`simulate --forecasts`); "" keeps it. */
            std::string forecastsPath;
        };

        /** \brief Load a scenario file (YAML or JSON). Throws InputError "FILE:LINE: key 'k': problem". */
        Scenario loadScenario(const std::string &path);

        /** \brief As loadScenario(path), with extra checks. */
        Scenario loadScenario(const std::string &path, const ScenarioLoadOptions &options);

        /** \brief Load a scenario from YAML/JSON text; \a origin names it in errors, \a baseDir resolves relative
            data paths. */
        Scenario loadScenarioFromString(const std::string &text, const std::string &origin, const std::string &baseDir);

        /** \brief As loadScenarioFromString(text, origin, baseDir), with extra checks. */
        Scenario loadScenarioFromString(const std::string &text, const std::string &origin, const std::string &baseDir,
                                        const ScenarioLoadOptions &options);
    }  // namespace glider
}  // namespace ompl

#endif
