#include "LowerBound.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include "Glides.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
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

            std::string uniformCurrentProof(const FlowField &flow, const GliderModel &model,
                                            const Eigen::Vector3d &start, const Eigen::Vector3d &goal, double tolerance)
            {
                const std::optional<Eigen::Vector3d> uniform = flow.uniformVelocity();
                if (!uniform)
                    return "";
                const Eigen::Vector2d c = uniform->head<2>();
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

            double LowerBound::costToGo(const Eigen::Vector3d &p, bool diving) const
            {
                const GliderGoal *goal = problem_.gliderGoal_;
                if (!goal)
                    return 0.0;
                const double slopeMin = problem_.slopeMin_, top = problem_.top_, bottom = problem_.bottom_;
                const Eigen::Vector3d &g = goal->position();
                const double tol = goal->tolerance();
                const double horizontal = std::max(0.0, (p - g).head<2>().norm() - tol);
                const double vertical = goal->anyDepth() ? 0.0 : std::max(0.0, std::abs(p.z() - g.z()) - tol);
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
                if (!(slopeMin > 0.0))
                    return std::max(byTime, hotelPerMetre * horizontal);
                // Every pump at depth z_i pairs a dive and a climb, each advancing at most (z_i - top) / slope; only a
                // climb from here and a dive into the goal go unpaired, and paired metres cost at least
                // perMetre_ (pairedCostPerMetre).
                const double advance = 1.0 / slopeMin;
                const double goalBottom = goal->anyDepth() ? bottom : std::min(bottom, g.z() + tol);
                const double unpaired = advance * (std::max(0.0, p.z() - top) + std::max(0.0, goalBottom - top));
                const double paired = std::max(0.0, horizontal - unpaired);
                const double bound = std::max(
                    byTime, std::max(perMetre_, hotelPerMetre) * paired + hotelPerMetre * (horizontal - paired));
                // A dive can only go deeper until it pumps, so a goal above must be paid with a pump at least here.
                if (diving && !goal->anyDepth() && g.z() + tol < p.z())
                    return std::max(bound, hotelPerMetre * horizontal + pumpPerDepth_ * p.z());
                return bound;
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
