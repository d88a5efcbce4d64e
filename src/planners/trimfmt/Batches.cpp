#include "Impl.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include "ompl_glider/util/Memory.hpp"

namespace ompl
{
    namespace glider
    {
        using trimfmt::kInf;

        std::vector<Eigen::Vector3d> TrimFMT::firstBatch(const ompl::base::PlannerTerminationCondition &ptc)
        {
            Impl &im = *impl_;
            const GliderGoal *goal = im.problem_.gliderGoal_;
            std::vector<Eigen::Vector3d> first = im.batchSampler_->firstBatch(im.start(), goal, im.guide_.get());
            // Glides flown from the start towards the goal in the flow itself join the samples (a grid is the
            // positions asked for, nothing else): a path the search can find even where a current close to the
            // glider's speed leaves uniform positions few edges.
            im.chainLegs_ = sampler_ == TrimSampler::Grid ? 0 : std::max<std::size_t>(choices_.firstBatch, 64);
            const auto chain =
                im.glides_.fly(im.start(), departureTime_, im.problem_.startAttitude_, im.chainLegs_, ptc);
            for (const auto &glide : chain)
                first.push_back(glide.end);
            if (sampler_ != TrimSampler::Grid)
                first.insert(first.end(), warmStart_.begin(), warmStart_.end());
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
    }  // namespace glider
}  // namespace ompl
