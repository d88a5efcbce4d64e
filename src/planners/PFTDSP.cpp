#include "ompl_glider/planners/PFTDSP.hpp"

#include <cmath>
#include <string>
#include "ompl_glider/planners/ParamRanges.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        PFTDSP::PFTDSP(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow, EnvironmentPtr environment,
                       const FlowGraphVehicle &vehicle)
            : FlowGraphPlanner(si, std::move(flow), std::move(environment), vehicle, "PFTDSP", Graphs::GridOrRoadmap)
        {
            auto &p = params();
            p.declareParam<int>(
                "branches",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError(getName() + ": parameter 'branches': must be at least 1");
                    branchingSettings().branches = v;
                },
                [this] { return branchingSettings().branches; });
            p.declareParam<std::string>(
                "synthesis",
                [this](const std::string &v)
                {
                    if (v != "schedule" && v != "policy")
                        throw InputError(getName() + ": parameter 'synthesis': '" + v + "' is not policy or schedule");
                    branchingSettings().mode = v;
                },
                [this] { return branchingSettings().mode; });
            p.declareParam<double>(
                "heuristic_weight",
                [this](double v)
                {
                    if (!(v >= 1.0) || !std::isfinite(v))
                        throw InputError(getName() + ": parameter 'heuristic_weight': must be a number >= 1");
                    branchingSettings().heuristicWeight = v;
                },
                [this] { return branchingSettings().heuristicWeight; });
            p.declareParam<int>(
                "max_expansions",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError(getName() + ": parameter 'max_expansions': must be at least 1");
                    branchingSettings().maxExpansions = static_cast<std::size_t>(v);
                },
                [this] { return static_cast<int>(branchingSettings().maxExpansions); });
            p.declareParam<double>(
                "max_stage_duration_s",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError(getName() + ": parameter 'max_stage_duration_s': must be a positive number");
                    branchingSettings().maxStageDuration = v;
                },
                [this] { return branchingSettings().maxStageDuration; });
            setRangeSuggestions(p, {{"branches", "1:1:10000"},
                                    {"synthesis", "policy,schedule"},
                                    {"heuristic_weight", "1.:0.1:100."},
                                    {"max_expansions", "1:1000:2147483647"},
                                    {"max_stage_duration_s", "1e-6:60.:31536000."}});
        }

        PFTDSP::~PFTDSP() = default;

        SynthesisResult PFTDSP::synthesise(const FlowGraph &graph, const DiscreteSolution &discrete,
                                           const StopRequest &stop)
        {
            SynthesisResult result = synthesiseBranching(graph, discrete, branchingSettings(), stop);
            result.stats.set(PlanStat::Branches, branchingSettings().branches);
            return result;
        }
    }  // namespace glider
}  // namespace ompl
