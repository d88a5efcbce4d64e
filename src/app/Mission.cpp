#include "ompl_glider/app/Mission.hpp"

#include <cmath>
#include <limits>
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** \brief A time-varying flow seen at one instant. */
            class FrozenFlow : public FlowField
            {
            public:
                FrozenFlow(FlowFieldPtr flow, double time) : flow_(std::move(flow)), time_(time) {}
                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double /*t*/) const override
                {
                    return flow_->velocity(p, time_);
                }
                bool isTimeVarying() const override { return false; }
                double maxSpeed() const override { return flow_->maxSpeed(); }
                double maxVerticalSpeed() const override { return flow_->maxVerticalSpeed(); }
                double maxSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override
                {
                    return flow_->maxSpeedIn(lower, upper);
                }
                double maxVerticalSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override
                {
                    return flow_->maxVerticalSpeedIn(lower, upper);
                }
                FlowExtent extent() const override
                {
                    FlowExtent e = flow_->extent();
                    e.timeBegin = -std::numeric_limits<double>::infinity();
                    e.timeEnd = std::numeric_limits<double>::infinity();
                    return e;
                }
                bool isLand(const Eigen::Vector3d &p) const override { return flow_->isLand(p); }
                std::string typeName() const override { return flow_->typeName() + " (frozen)"; }

            private:
                FlowFieldPtr flow_;
                double time_;
            };

            double number(const std::string &text, const std::string &where)
            {
                try
                {
                    std::size_t used = 0;
                    const double value = std::stod(text, &used);
                    if (used == text.size() && std::isfinite(value))
                        return value;
                }
                catch (const std::exception &)
                {
                }
                throw InputError(where + "'" + text + "' is not a number");
            }
        }  // namespace

        FlowFieldPtr frozenFlow(const FlowFieldPtr &flow, double time)
        {
            return std::make_shared<FrozenFlow>(flow, time);
        }

        FlowFieldPtr planningFlow(const Mission &mission)
        {
            if (!mission.flow)
                throw InputError(mission.where("flow") + "no flow");
            return mission.flow->isTimeVarying() ? frozenFlow(mission.flow, mission.departureTime) : mission.flow;
        }

        FlowGraphVehicle Mission::flowGraphVehicle() const
        {
            FlowGraphVehicle v;
            v.kind = vehicle;
            v.asvSpeed = asvSpeed;
            v.glider = glider;
            v.energy = energy;
            return v;
        }

        GliderQuery Mission::query() const
        {
            GliderQuery q = *this;
            q.flow = planningFlow(*this);
            return q;
        }

        PlanCheckTarget Mission::checkTarget() const
        {
            return PlanCheckTarget{start.position, goal.position, goal.tolerance, goal.anyDepth};
        }

        std::string Mission::where(const std::string &keyPath) const
        {
            return locate ? locate(keyPath) : "key '" + keyPath + "': ";
        }

        Mission makeMission(const Scenario &scenario, const SolveOptions &options)
        {
            if (!scenario.environment)
                throw InputError(scenario.where("bounds") + "no bounds");
            if (!scenario.flow)
                throw InputError(scenario.where("flow") + "no flow");
            Mission m;
            m.name = scenario.name;
            m.vehicle = scenario.vehicle;
            m.asvSpeed = scenario.asvSpeed;
            m.glider = scenario.gliderModel();
            m.energy = scenario.energy;
            m.shooter.maxGlideChange = scenario.maxGlideChange;
            m.shooter.maxHeadingChange = scenario.maxHeadingChange;
            m.flow = scenario.flow;
            m.ensemble = scenario.ensemble;
            m.ensembleSpec = scenario.ensembleSpec;
            m.environment = scenario.environment;
            m.start = scenario.start;
            m.goal = scenario.goal;
            m.arriveBy = scenario.goal.arriveBy;
            m.departureTime = scenario.departureTime;
            m.departureWindow = scenario.departureWindow;
            m.objective = scenario.objective;
            m.planner = options.planner.value_or(scenario.planner.name);
            // A scenario that names no objective gets its planner's (time for the time-optimal planners).
            const PlannerRegistry &registry = PlannerRegistry::global();
            if (!scenario.keyLines.count("objective") && registry.contains(m.planner))
                if (const auto &entry = registry.at(m.planner); !entry.minimises(m.objective))
                    m.objective = entry.objectives.front();
            m.timeLimit = options.timeLimit.value_or(scenario.planner.timeLimit);
            m.seed = scenario.planner.seed;
            m.locate = [origin = scenario.origin, lines = scenario.keyLines](const std::string &key)
            { return locateKey(origin, lines, key); };
            // The seed and the frozen flow belong to the experiment, not to one planner: every planner takes them.
            auto take = [&m](const std::string &key, const std::string &value, const std::string &where)
            {
                if (key == "seed")
                {
                    const double seed = number(value, where);
                    if (!(seed >= 0.0) || seed != std::floor(seed))
                        throw InputError(where + "'" + value + "': a seed is a whole number >= 0");
                    m.seed = static_cast<unsigned long>(seed);
                }
                else if (key == "frozen_flow_time_s")
                    m.frozenFlowTime = number(value, where);
                else
                    m.params.push_back({key, value, where});
            };
            // Another planner than the scenario's does not take the scenario's parameters.
            if (!options.planner || *options.planner == scenario.planner.name)
                for (const auto &[key, value] : scenario.planner.params)
                    take(key, value, scenario.where("planner.params." + key));
            for (const auto &[key, value] : options.params)
                take(key, value, "planner parameter override '" + key + "': ");
            return m;
        }
    }  // namespace glider
}  // namespace ompl
