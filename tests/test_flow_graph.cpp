#define BOOST_TEST_MODULE flow_graph
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include "FlowPlanTestSupport.hpp"
#include "ompl_glider/tdsp/FlowGraph.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;

namespace
{
    FlowGraphProblem asvProblem(std::shared_ptr<const FlowField> flow, const Eigen::Vector3d &start,
                                const Eigen::Vector3d &goal, const Eigen::Vector3d &upper)
    {
        FlowGraphProblem problem;
        problem.flow = std::move(flow);
        problem.lower = Eigen::Vector3d::Zero();
        problem.upper = upper;
        problem.vehicle.kind = VehicleKind::Asv;
        problem.vehicle.asvSpeed = 0.5;
        problem.start = start;
        problem.goal = goal;
        problem.goalTolerance = 0.1;
        return problem;
    }

    FlowGraphSettings staticGrid(int nx, int ny)
    {
        FlowGraphSettings settings;
        settings.cellsX = nx;
        settings.cellsY = ny;
        settings.partitions = 1;
        settings.threads = 2;
        return settings;
    }

    // Closest approach of the closed-form minimum time over a segment: the analytic fastest time from p to any
    // point of the segment in a uniform current (dense sampling plus the endpoints).
    double fastestToSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                            const Eigen::Vector2d &w, double speed)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= 4000; ++i)
        {
            const Eigen::Vector2d q = a + (b - a) * (i / 4000.0);
            best = std::min(best, testsupport::uniformTime(q - p, w, speed));
        }
        return best;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(grid_has_the_thesis_state_counts_and_geometry)
{
    auto still = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d::Zero());
    // 6.3.1: a 9 x 3 grid over 9 m x 3 m has 42 states; the start (0.5, 1) and goal (8.5, 2) are states.
    const auto problem = asvProblem(still, {0.5, 1, 0}, {8.5, 2, 0}, {9, 3, 0});
    const FlowGraph graph = buildFlowGraph(problem, staticGrid(9, 3));
    BOOST_CHECK_EQUAL(graph.nodes().size(), 42u);
    BOOST_CHECK_EQUAL(graph.regions().size(), 27u);
    BOOST_CHECK(graph.nodes()[graph.startNode()].hasLine);
    BOOST_CHECK(graph.nodes()[graph.goalNode()].hasLine);
    BOOST_CHECK_SMALL((graph.nodes()[graph.startNode()].position - Eigen::Vector3d(0.5, 1, 0)).norm(), 1e-12);
    BOOST_CHECK_SMALL((graph.nodes()[graph.goalNode()].position - Eigen::Vector3d(8.5, 2, 0)).norm(), 1e-12);
    for (const auto &node : graph.nodes())
    {
        BOOST_CHECK_EQUAL(node.regions.size(), 2u);
        BOOST_CHECK_SMALL((0.5 * (node.lineA + node.lineB) - node.position.head<2>()).norm(), 1e-12);
        BOOST_CHECK_CLOSE((node.lineB - node.lineA).norm(), 1.0, 1e-9);
        const auto [lower, upper] = graph.box(static_cast<int>(&node - graph.nodes().data()));
        BOOST_CHECK_CLOSE((upper - lower).prod(), 2.0, 1e-9);
    }
    // An edge targets only lines on the boundary of the source's two regions, never the source itself, and no
    // edge leaves the goal.
    for (const auto &edge : graph.edges())
    {
        BOOST_CHECK_NE(edge.from, edge.to);
        BOOST_CHECK_NE(edge.from, graph.goalNode());
        const auto [lower, upper] = graph.box(edge.from);
        const Eigen::Vector2d mid = graph.nodes()[edge.to].position.head<2>();
        const double onBoundary = std::min(std::min(std::abs(mid.x() - lower.x()), std::abs(mid.x() - upper.x())),
                                           std::min(std::abs(mid.y() - lower.y()), std::abs(mid.y() - upper.y())));
        BOOST_CHECK_SMALL(onBoundary, 1e-9);
    }

    // 7.2: a 20 x 10 grid has 370 states; a start and goal off the lines become added nodes.
    const auto eac = asvProblem(still, {0.3, 0.3, 0}, {19.2, 9.6, 0}, {20, 10, 0});
    const FlowGraph big = buildFlowGraph(eac, staticGrid(20, 10));
    BOOST_CHECK_EQUAL(big.nodes().size(), 372u);
    BOOST_CHECK_EQUAL(big.nodes()[big.startNode()].name, "start");
    BOOST_CHECK_EQUAL(big.nodes()[big.goalNode()].name, "goal");
    BOOST_CHECK_EQUAL(big.nodes()[big.startNode()].regions.size(), 1u);
}

