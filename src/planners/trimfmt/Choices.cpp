#include "Choices.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include "Glides.hpp"
#include "ompl_glider/base/GliderGoal.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            namespace
            {
                /** \brief Speeds of the glider over its admissible trims in a flow with the given bounds, for the
                    reach tests and the energy lower bound. */
                struct Kinematics
                {
                    double horizontalMax{0.0};
                    double verticalMax{0.0};
                    double slopeMin{0.0};
                };

                Kinematics kinematics(const GliderModel &model, double current, double vertical)
                {
                    Kinematics k;
                    k.horizontalMax = model.maxHorizontalSpeed();
                    k.verticalMax = model.maxSpeed();
                    // The slope a single trim flies is (V sin - w) / (V cos + c) at best; it is smooth in gamma, so a
                    // dense scan with a 1 % margin bounds its minimum from below.
                    double slope = std::numeric_limits<double>::infinity();
                    scanGlides(model,
                               [&](double gamma, double, double v) {
                                   slope = std::min(slope,
                                                    (v * std::sin(gamma) - vertical) / (v * std::cos(gamma) + current));
                               });
                    k.slopeMin = std::isfinite(slope) && slope > 0.0 ? 0.99 * slope : 0.0;
                    return k;
                }

                /** \brief The still-water dive angle magnitude that flies a full-band sawtooth for the least energy
                    per metre: hotel load over the horizontal speed against one pump at the bottom per two
                    half-yos. */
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

                /** \brief A time scale (s) of the flow's change between \a lower and \a upper from \a t0 over \a
                    horizon: its speed bound over the fastest change of the velocity found on a lattice of positions
                    and times (a minute's central difference). A sample, not a bound: it only sets how finely the
                    search rounds the departure times of its shots, and the chain found is flown again at its true
                    times anyway. */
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
                                const Eigen::Vector3d change =
                                    flow.velocity(p, t + delta) - flow.velocity(p, t - delta);
                                rate = std::max(rate, change.norm() / (2.0 * delta));
                            }
                            catch (const std::exception &)
                            {
                                // Beyond the forecast's window or extent: nothing to sample there.
                            }
                        }
                    return rate > 0.0 ? flow.maxSpeedIn(lower, upper) / rate : std::numeric_limits<double>::infinity();
                }

                /** \brief The longest edge, the time step and the reach of \a c, from the full-band glide's time
                    \a fullBandTime and the speeds \a k over the bounds \a lo, \a hi. */
                void chooseEdges(TrimFMTChoices &c, const TrimShooter &shooter, const ChoiceRequest &request,
                                 const Kinematics &k, double fullBandTime, const Eigen::Vector3d &lo,
                                 const Eigen::Vector3d &hi)
                {
                    const double current = c.currentMax, vertical = c.verticalMax;
                    if (request.maxEdgeDuration > 0.0)
                        c.maxEdgeDuration = request.maxEdgeDuration;
                    else
                    {
                        // A current lengthens every edge's reach by its drift: cap the reach at a few full-band glides
                        // so the candidate pairs stay local, which a strong current allows (it carries the glider
                        // anyway).
                        const double reachCap = 2.5 * std::max(c.fullBandGlide, 1e-9);
                        c.maxEdgeDuration = std::min(1.25 * fullBandTime, reachCap / (k.horizontalMax + current));
                        if (!std::isfinite(c.maxEdgeDuration) || !(c.maxEdgeDuration > 0.0))
                            c.maxEdgeDuration = 1.25 * fullBandTime;
                    }
                    // A quarter of the flow's time scale (a tide of period P: P / 25), at most half the longest edge,
                    // over the time it takes to cross the bounds twice or the forecast's window.
                    if (request.timeStep > 0.0)
                        c.timeStep = request.timeStep;
                    else
                    {
                        c.timeStep = 0.5 * c.maxEdgeDuration;
                        if (shooter.flow() && shooter.flow()->isTimeVarying())
                        {
                            const double departure = request.departureTime;
                            const double window = shooter.flow()->extent().timeEnd - departure;
                            const double horizon =
                                std::max(c.maxEdgeDuration, std::min(window, 2.0 * (hi - lo).norm() / k.horizontalMax));
                            c.timeStep =
                                std::min(c.timeStep, 0.25 * flowTimeScale(*shooter.flow(), lo, hi, departure, horizon));
                        }
                    }
                    c.reachHorizontal = c.maxEdgeDuration * (k.horizontalMax + current);
                    c.reachVertical = c.maxEdgeDuration * (k.verticalMax + vertical);
                    c.slopeMin = k.slopeMin;
                }

                /** \brief The depth levels, the spacing, the corridor and the batch sizes of \a c, whose full-band
                    glide and reach are chosen. */
                void chooseBatches(TrimFMTChoices &c, const GliderTrimStateSpace &space,
                                   const ompl::base::ProblemDefinition &pdef, const ChoiceRequest &request)
                {
                    const Eigen::Vector3d lo = space.lowerBounds(), hi = space.upperBounds();
                    const double band = hi.z() - lo.z();
                    const double horizontalExtent = (hi - lo).head<2>().norm();
                    const bool automatic = request.sampler == TrimSampler::Auto;
                    const unsigned int levels = band > 0.0 ? (request.depthLevels > 0 ? request.depthLevels : 4u) : 1u;
                    if (automatic)
                        for (unsigned int i = 0; i < levels; ++i)
                            c.depthLevels.push_back(levels == 1 ? lo.z() : lo.z() + band * i / (levels - 1));
                    // The first batch spaces positions a third of a full-band glide apart on each level, so that every
                    // position sees glides in many directions; about 2400 positions at most, since later batches
                    // refine.
                    const bool fixedX = space.isDegenerate(0), fixedY = space.isDegenerate(1);
                    const double spacing = c.fullBandGlide / 3.0;
                    double perLevel = 1.0;
                    if (!fixedX && !fixedY)
                        perLevel = (hi.x() - lo.x()) * (hi.y() - lo.y()) / (spacing * spacing);
                    else if (!fixedX || !fixedY)
                        perLevel = horizontalExtent / spacing;
                    const double layers = automatic ? levels : std::max(1.0, band / std::max(spacing * 0.1, 1e-9));
                    const double covering = perLevel * (automatic ? levels : std::min(layers, 4.0));
                    const double wanted = std::clamp(covering, 256.0, 2400.0);
                    // A domain far larger than the glides (a Slocum's 1.5 km full-band glide across 150 km) cannot be
                    // covered at that spacing; where the covering spacing leaves an edge's reach with too few
                    // neighbours, the first batch fills a corridor along the route at the glide spacing instead.
                    const auto *goal = dynamic_cast<const GliderGoal *>(pdef.getGoal().get());
                    const double coarse = !fixedX && !fixedY
                                              ? std::sqrt((hi.x() - lo.x()) * (hi.y() - lo.y()) * levels / wanted)
                                              : spacing;
                    if (automatic && request.numPositions == 0 && coarse > 0.5 * c.reachHorizontal && goal && !fixedX &&
                        !fixedY)
                    {
                        const auto *startState = pdef.getStartState(0);
                        const double route =
                            (goal->position() - space.toVehicleState(startState).position).head<2>().norm() +
                            4.0 * spacing;
                        c.corridorWidth = std::min(horizontalExtent, 2400.0 * spacing * spacing / (levels * route));
                    }
                    c.firstBatch = request.numPositions > 0 ? request.numPositions
                                                            : static_cast<unsigned int>(std::lround(wanted));
                    const double perLevelActual = c.firstBatch / static_cast<double>(automatic ? levels : 1u);
                    if (c.corridorWidth > 0.0)
                        c.spacing = spacing;
                    else if (!fixedX && !fixedY)
                        c.spacing = std::sqrt((hi.x() - lo.x()) * (hi.y() - lo.y()) / perLevelActual);
                    else
                        c.spacing = horizontalExtent / perLevelActual;
                    // Smaller later batches improve more often for the same shots: the search re-runs on cached shots.
                    c.batchPositions =
                        request.batchPositions > 0 ? request.batchPositions : std::max(64u, c.firstBatch / 4);
                }
            }  // namespace

            TrimFMTChoices chooseSettings(const GliderTrimStateSpace &space, const TrimShooter &shooter,
                                          const ompl::base::ProblemDefinition &pdef, const ChoiceRequest &request)
            {
                const GliderModel &model = space.model();
                const Eigen::Vector3d lo = space.lowerBounds(), hi = space.upperBounds();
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
                const double fullBandTime = band > 0.0 ? band / (vEconomical * std::sin(c.economicalGlide))
                                                       : horizontalExtent / k.horizontalMax;
                chooseEdges(c, shooter, request, k, fullBandTime, lo, hi);
                chooseBatches(c, space, pdef, request);
                return c;
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
