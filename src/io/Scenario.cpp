// The scenario loader. Keys are read through YamlValue so that every problem is one line naming the file, the line
// and the key; the built objects (flow, environment, models) are then cross-checked (start and goal in the water,
// inside the flow's extent, departure inside its time window) before the scenario is handed to a planner.
#include "ompl_glider/io/Scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include "ScenarioReader.hpp"
#include "YamlReader.hpp"
#include "ompl_glider/env/Bathymetry.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/model/VehiclePreset.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"

namespace ompl
{
    namespace glider
    {
        namespace scenario_io
        {
            std::string point(const Eigen::Vector3d &p)
            {
                return "(" + formatSignificant(p.x(), 8) + ", " + formatSignificant(p.y(), 8) + ", " +
                       formatSignificant(p.z(), 8) + ")";
            }

            [[noreturn]] void rethrowAt(const std::exception &e, const YamlValue &block)
            {
                static const std::regex keyed("key '([^']*)': (.*)");
                std::smatch m;
                const std::string what = e.what();
                if (std::regex_match(what, m, keyed))
                {
                    if (auto child = block.get(m[1].str()))
                        child->fail(m[2].str());
                    block.at(m[1].str()).fail(m[2].str());
                }
                block.fail(what);
            }

            std::string resolvePath(const std::string &baseDir, const std::string &path)
            {
                const std::filesystem::path p(path);
                if (p.is_absolute() || baseDir.empty())
                    return p.lexically_normal().string();
                return (std::filesystem::path(baseDir) / p).lexically_normal().string();
            }

            Eigen::Vector2d readPoint2(const YamlValue &v, const std::optional<GeoFrame> &frame)
            {
                if (v.isMap())
                {
                    v.allowOnly({"lon", "lat"});
                    if (!frame)
                        v.fail("lon/lat needs a geographic scenario (set 'origin', or give the start as lon, lat)");
                    const double lon = v.require("lon").number(), lat = v.require("lat").number();
                    if (lat < -90.0 || lat > 90.0)
                        v.require("lat").fail("latitude must be in [-90, 90] deg, got " + formatSignificant(lat, 8));
                    if (lon < -180.0 || lon > 360.0)
                        v.require("lon").fail("longitude must be in [-180, 360] deg, got " + formatSignificant(lon, 8));
                    return frame->toLocal(lon, lat);
                }
                const auto xy = v.numbers(2);
                return Eigen::Vector2d(xy[0], xy[1]);
            }

            /** x, y or lon, lat of a start/goal block (both forms at once is an error). */
            Eigen::Vector2d readHorizontal(const YamlValue &v, const std::optional<GeoFrame> &frame)
            {
                const bool local = v.has("x") || v.has("y");
                const bool geographic = v.has("lon") || v.has("lat");
                if (local && geographic)
                    v.fail("give either x, y (m) or lon, lat (deg), not both");
                if (geographic)
                {
                    if (!frame)
                        v.fail("lon/lat needs a geographic scenario (set 'origin')");
                    const auto lon = v.require("lon"), lat = v.require("lat");
                    const double lonDeg = lon.number(), latDeg = lat.number();
                    if (latDeg < -90.0 || latDeg > 90.0)
                        lat.fail("latitude must be in [-90, 90] deg, got " + formatSignificant(latDeg, 8));
                    if (lonDeg < -180.0 || lonDeg > 360.0)
                        lon.fail("longitude must be in [-180, 360] deg, got " + formatSignificant(lonDeg, 8));
                    return frame->toLocal(lonDeg, latDeg);
                }
                return Eigen::Vector2d(v.require("x").number(), v.require("y").number());
            }