BOOST_AUTO_TEST_CASE(grid_edge_times_match_the_closed_form_in_uniform_flow)
{
    const Eigen::Vector2d w(0.2, -0.1);
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
    const auto problem = asvProblem(flow, {0.5, 1, 0}, {8.5, 2, 0}, {9, 3, 0});
    const FlowGraph graph = buildFlowGraph(problem, staticGrid(9, 3));
    std::size_t checked = 0;
    for (const auto &edge : graph.edges())
    {
        const auto &from = graph.nodes()[edge.from];
        const auto &to = graph.nodes()[edge.to];
        BOOST_REQUIRE_EQUAL(edge.travelTime.times.size(), 1u);
        BOOST_REQUIRE(edge.travelTime.values[0].has_value());
        const double oracle = fastestToSegment(from.position.head<2>(), to.lineA, to.lineB, w, 0.5);
        const double time = *edge.travelTime.values[0];
        // Discrete headings can only be slower than the continuous optimum (up to the bisection tolerance).
        BOOST_CHECK_GE(time, oracle * (1.0 - 1e-5));
        BOOST_CHECK_LE(time, oracle * 1.05);
        ++checked;
    }
    // Every state reaches all six lines around its two regions in this gentle current (fewer at the border).
    BOOST_CHECK_GT(checked, 42u * 3u);
    std::set<int> sources;
    for (const auto &edge : graph.edges())
        sources.insert(edge.from);
    BOOST_CHECK_EQUAL(sources.size(), 41u);  // all but the goal
}

BOOST_AUTO_TEST_CASE(time_varying_profiles_follow_the_partitions_and_merge)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 2.0 * 3.14159265358979 / 20.0);
    const auto problem = asvProblem(flow, {0.5, 1, 0}, {8.5, 2, 0}, {9, 3, 0});
    FlowGraphSettings settings = staticGrid(9, 3);
    settings.partitions = 20;
    settings.horizon = 20.0;
    FlowGraphProblem coarse = problem;
    coarse.vehicle.headings = 24;
    const FlowGraph graph = buildFlowGraph(coarse, settings);
    BOOST_REQUIRE_EQUAL(graph.partitionTimes().size(), 20u);
    BOOST_CHECK_CLOSE(graph.partitionTimes()[7], 7.0, 1e-12);
    bool varies = false;
    for (const auto &edge : graph.edges())
    {
        const auto &times = edge.travelTime.times;
        BOOST_REQUIRE(!times.empty());
        BOOST_CHECK_EQUAL(times.front(), 0.0);
        BOOST_CHECK(std::is_sorted(times.begin(), times.end()));
        for (std::size_t i = 1; i < times.size(); ++i)
        {
            // Merged: no two neighbouring pieces are equal.
            BOOST_CHECK(edge.travelTime.values[i] != edge.travelTime.values[i - 1]);
            BOOST_CHECK_SMALL(std::remainder(times[i], 1.0), 1e-9);
        }
        varies = varies || times.size() > 1;
    }
    BOOST_CHECK(varies);
    BOOST_CHECK_EQUAL(graph.stats().piecesBeforeMerge, graph.edges().size() * 20u);
    BOOST_CHECK_LE(graph.stats().piecesAfterMerge, graph.stats().piecesBeforeMerge);

    // Explicit near-equal merging is recorded and only ever removes pieces.
    settings.mergeTolerance = 0.5;
    const FlowGraph merged = buildFlowGraph(coarse, settings);
    BOOST_CHECK_EQUAL(merged.stats().mergeTolerance, 0.5);
    BOOST_CHECK_LT(merged.stats().piecesAfterMerge, graph.stats().piecesAfterMerge);
}

