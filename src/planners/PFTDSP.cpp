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
            declareSynthesisParams(branchingSettings().branches, branchingSettings().mode);
            auto &p = params();
            declareRangedParam<double>(
                p, "heuristic_weight", "1.:0.1:100.",
                [this](double v)
                {
                    if (!(v >= 1.0) || !std::isfinite(v))
                        throw InputError(getName() + ": parameter 'heuristic_weight': must be a number >= 1");
                    branchingSettings().heuristicWeight = v;
                },
                [this] { return branchingSettings().heuristicWeight; });
            declareRangedParam<int>(
                p, "max_expansions", "1:1000:2147483647",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError(getName() + ": parameter 'max_expansions': must be at least 1");
                    branchingSettings().maxExpansions = static_cast<std::size_t>(v);
                },
                [this] { return static_cast<int>(branchingSettings().maxExpansions); });
            declareRangedParam<double>(
                p, "max_stage_duration_s", "1e-6:60.:31536000.",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError(getName() + ": parameter 'max_stage_duration_s': must be a positive number");
                    branchingSettings().maxStageDuration = v;
                },
                [this] { return branchingSettings().maxStageDuration; });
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