            void Reader::vehicle(const YamlValue &root)
            {
                {
                    const GliderModel defaults(s.gliderParams);
                    s.glideAngleMin = defaults.glideAngleMin();
                    s.glideAngleMax = defaults.glideAngleMax();
                }
                auto block = root.get("vehicle");
                if (!block)
                    return;
                block->allowOnly({"type", "preset", "speed_mps", "params", "energy", "glide_angle_deg",
                                  "max_glide_change_deg", "max_heading_change_deg"});
                if (auto type = block->get("type"))
                    s.vehicle = *parseVehicleKind(type->oneOf({"glider", "asv"}));
                const bool asv = s.vehicle == VehicleKind::Asv;
                if (auto speed = block->get("speed_mps"))
                {
                    if (!asv)
                        speed->fail("applies to an asv only (a glider's speed follows from its trim)");
                    s.asvSpeed = speed->positive();
                }
                for (const char *gliderOnly : {"preset", "params", "glide_angle_deg", "max_glide_change_deg"})
                    if (asv && block->has(gliderOnly))
                        block->get(gliderOnly)->fail("applies to a glider only");
                // A preset fixes the model and the envelope the real vehicle flies; its energy coefficients may be
                // overridden (a sensor suite changes the hotel load), its hydrodynamics may not.
                std::optional<GliderModel> presetModel;
                if (auto preset = block->get("preset"))
                {
                    const auto known = vehiclePresetFromName(preset->text());
                    if (!known)
                    {
                        std::string names;
                        for (const std::string &n : vehiclePresetNames())
                            names += (names.empty() ? "" : ", ") + n;
                        preset->fail("unknown vehicle preset '" + preset->text() + "' (expected one of: " + names +
                                     ")");
                    }
                    s.vehiclePreset = *known;
                    const VehicleSpec &spec = vehicleSpec(s.vehiclePreset);
                    s.gliderParams = spec.params;
                    s.energy = spec.energy;
                    presetModel = presetGliderModel(spec);
                    if (auto params = block->get("params"))
                        params->fail("the preset '" + spec.name +
                                     "' fixes the glider parameters; give a preset or params, not both");
                }
                if (auto params = block->get("params"))
                {
                    GliderParams &p = s.gliderParams;
                    const std::vector<std::pair<const char *, double *>> fields{
                        {"g", &p.g},   {"J2", &p.J2},   {"m", &p.m},     {"mBar", &p.mBar}, {"mbMax", &p.mbMax},
                        {"mh", &p.mh}, {"mf1", &p.mf1}, {"mf3", &p.mf3}, {"zp", &p.zp},     {"KD0", &p.KD0},
                        {"KD", &p.KD}, {"KL0", &p.KL0}, {"KL", &p.KL},   {"KM0", &p.KM0},   {"KM", &p.KM}};
                    params->allowOnly({"g", "J2", "m", "mBar", "mbMax", "mh", "mf1", "mf3", "zp", "KD0", "KD", "KL0",
                                       "KL", "KM0", "KM"});
                    for (const auto &f : fields)
                        if (auto v = params->get(f.first))
                            *f.second = v->number();
                    try
                    {
                        GliderModel check(p);
                    }
                    catch (const std::invalid_argument &e)
                    {
                        std::string what = e.what();
                        params->fail(what.substr(what.find(':') + 2));
                    }
                }
                if (auto energy = block->get("energy"))
                {
                    energy->allowOnly({"eta_pump", "eta_mass", "eta_heading", "hotel_w"});
                    const std::vector<std::pair<const char *, double *>> fields{{"eta_pump", &s.energy.etaPump},
                                                                                {"eta_mass", &s.energy.etaMass},
                                                                                {"eta_heading", &s.energy.etaHeading},
                                                                                {"hotel_w", &s.energy.hotelW}};
                    for (const auto &f : fields)
                        if (auto v = energy->get(f.first))
                            *f.second = v->nonNegative();
                }
                GliderModel model = presetModel ? *presetModel : GliderModel(s.gliderParams);
                s.glideAngleMin = model.glideAngleMin();
                s.glideAngleMax = model.glideAngleMax();
                if (auto limits = block->get("glide_angle_deg"))
                {
                    const auto range = limits->range();
                    // A preset's envelope bounds what may be asked; without one, the physical range of eq. 4.7.
                    const double lowest = presetModel ? s.glideAngleMin : model.minGlideAngle();
                    const double highest = presetModel ? s.glideAngleMax : 90.0 * degToRad;
                    if (!(range.first * degToRad >= lowest && range.second * degToRad <= highest &&
                          range.first <= range.second))
                        limits->fail("need " + formatSignificant(lowest / degToRad, 8) +
                                     (presetModel ? " <= min <= max <= " + formatSignificant(highest / degToRad, 8) +
                                                        " deg (the flyable envelope of the preset '" +
                                                        vehicleSpec(s.vehiclePreset).name + "')"
                                                  : " (eq. 4.7 minimum) <= min <= max <= 90 deg") +
                                     ", got [" + formatSignificant(range.first, 8) + ", " +
                                     formatSignificant(range.second, 8) + "]");
                    model.setGlideAngleLimits(range.first * degToRad, range.second * degToRad);
                    s.glideAngleMin = model.glideAngleMin();
                    s.glideAngleMax = model.glideAngleMax();
                }
                for (auto [key, target] : {std::make_pair("max_glide_change_deg", &s.maxGlideChange),
                                           std::make_pair("max_heading_change_deg", &s.maxHeadingChange)})
                    if (auto v = block->get(key))
                    {
                        const double deg = v->positive();
                        if (deg > 180.0)
                            v->fail("must be at most 180 deg, got " + formatSignificant(deg, 8));
                        *target = deg * degToRad;
                    }
            }