BOOST_AUTO_TEST_CASE(merge_pieces_exact_and_with_tolerance)
{
    EdgeProfile p{{0, 1, 2, 3, 4, 5}, {1.0, 1.0, std::nullopt, std::nullopt, 1.2, 1.25}};
    const auto exact = mergePieces(p, 0.0);
    BOOST_CHECK(exact.times == std::vector<double>({0, 2, 4, 5}));
    BOOST_CHECK(exact.values[0] == 1.0);
    BOOST_CHECK(!exact.values[1]);
    const auto loose = mergePieces(p, 0.1);
    BOOST_CHECK(loose.times == std::vector<double>({0, 2, 4}));
    BOOST_CHECK(*loose.values[2] == 1.2);
}

BOOST_AUTO_TEST_CASE(builds_are_independent_of_the_thread_count_and_honour_a_deadline)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 0.3);
    auto problem = asvProblem(flow, {0.5, 1, 0}, {8.5, 2, 0}, {9, 3, 0});
    problem.vehicle.headings = 16;
    FlowGraphSettings settings = staticGrid(9, 3);
    settings.partitions = 6;
    settings.horizon = 12.0;
    settings.threads = 1;
    const FlowGraph one = buildFlowGraph(problem, settings);
    settings.threads = 2;
    const FlowGraph two = buildFlowGraph(problem, settings);
    BOOST_REQUIRE_EQUAL(one.edges().size(), two.edges().size());
    for (std::size_t i = 0; i < one.edges().size(); ++i)
    {
        BOOST_CHECK_EQUAL(one.edges()[i].from, two.edges()[i].from);
        BOOST_CHECK_EQUAL(one.edges()[i].to, two.edges()[i].to);
        BOOST_CHECK(one.edges()[i].travelTime.times == two.edges()[i].travelTime.times);
        BOOST_CHECK(one.edges()[i].travelTime.values == two.edges()[i].travelTime.values);
    }
    BOOST_CHECK(one.stats().complete);
    const FlowGraph stopped = buildFlowGraph(problem, settings, [] { return true; });
    BOOST_CHECK(!stopped.stats().complete);
}

BOOST_AUTO_TEST_CASE(bad_settings_are_input_errors)
{
    auto still = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d::Zero());
    const auto problem = asvProblem(still, {0.5, 1, 0}, {8.5, 2, 0}, {9, 3, 0});
    auto settings = staticGrid(9, 3);
    settings.partitions = 0;
    BOOST_CHECK_THROW(buildFlowGraph(problem, settings), InputError);
    settings = staticGrid(1, 1);
    BOOST_CHECK_THROW(buildFlowGraph(problem, settings), InputError);
    BOOST_CHECK(!graphKindFromName("hexagons"));
    BOOST_CHECK(graphKindFromName(graphKindName(GraphKind::Roadmap)) == GraphKind::Roadmap);
    auto outside = problem;
    outside.goal = {10, 2, 0};
    BOOST_CHECK_THROW(buildFlowGraph(outside, staticGrid(9, 3)), InputError);
    auto glider = problem;
    glider.vehicle.kind = VehicleKind::Glider;
    BOOST_CHECK_THROW(buildFlowGraph(glider, staticGrid(9, 3)), InputError);  // no depth band
}

BOOST_AUTO_TEST_CASE(prm_roadmap_radius_and_shot_edges)
{
    const Eigen::Vector2d w(0.1, 0.05);
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
    auto problem = asvProblem(flow, {0.5, 0.5, 0}, {9, 6, 0}, {3 * 3.14159265358979, 2 * 3.14159265358979, 0});
    problem.goalTolerance = 0.05;
    FlowGraphSettings settings = staticGrid(9, 3);
    settings.kind = GraphKind::Roadmap;
    settings.samples = 60;
    settings.shooter.tolerance = 0.01;
    const FlowGraph graph = buildFlowGraph(problem, settings);
    BOOST_CHECK_EQUAL(graph.nodes().size(), 62u);
    BOOST_CHECK_EQUAL(graph.nodes()[graph.startNode()].name, "start");
    // eq. 3.4 with PRM*'s beta over the free area 6 pi^2.
    const double n = 62.0, area = 6.0 * 3.14159265358979 * 3.14159265358979;
    const double beta = 2.0 * std::sqrt(1.5) * std::sqrt(area / 3.14159265358979);
    BOOST_CHECK_CLOSE(graph.stats().radius, beta * std::sqrt(std::log(n) / n), 1e-6);
    BOOST_REQUIRE(!graph.edges().empty());
    for (const auto &edge : graph.edges())
    {
        const Eigen::Vector2d d = (graph.nodes()[edge.to].position - graph.nodes()[edge.from].position).head<2>();
        BOOST_CHECK_LE(d.norm(), graph.stats().radius + 1e-12);
        BOOST_REQUIRE(edge.travelTime.values[0]);
        // A shot within 1 cm of the node: the time is the closed form to within what 1 cm takes.
        BOOST_CHECK_SMALL(*edge.travelTime.values[0] - testsupport::uniformTime(d, w, 0.5), 0.01 / (0.5 - w.norm()));
    }
    // The same seed gives the same roadmap.
    const FlowGraph again = buildFlowGraph(problem, settings);
    for (std::size_t i = 0; i < graph.nodes().size(); ++i)
        BOOST_CHECK(graph.nodes()[i].position == again.nodes()[i].position);
}

