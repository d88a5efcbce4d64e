#include "ompl_glider/io/ResultJson.hpp"
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using nlohmann::json;

            double finite(double value, const std::string &field)
            {
                if (!std::isfinite(value))
                    throw std::invalid_argument("result.json: field '" + field + "' is not finite (" +
                                                std::to_string(value) + ")");
                return value;
            }

            json finiteOrNull(double value)
            {
                return std::isfinite(value) ? json(value) : json(nullptr);
            }

            json vec3(const Eigen::Vector3d &p, const std::string &field)
            {
                return json::array({finite(p.x(), field), finite(p.y(), field), finite(p.z(), field)});
            }

            json lonLat(const GeoFrame &geo, double x, double y)
            {
                const Eigen::Vector2d ll = geo.toGeographic(x, y);
                return json::array({ll.x(), ll.y()});
            }

            json environmentToJson(const Scenario &scenario)
            {
                json env;
                const auto &start = scenario.start;
                env["start"] = {{"x", start.position.x()},
                                {"y", start.position.y()},
                                {"z", start.position.z()},
                                {"glide_angle_rad", start.attitude.glideAngle},
                                {"heading_rad", start.attitude.heading},
                                {"ballast_kg", start.attitude.ballast}};
                env["goal"] = {{"x", scenario.goal.position.x()},
                               {"y", scenario.goal.position.y()},
                               {"z", scenario.goal.position.z()},
                               {"tolerance_m", scenario.goal.tolerance},
                               {"any_depth", scenario.goal.anyDepth}};
                if (scenario.geo)
                {
                    const json ll = lonLat(*scenario.geo, start.position.x(), start.position.y());
                    env["start"]["lon"] = ll[0];
                    env["start"]["lat"] = ll[1];
                    const json gl = lonLat(*scenario.geo, scenario.goal.position.x(), scenario.goal.position.y());
                    env["goal"]["lon"] = gl[0];
                    env["goal"]["lat"] = gl[1];
                }
                if (!scenario.environment)
                    return env;
                const Environment &e = *scenario.environment;
                env["bounds"] = {{"lower", json::array({finiteOrNull(e.lower().x()), finiteOrNull(e.lower().y()),
                                                        finiteOrNull(e.lower().z())})},
                                 {"upper", json::array({finiteOrNull(e.upper().x()), finiteOrNull(e.upper().y()),
                                                        finiteOrNull(e.upper().z())})}};
                const SeabedSpec &seabed = e.seabed();
                env["seabed"] = {{"type", seabedTypeName(seabed.type)},
                                 {"depth_m", seabed.depth},
                                 {"amplitude_m", seabed.amplitude},
                                 {"count", seabed.count},
                                 {"clearance_m", e.seabedClearance()}};
                json islands = json::array();
                for (const IslandSpec &island : e.islands())
                {
                    json item;
                    if (island.polygon.empty())
                    {
                        item["center"] = {island.center.x(), island.center.y()};
                        item["semi_axes"] = {island.semiAxes.x(), island.semiAxes.y()};
                        item["rotation_rad"] = island.rotation;
                    }
                    else
                    {
                        json polygon = json::array();
                        for (const Eigen::Vector2d &v : island.polygon)
                            polygon.push_back({v.x(), v.y()});
                        item["polygon"] = polygon;
                    }
                    islands.push_back(item);
                }
                env["islands"] = islands;
                json zones = json::array();
                for (const ZoneSpec &zone : e.zones())
                    zones.push_back({{"center", {zone.center.x(), zone.center.y()}}, {"radius_m", zone.radius}});
                env["zones"] = zones;
                return env;
            }

            // Pinned-field readers: a missing or mistyped field is an input error naming the key.
            const json &member(const json &object, const std::string &key)
            {
                if (!object.is_object())
                    throw InputError("key '" + key + "': parent is not an object");
                auto it = object.find(key);
                if (it == object.end())
                    throw InputError("key '" + key + "': missing");
                return *it;
            }

            double number(const json &object, const std::string &key)
            {
                const json &value = member(object, key);
                if (!value.is_number())
                    throw InputError("key '" + key + "': expected a number, got " + value.dump());
                return value.get<double>();
            }

            double numberOr(const json &object, const std::string &key, double fallback)
            {
                return object.contains(key) ? number(object, key) : fallback;
            }

            Eigen::Vector3d vector3(const json &object, const std::string &key)
            {
                const json &value = member(object, key);
                if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
                    !value[2].is_number())
                    throw InputError("key '" + key + "': expected [x, y, z], got " + value.dump());
                return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
            }

            std::string text(const json &object, const std::string &key)
            {
                const json &value = member(object, key);
                if (!value.is_string())
                    throw InputError("key '" + key + "': expected a string, got " + value.dump());
                return value.get<std::string>();
            }

            const json &array(const json &object, const std::string &key)
            {
                const json &value = member(object, key);
                if (!value.is_array())
                    throw InputError("key '" + key + "': expected an array");
                return value;
            }

            std::vector<double> linspace(double a, double b, int n)
            {
                std::vector<double> out;
                if (n <= 1 || a == b)
                    return {a};
                for (int i = 0; i < n; ++i)
                    out.push_back(a + (b - a) * i / (n - 1));
                return out;
            }

            // The area the plots show: the environment's horizontal bounds when finite, else everything the plan
            // and the obstacles touch, padded.
            void plotArea(const Plan &plan, const Scenario &scenario, Eigen::Vector2d &lower, Eigen::Vector2d &upper)
            {
                const Environment *env = scenario.environment.get();
                if (env && env->lower().head<2>().allFinite() && env->upper().head<2>().allFinite())
                {
                    lower = env->lower().head<2>();
                    upper = env->upper().head<2>();
                    return;
                }
                lower = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
                upper = -lower;
                auto extend = [&](const Eigen::Vector2d &p, double r)
                {
                    lower = lower.cwiseMin(p - Eigen::Vector2d::Constant(r));
                    upper = upper.cwiseMax(p + Eigen::Vector2d::Constant(r));
                };
                for (const TrajectoryPoint &tp : plan.trajectory)
                    extend(tp.p.head<2>(), 0.0);
                for (const PlanWaypoint &w : plan.waypoints)
                    extend(w.state.position.head<2>(), 0.0);
                extend(scenario.start.position.head<2>(), 0.0);
                extend(scenario.goal.position.head<2>(), scenario.goal.tolerance);
                if (env)
                {
                    for (const IslandSpec &island : env->islands())
                    {
                        extend(island.center, island.semiAxes.maxCoeff());
                        for (const Eigen::Vector2d &v : island.polygon)
                            extend(v, 0.0);
                    }
                    for (const ZoneSpec &zone : env->zones())
                        extend(zone.center, zone.radius);
                }
                const Eigen::Vector2d pad = ((upper - lower) * 0.1).cwiseMax(Eigen::Vector2d::Constant(1.0));
                lower -= pad;
                upper += pad;
            }

            // The flow at p and t, or nothing where it is undefined (outside a forecast's window or grid).
            std::optional<Eigen::Vector3d> flowAt(const FlowField &flow, const Eigen::Vector3d &p, double t)
            {
                try
                {
                    if (flow.isLand(p))
                        return std::nullopt;
                    Eigen::Vector3d v = flow.velocity(p, t);
                    if (!v.allFinite())
                        return std::nullopt;
                    return v;
                }
                catch (const OutOfDomainError &)
                {
                    return std::nullopt;
                }
            }
            // What the exporters need from the vehicle model: each segment's pitch (what a Slocum servos on) and
            // energy under the pinned EnergyModel, and the energy spent on arrival at each waypoint.
            void addModelFields(const Plan &plan, const Scenario &scenario, json &waypoints, json &segments)
            {
                if (plan.segments.size() + 1 != plan.waypoints.size())
                    return;
                std::vector<double> pitch, energy;
                try
                {
                    const GliderModel model = scenario.gliderModel();
                    const EnergyModel energyModel = scenario.energyModel();
                    for (std::size_t i = 0; i < plan.segments.size(); ++i)
                    {
                        const PlanSegment &s = plan.segments[i];
                        const VehicleState &from = plan.waypoints[i].state, &to = plan.waypoints[i + 1].state;
                        pitch.push_back(s.trim.glideAngle + model.angleOfAttack(s.trim.glideAngle));
                        energy.push_back(energyModel
                                             .edge(from.attitude, s.trim, to.attitude, from.position.z(),
                                                   to.position.z(), s.duration)
                                             .total());
                    }
                }
                catch (const std::invalid_argument &)
                {
                    // A trim outside the model (e.g. a hand-made plan): record the plan without the derived fields.
                    return;
                }
                double cumulative = 0.0;
                waypoints[0]["energy_J"] = 0.0;
                for (std::size_t i = 0; i < pitch.size(); ++i)
                {
                    segments[i]["pitch_rad"] = finite(pitch[i], "segments[" + std::to_string(i) + "].pitch_rad");
                    segments[i]["energy_J"] = finite(energy[i], "segments[" + std::to_string(i) + "].energy_J");
                    cumulative += energy[i];
                    waypoints[i + 1]["energy_J"] = cumulative;
                }
            }

            json waypointsToJson(const Plan &plan, const GeoFrame *geo)
            {
                json waypoints = json::array();
                for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
                {
                    const PlanWaypoint &w = plan.waypoints[i];
                    const std::string field = "waypoints[" + std::to_string(i) + "]";
                    json item = {{"t", finite(w.t, field + ".t")},
                                 {"x", finite(w.state.position.x(), field + ".x")},
                                 {"y", finite(w.state.position.y(), field + ".y")},
                                 {"z", finite(w.state.position.z(), field + ".z")},
                                 {"glide_angle_rad", finite(w.state.attitude.glideAngle, field + ".glide_angle_rad")},
                                 {"heading_rad", finite(w.state.attitude.heading, field + ".heading_rad")},
                                 {"ballast_kg", finite(w.state.attitude.ballast, field + ".ballast_kg")}};
                    if (geo)
                    {
                        const json ll = lonLat(*geo, w.state.position.x(), w.state.position.y());
                        item["lon"] = ll[0];
                        item["lat"] = ll[1];
                    }
                    waypoints.push_back(item);
                }
                return waypoints;
            }

            json segmentsToJson(const Plan &plan, bool asv)
            {
                json segments = json::array();
                for (std::size_t i = 0; i < plan.segments.size(); ++i)
                {
                    const PlanSegment &s = plan.segments[i];
                    const std::string field = "segments[" + std::to_string(i) + "]";
                    json item = {{"start_time_s", finite(s.startTime, field + ".start_time_s")},
                                 {"duration_s", finite(s.duration, field + ".duration_s")},
                                 {"from", vec3(s.from, field + ".from")},
                                 {"to", vec3(s.to, field + ".to")},
                                 {"heading_rad", finite(s.trim.heading, field + ".heading_rad")}};
                    if (!asv)
                    {
                        item["glide_angle_rad"] = finite(s.trim.glideAngle, field + ".glide_angle_rad");
                        item["ballast_kg"] = finite(s.trim.ballast, field + ".ballast_kg");
                    }
                    segments.push_back(item);
                }
                return segments;
            }

            /** A trajectory as [t, x, y, z] rows (\a name says where a non-finite value is), and with \a geo its
                [lon, lat] rows in \a lonLatRows. */
            json trajectoryToJson(const Trajectory &points, const std::string &name, const GeoFrame *geo,
                                  json &lonLatRows)
            {
                json rows = json::array();
                lonLatRows = json::array();
                for (std::size_t i = 0; i < points.size(); ++i)
                {
                    const TrajectoryPoint &tp = points[i];
                    const std::string field = name + "[" + std::to_string(i) + "]";
                    rows.push_back({finite(tp.t, field), finite(tp.p.x(), field), finite(tp.p.y(), field),
                                    finite(tp.p.z(), field)});
                    if (geo)
                        lonLatRows.push_back(lonLat(*geo, tp.p.x(), tp.p.y()));
                }
                return rows;
            }

            /** At most this many points of a member's track go into result.json: the fan is a picture, and ten
                members of two plans at a point a minute would be most of the file. */
            constexpr std::size_t fanTrackPoints = 200;

            json candidateToJson(const EnsembleCandidate &c, const EnsembleReport &report, const std::string &field,
                                 const GeoFrame *geo)
            {
                json members = json::array();
                for (std::size_t k = 0; k < c.members.size(); ++k)
                {
                    const MemberReplay &r = c.members[k];
                    Trajectory track;
                    const std::size_t stride =
                        std::max<std::size_t>(1, (r.track.size() + fanTrackPoints - 1) / fanTrackPoints);
                    for (std::size_t i = 0; i < r.track.size(); i += stride)
                        track.push_back(r.track[i]);
                    if (!r.track.empty() && (r.track.size() - 1) % stride != 0)
                        track.push_back(r.track.back());
                    const std::string name = field + ".members[" + std::to_string(k) + "]";
                    json lonLatRows;
                    json member = {{"arrived", r.arrived},
                                   {"grounded", r.grounded},
                                   {"miss_m", std::isfinite(r.goalDistance) ? json(r.goalDistance) : json(nullptr)},
                                   {"track", trajectoryToJson(track, name + ".track", geo, lonLatRows)}};
                    if (geo)
                        member["track_lonlat"] = lonLatRows;
                    members.push_back(member);
                }
                return {{"basis", c.basis},
                        {"solved", c.solved},
                        {"energy_J", finite(c.energy, field + ".energy_J")},
                        {"duration_s", finite(c.duration, field + ".duration_s")},
                        {"arrived_planning", c.arrivals(report.planning)},
                        {"arrived_held_out", c.arrivals(report.heldOut)},
                        {"members", members}};
            }

            /** The ensemble plan search: members, the chosen plan and the mean plan in every member. */
            void addEnsembleFields(json &j, const EnsembleReport &report, const GeoFrame *geo)
            {
                json members = json::array();
                for (std::size_t k = 0; k < report.sources.size(); ++k)
                    members.push_back(
                        {{"source", report.sources[k]},
                         {"role", std::find(report.heldOut.begin(), report.heldOut.end(), k) == report.heldOut.end()
                                      ? "planning"
                                      : "held_out"}});
                j["ensemble"] = {{"members", members},
                                 {"min_arrival", finite(report.minArrival, "ensemble.min_arrival")},
                                 {"candidates", report.candidates},
                                 {"predicted_arrival", finite(report.predictedArrival, "ensemble.predicted_arrival")},
                                 {"chosen", candidateToJson(report.chosen, report, "ensemble.chosen", geo)},
                                 {"mean_plan", candidateToJson(report.meanPlan, report, "ensemble.mean_plan", geo)}};
            }

            /** The energy-time front (with the deadline) and the departure trials, when there are. */
            void addSearchFields(json &j, const ResultExtras &extras)
            {
                if (extras.arriveBy || !extras.front.empty())
                {
                    json points = json::array();
                    for (std::size_t i = 0; i < extras.front.size(); ++i)
                    {
                        const TradeoffPoint &p = extras.front[i];
                        const std::string field = "energy_time_front.points[" + std::to_string(i) + "]";
                        points.push_back({{"price_w", finite(p.priceW, field + ".price_w")},
                                          {"energy_J", finite(p.energyJ, field + ".energy_J")},
                                          {"duration_s", finite(p.durationS, field + ".duration_s")},
                                          {"arrival_s", finite(p.arrivalS, field + ".arrival_s")}});
                    }
                    j["energy_time_front"] = {{"points", points}};
                    if (extras.arriveBy)
                        j["energy_time_front"]["arrive_by_s"] =
                            finite(*extras.arriveBy, "energy_time_front.arrive_by_s");
                }
                if (!extras.departures.empty())
                {
                    json trials = json::array();
                    for (std::size_t i = 0; i < extras.departures.size(); ++i)
                    {
                        const DepartureTrial &d = extras.departures[i];
                        const std::string field = "departures[" + std::to_string(i) + "]";
                        trials.push_back({{"departure_time_s", finite(d.departureS, field + ".departure_time_s")},
                                          {"solved", d.solved},
                                          {"energy_J", finite(d.energyJ, field + ".energy_J")},
                                          {"duration_s", finite(d.durationS, field + ".duration_s")}});
                    }
                    j["departures"] = trials;
                }
            }
        }  // namespace

        std::size_t EnsembleCandidate::arrivals(const std::vector<std::size_t> &which) const
        {
            return static_cast<std::size_t>(
                std::count_if(which.begin(), which.end(), [&](std::size_t k) { return members.at(k).arrived; }));
        }

        nlohmann::json planToJson(const Plan &plan, const Scenario *scenario, const ResultExtras &extras)
        {
            const GeoFrame *geo = (scenario && scenario->geo) ? &*scenario->geo : nullptr;
            const bool asv = plan.vehicle == VehicleKind::Asv;
            json j;
            j["format"] = "ompl_glider.result";
            j["format_version"] = 1;
            j["solved"] = plan.solved;
            j["approximate"] = plan.approximate;
            j["planner"] = plan.planner;
            j["objective"] = toString(plan.objective);
            j["vehicle"] = toString(plan.vehicle);
            j["failure_reason"] = plan.failureReason;
            j["energy_J"] = finite(plan.energy.total(), "energy_J");
            j["energy_breakdown_J"] = {
                {"buoyancy", finite(plan.energy.buoyancy, "energy_breakdown_J.buoyancy")},
                {"moving_mass", finite(plan.energy.movingMass, "energy_breakdown_J.moving_mass")},
                {"heading", finite(plan.energy.heading, "energy_breakdown_J.heading")},
                {"hotel", finite(plan.energy.hotel, "energy_breakdown_J.hotel")}};
            j["duration_s"] = finite(plan.duration(), "duration_s");
            j["departure_time_s"] = finite(plan.departureTime, "departure_time_s");
            j["distance_m"] = finite(plan.length(), "distance_m");
            j["inversions"] = plan.inversions();
            json stats = json::object();
            for (const auto &[stat, value] : plan.stats.entries())
                stats[planStatName(stat)] = finite(value, "stats." + planStatName(stat));
            j["stats"] = stats;

            json waypoints = waypointsToJson(plan, geo);
            json segments = segmentsToJson(plan, asv);
            if (scenario && !asv)
                addModelFields(plan, *scenario, waypoints, segments);
            j["waypoints"] = waypoints;
            j["segments"] = segments;

            json trajectoryLonLat;
            j["trajectory"] = trajectoryToJson(plan.trajectory, "trajectory", geo, trajectoryLonLat);
            if (!extras.replay.empty())
            {
                json replayLonLat;
                j["replay_trajectory"] = trajectoryToJson(extras.replay, "replay_trajectory", geo, replayLonLat);
                if (geo)
                    j["replay_trajectory_lonlat"] = replayLonLat;
            }
            addSearchFields(j, extras);
            if (extras.ensemble)
                addEnsembleFields(j, *extras.ensemble, geo);

            if (plan.discrete)
            {
                json schedule = json::array();
                for (std::size_t i = 0; i < plan.discrete->scheduleS.size(); ++i)
                    schedule.push_back(finite(plan.discrete->scheduleS[i], "discrete.schedule_s"));
                j["discrete"] = {{"nodes", plan.discrete->nodes},
                                 {"schedule_s", schedule},
                                 {"travel_time_s", finite(plan.discrete->travelTimeS, "discrete.travel_time_s")}};
            }

            if (geo)
            {
                j["origin"] = {{"lon", geo->lon0()}, {"lat", geo->lat0()}};
                j["trajectory_lonlat"] = trajectoryLonLat;
            }
            if (scenario)
            {
                json source = json::parse(scenario->sourceJson, nullptr, false);
                j["scenario"] = {{"name", scenario->name},
                                 {"path", scenario->path},
                                 {"source", source.is_discarded() ? json(scenario->sourceJson) : source}};
                j["environment"] = environmentToJson(*scenario);
            }
            return j;
        }

        Plan planFromJson(const nlohmann::json &j)
        {
            Plan plan;
            const json &solved = member(j, "solved");
            if (!solved.is_boolean())
                throw InputError("key 'solved': expected true or false, got " + solved.dump());
            plan.solved = solved.get<bool>();
            if (j.contains("approximate"))
            {
                if (!j["approximate"].is_boolean())
                    throw InputError("key 'approximate': expected true or false");
                plan.approximate = j["approximate"].get<bool>();
            }
            plan.planner = text(j, "planner");
            const std::string objective = text(j, "objective");
            if (const auto kind = parseObjectiveKind(objective))
                plan.objective = *kind;
            else
                throw InputError("key 'objective': expected \"energy\" or \"time\", got \"" + objective + "\"");
            const std::string vehicle = j.contains("vehicle") ? text(j, "vehicle") : toString(VehicleKind::Glider);
            if (const auto kind = parseVehicleKind(vehicle))
                plan.vehicle = *kind;
            else
                throw InputError("key 'vehicle': expected \"glider\" or \"asv\", got \"" + vehicle + "\"");
            plan.failureReason = j.contains("failure_reason") ? text(j, "failure_reason") : std::string();
            plan.departureTime = number(j, "departure_time_s");
            const json &energy = member(j, "energy_breakdown_J");
            plan.energy.buoyancy = number(energy, "buoyancy");
            plan.energy.movingMass = number(energy, "moving_mass");
            plan.energy.heading = number(energy, "heading");
            plan.energy.hotel = number(energy, "hotel");
            const json &stats = member(j, "stats");
            if (!stats.is_object())
                throw InputError("key 'stats': expected an object");
            for (auto it = stats.begin(); it != stats.end(); ++it)
            {
                const std::optional<PlanStat> stat = planStatNamed(it.key());
                if (!stat)
                    throw InputError("key 'stats." + it.key() + "': not a planner statistic (docs/result-json.md)");
                if (it.value().is_number())
                    plan.stats.set(*stat, it.value().get<double>());
            }

            const bool asv = plan.vehicle == VehicleKind::Asv;
            for (const json &w : array(j, "waypoints"))
            {
                PlanWaypoint wp;
                wp.t = number(w, "t");
                wp.state.position = {number(w, "x"), number(w, "y"), number(w, "z")};
                wp.state.attitude.heading = number(w, "heading_rad");
                wp.state.attitude.glideAngle = asv ? numberOr(w, "glide_angle_rad", 0.0) : number(w, "glide_angle_rad");
                wp.state.attitude.ballast = asv ? numberOr(w, "ballast_kg", 0.0) : number(w, "ballast_kg");
                plan.waypoints.push_back(wp);
            }
            for (const json &s : array(j, "segments"))
            {
                PlanSegment seg;
                seg.startTime = number(s, "start_time_s");
                seg.duration = number(s, "duration_s");
                seg.from = vector3(s, "from");
                seg.to = vector3(s, "to");
                seg.trim.heading = number(s, "heading_rad");
                if (!asv)
                {
                    seg.trim.glideAngle = number(s, "glide_angle_rad");
                    seg.trim.ballast = number(s, "ballast_kg");
                }
                plan.segments.push_back(seg);
            }
            for (const json &p : array(j, "trajectory"))
            {
                if (!p.is_array() || p.size() != 4 ||
                    !std::all_of(p.begin(), p.end(), [](const json &v) { return v.is_number(); }))
                    throw InputError("key 'trajectory': expected [t, x, y, z] points, got " + p.dump());
                plan.trajectory.push_back(
                    {p[0].get<double>(), {p[1].get<double>(), p[2].get<double>(), p[3].get<double>()}});
            }
            if (j.contains("discrete") && !j["discrete"].is_null())
            {
                const json &d = j["discrete"];
                DiscreteSchedule schedule;
                for (const json &n : array(d, "nodes"))
                    schedule.nodes.push_back(n.is_string() ? n.get<std::string>() : n.dump());
                for (const json &t : array(d, "schedule_s"))
                {
                    if (!t.is_number())
                        throw InputError("key 'discrete.schedule_s': expected numbers");
                    schedule.scheduleS.push_back(t.get<double>());
                }
                schedule.travelTimeS = number(d, "travel_time_s");
                plan.discrete = schedule;
            }
            return plan;
        }

        nlohmann::json flowSamplesToJson(const Plan &plan, const Scenario &scenario, const FlowSampleOptions &options)
        {
            json out;
            out["format"] = "ompl_glider.flow_samples";
            out["format_version"] = 1;
            if (!scenario.flow)
                return out;
            const FlowField &flow = *scenario.flow;
            const Environment *env = scenario.environment.get();
            out["flow_type"] = flow.typeName();
            out["time_varying"] = flow.isTimeVarying();

            Eigen::Vector2d lower, upper;
            plotArea(plan, scenario, lower, upper);
            const Eigen::Vector2d size = upper - lower;
            const int n = std::max(2, options.gridNodes);
            const double step = std::max(size.maxCoeff(), 1e-9) / (n - 1);
            const int nx = size.x() > 0 ? std::max(2, static_cast<int>(std::round(size.x() / step)) + 1) : 1;
            const int ny = size.y() > 0 ? std::max(2, static_cast<int>(std::round(size.y() / step)) + 1) : 1;
            const std::vector<double> xs = linspace(lower.x(), upper.x(), nx);
            const std::vector<double> ys = linspace(lower.y(), upper.y(), ny);

            double zmin = scenario.start.position.z(), zmax = zmin;
            for (const TrajectoryPoint &tp : plan.trajectory)
            {
                zmin = std::min(zmin, tp.p.z());
                zmax = std::max(zmax, tp.p.z());
            }
            const std::vector<double> depths = linspace(zmin, zmax, std::max(1, options.depthLevels));
            std::vector<double> times{plan.departureTime};
            if (flow.isTimeVarying() && plan.duration() > 0.0)
                times =
                    linspace(plan.departureTime, plan.departureTime + plan.duration(), std::max(1, options.maxTimes));

            out["x_m"] = xs;
            out["y_m"] = ys;
            out["times_s"] = times;
            out["depths_averaged_m"] = depths;
            json u = json::array(), v = json::array();
            for (double t : times)
            {
                json ut = json::array(), vt = json::array();
                for (double y : ys)
                {
                    json ur = json::array(), vr = json::array();
                    for (double x : xs)
                    {
                        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
                        int count = 0;
                        for (double z : depths)
                            if (auto vel = flowAt(flow, {x, y, z}, t))
                            {
                                sum += vel->head<2>();
                                ++count;
                            }
                        ur.push_back(count ? json(sum.x() / count) : json(nullptr));
                        vr.push_back(count ? json(sum.y() / count) : json(nullptr));
                    }
                    ut.push_back(ur);
                    vt.push_back(vr);
                }
                u.push_back(ut);
                v.push_back(vt);
            }
            out["u_ms"] = u;
            out["v_ms"] = v;

            json land = json::array(), seabed = json::array();
            for (double y : ys)
            {
                json lr = json::array(), sr = json::array();
                for (double x : xs)
                {
                    const double depth = env ? env->seabedDepth(x, y) : std::numeric_limits<double>::infinity();
                    lr.push_back(flow.isLand({x, y, 0.0}) || depth <= 0.0);
                    sr.push_back(finiteOrNull(depth));
                }
                land.push_back(lr);
                seabed.push_back(sr);
            }
            out["land"] = land;
            out["seabed_depth_m"] = seabed;

            // Along-track current over depth at the trajectory's own times: why a glider dives under an
            // opposing surface current shows only in this section.
            if (plan.trajectory.size() >= 2)
            {
                const std::size_t count = std::min<std::size_t>(plan.trajectory.size(), 200);
                double sectionDepth = std::max(zmax * 1.2, 1.0);
                if (env && std::isfinite(env->upper().z()) && env->upper().z() > 0.0)
                    sectionDepth = env->upper().z();
                const std::vector<double> sectionDepths = linspace(0.0, sectionDepth, 25);
                json times = json::array(), along = json::array(), seabedLine = json::array();
                for (std::size_t k = 0; k < count; ++k)
                {
                    const std::size_t i = k * (plan.trajectory.size() - 1) / std::max<std::size_t>(count - 1, 1);
                    const TrajectoryPoint &tp = plan.trajectory[i];
                    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, plan.trajectory.size() - 1);
                    Eigen::Vector2d dir = plan.trajectory[b].p.head<2>() - plan.trajectory[a].p.head<2>();
                    if (dir.norm() > 0.0)
                        dir.normalize();
                    json column = json::array();
                    for (double z : sectionDepths)
                    {
                        auto vel = flowAt(flow, {tp.p.x(), tp.p.y(), z}, tp.t);
                        column.push_back(vel ? json(vel->head<2>().dot(dir)) : json(nullptr));
                    }
                    times.push_back(tp.t);
                    along.push_back(column);
                    seabedLine.push_back(finiteOrNull(env ? env->seabedDepth(tp.p.x(), tp.p.y())
                                                          : std::numeric_limits<double>::infinity()));
                }
                out["section"] = {{"t_s", times},
                                  {"depths_m", sectionDepths},
                                  {"along_track_ms", along},
                                  {"seabed_depth_m", seabedLine}};
            }
            return out;
        }

        void writeResultJson(const Plan &plan, const Scenario &scenario, const std::string &path,
                             const ResultExtras &extras)
        {
            writeFileAtomically(path, planToJson(plan, &scenario, extras).dump(2) + "\n");
            if (scenario.flow)
            {
                const std::size_t slash = path.find_last_of('/');
                const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
                writeFileAtomically(dir + "flow_samples.json", flowSamplesToJson(plan, scenario).dump() + "\n");
            }
        }

        ResultFile loadResultJson(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
                throw InputError(path + ": cannot open result file");
            std::stringstream buffer;
            buffer << in.rdbuf();
            json document;
            try
            {
                document = json::parse(buffer.str());
            }
            catch (const json::parse_error &e)
            {
                throw InputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
            }
            ResultFile result;
            try
            {
                result.plan = planFromJson(document);
                if (document.contains("origin") && !document["origin"].is_null())
                    result.origin =
                        std::make_pair(number(document["origin"], "lon"), number(document["origin"], "lat"));
                if (document.contains("scenario") && document["scenario"].is_object() &&
                    document["scenario"].contains("name") && document["scenario"]["name"].is_string())
                    result.scenarioName = document["scenario"]["name"].get<std::string>();
            }
            catch (const InputError &e)
            {
                throw InputError(path + ": " + e.what());
            }
            result.document = std::move(document);
            result.path = path;
            return result;
        }
    }  // namespace glider
}  // namespace ompl
