// An ensemble's members compared and averaged (the scenario's flow.ensemble and the ensemble plan search,
// docs/ensemble.md).
#include "ompl_glider/flow/EnsembleMean.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "ompl_glider/flow/CorrectedFlow.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/util/Format.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::string describe(const std::vector<double> &axis, const std::string &unit)
            {
                return std::to_string(axis.size()) + (axis.size() == 1 ? " value, " : " values, ") +
                       formatSignificant(axis.front(), 10) + " to " + formatSignificant(axis.back(), 10) + unit;
            }

            /** The first node at which axis \a a differs from \a b (b's size if a is longer or shorter), a.size()
                if none: values within a millionth of b's smallest spacing (or of 1 on a one-value axis) are the
                same node, so that a float copy of a double axis still matches. */
            std::size_t firstDifference(const std::vector<double> &a, const std::vector<double> &b)
            {
                if (a.size() != b.size())
                    return b.size();
                double spacing = 1.0;
                for (std::size_t i = 1; i < b.size(); ++i)
                    spacing = i == 1 ? b[1] - b[0] : std::min(spacing, b[i] - b[i - 1]);
                for (std::size_t i = 0; i < a.size(); ++i)
                    if (!(std::abs(a[i] - b[i]) <= 1e-6 * spacing))
                        return i;
                return a.size();
            }
        }  // namespace

        std::string gridDifference(const GriddedFlow &member, const GriddedFlow &first)
        {
            const bool geographic = first.mapping() != nullptr;
            const struct
            {
                const char *name;
                const std::vector<double> &mine, &theirs;
                const char *unit;
            } axes[] = {{geographic ? "longitude" : "x", member.xs(), first.xs(), geographic ? " deg" : " m"},
                        {geographic ? "latitude" : "y", member.ys(), first.ys(), geographic ? " deg" : " m"},
                        {"depth", member.depths(), first.depths(), " m"},
                        {"time", member.times(), first.times(), " s"}};
            for (const auto &axis : axes)
                if (const std::size_t i = firstDifference(axis.mine, axis.theirs); i != axis.mine.size())
                    return std::string("its ") + axis.name + " axis (" + describe(axis.mine, axis.unit) +
                           ") differs from member 0's (" + describe(axis.theirs, axis.unit) + ")" +
                           (axis.mine.size() == axis.theirs.size()
                                ? " at node " + std::to_string(i) + ": " + formatSignificant(axis.mine[i], 10) +
                                      " against " + formatSignificant(axis.theirs[i], 10) + axis.unit
                                : "");
            return "";
        }

        namespace
        {
            struct Weighted
            {
                std::vector<FlowFieldPtr> members;
                std::vector<double> weights;  // normalised to sum 1
            };

            /** Averages the members' look-ups: for members that share no grid, at K look-ups per query. */
            class AveragedFlow : public FlowField
            {
            public:
                explicit AveragedFlow(Weighted weighted) : w_(std::move(weighted))
                {
                    timeVarying_ = std::any_of(w_.members.begin(), w_.members.end(),
                                               [](const FlowFieldPtr &m) { return m->isTimeVarying(); });
                    for (const FlowFieldPtr &m : w_.members)
                    {
                        const FlowExtent e = m->extent();
                        extent_.lower = extent_.lower.cwiseMax(e.lower);
                        extent_.upper = extent_.upper.cwiseMin(e.upper);
                        extent_.timeBegin = std::max(extent_.timeBegin, e.timeBegin);
                        extent_.timeEnd = std::min(extent_.timeEnd, e.timeEnd);
                    }
                }
                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override
                {
                    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                    for (std::size_t k = 0; k < w_.members.size(); ++k)
                        sum += w_.weights[k] * w_.members[k]->velocity(p, t);
                    return sum;
                }
                bool isTimeVarying() const override { return timeVarying_; }
                double maxSpeed() const override
                {
                    return bound([](const FlowField &m) { return m.maxSpeed(); });
                }
                double maxVerticalSpeed() const override
                {
                    return bound([](const FlowField &m) { return m.maxVerticalSpeed(); });
                }
                double maxSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override
                {
                    return bound([&](const FlowField &m) { return m.maxSpeedIn(lower, upper); });
                }
                double maxVerticalSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override
                {
                    return bound([&](const FlowField &m) { return m.maxVerticalSpeedIn(lower, upper); });
                }
                FlowExtent extent() const override { return extent_; }
                bool isLand(const Eigen::Vector3d &p) const override
                {
                    return std::any_of(w_.members.begin(), w_.members.end(),
                                       [&](const FlowFieldPtr &m) { return m->isLand(p); });
                }
                std::string typeName() const override { return "ensemble mean"; }

            private:
                /** |sum w_k v_k| <= sum w_k |v_k|, so the weighted sum of the members' bounds is one. */
                template <typename Bound>
                double bound(const Bound &of) const
                {
                    double sum = 0.0;
                    for (std::size_t k = 0; k < w_.members.size(); ++k)
                        sum += w_.weights[k] * of(*w_.members[k]);
                    return sum;
                }

                Weighted w_;
                bool timeVarying_{false};
                FlowExtent extent_;
            };

            bool sameGrid(const GriddedFlow &a, const GriddedFlow &b)
            {
                return gridDifference(a, b).empty() && a.beyondWindow() == b.beyondWindow() &&
                       (a.mapping() == nullptr) == (b.mapping() == nullptr);
            }

            /** Every member as a T that is \a alike the first, or none when one is not. */
            template <typename T, typename Alike>
            std::vector<const T *> allAlike(const std::vector<FlowFieldPtr> &members, const Alike &alike)
            {
                std::vector<const T *> out;
                for (const FlowFieldPtr &m : members)
                {
                    const auto *t = dynamic_cast<const T *>(m.get());
                    if (!t || (!out.empty() && !alike(*t, *out.front())))
                        return {};
                    out.push_back(t);
                }
                return out;
            }

            /** The averaged node values on the members' one grid, or null when they share none. */
            std::shared_ptr<FlowField> griddedMean(const Weighted &w, const std::string &name)
            {
                const std::vector<const GriddedFlow *> grids = allAlike<GriddedFlow>(w.members, sameGrid);
                if (grids.empty())
                    return nullptr;
                const GriddedFlow &first = *grids.front();
                GriddedFlow::Grid grid;
                grid.times = first.times();
                grid.depths = first.depths();
                grid.ys = first.ys();
                grid.xs = first.xs();
                const std::size_t nt = grid.times.size(), nz = grid.depths.size(), ny = grid.ys.size(),
                                  nx = grid.xs.size();
                const bool vertical = std::any_of(grids.begin(), grids.end(),
                                                  [](const GriddedFlow *g) { return g->maxVerticalSpeed() > 0.0; });
                grid.land.assign(nz * ny * nx, 0);
                grid.u.assign(nt * nz * ny * nx, 0.0f);
                grid.v.assign(grid.u.size(), 0.0f);
                if (vertical)
                    grid.w.assign(grid.u.size(), 0.0f);
                std::size_t node = 0;
                for (std::size_t iz = 0; iz < nz; ++iz)
                    for (std::size_t iy = 0; iy < ny; ++iy)
                        for (std::size_t ix = 0; ix < nx; ++ix, ++node)
                            grid.land[node] =
                                std::any_of(grids.begin(), grids.end(),
                                            [&](const GriddedFlow *g) { return g->nodeIsLand(iz, iy, ix); });
                std::size_t n = 0;
                for (std::size_t it = 0; it < nt; ++it)
                    for (std::size_t iz = 0; iz < nz; ++iz)
                        for (std::size_t iy = 0; iy < ny; ++iy)
                            for (std::size_t ix = 0; ix < nx; ++ix, ++n)
                            {
                                if (grid.land[n % grid.land.size()])
                                    continue;
                                Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                                for (std::size_t k = 0; k < grids.size(); ++k)
                                    sum += w.weights[k] * grids[k]->nodeVelocity(it, iz, iy, ix);
                                grid.u[n] = static_cast<float>(sum.x());
                                grid.v[n] = static_cast<float>(sum.y());
                                if (vertical)
                                    grid.w[n] = static_cast<float>(sum.z());
                            }
                return std::make_shared<GriddedFlow>(grid, first.beyondWindow(), name, first.mapping(),
                                                     first.typeName());
            }

            /** The mean of uniform members is the uniform flow of their mean vector. */
            std::shared_ptr<FlowField> uniformMean(const Weighted &w)
            {
                Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                for (std::size_t k = 0; k < w.members.size(); ++k)
                {
                    const std::optional<Eigen::Vector3d> uniform = w.members[k]->uniformVelocity();
                    if (!uniform)
                        return nullptr;
                    sum += w.weights[k] * *uniform;
                }
                return makeAnalyticFlow("uniform", {{"velocity", {sum.x(), sum.y(), sum.z()}}});
            }

            bool sameCorrection(const CorrectedFlow &a, const CorrectedFlow &b)
            {
                const CurrentCorrectionSettings &sa = a.settings(), &sb = b.settings();
                if (sa.lengthScale != sb.lengthScale || sa.timeScale != sb.timeScale ||
                    sa.noiseRatio != sb.noiseRatio || a.observations().size() != b.observations().size())
                    return false;
                for (std::size_t i = 0; i < a.observations().size(); ++i)
                    if (a.observations()[i].position != b.observations()[i].position ||
                        a.observations()[i].time != b.observations()[i].time)
                        return false;
                return true;
            }

            std::shared_ptr<FlowField> meanOf(Weighted w, const std::string &name);

            /** The mean of members corrected at the same observations, or null when they are not. */
            std::shared_ptr<FlowField> correctedMean(const Weighted &w, const std::string &name)
            {
                const std::vector<const CorrectedFlow *> corrected = allAlike<CorrectedFlow>(w.members, sameCorrection);
                if (corrected.empty())
                    return nullptr;
                Weighted forecasts{{}, w.weights};
                std::vector<CurrentObservation> observations = corrected.front()->observations();
                for (CurrentObservation &o : observations)
                    o.innovation.setZero();
                for (std::size_t k = 0; k < corrected.size(); ++k)
                {
                    forecasts.members.push_back(corrected[k]->forecast());
                    for (std::size_t i = 0; i < observations.size(); ++i)
                        observations[i].innovation += w.weights[k] * corrected[k]->observations()[i].innovation;
                }
                return std::make_shared<CorrectedFlow>(meanOf(std::move(forecasts), name), std::move(observations),
                                                       corrected.front()->settings());
            }

            std::shared_ptr<FlowField> meanOf(Weighted w, const std::string &name)
            {
                if (std::shared_ptr<FlowField> mean = griddedMean(w, name))
                    return mean;
                if (std::shared_ptr<FlowField> mean = uniformMean(w))
                    return mean;
                if (std::shared_ptr<FlowField> mean = correctedMean(w, name))
                    return mean;
                return std::make_shared<AveragedFlow>(std::move(w));
            }
        }  // namespace

        std::shared_ptr<FlowField> ensembleMean(const std::vector<FlowFieldPtr> &members,
                                                const std::vector<double> &weights, const std::string &name)
        {
            if (members.empty())
                throw std::invalid_argument("an ensemble mean needs at least one member");
            if (weights.size() != members.size())
                throw std::invalid_argument("an ensemble mean needs one weight per member");
            double total = 0.0;
            for (std::size_t k = 0; k < members.size(); ++k)
            {
                if (!members[k])
                    throw std::invalid_argument("ensemble member " + std::to_string(k) + " is null");
                if (!std::isfinite(weights[k]) || weights[k] < 0.0)
                    throw std::invalid_argument("ensemble weight " + std::to_string(k) + " is negative or not finite");
                total += weights[k];
            }
            if (!(total > 0.0))
                throw std::invalid_argument("an ensemble mean needs a positive weight");
            Weighted w;
            for (std::size_t k = 0; k < members.size(); ++k)
                if (weights[k] > 0.0)
                {
                    w.members.push_back(members[k]);
                    w.weights.push_back(weights[k] / total);
                }
            return meanOf(std::move(w), name);
        }

        std::shared_ptr<FlowField> ensembleMean(const std::vector<FlowFieldPtr> &members, const std::string &name)
        {
            return ensembleMean(members, std::vector<double>(members.size(), 1.0), name);
        }
    }  // namespace glider
}  // namespace ompl
