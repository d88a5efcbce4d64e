// libFuzzer target: the piecewise-constant algebra of thesis section 3.4 under random operation sequences, checked
// against a naive evaluator. The naive side keeps every function as an expression tree evaluated pointwise, with the
// class's documented convention for moving a breakpoint b back by c: to b - c when that difference is exact, else to
// the smallest t with fl(t + c) >= b (decided here breakpoint by breakpoint, by a linear scan); the fast side is
// PiecewiseConstant. After every operation the two must agree at every breakpoint of the result and of the
// operands, just below each, and midway between neighbours, and the result must be canonical.
#include <fuzzer/FuzzedDataProvider.h>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>
#include "FuzzSupport.hpp"
#include "ompl_glider/tdsp/PiecewiseConstant.hpp"

namespace fz = ompl::glider::fuzz;
using ompl::glider::PiecewiseConstant;

namespace
{
    const double inf = std::numeric_limits<double>::infinity();

    /** A function under test: the fast form and its naive pointwise meaning. */
    struct Operand
    {
        PiecewiseConstant fast;
        std::function<double(double)> naive;
        /** True if the fast form may have equal neighbours (a minimum() result, split where the argmin changes). */
        bool mayRepeat{false};
    };

    /** The naive meaning of stored breakpoints and values (left-closed, undefined before the first). */
    std::function<double(double)> tableOf(std::vector<double> times, std::vector<double> values)
    {
        return [times = std::move(times), values = std::move(values)](double t)
        {
            double v = inf;
            for (std::size_t i = 0; i < times.size() && times[i] <= t; ++i)
                v = values[i];
            return v;
        };
    }

    /** f(t + c) under the breakpoint convention above: the value of the last piece of \a f whose breakpoint b the
        departure t has reached, i.e. t >= b - c if that subtraction is exact (Knuth's two-sum error is zero), else
        fl(t + c) >= b. \a F is f's naive form, evaluated at b, which lies in its own piece (left-closed). */
    double pulledBack(const PiecewiseConstant &f, const std::function<double(double)> &F, double t, double c)
    {
        double v = inf;
        for (const double b : f.times())
        {
            const double d = b - c, back = d - b;
            const bool exact = (b - (d - back)) + (-c - back) == 0.0;
            if (exact ? t >= d : t + c >= b)
                v = F(b);
        }
        return v;
    }

    /** A number from the input: mostly small integers and dyadic fractions (exact arithmetic), sometimes decimals
        that binary cannot represent (to exercise preimage()'s stepping), rarely raw bits. */
    double number(FuzzedDataProvider &in, double scale)
    {
        switch (in.ConsumeIntegralInRange<int>(0, 7))
        {
            case 0:
                return in.ConsumeIntegralInRange<int>(-64, 64) * 0.1 * scale;
            case 1:
                return in.ConsumeIntegralInRange<int>(-4096, 4096) / 64.0 * scale;
            case 2:
            {
                const double raw = in.ConsumeFloatingPoint<double>();
                return std::isfinite(raw) ? std::fmod(raw, 1e6) : 0.0;
            }
            default:
                return in.ConsumeIntegralInRange<int>(-16, 16) * scale;
        }
    }

    /** A random function: ascending times from the input, values finite or +infinity. */
    bool makeFunction(FuzzedDataProvider &in, Operand &out)
    {
        const int n = in.ConsumeIntegralInRange<int>(0, 6);
        std::vector<double> times, values;
        double t = number(in, 4.0);
        for (int i = 0; i < n; ++i)
        {
            times.push_back(t);
            values.push_back(in.ConsumeIntegralInRange<int>(0, 5) == 0 ? inf : std::abs(number(in, 1.0)));
            t += std::abs(number(in, 2.0));  // may repeat a breakpoint: the constructor must then refuse
        }
        try
        {
            out.fast = PiecewiseConstant(times, values);
        }
        catch (const std::invalid_argument &)
        {
            for (std::size_t i = 1; i < times.size(); ++i)
                if (!(times[i] > times[i - 1]))
                    return false;
            fz::fail("constructor refused ascending finite times and non-NaN values");
        }
        out.naive = tableOf(times, values);
        return true;
    }