            void Reader::frame(const YamlValue &root)
            {
                auto makeFrame = [&](const YamlValue &at, double lon, double lat)
                {
                    if (lat < -90.0 || lat > 90.0 || lon < -180.0 || lon > 360.0)
                        at.fail("(lon, lat) = (" + formatSignificant(lon, 8) + ", " + formatSignificant(lat, 8) +
                                ") deg is not on the globe");
                    s.geo.emplace(lon, lat);
                };
                if (auto origin = root.get("origin"))
                {
                    origin->allowOnly({"lon", "lat"});
                    makeFrame(*origin, origin->require("lon").number(), origin->require("lat").number());
                    return;
                }
                if (startBlock && startBlock->isMap() && (startBlock->has("lon") || startBlock->has("lat")))
                {
                    if (startBlock->has("x") || startBlock->has("y"))
                        startBlock->fail("give either x, y (m) or lon, lat (deg), not both");
                    makeFrame(*startBlock, startBlock->require("lon").number(), startBlock->require("lat").number());
                    return;
                }
                auto flow = root.get("flow");
                if (flow && flow->isMap() && flow->has("type") && flow->require("type").text() == "netcdf")
                {
                    const auto [key, path] = flowFile(*flow);
                    try
                    {
                        const auto center = netcdfFlowCenter(path);
                        s.geo.emplace(center.first, center.second);
                    }
                    catch (const std::exception &e)
                    {
                        key.fail(e.what());
                    }
                }
            }

