#include "ompl_glider/planners/TrimFMT.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include "ompl_glider/base/GliderSamplers.hpp"
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/base/Objectives.hpp"
#include "ompl_glider/steer/ArrivalMap.hpp"
#include "ompl_glider/util/Error.hpp"
#include "trimfmt/Choices.hpp"
#include "trimfmt/Impl.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** A grid spacing "dx,dy,dz" (m; commas or spaces); std::invalid_argument for anything but three
                numbers. */
            Eigen::Vector3d parseGridSpacing(const std::string &text)
            {
                std::string s = text;
                std::replace(s.begin(), s.end(), ',', ' ');
                std::istringstream in(s);
                Eigen::Vector3d v;
                if (!(in >> v[0] >> v[1] >> v[2]))
                    throw std::invalid_argument("grid_spacing_m: expected \"dx,dy,dz\", got \"" + text + "\"");
                std::string rest;
                if (in >> rest)
                    throw std::invalid_argument("grid_spacing_m: expected three numbers, got \"" + text + "\"");
                return v;
            }
        }  // namespace

        const char *toString(TrimSampler sampler)
        {
            switch (sampler)
            {
                case TrimSampler::Auto:
                    return "auto";
                case TrimSampler::Random:
                    return "random";
                case TrimSampler::Grid:
                    return "grid";
            }
            return "auto";
        }

        std::optional<TrimSampler> trimSamplerNamed(const std::string &name)
        {
            for (const TrimSampler s : {TrimSampler::Auto, TrimSampler::Random, TrimSampler::Grid})
                if (name == toString(s))
                    return s;
            return std::nullopt;
        }

        TrimFMT::TrimFMT(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const TrimShooter> shooter,
                         double departureTime, FlowFieldPtr frozenFlow)
            : ompl::base::Planner(si, "TrimFMT"),
              shooter_(std::move(shooter)),
              departureTime_(departureTime),
              frozenFlow_(std::move(frozenFlow)),
              shotMethod_(shooter_ ? shooter_->settings().method : ShotMethod::Newton)
        {
            if (!shooter_)
                throw std::invalid_argument("TrimFMT: no shooter");
            specs_.approximateSolutions = true;
            specs_.directed = true;
            specs_.optimizingPaths = true;
            specs_.multithreaded = true;

            declareParam<std::string>("sampler", this, &TrimFMT::setSampler, &TrimFMT::getSampler, "auto,random,grid");
            declareParam<unsigned int>("num_positions", this, &TrimFMT::setNumPositions, &TrimFMT::getNumPositions,
                                       "0:1:1000000");
            declareParam<unsigned int>("depth_levels", this, &TrimFMT::setDepthLevels, &TrimFMT::getDepthLevels,
                                       "0:1:64");
            declareParam<std::string>("grid_spacing_m", this, &TrimFMT::setGridSpacing, &TrimFMT::getGridSpacing);
            declareParam<double>("max_edge_duration_s", this, &TrimFMT::setMaxEdgeDuration,
                                 &TrimFMT::getMaxEdgeDuration, "0.:1.:864000.");
            declareParam<unsigned int>("batch_positions", this, &TrimFMT::setBatchPositions,
                                       &TrimFMT::getBatchPositions, "0:1:1000000");
            declareParam<unsigned int>("max_batches", this, &TrimFMT::setMaxBatches, &TrimFMT::getMaxBatches,
                                       "0:1:10000");
            declareParam<unsigned int>("stall_batches", this, &TrimFMT::setStallBatches, &TrimFMT::getStallBatches,
                                       "0:1:1000");
            declareParam<double>("improvement_tolerance", this, &TrimFMT::setImprovementTolerance,
                                 &TrimFMT::getImprovementTolerance, "0.:0.0001:0.5");
            declareParam<unsigned int>("threads", this, &TrimFMT::setThreads, &TrimFMT::getThreads, "0:1:64");
            declareParam<std::string>("shot_method", this, &TrimFMT::setShotMethod, &TrimFMT::getShotMethod,
                                      "newton,lookup");
            declareParam<unsigned int>("shot_seeds", this, &TrimFMT::setShotSeeds, &TrimFMT::getShotSeeds, "0:1:10");
            declareParam<unsigned long>("seed", this, &TrimFMT::setSeed, &TrimFMT::getSeed);
            declareParam<unsigned int>("goal_samples", this, &TrimFMT::setGoalSamples, &TrimFMT::getGoalSamples,
                                       "1:1:1000");
            declareParam<bool>("frozen", this, &TrimFMT::setFrozen, &TrimFMT::getFrozen, "0,1");
            declareParam<double>("time_step_s", this, &TrimFMT::setTimeStep, &TrimFMT::getTimeStep, "0.:1.:86400.");
            declareParam<double>("stall_growth", this, &TrimFMT::setStallGrowth, &TrimFMT::getStallGrowth,
                                 "0.:0.1:10.");
            declareParam<double>("first_weight", this, &TrimFMT::setFirstWeight, &TrimFMT::getFirstWeight,
                                 "1.:0.1:10.");

            addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.load()); });
            addPlannerProgressProperty("batches INTEGER", [this] { return std::to_string(batchesDone_.load()); });
        }

        TrimFMT::~TrimFMT() = default;

        void TrimFMT::setSampler(const std::string &name)
        {
            const std::optional<TrimSampler> sampler = trimSamplerNamed(name);
            if (!sampler)
                throw std::invalid_argument("sampler: expected auto, random or grid, got \"" + name + "\"");
            sampler_ = *sampler;
        }

        void TrimFMT::setGridSpacing(const std::string &text)
        {
            gridSpacing_ = parseGridSpacing(text);
        }

        std::string TrimFMT::getGridSpacing() const
        {
            std::ostringstream out;
            out.precision(17);
            out << gridSpacing_[0] << "," << gridSpacing_[1] << "," << gridSpacing_[2];
            return out.str();
        }

        namespace
        {
            /** \brief \a value if it is finite and at least \a least, else std::invalid_argument("name: rule"). */
            double atLeast(double value, double least, const char *name, const char *rule)
            {
                if (!(value >= least) || !std::isfinite(value))
                    throw std::invalid_argument(std::string(name) + ": " + rule);
                return value;
            }
        }  // namespace

        void TrimFMT::setMaxEdgeDuration(double seconds)
        {
            maxEdgeDuration_ = atLeast(seconds, 0.0, "max_edge_duration_s", "must be 0 (derive) or a positive number");
        }

        void TrimFMT::setTimeStep(double seconds)
        {
            timeStep_ = atLeast(seconds, 0.0, "time_step_s", "must be 0 (derive) or a positive number");
        }

        void TrimFMT::setStallGrowth(double growth)
        {
            stallGrowth_ = atLeast(growth, 0.0, "stall_growth", "must be a number >= 0");
        }

        void TrimFMT::setFirstWeight(double weight)
        {
            firstWeight_ = atLeast(weight, 1.0, "first_weight", "must be a number >= 1");
        }

        void TrimFMT::setImprovementTolerance(double tolerance)
        {
            if (!(tolerance >= 0.0) || !(tolerance < 1.0))
                throw std::invalid_argument("improvement_tolerance: must lie in [0, 1)");
            improvementTolerance_ = tolerance;
        }

        void TrimFMT::setShotMethod(const std::string &name)
        {
            if (name == "newton")
                shotMethod_ = ShotMethod::Newton;
            else if (name == "lookup")
                shotMethod_ = ShotMethod::Lookup;
            else
                throw std::invalid_argument("shot_method: expected newton or lookup, got \"" + name + "\"");
        }

        std::string TrimFMT::getShotMethod() const
        {
            return shotMethod_ == ShotMethod::Newton ? "newton" : "lookup";
        }

        Plan TrimFMT::lastPlan() const
        {
            Plan plan;
            plan.departureTime = departureTime_;
            if (!refusal_.empty())
                plan.failureReason = refusal_;
            else if (!unreachable_.empty())
            {
                plan.failureReason = "goal unreachable: " + unreachable_;
                plan.provenUnreachable = true;
            }
            else if (!solution_ || solution_->nodes.size() < 2)
                plan.failureReason = "no chain";
            else
            {
                const PlanBuilder builder(shooter_->model(), shooter_->energyModel(), planningFlow_,
                                          shooter_->settings().integrator);
                plan = builder.build(solution_->nodes, solution_->legs, departureTime_);
                plan.solved = solution_->exact;
                plan.approximate = !solution_->exact;
            }
            plan.planner = getName();
            plan.stats.set(PlanStat::Shots, stats_.get(PlanStat::Shots, 0.0));
            plan.stats.addMissing(stats_);
            if (plan.approximate)
                plan.failureReason =
                    stats_.get(PlanStat::Interrupted, 0.0) > 0.0
                        ? "the termination condition ended the search before it reached the goal; the plan ends at "
                          "the connected node nearest the goal"
                        : "no chain of feasible shots between these samples reaches the goal (more samples may); the "
                          "plan ends at the connected node nearest the goal";
            return plan;
        }

        void TrimFMT::clear()
        {
            Planner::clear();
            impl_.reset();
            solution_.reset();
            stats_.clear();
            bestCost_ = std::numeric_limits<double>::infinity();
            batchesDone_ = 0;
        }

        void TrimFMT::setup()
        {
            Planner::setup();
            if (!dynamic_cast<const GliderTrimStateSpace *>(si_->getStateSpace().get()))
                throw ompl::Exception(getName(), "needs a GliderTrimStateSpace");
        }

        ompl::base::PlannerStatus TrimFMT::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            refusal_.clear();
            unreachable_.clear();
            // OMPL's Benchmark aborts the process when solve() throws while it collects progress properties, so a
            // refused problem is a status and a reason here; the application layer turns the reason into its error.
            try
            {
                return solveBatches(ptc);
            }
            catch (const InputError &e)
            {
                refusal_ = e.what();
                OMPL_ERROR("%s: %s", getName().c_str(), refusal_.c_str());
                return ompl::base::PlannerStatus::ABORT;
            }
        }

        ompl::base::PlannerStatus TrimFMT::solveBatches(const ompl::base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            // Its costs are joules; under another objective they would be reported in that objective's unit.
            if (pdef_->hasOptimizationObjective() &&
                !dynamic_cast<const GliderEnergyObjective *>(pdef_->getOptimizationObjective().get()))
                throw InputError("TrimFMT minimises energy; the problem's objective is '" +
                                 pdef_->getOptimizationObjective()->getDescription() + "'");
            const auto started = std::chrono::steady_clock::now();
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            const unsigned int threads = threads_ > 0 ? threads_ : std::max(1u, std::thread::hardware_concurrency());
            choices_ = trimfmt::chooseSettings(
                *space, *shooter_, *pdef_,
                {sampler_, numPositions_, depthLevels_, maxEdgeDuration_, batchPositions_, timeStep_, departureTime_});
            startSolve(threads);
            impl_->started_ = started;
            if (const auto status = addStart())
                return *status;
            addGoalPositions(ptc);
            boundArrival(ptc);
            std::vector<Eigen::Vector3d> first = firstBatch(ptc);
            const std::string stopReason = runBatches(std::move(first), ptc);
            if (ptc())
                impl_->search_.interrupted_ = true;
            const double seconds = impl_->elapsed();
            recordStatistics(seconds);
            return publishSolution(stopReason, seconds);
        }

        void TrimFMT::startSolve(unsigned int threads)
        {
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            const GliderModel &model = space->model();
            const TrimFMTChoices &c = choices_;
            const FlowFieldPtr &forecast = shooter_->flow();
            const bool timeVarying = forecast && forecast->isTimeVarying();
            if (frozen_ && timeVarying && !frozenFlow_)
                throw InputError("TrimFMT: frozen needs the flow as it is at the departure");
            planningFlow_ = frozen_ && timeVarying ? frozenFlow_ : forecast;
            // A static flow's shots do not depend on when they depart, so one shot per pair serves every time.
            const bool timeAware = !frozen_ && timeVarying;
            impl_ = std::make_unique<Impl>(si_, *shooter_, planningFlow_, timeAware, shotMethod_, c.maxEdgeDuration,
                                           shotSeeds_, departureTime_, threads);
            impl_->problem_.timeStep_ = c.timeStep;
            solution_.reset();
            stats_.clear();
            bestCost_ = std::numeric_limits<double>::infinity();
            batchesDone_ = 0;
            trimfmt::Problem &problem = impl_->problem_;
            problem.goal_ = pdef_->getGoal().get();
            problem.gliderGoal_ = dynamic_cast<const GliderGoal *>(problem.goal_);
            problem.reachHorizontal_ = c.reachHorizontal;
            problem.reachVertical_ = c.reachVertical;
            problem.slopeMin_ = c.slopeMin;
            problem.top_ = space->lowerBounds().z();
            problem.bottom_ = space->upperBounds().z();
            const EnergyCoefficients &coefficients = shooter_->energyModel().coefficients();
            const double current = c.currentMax, vertical = c.verticalMax;
            trimfmt::LowerBound &bound = impl_->bound_;
            bound.hotelW_ = coefficients.hotelW;
            bound.groundSpeed_ = model.maxHorizontalSpeed() + current;
            bound.horizontalMax_ = model.maxHorizontalSpeed();
            bound.verticalSpeed_ = model.maxSpeed() + vertical;
            bound.speedMax_ = model.maxSpeed() + current;
            bound.pumpPerDepth_ = coefficients.etaPump * model.params().g * model.params().mbMax;
            bound.perMetre_ =
                trimfmt::pairedCostPerMetre(model, coefficients, problem.top_, problem.bottom_, current, vertical);
            impl_->batchSampler_.emplace(SampleBounds{space->lowerBounds(), space->upperBounds()}, choices_, sampler_,
                                         gridSpacing_, seed_);
        }

        std::optional<ompl::base::PlannerStatus> TrimFMT::addStart()
        {
            Impl &im = *impl_;
            trimfmt::Problem &problem = im.problem_;
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            const ompl::base::State *startState = pis_.nextStart();
            if (!startState)
            {
                OMPL_ERROR("%s: no valid start state", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_START;
            }
            const VehicleState start = space->toVehicleState(startState);
            problem.startAttitude_ = start.attitude;
            problem.probeAttitude_ = start.attitude;
            im.graph_.start_ = im.graph_.addPosition(start.position);
            if (im.graph_.start_ < 0)
            {
                OMPL_ERROR("%s: no valid start state", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_START;
            }
            if (planningFlow_)
                if (const std::optional<Eigen::Vector3d> uniform = planningFlow_->uniformVelocity())
                    im.bound_.uniformCurrent_ = uniform->head<2>();
            lowerBound_ = im.bound_.costToGo(im.start(), problem.startAttitude_.glideAngle < 0.0);
            if (problem.gliderGoal_ && planningFlow_)
                if (const std::string proof =
                        trimfmt::uniformCurrentProof(*planningFlow_, space->model(), im.start(),
                                                     problem.gliderGoal_->position(), problem.gliderGoal_->tolerance());
                    !proof.empty())
                {
                    unreachable_ = proof;
                    OMPL_INFORM("%s: goal unreachable: %s", getName().c_str(), proof.c_str());
                    return ompl::base::PlannerStatus::ABORT;
                }
            return std::nullopt;
        }

        void TrimFMT::addGoalPositions(const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            // Goal positions: the GliderGoal's own, or states drawn from a sampleable region.
            if (im.problem_.gliderGoal_)
                im.graph_.addPosition(im.problem_.gliderGoal_->position());
            else if (const auto *gs = dynamic_cast<const ompl::base::GoalSampleableRegion *>(im.problem_.goal_))
            {
                ompl::base::State *s = si_->allocState();
                const unsigned int count = std::min(gs->maxSampleCount(), goalSamples_);
                for (unsigned int i = 0; i < count && !ptc(); ++i)
                {
                    gs->sampleGoal(s);
                    im.graph_.addPosition(space->toVehicleState(s).position);
                }
                si_->freeState(s);
            }
        }

        void TrimFMT::boundArrival(const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            const TrimFMTChoices &c = choices_;
            const GliderGoal *goal = im.problem_.gliderGoal_;
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            SampleBounds bounds{space->lowerBounds(), space->upperBounds()};
            // The glider at its top speed from the start to the goal circle, over the bounds: what the guide and
            // the duration bound are asked.
            ArrivalQuery query;
            if (goal)
            {
                query.lower = bounds.lower.head<2>();
                query.upper = bounds.upper.head<2>();
                query.depths = c.depthLevels.empty() ? std::vector<double>{im.start().z()} : c.depthLevels;
                query.speed = im.bound_.horizontalMax_;
                query.start = im.start().head<2>();
                query.departure = departureTime_;
                query.goal = goal->position().head<2>();
                query.goalTolerance = goal->tolerance();
            }
            // A current a quarter of the glider's speed bends the fastest way far from the straight line (and a
            // stronger one closes it): a lattice over the flow as it evolves then says where the glider can go.
            if (goal && planningFlow_ && im.problem_.env_ && sampler_ != TrimSampler::Grid &&
                c.currentMax >= 0.25 * im.bound_.horizontalMax_)
            {
                const auto guideStart = std::chrono::steady_clock::now();
                im.guide_ = std::make_unique<ArrivalMap>(*planningFlow_, *im.problem_.env_, query,
                                                         [&] { return static_cast<bool>(ptc()); });
                const double guideAhead = std::max(3.0 * im.guide_->cellSize(), c.fullBandGlide);
                const double guideSeconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - guideStart).count();
                OMPL_INFORM("%s: guide lattice of %.0f m cells, %zu reached, fastest arrival after %.2f h, in %.2f s",
                            getName().c_str(), im.guide_->cellSize(), im.guide_->cellsReached(),
                            (im.guide_->fastestArrival() - departureTime_) / 3600.0, guideSeconds);
                if (!im.guide_->reachesGoal())
                    im.guide_.reset();
                else
                    im.glides_.setGuide(im.guide_.get(), guideAhead);
            }
            // Only the currents near a route can help it: the hotel load over the fastest arrival they allow
            // bounds the energy where the strongest current of the bounds lies off every route.
            if (goal && planningFlow_)
            {
                im.durationBound_ = fastestArrivalBound(*planningFlow_, query, bounds.lower.z(), bounds.upper.z());
                lowerBound_ = std::max(lowerBound_, im.bound_.hotelW_ * im.durationBound_);
            }
        }

        void TrimFMT::recordStatistics(double seconds)
        {
            const Impl &im = *impl_;
            const trimfmt::Counters &n = im.counters_;
            const TrimFMTChoices &c = choices_;
            const bool timeAware = im.problem_.timeAware_;
            stats_ = {{PlanStat::Samples, static_cast<double>(im.sampled_)},
                      {PlanStat::Positions, static_cast<double>(im.graph_.positions_.size())},
                      {PlanStat::Batches, static_cast<double>(im.batches_)},
                      {PlanStat::Iterations, static_cast<double>(n.iterations)},
                      {PlanStat::CandidatePairs, static_cast<double>(im.graph_.to_.size())},
                      {PlanStat::Pruned, static_cast<double>(n.pruned)},
                      {PlanStat::Shots, static_cast<double>(n.shots)},
                      {PlanStat::ShotsFeasible, static_cast<double>(n.shotsFeasible)},
                      {PlanStat::CacheHits, static_cast<double>(n.cacheHits)},
                      {PlanStat::CollisionChecks, static_cast<double>(n.collisionChecks)},
                      {PlanStat::Collisions, static_cast<double>(n.collisions)},
                      {PlanStat::Threads, static_cast<double>(im.graph_.threads())},
                      {PlanStat::Interrupted, im.search_.interrupted_ ? 1.0 : 0.0},
                      {PlanStat::TimeAware, timeAware ? 1.0 : 0.0},
                      {PlanStat::RetimeFailures, static_cast<double>(n.retimeFailures)},
                      {PlanStat::ChosenTimeStep, timeAware ? c.timeStep : 0.0},
                      {PlanStat::EnergyLowerBound, lowerBound_},
                      {PlanStat::DurationLowerBound, im.durationBound_},
                      {PlanStat::ChosenEconomicalGlide, c.economicalGlide * 180.0 / M_PI},
                      {PlanStat::ChosenSpacing, c.spacing},
                      {PlanStat::ChosenDepthLevels, static_cast<double>(c.depthLevels.size())},
                      {PlanStat::ChosenMaxEdgeDuration, c.maxEdgeDuration},
                      {PlanStat::ChosenFirstBatch, static_cast<double>(c.firstBatch)},
                      {PlanStat::ChosenBatchPositions, static_cast<double>(c.batchPositions)},
                      {PlanStat::ChosenReach, c.reachHorizontal},
                      {PlanStat::ChosenCorridorWidth, c.corridorWidth},
                      {PlanStat::SolveTime, seconds}};
            if (im.firstSolution_ >= 0.0)
                stats_.set(PlanStat::FirstSolutionTime, im.firstSolution_);
        }

        ompl::base::PlannerStatus TrimFMT::publishSolution(const std::string &stopReason, double seconds)
        {
            Impl &im = *impl_;
            const bool exact = im.best_.has_value();
            if (im.best_)
                solution_ = std::move(im.best_);
            else if (im.nearest_)
                solution_ = std::move(im.nearest_);
            if (!solution_)
            {
                OMPL_INFORM("%s: no solution after %zu batches", getName().c_str(), im.batches_);
                return im.search_.interrupted_ ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            }
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            for (const VehicleState &v : solution_->nodes)
                path->append(im.state(v));
            ompl::base::PlannerSolution psol(path);
            psol.setPlannerName(getName());
            if (!exact)
                psol.setApproximate(im.bestNearest_);
            if (pdef_->hasOptimizationObjective())
                psol.setOptimized(pdef_->getOptimizationObjective(), ompl::base::Cost(solution_->cost), exact);
            pdef_->addSolutionPath(psol);
            OMPL_INFORM(
                "%s: %s solution of %zu nodes, %.4f J (lower bound %.4f J), %zu batches (%s), %zu positions, "
                "%zu shots in %.2f s",
                getName().c_str(), exact ? "exact" : "approximate", solution_->nodes.size(), solution_->cost,
                lowerBound_, im.batches_, stopReason.c_str(), im.graph_.positions_.size(), im.counters_.shots, seconds);
            return {true, !exact};
        }

        void TrimFMT::getPlannerData(ompl::base::PlannerData &data) const
        {
            Planner::getPlannerData(data);
            if (!impl_ || impl_->graph_.start_ < 0)
                return;
            Impl &im = *impl_;
            const trimfmt::PairGraph &graph = im.graph_;
            const trimfmt::LabelSearch &search = im.search_;
            const ompl::base::State *start = im.state({im.start(), im.problem_.startAttitude_});
            data.addStartVertex(ompl::base::PlannerDataVertex(start));
            // Vertices are (position, arriving trim) labels: one per expanded edge.
            std::vector<const ompl::base::State *> vertexOf(graph.to_.size(), nullptr);
            for (std::size_t e = 0; e < graph.to_.size(); ++e)
                if (search.expanded_.size() == graph.to_.size() && search.expanded_[e])
                    vertexOf[e] = im.state({graph.positions_[graph.to_[e]], search.labelLegOf(e).trim});
            for (std::size_t e = 0; e < graph.to_.size(); ++e)
            {
                if (!vertexOf[e])
                    continue;
                const ompl::base::State *from = search.parent_[e] >= 0 ? vertexOf[search.parent_[e]] : start;
                if (from)
                    data.addEdge(ompl::base::PlannerDataVertex(from), ompl::base::PlannerDataVertex(vertexOf[e]));
                if (graph.goalAt_[graph.to_[e]])
                    data.addGoalVertex(ompl::base::PlannerDataVertex(vertexOf[e]));
            }
        }
    }  // namespace glider
}  // namespace ompl