    std::string describe(const PiecewiseConstant &f)
    {
        std::string out;
        char buffer[96];
        for (std::size_t k = 0; k < f.size(); ++k)
        {
            std::snprintf(buffer, sizeof buffer, " [%.17g: %.17g]", f.times()[k], f.values()[k]);
            out += buffer;
        }
        return out.empty() ? " (undefined)" : out;
    }

    void checkCanonical(const PiecewiseConstant &f, bool allowEqualNeighbours, const char *op)
    {
        const std::string where = std::string(op) + " gave" + describe(f) + ": ";
        const auto &t = f.times();
        const auto &v = f.values();
        if (t.size() != v.size())
            fz::fail(where + "times and values differ in length");
        for (std::size_t i = 0; i < t.size(); ++i)
        {
            if (!std::isfinite(t[i]) || std::isnan(v[i]))
                fz::fail(where + "non-finite breakpoint or NaN value");
            if (i > 0 && !(t[i] > t[i - 1]))
                fz::fail(where + "breakpoints not strictly ascending");
            if (i > 0 && !allowEqualNeighbours && v[i] == v[i - 1])
                fz::fail(where + "equal neighbouring pieces in a canonical result");
        }
        if (!t.empty() && v.front() == inf)
            fz::fail(where + "leading +infinity piece");
    }

    void addProbes(const PiecewiseConstant &f, std::vector<double> &probes)
    {
        for (const double b : f.times())
        {
            probes.push_back(b);
            probes.push_back(std::nextafter(b, -inf));
        }
    }

    /** True if the naive form takes the value \a fast within 8 ulps of \a t: a breakpoint placed a few ulps away
        from where the naive convention puts it. Where the exact-difference rule and the forward replay fl(t + c)
        disagree (decimal data, only in the last bits), the class follows the replay at the start of a piece; both
        are rounding-level readings of the same real-arithmetic function, so the oracle accepts either. */
    bool nearBreakpoint(const Operand &result, double t, double fast)
    {
        double up = t, down = t;
        for (int k = 0; k < 8; ++k)
        {
            up = std::nextafter(up, inf);
            down = std::nextafter(down, -inf);
            if (result.naive(up) == fast || result.naive(down) == fast)
                return true;
        }
        return false;
    }

