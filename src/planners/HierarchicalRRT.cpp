#include "ompl_glider/planners/HierarchicalRRT.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>
#include "ompl_glider/planners/ParamRanges.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        HierarchicalRRT::HierarchicalRRT(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow,
                                         EnvironmentPtr environment, const FlowGraphVehicle &vehicle)
            : FlowGraphPlanner(si, std::move(flow), std::move(environment), vehicle, "HierarchicalRRT",
                               Graphs::GridOnly)
        {
            specs_.optimizingPaths = false;
            declareSynthesisParams(rrtSettings_.branches, rrtSettings_.mode);
            auto &p = params();
            declareRangedParam<int>(
                p, "rrt_samples", "1:10:1000000",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError("HierarchicalRRT: parameter 'rrt_samples': must be at least 1");
                    rrtSettings_.samplesPerStage = v;
                },
                [this] { return rrtSettings_.samplesPerStage; });
            declareRangedParam<double>(
                p, "rrt_edge_duration_s", "1e-6:1.:31536000.",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError("HierarchicalRRT: parameter 'rrt_edge_duration_s': must be positive");
                    rrtSettings_.maxEdgeDuration = v;
                },
                [this] { return rrtSettings_.maxEdgeDuration; });
            declareRangedParam<double>(
                p, "rrt_goal_bias", "0.:0.01:1.",
                [this](double v)
                {
                    if (!(v >= 0.0 && v <= 1.0))
                        throw InputError("HierarchicalRRT: parameter 'rrt_goal_bias': must lie in [0, 1]");
                    rrtSettings_.goalBias = v;
                },
                [this] { return rrtSettings_.goalBias; });
            declareRangedParam<int>(
                p, "rrt_extend_headings", "0:1:720",
                [this](int v)
                {
                    if (v < 0)
                        throw InputError("HierarchicalRRT: parameter 'rrt_extend_headings': must not be negative");
                    rrtSettings_.extendHeadings = v;
                },
                [this] { return rrtSettings_.extendHeadings; });
            declareRangedParam<double>(
                p, "rrt_integrator_tolerance", "1e-12:1e-7:1.",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError("HierarchicalRRT: parameter 'rrt_integrator_tolerance': must be positive");
                    rrtSettings_.integratorTolerance = v;
                },
                [this] { return rrtSettings_.integratorTolerance; });
            declareRangedParam<bool>(
                p, "obstacles_in_graph", "0,1", [this](bool v) { obstaclesInGraph_ = v; },
                [this] { return obstaclesInGraph_; });
            declareRangedParam<bool>(
                p, "compete_with_branching", "0,1", [this](bool v) { competeWithBranching_ = v; },
                [this] { return competeWithBranching_; });
        }

        HierarchicalRRT::~HierarchicalRRT() = default;

        SynthesisResult HierarchicalRRT::synthesise(const FlowGraph &graph, const DiscreteSolution &discrete,
                                                    const StopRequest &stop)
        {
            RrtSynthesisSettings settings = rrtSettings_;
            settings.seed = graphSettings().seed;
            const EnvironmentPtr &obstacles = environment();
            SynthesisResult rrt = synthesiseRrt(graph, discrete, settings, obstacles, stop);
            // Where the graph leaves out obstacles the environment has (7.3), branching would steer straight through
            // them and be rejected after seconds of search: it competes only where its graph sees what the RRT sees.
            const bool blind =
                !obstaclesInGraph_ && obstacles && !(obstacles->zones().empty() && obstacles->islands().empty());
            if (!competeWithBranching_ || blind || (stop && stop()))
                return rrt;
            // A stage-by-stage tree keeps only its N best crossings per line and cannot stem a current stronger than
            // the vehicle inside a stage's two regions; the policy's branching crosses any line. Its path counts only
            // if it also avoids the synthesis environment, which the graph may not have known (7.3).
            SynthesisResult branching = synthesiseBranching(graph, discrete, branchingSettings(), stop);
            bool valid = branching.reached;
            for (const auto &leg : branching.best.legs)
            {
                if (!valid || !obstacles)
                    break;
                std::vector<Eigen::Vector3d> polyline;
                for (const auto &sample : leg.trajectory)
                    polyline.push_back(sample.p);
                valid = obstacles->isPathValid(polyline);
            }
            const bool better = valid && (!rrt.reached || branching.best.state.t < rrt.best.state.t);
            SynthesisResult &chosen = better ? branching : rrt;
            chosen.seconds = rrt.seconds + branching.seconds;
            chosen.integrations = rrt.integrations + branching.integrations;
            chosen.stats = rrt.stats;
            chosen.stats.set(PlanStat::RrtReached, rrt.reached ? 1.0 : 0.0);
            chosen.stats.set(PlanStat::BranchingWon, better ? 1.0 : 0.0);
            if (better)
                chosen.failure.clear();
            return chosen;
        }

        EnvironmentPtr HierarchicalRRT::graphEnvironment() const
        {
            return obstaclesInGraph_ ? environment() : nullptr;
        }
    }  // namespace glider
}  // namespace ompl
