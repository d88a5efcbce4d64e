// The scenario loader's flow keys: the forecast the plan is made on, the forecasts issued later, the truth, and how
// a simulation flies in it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include "ScenarioReader.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"

namespace ompl
{
    namespace glider
    {
        namespace scenario_io
        {
            void Reader::flow(const YamlValue &root, std::optional<YamlValue> departureKey)
            {
                auto block = root.get("flow");
                const YamlValue &timeKey = departureKey ? *departureKey : (block ? *block : root);
                if (!block)
                    s.flow = makeAnalyticFlow("none", {});
                else
                {
                    const std::string type = block->require("type").text();
                    if (type == "netcdf")
                    {
                        block->allowOnly({"type", "path", "variables", "beyond_forecast", "forecasts"});
                        const auto path = block->require("path");
                        s.flow = netcdf(*block, resolvePath(baseDir, path.text()), false);
                        if (const auto g = std::dynamic_pointer_cast<const GriddedFlow>(s.flow);
                            g && g->times().size() == 1)
                            s.warnings.push_back(path.where() + resolvePath(baseDir, path.text()) +
                                                 " has a single forecast time: it is held as a steady field at every "
                                                 "time");
                        // The loaded field's clock starts at the departure epoch.
                        s.departureTime = 0.0;
                        gridded = true;
                        forecasts(*block);
                    }
                    else
                    {
                        if (block->has("forecasts"))
                            block->require("forecasts").fail("forecasts need a netcdf flow, whose files carry dates");
                        if (!options.forecastsPath.empty())
                            block->fail("--forecasts " + options.forecastsPath +
                                        ": forecasts need a netcdf flow, whose files carry dates");
                        s.flow = analytic(*block, type);
                    }
                }
                const FlowExtent extent = s.flow->extent();
                if (!(s.departureTime >= extent.timeBegin && s.departureTime <= extent.timeEnd))
                    timeKey.fail("departure at t = " + formatSignificant(s.departureTime, 8) +
                                 " s is outside the flow's time window [" + formatSignificant(extent.timeBegin, 8) +
                                 ", " + formatSignificant(extent.timeEnd, 8) + "] s");
                if (s.departureWindow)
                {
                    const auto window = *s.departureWindow;
                    if (window.first < extent.timeBegin || window.second > extent.timeEnd)
                        root.require("departure_window_s")
                            .fail("[" + formatSignificant(window.first, 8) + ", " +
                                  formatSignificant(window.second, 8) + "] s reaches outside the flow's time window [" +
                                  formatSignificant(extent.timeBegin, 8) + ", " + formatSignificant(extent.timeEnd, 8) +
                                  "] s");
                }
            }

            std::shared_ptr<FlowField> Reader::netcdf(const YamlValue &block, const std::string &path, bool hold) const
            {
                NetcdfFlowOptions options;
                options.path = path;
                if (auto variables = block.get("variables"))
                {
                    variables->allowOnly({"u", "v", "w"});
                    for (auto [key, target] : {std::make_pair("u", &options.uName), std::make_pair("v", &options.vName),
                                               std::make_pair("w", &options.wName)})
                        if (auto v = variables->get(key))
                            *target = v->text();
                }
                options.holdBeyondForecast = hold;
                if (auto beyond = block.get("beyond_forecast"))
                    options.holdBeyondForecast = beyond->oneOf({"error", "hold"}) == "hold";
                options.departureIso = s.departureIso;
                options.departureTimeS = s.departureTime;
                options.departureEpoch = epoch;
                const YamlValue at = block.has("path") ? block.require("path") : block;
                try
                {
                    return loadNetcdfFlow(options, *s.geo);
                }
                catch (const std::exception &e)
                {
                    at.fail(e.what());
                }
            }

            /** An analytic flow block: every key but type is a parameter. */
            std::shared_ptr<FlowField> Reader::analytic(const YamlValue &block, const std::string &type) const
            {
                FlowParams params;
                for (const auto &[key, value] : block.entries())
                    if (key != "type")
                        params[key] = value.flatNumbers();
                try
                {
                    return makeAnalyticFlow(type, params);
                }
                catch (const std::exception &e)
                {
                    rethrowAt(e, block);
                }
            }

            void Reader::forecasts(const YamlValue &flowBlock)
            {
                const auto key = flowBlock.require("path");
                try
                {
                    NetcdfFlowOptions first;
                    first.path = resolvePath(baseDir, key.text());
                    first.departureIso = s.departureIso;
                    first.departureTimeS = s.departureTime;
                    epoch = netcdfDepartureEpoch(first);
                }
                catch (const std::exception &e)
                {
                    key.fail(e.what());
                }
                // A manifest's errors name the manifest. The generator records its truth beside its forecasts; a
                // scenario names its truth itself.
                auto manifest = [&](const std::string &path)
                {
                    std::ifstream in(path, std::ios::binary);
                    if (!in)
                        throw InputError(path + ": cannot open the forecasts manifest");
                    std::ostringstream text;
                    text << in.rdbuf();
                    auto where = std::make_shared<YamlOrigin>();
                    where->name = path;
                    const YamlValue root = YamlValue::parseDocument(text.str(), where);
                    root.allowOnly({"forecasts", "truth"});
                    forecastList(root.require("forecasts"), std::filesystem::path(path).parent_path().string());
                };
                const auto block = flowBlock.get("forecasts");
                if (!options.forecastsPath.empty())
                    manifest(options.forecastsPath);
                else if (block && !block->isSequence())
                    manifest(resolvePath(baseDir, block->text()));
                else if (block)
                    forecastList(*block, baseDir);
            }