    void compare(const Operand &result, const std::vector<const Operand *> &operands, const char *op)
    {
        std::vector<double> probes;
        addProbes(result.fast, probes);
        for (const Operand *o : operands)
            addProbes(o->fast, probes);
        std::sort(probes.begin(), probes.end());
        probes.erase(std::unique(probes.begin(), probes.end()), probes.end());
        const std::size_t n = probes.size();
        for (std::size_t i = 0; i + 1 < n; ++i)
            probes.push_back(0.5 * (probes[i] + probes[i + 1]));
        if (n > 0)
        {
            probes.push_back(probes[n - 1] + 1.0);
            probes.push_back(probes[0] - 1.0);
        }
        for (const double t : probes)
        {
            const double fast = result.fast(t), naive = result.naive(t);
            if (!(fast == naive) && !nearBreakpoint(result, t, fast))
            {
                std::string operandText;
                for (const Operand *o : operands)
                    operandText += "\n  operand" + describe(o->fast);
                char at[64];
                std::snprintf(at, sizeof at, "%.17g", t);
                fz::fail(std::string(op) + ": result(" + at + ") = " + std::to_string(fast) +
                         " but the naive evaluator gives " + std::to_string(naive) + operandText + "\n  result" +
                         describe(result.fast));
            }
        }
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    FuzzedDataProvider in(data, size);
    std::vector<std::shared_ptr<Operand>> stack;
    for (int step = 0; step < 24 && in.remaining_bytes() > 0; ++step)
    {
        auto result = std::make_shared<Operand>();
        const int op = in.ConsumeIntegralInRange<int>(0, 8);
        if (op == 0 || stack.size() < 2)
        {
            if (stack.size() < 8 && makeFunction(in, *result))
            {
                checkCanonical(result->fast, false, "construction");
                stack.push_back(result);
            }
            continue;
        }
        const auto f = stack[stack.size() - 1], g = stack[stack.size() - 2];
        // Operands are consumed (popped below), so each naive form is a tree, not a DAG that shares subexpressions:
        // its pointwise evaluation then costs linear, not exponential, time in the number of operations.
        std::size_t consumed = 2;
        const auto F = f->naive, G = g->naive;
        const char *name = "";
        bool allowEqual = false;
        switch (op)
        {
            case 1:
                name = "addition";
                result->fast = f->fast + g->fast;
                result->naive = [F, G](double t) { return F(t) + G(t); };
                break;
            case 2:
            {
                name = "scaling";
                consumed = 1;
                const double c = std::abs(number(in, 0.5));
                result->fast = f->fast.scaled(c);
                result->naive = [F, c](double t)
                {
                    const double v = F(t);
                    return v == inf ? inf : c * v;
                };
                break;
            }
            case 3:
            {
                name = "conditioning";
                consumed = 1;
                const double p = number(in, 4.0);
                result->fast = f->fast.conditioned(p);
                result->naive = [F, p](double t) { return t >= p ? F(t) : inf; };
                break;
            }
            case 4:
            {
                name = "merging";
                result->fast = PiecewiseConstant::merged(f->fast, g->fast);
                // merged(undefined, g) is g as stored, and a minimum() may keep equal neighbours (documented).
                allowEqual = f->fast.empty() && g->mayRepeat;
                const double from = f->fast.empty() ? inf : f->fast.times().front();
                result->naive = [F, G, from](double t) { return t >= from ? F(t) : G(t); };
                break;
            }
            case 5:
            {
                name = "shifting";
                consumed = 1;
                const double p = number(in, 4.0);
                result->fast = f->fast.shifted(p);
                result->naive = [fast = f->fast, F, p](double t) { return pulledBack(fast, F, t, p); };
                break;
            }
            case 6:
                name = "composition";
                result->fast = f->fast.composed(g->fast);
                result->naive = [fast = f->fast, F, G](double t)
                {
                    const double c = G(t);
                    return c == inf ? inf : pulledBack(fast, F, t, c);
                };
                break;
            case 7:
                name = "relaxation";
                result->fast = f->fast.relaxed(g->fast);
                result->naive = [fast = f->fast, F, G](double t)
                {
                    const double c = G(t);
                    return c == inf ? inf : c + pulledBack(fast, F, t, c);
                };
                break;
            default:
            {
                name = "minimum";
                allowEqual = true;
                const std::size_t k = std::min<std::size_t>(stack.size(), in.ConsumeIntegralInRange<std::size_t>(2, 4));
                consumed = k;
                std::vector<PiecewiseConstant> functions;
                std::vector<std::function<double(double)>> naives;
                for (std::size_t i = 0; i < k; ++i)
                {
                    functions.push_back(stack[stack.size() - 1 - i]->fast);
                    naives.push_back(stack[stack.size() - 1 - i]->naive);
                }
                std::vector<int> argmin;
                result->fast = PiecewiseConstant::minimum(functions, &argmin);
                if (argmin.size() != result->fast.size())
                    fz::fail("minimum: argmin and pieces differ in length");
                for (std::size_t i = 0; i < argmin.size(); ++i)
                {
                    const double t = result->fast.times()[i], v = result->fast.values()[i];
                    if (argmin[i] < 0 ? v != inf : functions[static_cast<std::size_t>(argmin[i])](t) != v)
                        fz::fail("minimum: argmin names a function that does not attain the piece's value");
                }
                result->naive = [naives](double t)
                {
                    double best = inf;
                    for (const auto &h : naives)
                        best = std::min(best, h(t));
                    return best;
                };
                break;
            }
        }
        // The naive check is quadratic in the pieces; long chains of compositions grow them, which is no defect.
        if (result->fast.size() > 256)
            return 0;
        checkCanonical(result->fast, allowEqual, name);
        result->mayRepeat = allowEqual;
        compare(*result, {f.get(), g.get()}, name);
        stack.resize(stack.size() - consumed);
        stack.push_back(result);
    }
    return 0;
}