BOOST_AUTO_TEST_CASE(partitions_are_evaluated_in_time_order_until_the_answer_is_settled)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 2.0 * 3.14159265358979 / 30.0);
    auto problem = asvProblem(flow, {0.5, 1.0, 0}, {8.5, 2.0, 0}, {9, 3, 0});
    problem.vehicle.headings = 24;
    FlowGraphSettings settings = staticGrid(9, 3);
    settings.partitions = 32;
    settings.horizon = 64.0;
    const FlowGraph whole = buildFlowGraph(problem, settings);
    BOOST_CHECK_EQUAL(whole.stats().partitionsEvaluated, 32u);
    // An answer settled before t = 11 s needs the partitions starting before it: 0, 2, ..., 10 s.
    int calls = 0;
    const FlowGraph part =
        buildFlowGraph(problem, settings, StopRequest(), [&](const FlowGraph &) { return ++calls < 2 ? 1e9 : 11.0; });
    BOOST_CHECK_EQUAL(part.stats().partitionsEvaluated, 6u);
    BOOST_CHECK(part.stats().complete);
    // Those partitions are the whole graph's; the later ones are unreachable on every edge.
    auto at = [](const FlowGraph &graph, const FlowGraphEdge &edge, double t)
    {
        const auto &times = edge.travelTime.times;
        const auto k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
        return k == 0 ? std::optional<double>() : edge.travelTime.values[k - 1];
    };
    std::map<std::pair<int, int>, const FlowGraphEdge *> edges;
    for (const auto &edge : whole.edges())
        edges[{edge.from, edge.to}] = &edge;
    BOOST_REQUIRE(!part.edges().empty());
    for (const auto &edge : part.edges())
    {
        BOOST_REQUIRE(edges.count({edge.from, edge.to}));
        for (int a = 0; a < 32; ++a)
        {
            const double t = 2.0 * a;
            if (a < 6)
                BOOST_CHECK(at(part, edge, t) == at(whole, *edges[{edge.from, edge.to}], t));
            else
                BOOST_CHECK(!at(part, edge, t));
        }
    }
    // With untilSettled off the answer is not asked for: every partition is evaluated.
    settings.untilSettled = false;
    const FlowGraph ignored = buildFlowGraph(problem, settings, StopRequest(), [](const FlowGraph &) { return 0.0; });
    BOOST_CHECK_EQUAL(ignored.stats().partitionsEvaluated, 32u);
    BOOST_CHECK_EQUAL(ignored.edges().size(), whole.edges().size());
}

