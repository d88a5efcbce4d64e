#include "ompl_glider/io/Exporters.hpp"
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include "ompl_glider/flow/GeoFrame.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using nlohmann::json;

            constexpr double degPerRad = 180.0 / M_PI;

            std::string fixed(double value, int decimals)
            {
                std::ostringstream os;
                os << std::fixed << std::setprecision(decimals) << value;
                return os.str();
            }

            std::string general(double value)
            {
                std::ostringstream os;
                os << std::setprecision(12) << value;
                return os.str();
            }

            // Compass heading (clockwise from true north) of a heading measured from east towards north.
            double trueHeadingDeg(double headingRad)
            {
                double deg = std::fmod(90.0 - headingRad * degPerRad, 360.0);
                if (deg < 0.0)
                    deg += 360.0;
                return deg;
            }

            std::string name(const ResultFile &result)
            {
                return result.path.empty() ? std::string("result") : result.path;
            }

            GeoFrame requireFrame(const ResultFile &result, const std::string &format)
            {
                if (!result.origin)
                    throw InputError(name(result) + ": " + format +
                                     " needs a geographic result (an 'origin'); this plan is in local metres "
                                     "only -- give the scenario an origin, or export csv");
                return GeoFrame(result.origin->first, result.origin->second);
            }

            Eigen::Vector2d lonLat(const GeoFrame &frame, const Eigen::Vector3d &p)
            {
                Eigen::Vector2d ll = frame.toGeographic(p.x(), p.y());
                ll.x() = std::remainder(ll.x(), 360.0);
                return ll;
            }

            // The optional per-waypoint cumulative energy and per-segment pitch the writer records when it knows the
            // vehicle model.
            std::optional<double> documentNumber(const ResultFile &result, const char *list, std::size_t i,
                                                 const char *key)
            {
                const json &doc = result.document;
                if (!doc.contains(list) || !doc[list].is_array() || i >= doc[list].size())
                    return std::nullopt;
                const json &item = doc[list][i];
                if (!item.is_object() || !item.contains(key) || !item[key].is_number())
                    return std::nullopt;
                return item[key].get<double>();
            }

            std::vector<Eigen::Vector3d> trackPoints(const Plan &plan)
            {
                std::vector<Eigen::Vector3d> points;
                if (plan.trajectory.size() >= 2)
                    for (const TrajectoryPoint &tp : plan.trajectory)
                        points.push_back(tp.p);
                else
                    for (const PlanWaypoint &w : plan.waypoints)
                        points.push_back(w.state.position);
                return points;
            }

            // RFC 7946 section 3.1.9: a line crossing the antimeridian is cut there into a MultiLineString.
            std::vector<json> splitAtAntimeridian(const std::vector<Eigen::Vector2d> &lonlat)
            {
                std::vector<json> parts(1, json::array());
                for (std::size_t i = 0; i < lonlat.size(); ++i)
                {
                    if (i > 0 && std::abs(lonlat[i].x() - lonlat[i - 1].x()) > 180.0)
                    {
                        const Eigen::Vector2d a = lonlat[i - 1];
                        Eigen::Vector2d b = lonlat[i];
                        const double edge = a.x() > 0.0 ? 180.0 : -180.0;
                        b.x() += a.x() > 0.0 ? 360.0 : -360.0;
                        const double s = (edge - a.x()) / (b.x() - a.x());
                        const double lat = a.y() + s * (b.y() - a.y());
                        parts.back().push_back({edge, lat});
                        parts.push_back(json::array({json::array({-edge, lat})}));
                    }
                    parts.back().push_back({lonlat[i].x(), lonlat[i].y()});
                }
                return parts;
            }

            std::string xmlEscape(const std::string &text)
            {
                std::string out;
                for (char c : text)
                {
                    switch (c)
                    {
                        case '&':
                            out += "&amp;";
                            break;
                        case '<':
                            out += "&lt;";
                            break;
                        case '>':
                            out += "&gt;";
                            break;
                        case '"':
                            out += "&quot;";
                            break;
                        default:
                            out += c;
                    }
                }
                return out;
            }

            std::string title(const ResultFile &result)
            {
                return result.scenarioName.empty() ? std::string("ompl_glider plan") : result.scenarioName;
            }

            // The yo a Slocum flies on one leg: the leg's own half cycle from the plan, and the opposite half cycle
            // from the nearest segment of the other kind (a stock yo always needs both).
            struct YoSettings
            {
                double diveDepth, climbDepth, divePitch, climbPitch;
                bool operator<(const YoSettings &o) const
                {
                    return std::tie(diveDepth, climbDepth, divePitch, climbPitch) <
                           std::tie(o.diveDepth, o.climbDepth, o.divePitch, o.climbPitch);
                }
            };

            double rounded(double value, double step)
            {
                return std::round(value / step) * step;
            }

            YoSettings yoForLeg(const ResultFile &result, std::size_t leg, bool &pitchFromModel)
            {
                const Plan &plan = result.plan;
                auto dives = [&](std::size_t i) { return plan.segments[i].trim.glideAngle < 0.0; };
                auto pitch = [&](std::size_t i)
                {
                    const auto recorded = documentNumber(result, "segments", i, "pitch_rad");
                    pitchFromModel = pitchFromModel && recorded.has_value();
                    return recorded ? *recorded : plan.segments[i].trim.glideAngle;
                };
                const bool dive = dives(leg);
                // Nearest segment of the other kind: the next one first for a dive (the climb that follows), the
                // previous one first for a climb (the dive that led into it).
                std::optional<std::size_t> partner;
                const long n = static_cast<long>(plan.segments.size()), at = static_cast<long>(leg);
                for (long d = 1; d < n && !partner; ++d)
                    for (long candidate : {dive ? at + d : at - d, dive ? at - d : at + d})
                        if (!partner && candidate >= 0 && candidate < n && dives(candidate) != dive)
                            partner = static_cast<std::size_t>(candidate);
                const PlanSegment &s = plan.segments[leg];
                YoSettings yo{};
                const double own = pitch(leg);
                const double other = partner ? pitch(*partner) : -own;
                const double otherDepth = partner ? plan.segments[*partner].to.z() : s.from.z();
                yo.diveDepth = dive ? s.to.z() : otherDepth;
                yo.climbDepth = dive ? otherDepth : s.to.z();
                yo.divePitch = dive ? own : other;
                yo.climbPitch = dive ? other : own;
                yo.diveDepth = rounded(std::max(yo.diveDepth, 0.0), 0.1);
                yo.climbDepth = rounded(std::max(yo.climbDepth, 0.0), 0.1);
                yo.divePitch = rounded(yo.divePitch, 1e-4);
                yo.climbPitch = rounded(yo.climbPitch, 1e-4);
                return yo;
            }

            std::string twoDigits(int number)
            {
                std::ostringstream os;
                os << std::setw(2) << std::setfill('0') << number;
                return os.str();
            }

            std::string bArg(const std::string &key, const std::string &value, const std::string &comment)
            {
                std::ostringstream os;
                os << "    b_arg: " << std::left << std::setw(30) << key << std::right << std::setw(10) << value;
                if (!comment.empty())
                    os << "    # " << comment;
                os << '\n';
                return os.str();
            }
        }  // namespace

        std::vector<std::string> exportFormats()
        {
            return {"geojson", "kml", "csv", "slocum"};
        }

        std::string formatDegreesMinutes(double degrees, int minuteDecimals)
        {
            if (!std::isfinite(degrees))
                throw InputError("coordinate is not finite");
            // Round once, in integer units of the last minute decimal, so that 59.99996' carries into the degrees
            // instead of printing as 60.0000'.
            const long long scale = static_cast<long long>(std::llround(std::pow(10.0, minuteDecimals)));
            const long long units = std::llround(std::abs(degrees) * 60.0 * scale);
            const long long wholeDegrees = units / (60 * scale);
            const long long minuteUnits = units % (60 * scale);
            std::ostringstream os;
            if (units != 0 && degrees < 0.0)
                os << '-';
            os << wholeDegrees * 100 + minuteUnits / scale;
            if (minuteDecimals > 0)
                os << '.' << std::setw(minuteDecimals) << std::setfill('0') << minuteUnits % scale;
            return os.str();
        }

        nlohmann::json toGeoJson(const ResultFile &result)
        {
            const GeoFrame frame = requireFrame(result, "GeoJSON");
            const Plan &plan = result.plan;
            json features = json::array();

            std::vector<Eigen::Vector2d> track;
            for (const Eigen::Vector3d &p : trackPoints(plan))
                track.push_back(lonLat(frame, p));
            if (track.size() >= 2)
            {
                const std::vector<json> parts = splitAtAntimeridian(track);
                json geometry = parts.size() == 1 ? json{{"type", "LineString"}, {"coordinates", parts[0]}}
                                                  : json{{"type", "MultiLineString"}, {"coordinates", parts}};
                json times = json::array(), depths = json::array();
                for (const TrajectoryPoint &tp : plan.trajectory)
                {
                    times.push_back(tp.t);
                    depths.push_back(tp.p.z());
                }
                features.push_back({{"type", "Feature"},
                                    {"geometry", geometry},
                                    {"properties",
                                     {{"kind", "trajectory"},
                                      {"name", title(result)},
                                      {"planner", plan.planner},
                                      {"objective", plan.objective},
                                      {"vehicle", plan.vehicle},
                                      {"solved", plan.solved},
                                      {"energy_J", plan.energy.total()},
                                      {"duration_s", plan.duration()},
                                      {"departure_time_s", plan.departureTime},
                                      {"distance_m", plan.length()},
                                      {"inversions", plan.inversions()},
                                      {"trajectory_times_s", times},
                                      {"trajectory_depths_m", depths}}}});
            }

            for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
            {
                const PlanWaypoint &w = plan.waypoints[i];
                const Eigen::Vector2d ll = lonLat(frame, w.state.position);
                json props = {{"kind", "waypoint"},
                              {"index", i},
                              {"t_s", w.t},
                              {"elapsed_s", w.t - plan.departureTime},
                              {"depth_m", w.state.position.z()},
                              {"heading_true_deg", trueHeadingDeg(w.state.attitude.heading)}};
                if (plan.vehicle != "asv")
                {
                    props["glide_angle_deg"] = w.state.attitude.glideAngle * degPerRad;
                    props["ballast_kg"] = w.state.attitude.ballast;
                }
                if (auto energy = documentNumber(result, "waypoints", i, "energy_J"))
                    props["energy_J"] = *energy;
                if (i < plan.segments.size())
                {
                    const PlanSegment &s = plan.segments[i];
                    props["trim_duration_s"] = s.duration;
                    props["trim_heading_true_deg"] = trueHeadingDeg(s.trim.heading);
                    if (plan.vehicle != "asv")
                    {
                        props["trim_glide_angle_deg"] = s.trim.glideAngle * degPerRad;
                        props["trim_ballast_kg"] = s.trim.ballast;
                    }
                }
                features.push_back({{"type", "Feature"},
                                    {"geometry", {{"type", "Point"}, {"coordinates", {ll.x(), ll.y()}}}},
                                    {"properties", props}});
            }
            return {{"type", "FeatureCollection"}, {"features", features}};
        }

        std::string toKml(const ResultFile &result)
        {
            const GeoFrame frame = requireFrame(result, "KML");
            const Plan &plan = result.plan;
            std::ostringstream os;
            os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               << "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
               << "  <name>" << xmlEscape(title(result)) << "</name>\n"
               << "  <Style id=\"track\"><LineStyle><color>ff1f77f4</color><width>3</width></LineStyle></Style>\n"
               << "  <Style id=\"waypoint\"><IconStyle><scale>0.7</scale><Icon><href>"
               << "http://maps.google.com/mapfiles/kml/shapes/placemark_circle.png</href></Icon></IconStyle>"
               << "</Style>\n";
            os << "  <Placemark>\n    <name>" << xmlEscape(plan.planner) << " trajectory</name>\n"
               << "    <description>" << xmlEscape(plan.objective) << "-optimal " << plan.vehicle
               << " plan: " << fixed(plan.energy.total(), 1) << " J, " << fixed(plan.duration() / 3600.0, 2) << " h, "
               << fixed(plan.length() / 1000.0, 2) << " km, " << plan.inversions()
               << " inversions. Depth is not drawn: the track is its surface projection.</description>\n"
               << "    <styleUrl>#track</styleUrl>\n    <LineString>\n      <tessellate>1</tessellate>\n"
               << "      <coordinates>\n";
            for (const Eigen::Vector3d &p : trackPoints(plan))
            {
                const Eigen::Vector2d ll = lonLat(frame, p);
                os << "        " << fixed(ll.x(), 8) << ',' << fixed(ll.y(), 8) << ",0\n";
            }
            os << "      </coordinates>\n    </LineString>\n  </Placemark>\n  <Folder>\n    <name>Waypoints</name>\n";
            for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
            {
                const PlanWaypoint &w = plan.waypoints[i];
                const Eigen::Vector2d ll = lonLat(frame, w.state.position);
                auto data = [&](const std::string &key, const std::string &value)
                { os << "        <Data name=\"" << key << "\"><value>" << xmlEscape(value) << "</value></Data>\n"; };
                os << "    <Placemark>\n      <name>WP " << i << "</name>\n      <styleUrl>#waypoint</styleUrl>\n"
                   << "      <ExtendedData>\n";
                data("t_s", general(w.t));
                data("elapsed_h", fixed((w.t - plan.departureTime) / 3600.0, 3));
                data("depth_m", fixed(w.state.position.z(), 1));
                data("heading_true_deg", fixed(trueHeadingDeg(w.state.attitude.heading), 1));
                if (plan.vehicle != "asv")
                {
                    data("glide_angle_deg", fixed(w.state.attitude.glideAngle * degPerRad, 2));
                    data("ballast_kg", general(w.state.attitude.ballast));
                }
                if (auto energy = documentNumber(result, "waypoints", i, "energy_J"))
                    data("energy_J", fixed(*energy, 2));
                os << "      </ExtendedData>\n      <Point><coordinates>" << fixed(ll.x(), 8) << ',' << fixed(ll.y(), 8)
                   << ",0</coordinates></Point>\n    </Placemark>\n";
            }
            os << "  </Folder>\n</Document>\n</kml>\n";
            return os.str();
        }

        std::map<std::string, std::string> toCsv(const ResultFile &result)
        {
            const Plan &plan = result.plan;
            std::optional<GeoFrame> frame;
            if (result.origin)
                frame.emplace(result.origin->first, result.origin->second);
            const bool asv = plan.vehicle == "asv";
            auto lonLatColumns = [&](const Eigen::Vector3d &p)
            {
                if (!frame)
                    return std::string();
                const Eigen::Vector2d ll = lonLat(*frame, p);
                return "," + fixed(ll.x(), 9) + "," + fixed(ll.y(), 9);
            };
            const std::string lonLatHeader = frame ? ",lon_deg,lat_deg" : "";

            std::ostringstream trajectory;
            trajectory << "t_s,x_m,y_m,z_m" << lonLatHeader << '\n';
            for (const TrajectoryPoint &tp : plan.trajectory)
                trajectory << general(tp.t) << ',' << general(tp.p.x()) << ',' << general(tp.p.y()) << ','
                           << general(tp.p.z()) << lonLatColumns(tp.p) << '\n';

            std::ostringstream waypoints;
            waypoints << "index,t_s,x_m,y_m,z_m" << (asv ? "" : ",glide_angle_deg") << ",heading_true_deg"
                      << (asv ? "" : ",ballast_kg") << lonLatHeader << '\n';
            for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
            {
                const PlanWaypoint &w = plan.waypoints[i];
                waypoints << i << ',' << general(w.t) << ',' << general(w.state.position.x()) << ','
                          << general(w.state.position.y()) << ',' << general(w.state.position.z());
                if (!asv)
                    waypoints << ',' << general(w.state.attitude.glideAngle * degPerRad);
                waypoints << ',' << general(trueHeadingDeg(w.state.attitude.heading));
                if (!asv)
                    waypoints << ',' << general(w.state.attitude.ballast);
                waypoints << lonLatColumns(w.state.position) << '\n';
            }

            std::ostringstream segments;
            segments << "index,start_time_s,duration_s,from_x_m,from_y_m,from_z_m,to_x_m,to_y_m,to_z_m"
                     << (asv ? "" : ",glide_angle_deg") << ",heading_true_deg" << (asv ? "" : ",ballast_kg") << '\n';
            for (std::size_t i = 0; i < plan.segments.size(); ++i)
            {
                const PlanSegment &s = plan.segments[i];
                segments << i << ',' << general(s.startTime) << ',' << general(s.duration);
                for (const Eigen::Vector3d *p : {&s.from, &s.to})
                    segments << ',' << general(p->x()) << ',' << general(p->y()) << ',' << general(p->z());
                if (!asv)
                    segments << ',' << general(s.trim.glideAngle * degPerRad);
                segments << ',' << general(trueHeadingDeg(s.trim.heading));
                if (!asv)
                    segments << ',' << general(s.trim.ballast);
                segments << '\n';
            }
            return {{"trajectory.csv", trajectory.str()},
                    {"waypoints.csv", waypoints.str()},
                    {"segments.csv", segments.str()}};
        }

        std::map<std::string, std::string> toSlocum(const ResultFile &result, const ExportOptions &options)
        {
            const GeoFrame frame = requireFrame(result, "Slocum export");
            const Plan &plan = result.plan;
            if (plan.vehicle == "asv")
                throw InputError(name(result) + ": Slocum mission files are for gliders; this is an ASV plan");
            if (plan.waypoints.size() < 2 || plan.segments.size() + 1 != plan.waypoints.size())
                throw InputError(name(result) +
                                 ": Slocum export needs a plan with at least two waypoints and one "
                                 "segment between each pair");
            if (options.slocumWaypointsPerFile < 1)
                throw InputError("--waypoints-per-file: must be at least 1");
            const int perFile = options.slocumWaypointsPerFile;
            const std::size_t targets = plan.waypoints.size() - 1;  // the start is where the glider already is
            const std::size_t gotoFiles = (targets + perFile - 1) / perFile;

            // One yo file per distinct leg setting, so that legs flown alike share a file.
            std::map<YoSettings, int> yoNumbers;
            std::vector<int> legYo(plan.segments.size());
            std::map<int, std::vector<std::size_t>> yoLegs;
            bool pitchFromModel = true;
            for (std::size_t leg = 0; leg < plan.segments.size(); ++leg)
            {
                const YoSettings yo = yoForLeg(result, leg, pitchFromModel);
                auto it = yoNumbers.find(yo);
                if (it == yoNumbers.end())
                    it = yoNumbers.emplace(yo, options.slocumFirstNumber + static_cast<int>(yoNumbers.size())).first;
                legYo[leg] = it->second;
                yoLegs[it->second].push_back(leg);
            }
            const int lastNumber =
                options.slocumFirstNumber + static_cast<int>(std::max(gotoFiles, yoNumbers.size())) - 1;
            if (options.slocumFirstNumber < 0 || lastNumber > 99)
                throw InputError(name(result) + ": Slocum export needs file numbers " +
                                 std::to_string(options.slocumFirstNumber) + ".." + std::to_string(lastNumber) +
                                 ", beyond 99; raise --waypoints-per-file or lower --first-number");

            std::map<std::string, std::string> files;
            const std::string header = "# written by ompl_glider " OMPL_GLIDER_VERSION " from " + name(result) + "\n";
            for (std::size_t f = 0; f < gotoFiles; ++f)
            {
                const std::size_t first = 1 + f * perFile, last = std::min(targets, first + perFile - 1);
                const std::string fileName = "goto_l" + twoDigits(options.slocumFirstNumber + int(f)) + ".ma";
                std::ostringstream os;
                os << "behavior_name=goto_list\n# " << fileName << ": plan waypoints " << first << "-" << last << " of "
                   << targets << " (file " << f + 1 << " of " << gotoFiles << ")\n"
                   << header << "# " << title(result) << ", " << plan.planner << ", " << plan.objective
                   << "-optimal, origin lon " << fixed(result.origin->first, 6) << " lat "
                   << fixed(result.origin->second, 6) << "\n<start:b_arg>\n"
                   << bArg("num_legs_to_run(nodim)", "-2", "traverse the list once")
                   << bArg("start_when(enum)", "0", "BAW_IMMEDIATELY")
                   << bArg("list_stop_when(enum)", "7", "BAW_WHEN_WPT_DIST")
                   << bArg("list_when_wpt_dist(m)", fixed(options.slocumWaypointDistanceM, 1), "waypoint reached")
                   << bArg("initial_wpt(enum)", "0", "first in this list")
                   << bArg("num_waypoints(nodim)", std::to_string(last - first + 1), "")
                   << "<end:b_arg>\n<start:waypoints>\n#      LON           LAT\n";
                for (std::size_t i = first; i <= last; ++i)
                {
                    const PlanWaypoint &w = plan.waypoints[i];
                    const Eigen::Vector2d ll = lonLat(frame, w.state.position);
                    os << "# wp " << i << ": +" << fixed((w.t - plan.departureTime) / 3600.0, 2) << " h, depth "
                       << fixed(w.state.position.z(), 1) << " m, leg flown with yo" << twoDigits(legYo[i - 1])
                       << ".ma\n"
                       << std::setw(14) << formatDegreesMinutes(ll.x(), options.slocumMinuteDecimals) << "  "
                       << std::setw(13) << formatDegreesMinutes(ll.y(), options.slocumMinuteDecimals) << '\n';
                }
                os << "<end:waypoints>\n";
                files[fileName] = os.str();
            }

            for (const auto &[yo, number] : yoNumbers)
            {
                const std::string fileName = "yo" + twoDigits(number) + ".ma";
                std::ostringstream legs;
                for (std::size_t leg : yoLegs[number])
                    legs << (legs.tellp() > 0 ? ", " : "") << leg + 1;
                std::ostringstream os;
                os << "behavior_name=yo\n# " << fileName << ": legs " << legs.str()
                   << " (leg k ends at plan waypoint k)\n"
                   << header
                   << (pitchFromModel ? "# pitch = glide angle + angle of attack of the plan's glider model\n"
                                      : "# pitch = the plan's glide angle (the result records no angle of "
                                        "attack; add it before flying)\n")
                   << "# a stock yo holds one dive and one climb setting; the plan's per-segment trims, inversion "
                      "points and durations are not followed exactly (docs/exports.md)\n<start:b_arg>\n"
                   << bArg("start_when(enum)", "2", "BAW_PITCH_IDLE")
                   << bArg("num_half_cycles_to_do(nodim)", "-1", "until the next yo is loaded")
                   << bArg("d_target_depth(m)", fixed(yo.diveDepth, 1), "planned inversion depth")
                   << bArg("d_target_altitude(m)", fixed(options.slocumDiveAltitudeM, 1), "altimeter inflection")
                   << bArg("d_use_pitch(enum)", "3", "servo on pitch (rad)")
                   << bArg("d_pitch_value(X)", fixed(yo.divePitch, 4), fixed(yo.divePitch * degPerRad, 2) + " deg")
                   << bArg("c_target_depth(m)", fixed(yo.climbDepth, 1), "planned climb end depth")
                   << bArg("c_target_altitude(m)", "-1", "not used on the climb")
                   << bArg("c_use_pitch(enum)", "3", "servo on pitch (rad)")
                   << bArg("c_pitch_value(X)", fixed(yo.climbPitch, 4), fixed(yo.climbPitch * degPerRad, 2) + " deg")
                   << bArg("end_action(enum)", "2", "resume") << "<end:b_arg>\n";
                files[fileName] = os.str();
            }
            return files;
        }

        std::vector<std::string> exportResult(const ResultFile &result, const std::string &format,
                                              const std::string &dir, const ExportOptions &options)
        {
            std::map<std::string, std::string> files;
            if (format == "geojson")
                files["plan.geojson"] = toGeoJson(result).dump() + "\n";
            else if (format == "kml")
                files["plan.kml"] = toKml(result);
            else if (format == "csv")
                files = toCsv(result);
            else if (format == "slocum")
                files = toSlocum(result, options);
            else
                throw InputError("--format: unknown format '" + format + "' (expected geojson, kml, csv or slocum)");
            std::vector<std::string> written;
            const std::string base = dir.empty() ? std::string(".") : dir;
            for (const auto &[fileName, contents] : files)
            {
                const std::string path = base + "/" + (format == "slocum" ? "slocum/" : "") + fileName;
                writeFileAtomically(path, contents);
                written.push_back(path);
            }
            return written;
        }
    }  // namespace glider
}  // namespace ompl
