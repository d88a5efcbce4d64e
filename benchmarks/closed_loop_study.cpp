// The closed-loop study (issues 26 and 29): missions sampled in the demo EAC domain, each flown four ways in the demo
// truth (open loop on the forecast, closed loop, closed loop with current assimilation, and the oracle that plans on
// the truth), with the success rate, energy and time against the oracle's, replans and wall time. When the data has
// the forecast ensembles, three more: the plan on the ensemble mean and the ensemble plan (docs/ensemble.md), each
// flown open loop by its trims (what the ensemble search predicts arrival for), and the ensemble plans closed loop,
// with and without assimilation, each beside its control (one forecast at the same time limits); and the calibration of
// the ensemble plan's predicted arrival against its open-loop arrival in the truth.
//   closed_loop_study --out DIR [--data DIR] [--missions M] [--seed S] [--shard i/N] [--time-limit S]
//                     [--replan-time-limit S] [--ensemble-time-limit S] [--ensemble-replan-time-limit S]
//                     [--oracle-time-limit S] [--oracle-replan-time-limit S]
//                     [--follow exports|trims]
//                     [--ways oracle,closed_loop,...] [--from K]
//   closed_loop_study --merge DIR [--merge DIR2 ...]   DIR/study.md and DIR/study.json from every shard_*_of_*.json
//                     of those directories (a mission's ways from several runs are joined)
// Mission k's start, goal and departure depend only on (seed, k), and mission k belongs to shard k mod N, so any
// split gives the same missions (docs/cluster.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>
#include <random>
#include <sstream>
#include <tuple>
#include "ompl_glider/app/ClosedLoop.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/flow/DemoData.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"

using json = nlohmann::json;
namespace og = ompl::glider;

namespace
{
    constexpr double kmPerDegreeLat = 110.574;

    /** Every way a mission is flown, in the table's order: its key in the shard files and --ways, and its row. */
    const std::vector<std::pair<std::string, std::string>> wayTitles = {
        {"open_loop", "open loop on the forecast"},
        {"closed_loop", "closed loop"},
        {"closed_loop_dac", "closed loop + assimilation"},
        {"oracle", "oracle (planned on the truth)"},
        {"open_loop_mean", "open loop, trims: plan on the ensemble mean"},
        {"open_loop_robust", "open loop, trims: ensemble plan"},
        {"closed_loop_robust", "closed loop, ensemble plans"},
        {"closed_loop_robust_dac", "closed loop, ensemble plans + assimilation"},
        {"closed_loop_long", "closed loop at the ensemble plans' time limits (its control)"},
        {"closed_loop_long_dac", "closed loop + assimilation at the ensemble plans' time limits (its control)"}};

    struct Options
    {
        std::string out, data, shard{"0/1"}, follow{"exports"};
        std::vector<std::string> merge, ways;
        int scenario{-1};
        unsigned missions{120}, from{0};
        unsigned long seed{1};
        double timeLimit{2.0}, replanTimeLimit{0.5};
        // An ensemble search makes up to five plans: five times the time gives each what a single plan gets.
        double ensembleTimeLimit{10.0}, ensembleReplanTimeLimit{2.5};
        // The oracle decides which missions count, so a replan it cuts short must not make a mission infeasible:
        // it gets the largest budget of any way.
        double oracleTimeLimit{10.0}, oracleReplanTimeLimit{2.5};
    };

    struct Candidate
    {
        double lon0, lat0, lon1, lat1, departureDay;
    };

    /** Deep enough for the 50-650 m band with the 10 m clearance, and inside the missions' region. */
    bool deepWater(double lon, double lat)
    {
        return -og::demo::elevation(lon, lat) >= 800.0;
    }

