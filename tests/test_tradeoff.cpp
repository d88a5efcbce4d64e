// The mission layer's arrival deadline, energy-time front and best departure for energy (app/Tradeoff.hpp), on a
// 900 m glide east in still water and in a tide (a current the same everywhere that oscillates in time):
// - a deadline earlier than the least-energy plan's arrival: the plan arrives in time, costs at least the
//   unconstrained least energy, passes the independent consistency check with the true hotel load, and the front is
//   monotone (less time never costs less energy);
// - a deadline no glider can meet (shorter than the distance over the top ground speed): a one-line refusal naming
//   the fastest plan, which is itself no faster than that physical bound, and the summary's deadline line says so
//   (a met deadline's line says it is met);
// - the best departure in a window: the least energy of the same departures planned one by one (brute force), and
//   the departure whose flight the tide helps most (closed form).
#define BOOST_TEST_MODULE tradeoff
#include <boost/test/unit_test.hpp>

#include <boost/math/constants/constants.hpp>
#include <chrono>
#include <cmath>
#include "ompl_glider/app/ScenarioSummary.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/app/Tradeoff.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/util/Format.hpp"

using namespace ompl::glider;

namespace
{
    constexpr double pi = boost::math::double_constants::pi;
    constexpr double kAmplitude = 0.15;  // m/s, east
    constexpr double kPeriod = 12000.0;  // s: a flight of ~3000 s sees a quarter of it

    std::string scenarioText(const std::string &flow, const std::string &goalExtra, const std::string &top)
    {
        return "name: tradeoff\n"
               "vehicle: {type: glider}\n"
               "flow: " +
               flow + "\n" + top +
               "bounds: {x: [0, 1000], y: [-50, 50], z: [0, 200]}\n"
               "start: {x: 50, y: 0, z: 5, glide_angle_deg: -20, heading_deg: 0, ballast: full}\n"
               "goal: {x: 950, y: 0, z: 5, tolerance_m: 2.0" +
               goalExtra +
               "}\n"
               "objective: energy\n"
               "planner: {name: TrimFMT, time_limit_s: 60, seed: 1,\n"
               "          params: {sampler: random, num_positions: 200, max_batches: 2, threads: 2}}\n";
    }

    Mission mission(const std::string &flow, const std::string &goalExtra = "", const std::string &top = "")
    {
        return makeMission(loadScenarioFromString(scenarioText(flow, goalExtra, top), "tradeoff.yaml", "."));
    }

    std::string tide()
    {
        return "{type: tide, amplitude: [" + std::to_string(kAmplitude) + ", 0], period: " + std::to_string(kPeriod) +
               "}";
    }

    double arrival(const Plan &plan)
    {
        return plan.departureTime + plan.duration();
    }

    /** True if one of the outcome's summary notes starts with \a head and contains \a part. */
    bool hasNote(const MissionOutcome &outcome, const std::string &head, const std::string &part)
    {
        for (const std::string &note : outcome.notes)
            if (note.rfind(head, 0) == 0 && note.find(part) != std::string::npos)
                return true;
        return false;
    }

