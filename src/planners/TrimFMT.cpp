#include "ompl_glider/planners/TrimFMT.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <optional>
#include <queue>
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
#include "ompl_glider/util/ThreadPool.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double kInf = std::numeric_limits<double>::infinity();
        }  // namespace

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

        namespace
        {
            /** \brief Speeds of the glider over its admissible trims in a flow with the given bounds, for the reach
                tests and the energy lower bound. */
            struct Kinematics
            {
                double horizontalMax{0.0};
                double verticalMax{0.0};
                double slopeMin{0.0};
            };

            /** \brief Calls fn(|gamma|, sign, V) over a dense scan of the admissible glides of both signs. */
            template <typename Fn>
            void scanGlides(const GliderModel &model, const Fn &fn)
            {
                constexpr int samples = 512;
                for (int i = 0; i <= samples; ++i)
                {
                    const double gamma =
                        model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * i / samples;
                    for (double sign : {1.0, -1.0})
                        if (const auto v = model.glideSpeed(sign * gamma, model.ballastFor(sign * gamma)))
                            fn(gamma, sign, *v);
                }
            }

            Kinematics kinematics(const GliderModel &model, double current, double vertical)
            {
                Kinematics k;
                k.horizontalMax = model.maxHorizontalSpeed();
                k.verticalMax = model.maxSpeed();
                // The slope a single trim flies is (V sin - w) / (V cos + c) at best; it is smooth in gamma, so a
                // dense scan with a 1 % margin bounds its minimum from below.
                double slope = std::numeric_limits<double>::infinity();
                scanGlides(
                    model, [&](double gamma, double, double v)
                    { slope = std::min(slope, (v * std::sin(gamma) - vertical) / (v * std::cos(gamma) + current)); });
                k.slopeMin = std::isfinite(slope) && slope > 0.0 ? 0.99 * slope : 0.0;
                return k;
            }

            /** \brief The still-water dive angle magnitude that flies a full-band sawtooth for the least energy per
                metre: hotel load over the horizontal speed against one pump at the bottom per two half-yos. */
            double economicalGlide(const GliderModel &model, const EnergyModel &energy, double top, double bottom)
            {
                const double band = bottom - top;
                if (!(band > 0.0))
                    return model.glideAngleMin();
                const auto &c = energy.coefficients();
                const double pump = c.etaPump * model.params().g * model.params().mbMax * bottom;
                double best = model.glideAngleMin(), bestCost = std::numeric_limits<double>::infinity();
                scanGlides(model,
                           [&](double gamma, double sign, double v)
                           {
                               const double cost =
                                   c.hotelW / (v * std::cos(gamma)) + pump * std::tan(gamma) / (2.0 * band);
                               if (sign < 0.0 && cost < bestCost)
                               {
                                   bestCost = cost;
                                   best = gamma;
                               }
                           });
                return best;
            }

            /** \brief A lower bound on the energy per metre of horizontal progress of any stretch between two pumps.
                A half-yo of depth span d at glide angle gamma advances at most d (V cos + c) / (V sin - w) and takes
                at least d / (V sin - w); its share of the pump at the bottom z is eta g m_b z / 2, and z / (z - top)
                is smallest at the bottom of the band. So every metre costs at least
                min over gamma of [hotel + eta g m_b bottom (V sin - w) / (2 band)] / (V cos + c). */
            double pairedCostPerMetre(const GliderModel &model, const EnergyCoefficients &c, double top, double bottom,
                                      double current, double vertical)
            {
                const double band = bottom - top;
                const double pump = band > 0.0 ? c.etaPump * model.params().g * model.params().mbMax * bottom : 0.0;
                double best = std::numeric_limits<double>::infinity();
                scanGlides(model,
                           [&](double gamma, double, double v)
                           {
                               const double sink = std::max(0.0, v * std::sin(gamma) - vertical);
                               const double pumpPerMetre = band > 0.0 ? pump * sink / (2.0 * band) : 0.0;
                               best = std::min(best, (c.hotelW + pumpPerMetre) / (v * std::cos(gamma) + current));
                           });
                // The scan can miss the minimum between samples by a little; 1 % keeps the bound below it.
                const double hotelOnly = c.hotelW / (model.maxHorizontalSpeed() + current);
                return std::isfinite(best) ? std::max(best * 0.99, hotelOnly) : hotelOnly;
            }

            /** \brief A time scale (s) of the flow's change between \a lower and \a upper from \a t0 over \a horizon:
                its speed bound over the fastest change of the velocity found on a lattice of positions and times (a
                minute's central difference). A sample, not a bound: it only sets how finely the search rounds the
                departure times of its shots, and the chain found is flown again at its true times anyway. */
            double flowTimeScale(const FlowField &flow, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                 double t0, double horizon)
            {
                constexpr int cells = 5, times = 24;
                const double delta = std::min(60.0, horizon / times);
                double rate = 0.0;
                for (int k = 0; k < times; ++k)
                    for (int i = 0; i < cells * cells * cells; ++i)
                    {
                        const Eigen::Vector3d f((i % cells + 0.5) / cells, ((i / cells) % cells + 0.5) / cells,
                                                (i / (cells * cells) + 0.5) / cells);
                        const Eigen::Vector3d p = lower + (upper - lower).cwiseProduct(f);
                        const double t = t0 + delta + (horizon - 2.0 * delta) * k / (times - 1);
                        try
                        {
                            const Eigen::Vector3d change = flow.velocity(p, t + delta) - flow.velocity(p, t - delta);
                            rate = std::max(rate, change.norm() / (2.0 * delta));
                        }
                        catch (const std::exception &)
                        {
                            // Beyond the forecast's window or extent: nothing to sample there.
                        }
                    }
                return rate > 0.0 ? flow.maxSpeedIn(lower, upper) / rate : std::numeric_limits<double>::infinity();
            }

            /** \brief A one-line proof that no plan reaches the goal, or "": in a steady uniform current c every
                plan's mean horizontal ground velocity lies in the disk of radius u around c, u the top horizontal
                speed through the water over the trims the model allows (a dense scan, 1 % above its maximum), since
                each leg flies one such trim. The goal region is seen from the start within the cone of half-angle
                asin(tolerance / distance) about its bearing; if the disk stays at least u from that cone, no mix of
                trims, durations and headings ends there. Other flows get no proof. */
            std::string uniformCurrentProof(const FlowField &flow, const GliderModel &model,
                                            const Eigen::Vector3d &start, const Eigen::Vector3d &goal, double tolerance,
                                            double time)
            {
                if (flow.typeName() != "uniform" || flow.isTimeVarying())
                    return "";
                const Eigen::Vector2d c = flow.velocity(start, time).head<2>();
                const Eigen::Vector2d offset = (goal - start).head<2>();
                const double distance = offset.norm(), speed = c.norm();
                if (distance <= tolerance || !(speed > 0.0))
                    return "";
                double top = model.maxHorizontalSpeed();
                scanGlides(model, [&](double gamma, double, double v) { top = std::max(top, v * std::cos(gamma)); });
                top *= 1.01;
                const double halfAngle = std::asin(tolerance / distance);
                const double off = std::acos(std::clamp(c.dot(offset) / (speed * distance), -1.0, 1.0));
                const double gap = off <= halfAngle           ? 0.0
                                   : off < halfAngle + M_PI_2 ? speed * std::sin(off - halfAngle)
                                                              : speed;
                if (gap < top)
                    return "";
                std::ostringstream out;
                out.precision(3);
                out << std::fixed << "the current is stronger than the vehicle: the uniform current of " << speed
                    << " m/s towards " << std::fmod(std::atan2(c.x(), c.y()) * 180.0 / M_PI + 360.0, 360.0)
                    << " deg lies " << gap << " m/s from every ground velocity heading into the goal region (bearing "
                    << std::fmod(std::atan2(offset.x(), offset.y()) * 180.0 / M_PI + 360.0, 360.0)
                    << " deg), no less than the glider's top horizontal speed through the water over its allowed trims "
                       "("
                    << top << " m/s with a 1 % margin)";
                return out.str();
            }

            std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t batch)
            {
                std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + batch * 0xBF58476D1CE4E5B9ull + 1;
                z = (z ^ (z >> 30)) * 0x94D049BB133111EBull;
                return z ^ (z >> 31);
            }
        }  // namespace

        struct TrimFMT::Impl
        {
            enum : std::uint8_t
            {
                NotShot,
                Feasible,
                Infeasible
            };
            enum : std::uint8_t
            {
                Unchecked,
                Free,
                Blocked
            };

            /** \brief One glide of a glide chain: where it ends, and the trim and duration that fly it. */
            struct GlideLeg
            {
                Eigen::Vector3d end;
                PlanLeg leg;
            };

            /** \brief A shot between an ordered pair of positions departing at one time, kept for every later
                batch. */
            struct Leg
            {
                Attitude trim;
                double duration{0.0};
                /** \brief When the shot departs (s). */
                double departure{0.0};
                /** \brief The trim's moving-mass position x_p (m), for pricing changes without the model. */
                double mass{0.0};
                std::uint8_t status{NotShot};
                std::uint8_t collision{Unchecked};
            };
            static constexpr std::uint32_t kNoLeg = std::numeric_limits<std::uint32_t>::max();

            /** \brief The cheapest node attitude between an arriving and a leaving trim, and its cost. */
            struct Junction
            {
                bool feasible{false};
                double cost{0.0};
                Attitude node;
            };

            struct Entry
            {
                enum Kind : std::uint8_t
                {
                    Label,
                    Pending,
                    Terminal
                };
                double f;
                std::uint32_t id;
                Kind kind;
                bool operator>(const Entry &o) const
                {
                    return f > o.f || (f == o.f && (kind > o.kind || (kind == o.kind && id > o.id)));
                }
            };

            /** \brief Plan with the model, energy and limits of \a original in \a flow, shooting every edge from its
                start's arrival time if \a timeAware, else from \a departure. */
            Impl(const ompl::base::SpaceInformationPtr &si, const TrimShooter &original, FlowFieldPtr flow,
                 bool timeAware, ShotMethod method, double maxDuration, unsigned int seeds, double departure,
                 unsigned int threads)
                : si_(si),
                  space_(si->getStateSpace()->as<GliderTrimStateSpace>()),
                  model_(original.model()),
                  energy_(original.energyModel()),
                  flow_(std::move(flow)),
                  env_(original.environment()),
                  maxGlideChange_(original.settings().maxGlideChange),
                  maxHeadingChange_(original.settings().maxHeadingChange),
                  integrator_(original.settings().integrator),
                  shooter_(original.model(), original.energyModel(), flow_, nullptr,
                           relaxed(original.settings(), method, maxDuration, seeds)),
                  departure_(departure),
                  timeAware_(timeAware),
                  pool_(threads),
                  scratch_(si->allocState())
            {
            }

            ~Impl()
            {
                for (ompl::base::State *s : states_)
                    si_->freeState(s);
                si_->freeState(scratch_);
            }

            /** \brief The shooter settings for position-level shots: no environment and no change limits (both are
                applied per node afterwards), the requested method and longest duration. */
            static ShooterSettings relaxed(ShooterSettings settings, ShotMethod method, double maxDuration,
                                           unsigned int seeds)
            {
                settings.method = method;
                settings.seedGlideAngles = static_cast<int>(seeds);
                settings.maxDuration = maxDuration;
                settings.maxGlideChange = 4.0 * M_PI;
                settings.maxHeadingChange = 4.0 * M_PI;
                return settings;
            }

            bool compatible(const Attitude &a, const Attitude &b) const
            {
                return std::abs(b.glideAngle - a.glideAngle) <= maxGlideChange_ &&
                       std::abs(wrapAngle(b.heading - a.heading)) <= maxHeadingChange_;
            }

            /** \brief Add a position unless it is invalid or known; returns its index or -1. */
            int addPosition(const Eigen::Vector3d &p)
            {
                space_->fromVehicleState({p, probeAttitude_}, scratch_);
                if (!si_->isValid(scratch_))
                    return -1;
                const Eigen::Vector3d snapped = space_->toVehicleState(scratch_).position;
                const auto key = std::array<double, 3>{snapped.x(), snapped.y(), snapped.z()};
                if (auto it = positionIndex_.find(key); it != positionIndex_.end())
                    return it->second;
                const int id = static_cast<int>(positions_.size());
                positionIndex_.emplace(key, id);
                positions_.push_back(snapped);
                goalAt_.push_back(gliderGoal_ && goalDistance(id) <= gliderGoal_->tolerance());
                return id;
            }

            /** \brief Whether q -> r can be one edge: within the reach and at a slope some trim flies. */
            bool withinReach(const Eigen::Vector3d &q, const Eigen::Vector3d &r) const
            {
                const double horizontal = (r - q).head<2>().norm();
                const double vertical = std::abs(r.z() - q.z());
                return (horizontal > 0.0 || vertical > 0.0) && horizontal <= reachHorizontal_ &&
                       vertical <= reachVertical_ && vertical >= slopeMin_ * horizontal;
            }

            /** \brief The candidate pairs of all positions (CSR, each position's targets ascending), legs of earlier
                batches reattached by merging with the previous lists. Returns false if \a ptc fired. Buckets on the
                horizontal reach keep it linear in the pairs. */
            bool buildEdges(const ompl::base::PlannerTerminationCondition &ptc)
            {
                const std::size_t n = positions_.size();
                const double cell = std::max(reachHorizontal_, 1e-9);
                auto cellOf = [&](const Eigen::Vector3d &p)
                {
                    return std::array<long long, 2>{static_cast<long long>(std::floor(p.x() / cell)),
                                                    static_cast<long long>(std::floor(p.y() / cell))};
                };
                std::map<std::array<long long, 2>, std::vector<int>> buckets;
                for (std::size_t p = 0; p < n; ++p)
                    buckets[cellOf(positions_[p])].push_back(static_cast<int>(p));
                std::vector<std::size_t> oldBegin;
                std::vector<int> oldTo;
                std::vector<std::uint32_t> oldLeg;
                oldBegin.swap(begin_);
                oldTo.swap(to_);
                oldLeg.swap(leg_);
                const std::size_t oldPositions = oldBegin.empty() ? 0 : oldBegin.size() - 1;
                begin_.assign(n + 1, 0);
                pruned_ = 0;
                // Reserve the neighbours' count, an upper bound on the pairs: growing by doubling would copy tens of
                // megabytes in one step the stop cannot interrupt; reserved, the pages fill as the loop (which
                // polls) writes them.
                std::size_t bound = 0;
                for (std::size_t p = 0; p < n; ++p)
                {
                    const auto c = cellOf(positions_[p]);
                    for (long long dx = -1; dx <= 1; ++dx)
                        for (long long dy = -1; dy <= 1; ++dy)
                            if (const auto it = buckets.find({c[0] + dx, c[1] + dy}); it != buckets.end())
                                bound += it->second.size();
                }
                to_.reserve(bound);
                leg_.reserve(bound);
                std::vector<int> targets;
                for (std::size_t p = 0; p < n; ++p)
                {
                    if (ptc())
                        return false;
                    begin_[p] = to_.size();
                    targets.clear();
                    const auto c = cellOf(positions_[p]);
                    std::size_t near = 0;
                    for (long long dx = -1; dx <= 1; ++dx)
                        for (long long dy = -1; dy <= 1; ++dy)
                        {
                            const auto it = buckets.find({c[0] + dx, c[1] + dy});
                            if (it == buckets.end())
                                continue;
                            for (int q : it->second)
                            {
                                if (q == static_cast<int>(p))
                                    continue;
                                ++near;
                                if (withinReach(positions_[p], positions_[q]))
                                    targets.push_back(q);
                            }
                        }
                    std::sort(targets.begin(), targets.end());
                    pruned_ += near - targets.size();
                    std::size_t old = p < oldPositions ? oldBegin[p] : 0;
                    const std::size_t oldEnd = p < oldPositions ? oldBegin[p + 1] : 0;
                    for (int q : targets)
                    {
                        while (old < oldEnd && oldTo[old] < q)
                            ++old;
                        to_.push_back(q);
                        leg_.push_back(old < oldEnd && oldTo[old] == q ? oldLeg[old] : kNoLeg);
                    }
                }
                begin_[n] = to_.size();
                return true;
            }

            /** \brief The still-water attitude from p towards q, clamped into the limits: a neutral starting
                attitude for position-level shots that depends on the positions only. */
            Attitude towards(const Eigen::Vector3d &p, const Eigen::Vector3d &q) const
            {
                const Eigen::Vector3d d = q - p;
                const double horizontal = d.head<2>().norm();
                double gamma = std::atan2(-d.z(), horizontal);
                const double sign = gamma >= 0.0 ? 1.0 : -1.0;
                gamma = sign * std::clamp(std::abs(gamma), model_.glideAngleMin(), model_.glideAngleMax());
                return {gamma, horizontal > 0.0 ? std::atan2(d.y(), d.x()) : 0.0, model_.ballastFor(gamma)};
            }

            /** \brief The end points of up to \a legs glides flown from \a p at time \a t, arriving in \a first,
                towards the goal (none
                without a GliderGoal or a depth band). Each glide takes the trim whose ground velocity in the local
                flow points at the goal for the least energy per metre of progress (hotel load and its share of a
                full-band pump) among those the change limits allow from the last leg (turned as far as they allow
                when the goal's bearing lies beyond them), dives or climbs to the far side of the band (or for the
                longest edge), and is
                integrated in the planning flow, so that every pair of consecutive points is an edge some trim flies
                by construction. Uniform positions join by such an edge only when their ground-frame slope lies in
                the narrow band a current leaves (see docs/thesis-reproduction.md), so without these chains a
                current near the glider's speed leaves the graph without a path. A glide that leaves the bounds or
                meets the seabed or an obstacle on its way is halved (a few times) before the chain stops there. */
            std::vector<GlideLeg> glideChain(Eigen::Vector3d p, double t, const Attitude &first, std::size_t legs,
                                             const ompl::base::PlannerTerminationCondition &ptc)
            {
                std::vector<GlideLeg> chain;
                const double band = bottom_ - top_;
                const double longest = shooter_.settings().maxDuration;
                if (!gliderGoal_ || !flow_ || !(band > 0.0) || !(longest > 0.0))
                    return chain;
                bool diving = bottom_ - p.z() >= p.z() - top_;
                Attitude previous = first;
                int stalled = 0;
                const Eigen::Vector3d lo = space_->lowerBounds(), hi = space_->upperBounds();
                while (chain.size() < legs && !ptc())
                {
                    if (goalDistance(p) <= gliderGoal_->tolerance())
                        break;
                    // The guide's way on, where there is one: in a current stronger than the glider the bearing to
                    // the goal leads where it is swept away.
                    Eigen::Vector2d target = gliderGoal_->position().head<2>();
                    if (guide_)
                        if (const auto ahead = guide_->aim(p.head<2>(), guideAhead_))
                            target = *ahead;
                    if ((target - p.head<2>()).norm() <= 1e-9)
                        target = gliderGoal_->position().head<2>();
                    const Eigen::Vector2d toGoal = target - p.head<2>();
                    const double remaining = toGoal.norm();
                    if (remaining <= 1e-9)
                        break;
                    // Within an edge's reach, the goal itself ends the chain if a trim flies there.
                    if (withinReach(p, gliderGoal_->position()))
                    {
                        Leg last;
                        last.departure = t;
                        shoot(p, gliderGoal_->position(), last);
                        if (last.status == Feasible)
                        {
                            chain.push_back({gliderGoal_->position(), {last.trim, last.duration}});
                            break;
                        }
                    }
                    const Eigen::Vector2d along = toGoal / remaining;
                    Eigen::Vector3d flow;
                    try
                    {
                        flow = flow_->velocity(p, t);
                    }
                    catch (const std::exception &)
                    {
                        break;  // beyond the forecast: nothing to fly in
                    }
                    const Eigen::Vector2d current = flow.head<2>();
                    const double cross = along.x() * current.y() - along.y() * current.x();
                    const double sign = diving ? -1.0 : 1.0;
                    // The start's attitude must take the first trim in one change; a node between two legs allows
                    // a change up to each limit on either side of it.
                    const double reach = chain.empty() ? 1.0 : 2.0;
                    std::optional<Attitude> trim;
                    double bestScore = kInf, bestRate = 0.0, bestGround = 0.0;
                    scanGlides(
                        model_,
                        [&](double gamma, double s, double v)
                        {
                            const double glide = s * gamma;
                            const double u = v * std::cos(gamma);
                            const double rate = std::abs(v * std::sin(gamma) * s + flow.z());
                            if (s != sign || !(rate > 0.0) ||
                                std::abs(glide - previous.glideAngle) > reach * maxGlideChange_)
                                return;
                            // Crab so that the ground track points at the goal where the trim is fast
                            // enough, else head for it; turn no farther than the limits allow.
                            const Eigen::Vector2d water =
                                u >= std::abs(cross)
                                    ? ((current.dot(along) + std::sqrt(u * u - cross * cross)) * along - current) / u
                                    : along;
                            double heading = std::atan2(water.y(), water.x());
                            const double turn = wrapAngle(heading - previous.heading);
                            const bool turned = std::abs(turn) > reach * maxHeadingChange_;
                            if (turned)
                                heading = wrapAngle(previous.heading + std::copysign(reach * maxHeadingChange_, turn));
                            const double ground =
                                (u * Eigen::Vector2d(std::cos(heading), std::sin(heading)) + current).dot(along);
                            // The least energy per metre of progress, first among the trims that hold the
                            // track, then among those that turn towards it; failing both, the most progress
                            // (a trim that cannot hold the track drifts off it, which greedy progress along
                            // the bearing would otherwise prefer).
                            const double tier = u < std::abs(cross) || !(ground > 0.0) ? 2.0 : turned ? 1.0 : 0.0;
                            const double score =
                                tier * 1e12 + (tier < 2.0
                                                   ? (hotelW_ + pumpPerDepth_ * bottom_ * rate / (2.0 * band)) / ground
                                                   : 1.0 - ground);
                            if (score < bestScore)
                            {
                                bestScore = score;
                                bestRate = rate;
                                bestGround = ground;
                                trim = Attitude{glide, heading, model_.ballastFor(glide)};
                            }
                        });
                    if (!trim)
                        break;
                    stalled = bestGround > 0.0 ? 0 : stalled + 1;
                    if (stalled > 8)
                        break;
                    const double span = diving ? bottom_ - p.z() : p.z() - top_;
                    double duration = std::min(longest, span / bestRate);
                    // A glide that ends outside the bounds or the valid water (the seabed under a dive) is halved
                    // and turns there.
                    bool turns = duration == span / bestRate;
                    std::optional<Eigen::Vector3d> end;
                    bool shortened = false;
                    for (int halving = 0; halving < 4 && !end;)
                    {
                        try
                        {
                            const Trajectory path = integrateConstantVelocity(*flow_, model_.waterVelocity(*trim), p, t,
                                                                              duration, integrator_);
                            Eigen::Vector3d q = path.back().p;
                            for (int axis = 0; axis < 3; ++axis)
                                if (space_->isDegenerate(axis))
                                    q[axis] = lo[axis];
                            const bool across = (q.head<2>().array() < lo.head<2>().array()).any() ||
                                                (q.head<2>().array() > hi.head<2>().array()).any();
                            if (!across && !shortened && (q.z() < lo.z() || q.z() > hi.z()))
                            {
                                // The rate taken at the glide's start (the flow's w changes along it) carried it
                                // past the band's edge: it ends just inside instead, since a halved glide would
                                // turn mid-band and cost a pump more.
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
                                // The whole glide, not only its end: a dive that passes through a dune's crest
                                // would make the chain a plan the collision check then refuses.
                                space_->fromVehicleState({q, probeAttitude_}, scratch_);
                                if (si_->isValid(scratch_) && pathFree(path))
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
                    if (!end)
                        break;
                    t += duration;
                    chain.push_back({*end, {*trim, duration}});
                    p = *end;
                    previous = *trim;
                    if (turns)
                        diving = !diving;
                }
                return chain;
            }

            /** \brief Run \a work(i) for i in [0, n) in the pool; false if \a ptc stopped it (each worker polls it
                before an item, so a stop costs at most one item per thread). */
            template <typename Work>
            bool runCancellable(std::size_t n, const ompl::base::PlannerTerminationCondition &ptc, const Work &work)
            {
                return pool_.run(
                    n, [&](std::size_t i) { work(i); }, [&] { return static_cast<bool>(ptc()); });
            }

            /** \brief Give edge \a e (out of position \a p) a new leg departing at \a departure. */
            void attachLeg(int p, std::size_t e, double departure)
            {
                leg_[e] = static_cast<std::uint32_t>(legs_.size());
                legs_.emplace_back();
                legs_.back().departure = departure;
                legEnds_.emplace_back(p, to_[e]);
            }

            /** \brief When the search shoots an edge out of label \a parent (-1: the start): the parent's arrival
                time rounded to the time step from the departure, or the departure in a frozen search. */
            double departureAfter(int parent) const
            {
                if (!timeAware_ || parent < 0)
                    return departure_;
                return departure_ + std::round((time_[parent] - departure_) / timeStep_) * timeStep_;
            }

            /** \brief The leg of edge \a e (attached) departing at \a departure, made unshot on first request.
                The key is the departure rounded to the time step (departureAfter): every label at a position arrives
                at its own time, and a key of exact times would shoot every pair again for each of them, the pairs
                no trim connects above all, most of a batch's shots. A leg shot at the rounded time misses its target
                at the true one by the flow's change over half a step, so the chain found is flown again at its
                true times (retimed) before it becomes a plan. */
            std::uint32_t legAt(std::size_t e, double departure)
            {
                const std::uint32_t first = leg_[e];
                // A pair no trim connects when the search first asked is taken as unconnectable at every time: most
                // pairs within the reach are out of every trim's reach whenever they are asked (nine in ten shots
                // of the default mission), and shooting them again for every time step would triple a batch.
                if (legs_[first].departure == departure || legs_[first].status == Infeasible)
                    return first;
                const auto [it, added] =
                    timedLegs_.try_emplace({first, departure}, static_cast<std::uint32_t>(legs_.size()));
                if (added)
                {
                    legs_.emplace_back();
                    legs_.back().departure = departure;
                    legEnds_.push_back(legEnds_[first]);
                }
                return it->second;
            }

            /** \brief Shoot the listed legs in parallel; false if \a ptc stopped it (done shots are kept, an unfinished
                one stays NotShot). */
            bool shootLegs(const std::vector<std::uint32_t> &todo, const ompl::base::PlannerTerminationCondition &ptc)
            {
                const bool finished = runCancellable(todo.size(), ptc,
                                                     [&](std::size_t i)
                                                     {
                                                         const auto [from, to] = legEnds_[todo[i]];
                                                         shoot(positions_[from], positions_[to], legs_[todo[i]]);
                                                     });
                for (std::uint32_t l : todo)
                    if (legs_[l].status != NotShot)
                    {
                        ++shots_;
                        shotsFeasible_ += legs_[l].status == Feasible;
                    }
                return finished;
            }

            void shoot(const Eigen::Vector3d &from, const Eigen::Vector3d &to, Leg &leg) const
            {
                const Shot shot = shooter_.shoot(VehicleState{from, towards(from, to)}, to, leg.departure);
                leg.trim = shot.trim;
                leg.duration = shot.duration;
                const auto mass =
                    shot.feasible() ? model_.movingMassPosition(shot.trim.glideAngle, shot.trim.ballast) : std::nullopt;
                leg.mass = mass.value_or(0.0);
                leg.status = mass ? Feasible : Infeasible;
            }

            /** \brief Whether an integrated leg stays within the bounds and clear of the environment. */
            bool pathFree(const Trajectory &path) const
            {
                std::vector<Eigen::Vector3d> polyline;
                polyline.reserve(path.size());
                const double slack = 1e-6;
                for (const TrajectoryPoint &point : path)
                {
                    for (int axis = 0; axis < 3; ++axis)
                        if (point.p[axis] < space_->lowerBounds()[axis] - slack ||
                            point.p[axis] > space_->upperBounds()[axis] + slack)
                            return false;
                    polyline.push_back(point.p);
                }
                return !env_ || env_->isPathValid(polyline);
            }

            /** \brief pathFree() of \a leg flown from \a from. */
            bool trajectoryFree(const Eigen::Vector3d &from, const Leg &leg) const
            {
                try
                {
                    return pathFree(integrateConstantVelocity(*flow_, model_.waterVelocity(leg.trim), from,
                                                              leg.departure, leg.duration, integrator_));
                }
                catch (const std::exception &)
                {
                    // A trajectory the flow cannot follow (beyond its window or extent) is no usable edge.
                    return false;
                }
            }

            /** \brief The node between trims \a in and \a out at depth \a depth. The leaving trim itself when both
                limits allow it, which the triangle inequality of every change cost makes optimal; otherwise the
                cheapest of the attitudes at the limits of either trim and at the glide-angle bounds, with the
                heading turned as far towards \a out as the limit from \a in allows. */
            Junction junction(const Leg &in, const Leg &out, double depth) const
            {
                if (compatible(in.trim, out.trim))
                    return {true, energy_.transition(in.trim, in.mass, out.trim, out.mass, depth).total(), out.trim};
                const double turn = wrapAngle(out.trim.heading - in.trim.heading);
                if (std::abs(turn) > 2.0 * maxHeadingChange_ ||
                    std::abs(out.trim.glideAngle - in.trim.glideAngle) > 2.0 * maxGlideChange_)
                    return {};
                const double heading = wrapAngle(
                    out.trim.heading - std::copysign(std::max(0.0, std::abs(turn) - maxHeadingChange_), turn));
                const double a = in.trim.glideAngle, b = out.trim.glideAngle, g = maxGlideChange_;
                const double lo = model_.glideAngleMin(), hi = model_.glideAngleMax();
                Junction best;
                for (double gamma : {b, a, a + g, a - g, b + g, b - g, lo, -lo, hi, -hi})
                {
                    if (std::abs(gamma) < lo || std::abs(gamma) > hi || std::abs(gamma - a) > g ||
                        std::abs(b - gamma) > g)
                        continue;
                    const Attitude node{gamma, heading, model_.ballastFor(gamma)};
                    const auto mass = model_.movingMassPosition(node.glideAngle, node.ballast);
                    if (!mass)
                        continue;
                    const double cost = energy_.transition(in.trim, in.mass, node, *mass, depth).total() +
                                        energy_.transition(node, *mass, out.trim, out.mass, depth).total();
                    if (!best.feasible || cost < best.cost)
                        best = {true, cost, node};
                }
                return best;
            }

            /** \brief The admissible lower bound on the energy from position \a p, arriving in a dive if \a diving,
                to the goal (0 without a GliderGoal). */
            double costToGo(const Eigen::Vector3d &p, bool diving) const
            {
                if (!gliderGoal_)
                    return 0.0;
                const Eigen::Vector3d &g = gliderGoal_->position();
                const double tol = gliderGoal_->tolerance();
                const double horizontal = std::max(0.0, (p - g).head<2>().norm() - tol);
                const double vertical = gliderGoal_->anyDepth() ? 0.0 : std::max(0.0, std::abs(p.z() - g.z()) - tol);
                double hotelPerMetre = hotelW_ / groundSpeed_;
                if (uniformCurrent_ && horizontal > 0.0)
                {
                    // In a uniform current c the progress along the bearing b to the goal is at most c . b plus the
                    // top horizontal speed per second; where that is not positive the goal cannot be reached at all.
                    const double towards = horizontalMax_ + uniformCurrent_->dot((g - p).head<2>().normalized());
                    if (!(towards > 1e-3 * horizontalMax_))
                        return kInf;
                    hotelPerMetre = std::max(hotelPerMetre, hotelW_ / towards);
                }
                const double byTime = hotelW_ * vertical / verticalSpeed_;
                if (!(slopeMin_ > 0.0))
                    return std::max(byTime, hotelPerMetre * horizontal);
                // Every pump at depth z_i pairs a dive and a climb, each advancing at most (z_i - top) / slope; only a
                // climb from here and a dive into the goal go unpaired, and paired metres cost at least
                // perMetre_ (pairedCostPerMetre).
                const double advance = 1.0 / slopeMin_;
                const double goalBottom = gliderGoal_->anyDepth() ? bottom_ : std::min(bottom_, g.z() + tol);
                const double unpaired = advance * (std::max(0.0, p.z() - top_) + std::max(0.0, goalBottom - top_));
                const double paired = std::max(0.0, horizontal - unpaired);
                const double bound = std::max(
                    byTime, std::max(perMetre_, hotelPerMetre) * paired + hotelPerMetre * (horizontal - paired));
                // A dive can only go deeper until it pumps, so a goal above must be paid with a pump at least here.
                if (diving && !gliderGoal_->anyDepth() && g.z() + tol < p.z())
                    return std::max(bound, hotelPerMetre * horizontal + pumpPerDepth_ * p.z());
                return bound;
            }

            /** \brief costToGo at the end of edge \a e, whose leg is shot. */
            double costToGo(std::size_t e) const
            {
                return costToGo(positions_[to_[e]], legs_[labelLeg_[e]].trim.glideAngle < 0.0);
            }

            /** \brief Whether an edge arriving at \a q in \a trim ends the plan, and the final change's cost. */
            std::optional<double> arrival(int q, const Attitude &trim)
            {
                if (gliderGoal_)
                {
                    if (!goalAt_[q])
                        return std::nullopt;
                    const auto &required = gliderGoal_->attitude();
                    if (!required)
                        return 0.0;
                    if (!compatible(trim, *required))
                        return std::nullopt;
                    return energy_.transition(trim, *required, positions_[q].z()).total();
                }
                space_->fromVehicleState({positions_[q], trim}, scratch_);
                if (!goal_->isSatisfied(scratch_))
                    return std::nullopt;
                return 0.0;
            }

            /** \brief The cheapest collision-free chain on the current pairs: A* that trusts unchecked edges, then
                checks the chain it found and searches again without the blocked ones (Lazy PRM). Open water needs
                one pass; after a few blocked chains (dunes, islands) every expanded edge is checked as it is taken. */
            std::optional<double> search(const ompl::base::PlannerTerminationCondition &ptc)
            {
                constexpr int lazyPasses = 8;
                for (int pass = 0;; ++pass)
                {
                    const bool eager = pass >= lazyPasses;
                    const auto found = searchOnce(ptc, eager);
                    if (interrupted_)
                        return std::nullopt;
                    if (!found)
                        return std::nullopt;
                    if (eager)
                        return found;
                    std::vector<int> chain;
                    for (int e = terminalEdge_; e >= 0; e = parent_[e])
                        if (legs_[labelLeg_[e]].collision == Unchecked)
                            chain.push_back(e);
                    if (!runCancellable(chain.size(), ptc, [&](std::size_t i) { check(chain[i]); }))
                        return interrupt();
                    for (int e : chain)
                    {
                        ++collisionChecks_;
                        collisions_ += legs_[labelLeg_[e]].collision == Blocked;
                    }
                    if (std::none_of(chain.begin(), chain.end(),
                                     [&](int e) { return legs_[labelLeg_[e]].collision == Blocked; }))
                        return found;
                }
            }

            /** \brief Collision-check the leg of edge \a e's label along its integrated trajectory. */
            void check(std::size_t e)
            {
                Leg &leg = legs_[labelLeg_[e]];
                leg.collision = trajectoryFree(positions_[legEnds_[labelLeg_[e]].first], leg) ? Free : Blocked;
            }

            /** \brief Resize \a values to \a n, new slots \a fill, a million slots at a time with \a ptc polled
                between; false if it fired (the vector then holds what was grown so far, all filled). */
            template <typename T>
            static bool growTo(std::vector<T> &values, std::size_t n, const T &fill,
                               const ompl::base::PlannerTerminationCondition &ptc)
            {
                constexpr std::size_t slice = std::size_t(1) << 20;
                if (values.size() >= n)
                {
                    values.resize(n, fill);
                    return true;
                }
                values.reserve(n);
                while (values.size() < n)
                {
                    if (ptc())
                        return false;
                    values.resize(std::min(n, values.size() + slice), fill);
                }
                return true;
            }

            /** \brief One A* over edge labels of the current candidate pairs (see the class), checking every expanded
                edge if \a eager. Returns the terminal cost, or nothing; sets interrupted_ if \a ptc ended it. */
            std::optional<double> searchOnce(const ompl::base::PlannerTerminationCondition &ptc, bool eager)
            {
                const std::size_t edges = to_.size();
                // Labels are reset where the last pass touched them, not wholesale: graphs have millions of edges,
                // and rewriting them all is time no termination condition could interrupt.
                for (std::size_t e : touched_)
                    if (e < cost_.size())
                    {
                        cost_[e] = kInf;
                        parent_[e] = -1;
                        expanded_[e] = 0;
                    }
                touched_.clear();
                // A first batch of millions of edges grows these by hundreds of megabytes, which takes a loaded
                // machine longer than a tight limit allows past its stop: grow in slices and poll between them.
                if (!growTo(cost_, edges, kInf, ptc) || !growTo(parent_, edges, -1, ptc) ||
                    !growTo(expanded_, edges, static_cast<decltype(expanded_)::value_type>(0), ptc) ||
                    !growTo(labelLeg_, edges, kNoLeg, ptc) || !growTo(time_, edges, departure_, ptc))
                    return interrupt();
                terminalCost_ = kInf;
                terminalEdge_ = -1;
                nearestEdge_ = -1;
                nearestDistance_ = kInf;
                // An unshot edge waits in the queue under an optimistic key (its parent's cost, the hotel load of
                // the straight line at top speed, and the bound beyond it) and is shot only when that key comes up,
                // so edges that cannot beat the best chain are never shot.
                struct Pending
                {
                    std::uint32_t edge;
                    int parent;
                    double parentCost;
                    std::uint32_t leg;
                };
                std::vector<Pending> pending;
                std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
                // Nothing at or above the best chain of earlier batches (incumbent_) can improve on it.
                auto bound = [&] { return std::min(terminalCost_, incumbent_); };
                // Labels are pruned by cost plus the admissible bound and ordered by cost plus weight_ times it
                // (weighted A*: weight_ > 1 finds a chain within that factor of the batch's best after far fewer
                // expansions and shots, for the first solution).
                auto relax = [&](std::size_t e, double c, int parent, std::uint32_t leg)
                {
                    const double h = costToGo(positions_[to_[e]], legs_[leg].trim.glideAngle < 0.0);
                    if (!(c < cost_[e]) || !(c + h < bound()))
                        return;
                    if (cost_[e] == kInf)
                        touched_.push_back(e);
                    cost_[e] = c;
                    parent_[e] = parent;
                    labelLeg_[e] = leg;
                    time_[e] = (parent >= 0 ? time_[parent] : departure_) + legs_[leg].duration;
                    heap.push({c + weight_ * h, static_cast<std::uint32_t>(e), Entry::Label});
                };
                auto offer = [&](std::size_t next, double g, int parent, const Leg *in)
                {
                    const std::uint32_t l = legAt(next, departureAfter(parent));
                    Leg &out = legs_[l];
                    if (out.status == NotShot)
                    {
                        const Eigen::Vector3d &from = positions_[legEnds_[leg_[next]].first];
                        const double optimistic = g + hotelW_ * (positions_[to_[next]] - from).norm() / speedMax_;
                        // With no vertical current able to cancel a trim's sink or climb, a deeper end is a dive.
                        const Eigen::Vector3d &end = positions_[to_[next]];
                        const double h = costToGo(end, slopeMin_ > 0.0 && end.z() > from.z());
                        if (optimistic + h < bound())
                        {
                            heap.push(
                                {optimistic + weight_ * h, static_cast<std::uint32_t>(pending.size()), Entry::Pending});
                            pending.push_back({static_cast<std::uint32_t>(next), parent, g, l});
                        }
                        return;
                    }
                    ++cacheHits_;
                    if (out.status != Feasible || out.collision == Blocked)
                        return;
                    if (!in)
                    {
                        if (compatible(startAttitude_, out.trim))
                            relax(next,
                                  energy_.transition(startAttitude_, out.trim, positions_[start_].z()).total() +
                                      energy_.hotel(out.duration).total(),
                                  -1, l);
                        return;
                    }
                    const Junction j = junction(*in, out, positions_[to_[parent]].z());
                    if (j.feasible)
                        relax(next, g + j.cost + energy_.hotel(out.duration).total(), parent, l);
                };
                auto offerAll = [&](int q, double g, int parent, const Leg *in)
                {
                    for (std::size_t next = begin_[q]; next < begin_[q + 1]; ++next)
                    {
                        if (leg_[next] == kNoLeg)
                            attachLeg(q, next, departureAfter(parent));
                        offer(next, g, parent, in);
                    }
                };

                offerAll(start_, 0.0, -1, nullptr);
                while (!heap.empty())
                {
                    if (ptc())
                        return interrupt();
                    const Entry top = heap.top();
                    if (top.kind == Entry::Pending)
                    {
                        // Shoot the run of pending edges at the top of the queue together, in parallel.
                        std::vector<Pending> batch;
                        std::vector<std::uint32_t> legs;
                        while (!heap.empty() && heap.top().kind == Entry::Pending && batch.size() < 64)
                        {
                            const Pending &p = pending[heap.top().id];
                            heap.pop();
                            if (p.parent >= 0 && p.parentCost > cost_[p.parent])
                                continue;
                            batch.push_back(p);
                            if (legs_[p.leg].status == NotShot)
                                legs.push_back(p.leg);
                        }
                        std::sort(legs.begin(), legs.end());
                        legs.erase(std::unique(legs.begin(), legs.end()), legs.end());
                        if (!shootLegs(legs, ptc))
                            return interrupt();
                        for (const Pending &p : batch)
                        {
                            const Leg in = p.parent >= 0 ? legs_[labelLeg_[p.parent]] : Leg{};
                            offer(p.edge, p.parentCost, p.parent, p.parent >= 0 ? &in : nullptr);
                        }
                        continue;
                    }
                    heap.pop();
                    if (top.kind == Entry::Terminal)
                        return terminalCost_;
                    const std::size_t e = top.id;
                    const double g = cost_[e];
                    if (top.f > g + weight_ * costToGo(e))
                        continue;
                    if (eager && legs_[labelLeg_[e]].collision == Unchecked)
                    {
                        check(e);
                        ++collisionChecks_;
                        collisions_ += legs_[labelLeg_[e]].collision == Blocked;
                    }
                    // A copy: offering below appends to legs_.
                    const Leg leg = legs_[labelLeg_[e]];
                    if (leg.collision == Blocked)
                        continue;
                    ++iterations_;
                    expanded_[e] = 1;
                    const int q = to_[e];
                    const double distance = goalDistance(q);
                    if (distance < nearestDistance_)
                    {
                        nearestDistance_ = distance;
                        nearestEdge_ = static_cast<int>(e);
                    }
                    if (const auto last = arrival(q, leg.trim); last && g + *last < bound())
                    {
                        terminalCost_ = g + *last;
                        terminalEdge_ = static_cast<int>(e);
                        heap.push({terminalCost_, 0, Entry::Terminal});
                    }
                    offerAll(q, g, static_cast<int>(e), &leg);
                }
                return std::nullopt;
            }

            std::optional<double> interrupt()
            {
                interrupted_ = true;
                return std::nullopt;
            }

            double goalDistance(int q) { return goalDistance(positions_[q]); }

            double goalDistance(const Eigen::Vector3d &p)
            {
                if (gliderGoal_)
                {
                    Eigen::Vector3d offset = p - gliderGoal_->position();
                    if (gliderGoal_->anyDepth())
                        offset.z() = 0.0;
                    return offset.norm();
                }
                double d = kInf;
                space_->fromVehicleState({p, probeAttitude_}, scratch_);
                goal_->isSatisfied(scratch_, &d);
                return d;
            }

            /** \brief The chain that ends with edge \a last (arriving at the goal if \a exact). */
            TrimFMTSolution chainTo(int last, bool exact) const
            {
                std::vector<int> chain;
                for (int e = last; e >= 0; e = parent_[e])
                    chain.push_back(e);
                std::reverse(chain.begin(), chain.end());
                TrimFMTSolution solution;
                solution.exact = exact;
                solution.nodes.push_back({positions_[start_], startAttitude_});
                for (std::size_t i = 0; i < chain.size(); ++i)
                {
                    const Leg &leg = legs_[labelLeg_[chain[i]]];
                    solution.legs.push_back({leg.trim, leg.duration});
                    Attitude node = leg.trim;
                    if (i + 1 < chain.size())
                        node = junction(leg, legs_[labelLeg_[chain[i + 1]]], positions_[to_[chain[i]]].z()).node;
                    else if (exact && gliderGoal_ && gliderGoal_->attitude())
                        node = *gliderGoal_->attitude();
                    solution.nodes.push_back({positions_[to_[chain[i]]], node});
                }
                solution.cost = exact ? terminalCost_ : cost_[last];
                return solution;
            }

            /** \brief \a chain up to its first blocked edge, checking its unchecked ones (an approximate chain comes
                from a search that trusted them). */
            TrimFMTSolution checkedPrefix(TrimFMTSolution chain)
            {
                for (std::size_t i = 0; i < chain.legs.size(); ++i)
                {
                    Leg leg;
                    leg.trim = chain.legs[i].trim;
                    leg.duration = chain.legs[i].duration;
                    leg.departure = departure_;
                    if (!trajectoryFree(chain.nodes[i].position, leg))
                    {
                        chain.legs.resize(i);
                        chain.nodes.resize(i + 1);
                        if (i > 0)
                            chain.nodes.back().attitude = chain.legs.back().trim;
                        break;
                    }
                }
                chain.cost = chainEnergy(chain);
                return chain;
            }

            /** \brief \a chain flown at its true times: the search shot each leg at its departure's time step, so
                every leg is shot again from its node at the exact time the chain before it arrives, the node
                attitudes are chosen again between the new trims, and the energy is recomputed. Cut before the first
                leg that no longer flies, no longer joins the one before within the change limits, or collides;
                exact only if all of it stands and the last trim still meets the goal's attitude. A chain that does
                not stand counts as a retime failure if \a searched (it came from the search); a chain that did
                not (a glide chain, flown by construction) keeps its trims and durations instead of being shot again,
                and only its junctions, collisions and goal attitude are checked. */
            TrimFMTSolution retimed(TrimFMTSolution chain, bool searched = true)
            {
                std::vector<Leg> legs;
                double t = departure_;
                for (std::size_t i = 0; i < chain.legs.size(); ++i)
                {
                    Leg leg;
                    leg.departure = t;
                    if (searched)
                    {
                        shoot(chain.nodes[i].position, chain.nodes[i + 1].position, leg);
                        ++shots_;
                        shotsFeasible_ += leg.status == Feasible;
                    }
                    else
                    {
                        leg.trim = chain.legs[i].trim;
                        leg.duration = chain.legs[i].duration;
                        const auto mass = model_.movingMassPosition(leg.trim.glideAngle, leg.trim.ballast);
                        leg.mass = mass.value_or(0.0);
                        leg.status = mass ? Feasible : Infeasible;
                    }
                    const bool joins =
                        leg.status == Feasible &&
                        (legs.empty() ? compatible(startAttitude_, leg.trim)
                                      : junction(legs.back(), leg, chain.nodes[i].position.z()).feasible);
                    if (!joins || !trajectoryFree(chain.nodes[i].position, leg))
                        break;
                    legs.push_back(leg);
                    t += leg.duration;
                }
                const auto &required = gliderGoal_ ? gliderGoal_->attitude() : std::nullopt;
                const bool whole = legs.size() == chain.legs.size() &&
                                   (!chain.exact || !required || compatible(legs.back().trim, *required));
                if (!whole && searched)
                    ++retimeFailures_;
                chain.exact = chain.exact && whole;
                chain.legs.resize(legs.size());
                chain.nodes.resize(legs.size() + 1);
                for (std::size_t i = 0; i < legs.size(); ++i)
                {
                    chain.legs[i] = {legs[i].trim, legs[i].duration};
                    chain.nodes[i + 1].attitude =
                        i + 1 < legs.size()       ? junction(legs[i], legs[i + 1], chain.nodes[i + 1].position.z()).node
                        : chain.exact && required ? *required
                                                  : legs[i].trim;
                }
                chain.cost = chainEnergy(chain);
                return chain;
            }

            /** \brief The energy of a chain, leg by leg under the energy model. */
            double chainEnergy(const TrimFMTSolution &chain) const
            {
                double cost = 0.0;
                for (std::size_t i = 0; i < chain.legs.size(); ++i)
                    cost +=
                        energy_
                            .edge(chain.nodes[i].attitude, chain.legs[i].trim, chain.nodes[i + 1].attitude,
                                  chain.nodes[i].position.z(), chain.nodes[i + 1].position.z(), chain.legs[i].duration)
                            .total();
                return cost;
            }

            /** \brief Node \a id of the last search as an OMPL state, owned by the graph. */
            const ompl::base::State *state(const VehicleState &v)
            {
                states_.push_back(si_->allocState());
                space_->fromVehicleState(v, states_.back());
                return states_.back();
            }

            ompl::base::SpaceInformationPtr si_;
            const GliderTrimStateSpace *space_;
            GliderModel model_;
            EnergyModel energy_;
            FlowFieldPtr flow_;
            EnvironmentPtr env_;
            double maxGlideChange_;
            double maxHeadingChange_;
            IntegratorSettings integrator_;
            TrimShooter shooter_;
            double departure_;
            /** \brief Whether shots depart at their start's arrival time (else all at departure_). */
            bool timeAware_;
            /** \brief The rounding of a time-aware search's departure times (s). */
            double timeStep_{1.0};
            ThreadPool pool_;

            const ompl::base::Goal *goal_{nullptr};
            const GliderGoal *gliderGoal_{nullptr};
            Attitude probeAttitude_;
            int start_{-1};
            Attitude startAttitude_;
            double reachHorizontal_{0.0}, reachVertical_{0.0}, slopeMin_{0.0};
            double top_{0.0}, bottom_{0.0};
            double hotelW_{0.0}, groundSpeed_{1.0}, verticalSpeed_{1.0}, speedMax_{1.0}, perMetre_{0.0},
                pumpPerDepth_{0.0}, horizontalMax_{0.0};
            /** \brief The horizontal current of a steady uniform flow (which tightens the bound), else nothing. */
            std::optional<Eigen::Vector2d> uniformCurrent_;
            /** \brief The earliest-arrival lattice that leads the glide chains and the route's samples in strong
                currents; none where the straight route serves. */
            std::unique_ptr<ArrivalMap> guide_;
            /** \brief How far ahead on the guide's way a chain aims (m): about one glide. */
            double guideAhead_{0.0};
            /** \brief The best chain's energy of earlier batches: the search prunes everything above it. */
            double incumbent_{kInf};
            /** \brief The weight of the lower bound in the search's order (1: A*, the cheapest chain first). */
            double weight_{1.0};

            std::map<std::array<double, 3>, int> positionIndex_;
            std::vector<Eigen::Vector3d> positions_;
            std::vector<std::uint8_t> goalAt_;
            std::vector<Leg> legs_;
            std::vector<std::pair<int, int>> legEnds_;
            std::vector<std::size_t> begin_;
            std::vector<int> to_;
            /** \brief Per edge, its pair's first leg; legs_ and legEnds_ share its indices. */
            std::vector<std::uint32_t> leg_;
            /** \brief The other departure times' legs of a pair, keyed by (first leg, departure). */
            std::map<std::pair<std::uint32_t, double>, std::uint32_t> timedLegs_;
            std::vector<double> cost_;
            /** \brief Per edge label, the leg it arrives by and when it arrives (s). */
            std::vector<std::uint32_t> labelLeg_;
            std::vector<double> time_;
            std::vector<int> parent_;
            std::vector<std::uint8_t> expanded_;
            std::vector<std::size_t> touched_;
            double terminalCost_{kInf};
            int terminalEdge_{-1};
            int nearestEdge_{-1};
            double nearestDistance_{kInf};
            std::vector<ompl::base::State *> states_;
            ompl::base::State *scratch_;

            bool interrupted_{false};
            std::size_t retimeFailures_{0};
            std::size_t pruned_{0}, shots_{0}, shotsFeasible_{0}, cacheHits_{0}, collisionChecks_{0}, collisions_{0},
                iterations_{0};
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

        void TrimFMT::deriveChoices()
        {
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            const GliderModel &model = space->model();
            const TrimShooter &shooter = *shooter_;
            const Eigen::Vector3d lo = space->lowerBounds(), hi = space->upperBounds();
            // The strongest current of the domain, not of the whole forecast file, bounds what a plan meets.
            const double current = shooter.flow() ? shooter.flow()->maxSpeedIn(lo, hi) : 0.0;
            const double vertical = shooter.flow() ? shooter.flow()->maxVerticalSpeedIn(lo, hi) : 0.0;
            const Kinematics k = kinematics(model, current, vertical);
            TrimFMTChoices c;
            c.currentMax = current;
            c.verticalMax = vertical;
            const double band = hi.z() - lo.z();
            c.economicalGlide = economicalGlide(model, shooter.energyModel(), lo.z(), hi.z());
            const auto speed = model.glideSpeed(-c.economicalGlide, model.ballastFor(-c.economicalGlide));
            const double vEconomical = speed.value_or(model.maxSpeed());
            const double horizontalExtent = (hi - lo).head<2>().norm();
            // A full-band glide at the economical angle is the longest edge still water asks for; on a domain too
            // shallow for one, the horizontal extent is.
            c.fullBandGlide = band > 0.0 ? band / std::tan(c.economicalGlide) : horizontalExtent;
            const double fullBandTime =
                band > 0.0 ? band / (vEconomical * std::sin(c.economicalGlide)) : horizontalExtent / k.horizontalMax;
            if (maxEdgeDuration_ > 0.0)
                c.maxEdgeDuration = maxEdgeDuration_;
            else
            {
                // A current lengthens every edge's reach by its drift: cap the reach at a few full-band glides so
                // the candidate pairs stay local, which a strong current allows (it carries the glider anyway).
                const double reachCap = 2.5 * std::max(c.fullBandGlide, 1e-9);
                c.maxEdgeDuration = std::min(1.25 * fullBandTime, reachCap / (k.horizontalMax + current));
                if (!std::isfinite(c.maxEdgeDuration) || !(c.maxEdgeDuration > 0.0))
                    c.maxEdgeDuration = 1.25 * fullBandTime;
            }
            // A quarter of the flow's time scale (a tide of period P: P / 25), at most half the longest edge, over
            // the time it takes to cross the bounds twice or the forecast's window.
            if (timeStep_ > 0.0)
                c.timeStep = timeStep_;
            else
            {
                c.timeStep = 0.5 * c.maxEdgeDuration;
                if (shooter.flow() && shooter.flow()->isTimeVarying())
                {
                    const double window = shooter.flow()->extent().timeEnd - departureTime_;
                    const double horizon =
                        std::max(c.maxEdgeDuration, std::min(window, 2.0 * (hi - lo).norm() / k.horizontalMax));
                    c.timeStep =
                        std::min(c.timeStep, 0.25 * flowTimeScale(*shooter.flow(), lo, hi, departureTime_, horizon));
                }
            }
            c.reachHorizontal = c.maxEdgeDuration * (k.horizontalMax + current);
            c.reachVertical = c.maxEdgeDuration * (k.verticalMax + vertical);
            c.slopeMin = k.slopeMin;

            const unsigned int levels = band > 0.0 ? (depthLevels_ > 0 ? depthLevels_ : 4u) : 1u;
            if (sampler_ == "auto")
                for (unsigned int i = 0; i < levels; ++i)
                    c.depthLevels.push_back(levels == 1 ? lo.z() : lo.z() + band * i / (levels - 1));
            // The first batch spaces positions a third of a full-band glide apart on each level, so that every
            // position sees glides in many directions; about 2400 positions at most, since later batches refine.
            const bool fixedX = space->isDegenerate(0), fixedY = space->isDegenerate(1);
            const double spacing = c.fullBandGlide / 3.0;
            double perLevel = 1.0;
            if (!fixedX && !fixedY)
                perLevel = (hi.x() - lo.x()) * (hi.y() - lo.y()) / (spacing * spacing);
            else if (!fixedX || !fixedY)
                perLevel = horizontalExtent / spacing;
            const double layers = sampler_ == "auto" ? levels : std::max(1.0, band / std::max(spacing * 0.1, 1e-9));
            const double covering = perLevel * (sampler_ == "auto" ? levels : std::min(layers, 4.0));
            const double wanted = std::clamp(covering, 256.0, 2400.0);
            // A domain far larger than the glides (a Slocum's 1.5 km full-band glide across 150 km) cannot be
            // covered at that spacing; where the covering spacing leaves an edge's reach with too few neighbours, the
            // first batch fills a corridor along the route at the glide spacing instead.
            const auto *goal = dynamic_cast<const GliderGoal *>(pdef_->getGoal().get());
            const double coarse =
                !fixedX && !fixedY ? std::sqrt((hi.x() - lo.x()) * (hi.y() - lo.y()) * levels / wanted) : spacing;
            if (sampler_ == "auto" && numPositions_ == 0 && coarse > 0.5 * c.reachHorizontal && goal && !fixedX &&
                !fixedY)
            {
                const auto *startState = pdef_->getStartState(0);
                const double route =
                    (goal->position() - space->toVehicleState(startState).position).head<2>().norm() + 4.0 * spacing;
                c.corridorWidth = std::min(horizontalExtent, 2400.0 * spacing * spacing / (levels * route));
            }
            c.firstBatch = numPositions_ > 0 ? numPositions_ : static_cast<unsigned int>(std::lround(wanted));
            const double perLevelActual = c.firstBatch / static_cast<double>(sampler_ == "auto" ? levels : 1u);
            if (c.corridorWidth > 0.0)
                c.spacing = spacing;
            else if (!fixedX && !fixedY)
                c.spacing = std::sqrt((hi.x() - lo.x()) * (hi.y() - lo.y()) / perLevelActual);
            else
                c.spacing = horizontalExtent / perLevelActual;
            // Smaller later batches improve more often for the same shots: the search re-runs on cached shots.
            c.batchPositions = batchPositions_ > 0 ? batchPositions_ : std::max(64u, c.firstBatch / 4);
            choices_ = c;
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
            auto elapsed = [&]
            { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            const GliderModel &model = space->model();
            const unsigned int threads = threads_ > 0 ? threads_ : std::max(1u, std::thread::hardware_concurrency());
            deriveChoices();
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
            impl_->timeStep_ = c.timeStep;
            solution_.reset();
            stats_.clear();
            bestCost_ = std::numeric_limits<double>::infinity();
            batchesDone_ = 0;
            Impl &im = *impl_;
            im.goal_ = pdef_->getGoal().get();
            im.gliderGoal_ = dynamic_cast<const GliderGoal *>(im.goal_);
            im.reachHorizontal_ = c.reachHorizontal;
            im.reachVertical_ = c.reachVertical;
            im.slopeMin_ = c.slopeMin;
            im.top_ = space->lowerBounds().z();
            im.bottom_ = space->upperBounds().z();
            const EnergyCoefficients &coefficients = shooter_->energyModel().coefficients();
            const double current = c.currentMax, vertical = c.verticalMax;
            im.hotelW_ = coefficients.hotelW;
            im.groundSpeed_ = model.maxHorizontalSpeed() + current;
            im.horizontalMax_ = model.maxHorizontalSpeed();
            im.verticalSpeed_ = model.maxSpeed() + vertical;
            im.speedMax_ = model.maxSpeed() + current;
            im.pumpPerDepth_ = coefficients.etaPump * model.params().g * model.params().mbMax;
            im.perMetre_ = pairedCostPerMetre(model, coefficients, im.top_, im.bottom_, current, vertical);

            const ompl::base::State *startState = pis_.nextStart();
            if (!startState)
            {
                OMPL_ERROR("%s: no valid start state", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_START;
            }
            const VehicleState start = space->toVehicleState(startState);
            im.startAttitude_ = start.attitude;
            im.probeAttitude_ = start.attitude;
            im.start_ = im.addPosition(start.position);
            if (im.start_ < 0)
            {
                OMPL_ERROR("%s: no valid start state", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_START;
            }
            if (planningFlow_ && planningFlow_->typeName() == "uniform" && !planningFlow_->isTimeVarying())
                im.uniformCurrent_ = planningFlow_->velocity(start.position, departureTime_).head<2>();
            lowerBound_ = im.costToGo(im.positions_[im.start_], im.startAttitude_.glideAngle < 0.0);
            if (im.gliderGoal_ && planningFlow_)
                if (const std::string proof =
                        uniformCurrentProof(*planningFlow_, model, im.positions_[im.start_], im.gliderGoal_->position(),
                                            im.gliderGoal_->tolerance(), departureTime_);
                    !proof.empty())
                {
                    unreachable_ = proof;
                    OMPL_INFORM("%s: goal unreachable: %s", getName().c_str(), proof.c_str());
                    return ompl::base::PlannerStatus::ABORT;
                }

            // Goal positions: the GliderGoal's own, or states drawn from a sampleable region.
            if (im.gliderGoal_)
                im.addPosition(im.gliderGoal_->position());
            else if (const auto *gs = dynamic_cast<const ompl::base::GoalSampleableRegion *>(im.goal_))
            {
                ompl::base::State *s = si_->allocState();
                const unsigned int count = std::min(gs->maxSampleCount(), goalSamples_);
                for (unsigned int i = 0; i < count && !ptc(); ++i)
                {
                    gs->sampleGoal(s);
                    im.addPosition(space->toVehicleState(s).position);
                }
                si_->freeState(s);
            }

            SampleBounds bounds{space->lowerBounds(), space->upperBounds()};
            // The glider at its top speed from the start to the goal circle, over the bounds: what the guide and
            // the duration bound are asked.
            ArrivalQuery query;
            if (im.gliderGoal_)
            {
                query.lower = bounds.lower.head<2>();
                query.upper = bounds.upper.head<2>();
                query.depths =
                    c.depthLevels.empty() ? std::vector<double>{im.positions_[im.start_].z()} : c.depthLevels;
                query.speed = im.horizontalMax_;
                query.start = im.positions_[im.start_].head<2>();
                query.departure = departureTime_;
                query.goal = im.gliderGoal_->position().head<2>();
                query.goalTolerance = im.gliderGoal_->tolerance();
            }
            // A current a quarter of the glider's speed bends the fastest way far from the straight line (and a
            // stronger one closes it): a lattice over the flow as it evolves then says where the glider can go.
            if (im.gliderGoal_ && planningFlow_ && im.env_ && sampler_ != "grid" &&
                c.currentMax >= 0.25 * im.horizontalMax_)
            {
                const auto guideStart = std::chrono::steady_clock::now();
                im.guide_ = std::make_unique<ArrivalMap>(*planningFlow_, *im.env_, query,
                                                         [&] { return static_cast<bool>(ptc()); });
                im.guideAhead_ = std::max(3.0 * im.guide_->cellSize(), c.fullBandGlide);
                const double guideSeconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - guideStart).count();
                OMPL_INFORM("%s: guide lattice of %.0f m cells, %zu reached, fastest arrival after %.2f h, in %.2f s",
                            getName().c_str(), im.guide_->cellSize(), im.guide_->cellsReached(),
                            (im.guide_->fastestArrival() - departureTime_) / 3600.0, guideSeconds);
                if (!im.guide_->reachesGoal())
                    im.guide_.reset();
            }
            // Only the currents near a route can help it: the hotel load over the fastest arrival they allow
            // bounds the energy where the strongest current of the bounds lies off every route.
            double durationBound = 0.0;
            if (im.gliderGoal_ && planningFlow_)
            {
                durationBound = fastestArrivalBound(*planningFlow_, query, bounds.lower.z(), bounds.upper.z());
                lowerBound_ = std::max(lowerBound_, im.hotelW_ * durationBound);
            }
            // An edge is about 24 bytes (target, leg, cost, parent, flag); estimate the pairs a batch would make from
            // the reach before sampling it.
            auto pairEstimate = [&](double positions)
            {
                const Eigen::Vector3d extent = bounds.upper - bounds.lower;
                double fraction = 1.0;
                for (int axis = 0; axis < 2; ++axis)
                    if (extent[axis] > 0.0)
                        fraction *= std::min(1.0, 2.0 * c.reachHorizontal / extent[axis]);
                return positions * positions * fraction;
            };
            const std::string fewer =
                "use fewer samples (num_positions, batch_positions, a coarser grid_spacing_m) "
                "or a shorter max_edge_duration_s";
            auto draw = [&](std::size_t count, std::uint64_t seed)
            {
                return sampler_ == "auto" ? sampleLayeredPositions(bounds, c.depthLevels, count, seed)
                                          : sampleUniformPositions(bounds, count, seed);
            };
            std::vector<Eigen::Vector3d> first;
            if (sampler_ == "grid")
                first = gridPositions(bounds, gridSpacing_);
            checkMemoryEstimate("TrimFMT's first batch of " +
                                    std::to_string(sampler_ == "grid" ? first.size() : c.firstBatch) + " positions",
                                pairEstimate(sampler_ == "grid" ? first.size() : c.firstBatch) * 24.0, fewer);
            const double band = bounds.upper.z() - bounds.lower.z();
            const double levelGap = c.depthLevels.size() > 1 ? band / (c.depthLevels.size() - 1) : band / 4.0;
            if (sampler_ != "grid")
            {
                // A quarter of the first batch lies along the straight route, so that the first search is likely to
                // connect; the rest covers the domain for the routes a current favours.
                const std::size_t corridor = c.corridorWidth > 0.0 ? c.firstBatch
                                             : im.gliderGoal_      ? c.firstBatch / 4
                                                                   : 0;
                const std::size_t uniform = c.firstBatch - corridor;
                first = draw(uniform, mixSeed(seed_, 0));
                // The route is the guide's where there is one, else the straight line.
                std::vector<Eigen::Vector2d> route;
                if (im.guide_)
                    for (const ArrivalMap::RoutePoint &r : im.guide_->route())
                        route.push_back(r.xy);
                else if (im.gliderGoal_)
                    route = {im.positions_[im.start_].head<2>(), im.gliderGoal_->position().head<2>()};
                if (c.corridorWidth > 0.0)
                    first = sampleCorridorPositions(bounds, route, c.corridorWidth, 2.0 * c.spacing, c.depthLevels,
                                                    corridor, mixSeed(seed_, 0) ^ 1);
                else if (corridor > 0)
                {
                    const Eigen::Vector3d a = im.positions_[im.start_], b = im.gliderGoal_->position();
                    std::vector<Eigen::Vector3d> centres;
                    for (std::size_t k = 0; k + 1 < route.size(); ++k)
                    {
                        const double length = (route[k + 1] - route[k]).norm();
                        const int steps = std::max(1, static_cast<int>(std::ceil(length / c.spacing)));
                        for (int i = k == 0 ? 0 : 1; i <= steps; ++i)
                            for (double depth :
                                 c.depthLevels.empty() ? std::vector<double>{0.5 * (a.z() + b.z())} : c.depthLevels)
                            {
                                const Eigen::Vector2d xy =
                                    route[k] + (route[k + 1] - route[k]) * (static_cast<double>(i) / steps);
                                centres.emplace_back(xy.x(), xy.y(), depth);
                            }
                    }
                    const Eigen::Vector3d sigma(c.spacing, c.spacing, 0.5 * levelGap);
                    const auto near = sampleGaussianPositions(bounds, centres, sigma, corridor, mixSeed(seed_, 0) ^ 1);
                    first.insert(first.end(), near.begin(), near.end());
                }
            }

            // Glides flown from the start towards the goal in the flow itself join the samples (a grid is the
            // positions asked for, nothing else): a path the search can find even where a current close to the
            // glider's speed leaves uniform positions few edges.
            const std::size_t chainLegs = sampler_ == "grid" ? 0 : std::max<std::size_t>(c.firstBatch, 64);
            std::optional<TrimFMTSolution> glided;
            {
                const auto chain =
                    im.glideChain(im.positions_[im.start_], departureTime_, im.startAttitude_, chainLegs, ptc);
                for (const auto &glide : chain)
                    first.push_back(glide.end);
                // Flown leg by leg, the chain is a first plan when it reaches the goal: the search then only needs
                // to beat it, and prunes everything that cannot.
                if (!chain.empty() && im.gliderGoal_ &&
                    im.goalDistance(chain.back().end) <= im.gliderGoal_->tolerance())
                {
                    TrimFMTSolution candidate;
                    candidate.exact = true;
                    candidate.nodes.push_back({im.positions_[im.start_], im.startAttitude_});
                    for (const auto &glide : chain)
                    {
                        candidate.nodes.push_back({glide.end, glide.leg.trim});
                        candidate.legs.push_back(glide.leg);
                    }
                    candidate = im.retimed(std::move(candidate), false);
                    if (candidate.exact)
                        glided = std::move(candidate);
                }
            }
            std::size_t sampled = 0, batches = 0, stall = 0, positionsAtImprovement = 0;
            double spread = 1.0, nearestBefore = std::numeric_limits<double>::infinity();
            double bestNearest = std::numeric_limits<double>::infinity(), firstSolution = -1.0;
            std::optional<TrimFMTSolution> best, nearest;
            // Whether a search found the best chain (else it is the glide chain, or none).
            bool searched = false;
            if (glided)
            {
                best = std::move(glided);
                bestCost_ = best->cost;
                firstSolution = elapsed();
            }
            std::string stopReason = "time limit";
            std::vector<Eigen::Vector3d> batch = std::move(first);
            for (;;)
            {
                // Positions in the seabed or an obstacle are dropped; uniform ones replace them (a few rounds), so
                // that a batch over dunes or islands still adds about as many valid positions as asked.
                std::size_t added = 0;
                for (int round = 0; round < 4 && !ptc(); ++round)
                {
                    const std::size_t before = im.positions_.size();
                    for (const Eigen::Vector3d &p : batch)
                    {
                        if (ptc())
                            break;
                        im.addPosition(p);
                    }
                    sampled += batch.size();
                    added += im.positions_.size() - before;
                    const std::size_t wanted = batches == 0 ? c.firstBatch : c.batchPositions;
                    if (added * 2 >= wanted)
                        break;
                    batch = draw(wanted - added, mixSeed(seed_ ^ 0x2545F4914F6CDD1Dull, batches * 4 + round));
                }
                if (ptc() || !im.buildEdges(ptc))
                    break;
                // The chain the last search found, if it beats the best: retimed in a time-aware search, kept
                // if it still reaches the goal and is cheaper.
                auto adopt = [&](const std::optional<double> &found)
                {
                    if (!found || (best && !(*found < best->cost)))
                        return;
                    TrimFMTSolution chain = im.chainTo(im.terminalEdge_, true);
                    if (timeAware)
                        chain = im.retimed(std::move(chain));
                    if (!chain.exact || (best && !(chain.cost < best->cost)))
                        return;
                    best = std::move(chain);
                    bestCost_ = best->cost;
                    searched = true;
                    if (firstSolution < 0.0)
                        firstSolution = elapsed();
                };
                const double before = best ? best->cost : kInf;
                // Until the first solution, a weighted search finds a chain after a fraction of the shots; the exact
                // one then searches the same samples, every shot made kept, bounded by that chain. (Searches at
                // weights in between cost more than they save: in a time-aware search their labels arrive at other
                // times and ask for shots the exact one never uses.) A weighted search that finds no chain has
                // expanded every label an exact one would, so there is none. A glide chain does not bound the
                // weighted search: bounded by a chain better than any on the batch's samples, it would have to
                // expand every label below that chain before it could stop (on the default mission, the whole
                // budget), where unbounded it returns its first chain after a fraction of them.
                const bool searchedBefore = searched;
                im.incumbent_ = searched ? before : kInf;
                im.weight_ = searched ? 1.0 : firstWeight_;
                auto found = im.search(ptc);
                if (found && im.weight_ > 1.0 && !im.interrupted_)
                {
                    searched = true;
                    adopt(found);
                    im.weight_ = 1.0;
                    im.incumbent_ = best ? best->cost : kInf;
                    found = im.search(ptc);
                }
                if (!best && im.nearestEdge_ >= 0)
                {
                    TrimFMTSolution chain = timeAware ? im.retimed(im.chainTo(im.nearestEdge_, false))
                                                      : im.checkedPrefix(im.chainTo(im.nearestEdge_, false));
                    const double distance = im.goalDistance(chain.nodes.back().position);
                    if (distance < bestNearest)
                    {
                        bestNearest = distance;
                        nearest = std::move(chain);
                    }
                }
                if (im.interrupted_)
                    break;
                ++batches;
                batchesDone_ = static_cast<unsigned int>(batches);
                adopt(found);
                // The search's first chain of its own starts the stop rule afresh, as a first solution does.
                bool improved =
                    (best && best->cost < before * (1.0 - improvementTolerance_)) || (searched && !searchedBefore);
                if (!best)
                {
                    // Without a chain, progress is getting nearer the goal, and a graph still small is given time.
                    improved = bestNearest < nearestBefore * (1.0 - improvementTolerance_) ||
                               im.positions_.size() < 2 * static_cast<std::size_t>(c.firstBatch);
                    nearestBefore = bestNearest;
                }
                stall = improved ? 0 : stall + 1;
                if (improved)
                    positionsAtImprovement = im.positions_.size();
                // The spread starts again from the full spacing once it has shrunk to nothing.
                if (best)
                    spread = improved ? std::min(1.0, 1.5 * spread) : (spread < 1.0 / 128.0 ? 1.0 : 0.5 * spread);
                OMPL_DEBUG("%s: batch %zu, %zu positions, %zu pairs, %zu shots, best %.4f J", getName().c_str(),
                           batches, im.positions_.size(), im.to_.size(), im.shots_,
                           best ? best->cost : std::numeric_limits<double>::infinity());
                if (maxBatches_ > 0 && batches >= maxBatches_)
                {
                    stopReason = "max_batches";
                    break;
                }
                if (best && best->cost <= lowerBound_ * (1.0 + improvementTolerance_))
                {
                    stopReason = "at the lower bound";
                    break;
                }
                // Without a chain, two batches that bring the search no nearer are evidence enough that more samples
                // will not reach the goal (a wall, a current too strong), and each costs more than the last.
                // With a chain, stop once stall_batches batches in a row brought nothing and the graph has grown by
                // stall_growth since the last improvement: a sampling planner's cost falls with the logarithm of its
                // samples, so a fixed count of batches, an ever smaller share of a growing graph, would stop ever
                // earlier in its convergence.
                // A glide chain alone is no convergence: the batches go on until the search finds chains of its own.
                if (stallBatches_ > 0 && best && searched && stall >= stallBatches_ &&
                    static_cast<double>(im.positions_.size()) >=
                        (1.0 + stallGrowth_) * static_cast<double>(positionsAtImprovement))
                {
                    stopReason = "converged";
                    break;
                }
                if (stallBatches_ > 0 && !best && stall >= std::min(stallBatches_, 2u))
                {
                    stopReason = "converged";
                    break;
                }
                const double grown = static_cast<double>(im.positions_.size() + c.batchPositions);
                if (pairEstimate(grown) * 24.0 > static_cast<double>(memoryBudgetBytes()) && memoryBudgetBytes() > 0)
                {
                    stopReason = "memory budget";
                    break;
                }
                if (ptc())
                    break;
                // Half the next batch refines around the best chain (shrinking with every batch), half covers the
                // whole domain so that a different route can still win.
                const std::uint64_t seed = mixSeed(seed_, batches);
                const std::size_t local = best ? c.batchPositions / 2 : 0;
                const std::size_t global = c.batchPositions - local;
                batch = draw(global, seed);
                // Without a chain to the goal yet, the glides go on from the reached node nearest to it.
                if (!best && nearest && !nearest->legs.empty() && chainLegs > 0)
                {
                    double arrival = departureTime_;
                    for (const PlanLeg &leg : nearest->legs)
                        arrival += leg.duration;
                    const auto chain = im.glideChain(nearest->nodes.back().position, arrival, nearest->legs.back().trim,
                                                     chainLegs, ptc);
                    for (const auto &glide : chain)
                        batch.push_back(glide.end);
                }
                if (local > 0)
                {
                    std::vector<Eigen::Vector3d> centres;
                    for (std::size_t i = 0; i < best->nodes.size(); ++i)
                    {
                        centres.push_back(best->nodes[i].position);
                        if (i + 1 < best->nodes.size())
                            centres.push_back(0.5 * (best->nodes[i].position + best->nodes[i + 1].position));
                    }
                    // The spread adapts like an evolution strategy's step: it grows after a batch that improved
                    // and halves after one that did not, so refinement follows the chain at every scale.
                    const Eigen::Vector3d sigma(c.spacing * spread, c.spacing * spread, levelGap * spread);
                    const auto near = sampleGaussianPositions(bounds, centres, sigma, local, seed ^ 0x5bd1e995ull);
                    batch.insert(batch.end(), near.begin(), near.end());
                }
            }
            if (ptc())
                im.interrupted_ = true;

            const double seconds = elapsed();
            stats_ = {{PlanStat::Samples, static_cast<double>(sampled)},
                      {PlanStat::Positions, static_cast<double>(im.positions_.size())},
                      {PlanStat::Batches, static_cast<double>(batches)},
                      {PlanStat::Iterations, static_cast<double>(im.iterations_)},
                      {PlanStat::CandidatePairs, static_cast<double>(im.to_.size())},
                      {PlanStat::Pruned, static_cast<double>(im.pruned_)},
                      {PlanStat::Shots, static_cast<double>(im.shots_)},
                      {PlanStat::ShotsFeasible, static_cast<double>(im.shotsFeasible_)},
                      {PlanStat::CacheHits, static_cast<double>(im.cacheHits_)},
                      {PlanStat::CollisionChecks, static_cast<double>(im.collisionChecks_)},
                      {PlanStat::Collisions, static_cast<double>(im.collisions_)},
                      {PlanStat::Threads, static_cast<double>(im.pool_.size())},
                      {PlanStat::Interrupted, im.interrupted_ ? 1.0 : 0.0},
                      {PlanStat::TimeAware, timeAware ? 1.0 : 0.0},
                      {PlanStat::RetimeFailures, static_cast<double>(im.retimeFailures_)},
                      {PlanStat::ChosenTimeStep, timeAware ? c.timeStep : 0.0},
                      {PlanStat::EnergyLowerBound, lowerBound_},
                      {PlanStat::DurationLowerBound, durationBound},
                      {PlanStat::ChosenEconomicalGlide, c.economicalGlide * 180.0 / M_PI},
                      {PlanStat::ChosenSpacing, c.spacing},
                      {PlanStat::ChosenDepthLevels, static_cast<double>(c.depthLevels.size())},
                      {PlanStat::ChosenMaxEdgeDuration, c.maxEdgeDuration},
                      {PlanStat::ChosenFirstBatch, static_cast<double>(c.firstBatch)},
                      {PlanStat::ChosenBatchPositions, static_cast<double>(c.batchPositions)},
                      {PlanStat::ChosenReach, c.reachHorizontal},
                      {PlanStat::ChosenCorridorWidth, c.corridorWidth},
                      {PlanStat::SolveTime, seconds}};
            if (firstSolution >= 0.0)
                stats_.set(PlanStat::FirstSolutionTime, firstSolution);

            const bool exact = best.has_value();
            if (best)
                solution_ = std::move(best);
            else if (nearest)
                solution_ = std::move(nearest);
            if (!solution_)
            {
                OMPL_INFORM("%s: no solution after %zu batches", getName().c_str(), batches);
                return im.interrupted_ ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            }
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            for (const VehicleState &v : solution_->nodes)
                path->append(im.state(v));
            ompl::base::PlannerSolution psol(path);
            psol.setPlannerName(getName());
            if (!exact)
                psol.setApproximate(bestNearest);
            if (pdef_->hasOptimizationObjective())
                psol.setOptimized(pdef_->getOptimizationObjective(), ompl::base::Cost(solution_->cost), exact);
            pdef_->addSolutionPath(psol);
            OMPL_INFORM(
                "%s: %s solution of %zu nodes, %.4f J (lower bound %.4f J), %zu batches (%s), %zu positions, "
                "%zu shots in %.2f s",
                getName().c_str(), exact ? "exact" : "approximate", solution_->nodes.size(), solution_->cost,
                lowerBound_, batches, stopReason.c_str(), im.positions_.size(), im.shots_, seconds);
            return {true, !exact};
        }

        void TrimFMT::getPlannerData(ompl::base::PlannerData &data) const
        {
            Planner::getPlannerData(data);
            if (!impl_ || impl_->start_ < 0)
                return;
            Impl &im = *impl_;
            const ompl::base::State *start = im.state({im.positions_[im.start_], im.startAttitude_});
            data.addStartVertex(ompl::base::PlannerDataVertex(start));
            // Vertices are (position, arriving trim) labels: one per expanded edge.
            std::vector<const ompl::base::State *> vertexOf(im.to_.size(), nullptr);
            for (std::size_t e = 0; e < im.to_.size(); ++e)
                if (im.expanded_.size() == im.to_.size() && im.expanded_[e])
                    vertexOf[e] = im.state({im.positions_[im.to_[e]], im.legs_[im.labelLeg_[e]].trim});
            for (std::size_t e = 0; e < im.to_.size(); ++e)
            {
                if (!vertexOf[e])
                    continue;
                const ompl::base::State *from = im.parent_[e] >= 0 ? vertexOf[im.parent_[e]] : start;
                if (from)
                    data.addEdge(ompl::base::PlannerDataVertex(from), ompl::base::PlannerDataVertex(vertexOf[e]));
                if (im.goalAt_[im.to_[e]])
                    data.addGoalVertex(ompl::base::PlannerDataVertex(vertexOf[e]));
            }
        }
    }  // namespace glider
}  // namespace ompl