    /** Mission k of the study: start and goal 40-150 km apart in deep water, with a straight route that a Slocum
        can fly in the truth: all along it (depth-averaged over the band, at the time the glider gets there) the
        current across the route is under 0.25 m/s, so a heading cancels it, and the glider still makes 0.15 m/s
        along it. So every mission is feasible in the truth whatever the forecast says; the oracle (planning on the
        truth) shows which ones the planners complete. */
    Candidate candidate(unsigned long seed, unsigned k)
    {
        std::mt19937_64 rng(seed * 1000003ULL + k);
        std::uniform_real_distribution<double> lon(151.7, 153.7), lat(-35.3, -31.8), distance(40.0, 150.0),
            bearing(0.0, 2.0 * M_PI), day(0.0, 6.0);
        constexpr double speed = 0.3;  // m/s: a Slocum's horizontal speed at an economical glide
        while (true)
        {
            Candidate c{lon(rng), lat(rng), 0.0, 0.0, std::floor(day(rng) * 4.0) / 4.0};
            const double d = distance(rng), b = bearing(rng);
            c.lat1 = c.lat0 + d * std::cos(b) / kmPerDegreeLat;
            c.lon1 = c.lon0 + d * std::sin(b) / (kmPerDegreeLat * std::cos(c.lat0 * M_PI / 180.0));
            if (!(c.lon1 > 151.6 && c.lon1 < 153.9 && c.lat1 > -35.5 && c.lat1 < -31.6))
                continue;
            const Eigen::Vector2d along(std::sin(b), std::cos(b));  // east, north
            constexpr int steps = 60;
            double t = 0.0;
            bool ok = true;
            for (int i = 0; i <= steps && ok; ++i)
            {
                const double f = static_cast<double>(i) / steps;
                const double x = c.lon0 + f * (c.lon1 - c.lon0), y = c.lat0 + f * (c.lat1 - c.lat0);
                Eigen::Vector2d current = Eigen::Vector2d::Zero();
                for (double z : {100.0, 350.0, 600.0})
                    current += og::demo::truthCurrent(x, y, z, c.departureDay + t / 86400.0) / 3.0;
                const double parallel = current.dot(along);
                const double across = std::abs(current.x() * along.y() - current.y() * along.x());
                const double ground = std::sqrt(std::max(0.0, speed * speed - across * across)) + parallel;
                ok = deepWater(x, y) && across < 0.25 && ground > 0.15;
                t += d * 1000.0 / steps / std::max(ground, 0.1);
            }
            if (ok)
                return c;
        }
    }

    std::string issueDate(int issue)
    {
        std::ostringstream d;
        d << "202401" << (issue + 1 < 10 ? "0" : "") << issue + 1;
        return d.str();
    }

    std::string isoDay(double day)
    {
        const double epoch = *og::isoEpoch(og::demo::epochIso());
        return og::isoText(epoch + day * 86400.0);
    }

    /** The mission as a scenario: the default mission's vehicle and rules, on the forecast issued that day. */
    std::string scenarioText(const Candidate &c, const std::string &data, double timeLimit)
    {
        const int issue = static_cast<int>(std::floor(c.departureDay));
        const std::string ensemble = data + "/eac_ensemble_" + issueDate(issue) + ".nc";
        std::ostringstream y;
        y.precision(10);
        y << "name: study\n"
          << "vehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110, max_heading_change_deg: 45}\n"
          << "flow: {type: netcdf, path: " << data << "/eac_forecast_" << issueDate(issue) << ".nc, forecasts: " << data
          << "/forecasts.yaml" << (std::filesystem::exists(ensemble) ? ", ensemble: " + ensemble : std::string())
          << "}\n"
          << "truth: {type: netcdf, path: " << data << "/eac_truth.nc}\n"
          << "departure_time: \"" << isoDay(c.departureDay) << "\"\n"
          << "origin: {lon: " << 0.5 * (c.lon0 + c.lon1) << ", lat: " << 0.5 * (c.lat0 + c.lat1) << "}\n"
          << "bounds: {lon: [" << std::max(151.05, std::min(c.lon0, c.lon1) - 0.4) << ", "
          << std::min(154.45, std::max(c.lon0, c.lon1) + 0.4) << "], lat: ["
          << std::max(-35.95, std::min(c.lat0, c.lat1) - 0.4) << ", "
          << std::min(-27.05, std::max(c.lat0, c.lat1) + 0.4) << "], z: [50, 650]}\n"
          << "environment: {seabed: {type: netcdf, path: " << data << "/eac_bathymetry.nc}, seabed_clearance_m: 10}\n"
          << "start: {lon: " << c.lon0 << ", lat: " << c.lat0 << ", z: 50}\n"
          << "goal: {lon: " << c.lon1 << ", lat: " << c.lat1 << ", z: 50, tolerance_m: 2000}\n"
          << "objective: energy\n"
          << "planner: {name: TrimFMT, time_limit_s: " << timeLimit << ", seed: 1}\n";
        return y.str();
    }

    json way(const og::SimulationResult &r)
    {
        return {{"arrived", r.arrived},         {"end", og::toString(r.end)}, {"miss_m", r.miss},
                {"energy_J", r.energy.total()}, {"duration_s", r.duration},   {"replans", r.replans},
                {"wall_s", r.wallSeconds}};
    }

