#ifndef OMPL_GLIDER_FLOW_GRIDDED_FLOW_
#define OMPL_GLIDER_FLOW_GRIDDED_FLOW_

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/flow/GeoFrame.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Maps local (x east, y north) metres to a grid's horizontal coordinates (a along the x axis of
            the grid, b along its y axis), e.g. (lon, lat). Must be thread-safe for concurrent const calls. */
        class HorizontalMapping
        {
        public:
            virtual ~HorizontalMapping() = default;
            /** \brief Local (x, y) (m) to grid coordinates (a, b). */
            virtual Eigen::Vector2d toGrid(double x, double y) const = 0;
            /** \brief Grid coordinates (a, b) to local (x, y) (m). */
            virtual Eigen::Vector2d toLocal(double a, double b) const = 0;
        };

        /** \brief (lon, lat) grid coordinates through a GeoFrame, inverted fast in two ways over the local bounding
            box of a lon/lat rectangle (with a margin): toGrid() refines a bilinear table's guess by one GeoFrame
            Newton step (a few trigonometric functions, no GeographicLib call), exact to double precision;
            toGridTabulated() evaluates a bicubic Hermite table of the exact inverse and its derivatives, with no
            trigonometric function, within tabulatedError() of it. */
        class GeographicMapping : public HorizontalMapping
        {
        public:
            /** \brief Mapping for queries around the rectangle [lonMin, lonMax] x [latMin, latMax] (deg). */
            GeographicMapping(const GeoFrame &frame, double lonMin, double lonMax, double latMin, double latMax);
            /** \brief Local (x, y) (m) to (lon, lat) (deg), exact to double precision. */
            Eigen::Vector2d toGrid(double x, double y) const override;
            /** \brief toGrid() from the Hermite table alone: within tabulatedError() of it inside the table's box,
                toGrid() itself outside. */
            Eigen::Vector2d toGridTabulated(double x, double y) const;
            /** \brief A bound (deg, on lon and on lat) on the error of toGridTabulated() over the rectangle:
                1e-11 deg (1 um; 1e-12 deg measured over the bundled forecasts). */
            static constexpr double tabulatedError() { return 1e-11; }
            /** \brief (lon, lat) (deg) to local (x, y) (m). */
            Eigen::Vector2d toLocal(double lon, double lat) const override { return frame_.toLocal(lon, lat); }
            /** \brief The frame. */
            const GeoFrame &frame() const { return frame_; }

        private:
            /** A cell of the Hermite table: the bicubic's coefficients of u^a v^b at [4 a + b], (lon, lat) each,
                over the cell as the unit square (u, v). */
            using HermiteCell = std::array<Eigen::Vector2d, 16>;

            GeoFrame frame_;
            double x0_, y0_, invStep_;
            int nx_, ny_;
            int newtonSteps_;
            std::vector<Eigen::Vector2d> table_;
            double hermiteInvStep_, hermiteLastX_, hermiteLastY_;
            int hermiteNx_, hermiteNy_;
            std::vector<HermiteCell> hermite_;
        };

        // Inline: the flow's fast lookup runs it on every query, in parallel with its other axes.
        inline Eigen::Vector2d GeographicMapping::toGridTabulated(double x, double y) const
        {
            const double sx = (x - x0_) * hermiteInvStep_, sy = (y - y0_) * hermiteInvStep_;
            if (!(sx >= 0.0 && sx <= hermiteLastX_ && sy >= 0.0 && sy <= hermiteLastY_))
                return toGrid(x, y);
            const int i = std::min(static_cast<int>(sx), hermiteNx_ - 2),
                      j = std::min(static_cast<int>(sy), hermiteNy_ - 2);
            const double u = sx - i, v = sy - j;
            const HermiteCell &c = hermite_[static_cast<std::size_t>(j) * (hermiteNx_ - 1) + i];
            // Estrin's scheme: the same polynomial as Horner's, with half its chain of dependent operations.
            const double v2 = v * v, u2 = u * u;
            Eigen::Vector2d along[4];
            for (int a = 0; a < 4; ++a)
                along[a] = (c[4 * a] + v * c[4 * a + 1]) + v2 * (c[4 * a + 2] + v * c[4 * a + 3]);
            return (along[0] + u * along[1]) + u2 * (along[2] + u * along[3]);
        }

        /** \brief A current on a (time, depth, y, x) grid: trilinear in space, linear in time, with a land/fill
            mask. A query whose interpolation stencil gives non-zero weight to a land node is land (isLand true);
            its velocity is interpolated from the stencil's water nodes only (renormalised weights; zero if none),
            so an integrator can carry on while the validity checker rejects the state. Outside the horizontal
            coverage is land too (no data is no water) and the velocity holds the nearest edge; above the first
            and below the last depth layer the velocity holds that layer. Thread-safe for const queries. */
        class GriddedFlow : public FlowField
        {
        public:
            /** \brief What a time outside [first, last] grid time does. */
            enum class BeyondWindow
            {
                /** \brief Throw OutOfDomainError naming the time and the window. */
                Error,
                /** \brief Hold the nearest field (the thesis's assumption beyond the forecast). */
                Hold
            };

            /** \brief How a query finds its interpolation stencil; both give the same land, edge and window
                decisions and velocities within 1e-9 m/s of each other (tests/test_fast_flow.cpp). */
            enum class Lookup
            {
                /** \brief A GeographicMapping's Hermite table (no trigonometric function; its exact inverse
                    decides within 1e-6 of a cell of a grid line), one fused pass over the 16 space-time nodes. */
                Fast,
                /** \brief The mapping's exact inverse and a per-corner stencil, as before the fast lookup: its
                    oracle, two to four times slower on a lon/lat forecast (docs/bench/flow.md). */
                Reference
            };

            /** \brief The grid as built by a caller. Axes ascend strictly; a single-value axis is constant along
                it. Horizontal axes are local metres, or the mapping's grid coordinates (e.g. lon, lat in deg). */
            struct Grid
            {
                /** \brief Times (s from departure). */
                std::vector<double> times;
                /** \brief Depths (m, positive down). */
                std::vector<double> depths;
                /** \brief y (north) axis: metres, or b coordinates (e.g. latitude) with a mapping. */
                std::vector<double> ys;
                /** \brief x (east) axis: metres, or a coordinates (e.g. longitude) with a mapping. */
                std::vector<double> xs;
                /** \brief East velocity (m/s) at [((it * nz + iz) * ny + iy) * nx + ix]; ignored at land nodes. */
                std::vector<float> u;
                /** \brief North velocity (m/s), same layout. */
                std::vector<float> v;
                /** \brief Up velocity (m/s), same layout; empty means zero. */
                std::vector<float> w;
                /** \brief Land/fill flag per node [(iz * ny + iy) * nx + ix], non-zero = land; empty = all water. */
                std::vector<std::uint8_t> land;
            };

            /** \brief Build from a grid. Throws InputError "NAME: problem" for inconsistent sizes, non-ascending
                axes or non-finite water values. \a name appears in messages (e.g. the file path). */
            explicit GriddedFlow(const Grid &grid, BeyondWindow beyond = BeyondWindow::Error,
                                 std::string name = "gridded flow",
                                 std::shared_ptr<const HorizontalMapping> mapping = nullptr,
                                 std::string typeName = "gridded");

            /** \brief A copy of \a flow that looks its queries up by \a lookup (e.g. the reference, to check or time
                the fast path against). */
            GriddedFlow(const GriddedFlow &flow, Lookup lookup);

            /** \brief Interpolated velocity; see the class comment for land and edges. */
            Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override;
            /** \brief True if there is more than one time. */
            bool isTimeVarying() const override { return times_.size() > 1; }
            /** \brief Largest node speed over water nodes: interpolation is a convex combination of them. */
            double maxSpeed() const override { return maxSpeed_; }
            /** \brief The largest |w| of the water nodes (0 for a forecast without w). */
            double maxVerticalSpeed() const override { return maxVerticalSpeed_; }
            /** \brief Largest node speed over the water nodes of every cell the box touches, at every time. */
            double maxSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override;
            /** \brief Largest node |w| over the same nodes as maxSpeedIn(). */
            double maxVerticalSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override;
            /** \brief Local bounding box of the horizontal coverage; depth from the surface (the first layer is
                held up to it) to the last layer; the data's time window, or unbounded in time when holding. */
            FlowExtent extent() const override { return extent_; }
            /** \brief True on land or fill, or outside the horizontal coverage. */
            bool isLand(const Eigen::Vector3d &p) const override;
            /** \brief "gridded", or the name given (e.g. "netcdf"). */
            std::string typeName() const override { return typeName_; }

            /** \brief The data's time window [first, last] (s), whatever the policy. */
            std::pair<double, double> timeWindow() const { return {times_.front(), times_.back()}; }
            /** \brief How queries are looked up (Fast unless copied with another Lookup). */
            Lookup lookup() const { return lookup_; }
            /** \brief The policy beyond the time window. */
            BeyondWindow beyondWindow() const { return beyond_; }
            /** \brief Grid times (s). */
            const std::vector<double> &times() const { return times_; }
            /** \brief Grid depths (m). */
            const std::vector<double> &depths() const { return depths_; }
            /** \brief Grid y (or b) axis. */
            const std::vector<double> &ys() const { return y_.values; }
            /** \brief Grid x (or a) axis. */
            const std::vector<double> &xs() const { return x_.values; }
            /** \brief Velocity stored at a node. */
            Eigen::Vector3d nodeVelocity(std::size_t it, std::size_t iz, std::size_t iy, std::size_t ix) const;
            /** \brief Whether a node is land. */
            bool nodeIsLand(std::size_t iz, std::size_t iy, std::size_t ix) const;
            /** \brief Local position (x, y, z) of a node (through the mapping if any). */
            Eigen::Vector3d nodePosition(std::size_t iz, std::size_t iy, std::size_t ix) const;
            /** \brief The horizontal mapping (null: axes are local metres). */
            const std::shared_ptr<const HorizontalMapping> &mapping() const { return mapping_; }

        private:
            /** An ascending axis with a constant-time lookup when it is uniform. */
            struct Axis
            {
                std::vector<double> values;
                bool uniform{false};
                double first{0.0}, invStep{0.0};
                double last{0.0};  // size() - 1
                /** For a non-uniform axis, the lower node of every bucket of the finest spacing's width. */
                std::vector<std::uint32_t> buckets;
                double invBucket{0.0}, lastBucket{0.0};
                bool oneStep{false};             // no bucket holds two nodes above its lower one
                std::vector<double> invSpacing;  // 1 / (values[i + 1] - values[i]) for the buckets' lookup
                void setup(const std::vector<double> &v, const std::string &what, const std::string &name);
                /** The continuous index of q (piecewise linear, extended beyond the ends; 0 on a one-value axis). */
                double index(double q) const;
                /** Lower index and fraction in [0, 1] of a continuous index, clamped and snapped onto nodes; returns
                    false if it is outside [0, size - 1]. */
                bool settle(double s, std::size_t &i, double &f) const;
                /** settle(index(q)). */
                bool locate(double q, std::size_t &i, double &f) const { return settle(index(q), i, f); }
                /** index() through the buckets instead of a binary search: the same value within an ulp. */
                double indexFast(double q) const;
                std::size_t size() const { return values.size(); }
            };

            /** The lower corner of a query's cell and its fractions along x, y and z. */
            struct Cell
            {
                std::size_t base;     // spatial index of the lower corner
                std::size_t step[3];  // node offsets along x, y, z (0 on a single-value axis)
                double f[3];          // fractions along x, y, z
                bool inside;          // within the horizontal coverage
            };

            struct Stencil
            {
                std::size_t base;
                std::size_t step[3];
                double weight[8];  // corner weights, corner bits (x, y, z)
            };

            /** The cell of a query through the mapping's exact inverse (Lookup::Reference). */
            Cell referenceCell(const Eigen::Vector3d &p) const;
            /** Lookup::Fast's horizontal lower node and fractions of a query; false near a grid line or outside the
                coverage, where the reference decides. */
            bool fastHorizontal(const Eigen::Vector3d &p, std::size_t &ix, double &fx, std::size_t &iy,
                                double &fy) const;
            /** The cell of a query by Lookup::Fast: the same cell and fractions within rounding. */
            Cell fastCell(const Eigen::Vector3d &p) const;
            /** The cell at grid coordinates (a, b) and depth z. */
            Cell cellAt(double a, double b, double z) const;
            /** The corner's offsets along x, y and z. */
            void setSteps(Cell &cell) const;
            static Stencil stencil(const Cell &cell);
            /** Throws OutOfDomainError for a non-finite query, or a time beyond the window unless holding. */
            void checkQuery(const Eigen::Vector3d &p, double t, bool inWindow) const;
            /** The per-corner interpolation of a stencil between slices it and it + 1. */
            Eigen::Vector3d interpolate(const Stencil &s, std::size_t it, double ft) const;
            /** interpolate() of a cell's stencil, with land corners taken out. */
            Eigen::Vector3d interpolateCell(const Cell &cell, std::size_t it, double ft) const;
            /** isLand() of a query's cell. */
            bool isLandAt(const Cell &cell) const;
            /** Largest of \a measure over the water nodes, at every time, of the cells the box touches. */
            template <typename Measure>
            double maxOverBox(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper, Measure measure) const;
            /** Whether a corner with non-zero weight is land, and the renormalised water weights if so. */
            bool landWeights(Stencil &s) const;

            std::vector<double> times_;
            std::vector<double> depths_;
            Axis t_, z_, y_, x_;
            std::size_t nx_, ny_, nz_, spatial_;
            std::vector<float> data_;             // (u, v, w) per node, interleaved
            std::vector<std::uint8_t> land_;      // per spatial node
            std::vector<std::uint8_t> cellLand_;  // per spatial node as lower corner: any land among its 8 corners
            BeyondWindow beyond_;
            std::string name_;
            std::string typeName_;
            std::shared_ptr<const HorizontalMapping> mapping_;
            const GeographicMapping *geographic_{nullptr};  // mapping_ if it has a Hermite table
            Lookup lookup_{Lookup::Fast};
            double maxSpeed_{0.0};
            double maxVerticalSpeed_{0.0};
            FlowExtent extent_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
