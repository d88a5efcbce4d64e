// The scenario loader's flow keys: the forecast the plan is made on, the forecasts issued later, the truth, and how
// a simulation flies in it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include "ScenarioReader.hpp"
#include "ompl_glider/flow/EnsembleMean.hpp"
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
                        block->allowOnly({"type", "path", "variables", "beyond_forecast", "forecasts", "ensemble"});
                        // The flow's file sets the clock of everything else: the ensemble, later forecasts, the truth.
                        const auto [key, path] = flowFile(*block);
                        try
                        {
                            epoch = netcdfDepartureEpoch(netcdfOptions(*block, path, false));
                        }
                        catch (const std::exception &e)
                        {
                            key.fail(e.what());
                        }
                        if (block->has("path"))
                        {
                            s.flow = netcdf(*block, path, false);
                            if (const auto g = std::dynamic_pointer_cast<const GriddedFlow>(s.flow);
                                g && g->times().size() == 1)
                                s.warnings.push_back(key.where() + path +
                                                     " has a single forecast time: it is held as a steady field at "
                                                     "every time");
                        }
                        if (block->has("ensemble"))
                        {
                            s.ensemble = ensemble(*block, baseDir, false);
                            if (!s.flow)
                                s.flow = s.ensemble->mean;
                        }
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

            std::pair<YamlValue, std::string> Reader::flowFile(const YamlValue &block) const
            {
                if (!block.has("path") && block.has("ensemble"))
                {
                    const YamlValue key = block.require("ensemble");
                    const YamlValue first = key.isSequence() && !key.items().empty() ? key.items().front() : key;
                    return {first, resolvePath(baseDir, first.text())};
                }
                const YamlValue key = block.require("path");
                return {key, resolvePath(baseDir, key.text())};
            }

            NetcdfFlowOptions Reader::netcdfOptions(const YamlValue &block, const std::string &path, bool hold) const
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
                return options;
            }

            std::shared_ptr<FlowField> Reader::netcdf(const YamlValue &block, const std::string &path, bool hold) const
            {
                const NetcdfFlowOptions options = netcdfOptions(block, path, hold);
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

            ForecastEnsemble Reader::ensemble(const YamlValue &block, const std::string &dir, bool hold) const
            {
                const YamlValue key = block.require("ensemble");
                const std::vector<YamlValue> files = key.isSequence() ? key.items() : std::vector<YamlValue>{key};
                if (files.empty())
                    key.fail("expected an ensemble file (with a member dimension) or a list of member files");
                ForecastEnsemble e;
                std::vector<std::shared_ptr<GriddedFlow>> grids;
                for (const YamlValue &item : files)
                {
                    NetcdfMembers members;
                    try
                    {
                        members = loadNetcdfMembers(netcdfOptions(block, resolvePath(dir, item.text()), hold), *s.geo);
                    }
                    catch (const std::exception &ex)
                    {
                        item.fail(ex.what());
                    }
                    for (std::size_t k = 0; k < members.flows.size(); ++k)
                    {
                        if (!grids.empty())
                            if (const std::string difference = gridDifference(*members.flows[k], *grids.front());
                                !difference.empty())
                                item.fail(members.sources[k] + ": " + difference + " (" + e.sources.front() + ")");
                        grids.push_back(members.flows[k]);
                        e.members.push_back(members.flows[k]);
                        e.sources.push_back(members.sources[k]);
                    }
                }
                if (e.members.size() < 2)
                    key.fail("an ensemble needs at least 2 members; " + e.sources.front() + " is one field");
                e.mean = ensembleMean(std::vector<FlowFieldPtr>(grids.begin(), grids.end()),
                                      "the mean of " + std::to_string(grids.size()) + " members of " +
                                          e.sources.front());
                return e;
            }

            void Reader::ensembleOptions(const YamlValue &root)
            {
                const auto block = root.get("ensemble");
                if (!block)
                    return;
                block->allowOnly({"min_arrival", "plan_members"});
                // The robust planner plans over the scenario's ensemble, or, in the closed loop, each forecast's.
                std::optional<std::size_t> members;
                if (s.ensemble)
                    members = s.ensemble->members.size();
                for (const IssuedForecast &f : s.forecasts)
                    if (f.ensemble)
                        members = std::min(members.value_or(f.ensemble->members.size()), f.ensemble->members.size());
                if (!members)
                    block->fail(
                        "ensemble options need an ensemble: flow.ensemble, or ensemble: on the flow.forecasts "
                        "entries");
                if (auto fraction = block->get("min_arrival"))
                {
                    s.ensembleSpec.minArrival = fraction->number();
                    if (!(s.ensembleSpec.minArrival >= 0.0 && s.ensembleSpec.minArrival <= 1.0))
                        fraction->fail("must be a fraction of the members in [0, 1], got " +
                                       formatSignificant(s.ensembleSpec.minArrival, 8));
                }
                if (auto count = block->get("plan_members"))
                {
                    s.ensembleSpec.planMembers = count->count();
                    if (s.ensembleSpec.planMembers > *members)
                        count->fail(std::to_string(s.ensembleSpec.planMembers) + " members to plan on, but the " +
                                    (s.ensemble ? "ensemble has " : "smallest forecast ensemble has ") +
                                    std::to_string(*members));
                }
            }

            void Reader::forecasts(const YamlValue &flowBlock)
            {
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
                    item.allowOnly({"path", "issued", "issued_s", "variables", "beyond_forecast", "ensemble"});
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
                    auto checkIssued = [&](const YamlValue &at, const FlowField &flow, const std::string &name)
                    {
                        const FlowExtent extent = flow.extent();
                        if (!(f.issued >= extent.timeBegin - 1.0 && f.issued <= extent.timeEnd))
                            at.fail(name + " is issued at t = " + formatSignificant(f.issued, 8) + " s but holds [" +
                                    formatSignificant(extent.timeBegin, 8) + ", " +
                                    formatSignificant(extent.timeEnd, 8) + "] s");
                    };
                    checkIssued(item, *f.flow, f.path);
                    if (item.has("ensemble"))
                    {
                        f.ensemble = ensemble(item, dir, true);
                        checkIssued(item.require("ensemble"), *f.ensemble->mean, f.ensemble->sources.front());
                    }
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