BOOST_AUTO_TEST_CASE(roadmap_shots_iterate_roughly_and_land_at_the_asked_tolerance)
{
    // Newton's iterates integrate at a hundredth of its target; the shot it returns is integrated at the asked
    // tolerance and lands within the shot tolerance, at the time the all-tight Newton finds.
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 2.0 * 3.14159265358979 / 30.0);
    const auto problem = asvProblem(flow, {0.5, 0.5, 0}, {8.5, 2.5, 0}, {9, 3, 0});
    FlowGraphSettings settings = staticGrid(9, 3);
    settings.kind = GraphKind::Roadmap;
    settings.samples = 30;
    settings.partitions = 4;
    settings.horizon = 40.0;
    settings.shooter.tolerance = 0.02;
    settings.integrator.absTol = settings.integrator.relTol = 1e-9;
    const FlowGraph rough = buildFlowGraph(problem, settings);
    settings.shooter.roughFraction = 0.0;
    const FlowGraph tight = buildFlowGraph(problem, settings);
    BOOST_REQUIRE_EQUAL(rough.nodes().size(), tight.nodes().size());
    const IntegratorSettings reference{1e-11, 1e-11, 0.01, 0.05, true};
    int compared = 0;
    double largest = 0.0;
    for (const auto &edge : tight.edges())
        for (double t : {0.0, 10.0, 20.0})
        {
            const FlowVehicleState from{tight.nodes()[edge.from].position, t, true};
            const auto a = rough.shoot(from, edge.to);
            const auto b = tight.shoot(from, edge.to);
            if (!a || !b)
                continue;
            ++compared;
            largest = std::max(largest, std::abs(a->duration - b->duration));
            BOOST_CHECK_SMALL(a->duration - b->duration, 1e-3);
            const Eigen::Vector3d water = AsvModel(0.5).waterVelocity(a->trim.heading);
            const Eigen::Vector3d end =
                integrateConstantVelocity(*flow, water, from.p, t, a->duration, reference).back().p;
            BOOST_CHECK_SMALL((end - a->trajectory.back().p).norm(), 1e-6);
            BOOST_CHECK_LE((end - tight.nodes()[edge.to].position).head<2>().norm(), 0.02);
        }
    BOOST_TEST_MESSAGE(compared << " shots compared, durations differ by at most " << largest << " s");
    BOOST_CHECK_GT(compared, 100);
}

BOOST_AUTO_TEST_CASE(glider_propagation_saws_between_the_depth_limits)
{
    auto still = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d::Zero());
    FlowGraphProblem problem = asvProblem(still, {0.5, 1, 0}, {8.5, 2, 0}, {9, 3, 0});
    problem.upper.z() = 2.0;
    problem.vehicle.kind = VehicleKind::Glider;
    problem.vehicle.depthMin = 0.0;
    problem.vehicle.depthMax = 0.1;
    problem.vehicle.headings = 8;
    problem.goalAnyDepth = true;
    FlowGraphSettings settings = staticGrid(9, 3);
    const FlowGraph graph = buildFlowGraph(problem, settings);
    BOOST_CHECK_EQUAL(graph.nodes()[graph.startNode()].position.z(), 0.0);
    const double gamma = 20.0 * 3.14159265358979 / 180.0;
    // Heading 0.3 rad north of east from the start state line (0.5, 1) at depth 0: the box is x in [0, 1], so the
    // glider crosses the line x = 1 (at y = 1.15) after 0.5 / cos(0.3) m of horizontal travel, inverting at 0.1 m
    // depth on the way. (Due east it would run along y = 1 and leave through a vertex, which is no crossing.)
    FlowVehicleState from{{0.5, 1.0, 0.0}, 0.0, true};
    const auto crossing = graph.propagate(graph.startNode(), from, {0.3, gamma}, 100.0);
    BOOST_REQUIRE(crossing.crossed);
    const double speed = *problem.vehicle.glider.glideSpeed(-gamma, problem.vehicle.glider.params().mbMax);
    const double horizontal = speed * std::cos(gamma);
    BOOST_CHECK_CLOSE(crossing.arrival.t, 0.5 / std::cos(0.3) / horizontal, 0.01);
    BOOST_CHECK_CLOSE(crossing.arrival.p.x(), 1.0, 1e-3);
    const double diveLength = 0.1 / std::tan(gamma);  // horizontal metres to reach the 0.1 m limit
    BOOST_REQUIRE_LT(diveLength, 0.5 / std::cos(0.3));
    {
        BOOST_REQUIRE_GE(crossing.legs.size(), 2u);
        BOOST_CHECK_LT(crossing.legs[0].trim.glideAngle, 0.0);
        BOOST_CHECK_GT(crossing.legs[1].trim.glideAngle, 0.0);
        BOOST_CHECK_EQUAL(crossing.legs[1].trim.ballast, 0.0);
        BOOST_CHECK_CLOSE(crossing.legs[0].trajectory.back().p.z(), 0.1, 0.1);
    }
    for (const auto &leg : crossing.legs)
        for (const auto &sample : leg.trajectory)
        {
            BOOST_CHECK_GE(sample.p.z(), -1e-3);
            BOOST_CHECK_LE(sample.p.z(), 0.1 + 1e-3);
        }
}