    void runShard(const Options &o)
    {
        unsigned index = 0, count = 1;
        if (std::sscanf(o.shard.c_str(), "%u/%u", &index, &count) != 2 || count == 0 || index >= count)
            throw og::InputError("--shard '" + o.shard + "': expected i/N with 0 <= i < N");
        const std::string data = std::filesystem::absolute(o.data).lexically_normal().string();
        if (!std::filesystem::exists(data + "/forecasts.yaml"))
            throw og::InputError(data + "/forecasts.yaml: missing (run ompl_glider make-demo-data --forecasts --out " +
                                 data + ")");
        json rows = json::array();
        for (unsigned k = index; k < o.missions; k += count)
        {
            if (k < o.from)
                continue;
            const Candidate c = candidate(o.seed, k);
            json row = {{"mission", k},
                        {"start", {c.lon0, c.lat0}},
                        {"goal", {c.lon1, c.lat1}},
                        {"departure_day", c.departureDay}};
            try
            {
                const og::Scenario scenario =
                    og::loadScenarioFromString(scenarioText(c, data, o.timeLimit), "mission " + std::to_string(k), "");
                row["distance_km"] = (scenario.goal.position - scenario.start.position).head<2>().norm() / 1000.0;
                og::SimulateOptions base;
                base.follow = o.follow == "trims" ? og::FollowMode::Trims : og::FollowMode::Exports;
                base.replanTimeLimit = o.replanTimeLimit;
                // The four single-forecast ways plan without the ensembles.
                og::Scenario plain = scenario;
                plain.ensemble.reset();
                for (og::IssuedForecast &f : plain.forecasts)
                    f.ensemble.reset();
                // The oracle plans (and replans) on the truth itself: feasible missions are those it completes.
                og::Scenario oracle = plain;
                oracle.forecasts.clear();
                oracle.flow = scenario.truth;
                og::SimulateOptions oracleOptions = base, open = base, assimilate = base;
                oracleOptions.solve.timeLimit = o.oracleTimeLimit;
                oracleOptions.replanTimeLimit = o.oracleReplanTimeLimit;
                open.openLoop = true;
                assimilate.assimilateDac = true;
                // A way that cannot fly (its first plan fails on the forecast) has not arrived.
                using Way = std::tuple<const char *, const og::Scenario *, const og::SimulateOptions *>;
                std::vector<Way> ways{Way{"oracle", &oracle, &oracleOptions}, Way{"open_loop", &plain, &open},
                                      Way{"closed_loop", &plain, &base}, Way{"closed_loop_dac", &plain, &assimilate}};
                og::Scenario meanPlan = plain, robustOpen = scenario;
                og::SimulateOptions trimsOpen = open, robustTrimsOpen = open, robustClosed = base;
                og::SimulateOptions robustClosedDac = base;
                if (scenario.ensemble)
                {
                    meanPlan.forecasts.clear();
                    meanPlan.flow = scenario.ensemble->mean;
                    robustOpen.forecasts.clear();
                    trimsOpen.follow = og::FollowMode::Trims;
                    robustTrimsOpen.follow = og::FollowMode::Trims;
                    robustTrimsOpen.solve.timeLimit = o.ensembleTimeLimit;
                    robustClosed.solve.timeLimit = o.ensembleTimeLimit;
                    robustClosed.replanTimeLimit = o.ensembleReplanTimeLimit;
                    robustClosedDac = robustClosed;
                    robustClosedDac.assimilateDac = true;
                    // The control of the ensemble closed loop: the same time limits, one forecast.
                    ways.insert(ways.end(), {Way{"open_loop_mean", &meanPlan, &trimsOpen},
                                             Way{"open_loop_robust", &robustOpen, &robustTrimsOpen},
                                             Way{"closed_loop_robust", &scenario, &robustClosed},
                                             Way{"closed_loop_robust_dac", &scenario, &robustClosedDac},
                                             Way{"closed_loop_long", &plain, &robustClosed},
                                             Way{"closed_loop_long_dac", &plain, &robustClosedDac}});
                }
                for (const auto &[key, s, options] : ways)
                {
                    if (!o.ways.empty() && std::find(o.ways.begin(), o.ways.end(), key) == o.ways.end())
                        continue;
                    try
                    {
                        const og::SimulationResult r = og::simulateScenario(*s, *options);
                        row[key] = way(r);
                        row[key]["plan_energy_J"] = r.firstPlan.energy.total();
                        if (r.firstResult.contains("ensemble"))
                            row[key]["predicted_arrival"] = r.firstResult["ensemble"]["predicted_arrival"];
                    }
                    catch (const og::InputError &e)
                    {
                        row[key] = {{"arrived", false},
                                    {"end", "no_plan"},
                                    {"error", e.what()},
                                    {"replans", 0},
                                    {"wall_s", 0.0}};
                    }
                }
            }
            catch (const std::exception &e)
            {
                row["error"] = e.what();
            }
            std::cerr << "mission " << k << ": " << row.dump() << "\n";
            rows.push_back(row);
        }
        const json shard = {{"shard", o.shard},
                            {"missions", o.missions},
                            {"seed", o.seed},
                            {"follow", o.follow},
                            {"time_limit_s", o.timeLimit},
                            {"replan_time_limit_s", o.replanTimeLimit},
                            {"ensemble_time_limit_s", o.ensembleTimeLimit},
                            {"ensemble_replan_time_limit_s", o.ensembleReplanTimeLimit},
                            {"oracle_time_limit_s", o.oracleTimeLimit},
                            {"oracle_replan_time_limit_s", o.oracleReplanTimeLimit},
                            {"rows", rows}};
        og::writeFileAtomically(o.out + "/shard_" + std::to_string(index) + "_of_" + std::to_string(count) + ".json",
                                shard.dump(1) + "\n");
    }

