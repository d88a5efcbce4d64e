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
            auto &p = params();
            p.declareParam<int>(
                "branches",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError("HierarchicalRRT: parameter 'branches': must be at least 1");
                    rrtSettings_.branches = v;
                },
                [this] { return rrtSettings_.branches; });
            p.declareParam<std::string>(
                "synthesis",
                [this](const std::string &v)
                {
                    if (v != "schedule" && v != "policy")
                        throw InputError("HierarchicalRRT: parameter 'synthesis': '" + v +
                                         "' is not policy or schedule");
                    rrtSettings_.mode = v;
                },
                [this] { return rrtSettings_.mode; });
            p.declareParam<int>(
                "rrt_samples",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError("HierarchicalRRT: parameter 'rrt_samples': must be at least 1");
                    rrtSettings_.samplesPerStage = v;
                },
                [this] { return rrtSettings_.samplesPerStage; });
            p.declareParam<double>(
                "rrt_edge_duration_s",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError("HierarchicalRRT: parameter 'rrt_edge_duration_s': must be positive");
                    rrtSettings_.maxEdgeDuration = v;
                },
                [this] { return rrtSettings_.maxEdgeDuration; });
            p.declareParam<double>(
                "rrt_goal_bias",
                [this](double v)
                {
                    if (!(v >= 0.0 && v <= 1.0))
                        throw InputError("HierarchicalRRT: parameter 'rrt_goal_bias': must lie in [0, 1]");
                    rrtSettings_.goalBias = v;
                },
                [this] { return rrtSettings_.goalBias; });
            p.declareParam<int>(
                "rrt_extend_headings",
                [this](int v)
                {
                    if (v < 0)
                        throw InputError("HierarchicalRRT: parameter 'rrt_extend_headings': must not be negative");
                    rrtSettings_.extendHeadings = v;
                },
                [this] { return rrtSettings_.extendHeadings; });
            p.declareParam<double>(
                "rrt_integrator_tolerance",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError("HierarchicalRRT: parameter 'rrt_integrator_tolerance': must be positive");
                    rrtSettings_.integratorTolerance = v;
                },
                [this] { return rrtSettings_.integratorTolerance; });
            p.declareParam<bool>(
                "obstacles_in_graph", [this](bool v) { obstaclesInGraph_ = v; }, [this] { return obstaclesInGraph_; });
            p.declareParam<bool>(
                "compete_with_branching", [this](bool v) { competeWithBranching_ = v; },
                [this] { return competeWithBranching_; });
            setRangeSuggestions(p, {{"branches", "1:1:10000"},
                                    {"synthesis", "policy,schedule"},
                                    {"rrt_samples", "1:10:1000000"},
                                    {"rrt_edge_duration_s", "1e-6:1.:31536000."},
                                    {"rrt_goal_bias", "0.:0.01:1."},
                                    {"rrt_extend_headings", "0:1:720"},
                                    {"rrt_integrator_tolerance", "1e-12:1e-7:1."},
                                    {"obstacles_in_graph", "0,1"},
                                    {"compete_with_branching", "0,1"}});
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