    void requireMonotone(const std::vector<TradeoffPoint> &front)
    {
        for (std::size_t i = 1; i < front.size(); ++i)
        {
            BOOST_TEST(front[i].durationS > front[i - 1].durationS);
            BOOST_TEST(front[i].energyJ < front[i - 1].energyJ);
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_deadline_before_the_least_energy_arrival_costs_energy_and_is_met)
{
    const Mission free = mission("{type: none}");
    const Plan unconstrained = solveMission(free);
    BOOST_REQUIRE_MESSAGE(unconstrained.solved, unconstrained.failureReason);
    const double deadline = unconstrained.departureTime + 0.8 * unconstrained.duration();
    const Mission bounded = mission("{type: none}", ", arrive_by_s: " + std::to_string(deadline));
    const MissionOutcome outcome = planMission(bounded);
    const Plan &plan = outcome.plan;
    BOOST_REQUIRE_MESSAGE(plan.solved, plan.failureReason);
    BOOST_TEST_MESSAGE("unconstrained " << unconstrained.energy.total() << " J in " << unconstrained.duration()
                                        << " s; by " << deadline << " s: " << plan.energy.total() << " J in "
                                        << plan.duration() << " s at " << plan.stats.get(PlanStat::TimePrice) << " W");
    BOOST_TEST(arrival(plan) <= deadline);
    BOOST_TEST(plan.energy.total() >= unconstrained.energy.total());
    // The energy is the true one: the independent check recomputes it with the scenario's own hotel load.
    const PlanCheckReport check = checkMissionPlan(plan, bounded);
    BOOST_TEST(check.ok(), check.summary());
    BOOST_TEST(std::abs(check.recomputedEnergy.total() - plan.energy.total()) <= 1e-6 * plan.energy.total());
    const std::vector<TradeoffPoint> &front = outcome.extras.front;
    BOOST_REQUIRE_GE(front.size(), 2u);
    requireMonotone(front);
    // The slowest point is the unconstrained plan (price 0), and the chosen plan is the cheapest in time.
    BOOST_TEST(front.back().priceW == 0.0);
    BOOST_TEST(std::abs(front.back().energyJ - unconstrained.energy.total()) <= 1e-9 * unconstrained.energy.total());
    for (const TradeoffPoint &p : front)
        if (p.arrivalS <= deadline)
            BOOST_TEST(p.energyJ >= plan.energy.total() - 1e-9);
    // The summary says the deadline is met, and the scenario's summary names it.
    BOOST_TEST(hasNote(outcome, "arrive by  t = ", ": met, arriving at t = "));
    const std::string summary = summarizeScenario(loadScenarioFromString(
        scenarioText("{type: none}", ", arrive_by_s: " + std::to_string(deadline), ""), "tradeoff.yaml", "."));
    BOOST_TEST(summary.find(formatNumber("arrive by t = %.0f s", deadline)) != std::string::npos, summary);
}

BOOST_AUTO_TEST_CASE(an_impossible_deadline_names_the_fastest_plan)
{
    const Mission free = mission("{type: none}");
    // No flight is faster than the distance to the goal's edge at the glider's top horizontal speed.
    const double fastest = (900.0 - 2.0) / free.glider.maxHorizontalSpeed();
    const Mission bounded = mission("{type: none}", ", arrive_by_s: " + std::to_string(0.5 * fastest));
    const MissionOutcome outcome = planMission(bounded);
    BOOST_TEST(!outcome.plan.solved);
    BOOST_TEST(outcome.plan.failureReason.rfind("no plan arrives by t = ", 0) == 0, outcome.plan.failureReason);
    BOOST_TEST(outcome.plan.failureReason.find("the fastest takes") != std::string::npos);
    // Half the top speed's time is below the planner's duration bound, which proves it at the first solve.
    BOOST_TEST(outcome.plan.failureReason.find("none can, every flight takes at least") != std::string::npos,
               outcome.plan.failureReason);
    BOOST_TEST(hasNote(outcome, "deadline   departing at t = 0 s: ", "1 solves at time prices up to 0 W"));
    BOOST_TEST(outcome.plan.failureReason.find('\n') == std::string::npos);
    BOOST_TEST(outcome.plan.duration() >= fastest);
    requireMonotone(outcome.extras.front);
    // The summary (summary.txt prints the notes) says it is not met, and why.
    BOOST_TEST(hasNote(outcome, "arrive by  t = ", ": NOT MET; no plan arrives by t = "));
    BOOST_TEST(hasNote(outcome, "arrive by  t = ", outcome.plan.failureReason));
}

BOOST_AUTO_TEST_CASE(a_deadline_search_keeps_the_time_limit_for_the_whole_command)
{
    // No batch limit: every solve would run to its time limit, and an impossible deadline makes the search try
    // price after price. Measured after the stop, the whole search overshoots the 4 s limit by no more than its
    // solves' stops (a few polls each), with slack for a loaded machine.
    const Mission free = mission("{type: none}");
    const double fastest = (900.0 - 2.0) / free.glider.maxHorizontalSpeed();
    std::string text = scenarioText("{type: none}", ", arrive_by_s: " + std::to_string(0.5 * fastest), "");
    const std::string limited = "max_batches: 2, ", limit = "time_limit_s: 60";
    text.erase(text.find(limited), limited.size());
    text.replace(text.find(limit), limit.size(), "time_limit_s: 4");
    const Mission bounded = makeMission(loadScenarioFromString(text, "tradeoff.yaml", "."));
    const auto started = std::chrono::steady_clock::now();
    const MissionOutcome outcome = planMission(bounded);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    BOOST_TEST_MESSAGE("deadline search in " << seconds << " s of 4 s");
    BOOST_TEST(seconds - 4.0 < 2.0);
    BOOST_TEST(!outcome.plan.solved);
    BOOST_TEST(outcome.plan.failureReason.find("no plan arrives by t = ") != std::string::npos,
               outcome.plan.failureReason);
    BOOST_TEST(hasNote(outcome, "deadline   departing at t = 0 s: ", " of 4.0 s; "));
}

BOOST_AUTO_TEST_CASE(the_best_departure_is_the_cheapest_of_the_window_and_rides_the_tide)
{
    const Mission windowed = mission(tide(), "", "departure_window_s: [0, " + std::to_string(kPeriod) + "]\n");
    std::string why;
    const std::vector<double> departures = departureCandidates(windowed, &why);
    BOOST_TEST_MESSAGE(why);
    BOOST_REQUIRE_EQUAL(departures.size(), 9u);  // an analytic flow: the window / 8
    const MissionOutcome outcome = planMission(windowed);
    BOOST_REQUIRE_MESSAGE(outcome.plan.solved, outcome.plan.failureReason);
    BOOST_REQUIRE_EQUAL(outcome.extras.departures.size(), departures.size());
    // Brute force: every departure planned on its own.
    double cheapest = std::numeric_limits<double>::infinity(), best = -1.0, duration = 0.0;
    for (const double d : departures)
    {
        Mission one = windowed;
        one.departureTime = d;
        one.departureWindow.reset();
        const Plan plan = solveMission(one);
        if (plan.solved && plan.energy.total() < cheapest)
        {
            cheapest = plan.energy.total();
            best = d;
            duration = plan.duration();
        }
    }
    BOOST_TEST(outcome.plan.departureTime == best);
    BOOST_TEST(std::abs(outcome.plan.energy.total() - cheapest) <= 1e-9 * cheapest);
    // The tide's eastward drift over a flight of that duration, sin(2 pi (d + T) / P) - sin(2 pi d / P) in closed
    // form, is largest at the departure chosen (or a neighbour of it: the duration itself depends on the departure).
    auto drift = [&](double d)
    { return std::sin(2.0 * pi * (d + duration) / kPeriod) - std::sin(2.0 * pi * d / kPeriod); };
    double top = -1e9, argTop = 0.0;
    for (const double d : departures)
        if (drift(d) > top)
        {
            top = drift(d);
            argTop = d;
        }
    BOOST_TEST_MESSAGE("chosen departure " << best << " s, the tide's best " << argTop << " s");
    BOOST_TEST(std::abs(best - argTop) <= kPeriod / 8.0 + 1e-9);
    BOOST_TEST(drift(best) > 0.0);
}

BOOST_AUTO_TEST_CASE(a_static_flow_plans_one_departure)
{
    const Mission windowed = mission("{type: none}", "", "departure_window_s: [0, 5000]\n");
    std::string why;
    BOOST_TEST(departureCandidates(windowed, &why) == std::vector<double>{0.0});
    BOOST_TEST(why.find("static") != std::string::npos);
}
