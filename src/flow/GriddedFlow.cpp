#include "ompl_glider/flow/GriddedFlow.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** Fractions this close to a node snap onto it, so a query at a node gives zero weight (and no land
                contact) to its neighbours despite rounding in the coordinate transforms. */
            constexpr double snap = 1e-9;

            /** Within this fraction of a cell of a grid line the fast lookup hands over to the exact inverse: the
                snapping above and the coverage test then decide as in the reference, since the Hermite table's
                error is far smaller (GriddedFlow's constructor checks that for the grid's finest step). */
            constexpr double gridLineGuard = 1e-6;

            /** The space-time interpolation of a cell without land in one pass over its eight (time, depth, y) rows,
                whose x pairs are contiguous. */
            struct RowSum
            {
                const float *lower;              // the lower corner's node at the lower time
                std::size_t sx, sy, sz, st;      // float offsets to the next node along x, y, z, t (0: none)
                double wt[2], wz[2], wy[2], fx;  // weights, and the fraction along x
                /** The blend of one component (or the (u, v) pair, as T = Eigen::Vector2d) read by \a at. */
                template <typename T, typename Read>
                T blend(Read at) const
                {
                    // Nested blends (x, then y, z and t) instead of one running sum: the same weights, in a tree
                    // of independent operations rather than one chain of sixteen additions.
                    const double gx = 1.0 - fx;
                    T slice[2];
                    for (int k = 0; k < (st > 0 ? 2 : 1); ++k)
                    {
                        T layer[2];
                        for (int z = 0; z < 2; ++z)
                        {
                            const float *row = lower + k * st + z * sz;
                            layer[z] = wy[0] * (gx * at(row) + fx * at(row + sx)) +
                                       wy[1] * (gx * at(row + sy) + fx * at(row + sy + sx));
                        }
                        slice[k] = wz[0] * layer[0] + wz[1] * layer[1];
                    }
                    return st > 0 ? T(wt[0] * slice[0] + wt[1] * slice[1]) : slice[0];
                }

                /** The interpolated (u, v, w); w is skipped when it is zero everywhere, as in a forecast without w,
                    whose sum is then exactly zero. */
                Eigen::Vector3d sum(bool vertical) const
                {
                    const Eigen::Vector2d uv = blend<Eigen::Vector2d>(
                        [](const float *node)
                        { return Eigen::Map<const Eigen::Vector2f>(node).cast<double>().eval(); });
                    const double w =
                        vertical ? blend<double>([](const float *node) { return static_cast<double>(node[2]); }) : 0.0;
                    return {uv.x(), uv.y(), w};
                }
            };

            /** Axis::settle() of a continuous index on an axis of n nodes (\a last = n - 1), less its coverage flag
                and its libm call: the same lower node and fraction. Signed conversions, which are one instruction
                each where unsigned ones are not. */
            inline void settleInline(double s, std::size_t n, double last, std::size_t &i, double &f)
            {
                if (n == 1)
                {
                    i = 0;
                    f = 0.0;
                    return;
                }
                s = std::clamp(s, 0.0, last);
                std::int64_t k = static_cast<std::int64_t>(s);  // floor, s >= 0
                f = s - static_cast<double>(k);
                if (f < snap)
                    f = 0.0;
                else if (1.0 - f < snap)
                {
                    ++k;
                    f = 0.0;
                }
                if (static_cast<double>(k) > last - 1.0)
                {
                    k = static_cast<std::int64_t>(n) - 2;
                    f = 1.0;
                }
                i = static_cast<std::size_t>(k);
            }

            /** The lower node and fraction of a horizontal index well inside a cell (more than the guard from its
                grid lines, hence inside the coverage), where no snapping applies; false anywhere else. */
            inline bool settleInsideCell(double s, double last, std::size_t &i, double &f)
            {
                if (!(s > gridLineGuard && s < last - gridLineGuard))
                    return false;
                const std::int64_t k = static_cast<std::int64_t>(s);
                i = static_cast<std::size_t>(k);
                f = s - static_cast<double>(k);
                return f > gridLineGuard && f < 1.0 - gridLineGuard;
            }
        }  // namespace

        // ------------------------------------------------------------------------------ GeographicMapping

        GeographicMapping::GeographicMapping(const GeoFrame &frame, double lonMin, double lonMax, double latMin,
                                             double latMax)
            : frame_(frame)
        {
            // Bounding box of the rectangle's outline in the local frame, with a margin for queries just outside.
            double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
            const int samples = 64;
            for (int i = 0; i <= samples; ++i)
            {
                const double s = static_cast<double>(i) / samples;
                const double lon = lonMin + s * (lonMax - lonMin), lat = latMin + s * (latMax - latMin);
                for (const Eigen::Vector2d &q : {frame_.toLocal(lon, latMin), frame_.toLocal(lon, latMax),
                                                 frame_.toLocal(lonMin, lat), frame_.toLocal(lonMax, lat)})
                {
                    xMin = std::min(xMin, q.x());
                    xMax = std::max(xMax, q.x());
                    yMin = std::min(yMin, q.y());
                    yMax = std::max(yMax, q.y());
                }
            }
            const double margin = 0.05 * std::max(xMax - xMin, yMax - yMin) + 1000.0;
            xMin -= margin;
            xMax += margin;
            yMin -= margin;
            yMax += margin;
            // At most 256 nodes a side: the bilinear table is then off by h^2 / (8 R) (0.3 m for h = 4 km), and
            // one Newton step squares that relative error away.
            const double step = std::max(std::max(xMax - xMin, yMax - yMin) / 255.0, 100.0);
            nx_ = static_cast<int>(std::ceil((xMax - xMin) / step)) + 1;
            ny_ = static_cast<int>(std::ceil((yMax - yMin) / step)) + 1;
            x0_ = xMin;
            y0_ = yMin;
            invStep_ = 1.0 / step;
            newtonSteps_ = step > 20000.0 ? 2 : 1;
            table_.resize(static_cast<std::size_t>(nx_) * ny_);
            for (int j = 0; j < ny_; ++j)
                for (int i = 0; i < nx_; ++i)
                    table_[static_cast<std::size_t>(j) * nx_ + i] = frame_.toGeographic(x0_ + i * step, y0_ + j * step);

            // The Hermite table's error falls as h^4 / R^3 (below a micrometre at 128 nodes a side over a forecast
            // of a few hundred kilometres), so it can be coarser than the bilinear one and stay in cache.
            const double hermiteStep = std::max(std::max(xMax - xMin, yMax - yMin) / 127.0, 100.0);
            hermiteNx_ = static_cast<int>(std::ceil((xMax - xMin) / hermiteStep)) + 1;
            hermiteNy_ = static_cast<int>(std::ceil((yMax - yMin) / hermiteStep)) + 1;
            hermiteInvStep_ = 1.0 / hermiteStep;
            hermiteLastX_ = hermiteNx_ - 1.0;
            hermiteLastY_ = hermiteNy_ - 1.0;
            // Per node: (lon, lat) and its derivatives along x, y and xy, scaled by the step to their powers.
            // d2/dxdy has no handy closed form: a central difference of the exact Jacobian, whose O(delta^2) error
            // the cross term's small basis (at most 1/81) leaves far below the bound.
            struct Node
            {
                Eigen::Vector2d value, dx, dy, dxy;
            };
            std::vector<Node> nodes(static_cast<std::size_t>(hermiteNx_) * hermiteNy_);
            const double delta = 0.1 * hermiteStep;
            auto jacobianAt = [&](double x, double y)
            {
                const Eigen::Vector2d g = frame_.toGeographic(x, y);
                return frame_.geographicJacobian(g.x(), g.y());
            };
            for (int j = 0; j < hermiteNy_; ++j)
                for (int i = 0; i < hermiteNx_; ++i)
                {
                    const double x = x0_ + i * hermiteStep, y = y0_ + j * hermiteStep;
                    Node &node = nodes[static_cast<std::size_t>(j) * hermiteNx_ + i];
                    node.value = frame_.toGeographic(x, y);
                    const Eigen::Matrix2d jacobian = frame_.geographicJacobian(node.value.x(), node.value.y());
                    node.dx = hermiteStep * jacobian.col(0);
                    node.dy = hermiteStep * jacobian.col(1);
                    node.dxy = hermiteStep * hermiteStep *
                               (jacobianAt(x, y + delta) - jacobianAt(x, y - delta)).col(0) / (2.0 * delta);
                }
            // The bicubic's coefficients C = M F M^T of the Hermite data F of the cell's four corners.
            const double m[4][4] = {{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}};
            hermite_.resize(static_cast<std::size_t>(hermiteNx_ - 1) * (hermiteNy_ - 1));
            for (int j = 0; j + 1 < hermiteNy_; ++j)
                for (int i = 0; i + 1 < hermiteNx_; ++i)
                {
                    auto corner = [&](int a, int b) -> const Node &
                    { return nodes[static_cast<std::size_t>(j + b) * hermiteNx_ + i + a]; };
                    // F[r][c]: rows (f(0, .), f(1, .), fu(0, .), fu(1, .)), columns (at v = 0, v = 1, fv at 0, 1).
                    Eigen::Vector2d f[4][4];
                    for (int a = 0; a < 2; ++a)
                        for (int b = 0; b < 2; ++b)
                        {
                            f[a][b] = corner(a, b).value;
                            f[a][2 + b] = corner(a, b).dy;
                            f[2 + a][b] = corner(a, b).dx;
                            f[2 + a][2 + b] = corner(a, b).dxy;
                        }
                    HermiteCell &cell = hermite_[static_cast<std::size_t>(j) * (hermiteNx_ - 1) + i];
                    for (int a = 0; a < 4; ++a)
                        for (int b = 0; b < 4; ++b)
                        {
                            Eigen::Vector2d sum = Eigen::Vector2d::Zero();
                            for (int r = 0; r < 4; ++r)
                                for (int c = 0; c < 4; ++c)
                                    sum += m[a][r] * f[r][c] * m[b][c];
                            cell[4 * a + b] = sum;
                        }
                }
        }

        Eigen::Vector2d GeographicMapping::toGrid(double x, double y) const
        {
            const double sx = std::clamp((x - x0_) * invStep_, 0.0, nx_ - 1.0);
            const double sy = std::clamp((y - y0_) * invStep_, 0.0, ny_ - 1.0);
            const int i = std::min(static_cast<int>(sx), nx_ - 2), j = std::min(static_cast<int>(sy), ny_ - 2);
            const double fx = sx - i, fy = sy - j;
            const Eigen::Vector2d *row = &table_[static_cast<std::size_t>(j) * nx_ + i];
            const Eigen::Vector2d guess =
                (1 - fy) * ((1 - fx) * row[0] + fx * row[1]) + fy * ((1 - fx) * row[nx_] + fx * row[nx_ + 1]);
            const Eigen::Vector2d exact = frame_.refineGeographic(x, y, guess, newtonSteps_);
            return exact.allFinite() ? exact : guess;
        }

        // ------------------------------------------------------------------------------ GriddedFlow::Axis

        void GriddedFlow::Axis::setup(const std::vector<double> &v, const std::string &what, const std::string &name)
        {
            if (v.empty())
                throw InputError(name + ": the " + what + " axis is empty");
            for (std::size_t i = 0; i < v.size(); ++i)
            {
                if (!std::isfinite(v[i]))
                    throw InputError(name + ": " + what + " value " + std::to_string(i) + " is not finite");
                if (i > 0 && !(v[i] > v[i - 1]))
                    throw InputError(name + ": the " + what + " axis is not strictly ascending at index " +
                                     std::to_string(i) + " (" + formatSignificant(v[i - 1], 10) + ", " +
                                     formatSignificant(v[i], 10) + ")");
            }
            values = v;
            first = v.front();
            last = static_cast<double>(v.size() - 1);
            uniform = false;
            if (v.size() > 1)
            {
                const double step = (v.back() - v.front()) / static_cast<double>(v.size() - 1);
                uniform = true;
                for (std::size_t i = 0; i < v.size(); ++i)
                    if (std::abs(v[i] - (first + step * static_cast<double>(i))) > 1e-12 * std::abs(v.back() - first))
                        uniform = false;
                invStep = 1.0 / step;
            }
            buckets.clear();
            if (v.size() > 1 && !uniform)
            {
                // A bucket as wide as the finest spacing holds at most one node beyond its lower one; 4096 buckets
                // at most, so an axis with a tiny spacing somewhere takes a few steps more instead.
                double finest = v.back() - v.front();
                for (std::size_t i = 1; i < v.size(); ++i)
                    finest = std::min(finest, v[i] - v[i - 1]);
                const double count = std::min(std::ceil((v.back() - v.front()) / finest), 4096.0);
                oneStep = count < 4096.0;
                invSpacing.resize(v.size() - 1);
                for (std::size_t i = 0; i + 1 < v.size(); ++i)
                    invSpacing[i] = 1.0 / (v[i + 1] - v[i]);
                invBucket = count / (v.back() - v.front());
                buckets.resize(static_cast<std::size_t>(count) + 1);
                lastBucket = count;
                std::size_t k = 0;
                for (std::size_t b = 0; b < buckets.size(); ++b)
                {
                    const double start = v.front() + static_cast<double>(b) / invBucket;
                    while (k + 2 < v.size() && v[k + 1] <= start)
                        ++k;
                    buckets[b] = static_cast<std::uint32_t>(k);
                }
            }
        }

        double GriddedFlow::Axis::index(double q) const
        {
            const std::size_t n = values.size();
            if (n == 1)
                return 0.0;
            if (uniform)
                return (q - first) * invStep;
            const auto it = std::upper_bound(values.begin(), values.end(), q);
            const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - values.begin(), 1) - 1, n - 2);
            return static_cast<double>(k) + (q - values[k]) / (values[k + 1] - values[k]);
        }

        inline double GriddedFlow::Axis::indexFast(double q) const
        {
            if (uniform)
                return (q - first) * invStep;
            if (buckets.empty())
                return index(q);
            const double b = std::clamp((q - first) * invBucket, 0.0, lastBucket);
            std::size_t k = buckets[static_cast<std::uint32_t>(b)];
            // As upper_bound: the last node at or below q, at most the second last. A bucket no wider than the
            // finest spacing needs one step at most, without a branch.
            if (oneStep)
                k += (k + 2 < values.size() && values[k + 1] <= q) ? 1 : 0;
            else
                while (k + 2 < values.size() && values[k + 1] <= q)
                    ++k;
            return static_cast<double>(static_cast<std::int64_t>(k)) + (q - values[k]) * invSpacing[k];
        }

        bool GriddedFlow::Axis::settle(double s, std::size_t &i, double &f) const
        {
            const std::size_t n = values.size();
            if (n == 1)
            {
                i = 0;
                f = 0.0;
                return true;
            }
            const double last = static_cast<double>(n - 1);
            const bool inside = s >= -snap && s <= last + snap;
            s = std::clamp(s, 0.0, last);
            const double r = std::round(s);
            if (std::abs(s - r) < snap)
                s = r;
            i = std::min(static_cast<std::size_t>(s), n - 2);
            f = s - static_cast<double>(i);
            return inside;
        }

        // ------------------------------------------------------------------------------ GriddedFlow

        GriddedFlow::GriddedFlow(const Grid &grid, BeyondWindow beyond, std::string name,
                                 std::shared_ptr<const HorizontalMapping> mapping, std::string typeName)
            : beyond_(beyond), name_(std::move(name)), typeName_(std::move(typeName)), mapping_(std::move(mapping))
        {
            t_.setup(grid.times, "time", name_);
            z_.setup(grid.depths, "depth", name_);
            y_.setup(grid.ys, "y", name_);
            x_.setup(grid.xs, "x", name_);
            times_ = grid.times;
            depths_ = grid.depths;
            nx_ = x_.size();
            ny_ = y_.size();
            nz_ = z_.size();
            spatial_ = nx_ * ny_ * nz_;
            const std::size_t total = spatial_ * t_.size();
            auto checkSize = [&](const std::vector<float> &values, const char *what, bool optional)
            {
                if (optional && values.empty())
                    return;
                if (values.size() != total)
                    throw InputError(name_ + ": " + what + " has " + std::to_string(values.size()) +
                                     " values, the grid needs " + std::to_string(total));
            };
            checkSize(grid.u, "u", false);
            checkSize(grid.v, "v", false);
            checkSize(grid.w, "w", true);
            if (!grid.land.empty() && grid.land.size() != spatial_)
                throw InputError(name_ + ": the land mask has " + std::to_string(grid.land.size()) +
                                 " values, the grid needs " + std::to_string(spatial_));
            land_ = grid.land.empty() ? std::vector<std::uint8_t>(spatial_, 0) : grid.land;

            data_.assign(total * 3, 0.0f);
            double best = 0.0, bestVertical = 0.0;
            for (std::size_t n = 0; n < total; ++n)
            {
                if (land_[n % spatial_])
                    continue;
                const float w = grid.w.empty() ? 0.0f : grid.w[n];
                if (!std::isfinite(grid.u[n]) || !std::isfinite(grid.v[n]) || !std::isfinite(w))
                    throw InputError(name_ + ": non-finite velocity at water node " + std::to_string(n) +
                                     " (mark it as land/fill instead)");
                data_[3 * n] = grid.u[n];
                data_[3 * n + 1] = grid.v[n];
                data_[3 * n + 2] = w;
                best = std::max(best, Eigen::Vector3d(grid.u[n], grid.v[n], w).norm());
                bestVertical = std::max(bestVertical, static_cast<double>(std::abs(w)));
            }
            // The bound is evaluated in double from float nodes; nudge it up by a float ulp so that rounding in
            // the interpolation can never exceed it.
            maxSpeed_ = best * (1.0 + 1e-6);
            maxVerticalSpeed_ = bestVertical * (1.0 + 1e-6);

            cellLand_.assign(spatial_, 0);
            for (std::size_t iz = 0; iz < nz_; ++iz)
                for (std::size_t iy = 0; iy < ny_; ++iy)
                    for (std::size_t ix = 0; ix < nx_; ++ix)
                    {
                        std::uint8_t any = 0;
                        for (std::size_t c = 0; c < 8; ++c)
                        {
                            const std::size_t jx = std::min(ix + (c & 1), nx_ - 1);
                            const std::size_t jy = std::min(iy + ((c >> 1) & 1), ny_ - 1);
                            const std::size_t jz = std::min(iz + ((c >> 2) & 1), nz_ - 1);
                            any |= land_[(jz * ny_ + jy) * nx_ + jx];
                        }
                        cellLand_[(iz * ny_ + iy) * nx_ + ix] = any ? 1 : 0;
                    }

            // Extent: the horizontal coverage's local bounding box (the outline of a mapped grid is curved).
            if (mapping_)
            {
                double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
                auto add = [&](double a, double b)
                {
                    const Eigen::Vector2d q = mapping_->toLocal(a, b);
                    xMin = std::min(xMin, q.x());
                    xMax = std::max(xMax, q.x());
                    yMin = std::min(yMin, q.y());
                    yMax = std::max(yMax, q.y());
                };
                for (double a : x_.values)
                {
                    add(a, y_.values.front());
                    add(a, y_.values.back());
                }
                for (double b : y_.values)
                {
                    add(x_.values.front(), b);
                    add(x_.values.back(), b);
                }
                extent_.lower.head<2>() << xMin, yMin;
                extent_.upper.head<2>() << xMax, yMax;
            }
            else
            {
                extent_.lower.head<2>() << x_.values.front(), y_.values.front();
                extent_.upper.head<2>() << x_.values.back(), y_.values.back();
            }
            // The table serves the fast lookup when its error is a small part of the guard on the finest cell.
            geographic_ = dynamic_cast<const GeographicMapping *>(mapping_.get());
            for (const Axis *axis : {&x_, &y_})
                for (std::size_t i = 1; i < axis->size(); ++i)
                    if (axis->values[i] - axis->values[i - 1] <
                        100.0 * GeographicMapping::tabulatedError() / gridLineGuard)
                        geographic_ = nullptr;

            extent_.lower.z() = std::min(0.0, depths_.front());
            extent_.upper.z() = depths_.back();
            if (beyond_ == BeyondWindow::Error)
            {
                extent_.timeBegin = times_.front();
                extent_.timeEnd = times_.back();
            }
        }

        GriddedFlow::GriddedFlow(const GriddedFlow &flow, Lookup lookup) : GriddedFlow(flow)
        {
            lookup_ = lookup;
        }

        void GriddedFlow::setSteps(Cell &c) const
        {
            c.step[0] = nx_ > 1 ? 1 : 0;
            c.step[1] = ny_ > 1 ? nx_ : 0;
            c.step[2] = nz_ > 1 ? nx_ * ny_ : 0;
        }

        GriddedFlow::Cell GriddedFlow::cellAt(double a, double b, double z) const
        {
            Cell c;
            std::size_t ix, iy, iz;
            c.inside = x_.locate(a, ix, c.f[0]) & y_.locate(b, iy, c.f[1]);
            z_.locate(z, iz, c.f[2]);
            c.base = (iz * ny_ + iy) * nx_ + ix;
            setSteps(c);
            return c;
        }

        GriddedFlow::Cell GriddedFlow::referenceCell(const Eigen::Vector3d &p) const
        {
            if (!mapping_)
                return cellAt(p.x(), p.y(), p.z());
            const Eigen::Vector2d g = mapping_->toGrid(p.x(), p.y());
            return cellAt(g.x(), g.y(), p.z());
        }

        inline bool GriddedFlow::fastHorizontal(const Eigen::Vector3d &p, std::size_t &ix, double &fx, std::size_t &iy,
                                                double &fy) const
        {
            Eigen::Vector2d g(p.x(), p.y());
            if (geographic_)
                g = geographic_->toGridTabulated(p.x(), p.y());
            else if (mapping_)
                g = mapping_->toGrid(p.x(), p.y());
            return settleInsideCell(x_.indexFast(g.x()), x_.last, ix, fx) &&
                   settleInsideCell(y_.indexFast(g.y()), y_.last, iy, fy);
        }

        GriddedFlow::Cell GriddedFlow::fastCell(const Eigen::Vector3d &p) const
        {
            Cell c;
            std::size_t ix, iy, iz;
            if (!fastHorizontal(p, ix, c.f[0], iy, c.f[1]))
                return referenceCell(p);
            c.inside = true;
            settleInline(z_.indexFast(p.z()), nz_, z_.last, iz, c.f[2]);
            c.base = (iz * ny_ + iy) * nx_ + ix;
            setSteps(c);
            return c;
        }

        inline GriddedFlow::Stencil GriddedFlow::stencil(const Cell &cell)
        {
            Stencil s;
            s.base = cell.base;
            std::copy(cell.step, cell.step + 3, s.step);
            const double wx[2] = {1.0 - cell.f[0], cell.f[0]}, wy[2] = {1.0 - cell.f[1], cell.f[1]},
                         wz[2] = {1.0 - cell.f[2], cell.f[2]};
            for (int c = 0; c < 8; ++c)
                s.weight[c] = wx[c & 1] * wy[(c >> 1) & 1] * wz[(c >> 2) & 1];
            return s;
        }

        bool GriddedFlow::landWeights(Stencil &s) const
        {
            bool touched = false;
            double sum = 0.0;
            for (int c = 0; c < 8; ++c)
            {
                if (s.weight[c] == 0.0)
                    continue;
                const std::size_t node =
                    s.base + (c & 1) * s.step[0] + ((c >> 1) & 1) * s.step[1] + ((c >> 2) & 1) * s.step[2];
                if (land_[node])
                {
                    s.weight[c] = 0.0;
                    touched = true;
                }
                sum += s.weight[c];
            }
            if (touched)
                for (double &w : s.weight)
                    w = sum > 0.0 ? w / sum : 0.0;
            return touched;
        }

        void GriddedFlow::checkQuery(const Eigen::Vector3d &p, double t, bool inWindow) const
        {
            if (!p.allFinite() || !std::isfinite(t))
                throw OutOfDomainError(name_ + ": non-finite query (" + formatSignificant(p.x(), 10) + ", " +
                                       formatSignificant(p.y(), 10) + ", " + formatSignificant(p.z(), 10) + ") at t " +
                                       formatSignificant(t, 10));
            if (!inWindow && beyond_ == BeyondWindow::Error)
                throw OutOfDomainError(
                    name_ + ": time " + formatSignificant(t, 10) + " s (" + formatSignificant(t / 86400.0, 10) +
                    " d) from departure is outside the forecast window [" + formatSignificant(times_.front(), 10) +
                    ", " + formatSignificant(times_.back(), 10) + "] s ([" +
                    formatSignificant(times_.front() / 86400.0, 10) + ", " +
                    formatSignificant(times_.back() / 86400.0, 10) + "] d)");
        }

        Eigen::Vector3d GriddedFlow::interpolate(const Stencil &s, std::size_t it, double ft) const
        {
            std::size_t offset[8];
            for (int c = 0; c < 8; ++c)
                offset[c] = s.base + (c & 1) * s.step[0] + ((c >> 1) & 1) * s.step[1] + ((c >> 2) & 1) * s.step[2];
            // Land nodes hold zeros and carry zero weight, so the sum needs no branches.
            double acc[3] = {0.0, 0.0, 0.0};
            const double wt[2] = {1.0 - ft, ft};
            const int slices = (t_.size() > 1 && ft != 0.0) ? 2 : 1;
            for (int k = 0; k < slices; ++k)
            {
                const float *slice = data_.data() + 3 * (it + static_cast<std::size_t>(k)) * spatial_;
                for (int c = 0; c < 8; ++c)
                {
                    const double w = wt[k] * s.weight[c];
                    const float *node = slice + 3 * offset[c];
                    acc[0] += w * node[0];
                    acc[1] += w * node[1];
                    acc[2] += w * node[2];
                }
            }
            return {acc[0], acc[1], acc[2]};
        }

        Eigen::Vector3d GriddedFlow::velocity(const Eigen::Vector3d &p, double t) const
        {
            std::size_t it;
            double ft;
            if (lookup_ == Lookup::Reference)
            {
                checkQuery(p, t, std::isfinite(t) && t_.locate(t, it, ft));
                return interpolateCell(referenceCell(p), it, ft);
            }
            if (!p.allFinite() || !std::isfinite(t))
                checkQuery(p, t, false);
            const double st = t_.indexFast(t);
            const bool inWindow = st >= -snap && st <= t_.last + snap;
            if (!inWindow)
                checkQuery(p, t, false);
            settleInline(st, t_.size(), t_.last, it, ft);
            std::size_t ix, iy, iz;
            double fx, fy, fz;
            if (!fastHorizontal(p, ix, fx, iy, fy))
                return interpolateCell(referenceCell(p), it, ft);
            settleInline(z_.indexFast(p.z()), nz_, z_.last, iz, fz);
            const std::size_t base = (iz * ny_ + iy) * nx_ + ix;
            if (cellLand_[base])
            {
                Cell c{base, {}, {fx, fy, fz}, true};
                setSteps(c);
                return interpolateCell(c, it, ft);
            }
            const RowSum rows{data_.data() + 3 * (it * spatial_ + base),
                              nx_ > 1 ? std::size_t{3} : 0,
                              ny_ > 1 ? 3 * nx_ : 0,
                              nz_ > 1 ? 3 * nx_ * ny_ : 0,
                              (t_.size() > 1 && ft != 0.0) ? 3 * spatial_ : 0,
                              {1.0 - ft, ft},
                              {1.0 - fz, fz},
                              {1.0 - fy, fy},
                              fx};
            return rows.sum(maxVerticalSpeed_ > 0.0);
        }

        Eigen::Vector3d GriddedFlow::interpolateCell(const Cell &cell, std::size_t it, double ft) const
        {
            Stencil s = stencil(cell);
            if (cellLand_[s.base])
                landWeights(s);
            return interpolate(s, it, ft);
        }

        template <typename Measure>
        double GriddedFlow::maxOverBox(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                       Measure measure) const
        {
            if (!lower.allFinite() || !upper.allFinite() || (upper.array() < lower.array()).any())
                return measure(maxSpeed_, maxVerticalSpeed_);
            // The box's extremes in grid coordinates lie on its outline, which a mapping bends: sample the outline
            // and widen by one node on every side, so that every stencil of a point in the box is covered.
            double aLo = lower.x(), aHi = upper.x(), bLo = lower.y(), bHi = upper.y();
            if (mapping_)
            {
                constexpr int samples = 32;
                aLo = bLo = std::numeric_limits<double>::infinity();
                aHi = bHi = -std::numeric_limits<double>::infinity();
                for (int k = 0; k <= samples; ++k)
                {
                    const double f = k / static_cast<double>(samples);
                    const double x = lower.x() + f * (upper.x() - lower.x());
                    const double y = lower.y() + f * (upper.y() - lower.y());
                    for (const Eigen::Vector2d &q : {mapping_->toGrid(x, lower.y()), mapping_->toGrid(x, upper.y()),
                                                     mapping_->toGrid(lower.x(), y), mapping_->toGrid(upper.x(), y)})
                    {
                        aLo = std::min(aLo, q.x());
                        aHi = std::max(aHi, q.x());
                        bLo = std::min(bLo, q.y());
                        bHi = std::max(bHi, q.y());
                    }
                }
            }
            auto range = [](const Axis &axis, double lo, double hi)
            {
                std::size_t i0, i1;
                double f;
                axis.locate(lo, i0, f);
                axis.locate(hi, i1, f);
                return std::pair<std::size_t, std::size_t>{i0 > 0 ? i0 - 1 : 0, std::min(i1 + 2, axis.size() - 1)};
            };
            const auto [x0, x1] = range(x_, aLo, aHi);
            const auto [y0, y1] = range(y_, bLo, bHi);
            const auto [z0, z1] = range(z_, lower.z(), upper.z());
            double best = 0.0;
            for (std::size_t iz = z0; iz <= z1; ++iz)
                for (std::size_t iy = y0; iy <= y1; ++iy)
                    for (std::size_t ix = x0; ix <= x1; ++ix)
                    {
                        const std::size_t node = (iz * ny_ + iy) * nx_ + ix;
                        if (land_[node])
                            continue;
                        for (std::size_t it = 0; it < times_.size(); ++it)
                        {
                            const float *v = data_.data() + 3 * (it * spatial_ + node);
                            best = std::max(best, measure(Eigen::Vector3d(v[0], v[1], v[2]).norm(),
                                                          static_cast<double>(std::abs(v[2]))));
                        }
                    }
            // As maxSpeed(): a float ulp above, so that interpolation in double never exceeds it.
            return best * (1.0 + 1e-6);
        }

        double GriddedFlow::maxSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const
        {
            return maxOverBox(lower, upper, [](double speed, double /*vertical*/) { return speed; });
        }

        double GriddedFlow::maxVerticalSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const
        {
            return maxOverBox(lower, upper, [](double /*speed*/, double vertical) { return vertical; });
        }

        bool GriddedFlow::isLandAt(const Cell &cell) const
        {
            if (!cell.inside)
                return true;
            if (!cellLand_[cell.base])
                return false;
            Stencil s = stencil(cell);
            return landWeights(s);
        }

        bool GriddedFlow::isLand(const Eigen::Vector3d &p) const
        {
            if (!p.allFinite())
                return true;
            return isLandAt(lookup_ == Lookup::Fast ? fastCell(p) : referenceCell(p));
        }

        Eigen::Vector3d GriddedFlow::nodeVelocity(std::size_t it, std::size_t iz, std::size_t iy, std::size_t ix) const
        {
            const float *node = data_.data() + 3 * (it * spatial_ + (iz * ny_ + iy) * nx_ + ix);
            return {node[0], node[1], node[2]};
        }

        bool GriddedFlow::nodeIsLand(std::size_t iz, std::size_t iy, std::size_t ix) const
        {
            return land_[(iz * ny_ + iy) * nx_ + ix] != 0;
        }

        Eigen::Vector3d GriddedFlow::nodePosition(std::size_t iz, std::size_t iy, std::size_t ix) const
        {
            Eigen::Vector2d q(x_.values[ix], y_.values[iy]);
            if (mapping_)
                q = mapping_->toLocal(q.x(), q.y());
            return {q.x(), q.y(), depths_[iz]};
        }
    }  // namespace glider
}  // namespace ompl
