// Environment: point tests, swept-segment tests through FCL and clearance, checked against hand-computed values and
// against an exact oracle for piecewise-linear seabeds written here independently of the library.
#define BOOST_TEST_MODULE Environment
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace
{
    const double pi = 3.14159265358979323846;

    SeabedSpec dunes(double depth, double amplitude, double count)
    {
        SeabedSpec s;
        s.type = SeabedType::Dunes;
        s.depth = depth;
        s.amplitude = amplitude;
        s.count = count;
        return s;
    }

    SeabedSpec flat(double depth)
    {
        SeabedSpec s;
        s.type = SeabedType::Flat;
        s.depth = depth;
        return s;
    }

    IslandSpec ellipse(Vector2d center, Vector2d semiAxes, double rotation = 0.0)
    {
        IslandSpec island;
        island.center = center;
        island.semiAxes = semiAxes;
        island.rotation = rotation;
        return island;
    }

    IslandSpec polygon(std::vector<Vector2d> vertices)
    {
        IslandSpec island;
        island.polygon = std::move(vertices);
        return island;
    }

    /** Triangle interpolation of a grid, written independently: each cell split along its SW-NE diagonal, clamped
        beyond the grid. */
    struct GridOracle
    {
        std::vector<double> xs, ys, depth;

        double at(double x, double y) const
        {
            const auto cell = [](const std::vector<double> &g, double v, std::size_t &i, double &s)
            {
                v = std::clamp(v, g.front(), g.back());
                i = std::min<std::size_t>(g.size() - 2, std::upper_bound(g.begin(), g.end(), v) - g.begin() - 1);
                s = (v - g[i]) / (g[i + 1] - g[i]);
            };
            std::size_t i, j;
            double s, t;
            cell(xs, x, i, s);
            cell(ys, y, j, t);
            const std::size_t nx = xs.size();
            const double a = depth[j * nx + i], b = depth[j * nx + i + 1], c = depth[(j + 1) * nx + i],
                         d = depth[(j + 1) * nx + i + 1];
            // lower-right triangle (a, b, d) or upper-left (a, d, c)
            return s >= t ? a + s * (b - a) + t * (d - b) : a + t * (c - a) + s * (d - c);
        }

        /** Largest z - (depth - clearance) along the segment: the height field is linear between the parameters
            where the segment's shadow crosses a grid line or a diagonal, so its maximum is at one of them. */
        double worstMargin(const Vector3d &a, const Vector3d &b, double clearance) const
        {
            std::vector<double> params{0.0, 1.0};
            const Vector3d d = b - a;
            const auto add = [&](double numerator, double denominator)
            {
                if (denominator != 0.0)
                {
                    const double s = numerator / denominator;
                    if (s > 0.0 && s < 1.0)
                        params.push_back(s);
                }
            };
            for (double x : xs)
                add(x - a.x(), d.x());
            for (double y : ys)
                add(y - a.y(), d.y());
            for (std::size_t i = 0; i + 1 < xs.size(); ++i)
                for (std::size_t j = 0; j + 1 < ys.size(); ++j)
                {
                    // diagonal of cell (i, j): (x - xi)/dx = (y - yj)/dy
                    const double dx = xs[i + 1] - xs[i], dy = ys[j + 1] - ys[j];
                    add((a.y() - ys[j]) / dy - (a.x() - xs[i]) / dx, d.x() / dx - d.y() / dy);
                }
            double worst = -std::numeric_limits<double>::infinity();
            for (double s : params)
            {
                const Vector3d p = a + s * d;
                worst = std::max(worst, p.z() - (at(p.x(), p.y()) - clearance));
            }
            return worst;
        }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(segment_through_ellipse_island_is_invalid)
{
    Environment env(Vector3d(0, -200, 0), Vector3d(1000, 200, 100));
    env.addIsland(ellipse(Vector2d(500, 0), Vector2d(100, 40), pi / 6));
    const Vector3d a(300, 0, 5), b(700, 0, 5);
    BOOST_TEST(env.isValid(a));
    BOOST_TEST(env.isValid(b));
    BOOST_TEST(!env.isValid(Vector3d(500, 0, 5)));
    BOOST_TEST(env.whyInvalid(Vector3d(500, 0, 5)) == "inside island 0");
    BOOST_TEST(!env.isPathValid({a, b}));
    // the same segment split into many vertices, all outside the island, is no better
    BOOST_TEST(!env.isPathValid({a, Vector3d(400, 0, 5), Vector3d(650, 0, 5), b}));
    // passing well clear of the island
    BOOST_TEST(env.isPathValid({Vector3d(300, 150, 5), Vector3d(700, 150, 50)}));
}

BOOST_AUTO_TEST_CASE(segment_grazing_ellipse_is_judged_within_a_millimetre)
{
    Environment env(Vector3d(-500, -500, 0), Vector3d(500, 500, 100));
    env.addIsland(ellipse(Vector2d(0, 0), Vector2d(200, 100)));
    // horizontal lines y = c are tangent to the ellipse at c = 100
    BOOST_TEST(!env.isPathValid({Vector3d(-300, 99.99, 10), Vector3d(300, 99.99, 10)}));
    BOOST_TEST(env.isPathValid({Vector3d(-300, 100.002, 10), Vector3d(300, 100.002, 10)}));
    // vertical lines x = c are tangent at c = 200
    BOOST_TEST(!env.isPathValid({Vector3d(199.99, -300, 10), Vector3d(199.99, 300, 10)}));
    BOOST_TEST(env.isPathValid({Vector3d(200.002, -300, 10), Vector3d(200.002, 300, 10)}));
}

BOOST_AUTO_TEST_CASE(non_convex_polygon_island)
{
    // An L: the notch [50, 100] x [50, 100] is water.
    Environment env(Vector3d(-100, -100, 0), Vector3d(200, 200, 50));
    env.addIsland(polygon({{0, 0}, {100, 0}, {100, 50}, {50, 50}, {50, 100}, {0, 100}}));
    BOOST_TEST(env.isValid(Vector3d(75, 75, 1)));
    BOOST_TEST(!env.isValid(Vector3d(25, 75, 1)));
    // through the notch only
    BOOST_TEST(env.isPathValid({Vector3d(60, 150, 1), Vector3d(90, 60, 1), Vector3d(150, 60, 1)}));
    // through an arm
    BOOST_TEST(!env.isPathValid({Vector3d(-50, 75, 1), Vector3d(75, 75, 1)}));
    BOOST_TEST(!env.isPathValid({Vector3d(75, -50, 1), Vector3d(75, 75, 1)}));
    // clockwise input is accepted and means the same region
    Environment cw(Vector3d(-100, -100, 0), Vector3d(200, 200, 50));
    cw.addIsland(polygon({{0, 100}, {50, 100}, {50, 50}, {100, 50}, {100, 0}, {0, 0}}));
    BOOST_TEST(!cw.isValid(Vector3d(25, 75, 1)));
    BOOST_TEST(cw.isValid(Vector3d(75, 75, 1)));
    BOOST_TEST(!cw.isPathValid({Vector3d(-50, 75, 1), Vector3d(75, 75, 1)}));
}

BOOST_AUTO_TEST_CASE(glide_clipping_a_dune_crest_is_invalid)
{
    // Thesis 4.4.2 style: the xz plane, two dunes of amplitude 125 m; crests at x = 250 and 750, 75 m deep.
    Environment env(Vector3d(0, 0, 0), Vector3d(1000, 0, 400));
    env.setSeabed(dunes(200, 125, 2));
    BOOST_TEST(env.seabedDepth(250, 0) == 75.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(env.seabedDepth(0, 0) == 325.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(env.seabedDepth(500, 0) == 325.0, boost::test_tools::tolerance(1e-12));
    const Vector3d a(200, 0, 90), b(300, 0, 90);  // seabed 98.9 m under both ends
    BOOST_TEST(env.isValid(a));
    BOOST_TEST(env.isValid(b));
    BOOST_TEST(!env.isPathValid({a, b}));
    BOOST_TEST(env.isPathValid({Vector3d(200, 0, 70), Vector3d(300, 0, 70)}));
    // a dive from the surface into the trough past the crest
    BOOST_TEST(!env.isPathValid({Vector3d(150, 0, 5), Vector3d(400, 0, 200)}));
    BOOST_TEST(env.isPathValid({Vector3d(150, 0, 5), Vector3d(400, 0, 70), Vector3d(500, 0, 300)}));
    env.setSeabedClearance(10.0);
    BOOST_TEST(!env.isPathValid({Vector3d(200, 0, 70), Vector3d(300, 0, 70)}));
    BOOST_TEST(env.isPathValid({Vector3d(200, 0, 60), Vector3d(300, 0, 60)}));
    BOOST_TEST(env.whyInvalid(Vector3d(250, 0, 70)).find("too close to the seabed") == 0);
}

BOOST_AUTO_TEST_CASE(dune_sweeps_agree_with_the_exact_cosine)
{
    Environment env(Vector3d(0, 0, 0), Vector3d(1000, 0, 400));
    env.setSeabed(dunes(200, 125, 3));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0, 1000), uz(0, 330);
    int checked = 0, invalid = 0;
    for (int k = 0; k < 2000; ++k)
    {
        const Vector3d a(ux(rng), 0, uz(rng)), b(ux(rng), 0, uz(rng));
        if (!env.isValid(a) || !env.isValid(b))
            continue;
        double worst = -1e300;
        for (int s = 0; s <= 20000; ++s)
        {
            const Vector3d p = a + (b - a) * (s / 20000.0);
            worst = std::max(worst, p.z() - env.seabedDepth(p.x(), p.y()));
        }
        // dense sampling resolves the margin to well below this; the mesh is conservative by at most 1 mm
        if (std::abs(worst) < 0.01)
            continue;
        ++checked;
        invalid += worst > 0;
        BOOST_TEST(env.isPathValid({a, b}) == (worst <= 0), "segment " << k << " margin " << worst);
    }
    BOOST_TEST(checked > 300);
    BOOST_TEST(invalid > 50);
}

BOOST_AUTO_TEST_CASE(grid_seabed_sweeps_agree_with_an_exact_oracle)
{
    GridOracle oracle;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 13; ++i)
        oracle.xs.push_back(i * 100.0 + (i > 0 ? 20 * u(rng) : 0.0));
    for (int j = 0; j < 9; ++j)
        oracle.ys.push_back(j * 150.0 + (j > 0 ? 30 * u(rng) : 0.0));
    for (std::size_t k = 0; k < oracle.xs.size() * oracle.ys.size(); ++k)
        oracle.depth.push_back(80 + 60 * u(rng));
    SeabedSpec grid;
    grid.type = SeabedType::Grid;
    grid.gridX = oracle.xs;
    grid.gridY = oracle.ys;
    grid.gridDepth = oracle.depth;
    // bounds reach beyond the grid on the east and north, where the depth is clamped
    Environment env(Vector3d(0, 0, 0), Vector3d(1400, 1400, 200));
    env.setSeabed(grid);
    env.setSeabedClearance(5.0);
    for (int k = 0; k < 200; ++k)
    {
        const double x = 1400 * u(rng), y = 1400 * u(rng);
        BOOST_TEST(env.seabedDepth(x, y) == oracle.at(x, y), boost::test_tools::tolerance(1e-12));
    }
    int checked = 0, invalid = 0;
    for (int k = 0; k < 3000; ++k)
    {
        // both ends up to 20 m above the clearance surface, so that many segments dip through it
        Vector3d a(1400 * u(rng), 1400 * u(rng), 0), b = a + Vector3d(400 * (u(rng) - 0.5), 400 * (u(rng) - 0.5), 0);
        a.z() = oracle.at(a.x(), a.y()) - 5 - 20 * u(rng);
        b.z() = oracle.at(b.x(), b.y()) - 5 - 20 * u(rng);
        if (!env.inBounds(b) || !env.isValid(a) || !env.isValid(b))
            continue;
        const double worst = oracle.worstMargin(a, b, 5.0);
        if (std::abs(worst) < 1e-4)
            continue;
        ++checked;
        invalid += worst > 0;
        BOOST_TEST(env.isPathValid({a, b}) == (worst <= 0), "segment " << k << " margin " << worst);
    }
    BOOST_TEST(checked > 500);
    BOOST_TEST(invalid > 100);
}

BOOST_AUTO_TEST_CASE(grid_land_cells_are_obstacles)
{
    SeabedSpec grid;
    grid.type = SeabedType::Grid;
    grid.gridX = {0, 1000, 2000};
    grid.gridY = {0, 1000};
    grid.gridDepth = {200, -20, 200, 200, -20, 200};  // a north-south ridge of land at x = 1000
    Environment env(Vector3d(0, 0, 0), Vector3d(2000, 1000, 150));
    env.setSeabed(grid);
    BOOST_TEST(env.whyInvalid(Vector3d(1000, 500, 0)).find("on land") == 0);
    // the ridge surfaces where 200 - 220 (x - 0) / 1000 ... crosses z = 0: between x = 909 and 1091
    BOOST_TEST(env.isValid(Vector3d(900, 500, 0)));
    BOOST_TEST(!env.isValid(Vector3d(920, 500, 0)));
    BOOST_TEST(!env.isPathValid({Vector3d(500, 500, 0), Vector3d(1500, 500, 0)}));
    BOOST_TEST(env.isPathValid({Vector3d(500, 500, 0), Vector3d(900, 100, 0)}));
}

BOOST_AUTO_TEST_CASE(clearance_matches_hand_computed_distances)
{
    Environment env(Vector3d(-1000, -1000, 0), Vector3d(1000, 1000, 200));
    BOOST_TEST(std::isinf(env.clearance(Vector3d(0, 0, 10))));
    env.setSeabed(flat(150));
    env.setSeabedClearance(10);
    BOOST_TEST(env.clearance(Vector3d(0, 0, 40)) == 100.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(env.clearance(Vector3d(0, 0, 145)) == -5.0, boost::test_tools::tolerance(1e-9));

    env.addZone({Vector2d(300, 0), 50});
    // 120 m from the zone's centre: 70 m from its wall (the mesh lies within 1 mm outside the circle)
    BOOST_TEST(std::abs(env.clearance(Vector3d(300, 120, 40)) - 70.0) < 1.5e-3);
    BOOST_TEST(std::abs(env.clearance(Vector3d(310, 0, 40)) + 40.0) < 1.5e-3);

    env.addIsland(polygon({{-600, -100}, {-400, -100}, {-400, 100}, {-600, 100}}));
    // 30 m east of the east face; 30, 40 off the north-east corner -> 50 m
    BOOST_TEST(env.clearance(Vector3d(-370, 0, 40)) == 30.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(env.clearance(Vector3d(-370, 140, 40)) == 50.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(env.clearance(Vector3d(-420, 0, 40)) == -20.0, boost::test_tools::tolerance(1e-9));

    // a sloping grid seabed: depth = 100 + 0.5 x, so the distance to the plane is |100 + 0.5 x - c - z| / sqrt(1.25)
    Environment slope(Vector3d(0, 0, 0), Vector3d(200, 100, 300));
    SeabedSpec grid;
    grid.type = SeabedType::Grid;
    grid.gridX = {0, 200};
    grid.gridY = {0, 100};
    grid.gridDepth = {100, 200, 100, 200};
    slope.setSeabed(grid);
    slope.setSeabedClearance(10);
    BOOST_TEST(slope.clearance(Vector3d(100, 50, 60)) == 80.0 / std::sqrt(1.25), boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(degenerate_axes)
{
    // xz plane
    Environment xz(Vector3d(0, 0, 0), Vector3d(1000, 0, 300));
    BOOST_TEST(xz.isDegenerate(1));
    BOOST_TEST(xz.isValid(Vector3d(10, 0, 10)));
    BOOST_TEST(!xz.isValid(Vector3d(10, 1, 10)));
    BOOST_TEST(xz.whyInvalid(Vector3d(10, 1, 10)).find("outside bounds: y = 1") == 0);
    xz.setSeabed(flat(250));
    BOOST_TEST(xz.isPathValid({Vector3d(0, 0, 0), Vector3d(500, 0, 240), Vector3d(1000, 0, 0)}));
    BOOST_TEST(!xz.isValid(Vector3d(500, 0, 260)));

    // surface vessel: z = 0, an island in the way
    Environment asv(Vector3d(0, 0, 0), Vector3d(9, 3, 0));
    BOOST_TEST(asv.isDegenerate(2));
    asv.addIsland(ellipse(Vector2d(4.5, 1.5), Vector2d(1, 1)));
    asv.addZone({Vector2d(7.5, 1.5), 0.5});
    BOOST_TEST(!asv.isPathValid({Vector3d(1, 1.5, 0), Vector3d(8, 1.5, 0)}));
    BOOST_TEST(asv.isPathValid({Vector3d(1, 0.2, 0), Vector3d(8, 0.2, 0)}));
    BOOST_TEST(!asv.isPathValid({Vector3d(7, 0.2, 0), Vector3d(7.6, 2.5, 0)}));
    BOOST_TEST(!asv.isValid(Vector3d(1, 1, 0.5)));
    BOOST_TEST(std::abs(asv.clearance(Vector3d(1, 1.5, 0)) - 2.5) < 1e-3);
}

BOOST_AUTO_TEST_CASE(land_mask_is_sampled_along_segments)
{
    Environment env(Vector3d(0, 0, 0), Vector3d(10000, 1000, 100));
    env.setLandMask([](const Vector3d &p) { return p.x() > 4000 && p.x() < 4300; });
    env.setLandMaskSpacing(50);
    BOOST_TEST(env.hasLandMask());
    BOOST_TEST(env.whyInvalid(Vector3d(4100, 0, 0)) == "on land (flow land mask)");
    BOOST_TEST(!env.isPathValid({Vector3d(1000, 500, 0), Vector3d(9000, 500, 10)}));
    BOOST_TEST(env.isPathValid({Vector3d(1000, 500, 0), Vector3d(3900, 500, 10)}));
    BOOST_CHECK_THROW(env.setLandMaskSpacing(0), InputError);
}

BOOST_AUTO_TEST_CASE(points_outside_the_bounds)
{
    Environment env(Vector3d(0, 0, 0), Vector3d(100, 100, 50));
    BOOST_TEST(env.isValid(Vector3d(100, 100, 50)));
    BOOST_TEST(!env.isValid(Vector3d(100.1, 50, 10)));
    BOOST_TEST(env.whyInvalid(Vector3d(100.1, 50, 10)) == "outside bounds: x = 100.1 m not in [0, 100]");
    BOOST_TEST(env.whyInvalid(Vector3d(std::nan(""), 50, 10)) == "position is not finite");
    BOOST_TEST(!env.isPathValid({Vector3d(10, 10, 10), Vector3d(10, 10, 60)}));
    BOOST_TEST(!env.isPathValid({}));
    BOOST_TEST(env.isPathValid({Vector3d(10, 10, 10)}));
}

BOOST_AUTO_TEST_CASE(bad_geometry_is_an_input_error)
{
    BOOST_CHECK_THROW(Environment(Vector3d(10, 0, 0), Vector3d(0, 1, 1)), InputError);
    BOOST_CHECK_THROW(Environment(Vector3d(0, 0, -5), Vector3d(1, 1, 1)), InputError);
    BOOST_CHECK_THROW(Environment(Vector3d(0, 0, 0), Vector3d(1, std::nan(""), 1)), InputError);
    Environment env(Vector3d(0, 0, 0), Vector3d(100, 100, 50));
    BOOST_CHECK_THROW(env.addZone({Vector2d(1, 1), -1}), InputError);
    BOOST_CHECK_THROW(env.addIsland(ellipse(Vector2d(1, 1), Vector2d(0, 3))), InputError);
    BOOST_CHECK_THROW(env.addIsland(polygon({{0, 0}, {1, 1}})), InputError);
    BOOST_CHECK_THROW(env.addIsland(polygon({{0, 0}, {10, 10}, {10, 0}, {0, 10}})), InputError);  // a bow tie
    BOOST_CHECK_THROW(env.setSeabed(flat(-3)), InputError);
    BOOST_CHECK_THROW(env.setSeabed(dunes(100, 20, 0)), InputError);
    SeabedSpec grid;
    grid.type = SeabedType::Grid;
    grid.gridX = {0, 1};
    grid.gridY = {0, 1};
    grid.gridDepth = {1, 2, 3};
    BOOST_CHECK_THROW(env.setSeabed(grid), InputError);
    Environment line(Vector3d(5, 0, 0), Vector3d(5, 100, 50));
    BOOST_CHECK_THROW(line.setSeabed(dunes(100, 20, 2)), InputError);
    BOOST_TEST(env.islands().empty());
    BOOST_TEST(env.zones().empty());
    BOOST_TEST((env.seabed().type == SeabedType::None));
}

BOOST_AUTO_TEST_CASE(concurrent_queries_agree)
{
    Environment env(Vector3d(0, 0, 0), Vector3d(1000, 1000, 300));
    env.setSeabed(dunes(200, 125, 3));
    env.addIsland(ellipse(Vector2d(500, 500), Vector2d(120, 60), 0.4));
    env.addZone({Vector2d(200, 800), 50});
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<std::vector<Vector3d>> paths;
    for (int k = 0; k < 400; ++k)
        paths.push_back(
            {Vector3d(1000 * u(rng), 1000 * u(rng), 60 * u(rng)), Vector3d(1000 * u(rng), 1000 * u(rng), 60 * u(rng))});
    std::vector<char> serial, a(paths.size()), b(paths.size());
    for (const auto &p : paths)
        serial.push_back(env.isPathValid(p));
    std::thread ta(
        [&]
        {
            for (std::size_t k = 0; k < paths.size(); ++k)
                a[k] = env.isPathValid(paths[k]);
        });
    std::thread tb(
        [&]
        {
            for (std::size_t k = paths.size(); k-- > 0;)
                b[k] = env.isPathValid(paths[k]);
        });
    ta.join();
    tb.join();
    BOOST_TEST(a == serial);
    BOOST_TEST(b == serial);
}
