#include "ompl_glider/app/ScenarioSummary.hpp"

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>
#include "ompl_glider/app/Replay.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double radToDeg = boost::math::double_constants::radian;

            /** A length in m below 10 km, else in km. */
            std::string length(double metres)
            {
                if (!std::isfinite(metres))
                    return metres > 0 ? "inf" : "-inf";
                return std::abs(metres) < 1e4 ? formatNumber("%.1f m", metres)
                                              : formatNumber("%.2f km", metres / 1000.0);
            }

            std::string range(double lo, double hi)
            {
                return "[" + length(lo) + ", " + length(hi) + "]";
            }

            std::string duration(double seconds)
            {
                if (!std::isfinite(seconds))
                    return seconds > 0 ? "+inf" : "-inf";
                if (std::abs(seconds) < 3600.0)
                    return formatNumber("%.0f s", seconds);
                if (std::abs(seconds) < 172800.0)
                    return formatNumber("%.1f h", seconds / 3600.0);
                return formatNumber("%.2f d", seconds / 86400.0);
            }

            /** Compass bearing (deg, clockwise from north) of a math heading (rad, from east towards north). */
            double compass(double heading)
            {
                const double bearing = std::fmod(90.0 - heading * radToDeg, 360.0);
                return bearing < 0.0 ? bearing + 360.0 : bearing;
            }

            std::string lonLatText(double lon, double lat)
            {
                if (lon > 180.0)
                    lon -= 360.0;
                return formatNumber("%.4f", std::abs(lon)) + (lon >= 0 ? "E " : "W ") +
                       formatNumber("%.4f", std::abs(lat)) + (lat >= 0 ? "N" : "S");
            }

            std::string lonLat(const Scenario &s, const Eigen::Vector3d &p)
            {
                if (!s.geo)
                    return "";
                const Eigen::Vector2d g = s.geo->toGeographic(p.x(), p.y());
                return " = " + lonLatText(g.x(), g.y());
            }

            std::string position(const Scenario &s, const Eigen::Vector3d &p, bool anyDepth)
            {
                return "(x, y, z) = (" + formatNumber("%.1f", p.x()) + ", " + formatNumber("%.1f", p.y()) + ", " +
                       (anyDepth ? std::string("any") : formatNumber("%.1f", p.z())) + ") m" + lonLat(s, p);
            }

            std::string attitude(const Scenario &s, const Attitude &a)
            {
                std::string out = "heading " + formatNumber("%.1f", a.heading * radToDeg) + " deg (compass " +
                                  formatNumber("%.1f", compass(a.heading)) + " deg)";
                if (s.vehicle == VehicleKind::Glider)
                    out = "glide " + formatNumber("%.2f", a.glideAngle * radToDeg) + " deg, " + out + ", ballast " +
                          (a.ballast > 0.0 ? "full" : "empty");
                return out;
            }

            std::string feasibility(const Scenario &s, const Eigen::Vector3d &p, bool anyDepth)
            {
                const Environment &env = *s.environment;
                if (anyDepth)
                    return "in the water at some depth";
                const std::string why = env.whyInvalid(p);
                if (!why.empty())
                    return "INVALID: " + why;
                std::string out = "valid";
                const double clearance = env.clearance(p);
                if (std::isfinite(clearance))
                    out += ", clearance " + length(clearance);
                const double depth = env.seabedDepth(p.x(), p.y());
                if (std::isfinite(depth))
                    out += ", seabed at " + length(depth);
                return out;
            }

            std::string current(const Scenario &s, const Eigen::Vector3d &p, double t)
            {
                try
                {
                    if (s.flow->isLand(p))
                        return "land";
                    const Eigen::Vector3d v = s.flow->velocity(p, t);
                    const double speed = v.head<2>().norm();
                    std::string out = "u " + formatNumber("%.3f", v.x()) + ", v " + formatNumber("%.3f", v.y()) +
                                      ", w " + formatNumber("%.3f", v.z()) + " m/s";
                    if (speed > 0.0)
                        out += " (" + formatNumber("%.3f", speed) + " m/s towards compass " +
                               formatNumber("%.0f", compass(std::atan2(v.y(), v.x()))) + " deg)";
                    return out;
                }
                catch (const std::exception &e)
                {
                    return std::string("unavailable: ") + e.what();
                }
            }
        }  // namespace

        std::string summarizeScenario(const Scenario &s)
        {
            std::ostringstream out;
            const Environment &env = *s.environment;
            out << "scenario   " << s.name << (s.path.empty() ? "" : " (" + s.path + ")") << "\n";
            if (!s.description.empty())
                out << "           " << s.description << "\n";

            if (s.vehicle == VehicleKind::Asv)
                out << "vehicle    surface vessel at " << formatNumber("%.2f", s.asvSpeed)
                    << " m/s through the water, max heading "
                    << "change " << formatNumber("%.0f", s.maxHeadingChange * radToDeg) << " deg\n";
            else
            {
                const GliderModel model = s.gliderModel();
                out << "vehicle    glider: |glide angle| " << formatNumber("%.2f", s.glideAngleMin * radToDeg) << ".."
                    << formatNumber("%.1f", s.glideAngleMax * radToDeg) << " deg, top speed "
                    << formatNumber("%.3f", model.maxSpeed()) << " m/s (horizontal "
                    << formatNumber("%.3f", model.maxHorizontalSpeed()) << " m/s), max change "
                    << formatNumber("%.0f", s.maxGlideChange * radToDeg) << " deg glide / "
                    << formatNumber("%.0f", s.maxHeadingChange * radToDeg) << " deg heading\n";
                out << "energy     eta_pump " << formatNumber("%g", s.energy.etaPump) << ", eta_mass "
                    << formatNumber("%g", s.energy.etaMass) << " J/(kg m), eta_heading "
                    << formatNumber("%g", s.energy.etaHeading) << " J/rad, hotel "
                    << formatNumber("%g", s.energy.hotelW) << " W\n";
            }

            const FlowExtent extent = s.flow->extent();
            out << "flow       " << s.flow->typeName() << (s.flow->isTimeVarying() ? " (time-varying)" : " (steady)")
                << ", max speed " << formatNumber("%.3f", s.flow->maxSpeed()) << " m/s\n";
            out << "           extent x " << range(extent.lower.x(), extent.upper.x()) << ", y "
                << range(extent.lower.y(), extent.upper.y()) << ", z " << range(extent.lower.z(), extent.upper.z())
                << "\n";
            out << "           time window [" << duration(extent.timeBegin) << ", " << duration(extent.timeEnd)
                << "] on the scenario clock\n";
            out << "           current at the start: " << current(s, s.start.position, s.departureTime) << "\n";
            if (s.geo)
                out << "frame      local tangent plane at " << lonLatText(s.geo->lon0(), s.geo->lat0())
                    << " (GeographicLib)\n";
            out << "bounds     x " << range(env.lower().x(), env.upper().x()) << ", y "
                << range(env.lower().y(), env.upper().y()) << ", z " << range(env.lower().z(), env.upper().z());
            if (env.isDegenerate(2))
                out << " (surface)";
            else if (env.isDegenerate(1))
                out << " (xz plane)";
            out << "\n";

            const SeabedSpec &seabed = env.seabed();
            out << "seabed     ";
            if (seabed.type == SeabedType::None)
                out << "none";
            else if (seabed.type == SeabedType::Flat)
                out << "flat at " << length(seabed.depth);
            else if (seabed.type == SeabedType::Dunes)
                out << formatNumber("%g", seabed.count) << " cosine dunes, mean depth " << length(seabed.depth)
                    << ", amplitude " << length(seabed.amplitude);
            else
            {
                double shallow = INFINITY, deep = -INFINITY;
                std::size_t land = 0;
                for (double d : seabed.gridDepth)
                {
                    shallow = std::min(shallow, d);
                    deep = std::max(deep, d);
                    land += d <= 0.0;
                }
                out << "grid " << seabed.gridX.size() << " x " << seabed.gridY.size() << " nodes, depth "
                    << length(shallow) << ".." << length(deep) << ", " << land << " land nodes";
            }
            out << ", clearance " << length(env.seabedClearance()) << "\n";
            const auto count = [](std::size_t n, const char *noun)
            { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); };
            out << "obstacles  " << count(env.islands().size(), "island") << ", "
                << count(env.zones().size(), "restricted zone")
                << (env.hasLandMask() ? ", land mask from the flow" : "") << "\n";

            out << "start      " << position(s, s.start.position, false) << "\n";
            out << "           " << attitude(s, s.start.attitude) << "\n";
            out << "           " << feasibility(s, s.start.position, false) << "\n";
            out << "goal       " << position(s, s.goal.position, s.goal.anyDepth) << ", tolerance "
                << length(s.goal.tolerance) << "\n";
            if (s.goal.attitude)
                out << "           " << attitude(s, *s.goal.attitude) << "\n";
            out << "           " << feasibility(s, s.goal.position, s.goal.anyDepth) << "\n";
            if (s.goal.arriveBy)
                out << "           arrive by t = " << formatNumber("%.0f s", *s.goal.arriveBy)
                    << formatNumber(" (%.2f h)", *s.goal.arriveBy / 3600.0)
                    << ": goal.arrive_by_s, the least-energy plan arriving in time\n";
            const Eigen::Vector2d leg = (s.goal.position - s.start.position).head<2>();
            out << "           " << length(leg.norm()) << " from the start towards compass "
                << formatNumber("%.1f", compass(std::atan2(leg.y(), leg.x()))) << " deg\n";

            out << "departure  ";
            if (!s.departureIso.empty())
                out << s.departureIso << " ";
            out << "(t = " << duration(s.departureTime) << ")";
            if (s.departureWindow)
                out << ", window [" << duration(s.departureWindow->first) << ", " << duration(s.departureWindow->second)
                    << "]";
            out << "\n";
            const Mission mission = makeMission(s);
            out << "objective  " << toString(mission.objective) << "\n";
            out << "planner    " << s.planner.name;
            if (!s.keyLines.count("planner.name"))
                out << " (no planner.name: the default for this vehicle and objective)";
            out << ", time limit " << formatNumber("%g", s.planner.timeLimit) << " s, seed " << s.planner.seed;
            for (const auto &[key, value] : s.planner.params)
                out << ", " << key << "=" << value;
            out << "\n";
            // Time-optimal planners size their graph or lattice from the scenario when their params are left out.
            out << describeTimeOptimalDefaults(mission);
            if (!s.benchmark.planners.empty())
            {
                out << "benchmark  ";
                for (std::size_t i = 0; i < s.benchmark.planners.size(); ++i)
                    out << (i ? ", " : "") << s.benchmark.planners[i];
                out << "; " << s.benchmark.runs << " runs of " << formatNumber("%g", s.benchmark.timeLimit)
                    << " s, memory limit " << formatNumber("%g", s.benchmark.memoryLimitMb) << " MB\n";
            }
            for (const auto &w : s.warnings)
                out << "warning    " << w << "\n";
            return out.str();
        }
    }  // namespace glider
}  // namespace ompl