            void Reader::bounds(const YamlValue &root)
            {
                const auto block = root.require("bounds");
                block.allowOnly({"x", "y", "z", "lon", "lat"});
                Eigen::Vector3d lower, upper;
                const bool geographic = block.has("lon") || block.has("lat");
                if (geographic && (block.has("x") || block.has("y")))
                    block.fail("give either x, y (m) or lon, lat (deg), not both");
                if (geographic)
                {
                    if (!s.geo)
                        block.fail("lon/lat needs a geographic scenario (set 'origin')");
                    const auto lon = block.require("lon").range(), lat = block.require("lat").range();
                    if (lat.first < -90.0 || lat.second > 90.0)
                        block.require("lat").fail("latitudes must be in [-90, 90] deg");
                    // The smallest local box holding the lon/lat rectangle; parallels curve on the tangent plane,
                    // so the edges are sampled, not only the corners.
                    lower.head<2>().setConstant(std::numeric_limits<double>::infinity());
                    upper.head<2>().setConstant(-std::numeric_limits<double>::infinity());
                    constexpr int samples = 64;
                    for (int i = 0; i <= samples; ++i)
                    {
                        const double f = static_cast<double>(i) / samples;
                        const double lonF = lon.first + f * (lon.second - lon.first);
                        const double latF = lat.first + f * (lat.second - lat.first);
                        for (const Eigen::Vector2d &q :
                             {s.geo->toLocal(lonF, lat.first), s.geo->toLocal(lonF, lat.second),
                              s.geo->toLocal(lon.first, latF), s.geo->toLocal(lon.second, latF)})
                        {
                            lower.head<2>() = lower.head<2>().cwiseMin(q);
                            upper.head<2>() = upper.head<2>().cwiseMax(q);
                        }
                    }
                }
                else
                {
                    const auto x = block.require("x").range(), y = block.require("y").range();
                    lower.head<2>() = Eigen::Vector2d(x.first, y.first);
                    upper.head<2>() = Eigen::Vector2d(x.second, y.second);
                }
                if (auto z = block.get("z"))
                {
                    const auto range = z->range();
                    if (range.first < 0.0)
                        z->fail("depths are positive down; the range starts above the surface at " +
                                formatSignificant(range.first, 8));
                    if (s.vehicle == VehicleKind::Asv && (range.first != 0.0 || range.second != 0.0))
                        z->fail("a surface vessel needs z: [0, 0]");
                    if (const VehicleSpec &spec = vehicleSpec(s.vehiclePreset); range.second > spec.depthRating)
                        z->fail("reaches " + formatSignificant(range.second, 8) + " m, below the " +
                                formatSignificant(spec.depthRating, 8) + " m depth rating of the " + spec.title);
                    lower.z() = range.first;
                    upper.z() = range.second;
                }
                else if (s.vehicle == VehicleKind::Asv)
                    lower.z() = upper.z() = 0.0;
                else
                    block.require("z");
                if (lower.x() == upper.x() && lower.y() == upper.y())
                    block.fail("x and y are both single values: the domain has no horizontal extent");
                try
                {
                    s.environment = std::make_shared<Environment>(lower, upper);
                }
                catch (const InputError &e)
                {
                    block.fail(e.what());
                }
                const FlowExtent extent = s.flow->extent();
                for (int a = 0; a < 3; ++a)
                    if (lower[a] < extent.lower[a] || upper[a] > extent.upper[a])
                    {
                        static const char *names[] = {"x", "y", "z"};
                        s.warnings.push_back(block.where() + "bounds " + names[a] + " [" +
                                             formatSignificant(lower[a], 8) + ", " + formatSignificant(upper[a], 8) +
                                             "] m reach beyond the flow's extent [" +
                                             formatSignificant(extent.lower[a], 8) + ", " +
                                             formatSignificant(extent.upper[a], 8) + "] m");
                    }
            }

