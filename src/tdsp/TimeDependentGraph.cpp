#include "ompl_glider/tdsp/TimeDependentGraph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ompl
{
    namespace glider
    {
        std::size_t TimeDependentGraph::addNode(const std::string &name)
        {
            if (index_.count(name))
                throw std::invalid_argument("node '" + name + "' is defined twice");
            index_.emplace(name, names_.size());
            names_.push_back(name);
            out_.emplace_back();
            goal_.push_back(false);
            return names_.size() - 1;
        }

        std::size_t TimeDependentGraph::addEdge(std::size_t from, std::size_t to, PiecewiseConstant travelTime)
        {
            if (from >= numNodes() || to >= numNodes())
                throw std::invalid_argument("edge refers to an unknown node index");
            for (double v : travelTime.values())
                if (!(v > 0.0))
                    throw std::invalid_argument("edge " + names_[from] + " -> " + names_[to] +
                                                ": travel times must be > 0");
            edges_.push_back({from, to, std::move(travelTime)});
            out_[from].push_back(edges_.size() - 1);
            return edges_.size() - 1;
        }

        void TimeDependentGraph::addGoal(std::size_t node)
        {
            if (node >= numNodes())
                throw std::invalid_argument("goal refers to an unknown node index");
            if (!goal_[node])
            {
                goal_[node] = true;
                goals_.push_back(node);
            }
        }

        std::optional<std::size_t> TimeDependentGraph::findNode(const std::string &name) const
        {
            auto it = index_.find(name);
            if (it == index_.end())
                return std::nullopt;
            return it->second;
        }

        TimeDependentGraph TimeDependentGraph::quantized(double step) const
        {
            int exponent = 0;
            if (!(step > 0.0) || !std::isfinite(step) || std::frexp(step, &exponent) != 0.5)
                throw std::invalid_argument("quantized: the step must be a positive power of two");
            TimeDependentGraph q;
            for (const auto &name : names_)
                q.addNode(name);
            for (std::size_t g : goals_)
                q.addGoal(g);
            for (const auto &e : edges_)
            {
                std::vector<double> times, values;
                for (std::size_t i = 0; i < e.travelTime.size(); ++i)
                {
                    const double t = std::round(e.travelTime.times()[i] / step) * step;
                    const double v = e.travelTime.values()[i];
                    if (!times.empty() && times.back() == t)
                    {
                        times.pop_back();
                        values.pop_back();
                    }
                    times.push_back(t);
                    values.push_back(v == PiecewiseConstant::infinity ? v : std::max(1.0, std::ceil(v / step)) * step);
                }
                q.addEdge(e.from, e.to, PiecewiseConstant(std::move(times), std::move(values)));
            }
            return q;
        }

        double TimeDependentGraph::minTravelTime() const
        {
            double m = PiecewiseConstant::infinity;
            for (const auto &e : edges_)
                m = std::min(m, e.travelTime.minValue());
            return m;
        }

        double TimeDependentGraph::lastBreakpoint() const
        {
            bool any = false;
            double t = 0.0;
            for (const auto &e : edges_)
                if (!e.travelTime.empty())
                {
                    t = any ? std::max(t, e.travelTime.times().back()) : e.travelTime.times().back();
                    any = true;
                }
            return t;
        }

        double TimeDependentGraph::firstBreakpoint() const
        {
            bool any = false;
            double t = 0.0;
            for (const auto &e : edges_)
                if (!e.travelTime.empty())
                {
                    t = any ? std::min(t, e.travelTime.times().front()) : e.travelTime.times().front();
                    any = true;
                }
            return t;
        }
    }  // namespace glider
}  // namespace ompl
