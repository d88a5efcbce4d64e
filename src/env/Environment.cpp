// Every obstacle is the boundary surface of its region as an FCL BVH triangle mesh: the seabed (raised by nothing;
// the clearance shifts the query instead, so changing it needs no rebuild), and the vertical walls of each island and
// zone. A polyline is valid when its vertices pass the exact point test and none of its segments crosses a surface:
// with both ends outside a region, a segment can only enter it through its boundary. Segments go to FCL as sliver
// triangles (exact triangle-triangle tests); point clearance is the exact sphere-triangle distance, signed by the
// point test.
#include "ompl_glider/env/Environment.hpp"

#include <fcl/fcl.h>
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
            using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
            using MeshPtr = std::shared_ptr<Mesh>;

            /** Width of the sliver triangle that stands for a segment (m). */
            constexpr double segmentWidth = 1e-6;
            /** Largest gap between a curved boundary (ellipse, circle, dune) and its conservative mesh (m). */
            constexpr double curveTolerance = 1e-3;
            constexpr int minCurveVertices = 16;
            constexpr int maxCurveVertices = 8192;
            constexpr int maxDuneSteps = 200000;
            constexpr double twoPi = 6.283185307179586;

            MeshPtr buildMesh(const std::vector<fcl::Vector3d> &vertices, const std::vector<fcl::Triangle> &triangles)
            {
                auto mesh = std::make_shared<Mesh>();
                mesh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
                mesh->addSubModel(vertices, triangles);
                mesh->endModel();
                mesh->computeLocalAABB();
                return mesh;
            }

            /** Triangulated height field z = depth(x, y) over the node coordinates xs, ys (row-major, y outer). Each
                cell is split along its (i, j)-(i+1, j+1) diagonal, as gridCellDepth() interpolates. */
            MeshPtr heightFieldMesh(const std::vector<double> &xs, const std::vector<double> &ys,
                                    const std::function<double(double, double)> &depth)
            {
                const std::size_t nx = xs.size(), ny = ys.size();
                std::vector<fcl::Vector3d> vertices;
                vertices.reserve(nx * ny);
                for (double y : ys)
                    for (double x : xs)
                        vertices.emplace_back(x, y, depth(x, y));
                std::vector<fcl::Triangle> triangles;
                triangles.reserve(2 * (nx - 1) * (ny - 1));
                for (std::size_t j = 0; j + 1 < ny; ++j)
                    for (std::size_t i = 0; i + 1 < nx; ++i)
                    {
                        const std::size_t v00 = j * nx + i, v10 = v00 + 1, v01 = v00 + nx, v11 = v01 + 1;
                        triangles.emplace_back(v00, v10, v11);
                        triangles.emplace_back(v00, v11, v01);
                    }
                return buildMesh(vertices, triangles);
            }

            /** The side walls of a vertical prism over a polygon, between depths zTop and zBottom. No caps: queries
                stay inside the bounds, which the walls overhang. */
            MeshPtr prismWalls(const std::vector<Eigen::Vector2d> &polygon, double zTop, double zBottom)
            {
                const std::size_t n = polygon.size();
                std::vector<fcl::Vector3d> vertices;
                vertices.reserve(2 * n);
                for (const auto &v : polygon)
                {
                    vertices.emplace_back(v.x(), v.y(), zTop);
                    vertices.emplace_back(v.x(), v.y(), zBottom);
                }
                std::vector<fcl::Triangle> triangles;
                triangles.reserve(2 * n);
                for (std::size_t k = 0; k < n; ++k)
                {
                    const std::size_t a = 2 * k, b = 2 * ((k + 1) % n);
                    triangles.emplace_back(a, a + 1, b);
                    triangles.emplace_back(b, a + 1, b + 1);
                }
                return buildMesh(vertices, triangles);
            }

            /** A polygon that contains the ellipse and lies within curveTolerance of it: the circumscribed regular
                polygon of the unit circle, mapped affinely (affine maps keep tangency). */
            std::vector<Eigen::Vector2d> circumscribedEllipse(const Eigen::Vector2d &center,
                                                              const Eigen::Vector2d &semiAxes, double rotation)
            {
                const double aMax = semiAxes.maxCoeff();
                // a * (1 / cos(pi / N) - 1) <= tolerance
                const double needed = M_PI / std::acos(1.0 / (1.0 + curveTolerance / aMax));
                const int n = std::clamp(static_cast<int>(std::ceil(needed)), minCurveVertices, maxCurveVertices);
                const double scale = 1.0 / std::cos(M_PI / n);
                const double c = std::cos(rotation), s = std::sin(rotation);
                std::vector<Eigen::Vector2d> polygon;
                polygon.reserve(n);
                for (int k = 0; k < n; ++k)
                {
                    const double theta = twoPi * k / n;
                    const double u = semiAxes.x() * scale * std::cos(theta), v = semiAxes.y() * scale * std::sin(theta);
                    polygon.emplace_back(center.x() + c * u - s * v, center.y() + s * u + c * v);
                }
                return polygon;
            }

            bool insideEllipse(const Eigen::Vector2d &p, const Eigen::Vector2d &center, const Eigen::Vector2d &semiAxes,
                               double rotation)
            {
                const Eigen::Vector2d d = p - center;
                const double c = std::cos(rotation), s = std::sin(rotation);
                const double u = (c * d.x() + s * d.y()) / semiAxes.x(), v = (-s * d.x() + c * d.y()) / semiAxes.y();
                return u * u + v * v < 1.0;
            }

            /** Crossing-number test; points on an edge may go either way. */
            bool insidePolygon(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &polygon)
            {
                bool inside = false;
                for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
                {
                    const Eigen::Vector2d &a = polygon[i], &b = polygon[j];
                    if ((a.y() > p.y()) != (b.y() > p.y()) &&
                        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
                        inside = !inside;
                }
                return inside;
            }

            double cross(const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
            {
                return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
            }

            bool segmentsCross(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                               const Eigen::Vector2d &d)
            {
                const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
                return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
            }

            /** Index i and fraction s of v in ascending nodes g, clamped to the end nodes; i1 is i + 1, or i for a
                single node. */
            void locate(const std::vector<double> &g, double v, std::size_t &i, std::size_t &i1, double &s)
            {
                if (g.size() == 1 || v <= g.front())
                {
                    i = i1 = 0;
                    s = 0.0;
                    return;
                }
                if (v >= g.back())
                {
                    i = i1 = g.size() - 1;
                    s = 0.0;
                    return;
                }
                i = static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), v) - g.begin()) - 1;
                i1 = i + 1;
                s = (v - g[i]) / (g[i1] - g[i]);
            }

            /** Coordinates of the mesh nodes along one axis: the grid nodes that cover [lo, hi] plus lo and hi
                themselves where the grid stops short (the depth is clamped there, so the triangulation stays exact). */
            std::vector<double> meshAxis(const std::vector<double> &g, double lo, double hi)
            {
                std::vector<double> axis;
                if (lo < g.front())
                    axis.push_back(lo);
                const auto first = std::upper_bound(g.begin(), g.end(), lo);
                const auto begin = first == g.begin() ? first : first - 1;
                const auto last = std::lower_bound(g.begin(), g.end(), hi);
                const auto end = last == g.end() ? last : last + 1;
                axis.insert(axis.end(), begin, end);
                if (hi > g.back())
                    axis.push_back(hi);
                if (axis.size() == 1)
                    axis.push_back(axis.front() + 1.0);
                return axis;
            }

            void checkFinite(double v, const char *what)
            {
                if (!std::isfinite(v))
                    throw InputError(std::string(what) + " is not finite");
            }

            /** Depth of a seabed spec at (x, y) over bounds [lower, upper]; +infinity for "none". */
            double depthOf(const SeabedSpec &seabed, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                           double x, double y)
            {
                if (seabed.type == SeabedType::Flat)
                    return seabed.depth;
                if (seabed.type == SeabedType::Dunes)
                    return seabed.depth + seabed.amplitude * std::cos(twoPi * seabed.count * (x - lower.x()) /
                                                                      (upper.x() - lower.x()));
                if (seabed.type == SeabedType::Grid)
                {
                    std::size_t i, i1, j, j1;
                    double s, t;
                    locate(seabed.gridX, x, i, i1, s);
                    locate(seabed.gridY, y, j, j1, t);
                    const std::size_t nx = seabed.gridX.size();
                    const auto &d = seabed.gridDepth;
                    const double f00 = d[j * nx + i], f10 = d[j * nx + i1], f01 = d[j1 * nx + i], f11 = d[j1 * nx + i1];
                    return s >= t ? f00 + s * (f10 - f00) + t * (f11 - f10) : f00 + t * (f01 - f00) + s * (f11 - f01);
                }
                return std::numeric_limits<double>::infinity();
            }

            /** A sliver triangle along a -> b (shifted down by zShift) as a one-triangle BVH. */
            Mesh segmentMesh(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double zShift)
            {
                const fcl::Vector3d pa(a.x(), a.y(), a.z() + zShift), pb(b.x(), b.y(), b.z() + zShift);
                const fcl::Vector3d d = pb - pa;
                fcl::Vector3d side = d.cross(fcl::Vector3d::UnitZ());
                if (side.norm() <= 1e-12 * d.norm())
                    side = fcl::Vector3d::UnitX();
                const fcl::Vector3d pc = pa + segmentWidth * side.normalized();
                Mesh mesh;
                mesh.beginModel(1, 3);
                mesh.addTriangle(pa, pb, pc);
                mesh.endModel();
                return mesh;
            }
        }  // namespace

        const char *seabedTypeName(SeabedType type)
        {
            switch (type)
            {
                case SeabedType::Flat:
                    return "flat";
                case SeabedType::Dunes:
                    return "dunes";
                case SeabedType::Grid:
                    return "grid";
                case SeabedType::None:
                    break;
            }
            return "none";
        }

        struct Environment::Impl
        {
            /** Seabed surface (raw depth, no clearance), or null. */
            MeshPtr seabed;
            /** Wall meshes of the islands and zones, parallel to islands_ and zones_. */
            std::vector<MeshPtr> islands;
            std::vector<MeshPtr> zones;
            /** Margin by which meshes overhang the bounds (m). */
            double pad{1.0};
        };

        Environment::Environment(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper)
            : lower_(lower), upper_(upper), impl_(std::make_unique<Impl>())
        {
            static const char *names[] = {"x", "y", "z"};
            for (int a = 0; a < 3; ++a)
            {
                if (!std::isfinite(lower[a]) || !std::isfinite(upper[a]))
                    throw InputError(std::string("bounds ") + names[a] + " are not finite");
                if (lower[a] > upper[a])
                    throw InputError(std::string("bounds ") + names[a] + " are inverted: [" +
                                     formatSignificant(lower[a], 6) + ", " + formatSignificant(upper[a], 6) + "]");
            }
            if (lower.z() < 0.0)
                throw InputError("bounds z starts above the sea surface: " + formatSignificant(lower.z(), 6) +
                                 " m < 0");
            impl_->pad = std::max(1.0, 1e-3 * (upper - lower).maxCoeff());
        }

        Environment::~Environment() = default;

        std::shared_ptr<Environment> Environment::withBounds(const Eigen::Vector3d &lower,
                                                             const Eigen::Vector3d &upper) const
        {
            auto copy = std::make_shared<Environment>(lower, upper);
            copy->setSeabed(seabed_);
            for (const IslandSpec &island : islands_)
                copy->addIsland(island);
            for (const ZoneSpec &zone : zones_)
                copy->addZone(zone);
            copy->setSeabedClearance(seabedClearance_);
            copy->landMask_ = landMask_;
            copy->landMaskSpacing_ = landMaskSpacing_;
            return copy;
        }

        void Environment::setSeabed(const SeabedSpec &seabed)
        {
            const double pad = impl_->pad;
            const double xLo = lower_.x() - pad, xHi = upper_.x() + pad;
            const std::vector<double> ys{lower_.y() - pad, upper_.y() + pad};
            MeshPtr mesh;
            if (seabed.type == SeabedType::Flat)
            {
                checkFinite(seabed.depth, "seabed depth");
                if (seabed.depth <= 0.0)
                    throw InputError("seabed depth must be positive (m below the surface), got " +
                                     formatSignificant(seabed.depth, 6));
                mesh = heightFieldMesh({xLo, xHi}, ys, [&](double, double) { return seabed.depth; });
            }
            else if (seabed.type == SeabedType::Dunes)
            {
                checkFinite(seabed.depth, "seabed depth");
                checkFinite(seabed.amplitude, "seabed amplitude");
                checkFinite(seabed.count, "seabed count");
                if (seabed.depth <= 0.0)
                    throw InputError("seabed depth must be positive (m below the surface), got " +
                                     formatSignificant(seabed.depth, 6));
                if (seabed.amplitude < 0.0)
                    throw InputError("seabed amplitude must not be negative, got " +
                                     formatSignificant(seabed.amplitude, 6));
                if (seabed.count <= 0.0)
                    throw InputError("seabed count (dunes across x) must be positive, got " +
                                     formatSignificant(seabed.count, 6));
                if (isDegenerate(0))
                    throw InputError("dunes need an x extent, but bounds x is a single value");
                // Chord error of a*cos(k x) over a step h is at most a k^2 h^2 / 8.
                const double k = twoPi * seabed.count / (upper_.x() - lower_.x());
                const double curvature = seabed.amplitude * k * k;
                const double span = xHi - xLo;
                int steps = curvature > 0.0
                                ? static_cast<int>(std::ceil(span / std::sqrt(8.0 * curveTolerance / curvature)))
                                : 1;
                steps = std::clamp(steps, 1, maxDuneSteps);
                const double h = span / steps;
                // The mesh sits this much shallower than the cosine so that it never lies below it.
                const double lift = curvature * h * h / 8.0;
                std::vector<double> xs(steps + 1);
                for (int i = 0; i <= steps; ++i)
                    xs[i] = xLo + h * i;
                mesh = heightFieldMesh(
                    xs, ys, [&](double x, double y) { return depthOf(seabed, lower_, upper_, x, y) - lift; });
            }
            else if (seabed.type == SeabedType::Grid)
            {
                const std::size_t nx = seabed.gridX.size(), ny = seabed.gridY.size();
                if (nx == 0 || ny == 0)
                    throw InputError("seabed grid needs at least one x and one y coordinate");
                if (seabed.gridDepth.size() != nx * ny)
                    throw InputError("seabed grid has " + std::to_string(seabed.gridDepth.size()) +
                                     " depth values, expected " + std::to_string(nx) + " x " + std::to_string(ny));
                for (const auto *axis : {&seabed.gridX, &seabed.gridY})
                    for (std::size_t i = 0; i < axis->size(); ++i)
                    {
                        checkFinite((*axis)[i], "seabed grid coordinate");
                        if (i > 0 && (*axis)[i] <= (*axis)[i - 1])
                            throw InputError("seabed grid coordinates must be strictly ascending");
                    }
                for (double d : seabed.gridDepth)
                    checkFinite(d, "seabed grid depth");
                mesh = heightFieldMesh(meshAxis(seabed.gridX, xLo, xHi), meshAxis(seabed.gridY, ys[0], ys[1]),
                                       [&](double x, double y) { return depthOf(seabed, lower_, upper_, x, y); });
            }
            seabed_ = seabed;
            impl_->seabed = mesh;
        }

        void Environment::addIsland(const IslandSpec &island)
        {
            const double zTop = lower_.z() - impl_->pad, zBottom = upper_.z() + impl_->pad;
            IslandSpec stored = island;
            if (island.polygon.empty())
            {
                checkFinite(island.center.x(), "island centre");
                checkFinite(island.center.y(), "island centre");
                checkFinite(island.rotation, "island rotation");
                if (!(island.semiAxes.x() > 0.0 && island.semiAxes.y() > 0.0) || !island.semiAxes.allFinite())
                    throw InputError("island semi-axes must be positive and finite");
                impl_->islands.push_back(
                    prismWalls(circumscribedEllipse(island.center, island.semiAxes, island.rotation), zTop, zBottom));
            }
            else
            {
                std::vector<Eigen::Vector2d> outline = island.polygon;
                if (outline.size() < 3)
                    throw InputError("island polygon needs at least 3 vertices, got " + std::to_string(outline.size()));
                double area = 0.0;
                for (std::size_t i = 0; i < outline.size(); ++i)
                {
                    if (!outline[i].allFinite())
                        throw InputError("island polygon vertex " + std::to_string(i) + " is not finite");
                    const auto &a = outline[i], &b = outline[(i + 1) % outline.size()];
                    area += a.x() * b.y() - b.x() * a.y();
                }
                if (std::abs(area) <= 0.0)
                    throw InputError("island polygon has zero area");
                if (area < 0.0)
                    std::reverse(outline.begin(), outline.end());
                const std::size_t n = outline.size();
                for (std::size_t i = 0; i < n; ++i)
                    for (std::size_t j = i + 2; j < n; ++j)
                        if ((j + 1) % n != i &&
                            segmentsCross(outline[i], outline[(i + 1) % n], outline[j], outline[(j + 1) % n]))
                            throw InputError("island polygon edges " + std::to_string(i) + " and " + std::to_string(j) +
                                             " cross");
                stored.polygon = outline;
                impl_->islands.push_back(prismWalls(outline, zTop, zBottom));
            }
            islands_.push_back(stored);
        }

        void Environment::addZone(const ZoneSpec &zone)
        {
            if (!zone.center.allFinite())
                throw InputError("zone centre is not finite");
            if (!(zone.radius > 0.0) || !std::isfinite(zone.radius))
                throw InputError("zone radius must be positive and finite, got " + formatSignificant(zone.radius, 6));
            impl_->zones.push_back(
                prismWalls(circumscribedEllipse(zone.center, Eigen::Vector2d::Constant(zone.radius), 0.0),
                           lower_.z() - impl_->pad, upper_.z() + impl_->pad));
            zones_.push_back(zone);
        }

        void Environment::setLandMaskSpacing(double spacing)
        {
            if (!(spacing > 0.0) || !std::isfinite(spacing))
                throw InputError("land mask spacing must be positive, got " + formatSignificant(spacing, 6));
            landMaskSpacing_ = spacing;
        }

        double Environment::seabedDepth(double x, double y) const
        {
            return depthOf(seabed_, lower_, upper_, x, y);
        }

        bool Environment::inBounds(const Eigen::Vector3d &p) const
        {
            for (int a = 0; a < 3; ++a)
            {
                const double tol = 1e-6 + 1e-9 * std::max(std::abs(lower_[a]), std::abs(upper_[a]));
                if (!(p[a] >= lower_[a] - tol && p[a] <= upper_[a] + tol))
                    return false;
            }
            return true;
        }

        bool Environment::isValid(const Eigen::Vector3d &p) const
        {
            return whyInvalid(p).empty();
        }

        std::string Environment::whyInvalid(const Eigen::Vector3d &p) const
        {
            if (!p.allFinite())
                return "position is not finite";
            if (!inBounds(p))
            {
                static const char *names[] = {"x", "y", "z"};
                for (int a = 0; a < 3; ++a)
                    if (!(p[a] >= lower_[a] && p[a] <= upper_[a]))
                        return std::string("outside bounds: ") + names[a] + " = " + formatSignificant(p[a], 6) +
                               " m not in [" + formatSignificant(lower_[a], 6) + ", " +
                               formatSignificant(upper_[a], 6) + "]";
            }
            if (landMask_ && landMask_(p))
                return "on land (flow land mask)";
            const double depth = seabedDepth(p.x(), p.y());
            if (p.z() > depth - seabedClearance_)
            {
                if (depth <= 0.0)
                    return "on land (seabed depth " + formatSignificant(depth, 6) + " m)";
                return "too close to the seabed: z = " + formatSignificant(p.z(), 6) + " m, seabed " +
                       formatSignificant(depth, 6) + " m, clearance " + formatSignificant(seabedClearance_, 6) + " m";
            }
            for (std::size_t i = 0; i < islands_.size(); ++i)
                if (insideIsland(i, p.head<2>()))
                    return "inside island " + std::to_string(i);
            for (std::size_t i = 0; i < zones_.size(); ++i)
                if ((p.head<2>() - zones_[i].center).norm() < zones_[i].radius)
                    return "inside zone " + std::to_string(i);
            return "";
        }

        bool Environment::insideIsland(std::size_t index, const Eigen::Vector2d &p) const
        {
            const IslandSpec &island = islands_[index];
            return island.polygon.empty() ? insideEllipse(p, island.center, island.semiAxes, island.rotation)
                                          : insidePolygon(p, island.polygon);
        }

        bool Environment::isPathValid(const std::vector<Eigen::Vector3d> &polyline) const
        {
            if (polyline.empty())
                return false;
            for (const auto &p : polyline)
                if (!isValid(p))
                    return false;
            const fcl::CollisionRequestd request;
            const fcl::Transform3d identity = fcl::Transform3d::Identity();
            for (std::size_t k = 0; k + 1 < polyline.size(); ++k)
            {
                const Eigen::Vector3d &a = polyline[k], &b = polyline[k + 1];
                const double length = (b - a).norm();
                if (length == 0.0)
                    continue;
                if (landMask_)
                {
                    const int samples = static_cast<int>(std::ceil(length / landMaskSpacing_));
                    for (int s = 1; s < samples; ++s)
                        if (landMask_(a + (b - a) * (static_cast<double>(s) / samples)))
                            return false;
                }
                const auto hits = [&](const Mesh &mesh, double zShift)
                {
                    // Most obstacles are far from most segments: a box test spares building the segment's BVH.
                    const fcl::Vector3d shift(0.0, 0.0, zShift);
                    fcl::AABBd box(a + shift, b + shift);
                    box.expand(fcl::Vector3d::Constant(segmentWidth));
                    if (!box.overlap(mesh.aabb_local))
                        return false;
                    const Mesh segment = segmentMesh(a, b, zShift);
                    fcl::CollisionResultd result;
                    return fcl::collide(&segment, identity, &mesh, identity, request, result) > 0;
                };
                if (impl_->seabed && hits(*impl_->seabed, seabedClearance_))
                    return false;
                for (const auto &mesh : impl_->islands)
                    if (hits(*mesh, 0.0))
                        return false;
                for (const auto &mesh : impl_->zones)
                    if (hits(*mesh, 0.0))
                        return false;
            }
            return true;
        }

        double Environment::clearance(const Eigen::Vector3d &p) const
        {
            const fcl::Sphered point(0.0);
            const fcl::Transform3d identity = fcl::Transform3d::Identity();
            const fcl::DistanceRequestd request;
            double best = std::numeric_limits<double>::infinity();
            // The signed distance to one obstacle's surface; \a inside comes from the exact point test.
            const auto consider = [&](const Mesh &mesh, double zShift, bool inside)
            {
                const fcl::Vector3d q(p.x(), p.y(), p.z() + zShift);
                if (!inside)
                {
                    // Outside its box, a surface is at least as far as the box: skip it if that cannot win.
                    const fcl::Vector3d gap =
                        (mesh.aabb_local.min_ - q).cwiseMax(q - mesh.aabb_local.max_).cwiseMax(0.0);
                    if (gap.norm() >= best)
                        return;
                }
                fcl::Transform3d at = identity;
                at.translation() = q;
                fcl::DistanceResultd result;
                const double d = std::max(0.0, fcl::distance(&mesh, identity, &point, at, request, result));
                best = std::min(best, inside ? -d : d);
            };
            for (std::size_t i = 0; i < islands_.size(); ++i)
                consider(*impl_->islands[i], 0.0, insideIsland(i, p.head<2>()));
            for (std::size_t i = 0; i < zones_.size(); ++i)
                consider(*impl_->zones[i], 0.0, (p.head<2>() - zones_[i].center).norm() < zones_[i].radius);
            if (impl_->seabed)
                consider(*impl_->seabed, seabedClearance_, p.z() > seabedDepth(p.x(), p.y()) - seabedClearance_);
            return best;
        }
    }  // namespace glider
}  // namespace ompl