            void Reader::environment(const YamlValue &root)
            {
                Environment &env = *s.environment;
                if (gridded)
                {
                    const FlowFieldPtr flow = s.flow;
                    env.setLandMask([flow](const Eigen::Vector3d &p) { return flow->isLand(p); });
                    env.setLandMaskSpacing(defaultLandMaskSpacing);
                }
                auto block = root.get("environment");
                if (!block)
                    return;
                block->allowOnly({"seabed", "seabed_clearance_m", "islands", "zones", "land_mask_spacing_m"});
                bool bathymetry = false;
                if (auto seabed = block->get("seabed"))
                {
                    SeabedSpec spec;
                    // The file's names become the type here, once; a NetCDF bathymetry is read into a grid.
                    const std::string type = seabed->require("type").oneOf({"none", "flat", "dunes", "grid", "netcdf"});
                    if (type == "none")
                        seabed->allowOnly({"type"});
                    else if (type == "flat")
                    {
                        spec.type = SeabedType::Flat;
                        seabed->allowOnly({"type", "depth"});
                        spec.depth = seabed->require("depth").positive();
                    }
                    else if (type == "dunes")
                    {
                        spec.type = SeabedType::Dunes;
                        seabed->allowOnly({"type", "depth", "amplitude", "count"});
                        spec.depth = seabed->require("depth").positive();
                        spec.amplitude = seabed->require("amplitude").nonNegative();
                        spec.count = seabed->require("count").positive();
                    }
                    else if (type == "grid")
                    {
                        spec.type = SeabedType::Grid;
                        seabed->allowOnly({"type", "x", "y", "depth"});
                        spec.gridX = seabed->require("x").numbers();
                        spec.gridY = seabed->require("y").numbers();
                        const auto rows = seabed->require("depth").items();
                        if (rows.size() != spec.gridY.size())
                            seabed->require("depth").fail("expected " + std::to_string(spec.gridY.size()) +
                                                          " rows (one per y), got " + std::to_string(rows.size()));
                        for (const auto &row : rows)
                        {
                            const auto values = row.numbers(spec.gridX.size());
                            spec.gridDepth.insert(spec.gridDepth.end(), values.begin(), values.end());
                        }
                    }
                    else
                    {
                        seabed->allowOnly({"type", "path"});
                        const auto path = seabed->require("path");
                        if (!s.geo)
                            path.fail("NetCDF bathymetry needs a geographic scenario (set 'origin')");
                        try
                        {
                            spec = loadNetcdfBathymetry(resolvePath(baseDir, path.text()), *s.geo, env.lower(),
                                                        env.upper(), &s.warnings);
                        }
                        catch (const std::exception &e)
                        {
                            path.fail(e.what());
                        }
                        bathymetry = true;
                    }
                    try
                    {
                        env.setSeabed(spec);
                    }
                    catch (const InputError &e)
                    {
                        seabed->fail(e.what());
                    }
                }
                env.setSeabedClearance(bathymetry ? defaultBathymetryClearance : 0.0);
                if (auto clearance = block->get("seabed_clearance_m"))
                    env.setSeabedClearance(clearance->nonNegative());
                if (auto spacing = block->get("land_mask_spacing_m"))
                    env.setLandMaskSpacing(spacing->positive());
                if (auto islands = block->get("islands"))
                    for (const auto &item : islands->items())
                    {
                        item.allowOnly({"center", "semi_axes", "rotation_deg", "polygon"});
                        IslandSpec island;
                        if (auto polygon = item.get("polygon"))
                        {
                            if (item.has("center") || item.has("semi_axes") || item.has("rotation_deg"))
                                item.fail("an island is either a polygon or an ellipse (center, semi_axes), not both");
                            for (const auto &vertex : polygon->items())
                                island.polygon.push_back(readPoint2(vertex, s.geo));
                        }
                        else
                        {
                            island.center = readPoint2(item.require("center"), s.geo);
                            const auto axes = item.require("semi_axes").numbers(2);
                            island.semiAxes = Eigen::Vector2d(axes[0], axes[1]);
                            if (auto rotation = item.get("rotation_deg"))
                                island.rotation = rotation->number() * degToRad;
                        }
                        try
                        {
                            env.addIsland(island);
                        }
                        catch (const InputError &e)
                        {
                            item.fail(e.what());
                        }
                    }
                if (auto zones = block->get("zones"))
                    for (const auto &item : zones->items())
                    {
                        item.allowOnly({"center", "radius"});
                        ZoneSpec zone;
                        zone.center = readPoint2(item.require("center"), s.geo);
                        zone.radius = item.require("radius").positive();
                        env.addZone(zone);
                    }
            }

            Attitude Reader::attitude(const YamlValue &block, double defaultGlideAngle, double defaultHeading) const
            {
                Attitude a;
                a.heading = defaultHeading;
                if (auto heading = block.get("heading_deg"))
                    a.heading = heading->number() * degToRad;
                if (s.vehicle == VehicleKind::Asv)
                {
                    for (const char *gliderOnly : {"glide_angle_deg", "ballast"})
                        if (auto v = block.get(gliderOnly))
                            v->fail("applies to a glider only");
                    return a;
                }
                const GliderModel model = s.gliderModel();
                const auto glide = block.get("glide_angle_deg");
                const auto ballast = block.get("ballast");
                std::optional<bool> full;
                if (ballast)
                    full = ballast->oneOf({"full", "empty"}) == "full";
                // An attitude left to the default takes the thesis's |gamma| = 0.2 rad, moved into the vehicle's
                // envelope (a Slocum does not glide at 11.5 deg).
                const double magnitude =
                    std::clamp(std::abs(defaultGlideAngle), model.glideAngleMin(), model.glideAngleMax());
                a.glideAngle = glide ? glide->number() * degToRad
                                     : std::copysign(magnitude, full ? (*full ? -1.0 : 1.0) : defaultGlideAngle);
                a.ballast = model.ballastFor(a.glideAngle);
                if (full && *full != (a.glideAngle < 0.0))
                    ballast->fail(std::string("'") + (*full ? "full" : "empty") + "' cannot " +
                                  (a.glideAngle < 0.0 ? "dive" : "climb") + " (a dive needs full, a climb empty)");
                if (!model.admitsSteadyGlide(a.glideAngle, a.ballast))
                    (glide ? *glide : block)
                        .fail("no steady glide at " + formatSignificant(a.glideAngle / degToRad, 8) +
                              " deg: |glide angle| must be in [" +
                              formatSignificant(model.glideAngleMin() / degToRad, 8) + ", " +
                              formatSignificant(model.glideAngleMax() / degToRad, 8) + "] deg");
                return a;
            }

