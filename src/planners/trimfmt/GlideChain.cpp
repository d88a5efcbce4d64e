#include "GlideChain.hpp"

#include <cmath>
#include <exception>
#include "Glides.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            std::vector<GlideLeg> GlideChain::fly(Eigen::Vector3d p, double t, const Attitude &first, std::size_t legs,
                                                  const ompl::base::PlannerTerminationCondition &ptc)
            {
                std::vector<GlideLeg> chain;
                const GliderGoal *goal = problem_.gliderGoal_;
                const double top = problem_.top_, bottom = problem_.bottom_;
                const double band = bottom - top;
                const double longest = problem_.shooter_.settings().maxDuration;
                if (!goal || !problem_.flow_ || !(band > 0.0) || !(longest > 0.0))
                    return chain;
                bool diving = bottom - p.z() >= p.z() - top;
                Attitude previous = first;
                int stalled = 0;
                while (chain.size() < legs && !ptc())
                {
                    if (problem_.goalDistance(p) <= goal->tolerance())
                        break;
                    const Eigen::Vector2d toGoal = target(p) - p.head<2>();
                    const double remaining = toGoal.norm();
                    if (remaining <= 1e-9)
                        break;
                    // Within an edge's reach, the goal itself ends the chain if a trim flies there.
                    if (problem_.withinReach(p, goal->position()))
                    {
                        Leg last;
                        last.departure = t;
                        problem_.shoot(p, goal->position(), last);
                        if (last.status == Feasible)
                        {
                            chain.push_back({goal->position(), {last.trim, last.duration}});
                            break;
                        }
                    }
                    const Eigen::Vector2d along = toGoal / remaining;
                    Eigen::Vector3d flow;
                    try
                    {
                        flow = problem_.flow_->velocity(p, t);
                    }
                    catch (const std::exception &)
                    {
                        break;  // beyond the forecast: nothing to fly in
                    }
                    // The start's attitude must take the first trim in one change; a node between two legs allows
                    // a change up to each limit on either side of it.
                    const double reach = chain.empty() ? 1.0 : 2.0;
                    const Choice choice = chooseTrim(along, flow, diving ? -1.0 : 1.0, reach, previous);
                    if (!choice.trim)
                        break;
                    stalled = choice.ground > 0.0 ? 0 : stalled + 1;
                    if (stalled > 8)
                        break;
                    const double span = diving ? bottom - p.z() : p.z() - top;
                    double duration = std::min(longest, span / choice.rate);
                    // A glide that ends outside the bounds or the valid water (the seabed under a dive) is halved
                    // and turns there.
                    bool turns = duration == span / choice.rate;
                    const std::optional<Eigen::Vector3d> end = flyGlide(p, t, *choice.trim, duration, turns);
                    if (!end)
                        break;
                    t += duration;
                    chain.push_back({*end, {*choice.trim, duration}});
                    p = *end;
                    previous = *choice.trim;
                    if (turns)
                        diving = !diving;
                }
                return chain;
            }

            Eigen::Vector2d GlideChain::target(const Eigen::Vector3d &p) const
            {
                // The guide's way on, where there is one: in a current stronger than the glider the bearing to the
                // goal leads where it is swept away.
                Eigen::Vector2d target = problem_.gliderGoal_->position().head<2>();
                if (guide_)
                    if (const auto ahead = guide_->aim(p.head<2>(), guideAhead_))
                        target = *ahead;
                if ((target - p.head<2>()).norm() <= 1e-9)
                    target = problem_.gliderGoal_->position().head<2>();
                return target;
            }

            GlideChain::Choice GlideChain::chooseTrim(const Eigen::Vector2d &along, const Eigen::Vector3d &flow,
                                                      double sign, double reach, const Attitude &previous) const
            {
                const GliderModel &model = problem_.model_;
                const double maxGlideChange = problem_.maxGlideChange_, maxHeadingChange = problem_.maxHeadingChange_;
                const double bottom = problem_.bottom_, band = bottom - problem_.top_;
                const Eigen::Vector2d current = flow.head<2>();
                const double cross = along.x() * current.y() - along.y() * current.x();
                Choice best;
                double bestScore = kInf;
                scanGlides(
                    model,
                    [&](double gamma, double s, double v)
                    {
                        const double glide = s * gamma;
                        const double u = v * std::cos(gamma);
                        const double rate = std::abs(v * std::sin(gamma) * s + flow.z());
                        if (s != sign || !(rate > 0.0) ||
                            std::abs(glide - previous.glideAngle) > reach * maxGlideChange)
                            return;
                        // Crab so that the ground track points at the goal where the trim is fast enough, else head
                        // for it; turn no farther than the limits allow.
                        const Eigen::Vector2d water =
                            u >= std::abs(cross)
                                ? ((current.dot(along) + std::sqrt(u * u - cross * cross)) * along - current) / u
                                : along;
                        double heading = std::atan2(water.y(), water.x());
                        const double turn = wrapAngle(heading - previous.heading);
                        const bool turned = std::abs(turn) > reach * maxHeadingChange;
                        if (turned)
                            heading = wrapAngle(previous.heading + std::copysign(reach * maxHeadingChange, turn));
                        const double ground =
                            (u * Eigen::Vector2d(std::cos(heading), std::sin(heading)) + current).dot(along);
                        // The least energy per metre of progress, first among the trims that hold the track, then
                        // among those that turn towards it; failing both, the most progress (a trim that cannot hold
                        // the track drifts off it, which greedy progress along the bearing would otherwise prefer).
                        const double tier = u < std::abs(cross) || !(ground > 0.0) ? 2.0 : turned ? 1.0 : 0.0;
                        const double score =
                            tier * 1e12 +
                            (tier < 2.0
                                 ? (bound_.hotelW_ + bound_.pumpPerDepth_ * bottom * rate / (2.0 * band)) / ground
                                 : 1.0 - ground);
                        if (score < bestScore)
                        {
                            bestScore = score;
                            best.rate = rate;
                            best.ground = ground;
                            best.trim = Attitude{glide, heading, model.ballastFor(glide)};
                        }
                    });
                return best;
            }

            std::optional<Eigen::Vector3d> GlideChain::flyGlide(const Eigen::Vector3d &p, double t,
                                                                const Attitude &trim, double &duration, bool &turns)
            {
                const GliderTrimStateSpace &space = *problem_.space_;
                const Eigen::Vector3d lo = space.lowerBounds(), hi = space.upperBounds();
                std::optional<Eigen::Vector3d> end;
                bool shortened = false;
                for (int halving = 0; halving < 4 && !end;)
                {
                    try
                    {
                        const Trajectory path = integrateConstantVelocity(
                            *problem_.flow_, problem_.model_.waterVelocity(trim), p, t, duration, problem_.integrator_);
                        Eigen::Vector3d q = path.back().p;
                        for (int axis = 0; axis < 3; ++axis)
                            if (space.isDegenerate(axis))
                                q[axis] = lo[axis];
                        const bool across = (q.head<2>().array() < lo.head<2>().array()).any() ||
                                            (q.head<2>().array() > hi.head<2>().array()).any();
                        if (!across && !shortened && (q.z() < lo.z() || q.z() > hi.z()))
                        {
                            // The rate taken at the glide's start (the flow's w changes along it) carried it past the
                            // band's edge: it ends just inside instead, since a halved glide would turn mid-band and
                            // cost a pump more.
                            const double edge = q.z() < lo.z() ? lo.z() : hi.z();
                            const double fraction = (edge - p.z()) / (q.z() - p.z());
                            shortened = true;
                            if (fraction > 0.0 && fraction < 1.0)
                            {
                                duration *= 0.999 * fraction;
                                turns = true;
                                continue;
                            }
                        }
                        if (!across && q.z() >= lo.z() && q.z() <= hi.z())
                        {
                            // The whole glide, not only its end: a dive that passes through a dune's crest would make
                            // the chain a plan the collision check then refuses.
                            space.fromVehicleState({q, problem_.probeAttitude_}, problem_.scratch_);
                            if (problem_.si_->isValid(problem_.scratch_) && problem_.pathFree(path))
                                end = q;
                        }
                    }
                    catch (const std::exception &)
                    {
                        // The flow ends before the glide does: try a shorter one.
                    }
                    if (!end)
                    {
                        duration *= 0.5;
                        turns = true;
                        ++halving;
                    }
                }
                return end;
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