            void Reader::forecastList(const YamlValue &list, const std::string &dir)
            {
                if (!list.isSequence() || list.items().empty())
                    list.fail("expected a list of {path, issued} (or a manifest file listing them)");
                for (const YamlValue &item : list.items())
                {
                    item.allowOnly({"path", "issued", "issued_s", "variables", "beyond_forecast"});
                    IssuedForecast f;
                    f.path = resolvePath(dir, item.require("path").text());
                    if (item.has("issued") == item.has("issued_s"))
                        item.fail("give the issue time as issued (ISO-8601 UTC) or issued_s (s after the departure)");
                    if (auto iso = item.get("issued"))
                    {
                        checkIso(*iso);
                        f.issued = *isoEpoch(iso->text()) - *epoch;
                    }
                    else
                        f.issued = item.require("issued_s").number();
                    // Past its horizon a forecast is held (persistence), as a pilot plans on the last field.
                    f.flow = netcdf(item, f.path, true);
                    const FlowExtent extent = f.flow->extent();
                    if (!(f.issued >= extent.timeBegin - 1.0 && f.issued <= extent.timeEnd))
                        item.fail(f.path + " is issued at t = " + formatSignificant(f.issued, 8) + " s but holds [" +
                                  formatSignificant(extent.timeBegin, 8) + ", " + formatSignificant(extent.timeEnd, 8) +
                                  "] s");
                    if (!s.forecasts.empty() && !(f.issued > s.forecasts.back().issued))
                        item.fail("forecasts must be listed by increasing issue time");
                    s.forecasts.push_back(f);
                }
            }

            void Reader::truth(const YamlValue &root)
            {
                const auto block = root.get("truth");
                if (!options.truthPath.empty())
                {
                    s.truthSource = options.truthPath;
                    if (!gridded)
                        throw InputError("--truth " + options.truthPath +
                                         ": a NetCDF truth needs a scenario whose flow is a NetCDF file (its clock)");
                    try
                    {
                        NetcdfFlowOptions o;
                        o.path = options.truthPath;
                        o.departureEpoch = epoch;
                        s.truth = loadNetcdfFlow(o, *s.geo);
                    }
                    catch (const std::exception &e)
                    {
                        throw InputError(std::string("--truth ") + e.what());
                    }
                }
                else if (block)
                {
                    if (!block->isMap())
                        block->fail("expected a flow block, e.g. {type: netcdf, path: truth.nc}");
                    const std::string type = block->require("type").text();
                    if (type == "netcdf")
                    {
                        block->allowOnly({"type", "path", "variables", "beyond_forecast"});
                        if (!gridded)
                            block->fail("a NetCDF truth needs a NetCDF flow, whose clock it shares");
                        s.truthSource = resolvePath(baseDir, block->require("path").text());
                        s.truth = netcdf(*block, s.truthSource, false);
                    }
                    else
                    {
                        s.truth = analytic(*block, type);
                        s.truthSource = type;
                    }
                }
                if (!s.truth)
                    return;
                const YamlValue at = block ? *block : root;
                const std::string who = "the truth " + s.truthSource;
                const FlowExtent extent = s.truth->extent();
                if (!(s.departureTime >= extent.timeBegin && s.departureTime <= extent.timeEnd))
                    at.fail(who + " holds [" + formatSignificant(extent.timeBegin, 8) + ", " +
                            formatSignificant(extent.timeEnd, 8) +
                            "] s, not the departure at t = " + formatSignificant(s.departureTime, 8) + " s");
                for (const auto &[role, p] :
                     {std::make_pair("start", s.start.position), std::make_pair("goal", s.goal.position)})
                {
                    for (int axis = 0; axis < 2; ++axis)
                        if (p[axis] < extent.lower[axis] || p[axis] > extent.upper[axis])
                            at.fail(who + " does not cover the " + role + " " + point(p) + " (another domain?)");
                    if (s.truth->isLand(p))
                        at.fail(who + " has no water at the " + role + " " + point(p) +
                                " (land, fill or NaN values there)");
                    Eigen::Vector3d v;
                    try
                    {
                        v = s.truth->velocity(p, s.departureTime);
                    }
                    catch (const std::exception &e)
                    {
                        at.fail(who + ": " + e.what());
                    }
                    if (!v.allFinite())
                        at.fail(who + " has a non-finite current at the " + role + " " + point(p));
                }
            }

            void Reader::simulation(const YamlValue &root)
            {
                if (auto block = root.get("simulate"))
                {
                    block->allowOnly({"follow", "surface_every_s", "surface_interval_s", "step_s", "timeout_s"});
                    if (auto follow = block->get("follow"))
                        s.simulation.follow =
                            follow->oneOf({"exports", "trims"}) == "trims" ? FollowMode::Trims : FollowMode::Exports;
                    if (auto every = block->get("surface_every_s"))
                        s.simulation.surfaceEvery = every->positive();
                    if (auto interval = block->get("surface_interval_s"))
                        s.simulation.surfaceInterval = interval->nonNegative();
                    if (auto step = block->get("step_s"))
                        s.simulation.step = step->positive();
                    if (auto timeout = block->get("timeout_s"))
                        s.simulation.timeout = timeout->positive();
                }
                if (auto block = root.get("replan"))
                {
                    block->allowOnly({"time_limit_s", "assimilate_dac"});
                    if (auto limit = block->get("time_limit_s"))
                        s.simulation.replanTimeLimit = limit->positive();
                    if (auto assimilate = block->get("assimilate_dac"))
                        s.simulation.assimilateDac = assimilate->boolean();
                }
            }
        }  // namespace scenario_io
    }      // namespace glider
}  // namespace ompl