            void Reader::checkPlacement(const YamlValue &block, const Eigen::Vector3d &p, bool anyDepth) const
            {
                const Environment &env = *s.environment;
                const std::string role = block.path();
                // The extent first: outside a forecast file its land mask says "land", which would misname the
                // problem.
                const FlowExtent extent = s.flow->extent();
                for (int a = 0; a < 3; ++a)
                {
                    if (a == 2 && anyDepth)
                        continue;
                    if (p[a] < extent.lower[a] || p[a] > extent.upper[a])
                    {
                        static const char *names[] = {"x", "y", "z"};
                        std::string where = point(p);
                        if (s.geo)
                        {
                            const Eigen::Vector2d ll = s.geo->toGeographic(p.x(), p.y());
                            where +=
                                " (lon " + formatSignificant(ll.x(), 8) + ", lat " + formatSignificant(ll.y(), 8) + ")";
                        }
                        block.fail(role + " " + where + " is outside the " + (gridded ? "forecast's" : "flow's") +
                                   " extent: " + names[a] + " not in [" + formatSignificant(extent.lower[a], 8) + ", " +
                                   formatSignificant(extent.upper[a], 8) + "] m");
                    }
                }
                if (anyDepth)
                {
                    // Some depth must be in the water; report the surface's reason otherwise.
                    constexpr int depths = 64;
                    bool some = false;
                    for (int i = 0; i <= depths && !some; ++i)
                    {
                        const double z = env.lower().z() + (env.upper().z() - env.lower().z()) * i / depths;
                        some = env.isValid(Eigen::Vector3d(p.x(), p.y(), z));
                    }
                    if (!some)
                        block.fail("no depth at (x, y) = (" + formatSignificant(p.x(), 8) + ", " +
                                   formatSignificant(p.y(), 8) +
                                   ") is valid: " + env.whyInvalid(Eigen::Vector3d(p.x(), p.y(), env.lower().z())));
                }
                else
                {
                    const std::string why = env.whyInvalid(p);
                    if (!why.empty())
                        block.fail(role + " " + point(p) + " is not valid: " + why);
                }
            }

            void Reader::startAndGoal()
            {
                const auto &start = *startBlock;
                const auto &goal = *goalBlock;
                goal.allowOnly({"x", "y", "z", "lon", "lat", "tolerance_m", "any_depth", "glide_angle_deg",
                                "heading_deg", "ballast", "arrive_by_s"});
                const bool asv = s.vehicle == VehicleKind::Asv;
                const auto depthOf = [&](const YamlValue &block, bool optional)
                {
                    if (auto z = block.get("z"))
                    {
                        if (asv && z->number() != 0.0)
                            z->fail("a surface vessel stays at z = 0");
                        return z->number();
                    }
                    if (asv || optional)
                        return s.environment->lower().z();
                    return block.require("z").number();
                };
                if (auto anyDepth = goal.get("any_depth"))
                    s.goal.anyDepth = anyDepth->boolean();
                s.start.position << readHorizontal(start, s.geo), depthOf(start, false);
                s.goal.position << readHorizontal(goal, s.geo), depthOf(goal, s.goal.anyDepth);
                if (auto tolerance = goal.get("tolerance_m"))
                    s.goal.tolerance = tolerance->positive();
                if (auto arriveBy = goal.get("arrive_by_s"))
                {
                    s.goal.arriveBy = arriveBy->number();
                    const double earliest = s.departureWindow ? s.departureWindow->first : s.departureTime;
                    if (!(*s.goal.arriveBy > earliest))
                        arriveBy->fail("arrival deadline t = " + formatSignificant(*s.goal.arriveBy, 8) +
                                       " s is not after the departure at t = " + formatSignificant(earliest, 8) + " s");
                }
                const Eigen::Vector2d towards = (s.goal.position - s.start.position).head<2>();
                const double bearing = towards.norm() > 0.0 ? std::atan2(towards.y(), towards.x()) : 0.0;
                s.start.attitude = attitude(start, -defaultGlide, bearing);
                if (goal.has("glide_angle_deg") || goal.has("heading_deg") || goal.has("ballast"))
                    s.goal.attitude = attitude(goal, defaultGlide, bearing);
                checkPlacement(start, s.start.position, false);
                checkPlacement(goal, s.goal.position, s.goal.anyDepth);
            }

