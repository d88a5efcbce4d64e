#ifndef OMPL_GLIDER_ENV_ENVIRONMENT_
#define OMPL_GLIDER_ENV_ENVIRONMENT_

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl
{
    namespace glider
    {
        /** \brief A seabed as depth (m, positive down) over (x, y). */
        /** \brief The seabed's shape. */
        enum class SeabedType
        {
            /** \brief Bottomless. */
            None,
            /** \brief One depth everywhere. */
            Flat,
            /** \brief Cosine dunes across x (thesis 4.4.2). */
            Dunes,
            /** \brief Depths on a rectilinear grid (from a scenario or a bathymetry file). */
            Grid
        };

        /** \brief The seabed type's name in scenarios and result.json: "none", "flat", "dunes" or "grid". */
        const char *seabedTypeName(SeabedType type);

        struct SeabedSpec
        {
            /** \brief The shape, which says which of the fields below hold it. */
            SeabedType type{SeabedType::None};
            /** \brief Flat depth, or the mean depth of the dunes (m). The dunes follow
                depth(x) = depth + amplitude * cos(2 pi count (x - x_lo) / (x_hi - x_lo)) over the bounds' x extent:
                troughs (depth + amplitude) at both x bounds, crests (depth - amplitude) at x_lo + (k + 1/2) L / count.
             */
            double depth{0.0};
            /** \brief Dune amplitude (m); crests reach depth - amplitude. */
            double amplitude{0.0};
            /** \brief Number of dunes (crests) across the x extent of the bounds. */
            double count{0.0};
            /** \brief Grid x coordinates (m), ascending, for SeabedType::Grid. */
            std::vector<double> gridX;
            /** \brief Grid y coordinates (m), ascending, for SeabedType::Grid. */
            std::vector<double> gridY;
            /** \brief Row-major depth values [iy * nx + ix] (m, positive down; <= 0 means land). Between nodes the
                depth is linear on each cell's two triangles (split along the (ix, iy)-(ix+1, iy+1) diagonal), exactly
                the surface FCL sees; beyond the grid it is clamped to the edge nodes. */
            std::vector<double> gridDepth;
        };

        /** \brief An island: a vertical prism over an ellipse or a polygon, from the surface to the seabed. */
        struct IslandSpec
        {
            /** \brief Ellipse centre (x, y) (m); unused for a polygon. */
            Eigen::Vector2d center{Eigen::Vector2d::Zero()};
            /** \brief Ellipse semi-axes (m); zero for a polygon. */
            Eigen::Vector2d semiAxes{Eigen::Vector2d::Zero()};
            /** \brief Ellipse rotation (rad, from +x towards +y). */
            double rotation{0.0};
            /** \brief Polygon vertices (x, y) (m) of a simple polygon (convex or not; stored counter-clockwise);
                empty for an ellipse. */
            std::vector<Eigen::Vector2d> polygon;
        };

        /** \brief A restricted zone: a vertical cylinder the vehicle must not enter. */
        struct ZoneSpec
        {
            /** \brief Centre (x, y) (m). */
            Eigen::Vector2d center{Eigen::Vector2d::Zero()};
            /** \brief Radius (m). */
            double radius{0.0};
        };

        /** \brief The planning domain: bounds, seabed, islands, restricted zones and an optional land mask.
            Collision and clearance go through FCL: every obstacle is its boundary surface as a BVH triangle mesh
            (the seabed as a height field, islands and zones as vertical walls). Point tests are exact; for a
            path, curved boundaries (ellipses, circles, dunes) are meshed conservatively, at most 1 mm outside the
            true curve. Plain C++; thread-safe for concurrent const queries. */
        class Environment
        {
        public:
            /** \brief Build over bounds [lower, upper] (m); an axis with lower == upper is degenerate (fixed). */
            Environment(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper);
            ~Environment();

            /** \brief Lower bounds (x, y, z) (m). */
            const Eigen::Vector3d &lower() const { return lower_; }
            /** \brief Upper bounds (x, y, z) (m). */
            const Eigen::Vector3d &upper() const { return upper_; }
            /** \brief True if axis (0 x, 1 y, 2 z) has zero extent. */
            bool isDegenerate(int axis) const { return lower_[axis] == upper_[axis]; }

            /** \brief A copy over other bounds: the same seabed, islands, zones, clearance and land mask. */
            std::shared_ptr<Environment> withBounds(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const;

            /** \brief Set the seabed (replaces any previous one). */
            void setSeabed(const SeabedSpec &seabed);
            /** \brief Add an island. */
            void addIsland(const IslandSpec &island);
            /** \brief Add a restricted zone. */
            void addZone(const ZoneSpec &zone);
            /** \brief Required clearance above the seabed (m), default 0 (the scenario sets 10 m for real bathymetry).
             */
            void setSeabedClearance(double clearance) { seabedClearance_ = clearance; }
            /** \brief Required clearance above the seabed (m). */
            double seabedClearance() const { return seabedClearance_; }
            /** \brief A predicate that is true where there is land (e.g. the flow's fill mask). */
            void setLandMask(std::function<bool(const Eigen::Vector3d &)> isLand) { landMask_ = std::move(isLand); }
            /** \brief Spacing (m) at which isPathValid() samples the land mask along a segment (default 100 m); the
                mask is a predicate, not a geometry, so a segment is checked at this resolution. */
            void setLandMaskSpacing(double spacing);
            /** \brief See setLandMaskSpacing(). */
            double landMaskSpacing() const { return landMaskSpacing_; }
            /** \brief True if a land mask is set. */
            bool hasLandMask() const { return static_cast<bool>(landMask_); }

            /** \brief The seabed spec. */
            const SeabedSpec &seabed() const { return seabed_; }
            /** \brief The islands. */
            const std::vector<IslandSpec> &islands() const { return islands_; }
            /** \brief The zones. */
            const std::vector<ZoneSpec> &zones() const { return zones_; }

            /** \brief Seabed depth (m, positive down) at (x, y); +infinity where bottomless. */
            double seabedDepth(double x, double y) const;
            /** \brief True if p is inside the bounds (with a small tolerance). */
            bool inBounds(const Eigen::Vector3d &p) const;
            /** \brief True if p is in bounds, in water, above the seabed with clearance, outside islands and zones. */
            bool isValid(const Eigen::Vector3d &p) const;
            /** \brief True if the polyline (consecutive segments) stays valid throughout, checked as swept segments
                through FCL, not only at its vertices. */
            bool isPathValid(const std::vector<Eigen::Vector3d> &polyline) const;
            /** \brief Distance (m) from p to the nearest obstacle (seabed with clearance, island, zone); negative
                inside one; +infinity when there is none. */
            double clearance(const Eigen::Vector3d &p) const;
            /** \brief A one-line reason why p is invalid ("outside bounds", "inside island 0", ...), or "" if valid. */
            std::string whyInvalid(const Eigen::Vector3d &p) const;

        private:
            /** True if (x, y) lies strictly inside island \a index (exact ellipse or polygon). */
            bool insideIsland(std::size_t index, const Eigen::Vector2d &p) const;

            struct Impl;
            Eigen::Vector3d lower_;
            Eigen::Vector3d upper_;
            SeabedSpec seabed_;
            std::vector<IslandSpec> islands_;
            std::vector<ZoneSpec> zones_;
            double seabedClearance_{0.0};
            std::function<bool(const Eigen::Vector3d &)> landMask_;
            double landMaskSpacing_{100.0};
            std::unique_ptr<Impl> impl_;
        };

        /** \brief Shared pointer to a const environment. */
        using EnvironmentPtr = std::shared_ptr<const Environment>;
    }  // namespace glider
}  // namespace ompl

#endif
