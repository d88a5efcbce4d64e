// The closed-loop simulation: a mission flown in a truth that differs from the forecast, with surfacings, fixes,
// measured currents and replans, as pilots fly gliders (docs/simulate.md).
#include "ompl_glider/app/ClosedLoop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include "ompl_glider/app/Tradeoff.hpp"
#include "ompl_glider/flow/CorrectedFlow.hpp"
#include "ompl_glider/io/Exporters.hpp"
#include "ompl_glider/io/SlocumMission.hpp"
#include "ompl_glider/util/Clock.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"
#include "ompl_glider/util/Interrupt.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using Clock = std::chrono::steady_clock;

            /** A replan's time limit when the scenario gives none: 20 s for a 100 km mission, less for a shorter
                remainder (the planners' defaults scale with the distance), at least 2 s, never more than the
                scenario's own limit. */
            double derivedReplanLimit(const Scenario &scenario, double remaining)
            {
                return std::clamp(20.0 * remaining / 100000.0, 2.0, std::max(2.0, scenario.planner.timeLimit));
            }

            /** The forecast's depth-averaged current over a dive from fix \a a (at t0) to fix \a b (at t1), as a
                pilot reconstructs it from the logs: the vehicle's depths and times (its track), the positions in
                between put on the line between the two fixes. It is what the vehicle should have measured had the
                forecast been right. */
            Eigen::Vector2d forecastDac(const FlowField &flow, const std::vector<FlightPoint> &track,
                                        const Eigen::Vector2d &a, const Eigen::Vector2d &b, double t0, double t1)
            {
                Eigen::Vector2d sum = Eigen::Vector2d::Zero();
                int n = 0;
                for (const FlightPoint &f : track)
                {
                    if (f.t < t0 || f.t > t1)
                        continue;
                    const double s = t1 > t0 ? (f.t - t0) / (t1 - t0) : 0.0;
                    const Eigen::Vector2d xy = a + s * (b - a);
                    const Eigen::Vector3d p(xy.x(), xy.y(), f.p.z());
                    try
                    {
                        if (flow.isLand(p))
                            continue;
                        sum += flow.velocity(p, f.t).head<2>();
                        ++n;
                    }
                    catch (const OutOfDomainError &)
                    {
                    }
                }
                return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Zero();
            }

            /** The forecast's current at \a xy averaged over the depth band at \a t: a pilot's first estimate. */
            Eigen::Vector2d bandAverage(const FlowField &flow, const Eigen::Vector2d &xy, double t, double zTop,
                                        double zBottom)
            {
                constexpr int depths = 8;
                std::vector<FlightPoint> column;
                for (int k = 0; k < depths; ++k)
                    column.push_back(
                        {t, Eigen::Vector3d(xy.x(), xy.y(), zTop + (zBottom - zTop) * (k + 0.5) / depths)});
                return forecastDac(flow, column, xy, xy, t, t);
            }

            /** A plan, its result.json document and the mission files a pilot would send for it. */
            struct PlanPackage
            {
                Plan plan;
                nlohmann::json result;
                std::map<std::string, std::string> files;
                std::vector<WaypointRun> runs;
                std::string exportNote;
            };

            /** The mission files of a plan and the runs the vehicle reads from them: a Slocum's own files when the
                vehicle can fly them, else the same files forced (a vessel follows the plan's waypoints). */
            void exportPackage(PlanPackage &package, const Scenario &scenario, FollowMode follow,
                               const Eigen::Vector2d &reference)
            {
                if (follow == FollowMode::Trims)
                    return;
                // The waypoints a pilot sends are aim points: the vehicle dead-reckons with the current it measured,
                // and the forecast says how the current changes from there along the plan.
                Plan aimed = package.plan;
                const std::vector<Eigen::Vector2d> aims = aimPoints(package.plan, *scenario.flow, reference);
                for (std::size_t i = 0; i < aims.size(); ++i)
                    aimed.waypoints[i].state.position.head<2>() = aims[i];
                if (scenario.vehicle == VehicleKind::Asv)
                {
                    WaypointRun run;
                    for (std::size_t i = 1; i < aimed.waypoints.size(); ++i)
                        run.waypoints.push_back(aimed.waypoints[i].state.position.head<2>());
                    run.waypointDistance = 10.0;
                    package.runs = {run};
                    return;
                }
                if (!scenario.geo)
                    throw InputError(scenario.where("origin") +
                                     "following the exported mission files needs a geographic scenario (or use "
                                     "simulate.follow: trims)");
                ResultFile file;
                file.plan = aimed;
                file.origin = std::make_pair(scenario.geo->lon0(), scenario.geo->lat0());
                file.scenarioName = scenario.name;
                file.document = package.result;
                file.path = "the plan";
                ExportOptions options;
                try
                {
                    package.files = toSlocum(file, options);
                }
                catch (const InputError &e)
                {
                    // A plan a stock Slocum cannot hold is still flown, so that its fate is measured; the files say
                    // they were forced. Mission files are numbered 10-99: a longer plan takes longer lists.
                    options.force = true;
                    const std::size_t targets = aimed.waypoints.size() - 1;
                    options.slocumWaypointsPerFile =
                        std::max(options.slocumWaypointsPerFile, static_cast<int>((targets + 89) / 90));
                    package.files = toSlocum(file, options);
                    package.exportNote = e.what();
                }
                package.runs = readSlocumRuns(package.files, *scenario.geo);
            }

            /** Where the vehicle may fly: the scenario's environment over the box that both the truth and the first
                forecast cover, so that a glider carried out of the planning bounds flies on, as it would at sea,
                until it leaves the forecast. The scenario's own when either flow is unbounded. */
            std::shared_ptr<Environment> worldEnvironment(const Scenario &scenario, const FlowExtent &truth,
                                                          const FlowExtent &forecast)
            {
                const Environment &env = *scenario.environment;
                Eigen::Vector3d lower = env.lower(), upper = env.upper();
                for (int axis = 0; axis < 2; ++axis)
                {
                    if (env.isDegenerate(axis))
                        continue;
                    const double lo = std::max(truth.lower[axis], forecast.lower[axis]),
                                 hi = std::min(truth.upper[axis], forecast.upper[axis]);
                    if (!std::isfinite(lo) || !std::isfinite(hi))
                        return scenario.environment;
                    lower[axis] = std::min(lower[axis], lo);
                    upper[axis] = std::max(upper[axis], hi);
                }
                return env.withBounds(lower, upper);
            }

            /** The planning environment of a replan from \a fix: the scenario's, or, once the vehicle is outside its
                bounds, those bounds grown to hold the fix a tenth of their size inside, within the world's. */
            std::shared_ptr<Environment> replanEnvironment(const Scenario &scenario, const Environment &world,
                                                           const Eigen::Vector2d &fix)
            {
                const Environment &env = *scenario.environment;
                const Eigen::Vector2d lo = env.lower().head<2>(), hi = env.upper().head<2>();
                if ((fix.array() >= lo.array()).all() && (fix.array() <= hi.array()).all())
                    return scenario.environment;
                const double pad = 0.1 * (hi - lo).maxCoeff();
                Eigen::Vector3d lower = env.lower(), upper = env.upper();
                for (int axis = 0; axis < 2; ++axis)
                    if (!env.isDegenerate(axis))
                    {
                        lower[axis] = std::max(world.lower()[axis], std::min(lower[axis], fix[axis] - pad));
                        upper[axis] = std::min(world.upper()[axis], std::max(upper[axis], fix[axis] + pad));
                    }
                return env.withBounds(lower, upper);
            }

            /** The scenario as a replan sees it: from \a start at \a departure on \a flow (with \a ensemble, if any),
                in \a world, for a vehicle that goes \a oneInterval (m) through the water between two fixes. */
            Scenario replanScenario(const Scenario &scenario, const Eigen::Vector3d &start, double departure,
                                    const std::shared_ptr<FlowField> &flow,
                                    const std::optional<ForecastEnsemble> &ensemble, const Environment &world,
                                    double oneInterval)
            {
                Scenario s = scenario;
                s.ensemble = ensemble;
                s.environment = replanEnvironment(scenario, world, start.head<2>());
                s.start.position = start;
                s.start.position.z() =
                    std::clamp(start.z(), scenario.environment->lower().z(), scenario.environment->upper().z());
                // A replan starts on the bearing to the goal, as the scenario's start does: at the surface the next
                // dive may take any heading, and the one the glider left the departure on says nothing of where it
                // is now.
                const Eigen::Vector2d towards = (scenario.goal.position - start).head<2>();
                if (towards.norm() > 0.0)
                    s.start.attitude.heading = std::atan2(towards.y(), towards.x());
                s.departureTime = departure;
                s.departureWindow.reset();
                s.flow = flow;
                // A replan aims at the inner half of the goal circle, since a plan that ends on its rim misses with
                // the least current error, until the glider could reach the circle before its next fix: arrival
                // counts anywhere along the track, and near the goal a current stronger than the glider can leave
                // the inner half out of reach but not the circle, where a replan to the inner half would give up or
                // loop for hours.
                const double distance = (scenario.goal.position - start).head<2>().norm();
                if (distance - scenario.goal.tolerance > oneInterval)
                    s.goal.tolerance = 0.5 * scenario.goal.tolerance;
                return s;
            }

            /** The nodes of \a plan after the one nearest (horizontally) to \a fix: the route still ahead of a vehicle
                that surfaced there, a replan's warm start. */
            std::vector<Eigen::Vector3d> routeAhead(const Plan &plan, const Eigen::Vector3d &fix)
            {
                std::vector<Eigen::Vector3d> ahead;
                if (plan.waypoints.empty())
                    return ahead;
                std::size_t nearest = 0;
                for (std::size_t i = 1; i < plan.waypoints.size(); ++i)
                    if ((plan.waypoints[i].state.position - fix).head<2>().norm() <
                        (plan.waypoints[nearest].state.position - fix).head<2>().norm())
                        nearest = i;
                for (std::size_t i = nearest + 1; i < plan.waypoints.size(); ++i)
                    ahead.push_back(plan.waypoints[i].state.position);
                return ahead;
            }

            PlanPackage planPackage(const Scenario &scenario, const SolveOptions &solve, FollowMode follow,
                                    const Eigen::Vector2d &reference, std::vector<Eigen::Vector3d> warmStart = {})
            {
                PlanPackage package;
                Mission mission = makeMission(scenario, solve);
                mission.warmStart = std::move(warmStart);
                const MissionOutcome outcome = planMission(mission);
                package.plan = outcome.plan;
                package.result = planToJson(outcome.plan, &scenario, outcome.extras);
                if (package.plan.waypoints.size() >= 2)
                    exportPackage(package, scenario, follow, reference);
                return package;
            }

            std::string metres(double m)
            {
                return m >= 10000.0 ? formatNumber("%.1f km", m / 1000.0) : formatNumber("%.0f m", m);
            }

            void report(const SimulateOptions &options, const std::string &line)
            {
                if (options.report)
                    options.report(line);
            }

            /** The flight's settings, the options' over the scenario's over the vehicle's usual, and the first
                summary lines in out.settings. */
            FlightSettings flightSettings(const Scenario &scenario, const SimulateOptions &options,
                                          const std::string &truthName, bool assimilate, SimulationResult &out)
            {
                const VehicleSpec &spec = vehicleSpec(scenario.vehiclePreset);
                FlightSettings flight;
                flight.step = scenario.simulation.step;
                flight.surfaceInterval = scenario.simulation.surfaceInterval;
                const auto surfaceEvery =
                    options.surfaceEvery ? options.surfaceEvery : scenario.simulation.surfaceEvery;
                flight.surfaceEvery = surfaceEvery.value_or(spec.surfaceEvery);
                out.settings.push_back("truth      " + truthName);
                out.settings.push_back(
                    std::string("mode       ") +
                    (options.openLoop ? "open loop (the first plan, never replanned)"
                                      : "closed loop (replan at every surfacing)") +
                    (assimilate ? ", forecasts corrected by the measured currents" : "") + "; follows " +
                    (out.follow == FollowMode::Exports ? "the exported mission files by dead reckoning"
                                                       : "the planned trims"));
                out.settings.push_back(formatNumber("surfacing  at the end of each mission chunk or every %.2f h",
                                                    flight.surfaceEvery / 3600.0) +
                                       (surfaceEvery ? "" : std::string(" (the ") + spec.title + "'s usual)") +
                                       formatNumber(", %.0f s at the surface", flight.surfaceInterval) +
                                       formatNumber("; integration step %.3g s", flight.step));
                return flight;
            }

            /** The first plan, on \a first, with the vehicle's current estimate \a estimate: reported, and kept in
                \a out. Throws InputError when it fails. */
            PlanPackage firstPlan(const Scenario &scenario, const SimulateOptions &options, const IssuedForecast &first,
                                  const Eigen::Vector2d &estimate, SimulationResult &out)
            {
                Scenario firstScenario = scenario;
                firstScenario.flow = first.flow;
                firstScenario.ensemble = first.ensemble;
                const auto planStart = Clock::now();
                PlanPackage current = planPackage(firstScenario, options.solve, out.follow, estimate);
                report(options, "first plan (" + current.plan.planner + ", " + first.path +
                                    "): " + (current.plan.solved ? "reaches the goal" : "does not reach the goal") +
                                    formatNumber(", %.1f kJ", current.plan.energy.total() / 1000.0) +
                                    formatNumber(", %.2f h", current.plan.duration() / 3600.0) +
                                    formatNumber(", planned in %.1f s", secondsSince(planStart)));
                if (current.plan.waypoints.size() < 2)
                    throw InputError(scenario.origin + ": the first plan failed, so there is nothing to fly: " +
                                     current.plan.failureReason);
                out.firstPlan = current.plan;
                out.firstResult = current.result;
                out.firstMissionFiles = current.files;
                if (!current.exportNote.empty())
                    out.settings.push_back("exports    forced: " + current.exportNote);
                return current;
            }

            /** The mission's time limit, the scenario's or derived from the first plan and the \a distance at
                \a topSpeed, within the truth, with its summary line. Throws InputError for a truth that ends before
                the first plan arrives. */
            double missionTimeout(const Scenario &scenario, const Plan &first, const std::string &truthName,
                                  const FlowExtent &truthExtent, double distance, double topSpeed,
                                  SimulationResult &out)
            {
                const double arrival = scenario.departureTime + first.duration();
                if (truthExtent.timeEnd < arrival)
                    throw InputError("the truth " + truthName +
                                     " ends at t = " + formatSignificant(truthExtent.timeEnd, 8) +
                                     " s, before the first plan arrives at t = " + formatSignificant(arrival, 8) +
                                     " s: it is shorter than the mission");
                double timeout = scenario.simulation.timeout.value_or(
                    std::max({2.0 * first.duration(), first.duration() + 86400.0, distance / (0.5 * topSpeed)}));
                const bool capped = scenario.departureTime + timeout > truthExtent.timeEnd;
                timeout = std::min(timeout, truthExtent.timeEnd - scenario.departureTime);
                out.settings.push_back(formatNumber("time limit %.1f h of mission time", timeout / 3600.0) +
                                       (scenario.simulation.timeout
                                            ? ""
                                            : " (derived: twice the first plan, a day more, or the distance at half "
                                              "the top speed, the longest)") +
                                       (capped ? ", cut to the truth's end" : ""));
                return timeout;
            }

            /** The vehicle at the departure, about to fly \a first with the current estimate \a estimate. */
            FlightState startState(const Scenario &scenario, const PlanPackage &first, const Eigen::Vector2d &estimate)
            {
                FlightState state;
                state.t = scenario.departureTime;
                state.p = scenario.start.position;
                if (scenario.vehicle == VehicleKind::Asv)
                    state.p.z() = 0.0;
                state.believed = state.p.head<2>();
                state.lastFix = state.t;
                state.trim = scenario.start.attitude;
                state.diving = first.runs.empty() || first.runs.front().yo.startDiving;
                state.track.push_back({state.t, state.p});
                state.currentEstimate = estimate;
                return state;
            }

            /** A dive's fixes, times and measured current. */
            struct Dive
            {
                Eigen::Vector2d from, to;
                double t0, t1;
                Eigen::Vector2d dac;
            };

            /** The flight from the departure to its end, surfacing by surfacing: the plan followed, the vehicle's
                place in it and the forecast it was made on, and the dives measured so far. */
            class SurfacingLoop
            {
            public:
                SurfacingLoop(const Scenario &scenario, const SimulateOptions &options, const VehicleFlight &vehicle,
                              const FlightLimits &limits, const Environment &world, double replanLimit, bool assimilate,
                              double oneInterval, PlanPackage first, FlowFieldPtr firstForecast, FlightState &state,
                              SimulationResult &out)
                    : scenario_(scenario),
                      options_(options),
                      vehicle_(vehicle),
                      limits_(limits),
                      world_(world),
                      replanLimit_(replanLimit),
                      assimilate_(assimilate),
                      oneInterval_(oneInterval),
                      current_(std::move(first)),
                      flownForecast_(std::move(firstForecast)),
                      state_(state),
                      out_(out),
                      diveStart_(state.p.head<2>()),
                      diveStartTime_(state.t)
                {
                }

                /** Fly until the vehicle arrives, fails or is interrupted: out's end, surfacings and replans. */
                void fly()
                {
                    while (true)
                    {
                        const FlightEnd end =
                            out_.follow == FollowMode::Exports
                                ? vehicle_.flyRuns(state_, current_.runs, run_, waypoint_, limits_)
                                : vehicle_.flyTrims(state_, current_.plan.segments, segment_, elapsed_, limits_);
                        if (end != FlightEnd::Surfaced)
                        {
                            out_.end = end;
                            break;
                        }
                        if (interruptRequested())
                        {
                            out_.end = FlightEnd::Timeout;
                            break;
                        }
                        if (!surface())
                            break;
                    }
                }

            private:
                /** The surfacing just made: its fix and measured current, the replan from it, its report. False when
                    the vehicle's drift at the surface ends the flight. */
                bool surface()
                {
                    SurfacingRecord record;
                    record.t = state_.t;
                    record.fix = state_.p;
                    record.dac = vehicle_.fix(state_);
                    record.dacForecast = forecastDac(*flownForecast_, state_.track, diveStart_, state_.p.head<2>(),
                                                     diveStartTime_, state_.t);
                    dives_.push_back(Dive{diveStart_, state_.p.head<2>(), diveStartTime_, state_.t, record.dac});
                    if (out_.follow == FollowMode::Exports)
                    {
                        const FlightEnd drifted = vehicle_.drift(state_, limits_);
                        if (drifted != FlightEnd::Surfaced)
                        {
                            out_.surfacings.push_back(record);
                            out_.end = drifted;
                            return false;
                        }
                    }
                    record.goalDistance = (state_.p - scenario_.goal.position).head<2>().norm();
                    std::string line = "surfacing " + std::to_string(out_.surfacings.size() + 1) +
                                       formatNumber(" at +%.2f h: ", (state_.t - scenario_.departureTime) / 3600.0) +
                                       metres(record.goalDistance) + " from the goal, current measured " +
                                       formatNumber("(%.2f, ", record.dac.x()) +
                                       formatNumber("%.2f) m/s", record.dac.y()) +
                                       formatNumber(", forecast (%.2f, ", record.dacForecast.x()) +
                                       formatNumber("%.2f)", record.dacForecast.y());
                    if (!options_.openLoop)
                        line += replan(record);
                    report(options_, line);
                    out_.surfacings.push_back(std::move(record));
                    diveStart_ = state_.p.head<2>();
                    diveStartTime_ = state_.t;
                    return true;
                }

                /** The replan from the surfacing \a record, on the newest forecast; returns its report. */
                std::string replan(SurfacingRecord &record)
                {
                    const IssuedForecast forecast = forecastAt(scenario_, state_.t);
                    record.forecast = forecast.path;
                    record.forecastIssued = forecast.issued;
                    const std::shared_ptr<FlowField> flow = replanFlow(forecast);
                    const Eigen::Vector3d from(
                        state_.p.x(), state_.p.y(),
                        out_.follow == FollowMode::Exports ? scenario_.start.position.z() : state_.p.z());
                    const double limit = options_.replanTimeLimit || scenario_.simulation.replanTimeLimit
                                             ? replanLimit_
                                             : derivedReplanLimit(scenario_, record.goalDistance);
                    SolveOptions solve = options_.solve;
                    solve.timeLimit = limit;
                    const auto replanStart = Clock::now();
                    ++out_.replans;
                    try
                    {
                        Scenario s = replanScenario(scenario_, from, state_.t, flow, replanEnsemble(forecast), world_,
                                                    oneInterval_);
                        // The replan's forecast over the dive just measured: its level is what the measurement
                        // corrects.
                        const Eigen::Vector2d reference = forecastDac(*flow, state_.track, diveStart_,
                                                                      record.fix.head<2>(), diveStartTime_, record.t);
                        PlanPackage next =
                            planPackage(s, solve, out_.follow, reference, routeAhead(current_.plan, record.fix));
                        record.replanSeconds = secondsSince(replanStart);
                        adopt(std::move(next), forecast, record);
                    }
                    catch (const InputError &e)
                    {
                        record.replanSeconds = secondsSince(replanStart);
                        record.replanProblem = e.what();
                    }
                    return "; replanned on " + forecast.path +
                           (record.replanProblem.empty()
                                ? formatNumber(": %.1f kJ, ", record.plan->energy.total() / 1000.0) +
                                      formatNumber("%.2f h", record.plan->duration() / 3600.0) +
                                      (record.plan->solved ? "" : " (approximate)")
                                : ": kept the last plan (" + record.replanProblem + ")") +
                           formatNumber(" in %.1f s", record.replanSeconds);
                }

                /** The flow a replan plans on: \a forecast, corrected by every dive's measured current with
                    assimilation. */
                std::shared_ptr<FlowField> replanFlow(const IssuedForecast &forecast) const
                {
                    if (!assimilate_)
                        return forecast.flow;
                    return std::make_shared<CorrectedFlow>(forecast.flow, observationsAgainst(*forecast.flow));
                }

                /** The ensemble a replan plans on: \a forecast's, and with assimilation each member (and the mean)
                    corrected by its own innovations, so that the members keep their spread about what was
                    measured. */
                std::optional<ForecastEnsemble> replanEnsemble(const IssuedForecast &forecast) const
                {
                    if (!assimilate_ || !forecast.ensemble)
                        return forecast.ensemble;
                    ForecastEnsemble corrected = *forecast.ensemble;
                    for (std::shared_ptr<FlowField> &member : corrected.members)
                        member = std::make_shared<CorrectedFlow>(member, observationsAgainst(*member));
                    corrected.mean =
                        std::make_shared<CorrectedFlow>(corrected.mean, observationsAgainst(*corrected.mean));
                    return corrected;
                }

                /** Every dive's measured current against what \a forecast says over it: the innovations are against
                    the forecast being corrected, not the one flown before. */
                std::vector<CurrentObservation> observationsAgainst(const FlowField &forecast) const
                {
                    std::vector<CurrentObservation> observations;
                    for (const Dive &d : dives_)
                        observations.push_back(
                            CurrentObservation{0.5 * (d.from + d.to), 0.5 * (d.t0 + d.t1),
                                               d.dac - forecastDac(forecast, state_.track, d.from, d.to, d.t0, d.t1)});
                    return observations;
                }

                /** Follow the replan \a next, made on \a forecast, from its start; or, when it failed, keep the
                    last plan and say why in \a record. */
                void adopt(PlanPackage next, const IssuedForecast &forecast, SurfacingRecord &record)
                {
                    record.plan = next.plan;
                    record.result = next.result;
                    record.missionFiles = next.files;
                    if (next.plan.waypoints.size() < 2)
                    {
                        record.replanProblem = "no plan: " + next.plan.failureReason;
                        // With nothing left to follow a pilot sends the goal itself, to try again next time.
                        if (out_.follow == FollowMode::Exports && run_ >= current_.runs.size() &&
                            !current_.runs.empty())
                        {
                            WaypointRun direct = current_.runs.back();
                            direct.waypoints = {scenario_.goal.position.head<2>()};
                            current_.runs = {direct};
                            run_ = waypoint_ = 0;
                            record.replanProblem += "; sent the goal as the one waypoint";
                        }
                        return;
                    }
                    current_ = std::move(next);
                    flownForecast_ = forecast.flow;
                    run_ = waypoint_ = segment_ = 0;
                    elapsed_ = 0.0;
                }

                const Scenario &scenario_;
                const SimulateOptions &options_;
                const VehicleFlight &vehicle_;
                const FlightLimits &limits_;
                const Environment &world_;
                const double replanLimit_;
                const bool assimilate_;
                // How far the vehicle goes through the water between two fixes (m).
                const double oneInterval_;
                PlanPackage current_;
                FlowFieldPtr flownForecast_;
                FlightState &state_;
                SimulationResult &out_;
                std::size_t run_{0}, waypoint_{0}, segment_{0};
                double elapsed_{0.0};
                // Every dive's fixes, times and measured current: each replan compares them with its own forecast.
                std::vector<Dive> dives_;
                Eigen::Vector2d diveStart_;
                double diveStartTime_;
            };
        }  // namespace

        IssuedForecast forecastAt(const Scenario &scenario, double t)
        {
            if (scenario.forecasts.empty())
                return IssuedForecast{"the scenario's flow", scenario.departureTime, scenario.flow, scenario.ensemble};
            const IssuedForecast *best = nullptr;
            for (const IssuedForecast &f : scenario.forecasts)
                if (f.issued <= t + 1e-6)
                    best = &f;
            if (!best)
                throw InputError(
                    scenario.where("flow.forecasts") + "no forecast is issued by t = " + formatSignificant(t, 8) +
                    " s (the first is issued at t = " + formatSignificant(scenario.forecasts.front().issued, 8) +
                    " s)");
            return *best;
        }

        SimulationResult simulateScenario(const Scenario &scenario, const SimulateOptions &options)
        {
            const auto wallStart = Clock::now();
            SimulationResult out;
            out.openLoop = options.openLoop;
            out.follow = options.follow.value_or(scenario.simulation.follow);
            const bool asv = scenario.vehicle == VehicleKind::Asv;
            const FlowFieldPtr truth = scenario.truth ? scenario.truth : FlowFieldPtr(scenario.flow);
            const std::string truthName = scenario.truth ? scenario.truthSource : "the forecast (no truth given)";
            const bool assimilate = options.assimilateDac.value_or(scenario.simulation.assimilateDac);
            const FlightSettings flight = flightSettings(scenario, options, truthName, assimilate, out);

            // The first plan, on the newest forecast issued by the departure.
            const IssuedForecast first = forecastAt(scenario, scenario.departureTime);
            const double bandTop = asv ? 0.0 : scenario.environment->lower().z(),
                         bandBottom = asv ? 0.0 : scenario.environment->upper().z();
            // Before its first fix the vehicle takes the forecast's current at the start, as a pilot would set it.
            const Eigen::Vector2d firstEstimate = bandAverage(*first.flow, scenario.start.position.head<2>(),
                                                              scenario.departureTime, bandTop, bandBottom);
            PlanPackage current = firstPlan(scenario, options, first, firstEstimate, out);

            const FlowExtent truthExtent = truth->extent();
            // A vehicle that makes good less than half its top speed towards the goal has failed; an approximate
            // first plan says nothing of the mission's length, so the distance bounds it too.
            const GliderModel glider = scenario.gliderModel();
            const double distance = (scenario.goal.position - scenario.start.position).head<2>().norm();
            const double topSpeed = asv ? scenario.asvSpeed : glider.maxHorizontalSpeed();
            const double timeout =
                missionTimeout(scenario, current.plan, truthName, truthExtent, distance, topSpeed, out);
            const double replanLimit = options.replanTimeLimit.value_or(
                scenario.simulation.replanTimeLimit.value_or(derivedReplanLimit(scenario, distance)));
            if (!options.openLoop)
                out.settings.push_back(formatNumber("replans    within %.1f s each", replanLimit) +
                                       (options.replanTimeLimit || scenario.simulation.replanTimeLimit
                                            ? ""
                                            : " (derived: 20 s per 100 km of the remaining distance, 2 s at least)"));

            const EnergyModel energy = scenario.energyModel();
            const std::shared_ptr<const Environment> world =
                worldEnvironment(scenario, truthExtent, first.flow->extent());
            const VehicleFlight vehicle(scenario.vehicle, glider, energy, scenario.asvSpeed, *truth, *world, flight);
            FlightLimits limits;
            limits.goal = scenario.goal.position;
            limits.goalTolerance = scenario.goal.tolerance;
            limits.deadline = scenario.departureTime + timeout;

            FlightState state = startState(scenario, current, firstEstimate);
            SurfacingLoop(scenario, options, vehicle, limits, *world, replanLimit, assimilate,
                          flight.surfaceEvery * topSpeed, std::move(current), first.flow, state, out)
                .fly();
            out.arrived = out.end == FlightEnd::Arrived;
            out.track = std::move(state.track);
            if (out.track.empty() || out.track.back().t < state.t)
                out.track.push_back({state.t, state.p});
            out.miss = (state.p - scenario.goal.position).head<2>().norm();
            out.energy = state.energy;
            out.duration = state.t - scenario.departureTime;
            out.wallSeconds = secondsSince(wallStart);
            return out;
        }

        nlohmann::json simulationToJson(const SimulationResult &result, const Scenario &scenario)
        {
            using json = nlohmann::json;
            auto lonLat = [&](const Eigen::Vector3d &p) -> std::pair<double, double>
            {
                if (!scenario.geo)
                    return {0.0, 0.0};
                const Eigen::Vector2d ll = scenario.geo->toGeographic(p.x(), p.y());
                return {ll.x(), ll.y()};
            };
            json doc;
            doc["format"] = "ompl_glider.mission";
            doc["format_version"] = 1;
            doc["scenario"] = scenario.name;
            doc["arrived"] = result.arrived;
            doc["end_reason"] = toString(result.end);
            doc["miss_m"] = result.miss;
            doc["energy_J"] = result.energy.total();
            doc["energy_breakdown_J"] = {{"buoyancy", result.energy.buoyancy},
                                         {"moving_mass", result.energy.movingMass},
                                         {"heading", result.energy.heading},
                                         {"hotel", result.energy.hotel}};
            doc["duration_s"] = result.duration;
            doc["replans"] = result.replans;
            doc["mode"] = result.openLoop ? "open_loop" : "closed_loop";
            doc["follow"] = result.follow == FollowMode::Exports ? "exports" : "trims";
            doc["truth"] = scenario.truth ? scenario.truthSource : "";
            doc["wall_s"] = result.wallSeconds;
            doc["settings"] = result.settings;
            doc["first_plan"] = {{"solved", result.firstPlan.solved},
                                 {"energy_J", result.firstPlan.energy.total()},
                                 {"duration_s", result.firstPlan.duration()}};
            if (scenario.geo)
                doc["origin"] = {{"lon", scenario.geo->lon0()}, {"lat", scenario.geo->lat0()}};
            const auto [goalLon, goalLat] = lonLat(scenario.goal.position);
            doc["goal"] = {{"x", scenario.goal.position.x()},
                           {"y", scenario.goal.position.y()},
                           {"z", scenario.goal.position.z()},
                           {"tolerance_m", scenario.goal.tolerance}};
            if (scenario.geo)
            {
                doc["goal"]["lon"] = goalLon;
                doc["goal"]["lat"] = goalLat;
            }
            json track = json::array(), distance = json::array();
            for (const FlightPoint &f : result.track)
            {
                json point = {f.t, f.p.x(), f.p.y(), f.p.z()};
                if (scenario.geo)
                {
                    const auto [lon, lat] = lonLat(f.p);
                    point.push_back(lon);
                    point.push_back(lat);
                }
                track.push_back(point);
                distance.push_back({f.t, (f.p - scenario.goal.position).head<2>().norm()});
            }
            doc["track"] = track;
            doc["goal_distance"] = distance;
            json surfacings = json::array();
            for (std::size_t i = 0; i < result.surfacings.size(); ++i)
            {
                const SurfacingRecord &r = result.surfacings[i];
                json s = {{"index", i + 1},
                          {"t_s", r.t},
                          {"x", r.fix.x()},
                          {"y", r.fix.y()},
                          {"dac_ms", {r.dac.x(), r.dac.y()}},
                          {"dac_forecast_ms", {r.dacForecast.x(), r.dacForecast.y()}},
                          {"goal_distance_m", r.goalDistance},
                          {"forecast", r.forecast},
                          {"forecast_issued_s", r.forecastIssued}};
                if (scenario.geo)
                {
                    const auto [lon, lat] = lonLat(r.fix);
                    s["lon"] = lon;
                    s["lat"] = lat;
                }
                if (r.plan)
                {
                    s["replan"] = {{"solved", r.plan->solved},
                                   {"energy_J", r.plan->energy.total()},
                                   {"duration_s", r.plan->duration()},
                                   {"wall_s", r.replanSeconds},
                                   {"used", r.replanProblem.empty()},
                                   {"problem", r.replanProblem},
                                   {"stats", r.result.value("stats", json::object())}};
                    json xy = json::array(), ll = json::array();
                    for (const auto &p : r.plan->trajectory)
                    {
                        xy.push_back({p.p.x(), p.p.y()});
                        if (scenario.geo)
                        {
                            const auto [lon, lat] = lonLat(p.p);
                            ll.push_back({lon, lat});
                        }
                    }
                    s["plan_xy"] = xy;
                    if (scenario.geo)
                        s["plan_lonlat"] = ll;
                }
                else
                    s["replan"] =
                        r.replanProblem.empty() ? json(nullptr) : json{{"used", false}, {"problem", r.replanProblem}};
                surfacings.push_back(s);
            }
            doc["surfacings"] = surfacings;
            return doc;
        }
    }  // namespace glider
}  // namespace ompl