            void Reader::checkPlanner(const YamlValue &at, const std::string &name) const
            {
                if (name.empty())
                    at.fail("planner name is empty");
                if (options.checkPlannerName)
                {
                    const std::string problem = options.checkPlannerName(name);
                    if (!problem.empty())
                        at.fail(problem);
                }
            }

            void Reader::planner(const YamlValue &root)
            {
                if (auto objective = root.get("objective"))
                    s.objective = *parseObjectiveKind(objective->oneOf({"energy", "time"}));
                // A scenario that names no planner gets the one for its problem: the energy planner for a glider
                // (unless it asks for time), the time-optimal one for a vessel, which has no energy model here.
                const bool energy = s.vehicle == VehicleKind::Glider && s.objective == ObjectiveKind::Energy;
                s.planner.name = energy ? "TrimFMT" : "PFTDSP";
                if (auto block = root.get("planner"))
                {
                    block->allowOnly({"name", "time_limit_s", "seed", "params"});
                    if (auto name = block->get("name"))
                        s.planner.name = name->text();
                    checkPlanner(block->get("name") ? *block->get("name") : *block, s.planner.name);
                    if (auto limit = block->get("time_limit_s"))
                        s.planner.timeLimit = limit->positive();
                    if (auto seed = block->get("seed"))
                        s.planner.seed = seed->count();
                    if (auto params = block->get("params"))
                        for (const auto &[key, value] : params->entries())
                        {
                            if (value.isMap())
                                value.fail("expected a scalar or a list, got a mapping");
                            if (value.isSequence())
                            {
                                std::string joined;
                                for (const auto &item : value.items())
                                    joined += (joined.empty() ? "" : ",") + item.text();
                                s.planner.params[key] = joined;
                            }
                            else
                                s.planner.params[key] = value.text();
                        }
                }
                else
                    checkPlanner(root, s.planner.name);
                if (auto block = root.get("benchmark"))
                {
                    block->allowOnly({"planners", "runs", "time_limit_s", "memory_limit_mb"});
                    if (auto planners = block->get("planners"))
                        for (const auto &item : planners->items())
                        {
                            s.benchmark.planners.push_back(item.text());
                            checkPlanner(item, s.benchmark.planners.back());
                        }
                    if (auto runs = block->get("runs"))
                    {
                        const auto n = runs->count();
                        if (n == 0 || n > 1000000)
                            runs->fail("must be between 1 and 1000000, got " + std::to_string(n));
                        s.benchmark.runs = static_cast<unsigned int>(n);
                    }
                    if (auto limit = block->get("time_limit_s"))
                        s.benchmark.timeLimit = limit->positive();
                    if (auto memory = block->get("memory_limit_mb"))
                        s.benchmark.memoryLimitMb = memory->positive();
                }
            }

            void checkIso(const YamlValue &v)
            {
                static const std::regex iso(
                    R"((\d{4})-(\d{2})-(\d{2})[T ](\d{2}):(\d{2})(:(\d{2})(\.\d+)?)?(Z|[+-]00:?00)?)");
                std::smatch m;
                const std::string text = v.text();
                if (!std::regex_match(text, m, iso))
                    v.fail("expected an ISO-8601 UTC time like 2026-01-15T00:00:00Z, got '" + text + "'");
                const int month = std::stoi(m[2]), day = std::stoi(m[3]), hour = std::stoi(m[4]),
                          minute = std::stoi(m[5]), second = m[7].matched ? std::stoi(m[7]) : 0;
                if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60)
                    v.fail("not a valid date and time: '" + text + "'");
            }
        }  // namespace scenario_io

