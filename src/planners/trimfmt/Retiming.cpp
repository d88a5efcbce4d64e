#include "Retiming.hpp"

#include <algorithm>
#include <vector>

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            TrimFMTSolution chainTo(const Problem &problem, const LabelSearch &search, const PairGraph &graph, int last,
                                    bool exact)
            {
                std::vector<int> chain;
                for (int e = last; e >= 0; e = search.parent_[e])
                    chain.push_back(e);
                std::reverse(chain.begin(), chain.end());
                TrimFMTSolution solution;
                solution.exact = exact;
                solution.nodes.push_back({graph.positions_[graph.start_], problem.startAttitude_});
                const GliderGoal *goal = problem.gliderGoal_;
                for (std::size_t i = 0; i < chain.size(); ++i)
                {
                    const Leg &leg = search.labelLegOf(chain[i]);
                    const Eigen::Vector3d &end = graph.positions_[graph.to_[chain[i]]];
                    solution.legs.push_back({leg.trim, leg.duration});
                    Attitude node = leg.trim;
                    if (i + 1 < chain.size())
                        node = problem.junction(leg, search.labelLegOf(chain[i + 1]), end.z()).node;
                    else if (exact && goal && goal->attitude())
                        node = *goal->attitude();
                    solution.nodes.push_back({end, node});
                }
                solution.cost = exact ? search.terminalCost_ : search.cost_[last];
                return solution;
            }

            TrimFMTSolution checkedPrefix(const Problem &problem, TrimFMTSolution chain)
            {
                for (std::size_t i = 0; i < chain.legs.size(); ++i)
                {
                    Leg leg;
                    leg.trim = chain.legs[i].trim;
                    leg.duration = chain.legs[i].duration;
                    leg.departure = problem.departure_;
                    if (!problem.trajectoryFree(chain.nodes[i].position, leg))
                    {
                        chain.legs.resize(i);
                        chain.nodes.resize(i + 1);
                        if (i > 0)
                            chain.nodes.back().attitude = chain.legs.back().trim;
                        break;
                    }
                }
                chain.cost = chainEnergy(problem, chain);
                return chain;
            }

            TrimFMTSolution retimed(const Problem &problem, Counters &counters, TrimFMTSolution chain, bool searched)
            {
                std::vector<Leg> legs;
                double t = problem.departure_;
                for (std::size_t i = 0; i < chain.legs.size(); ++i)
                {
                    Leg leg;
                    leg.departure = t;
                    if (searched)
                    {
                        problem.shoot(chain.nodes[i].position, chain.nodes[i + 1].position, leg);
                        ++counters.shots;
                        counters.shotsFeasible += leg.status == Feasible;
                    }
                    else
                    {
                        leg.trim = chain.legs[i].trim;
                        leg.duration = chain.legs[i].duration;
                        const auto mass = problem.model_.movingMassPosition(leg.trim.glideAngle, leg.trim.ballast);
                        leg.mass = mass.value_or(0.0);
                        leg.status = mass ? Feasible : Infeasible;
                    }
                    const bool joins =
                        leg.status == Feasible &&
                        (legs.empty() ? problem.compatible(problem.startAttitude_, leg.trim)
                                      : problem.junction(legs.back(), leg, chain.nodes[i].position.z()).feasible);
                    if (!joins || !problem.trajectoryFree(chain.nodes[i].position, leg))
                        break;
                    legs.push_back(leg);
                    t += leg.duration;
                }
                const auto &required = problem.gliderGoal_ ? problem.gliderGoal_->attitude() : std::nullopt;
                const bool whole = legs.size() == chain.legs.size() &&
                                   (!chain.exact || !required || problem.compatible(legs.back().trim, *required));
                if (!whole && searched)
                    ++counters.retimeFailures;
                chain.exact = chain.exact && whole;
                chain.legs.resize(legs.size());
                chain.nodes.resize(legs.size() + 1);
                for (std::size_t i = 0; i < legs.size(); ++i)
                {
                    chain.legs[i] = {legs[i].trim, legs[i].duration};
                    chain.nodes[i + 1].attitude =
                        i + 1 < legs.size()
                            ? problem.junction(legs[i], legs[i + 1], chain.nodes[i + 1].position.z()).node
                        : chain.exact && required ? *required
                                                  : legs[i].trim;
                }
                chain.cost = chainEnergy(problem, chain);
                return chain;
            }

            double chainEnergy(const Problem &problem, const TrimFMTSolution &chain)
            {
                double cost = 0.0;
                for (std::size_t i = 0; i < chain.legs.size(); ++i)
                    cost +=
                        problem.energy_
                            .edge(chain.nodes[i].attitude, chain.legs[i].trim, chain.nodes[i + 1].attitude,
                                  chain.nodes[i].position.z(), chain.nodes[i + 1].position.z(), chain.legs[i].duration)
                            .total();
                return cost;
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