    /** A table cell of a median ratio, "–" when no mission gave one (a way that never arrived). */
    std::string cell(double ratio)
    {
        return std::isfinite(ratio) ? og::formatNumber("%.3f | ", ratio) : std::string("– | ");
    }

    /** Wilson score interval (95%) of k successes in n. */
    std::pair<double, double> wilson(double k, double n)
    {
        if (n <= 0.0)
            return {0.0, 1.0};
        const double z = 1.959963984540054, p = k / n, d = 1.0 + z * z / n;
        const double centre = (p + z * z / (2.0 * n)) / d;
        const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / d;
        return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** The ensemble plan against the mean plan, open loop in the truth, and the calibration of its predicted
        arrival (Brier score and reliability table), into \a md; null when no mission has the ensemble ways. */
    json ensembleCalibration(const std::vector<const json *> &feasible, std::ostringstream &md)
    {
        std::vector<std::pair<double, bool>> forecasts;  // (predicted, arrived)
        std::vector<double> energyRatio;
        for (const json *row : feasible)
        {
            if (!row->contains("open_loop_robust") || !row->contains("open_loop_mean"))
                continue;
            const json &robust = row->at("open_loop_robust"), &mean = row->at("open_loop_mean");
            if (robust.contains("predicted_arrival"))
                forecasts.emplace_back(robust["predicted_arrival"].get<double>(), robust.value("arrived", false));
            if (robust.contains("plan_energy_J") && mean.contains("plan_energy_J") &&
                mean["plan_energy_J"].get<double>() > 0.0)
                energyRatio.push_back(robust["plan_energy_J"].get<double>() / mean["plan_energy_J"].get<double>());
        }
        if (forecasts.empty())
            return nullptr;
        double brier = 0.0, climatology = 0.0;
        for (const auto &[p, o] : forecasts)
        {
            brier += (p - (o ? 1.0 : 0.0)) * (p - (o ? 1.0 : 0.0));
            climatology += o ? 1.0 : 0.0;
        }
        const double n = static_cast<double>(forecasts.size());
        brier /= n;
        climatology /= n;
        const double reference = climatology * (1.0 - climatology);
        md << "\n**Ensemble plan against the mean plan** (both open loop by their trims in the truth): median plan "
              "energy ratio (ensemble / mean) "
           << og::formatNumber("%.3f", median(energyRatio)) << " over " << energyRatio.size() << " missions.\n\n"
           << "**Calibration** of the ensemble plan's predicted arrival against its open-loop arrival in the truth, "
           << forecasts.size() << " missions: Brier score " << og::formatNumber("%.3f", brier)
           << " (always predicting the observed rate " << og::formatNumber("%.3f", climatology) << " scores "
           << og::formatNumber("%.3f", reference) << ").\n\n"
           << "| predicted | missions | mean predicted | arrived |\n|---|---|---|---|\n";
        const std::vector<double> edges{0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0 + 1e-9};
        json bins = json::array();
        for (std::size_t b = 0; b + 1 < edges.size(); ++b)
        {
            double count = 0.0, predicted = 0.0, arrived = 0.0;
            for (const auto &[p, o] : forecasts)
                if (p >= edges[b] && p < edges[b + 1])
                {
                    count += 1.0;
                    predicted += p;
                    arrived += o ? 1.0 : 0.0;
                }
            md << og::formatNumber("| %.1f", edges[b]) << og::formatNumber("-%.1f | ", std::min(1.0, edges[b + 1]))
               << count << " | " << (count > 0 ? og::formatNumber("%.2f", predicted / count) : std::string("–"))
               << " | " << (count > 0 ? og::formatNumber("%.2f", arrived / count) : std::string("–")) << " |\n";
            bins.push_back({{"from", edges[b]},
                            {"to", std::min(1.0, edges[b + 1])},
                            {"missions", count},
                            {"mean_predicted", count > 0 ? json(predicted / count) : json(nullptr)},
                            {"arrived_rate", count > 0 ? json(arrived / count) : json(nullptr)}});
        }
        return {{"missions", forecasts.size()},
                {"brier", brier},
                {"climatology_brier", reference},
                {"median_energy_ratio_robust_over_mean", median(energyRatio)},
                {"reliability", bins}};
    }

    void runMerge(const std::vector<std::string> &dirs)
    {
        const std::string &dir = dirs.front();
        std::map<int, json> byMission;
        json settings = json::array();
        for (const std::string &from : dirs)
            for (const auto &entry : std::filesystem::directory_iterator(from))
            {
                const std::string name = entry.path().filename().string();
                if (name.rfind("shard_", 0) != 0 || entry.path().extension() != ".json")
                    continue;
                std::ifstream in(entry.path());
                json shard = json::parse(in);
                for (const json &row : shard["rows"])
                    byMission[row["mission"].get<int>()].update(row);
                shard.erase("rows");
                shard.erase("shard");
                shard["directory"] = from;
                if (std::find(settings.begin(), settings.end(), shard) == settings.end())
                    settings.push_back(shard);
            }
        if (byMission.empty())
            throw og::InputError(dir + ": no shard_*_of_*.json to merge");
        std::vector<json> rows;
        for (auto &[mission, row] : byMission)
            rows.push_back(std::move(row));
        std::vector<const json *> feasible;
        for (const json &row : rows)
            if (row.contains("oracle") && row["oracle"]["arrived"].get<bool>())
                feasible.push_back(&row);
        std::ostringstream md;
        md << "| way | arrived | rate (95% Wilson) | median energy / oracle | median time / oracle | replans per "
              "mission | wall per mission (s) |\n|---|---|---|---|---|---|---|\n";
        json table = json::array();
        for (const auto &[key, title] : wayTitles)
        {
            if (std::none_of(feasible.begin(), feasible.end(), [&](const json *row) { return row->contains(key); }))
                continue;
            // Over the feasible missions this way was flown in: merged runs may fly a way on a part of them.
            double arrived = 0.0, n = 0.0;
            std::vector<double> energy, time, replans, wall;
            for (const json *row : feasible)
            {
                if (!row->contains(key))
                    continue;
                n += 1.0;
                const json &w = row->at(key), &oracle = row->at("oracle");
                replans.push_back(w.value("replans", 0.0));
                wall.push_back(w.value("wall_s", 0.0));
                if (!w.value("arrived", false))
                    continue;
                arrived += 1.0;
                energy.push_back(w["energy_J"].get<double>() / oracle["energy_J"].get<double>());
                time.push_back(w["duration_s"].get<double>() / oracle["duration_s"].get<double>());
            }
            const auto [lo, hi] = wilson(arrived, n);
            md << "| " << title << " | " << arrived << " / " << n << " | "
               << og::formatNumber("%.1f %%", 100.0 * arrived / std::max(1.0, n))
               << og::formatNumber(" [%.1f, ", 100.0 * lo) << og::formatNumber("%.1f] | ", 100.0 * hi)
               << cell(median(energy)) << cell(median(time)) << og::formatNumber("%.1f | ", median(replans))
               << og::formatNumber("%.0f |\n", median(wall));
            table.push_back({{"way", key},
                             {"arrived", arrived},
                             {"feasible", n},
                             {"rate", arrived / std::max(1.0, n)},
                             {"wilson95", {lo, hi}},
                             {"median_energy_over_oracle", median(energy)},
                             {"median_time_over_oracle", median(time)},
                             {"median_replans", median(replans)},
                             {"median_wall_s", median(wall)}});
        }
        std::size_t errors = 0;
        // The oracle replans under a time limit too: a mission it misses that another way completes was feasible,
        // and the rates above leave it out.
        std::vector<std::string> oracleMissed;
        for (const json &row : rows)
        {
            errors += row.contains("error");
            if (!row.contains("oracle") || row["oracle"]["arrived"].get<bool>())
                continue;
            std::string arrivedBy;
            for (const auto &[key, title] : wayTitles)
                if (row.contains(key) && row[key].value("arrived", false))
                    arrivedBy += (arrivedBy.empty() ? "" : ", ") + key;
            if (!arrivedBy.empty())
                oracleMissed.push_back(std::to_string(row["mission"].get<int>()) + " (" + arrivedBy + ")");
        }
        md << "\n"
           << feasible.size() << " of " << rows.size() << " sampled missions are feasible (the oracle arrives); "
           << errors << " could not be set up. Ratios are over the missions where both that way and the oracle "
           << "arrive.\n";
        if (!oracleMissed.empty())
        {
            md << "\nThe oracle missed " << oracleMissed.size()
               << (oracleMissed.size() == 1 ? " mission that another way completed, so it was feasible but is"
                                            : " missions that another way completed, so they were feasible but are")
               << " left out above:";
            for (std::size_t i = 0; i < oracleMissed.size(); ++i)
                md << (i ? "; " : " ") << oracleMissed[i];
            md << ".\n";
        }
        const json calibration = ensembleCalibration(feasible, md);
        og::writeFileAtomically(dir + "/study.md", md.str());
        og::writeFileAtomically(
            dir + "/study.json",
            json{{"settings", settings}, {"table", table}, {"calibration", calibration}, {"rows", rows}}.dump(1) +
                "\n");
        std::cout << md.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"closed-loop study: missions in the demo EAC domain flown four ways in the demo truth"};
    Options o;
    o.data = std::string(OMPL_GLIDER_SOURCE_DIR) + "/out/demo-forecasts";
    app.add_option("--out", o.out, "Output directory of the shard files");
    app.add_option("--data", o.data, "make-demo-data --forecasts directory (default: out/demo-forecasts)");
    app.add_option("--missions", o.missions, "Missions sampled (default 120)");
    app.add_option("--from", o.from, "Skip the missions before this one (to extend a study run)");
    app.add_option("--seed", o.seed, "Seed of the missions");
    app.add_option("--shard", o.shard, "This shard i/N (missions k with k mod N = i)");
    app.add_option("--time-limit", o.timeLimit, "First plan's time limit (s)");
    app.add_option("--replan-time-limit", o.replanTimeLimit, "Each replan's time limit (s)");
    app.add_option("--ensemble-time-limit", o.ensembleTimeLimit, "An ensemble search's first plan time limit (s)");
    app.add_option("--ensemble-replan-time-limit", o.ensembleReplanTimeLimit,
                   "An ensemble search's time limit at each replan (s)");
    app.add_option("--oracle-time-limit", o.oracleTimeLimit, "The oracle's first plan time limit (s)");
    app.add_option("--oracle-replan-time-limit", o.oracleReplanTimeLimit, "The oracle's time limit at each replan (s)");
    app.add_option("--follow", o.follow, "exports or trims")->check(CLI::IsMember({"exports", "trims"}));
    app.add_option("--merge", o.merge, "Merge the shard files of these directories (the first gets study.md)");
    app.add_option("--ways", o.ways, "Fly only these ways (default: every way the data allows)")
        ->delimiter(',')
        ->check(CLI::IsMember(
            []
            {
                std::vector<std::string> keys;
                for (const auto &[key, title] : wayTitles)
                    keys.push_back(key);
                return keys;
            }()));
    app.add_option("--scenario", o.scenario, "Print mission K's scenario (YAML) and exit, to fly it by hand");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    try
    {
        if (o.scenario >= 0)
            std::cout << scenarioText(candidate(o.seed, static_cast<unsigned>(o.scenario)),
                                      std::filesystem::absolute(o.data).lexically_normal().string(), o.timeLimit);
        else if (!o.merge.empty())
            runMerge(o.merge);
        else
        {
            if (o.out.empty())
                throw og::InputError("--out is required");
            runShard(o);
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "closed_loop_study: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
