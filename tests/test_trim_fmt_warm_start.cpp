// TrimFMT's warm start (issue 27): a replan's first batch includes the nodes of the plan it replaces. In a steady
// flow each batch's search is exact on its samples, and the warm start's nodes re-shot from the same start give the
// old plan's chain again, so a warm-started search with few samples of its own can never end dearer than the plan
// whose nodes it was given; without them the same few samples find a dearer plan. Counts (one batch, one thread),
// not the clock, bound the work, so the test holds under load.
#define BOOST_TEST_MODULE test_trim_fmt_warm_start
#include <boost/test/unit_test.hpp>

#include <sstream>
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/io/Scenario.hpp"

using namespace ompl::glider;

namespace
{
    Mission mission(unsigned positions)
    {
        std::ostringstream text;
        text << "name: warm_start\n"
             << "vehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}\n"
             << "flow: {type: uniform, velocity: [0.1, -0.25, 0]}\n"
             << "bounds: {x: [0, 9000], y: [0, 9000], z: [50, 650]}\n"
             << "start: {x: 1500, y: 1500, z: 50}\n"
             << "goal: {x: 7500, y: 6500, z: 50, tolerance_m: 300}\n"
             << "objective: energy\n"
             << "planner: {name: TrimFMT, time_limit_s: 600, seed: 3, params: {num_positions: " << positions
             << ", max_batches: 1, threads: 1}}\n";
        return makeMission(loadScenarioFromString(text.str(), "warm_start.yaml", "."), SolveOptions{});
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_warm_start_is_never_dearer_than_the_plan_it_came_from)
{
    const Plan rich = solveMission(mission(400));
    BOOST_REQUIRE(rich.solved);
    const Plan cold = solveMission(mission(12));
    Mission warm = mission(12);
    for (std::size_t i = 1; i < rich.waypoints.size(); ++i)
        warm.warmStart.push_back(rich.waypoints[i].state.position);
    const Plan started = solveMission(warm);
    BOOST_REQUIRE(started.solved);
    BOOST_TEST_MESSAGE("400 positions: " << rich.energy.total() << " J; 12 cold: " << cold.energy.total()
                                         << " J (solved " << cold.solved << "); 12 warm: " << started.energy.total()
                                         << " J");
    BOOST_TEST(started.energy.total() <= rich.energy.total() * (1.0 + 1e-6));
    BOOST_TEST(checkMissionPlan(started, warm).ok(), checkMissionPlan(started, warm).summary());
    if (cold.solved)
        BOOST_TEST(started.energy.total() <= cold.energy.total() * (1.0 + 1e-6));
}

BOOST_AUTO_TEST_CASE(a_grid_sampler_ignores_the_warm_start)
{
    Mission grid = mission(12);
    grid.params.push_back({"sampler", "grid", "test: "});
    grid.params.push_back({"grid_spacing_m", "1500,1500,600", "test: "});
    const Plan cold = solveMission(grid);
    grid.warmStart = {Eigen::Vector3d(4000, 3000, 350), Eigen::Vector3d(6000, 5000, 50)};
    const Plan warm = solveMission(grid);
    BOOST_TEST(warm.stats.get(PlanStat::Positions, 0.0) == cold.stats.get(PlanStat::Positions, 0.0));
    BOOST_TEST(warm.energy.total() == cold.energy.total());
}
