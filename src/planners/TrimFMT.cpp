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
#include "ompl_glider/util/Memory.hpp"
#include "trimfmt/Choices.hpp"
#include "trimfmt/GlideChain.hpp"
#include "trimfmt/LabelSearch.hpp"
#include "trimfmt/LowerBound.hpp"
#include "trimfmt/PairGraph.hpp"
#include "trimfmt/Problem.hpp"
#include "trimfmt/Retiming.hpp"
#include "trimfmt/Sampler.hpp"

namespace ompl
{
    namespace glider
    {
        using trimfmt::kInf;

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

        /** \brief The parts of one solve() (src/planners/trimfmt/) and the state of its batches. */
        struct TrimFMT::Impl
        {
            /** \brief Plan with the model, energy and limits of \a original in \a flow, shooting every edge from its
                start's arrival time if \a timeAware, else from \a departure. */
            Impl(const ompl::base::SpaceInformationPtr &si, const TrimShooter &original, FlowFieldPtr flow,
                 bool timeAware, ShotMethod method, double maxDuration, unsigned int seeds, double departure,
                 unsigned int threads)
                : problem_(si, original, std::move(flow), timeAware, method, maxDuration, seeds, departure),
                  bound_(problem_),
                  graph_(problem_, counters_, threads),
                  search_(problem_, graph_, bound_, counters_),
                  glides_(problem_, bound_)
            {
            }

            ~Impl()
            {
                for (ompl::base::State *s : states_)
                    si().freeState(s);
            }

            const ompl::base::SpaceInformation &si() const { return *problem_.si_; }

            /** \brief \a v as an OMPL state, owned by the Impl. */
            const ompl::base::State *state(const VehicleState &v)
            {
                states_.push_back(si().allocState());
                problem_.space_->fromVehicleState(v, states_.back());
                return states_.back();
            }

            /** \brief The start position. */
            const Eigen::Vector3d &start() const { return graph_.positions_[graph_.start_]; }

            /** \brief The chain the last search found to the goal, or to the reached node nearest it. */
            TrimFMTSolution chainTo(int last, bool exact) const
            {
                return trimfmt::chainTo(problem_, search_, graph_, last, exact);
            }

            trimfmt::Counters counters_;
            trimfmt::Problem problem_;
            trimfmt::LowerBound bound_;
            trimfmt::PairGraph graph_;
            trimfmt::LabelSearch search_;
            trimfmt::GlideChain glides_;
            std::optional<trimfmt::Sampler> batchSampler_;
            /** \brief The earliest-arrival lattice that leads the glide chains and the route's samples in strong
                currents; none where the straight route serves. */
            std::unique_ptr<ArrivalMap> guide_;
            std::vector<ompl::base::State *> states_;

            /** \brief When the solve started. */
            std::chrono::steady_clock::time_point started_;
            /** \brief The bound on the duration (s) from the fastest arrival, or 0. */
            double durationBound_{0.0};
            /** \brief Glides a glide chain may fly (0: none, on a grid). */
            std::size_t chainLegs_{0};
            std::size_t sampled_{0}, batches_{0}, stall_{0}, positionsAtImprovement_{0};
            double spread_{1.0}, nearestBefore_{kInf};
            double bestNearest_{kInf}, firstSolution_{-1.0};
            std::optional<TrimFMTSolution> best_, nearest_;
            /** \brief Whether a search found the best chain (else it is the glide chain, or none). */
            bool searched_{false};

