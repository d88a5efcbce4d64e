#ifndef OMPL_GLIDER_IO_RESULT_JSON_
#define OMPL_GLIDER_IO_RESULT_JSON_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        struct Scenario;

        /** \brief One plan of an energy-against-duration sweep (a time price, docs/result-json.md). */
        struct TradeoffPoint
        {
            /** \brief The time price lambda (W) the plan was made with: it minimised energy + lambda * duration. */
            double priceW{0.0};
            /** \brief Its true energy (J), with the vehicle's own hotel load. */
            double energyJ{0.0};
            /** \brief Its duration (s). */
            double durationS{0.0};
            /** \brief Its arrival time (s, scenario clock). */
            double arrivalS{0.0};
        };

        /** \brief One departure of a best-departure search for energy. */
        struct DepartureTrial
        {
            /** \brief Departure time (s, scenario clock). */
            double departureS{0.0};
            /** \brief Whether a plan reaching the goal (and any deadline) was found. */
            bool solved{false};
            /** \brief Its energy (J) (0 when not solved). */
            double energyJ{0.0};
            /** \brief Its duration (s) (0 when not solved). */
            double durationS{0.0};
        };

        /** \brief What result.json records beside the plan: the open-loop replay track, the energy-time front of
            an arrival deadline and the departures tried (docs/result-json.md). */
        /** \brief How a plan fares in one forecast ensemble member, flown open loop from the start (replayPlan). */
        struct MemberReplay
        {
            /** \brief True if it ends within the goal's tolerance without leaving the water. */
            bool arrived{false};
            /** \brief Distance (m) from its end to the goal. */
            double goalDistance{0.0};
            /** \brief True if it left the water (land, seabed, zone or bounds). */
            bool grounded{false};
            /** \brief The open-loop track [t, x, y, z] (the plots' fan). */
            Trajectory track;
        };

        /** \brief One plan of an ensemble plan search and how it fares in every member. */
        struct EnsembleCandidate
        {
            /** \brief The members whose mean flow it was planned in. */
            std::vector<std::size_t> basis;
            /** \brief True if it reaches the goal in the flow it was planned in. */
            bool solved{false};
            /** \brief Its energy (J) and duration (s): the same in every member, since the trims (or headings) are
                flown open loop for the planned durations. */
            double energy{0.0};
            /** \brief See energy. */
            double duration{0.0};
            /** \brief Its replay in every member, by member index. */
            std::vector<MemberReplay> members;

            /** \brief How many of \a which it arrives in. */
            std::size_t arrivals(const std::vector<std::size_t> &which) const;
        };

        /** \brief What an ensemble plan search found (docs/result-json.md, "ensemble"). */
        struct EnsembleReport
        {
            /** \brief Where each member came from (file and realization). */
            std::vector<std::string> sources;
            /** \brief The members the search chose by; the rest are held out to measure the choice. */
            std::vector<std::size_t> planning;
            /** \brief See planning. */
            std::vector<std::size_t> heldOut;
            /** \brief ensemble.min_arrival (0: the most members). */
            double minArrival{0.0};
            /** \brief The plan chosen. */
            EnsembleCandidate chosen;
            /** \brief The plan made on the mean of the planning members (the baseline). */
            EnsembleCandidate meanPlan;
            /** \brief Every plan tried, in order (the first is meanPlan). */
            std::size_t candidates{0};
            /** \brief The chosen plan's predicted arrival probability: its arrival rate in the held-out members,
                or in the planning members when none is held out. */
            double predictedArrival{0.0};
        };

        struct ResultExtras
        {
            /** \brief The plan's segments flown open loop in the true (time-varying) flow, [t, x, y, z]. */
            Trajectory replay;
            /** \brief The arrival deadline (s), if the scenario set one. */
            std::optional<double> arriveBy;
            /** \brief The energy-time front, by increasing duration and decreasing energy. */
            std::vector<TradeoffPoint> front;
            /** \brief The departures a best-departure search tried. */
            std::vector<DepartureTrial> departures;
            /** \brief The ensemble plan search, when the scenario has a flow ensemble. */
            std::optional<EnsembleReport> ensemble;
        };

        /** \brief The pinned result.json document of a plan (docs/result-json.md). With a scenario it also records
            the scenario (name, path, source), the environment geometry the plots draw (bounds, islands, zones,
            seabed, start, goal) and, for a geographic scenario, the origin and lon/lat of every waypoint and
            trajectory point. Throws std::invalid_argument naming the field if the plan holds a non-finite number. */
        nlohmann::json planToJson(const Plan &plan, const Scenario *scenario,
                                  const ResultExtras &extras = ResultExtras());

        /** \brief The plan recorded in a result.json document (derived fields such as lon/lat are ignored). Throws
            InputError "key 'k': problem" for a missing or mistyped field. */
        Plan planFromJson(const nlohmann::json &json);

        /** \brief Options of the flow samples written next to a result for plotting. */
        struct FlowSampleOptions
        {
            /** \brief Grid nodes along the longer horizontal side of the sampled area. */
            int gridNodes{25};
            /** \brief Largest number of sample times (time-varying flows; a static flow is sampled once). */
            int maxTimes{6};
            /** \brief Depth levels averaged between the shallowest and deepest depth the plan visits. */
            int depthLevels{5};
        };

        /** \brief Samples of the scenario's flow over the plotted area at the plan's times (flow_samples.json,
            docs/result-json.md): depth-averaged (u, v) on a regular x/y grid, the land mask and the seabed depth,
            and along-track current against depth for the depth-profile plot. Points where the flow is undefined are
            null. */
        nlohmann::json flowSamplesToJson(const Plan &plan, const Scenario &scenario,
                                         const FlowSampleOptions &options = FlowSampleOptions());

        /** \brief Write result.json to \a path atomically and, when the scenario has a flow, flow_samples.json in
            the same directory (the plots read it). Throws InputError naming the path on failure. */
        void writeResultJson(const Plan &plan, const Scenario &scenario, const std::string &path,
                             const ResultExtras &extras = ResultExtras());

        /** \brief A result.json read back: the plan and what the exporters need beyond it. */
        struct ResultFile
        {
            /** \brief The plan. */
            Plan plan;
            /** \brief Origin (lon, lat) (deg) of a geographic result's local frame. */
            std::optional<std::pair<double, double>> origin;
            /** \brief Scenario name ("" if none was recorded). */
            std::string scenarioName;
            /** \brief The whole document. */
            nlohmann::json document;
            /** \brief The file it was read from (for messages). */
            std::string path;
        };

        /** \brief Read a result.json file. Throws InputError "FILE: problem" or "FILE: key 'k': problem". */
        ResultFile loadResultJson(const std::string &path);
    }  // namespace glider
}  // namespace ompl

#endif
