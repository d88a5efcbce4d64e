// Analytic current fields. Formulas, parameters and defaults are documented in docs/flows.md; the four pinned
// fields (none, uniform, linear_shear, depth_decaying) follow issue 2 exactly.
#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double pi = boost::math::double_constants::pi;
            constexpr double infinity = std::numeric_limits<double>::infinity();

            /** Reads and validates one flow's parameters; every accepted key is recorded so that leftovers (typos)
                are reported as unknown keys. */
            class ParamReader
            {
            public:
                ParamReader(std::string type, const FlowParams &params) : type_(std::move(type)), params_(params)
                {
                    for (const auto &kv : params_)
                        for (double value : kv.second)
                            if (!std::isfinite(value))
                                throw InputError("key '" + kv.first + "': value must be finite");
                }

                /** A key with exactly \a arity numbers; absent keys take \a fallback or are required. */
                std::vector<double> fixed(const std::string &key, std::size_t arity,
                                          const std::optional<std::vector<double>> &fallback)
                {
                    known_.insert(key);
                    auto it = params_.find(key);
                    if (it == params_.end())
                    {
                        if (!fallback)
                            throw InputError("key '" + key + "': required for flow type '" + type_ + "'");
                        return *fallback;
                    }
                    if (it->second.size() != arity)
                        throw InputError("key '" + key + "': expected " + countText(arity) + ", got " +
                                         std::to_string(it->second.size()));
                    return it->second;
                }

                /** A key with a non-empty multiple of \a group numbers. */
                std::vector<double> groups(const std::string &key, std::size_t group, std::vector<double> fallback)
                {
                    known_.insert(key);
                    auto it = params_.find(key);
                    if (it == params_.end())
                        return fallback;
                    if (it->second.empty() || it->second.size() % group != 0)
                        throw InputError("key '" + key + "': expected a non-empty multiple of " +
                                         std::to_string(group) + " numbers, got " + std::to_string(it->second.size()));
                    return it->second;
                }

                double scalar(const std::string &key, std::optional<double> fallback)
                {
                    std::optional<std::vector<double>> f;
                    if (fallback)
                        f = std::vector<double>{*fallback};
                    return fixed(key, 1, f)[0];
                }

                double positive(const std::string &key, std::optional<double> fallback)
                {
                    double value = scalar(key, fallback);
                    if (!(value > 0.0))
                        throw InputError("key '" + key + "': must be positive, got " + numberText(value));
                    return value;
                }

                /** Throws for the first key that no accessor asked for. */
                void finish() const
                {
                    for (const auto &kv : params_)
                        if (known_.count(kv.first) == 0)
                        {
                            std::string list;
                            for (const auto &k : known_)
                                list += (list.empty() ? "" : ", ") + k;
                            throw InputError("key '" + kv.first + "': unknown parameter for flow type '" + type_ + "'" +
                                             (list.empty() ? " (it takes none)" : " (known: " + list + ")"));
                        }
                }

                static std::string numberText(double value)
                {
                    std::ostringstream out;
                    out << value;
                    return out.str();
                }

            private:
                static std::string countText(std::size_t n)
                {
                    return n == 1 ? "one number" : std::to_string(n) + " numbers";
                }

                std::string type_;
                const FlowParams &params_;
                std::set<std::string> known_;
            };

            /** Cubic smoothstep, clamped to [0, 1]. */
            double smoothstep(double s)
            {
                s = std::clamp(s, 0.0, 1.0);
                return s * s * (3.0 - 2.0 * s);
            }

            class NoFlow : public FlowField
            {
            public:
                Eigen::Vector3d velocity(const Eigen::Vector3d &, double) const override
                {
                    return Eigen::Vector3d::Zero();
                }
                bool isTimeVarying() const override { return false; }
                double maxSpeed() const override { return 0.0; }
                double maxVerticalSpeed() const override { return 0.0; }
                std::string typeName() const override { return "none"; }
            };

            class UniformFlow : public FlowField
            {
            public:
                explicit UniformFlow(const Eigen::Vector3d &v) : v_(v) {}
                Eigen::Vector3d velocity(const Eigen::Vector3d &, double) const override { return v_; }
                bool isTimeVarying() const override { return false; }
                double maxSpeed() const override { return v_.norm(); }
                double maxVerticalSpeed() const override { return std::abs(v_.z()); }
                std::optional<Eigen::Vector3d> uniformVelocity() const override { return v_; }
                std::string typeName() const override { return "uniform"; }

            private:
                Eigen::Vector3d v_;
            };

            /** u = k y. Unbounded in y, so maxSpeed is infinite unless a y range bounds the extent. */
            class LinearShearFlow : public FlowField
            {
            public:
                LinearShearFlow(double rate, std::optional<std::pair<double, double>> yRange)
                    : rate_(rate), yRange_(yRange)
                {
                }
                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
                {
                    return {rate_ * p.y(), 0.0, 0.0};
                }
                bool isTimeVarying() const override { return false; }
                double maxSpeed() const override
                {
                    if (rate_ == 0.0)
                        return 0.0;
                    if (!yRange_)
                        return infinity;
                    return std::abs(rate_) * std::max(std::abs(yRange_->first), std::abs(yRange_->second));
                }
                double maxVerticalSpeed() const override { return 0.0; }
                FlowExtent extent() const override
                {
                    FlowExtent e;
                    if (yRange_)
                    {
                        e.lower.y() = yRange_->first;
                        e.upper.y() = yRange_->second;
                    }
                    return e;
                }
                std::string typeName() const override { return "linear_shear"; }

            private:
                double rate_;
                std::optional<std::pair<double, double>> yRange_;
            };

            /** (u, v) = (u0, v0) max(0, 1 - z / D); defined from the surface down. */
            class DepthDecayingFlow : public FlowField
            {
            public:
                DepthDecayingFlow(const Eigen::Vector2d &surface, double decayDepth)
                    : surface_(surface), decayDepth_(decayDepth)
                {
                }
                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
                {
                    double f = std::max(0.0, 1.0 - p.z() / decayDepth_);
                    return {surface_.x() * f, surface_.y() * f, 0.0};
                }
                bool isTimeVarying() const override { return false; }
                double maxSpeed() const override { return surface_.norm(); }
                double maxVerticalSpeed() const override { return 0.0; }
                FlowExtent extent() const override
                {
                    FlowExtent e;
                    e.lower.z() = 0.0;
                    return e;
                }
                std::string typeName() const override { return "depth_decaying"; }

            private:
                Eigen::Vector2d surface_;
                double decayDepth_;
            };

            /** Two Rankine spiral vortices: radial (source +Q, sink -Q) and tangential (circulation G) parts, each
                irrotational and divergence-free outside a solid-body core of radius rc. */
            class SourceSinkFlow : public FlowField
            {
            public:
                SourceSinkFlow(const Eigen::Vector2d &source, const Eigen::Vector2d &sink, double strength,
                               double circulation, double core)
                    : centers_{source, sink},
                      radial_{strength, -strength},
                      circulation_(circulation),
                      coreSq_(core * core),
                      peak_(std::hypot(strength, circulation) / (2.0 * pi * core))
                {
                }
                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
                {
                    Eigen::Vector3d v = Eigen::Vector3d::Zero();
                    for (int k = 0; k < 2; ++k)
                    {
                        const double dx = p.x() - centers_[k].x(), dy = p.y() - centers_[k].y();
                        // 1/(2 pi r^2) outside the core, 1/(2 pi rc^2) inside: continuous at r = rc.
                        const double f = 1.0 / (2.0 * pi * std::max(dx * dx + dy * dy, coreSq_));
                        v.x() += f * (radial_[k] * dx - circulation_ * dy);
                        v.y() += f * (radial_[k] * dy + circulation_ * dx);
                    }
                    return v;
                }
                bool isTimeVarying() const override { return false; }
                double maxSpeed() const override { return 2.0 * peak_; }
                double maxVerticalSpeed() const override { return 0.0; }
                std::string typeName() const override { return "source_sink"; }

            private:
                Eigen::Vector2d centers_[2];
                double radial_[2];
                double circulation_;
                double coreSq_;
                double peak_;
            };

            /** Taylor-Green cells of size L translating east at sweep speed c (c = 0: the static quad gyre). */
            class TaylorGreenFlow : public FlowField
            {
            public:
                TaylorGreenFlow(std::string name, double speed, double cell, const Eigen::Vector2d &origin,
                                double sweep)
                    : name_(std::move(name)), speed_(speed), k_(pi / cell), origin_(origin), sweep_(sweep)
                {
                }
                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override
                {
                    const double a = k_ * (p.x() - origin_.x() - sweep_ * t);
                    const double b = k_ * (p.y() - origin_.y());
                    return {-speed_ * std::sin(a) * std::cos(b), speed_ * std::cos(a) * std::sin(b), 0.0};
                }
                bool isTimeVarying() const override { return sweep_ != 0.0; }
                double maxSpeed() const override { return std::abs(speed_); }
                double maxVerticalSpeed() const override { return 0.0; }
                std::string typeName() const override { return name_; }

            private:
                std::string name_;
                double speed_;
                double k_;
                Eigen::Vector2d origin_;
                double sweep_;
            };

            /** A tide: the same horizontal current everywhere, oscillating in time about a mean,
                (u, v) = mean + amplitude cos(2 pi (t - phase) / period). */
            class TideFlow : public FlowField
            {
            public:
                TideFlow(const Eigen::Vector2d &mean, const Eigen::Vector2d &amplitude, double period, double phase)
                    : mean_(mean), amplitude_(amplitude), omega_(2.0 * pi / period), phase_(phase)
                {
                }
                Eigen::Vector3d velocity(const Eigen::Vector3d &, double t) const override
                {
                    const Eigen::Vector2d v = mean_ + amplitude_ * std::cos(omega_ * (t - phase_));
                    return {v.x(), v.y(), 0.0};
                }
                bool isTimeVarying() const override { return amplitude_.squaredNorm() > 0.0; }
                double maxSpeed() const override { return mean_.norm() + amplitude_.norm(); }
                double maxVerticalSpeed() const override { return 0.0; }
                std::string typeName() const override { return "tide"; }

            private:
                Eigen::Vector2d mean_;
                Eigen::Vector2d amplitude_;
                double omega_;
                double phase_;
            };

            /** The ASV case of thesis 6.3.1: vortices that exist in time windows, over a westward current that
                ramps up towards the goal and is suppressed inside active vortices. */
            class VortexSequenceFlow : public FlowField
            {
            public:
                struct Vortex
                {
                    Eigen::Vector2d center;
                    double begin;
                    double end;  // < begin: never ends
                };

                VortexSequenceFlow(std::vector<Vortex> vortices, double radius, double vortexSpeed,
                                   double westwardSpeed, double rampBegin, double rampEnd)
                    : vortices_(std::move(vortices)),
                      radius_(radius),
                      vortexSpeed_(vortexSpeed),
                      westwardSpeed_(westwardSpeed),
                      rampBegin_(rampBegin),
                      rampEnd_(rampEnd)
                {
                    // A point lies in at most as many discs as the largest set of vortices that overlap one
                    // vortex in both space and time, which bounds the sum of the vortex speeds there.
                    std::size_t most = 0;
                    for (const auto &a : vortices_)
                    {
                        std::size_t count = 0;
                        for (const auto &b : vortices_)
                            if ((a.center - b.center).norm() < 2.0 * radius_ && overlapInTime(a, b))
                                ++count;
                        most = std::max(most, count);
                    }
                    maxSpeed_ = std::abs(westwardSpeed_) + std::abs(vortexSpeed_) * static_cast<double>(most);
                }

                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override
                {
                    double mask = 0.0;
                    Eigen::Vector3d v = Eigen::Vector3d::Zero();
                    for (const auto &vortex : vortices_)
                    {
                        if (!active(vortex, t))
                            continue;
                        const double dx = p.x() - vortex.center.x(), dy = p.y() - vortex.center.y();
                        const double r = std::hypot(dx, dy);
                        const double rho = r / radius_;
                        if (rho >= 1.0 || r == 0.0)
                            continue;
                        // sin(pi rho): zero at the eye and at the rim, peak at half the radius.
                        const double s = vortexSpeed_ * std::sin(pi * rho) / r;
                        v.x() -= s * dy;
                        v.y() += s * dx;
                        mask = std::max(mask, 1.0 - smoothstep((rho - 0.8) / 0.2));
                    }
                    const double ramp = smoothstep((p.x() - rampBegin_) / (rampEnd_ - rampBegin_));
                    v.x() -= (1.0 - mask) * westwardSpeed_ * ramp;
                    return v;
                }
                bool isTimeVarying() const override { return true; }
                double maxSpeed() const override { return maxSpeed_; }
                double maxVerticalSpeed() const override { return 0.0; }
                std::string typeName() const override { return "vortex_sequence"; }

            private:
                static bool active(const Vortex &v, double t)
                {
                    return t >= v.begin && (v.end < v.begin || t <= v.end);
                }
                static bool overlapInTime(const Vortex &a, const Vortex &b)
                {
                    const double aEnd = a.end < a.begin ? infinity : a.end;
                    const double bEnd = b.end < b.begin ? infinity : b.end;
                    return a.begin <= bEnd && b.begin <= aEnd;
                }

                std::vector<Vortex> vortices_;
                double radius_;
                double vortexSpeed_;
                double westwardSpeed_;
                double rampBegin_;
                double rampEnd_;
                double maxSpeed_{0.0};
            };

            /** Shadden, Lekien and Marsden (2005) double gyre on [0, 2L] x [0, L], velocities in m/s. */
            class DoubleGyreFlow : public FlowField
            {
            public:
                DoubleGyreFlow(double amplitude, double epsilon, double omega, double length)
                    : amplitude_(amplitude), epsilon_(epsilon), omega_(omega), length_(length)
                {
                }
                Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override
                {
                    const double x = p.x() / length_, y = p.y() / length_;
                    const double a = epsilon_ * std::sin(omega_ * t);
                    const double b = 1.0 - 2.0 * a;
                    const double f = a * x * x + b * x;
                    const double dfdx = 2.0 * a * x + b;
                    return {-pi * amplitude_ * std::sin(pi * f) * std::cos(pi * y),
                            pi * amplitude_ * std::cos(pi * f) * std::sin(pi * y) * dfdx, 0.0};
                }
                bool isTimeVarying() const override { return epsilon_ != 0.0 && omega_ != 0.0; }
                double maxSpeed() const override
                {
                    // |df/dx| <= 1 + 2|epsilon| on x in [0, 2L], and the two components share the bound.
                    return pi * std::abs(amplitude_) * (1.0 + 2.0 * std::abs(epsilon_));
                }
                double maxVerticalSpeed() const override { return 0.0; }
                FlowExtent extent() const override
                {
                    FlowExtent e;
                    e.lower.x() = 0.0;
                    e.upper.x() = 2.0 * length_;
                    e.lower.y() = 0.0;
                    e.upper.y() = length_;
                    return e;
                }
                std::string typeName() const override { return "double_gyre"; }

            private:
                double amplitude_;
                double epsilon_;
                double omega_;
                double length_;
            };

            Eigen::Vector2d vec2(const std::vector<double> &v)
            {
                return {v[0], v[1]};
            }

            using Builder = std::function<std::shared_ptr<FlowField>(ParamReader &)>;

            const std::vector<std::pair<std::string, Builder>> &builders()
            {
                static const std::vector<std::pair<std::string, Builder>> table = {
                    {"none", [](ParamReader &) { return std::make_shared<NoFlow>(); }},
                    {"uniform",
                     [](ParamReader &r)
                     {
                         auto v = r.fixed("velocity", 3, std::nullopt);
                         return std::make_shared<UniformFlow>(Eigen::Vector3d(v[0], v[1], v[2]));
                     }},
                    {"linear_shear",
                     [](ParamReader &r)
                     {
                         double rate = r.scalar("rate", std::nullopt);
                         std::optional<std::pair<double, double>> range;
                         auto y = r.fixed("y_range", 2, std::vector<double>{});
                         if (!y.empty())
                         {
                             if (!(y[0] < y[1]))
                                 throw InputError("key 'y_range': expected [ymin, ymax] with ymin < ymax");
                             range = std::make_pair(y[0], y[1]);
                         }
                         return std::make_shared<LinearShearFlow>(rate, range);
                     }},
                    {"depth_decaying",
                     [](ParamReader &r)
                     {
                         auto s = r.fixed("surface_velocity", 2, std::nullopt);
                         double d = r.positive("decay_depth", std::nullopt);
                         return std::make_shared<DepthDecayingFlow>(vec2(s), d);
                     }},
                    {"source_sink",
                     [](ParamReader &r)
                     {
                         auto source = r.fixed("source_center", 2, std::vector<double>{300.0, 0.0});
                         auto sink = r.fixed("sink_center", 2, std::vector<double>{700.0, 0.0});
                         double q = r.scalar("strength", 200.0);
                         double g = r.scalar("circulation", 200.0);
                         double core = r.positive("core_radius", 40.0);
                         return std::make_shared<SourceSinkFlow>(vec2(source), vec2(sink), q, g, core);
                     }},
                    {"taylor_green",
                     [](ParamReader &r)
                     {
                         double u = r.scalar("speed", 0.5);
                         double cell = r.positive("cell_size", 250.0);
                         auto origin = r.fixed("origin", 2, std::vector<double>{0.0, 0.0});
                         return std::make_shared<TaylorGreenFlow>("taylor_green", u, cell, vec2(origin), 0.0);
                     }},
                    {"taylor_green_sweeping",
                     [](ParamReader &r)
                     {
                         double u = r.scalar("speed", 1.0);
                         double cell = r.positive("cell_size", pi);
                         auto origin = r.fixed("origin", 2, std::vector<double>{0.0, 0.0});
                         double sweep = r.scalar("sweep_speed", 0.1);
                         return std::make_shared<TaylorGreenFlow>("taylor_green_sweeping", u, cell, vec2(origin),
                                                                  sweep);
                     }},
                    {"vortex_sequence",
                     [](ParamReader &r)
                     {
                         auto centers = r.groups("centers", 2, {1.5, 1.5, 4.5, 1.5, 7.5, 1.5});
                         auto windows = r.groups("windows", 2, {0.0, 15.0, 10.0, 30.0, 25.0, -1.0});
                         if (windows.size() != centers.size())
                             throw InputError("key 'windows': expected one [begin, end] per center (" +
                                              std::to_string(centers.size() / 2) + "), got " +
                                              std::to_string(windows.size() / 2));
                         double radius = r.positive("radius", 1.5);
                         double speed = r.scalar("vortex_speed", 1.0);
                         double westward = r.scalar("westward_speed", 1.2);
                         auto ramp = r.fixed("westward_ramp", 2, std::vector<double>{6.0, 8.5});
                         if (!(ramp[0] < ramp[1]))
                             throw InputError("key 'westward_ramp': expected [xbegin, xend] with xbegin < xend");
                         std::vector<VortexSequenceFlow::Vortex> vortices;
                         for (std::size_t i = 0; i < centers.size(); i += 2)
                             vortices.push_back({{centers[i], centers[i + 1]}, windows[i], windows[i + 1]});
                         return std::make_shared<VortexSequenceFlow>(std::move(vortices), radius, speed, westward,
                                                                     ramp[0], ramp[1]);
                     }},
                    {"tide",
                     [](ParamReader &r)
                     {
                         auto mean = r.fixed("mean", 2, std::vector<double>{0.0, 0.0});
                         auto amplitude = r.fixed("amplitude", 2, std::nullopt);
                         double period = r.positive("period", 44714.0);
                         double phase = r.scalar("phase", 0.0);
                         return std::make_shared<TideFlow>(vec2(mean), vec2(amplitude), period, phase);
                     }},
                    {"double_gyre",
                     [](ParamReader &r)
                     {
                         double a = r.scalar("amplitude", 0.1);
                         double eps = r.scalar("epsilon", 0.25);
                         double omega = r.scalar("omega", 2.0 * pi / 10.0);
                         double length = r.positive("length", 1.0);
                         return std::make_shared<DoubleGyreFlow>(a, eps, omega, length);
                     }},
                };
                return table;
            }
        }  // namespace

        std::vector<std::string> analyticFlowTypes()
        {
            std::vector<std::string> names;
            for (const auto &entry : builders())
                names.push_back(entry.first);
            return names;
        }

        std::shared_ptr<FlowField> makeAnalyticFlow(const std::string &type, const FlowParams &params)
        {
            for (const auto &entry : builders())
                if (entry.first == type)
                {
                    ParamReader reader(type, params);
                    auto flow = entry.second(reader);
                    reader.finish();
                    return flow;
                }
            std::string list;
            for (const auto &name : analyticFlowTypes())
                list += (list.empty() ? "" : ", ") + name;
            throw InputError("key 'type': unknown flow type '" + type + "' (known: " + list + ")");
        }
    }  // namespace glider
}  // namespace ompl
