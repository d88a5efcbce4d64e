#include "ompl_glider/tdsp/PiecewiseConstant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace ompl
{
    namespace glider
    {
        PiecewiseConstant::PiecewiseConstant(std::vector<double> times, std::vector<double> values)
        {
            if (times.size() != values.size())
                throw std::invalid_argument("piecewise-constant function: " + std::to_string(times.size()) +
                                            " times but " + std::to_string(values.size()) + " values");
            for (std::size_t i = 0; i < times.size(); ++i)
            {
                if (!std::isfinite(times[i]))
                    throw std::invalid_argument("piecewise-constant function: time " + std::to_string(i) +
                                                " is not finite");
                if (i > 0 && !(times[i - 1] < times[i]))
                    throw std::invalid_argument("piecewise-constant function: times not strictly ascending at " +
                                                std::to_string(i));
                if (std::isnan(values[i]))
                    throw std::invalid_argument("piecewise-constant function: value " + std::to_string(i) + " is NaN");
            }
            times_ = std::move(times);
            values_ = std::move(values);
            mergeEqualNeighbours();
        }

        PiecewiseConstant PiecewiseConstant::constant(double value, double from)
        {
            return PiecewiseConstant({from}, {value});
        }

        long PiecewiseConstant::pieceIndex(double t) const
        {
            // upper_bound finds the first breakpoint > t, so t equal to a breakpoint belongs to the piece it opens.
            return static_cast<long>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
        }

        double PiecewiseConstant::operator()(double t) const
        {
            const long i = pieceIndex(t);
            return i < 0 ? infinity : values_[static_cast<std::size_t>(i)];
        }

        double PiecewiseConstant::minValue() const
        {
            double m = infinity;
            for (double v : values_)
                m = std::min(m, v);
            return m;
        }

        void PiecewiseConstant::append(double t, double v)
        {
            // A later piece starting at the same time leaves the earlier one empty.
            if (!times_.empty() && times_.back() == t)
            {
                times_.pop_back();
                values_.pop_back();
            }
            if (values_.empty() ? v == infinity : values_.back() == v)
                return;
            times_.push_back(t);
            values_.push_back(v);
        }

        void PiecewiseConstant::mergeEqualNeighbours()
        {
            std::size_t n = 0;
            for (std::size_t i = 0; i < times_.size(); ++i)
            {
                if (n == 0 ? values_[i] == infinity : values_[n - 1] == values_[i])
                    continue;
                times_[n] = times_[i];
                values_[n] = values_[i];
                ++n;
            }
            times_.resize(n);
            values_.resize(n);
        }

        PiecewiseConstant PiecewiseConstant::operator+(const PiecewiseConstant &other) const
        {
            PiecewiseConstant out;
            std::size_t i = 0, j = 0;
            // Sweep the union of breakpoints; before a function's first breakpoint its value is +infinity.
            while (i < size() || j < other.size())
            {
                double t;
                if (j >= other.size() || (i < size() && times_[i] < other.times_[j]))
                    t = times_[i++];
                else if (i >= size() || other.times_[j] < times_[i])
                    t = other.times_[j++];
                else
                {
                    t = times_[i++];
                    ++j;
                }
                const double a = i == 0 ? infinity : values_[i - 1];
                const double b = j == 0 ? infinity : other.values_[j - 1];
                out.append(t, a + b);
            }
            return out;
        }

        PiecewiseConstant PiecewiseConstant::scaled(double c) const
        {
            if (!std::isfinite(c))
                throw std::invalid_argument("piecewise-constant function: scale factor is not finite");
            PiecewiseConstant out;
            for (std::size_t i = 0; i < size(); ++i)
                out.append(times_[i], values_[i] == infinity ? infinity : c * values_[i]);
            return out;
        }

        PiecewiseConstant PiecewiseConstant::conditioned(double p) const
        {
            PiecewiseConstant out;
            const long k = pieceIndex(p);
            if (k >= 0)
                out.append(p, values_[static_cast<std::size_t>(k)]);
            for (std::size_t i = static_cast<std::size_t>(k + 1); i < size(); ++i)
                out.append(times_[i], values_[i]);
            return out;
        }

        PiecewiseConstant PiecewiseConstant::merged(const PiecewiseConstant &f, const PiecewiseConstant &g)
        {
            if (f.empty())
                return g;
            const double start = f.times_.front();
            PiecewiseConstant out;
            for (std::size_t i = 0; i < g.size() && g.times_[i] < start; ++i)
                out.append(g.times_[i], g.values_[i]);
            for (std::size_t i = 0; i < f.size(); ++i)
                out.append(f.times_[i], f.values_[i]);
            return out;
        }

        double PiecewiseConstant::preimage(double p, double c)
        {
            double t = p - c;
            // Knuth's two-sum error of p - c: zero when the subtraction is exact, and then t + c = p in real
            // arithmetic, which keeps exactly representable (e.g. dyadic) data exact: breakpoints stay where real
            // arithmetic puts them and travel time equals arrival minus departure.
            const double back = t - p;
            const double error = (p - (t - back)) + (-c - back);
            if (error == 0.0)
                return t;
            // Otherwise step from fl(p - c) (within an ulp or two) to the boundary of {t : fl(t + c) >= p}, which
            // is an interval because fl(t + c) is non-decreasing in t; departures then land, under the forward
            // arithmetic that path() replays, in the pieces this breakpoint assumes.
            while (t + c < p)
                t = std::nextafter(t, infinity);
            for (double below = std::nextafter(t, -infinity); below + c >= p; below = std::nextafter(t, -infinity))
                t = below;
            return t;
        }

        PiecewiseConstant PiecewiseConstant::shifted(double p) const
        {
            if (!std::isfinite(p))
                throw std::invalid_argument("piecewise-constant function: shift is not finite");
            PiecewiseConstant out;
            for (std::size_t i = 0; i < size(); ++i)
                out.append(preimage(times_[i], p), values_[i]);
            return out;
        }

        void PiecewiseConstant::relaxInto(const PiecewiseConstant &c, const PiecewiseConstant &f, bool addC,
                                          PiecewiseConstant &out)
        {
            out.times_.clear();
            out.values_.clear();
            const std::size_t nf = f.size();
            for (std::size_t i = 0; i < c.size(); ++i)
            {
                const double start = c.times_[i];
                const double cost = c.values_[i];
                if (cost == infinity)
                {
                    out.append(start, infinity);
                    continue;
                }
                const double end = i + 1 < c.size() ? c.times_[i + 1] : infinity;
                // Within this piece arrival t + cost is monotone, so f's pieces are met in order from the one
                // holding the arrival of the piece's first departure (non-FIFO: that may lie before the last
                // piece's arrivals, hence a fresh search per piece).
                long j = f.pieceIndex(start + cost);
                out.append(start, j < 0 ? infinity : (addC ? cost : 0.0) + f.values_[static_cast<std::size_t>(j)]);
                for (std::size_t k = static_cast<std::size_t>(j + 1); k < nf; ++k)
                {
                    const double t = preimage(f.times_[k], cost);
                    if (!(t < end))
                        break;
                    out.append(t, (addC ? cost : 0.0) + f.values_[k]);
                }
            }
        }

        PiecewiseConstant PiecewiseConstant::composed(const PiecewiseConstant &g) const
        {
            PiecewiseConstant out;
            relaxInto(g, *this, false, out);
            return out;
        }

        PiecewiseConstant PiecewiseConstant::relaxed(const PiecewiseConstant &c) const
        {
            PiecewiseConstant out;
            relaxInto(c, *this, true, out);
            return out;
        }

        void PiecewiseConstant::minimumInto(const PiecewiseConstant &a, const std::vector<int> &aArg,
                                            const PiecewiseConstant &b, int bLabel, PiecewiseConstant &out,
                                            std::vector<int> &outArg)
        {
            out.times_.clear();
            out.values_.clear();
            outArg.clear();
            auto push = [&](double t, double v, int label)
            {
                if (v == infinity)
                    label = -1;
                if (!out.times_.empty() && out.times_.back() == t)
                {
                    out.times_.pop_back();
                    out.values_.pop_back();
                    outArg.pop_back();
                }
                if (out.values_.empty() ? v == infinity : (out.values_.back() == v && outArg.back() == label))
                    return;
                out.times_.push_back(t);
                out.values_.push_back(v);
                outArg.push_back(label);
            };
            std::size_t i = 0, j = 0;
            while (i < a.size() || j < b.size())
            {
                double t;
                if (j >= b.size() || (i < a.size() && a.times_[i] < b.times_[j]))
                    t = a.times_[i++];
                else if (i >= a.size() || b.times_[j] < a.times_[i])
                    t = b.times_[j++];
                else
                {
                    t = a.times_[i++];
                    ++j;
                }
                const double va = i == 0 ? infinity : a.values_[i - 1];
                const double vb = j == 0 ? infinity : b.values_[j - 1];
                if (vb < va)
                    push(t, vb, bLabel);
                else
                    push(t, va, i == 0 ? -1 : aArg[i - 1]);
            }
        }

        PiecewiseConstant PiecewiseConstant::minimum(const std::vector<PiecewiseConstant> &functions,
                                                     std::vector<int> *argmin)
        {
            PiecewiseConstant acc, next;
            std::vector<int> accArg, nextArg;
            for (std::size_t k = 0; k < functions.size(); ++k)
            {
                minimumInto(acc, accArg, functions[k], static_cast<int>(k), next, nextArg);
                std::swap(acc, next);
                std::swap(accArg, nextArg);
            }
            if (argmin)
                *argmin = std::move(accArg);
            return acc;
        }
    }  // namespace glider
}  // namespace ompl
