#include "ompl_glider/tdsp/PiecewiseConstant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            // std::nextafter through libm is a call per step; for finite non-zero doubles the neighbour is one
            // unit away in the bit pattern (sign-magnitude), and zero is handled by nextafter itself.
            double nextUp(double x)
            {
                if (x == 0.0 || !std::isfinite(x))
                    return std::nextafter(x, PiecewiseConstant::infinity);
                std::uint64_t bits;
                std::memcpy(&bits, &x, sizeof bits);
                bits = x > 0.0 ? bits + 1 : bits - 1;
                std::memcpy(&x, &bits, sizeof bits);
                return x;
            }

            double nextDown(double x)
            {
                return -nextUp(-x);
            }

            /** Index of the last breakpoint <= u (-1 if none), searched outwards from \a hint. */
            long gallop(const std::vector<double> &times, long hint, double u)
            {
                const long n = static_cast<long>(times.size());
                long lo, hi;  // invariant: times[lo] <= u < times[hi], with times[-1] = -inf, times[n] = +inf
                if (hint >= 0 && times[static_cast<std::size_t>(hint)] > u)
                {
                    hi = hint;
                    long step = 1;
                    lo = hint - step;
                    while (lo >= 0 && times[static_cast<std::size_t>(lo)] > u)
                    {
                        hi = lo;
                        step *= 2;
                        lo = hint - step;
                    }
                    lo = std::max(lo, -1L);
                }
                else
                {
                    lo = std::max(hint, -1L);
                    long step = 1;
                    hi = lo + step;
                    while (hi < n && times[static_cast<std::size_t>(hi)] <= u)
                    {
                        lo = hi;
                        step *= 2;
                        hi = lo + step;
                    }
                    hi = std::min(hi, n);
                }
                // Binary search in (lo, hi).
                while (hi - lo > 1)
                {
                    const long mid = lo + (hi - lo) / 2;
                    if (times[static_cast<std::size_t>(mid)] <= u)
                        lo = mid;
                    else
                        hi = mid;
                }
                return lo;
            }
        }  // namespace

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
                t = nextUp(t);
            for (double below = nextDown(t); below + c >= p; below = nextDown(t))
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
            long j = -1;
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
                // holding the arrival of the piece's first departure. Non-FIFO, that may lie before the previous
                // piece's arrivals; a galloping search from the previous position costs O(log distance).
                const double u = start + cost;
                j = gallop(f.times_, j, u);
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
            out.times_.reserve(a.size() + b.size());
            out.values_.reserve(a.size() + b.size());
            outArg.reserve(a.size() + b.size());
            // Merge of two strictly ascending breakpoint lists, so output times ascend strictly without checks.
            const std::size_t na = a.size(), nb = b.size();
            std::size_t i = 0, j = 0;
            double va = infinity, vb = infinity;
            int la = -1;
            while (i < na || j < nb)
            {
                const double ta = i < na ? a.times_[i] : infinity, tb = j < nb ? b.times_[j] : infinity;
                const double t = std::min(ta, tb);
                if (ta == t)
                {
                    va = a.values_[i];
                    la = aArg[i];
                    ++i;
                }
                if (tb == t)
                    vb = b.values_[j++];
                const bool takeB = vb < va || (vb == va && bLabel < la);
                const double v = takeB ? vb : va;
                const int label = v == infinity ? -1 : (takeB ? bLabel : la);
                if (out.values_.empty() ? v == infinity : (out.values_.back() == v && outArg.back() == label))
                    continue;
                out.times_.push_back(t);
                out.values_.push_back(v);
                outArg.push_back(label);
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