            /** \brief Seconds since the solve started. */
            double elapsed() const
            {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
            }
        };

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
            if (name != "auto" && name != "random" && name != "grid")
                throw std::invalid_argument("sampler: expected auto, random or grid, got \"" + name + "\"");
            sampler_ = name;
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
            if (planningFlow_ && planningFlow_->typeName() == "uniform" && !planningFlow_->isTimeVarying())
                im.bound_.uniformCurrent_ = planningFlow_->velocity(start.position, departureTime_).head<2>();
            lowerBound_ = im.bound_.costToGo(im.start(), problem.startAttitude_.glideAngle < 0.0);
            if (problem.gliderGoal_ && planningFlow_)
                if (const std::string proof = trimfmt::uniformCurrentProof(
                        *planningFlow_, space->model(), im.start(), problem.gliderGoal_->position(),
                        problem.gliderGoal_->tolerance(), departureTime_);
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
            if (goal && planningFlow_ && im.problem_.env_ && sampler_ != "grid" &&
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

        std::vector<Eigen::Vector3d> TrimFMT::firstBatch(const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            const GliderGoal *goal = im.problem_.gliderGoal_;
            std::vector<Eigen::Vector3d> first = im.batchSampler_->firstBatch(im.start(), goal, im.guide_.get());
            // Glides flown from the start towards the goal in the flow itself join the samples (a grid is the
            // positions asked for, nothing else): a path the search can find even where a current close to the
            // glider's speed leaves uniform positions few edges.
            im.chainLegs_ = sampler_ == "grid" ? 0 : std::max<std::size_t>(choices_.firstBatch, 64);
            const auto chain =
                im.glides_.fly(im.start(), departureTime_, im.problem_.startAttitude_, im.chainLegs_, ptc);
            for (const auto &glide : chain)
                first.push_back(glide.end);
            // Flown leg by leg, the chain is a first plan when it reaches the goal: the search then only needs to beat
            // it, and prunes everything that cannot.
            if (!chain.empty() && goal && im.problem_.goalDistance(chain.back().end) <= goal->tolerance())
            {
                TrimFMTSolution candidate;
                candidate.exact = true;
                candidate.nodes.push_back({im.start(), im.problem_.startAttitude_});
                for (const auto &glide : chain)
                {
                    candidate.nodes.push_back({glide.end, glide.leg.trim});
                    candidate.legs.push_back(glide.leg);
                }
                candidate = trimfmt::retimed(im.problem_, im.counters_, std::move(candidate), false);
                if (candidate.exact)
                {
                    im.best_ = std::move(candidate);
                    bestCost_ = im.best_->cost;
                    im.firstSolution_ = im.elapsed();
                }
            }
            return first;
        }

        std::string TrimFMT::runBatches(std::vector<Eigen::Vector3d> batch,
                                        const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            for (;;)
            {
                addBatch(batch, ptc);
                if (ptc() || !im.graph_.buildEdges(ptc))
                    break;
                const double before = im.best_ ? im.best_->cost : kInf;
                const bool searchedBefore = im.searched_;
                const std::optional<double> found = searchBatch(before, ptc);
                if (!im.best_ && im.search_.nearestEdge_ >= 0)
                    keepNearest();
                if (im.search_.interrupted_)
                    break;
                ++im.batches_;
                batchesDone_ = static_cast<unsigned int>(im.batches_);
                adopt(found);
                countStall(before, searchedBefore);
                OMPL_DEBUG("%s: batch %zu, %zu positions, %zu pairs, %zu shots, best %.4f J", getName().c_str(),
                           im.batches_, im.graph_.positions_.size(), im.graph_.to_.size(), im.counters_.shots,
                           im.best_ ? im.best_->cost : std::numeric_limits<double>::infinity());
                if (const std::optional<std::string> reason = stopRule())
                    return *reason;
                if (ptc())
                    break;
                batch = nextBatch(ptc);
            }
            return "time limit";
        }

        void TrimFMT::addBatch(std::vector<Eigen::Vector3d> &batch, const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            // Positions in the seabed or an obstacle are dropped; uniform ones replace them (a few rounds), so that a
            // batch over dunes or islands still adds about as many valid positions as asked.
            std::size_t added = 0;
            for (int round = 0; round < 4 && !ptc(); ++round)
            {
                const std::size_t before = im.graph_.positions_.size();
                for (const Eigen::Vector3d &p : batch)
                {
                    if (ptc())
                        break;
                    im.graph_.addPosition(p);
                }
                im.sampled_ += batch.size();
                added += im.graph_.positions_.size() - before;
                const std::size_t wanted = im.batches_ == 0 ? choices_.firstBatch : choices_.batchPositions;
                if (added * 2 >= wanted)
                    break;
                batch = im.batchSampler_->replacements(wanted - added, im.batches_, round);
            }
        }

        std::optional<double> TrimFMT::searchBatch(double before, const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            trimfmt::LabelSearch &search = im.search_;
            // Until the first solution, a weighted search finds a chain after a fraction of the shots; the exact one
            // then searches the same samples, every shot made kept, bounded by that chain. (Searches at weights in
            // between cost more than they save: in a time-aware search their labels arrive at other times and ask for
            // shots the exact one never uses.) A weighted search that finds no chain has expanded every label an
            // exact one would, so there is none. A glide chain does not bound the weighted search: bounded by a chain
            // better than any on the batch's samples, it would have to expand every label below that chain before it
            // could stop (on the default mission, the whole budget), where unbounded it returns its first chain after
            // a fraction of them.
            search.incumbent_ = im.searched_ ? before : kInf;
            search.weight_ = im.searched_ ? 1.0 : firstWeight_;
            std::optional<double> found = search.search(ptc);
            if (found && search.weight_ > 1.0 && !search.interrupted_)
            {
                im.searched_ = true;
                adopt(found);
                search.weight_ = 1.0;
                search.incumbent_ = im.best_ ? im.best_->cost : kInf;
                found = search.search(ptc);
            }
            return found;
        }

        void TrimFMT::adopt(const std::optional<double> &found)
        {
            Impl &im = *impl_;
            // The chain the last search found, if it beats the best: retimed in a time-aware search, kept if it still
            // reaches the goal and is cheaper.
            if (!found || (im.best_ && !(*found < im.best_->cost)))
                return;
            TrimFMTSolution chain = im.chainTo(im.search_.terminalEdge_, true);
            if (im.problem_.timeAware_)
                chain = trimfmt::retimed(im.problem_, im.counters_, std::move(chain));
            if (!chain.exact || (im.best_ && !(chain.cost < im.best_->cost)))
                return;
            im.best_ = std::move(chain);
            bestCost_ = im.best_->cost;
            im.searched_ = true;
            if (im.firstSolution_ < 0.0)
                im.firstSolution_ = im.elapsed();
        }

        void TrimFMT::keepNearest()
        {
            Impl &im = *impl_;
            const int edge = im.search_.nearestEdge_;
            TrimFMTSolution chain = im.problem_.timeAware_
                                        ? trimfmt::retimed(im.problem_, im.counters_, im.chainTo(edge, false))
                                        : trimfmt::checkedPrefix(im.problem_, im.chainTo(edge, false));
            const double distance = im.problem_.goalDistance(chain.nodes.back().position);
            if (distance < im.bestNearest_)
            {
                im.bestNearest_ = distance;
                im.nearest_ = std::move(chain);
            }
        }

        void TrimFMT::countStall(double before, bool searchedBefore)
        {
            Impl &im = *impl_;
            // The search's first chain of its own starts the stop rule afresh, as a first solution does.
            bool improved = (im.best_ && im.best_->cost < before * (1.0 - improvementTolerance_)) ||
                            (im.searched_ && !searchedBefore);
            if (!im.best_)
            {
                // Without a chain, progress is getting nearer the goal, and a graph still small is given time.
                improved = im.bestNearest_ < im.nearestBefore_ * (1.0 - improvementTolerance_) ||
                           im.graph_.positions_.size() < 2 * static_cast<std::size_t>(choices_.firstBatch);
                im.nearestBefore_ = im.bestNearest_;
            }
            im.stall_ = improved ? 0 : im.stall_ + 1;
            if (improved)
                im.positionsAtImprovement_ = im.graph_.positions_.size();
            // The spread starts again from the full spacing once it has shrunk to nothing.
            if (im.best_)
                im.spread_ =
                    improved ? std::min(1.0, 1.5 * im.spread_) : (im.spread_ < 1.0 / 128.0 ? 1.0 : 0.5 * im.spread_);
        }

        std::optional<std::string> TrimFMT::stopRule() const
        {
            const Impl &im = *impl_;
            const std::size_t positions = im.graph_.positions_.size();
            if (maxBatches_ > 0 && im.batches_ >= maxBatches_)
                return "max_batches";
            if (im.best_ && im.best_->cost <= lowerBound_ * (1.0 + improvementTolerance_))
                return "at the lower bound";
            // Without a chain, two batches that bring the search no nearer are evidence enough that more samples will
            // not reach the goal (a wall, a current too strong), and each costs more than the last. With a chain,
            // stop once stall_batches batches in a row brought nothing and the graph has grown by stall_growth since
            // the last improvement: a sampling planner's cost falls with the logarithm of its samples, so a fixed
            // count of batches, an ever smaller share of a growing graph, would stop ever earlier in its convergence.
            // A glide chain alone is no convergence: the batches go on until the search finds chains of its own.
            if (stallBatches_ > 0 && im.best_ && im.searched_ && im.stall_ >= stallBatches_ &&
                static_cast<double>(positions) >=
                    (1.0 + stallGrowth_) * static_cast<double>(im.positionsAtImprovement_))
                return "converged";
            if (stallBatches_ > 0 && !im.best_ && im.stall_ >= std::min(stallBatches_, 2u))
                return "converged";
            const double grown = static_cast<double>(positions + choices_.batchPositions);
            if (im.batchSampler_->pairEstimate(grown) * 24.0 > static_cast<double>(memoryBudgetBytes()) &&
                memoryBudgetBytes() > 0)
                return "memory budget";
            return std::nullopt;
        }

        std::vector<Eigen::Vector3d> TrimFMT::nextBatch(const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            // Half the next batch refines around the best chain (shrinking with every batch), half covers the whole
            // domain so that a different route can still win.
            const std::size_t local = im.best_ ? choices_.batchPositions / 2 : 0;
            const std::size_t global = choices_.batchPositions - local;
            std::vector<Eigen::Vector3d> batch = im.batchSampler_->uniformBatch(global, im.batches_);
            // Without a chain to the goal yet, the glides go on from the reached node nearest to it.
            const std::optional<TrimFMTSolution> &nearest = im.nearest_;
            if (!im.best_ && nearest && !nearest->legs.empty() && im.chainLegs_ > 0)
            {
                double arrival = departureTime_;
                for (const PlanLeg &leg : nearest->legs)
                    arrival += leg.duration;
                const auto chain = im.glides_.fly(nearest->nodes.back().position, arrival, nearest->legs.back().trim,
                                                  im.chainLegs_, ptc);
                for (const auto &glide : chain)
                    batch.push_back(glide.end);
            }
            if (local > 0)
            {
                const auto near = im.batchSampler_->aroundChain(*im.best_, im.spread_, local, im.batches_);
                batch.insert(batch.end(), near.begin(), near.end());
            }
            return batch;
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
