#ifndef OMPL_GLIDER_TDSP_PIECEWISE_CONSTANT_
#define OMPL_GLIDER_TDSP_PIECEWISE_CONSTANT_

#include <cstddef>
#include <limits>
#include <vector>

namespace ompl
{
    namespace glider
    {
        /** \brief A piecewise-constant function of time (thesis section 3.4) under this project's left-closed
            convention: values()[i] holds for times()[i] <= t < times()[i+1], the last value holds for every
            t >= times().back(), and before times().front() the function is undefined.

            Undefined and "not traversable" are both represented by +infinity (JSON `null`), so every operation is
            total. The stored form is canonical: times strictly ascending, no two neighbouring pieces with equal
            values, and no leading +infinity piece (it would say the same as "undefined"). Two functions are
            therefore equal exactly when their vectors are.

            Breakpoints moved backwards (shift, composition) use preimage(): p - c when that difference is exact
            in double (so dyadic data stay exact: breakpoints where real arithmetic puts them), otherwise the
            smallest double t with fl(t + c) >= p, so that departures replayed forward in double land in the pieces
            the backward computation assumed, also for decimal inputs that binary arithmetic cannot represent. */
        class PiecewiseConstant
        {
        public:
            /** \brief The value of an undefined or non-traversable piece. */
            static constexpr double infinity = std::numeric_limits<double>::infinity();

            /** \brief The function undefined (+infinity) everywhere. */
            PiecewiseConstant() = default;

            /** \brief Build from breakpoints and values (+infinity for non-traversable pieces). Throws
                std::invalid_argument on a length mismatch, non-finite or non-ascending times or a NaN value.
                The result is canonicalised. */
            PiecewiseConstant(std::vector<double> times, std::vector<double> values);

            /** \brief The function equal to \a value for t >= \a from, undefined before. */
            static PiecewiseConstant constant(double value, double from);

            /** \brief f(t); +infinity before the first breakpoint or in a non-traversable piece. */
            double operator()(double t) const;

            /** \brief Index of the piece holding t, or -1 before the first breakpoint. */
            long pieceIndex(double t) const;

            /** \brief The breakpoints (strictly ascending). */
            const std::vector<double> &times() const { return times_; }

            /** \brief The piece values (+infinity = not traversable). */
            const std::vector<double> &values() const { return values_; }

            /** \brief Number of pieces. */
            std::size_t size() const { return times_.size(); }

            /** \brief True if the function is undefined everywhere. */
            bool empty() const { return times_.empty(); }

            /** \brief Smallest finite value, or +infinity. */
            double minValue() const;

            /** \brief Exact equality of the canonical forms (hence of the functions). */
            bool operator==(const PiecewiseConstant &other) const
            {
                return times_ == other.times_ && values_ == other.values_;
            }

            /** \brief Inequality. */
            bool operator!=(const PiecewiseConstant &other) const { return !(*this == other); }

            /** \brief Addition (3.10): f(t) + g(t), +infinity where either is. */
            PiecewiseConstant operator+(const PiecewiseConstant &other) const;

            /** \brief Scalar multiplication (3.11): c * f(t) on every finite piece; infinite pieces stay infinite.
                Throws std::invalid_argument for a non-finite c. */
            PiecewiseConstant scaled(double c) const;

            /** \brief Conditioning (3.12): f(t) for t >= p, undefined before (left-closed: defined at p). */
            PiecewiseConstant conditioned(double p) const;

            /** \brief Merging (3.13): f(t) from the start of f's domain (its first finite piece) on, g(t) before
                it. With f undefined everywhere the result is g. */
            static PiecewiseConstant merged(const PiecewiseConstant &f, const PiecewiseConstant &g);

            /** \brief Shifting (3.14): t -> f(t + p), each breakpoint b moved to the smallest t with fl(t + p) >= b.
             */
            PiecewiseConstant shifted(double p) const;

            /** \brief Recursion (3.15): t -> f(t + g(t)); +infinity where g is. */
            PiecewiseConstant composed(const PiecewiseConstant &g) const;

            /** \brief The edge relaxation of algorithm 1: t -> c(t) + f(t + c(t)) for an edge travel time c. */
            PiecewiseConstant relaxed(const PiecewiseConstant &c) const;

            /** \brief Pointwise minimum of \a functions. If \a argmin is given it receives, for each piece of the
                result, the index of the (first) function attaining it, or -1 where all are +infinity. Pieces of the
                result are split wherever the argmin changes, so the result may have equal neighbours. */
            static PiecewiseConstant minimum(const std::vector<PiecewiseConstant> &functions,
                                             std::vector<int> *argmin = nullptr);

            /** \brief Make the function undefined everywhere, keeping the storage for reuse. */
            void clear()
            {
                times_.clear();
                values_.clear();
            }

            /** \brief Merge equal neighbours and drop leading +infinity pieces (the canonical form). */
            void mergeEqualNeighbours();

            /** \brief The left-closed preimage of breakpoint p under the forward step t -> t + c (c finite): p - c
                if that subtraction is exact, else the smallest double t with fl(t + c) >= p. */
            static double preimage(double p, double c);

            /** \brief Allocation-free kernel of relaxed() and composed(): writes t -> (addC ? c(t) : 0) +
                f(t + c(t)) into \a out, reusing its capacity. \a out must not alias \a f or \a c. */
            static void relaxInto(const PiecewiseConstant &c, const PiecewiseConstant &f, bool addC,
                                  PiecewiseConstant &out);

            /** \brief Allocation-free kernel of minimum(): \a out, \a outArg = min(\a a labelled \a aArg, \a b
                labelled \a bLabel); ties go to the smaller label (labels >= 0). Pieces split where the label changes.
               \a out must alias neither input. */
            static void minimumInto(const PiecewiseConstant &a, const std::vector<int> &aArg,
                                    const PiecewiseConstant &b, int bLabel, PiecewiseConstant &out,
                                    std::vector<int> &outArg);

        private:
            /** \brief Append piece [t, ...) = v, replacing an empty piece at t and merging equal neighbours. */
            void append(double t, double v);

            std::vector<double> times_;
            std::vector<double> values_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