        std::string Scenario::where(const std::string &keyPath) const
        {
            return locateKey(origin, keyLines, keyPath);
        }

        std::string locateKey(const std::string &origin, const std::map<std::string, int> &keyLines,
                              const std::string &keyPath)
        {
            std::string key = keyPath;
            while (true)
            {
                auto it = keyLines.find(key);
                if (it != keyLines.end())
                    return origin + ":" + std::to_string(it->second) + ": key '" + keyPath + "': ";
                const auto cut = key.find_last_of(".[");
                if (cut == std::string::npos)
                    return origin + ":1: key '" + keyPath + "': ";
                key = key.substr(0, cut);
            }
        }

        GliderModel Scenario::gliderModel() const
        {
            GliderModel model(gliderParams);
            if (glideAngleMax > 0.0)
                model.setGlideAngleLimits(glideAngleMin, glideAngleMax);
            return model;
        }

        EnergyModel Scenario::energyModel() const
        {
            return EnergyModel(gliderModel(), energy);
        }

        Scenario loadScenarioFromString(const std::string &text, const std::string &origin, const std::string &baseDir,
                                        const ScenarioLoadOptions &options)
        {
            auto where = std::make_shared<YamlOrigin>();
            where->name = origin;
            const YamlValue root = YamlValue::parseDocument(text, where);
            root.allowOnly({"name", "description", "vehicle", "flow", "bounds", "environment", "origin", "start",
                            "goal", "departure_time", "departure_time_s", "departure_window_s", "planner", "objective",
                            "benchmark", "truth", "simulate", "replan", "ensemble"});
            scenario_io::Reader r{where, baseDir, options, Scenario(), std::nullopt, std::nullopt, false, std::nullopt};
            Scenario &s = r.s;
            s.origin = origin;
            s.name = root.has("name") ? root.require("name").text() : std::filesystem::path(origin).stem().string();
            if (auto description = root.get("description"))
                s.description = description->text();
            try
            {
                s.sourceJson = yamlToJson(root.node());
            }
            catch (const std::exception &e)  // nlohmann's type_error for text that is not UTF-8
            {
                root.fail(std::string("the text is not valid UTF-8 (") + e.what() + ")");
            }
            r.vehicle(root);

            r.startBlock = root.require("start");
            r.goalBlock = root.require("goal");
            r.startBlock->allowOnly({"x", "y", "z", "lon", "lat", "glide_angle_deg", "heading_deg", "ballast"});

            auto departureKey = root.get("departure_time");
            if (departureKey && root.has("departure_time_s"))
                root.require("departure_time_s").fail("give departure_time or departure_time_s, not both");
            if (departureKey)
            {
                scenario_io::checkIso(*departureKey);
                s.departureIso = departureKey->text();
            }
            if (auto seconds = root.get("departure_time_s"))
            {
                s.departureTime = seconds->number();
                departureKey = seconds;
            }
            if (auto window = root.get("departure_window_s"))
                s.departureWindow = window->range();

            r.frame(root);
            r.flow(root, departureKey);
            r.ensembleOptions(root);
            r.bounds(root);
            r.environment(root);
            r.startAndGoal();
            r.truth(root);
            r.simulation(root);
            r.planner(root);
            s.keyLines = where->lines;
            return s;
        }

        Scenario loadScenarioFromString(const std::string &text, const std::string &origin, const std::string &baseDir)
        {
            return loadScenarioFromString(text, origin, baseDir, ScenarioLoadOptions());
        }

        Scenario loadScenario(const std::string &path, const ScenarioLoadOptions &options)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw InputError(path + ": cannot open the scenario file (" +
                                 (std::filesystem::exists(path) ? "permission denied" : "no such file") + ")");
            if (std::filesystem::is_directory(path))
                throw InputError(path + ": is a directory, not a scenario file");
            std::ostringstream text;
            text << in.rdbuf();
            Scenario s =
                loadScenarioFromString(text.str(), path, std::filesystem::path(path).parent_path().string(), options);
            s.path = path;
            return s;
        }

        Scenario loadScenario(const std::string &path)
        {
            return loadScenario(path, ScenarioLoadOptions());
        }
    }  // namespace glider
}  // namespace ompl
