#include "ompl_glider/app/Ensemble.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/flow/EnsembleMean.hpp"
#include "ompl_glider/util/Clock.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"
#include "ompl_glider/util/Interrupt.hpp"
#include "ompl_glider/util/ThreadPool.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** Most plans a search makes: each costs a full solve, and by the fifth drop the mean is of a few
                members that one plan rarely serves better than a trimmed mean of more. */
            constexpr std::size_t maxCandidates = 5;

            double objectiveValue(const EnsembleCandidate &c, ObjectiveKind objective)
            {
                return objective == ObjectiveKind::Time ? c.duration : c.energy;
            }

            /** How far a replay ends from the goal, a grounding or a replay that left the member's window the
                farthest of all. */
            double miss(const MemberReplay &r)
            {
                return r.grounded || !std::isfinite(r.goalDistance) ? std::numeric_limits<double>::infinity()
                                                                    : r.goalDistance;
            }

            double medianMiss(const EnsembleCandidate &c, const std::vector<std::size_t> &which)
            {
                std::vector<double> misses;
                for (std::size_t k : which)
                    misses.push_back(miss(c.members[k]));
                std::nth_element(misses.begin(), misses.begin() + misses.size() / 2, misses.end());
                return misses[misses.size() / 2];
            }

            /** True if \a a is the better choice than \a b by the rule of planOnEnsemble(). */
            bool better(const EnsembleCandidate &a, const EnsembleCandidate &b,
                        const std::vector<std::size_t> &planning, ObjectiveKind objective)
            {
                const std::size_t na = a.arrivals(planning), nb = b.arrivals(planning);
                if (na != nb)
                    return na > nb;
                if (na == 0)
                    return medianMiss(a, planning) < medianMiss(b, planning);
                return objectiveValue(a, objective) < objectiveValue(b, objective);
            }

            std::string memberList(const std::vector<std::size_t> &members)
            {
                std::string out;
                for (std::size_t k : members)
                    out += (out.empty() ? "" : ", ") + std::to_string(k);
                return out;
            }
        }  // namespace

        MemberReplay replayInMember(const Plan &plan, const FlowField &member, const Mission &mission)
        {
            MemberReplay out;
            if (plan.waypoints.size() < 2)
            {
                out.goalDistance = std::numeric_limits<double>::quiet_NaN();
                return out;
            }
            try
            {
                PlanReplay replay = replayPlan(plan, member, mission);
                out.goalDistance = replay.goalDistance;
                out.grounded = replay.grounded;
                out.arrived =
                    !replay.grounded && replay.goalDistance <= mission.goal.tolerance + arrivalAllowance(plan);
                out.track = std::move(replay.track);
            }
            catch (const OutOfDomainError &)
            {
                out.goalDistance = std::numeric_limits<double>::quiet_NaN();
            }
            return out;
        }

        std::string ensembleTable(const EnsembleReport &report)
        {
            auto cell = [](const MemberReplay &r)
            {
                const std::string miss = std::isfinite(r.goalDistance) ? formatNumber("%9.0f m", r.goalDistance)
                                                                       : std::string("        ? m");
                return std::string(r.arrived ? "arrives " : r.grounded ? "grounds " : "misses  ") + miss;
            };
            std::string out =
                "  members     open loop in each member (end to goal):\n"
                "              member  role      chosen plan          mean plan            source\n";
            for (std::size_t k = 0; k < report.chosen.members.size(); ++k)
            {
                const bool held = std::find(report.heldOut.begin(), report.heldOut.end(), k) != report.heldOut.end();
                out += formatNumber("              %6.0f  ", static_cast<double>(k)) +
                       (held ? "held out  " : "planning  ") + cell(report.chosen.members[k]) + "  " +
                       cell(report.meanPlan.members[k]) + "  " +
                       (k < report.sources.size() ? report.sources[k] : std::string()) + "\n";
            }
            return out;
        }

        EnsembleOutcome planOnEnsemble(const Mission &mission)
        {
            if (!mission.ensemble || mission.ensemble->members.empty())
                throw InputError(mission.where("flow.ensemble") + "the mission has no forecast ensemble");
            if (mission.arriveBy)
                throw InputError(mission.where("goal.arrive_by_s") +
                                 "an arrival deadline is not searched across ensemble members; remove one of the two");
            if (mission.departureWindow)
                throw InputError(mission.where("departure_window_s") +
                                 "a departure window is not searched across ensemble members; remove one of the two");
            const std::vector<FlowFieldPtr> members(mission.ensemble->members.begin(), mission.ensemble->members.end());
            const std::size_t count = members.size();
            const std::size_t planningCount =
                mission.ensembleSpec.planMembers == 0 ? count : mission.ensembleSpec.planMembers;
            if (planningCount > count)
                throw InputError(mission.where("ensemble.plan_members") + "asks for " + std::to_string(planningCount) +
                                 " planning members of " + std::to_string(count));

            EnsembleOutcome outcome;
            EnsembleReport &report = outcome.report;
            report.sources = mission.ensemble->sources;
            report.minArrival = mission.ensembleSpec.minArrival;
            for (std::size_t k = 0; k < count; ++k)
                (k < planningCount ? report.planning : report.heldOut).push_back(k);
            const std::size_t budgetPlans = std::min(maxCandidates, planningCount);
            outcome.notes.push_back(
                "ensemble   " + std::to_string(count) + " members (" + std::to_string(planningCount) + " planning" +
                (report.heldOut.empty() ? "" : ", " + std::to_string(report.heldOut.size()) + " held out") +
                "); up to " + std::to_string(budgetPlans) + " plans on trimmed means, " +
                formatNumber("%.1f s", mission.timeLimit / static_cast<double>(budgetPlans)) + " or more each");

            const auto started = std::chrono::steady_clock::now();
            std::vector<EnsembleCandidate> candidates;
            std::vector<Plan> plans;
            std::vector<FlowFieldPtr> flows;
            std::vector<std::size_t> basis = report.planning;
            while (candidates.size() < budgetPlans && !basis.empty() && !interruptRequested())
            {
                const double left = mission.timeLimit - secondsSince(started);
                if (!candidates.empty() && left <= 0.0)
                    break;
                Mission one = mission;
                one.ensemble.reset();
                std::vector<double> weights(count, 0.0);
                for (std::size_t k : basis)
                    weights[k] = 1.0;
                one.flow = ensembleMean(members, weights);
                one.timeLimit = std::max(0.0, left) / static_cast<double>(budgetPlans - candidates.size());
                Plan plan = solveMission(one);

                EnsembleCandidate c;
                c.basis = basis;
                c.solved = plan.solved;
                c.energy = plan.energy.total();
                c.duration = plan.duration();
                c.members.resize(count);
                parallelRun(count, 0,
                            [&](std::size_t k) { c.members[k] = replayInMember(plan, *members[k], mission); });
                const bool servesAll = c.arrivals(report.planning) == planningCount;
                // Drop the basis member the plan misses farthest: it pulls the mean away from the others.
                std::size_t worst = count;
                double worstMiss = -1.0;
                for (std::size_t k : basis)
                    if (!c.members[k].arrived && miss(c.members[k]) > worstMiss)
                    {
                        worstMiss = miss(c.members[k]);
                        worst = k;
                    }
                candidates.push_back(std::move(c));
                plans.push_back(std::move(plan));
                flows.push_back(one.flow);
                if (servesAll || worst == count)
                    break;
                basis.erase(std::find(basis.begin(), basis.end(), worst));
            }

            // With min_arrival, the cheapest candidate meeting it; otherwise, or when none does, the rule's best.
            const double needed = report.minArrival * static_cast<double>(planningCount);
            std::optional<std::size_t> cheapest;
            if (report.minArrival > 0.0)
                for (std::size_t i = 0; i < candidates.size(); ++i)
                    if (static_cast<double>(candidates[i].arrivals(report.planning)) >= needed - 1e-9 &&
                        (!cheapest || objectiveValue(candidates[i], mission.objective) <
                                          objectiveValue(candidates[*cheapest], mission.objective)))
                        cheapest = i;
            std::size_t chosen = 0;
            if (cheapest)
                chosen = *cheapest;
            else
                for (std::size_t i = 1; i < candidates.size(); ++i)
                    if (better(candidates[i], candidates[chosen], report.planning, mission.objective))
                        chosen = i;

            report.candidates = candidates.size();
            report.meanPlan = candidates.front();
            report.chosen = candidates[chosen];
            const std::vector<std::size_t> &judge = report.heldOut.empty() ? report.planning : report.heldOut;
            report.predictedArrival =
                static_cast<double>(report.chosen.arrivals(judge)) / static_cast<double>(judge.size());
            outcome.plan = std::move(plans[chosen]);
            outcome.plannedIn = flows[chosen];
            outcome.plan.stats.set(PlanStat::TimeLimit, mission.timeLimit);
            auto rate = [&](const EnsembleCandidate &c, const std::vector<std::size_t> &which)
            { return std::to_string(c.arrivals(which)) + "/" + std::to_string(which.size()); };
            outcome.notes.push_back(
                "ensemble   chose plan " + std::to_string(chosen + 1) + " of " + std::to_string(candidates.size()) +
                " (mean of members " + memberList(report.chosen.basis) + "): arrives in " +
                rate(report.chosen, report.planning) + " planning members" +
                (report.heldOut.empty() ? "" : ", " + rate(report.chosen, report.heldOut) + " held out") +
                "; the mean plan in " + rate(report.meanPlan, report.planning) +
                (report.heldOut.empty() ? "" : ", " + rate(report.meanPlan, report.heldOut)) +
                formatNumber("; predicted arrival %.2f", report.predictedArrival));
            if (report.minArrival > 0.0 && static_cast<double>(report.chosen.arrivals(report.planning)) < needed - 1e-9)
                outcome.notes.push_back(
                    formatNumber("ensemble   NOT MET: no plan arrives in %.0f%% of the planning "
                                 "members",
                                 100.0 * report.minArrival));
            return outcome;
        }
    }  // namespace glider
}  // namespace ompl
