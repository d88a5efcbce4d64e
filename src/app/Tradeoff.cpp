#include "ompl_glider/app/Tradeoff.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include "ompl_glider/app/Ensemble.hpp"
#include "ompl_glider/app/Replay.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/util/Clock.hpp"
#include "ompl_glider/util/Format.hpp"
#include "ompl_glider/util/Interrupt.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** Growth of the time price while no plan arrives in time, how often it may grow, and the bisection
                steps after: at most 1 + 6 + 4 solves per departure. */
            constexpr double priceGrowth = 4.0;
            constexpr int priceGrowthSteps = 6;
            constexpr int priceBisections = 4;
            /** Most departures a best-departure search plans. */
            constexpr int maxDepartures = 9;
            /** Shares of a deadline search's wall-time budget: the first solve's, each later solve's share of what is
                left, and the least left worth another solve. */
            constexpr double firstShare = 0.4, laterShare = 0.35, leastShare = 0.05;

            using Clock = std::chrono::steady_clock;

            double arrival(const Plan &plan)
            {
                return plan.departureTime + plan.duration();
            }

            std::string secondsAndHours(double seconds)
            {
                return formatNumber("%.0f s", seconds) + formatNumber(" (%.2f h)", seconds / 3600.0);
            }

            std::string hours(double seconds)
            {
                return "t = " + secondsAndHours(seconds);
            }

            /** A plan and its replay. */
            struct Solved
            {
                Plan plan;
                PlanReplay replay;
            };

            /** solveMission with the hotel load raised by \a price (W), the plan's hotel energy recounted with the
                true load (the other terms do not depend on it), within \a timeLimit (s) when given. */
            Solved solvePriced(const Mission &mission, double price, std::optional<double> timeLimit = std::nullopt)
            {
                Mission priced = mission;
                priced.energy.hotelW += price;
                if (timeLimit)
                    priced.timeLimit = *timeLimit;
                Solved s;
                s.plan = solveMission(priced, &s.replay);
                // The limit the command keeps is the mission's; a solve's share of it depends on the clock.
                s.plan.stats.set(PlanStat::TimeLimit, mission.timeLimit);
                if (price > 0.0)
                {
                    const EnergyModel energy = mission.energyModel();
                    s.plan.energy.hotel = 0.0;
                    for (const PlanSegment &segment : s.plan.segments)
                        s.plan.energy.hotel += energy.hotel(segment.duration).hotel;
                    // The planner's bound is on the priced cost, not on the energy.
                    s.plan.stats.erase(PlanStat::EnergyLowerBound);
                    s.plan.stats.set(PlanStat::TimePrice, price);
                }
                return s;
            }

            /** The least-energy plan of one departure arriving by the mission's deadline, and the front. */
            struct DeadlineResult
            {
                Solved best;
                std::vector<TradeoffPoint> front;
                int solves{0};
                double topPrice{0.0};
                /** Whether the budget ended the price search before its highest price. */
                bool cut{false};
                /** Whether the duration bound proved the deadline unmeetable, so no price was tried. */
                bool proven{false};
                /** Wall time (s) of the search. */
                double seconds{0.0};
            };

            /** The least-energy plan by the deadline within \a budget (s) of wall time in all: the first solve takes
                a share of it, each later one a share of what is left, and the search ends when too little is left
                for a solve to say anything. */
            DeadlineResult planByDeadline(const Mission &mission, double budget)
            {
                DeadlineResult r;
                const double deadline = *mission.arriveBy;
                const auto started = Clock::now();
                auto left = [&] { return budget - secondsSince(started); };
                const bool priced =
                    mission.objective == ObjectiveKind::Energy && mission.vehicle == VehicleKind::Glider;
                std::optional<Solved> onTime, fastest;
                // Counts a solve and keeps it on the front, as the fastest and as the cheapest in time; true when it
                // arrives in time.
                auto record = [&](Solved s, double price)
                {
                    ++r.solves;
                    r.topPrice = std::max(r.topPrice, price);
                    if (!s.plan.solved)
                        return false;
                    r.front.push_back({price, s.plan.energy.total(), s.plan.duration(), arrival(s.plan)});
                    const bool inTime = arrival(s.plan) <= deadline;
                    if (!fastest || s.plan.duration() < fastest->plan.duration())
                        fastest = s;
                    if (inTime && (!onTime || s.plan.energy.total() < onTime->plan.energy.total()))
                        onTime = s;
                    return inTime;
                };
                // A priced solve is a full plan at another trade, so a third of the rest is enough for each; the
                // price-free first one takes 40 %, since it is the answer whenever the deadline is easy.
                auto run = [&](double price)
                { return record(solvePriced(mission, price, laterShare * left()), price); };
                Solved first = solvePriced(mission, 0.0, firstShare * budget);
                if (!first.plan.solved)
                {
                    ++r.solves;
                    r.best = std::move(first);
                    r.seconds = secondsSince(started);
                    return r;
                }
                // The planner's duration bound holds for every plan: past the deadline, no price can meet it.
                const double durationBound = first.plan.stats.has(PlanStat::DurationLowerBound)
                                                 ? first.plan.stats.get(PlanStat::DurationLowerBound)
                                                 : 0.0;
                r.proven = mission.departureTime + durationBound > deadline;
                if (!record(first, 0.0) && priced && !r.proven)
                {
                    // The price at which an hour costs what the plan's average power is: the scale of the trade.
                    double late = 0.0;
                    double early = std::max(mission.energy.hotelW, first.plan.energy.total() / first.plan.duration());
                    bool found = false;
                    auto more = [&] { return !interruptRequested() && left() > leastShare * budget; };
                    int k = 0;
                    for (; k <= priceGrowthSteps && more(); ++k, early *= priceGrowth)
                    {
                        if ((found = run(early)))
                            break;
                        late = early;
                    }
                    r.cut = !found && k <= priceGrowthSteps;
                    for (int k = 0; found && k < priceBisections && more(); ++k)
                    {
                        const double mid = late > 0.0 ? std::sqrt(late * early) : early / priceGrowth;
                        if (run(mid))
                            early = mid;
                        else
                            late = mid;
                    }
                }
                if (onTime)
                    r.best = *onTime;
                else
                {
                    r.best = *fastest;
                    r.best.plan.solved = false;
                    r.best.plan.approximate = true;
                    r.best.plan.failureReason =
                        std::string(r.cut ? "within the time limit, " : "") + "no plan arrives by " + hours(deadline) +
                        (r.proven ? "; none can, every flight takes at least " + secondsAndHours(durationBound) +
                                        " (the currents near any route at the top speed)"
                                  : std::string()) +
                        "; the fastest takes " + secondsAndHours(fastest->plan.duration()) + ", arriving at " +
                        hours(arrival(fastest->plan));
                }
                r.front = nondominated(std::move(r.front));
                r.seconds = secondsSince(started);
                return r;
            }

            /** Whether the plan chosen arrives by the deadline, for the summary. */
            std::string deadlineVerdict(const Plan &plan, double deadline)
            {
                const std::string head = "arrive by  " + hours(deadline) + ": ";
                if (!plan.solved)
                    return head + "NOT MET; " + plan.failureReason;
                return head + "met, arriving at " + hours(arrival(plan)) + ", " +
                       secondsAndHours(deadline - arrival(plan)) + " early";
            }

            DepartureTrial trialOf(const Plan &plan)
            {
                return {plan.departureTime, plan.solved, plan.solved ? plan.energy.total() : 0.0,
                        plan.solved ? plan.duration() : 0.0};
            }
        }  // namespace

        std::vector<TradeoffPoint> nondominated(std::vector<TradeoffPoint> points)
        {
            std::sort(points.begin(), points.end(),
                      [](const TradeoffPoint &a, const TradeoffPoint &b)
                      { return a.durationS != b.durationS ? a.durationS < b.durationS : a.energyJ < b.energyJ; });
            std::vector<TradeoffPoint> front;
            for (const TradeoffPoint &p : points)
                if (front.empty() || p.energyJ < front.back().energyJ)
                    front.push_back(p);
            return front;
        }

        std::vector<double> departureCandidates(const Mission &mission, std::string *why)
        {
            const auto [earliest, latest] = *mission.departureWindow;
            const double width = latest - earliest;
            auto say = [why](const std::string &text)
            {
                if (why)
                    *why = text;
            };
            if (!mission.flow->isTimeVarying() || !(width > 0.0))
            {
                say(mission.flow->isTimeVarying() ? "a window of one instant"
                                                  : "the flow is static, so every departure plans alike: the earliest");
                return {earliest};
            }
            double step = width / (maxDepartures - 1);
            std::string basis = "the window / " + std::to_string(maxDepartures - 1);
            if (const auto *grid = dynamic_cast<const GriddedFlow *>(mission.flow.get());
                grid && grid->times().size() > 1)
            {
                double fieldStep = std::numeric_limits<double>::infinity();
                for (std::size_t i = 1; i < grid->times().size(); ++i)
                    fieldStep = std::min(fieldStep, grid->times()[i] - grid->times()[i - 1]);
                if (fieldStep >= step)
                {
                    step = fieldStep;
                    basis = "the forecast's time step";
                }
                else
                    basis += " (the forecast's " + formatNumber("%.0f s", fieldStep) + " step would give more than " +
                             std::to_string(maxDepartures) + ")";
            }
            const int intervals = std::max(1, static_cast<int>(std::floor(width / step + 1e-9)));
            std::vector<double> out;
            for (int i = 0; i <= intervals; ++i)
                out.push_back(earliest + step * i);
            if (latest - out.back() > 1e-6 * std::max(1.0, width))
                out.push_back(latest);
            say(std::to_string(out.size()) + " departures " + formatNumber("%.0f s", step) + " apart (" + basis + ")");
            return out;
        }

        MissionOutcome planMission(const Mission &mission)
        {
            MissionOutcome outcome;
            if (mission.ensemble)
            {
                EnsembleOutcome robust = planOnEnsemble(mission);
                outcome.plan = std::move(robust.plan);
                outcome.notes = std::move(robust.notes);
                outcome.plannedIn = std::move(robust.plannedIn);
                outcome.extras.ensemble = std::move(robust.report);
                return outcome;
            }
            const bool window = mission.departureWindow && mission.objective == ObjectiveKind::Energy;
            if (!window && !mission.arriveBy)
            {
                PlanReplay replay;
                outcome.plan = solveMission(mission, &replay);
                outcome.extras.replay = std::move(replay.track);
                return outcome;
            }
            std::vector<double> departures{mission.departureTime};
            if (window)
            {
                std::string why;
                departures = departureCandidates(mission, &why);
                outcome.notes.push_back("departures " + why);
            }
            std::optional<Solved> best;
            // A deadline search keeps the mission's time limit for the whole command, shared by the departures.
            const auto started = Clock::now();
            for (std::size_t index = 0; index < departures.size(); ++index)
            {
                const double departure = departures[index];
                if (interruptRequested())
                    break;
                Mission one = mission;
                one.departureTime = departure;
                if (window)
                    one.departureWindow.reset();
                Solved s;
                if (mission.arriveBy)
                {
                    const double budget = std::max(0.0, mission.timeLimit - secondsSince(started)) /
                                          static_cast<double>(departures.size() - index);
                    DeadlineResult r = planByDeadline(one, budget);
                    outcome.notes.push_back(formatNumber("deadline   departing at t = %.0f s: ", departure) +
                                            std::to_string(r.solves) + " solves at time prices up to " +
                                            formatNumber("%.3g W", r.topPrice) + formatNumber(" in %.1f s", r.seconds) +
                                            formatNumber(" of %.1f s; ", budget) +
                                            (r.best.plan.solved ? "arrives in time" : r.best.plan.failureReason));
                    // The front belongs to the departure that wins.
                    if (!best || (r.best.plan.solved &&
                                  (!best->plan.solved || r.best.plan.energy.total() < best->plan.energy.total())))
                        outcome.extras.front = r.front;
                    s = std::move(r.best);
                }
                else
                    s = solvePriced(one, 0.0);
                if (window)
                    outcome.extras.departures.push_back(trialOf(s.plan));
                const bool better = !best || (s.plan.solved && !best->plan.solved) ||
                                    (s.plan.solved == best->plan.solved &&
                                     (s.plan.solved ? s.plan.energy.total() < best->plan.energy.total()
                                                    : s.plan.duration() < best->plan.duration()));
                if (better)
                    best = std::move(s);
            }
            if (!best)
                best = solvePriced(mission, 0.0);
            outcome.plan = std::move(best->plan);
            outcome.extras.replay = std::move(best->replay.track);
            outcome.extras.arriveBy = mission.arriveBy;
            if (mission.arriveBy)
                outcome.notes.push_back(deadlineVerdict(outcome.plan, *mission.arriveBy));
            if (window)
                outcome.notes.push_back(formatNumber("departure  t = %.0f s chosen: the least energy of the window",
                                                     outcome.plan.departureTime));
            return outcome;
        }
    }  // namespace glider
}  // namespace ompl
