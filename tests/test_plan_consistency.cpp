// Every bundled chapter-4 scenario, planned at small sample counts, gives a consistent plan: each segment
// re-integrated (by PlanCheck's own tight integrator AND by a fixed-step RK4 written here, independent of
// steer/Integrate) lands on its 'to'; the chain has no gaps; it starts at the start and ends at the goal; and the
// energy recomputed transition by transition matches. result.json carries the same numbers.
#define BOOST_TEST_MODULE plan_consistency
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"

using namespace ompl::glider;

namespace
{
    const std::string kScenarios = std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/";

    /** Classic RK4 with a fixed step on p' = v_water + v_flow(p, t), depth pointing down. */
    Eigen::Vector3d rk4(const FlowField &flow, const Eigen::Vector3d &water, Eigen::Vector3d p, double t0,
                        double duration)
    {
        auto f = [&](const Eigen::Vector3d &q, double t)
        {
            const Eigen::Vector3d v = water + flow.velocity(q, t);
            return Eigen::Vector3d(v.x(), v.y(), -v.z());
        };
        const int steps = std::max(1, static_cast<int>(std::ceil(duration / 0.25)));
        const double h = duration / steps;
        double t = t0;
        for (int i = 0; i < steps; ++i, t += h)
        {
            const Eigen::Vector3d k1 = f(p, t);
            const Eigen::Vector3d k2 = f(p + 0.5 * h * k1, t + 0.5 * h);
            const Eigen::Vector3d k3 = f(p + 0.5 * h * k2, t + 0.5 * h);
            const Eigen::Vector3d k4 = f(p + h * k3, t + h);
            p += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        return p;
    }

    void checkScenario(const std::string &file, const std::map<std::string, std::string> &params)
    {
        BOOST_TEST_CONTEXT(file)
        {
            const Scenario scenario = loadScenario(kScenarios + file);
            SolveOptions options;
            options.params = params;
            options.timeLimit = 120.0;
            const Plan plan = solveScenario(scenario, options);
            BOOST_REQUIRE_MESSAGE(plan.solved, file << ": " << plan.failureReason);
            BOOST_TEST(plan.segments.size() >= 1u);

            const Mission mission = makeMission(scenario);
            const GliderModel model = mission.glider;
            const EnergyModel energy = mission.energyModel();
            const FlowFieldPtr flow = planningFlow(mission);
            const PlanCheckTarget target = mission.checkTarget();
            const PlanCheckReport report = checkPlan(plan, *flow, model, energy, target);
            BOOST_TEST(report.ok(), report.summary());
            BOOST_TEST(report.worstLandingError < 0.2);

            for (const PlanSegment &s : plan.segments)
            {
                const Eigen::Vector3d end = rk4(*flow, model.waterVelocity(s.trim), s.from, s.startTime, s.duration);
                const double length = (s.to - s.from).norm();
                BOOST_TEST((end - s.to).norm() <= std::max(1.0, 0.005 * length));
                // Still the environment's opinion: the plan's trajectory is collision-free.
            }
            std::vector<Eigen::Vector3d> polyline;
            for (const TrajectoryPoint &p : plan.trajectory)
                polyline.push_back(p.p);
            BOOST_TEST(scenario.environment->isPathValid(polyline));
            BOOST_TEST(plan.energy.total() == report.recomputedEnergy.total(), boost::test_tools::tolerance(1e-9));

            // result.json holds the same chain and energy.
            const nlohmann::json doc = planToJson(plan, &scenario);
            BOOST_TEST(doc.at("solved").get<bool>());
            BOOST_TEST(doc.at("energy_J").get<double>() == plan.energy.total(), boost::test_tools::tolerance(1e-12));
            BOOST_TEST(doc.at("segments").size() == plan.segments.size());
            BOOST_TEST(doc.at("waypoints").size() == plan.waypoints.size());
            const Plan back = planFromJson(doc);
            const PlanCheckReport again = checkPlan(back, *flow, model, energy, target);
            BOOST_TEST(again.ok(), again.summary());
        }
    }

    // Small sample counts and few batches, and no last-resort seed table in the shooter, keep the file quick;
    // consistency must hold for any planner setting.
    const std::map<std::string, std::string> kSmall{
        {"num_positions", "150"}, {"shot_seeds", "0"}, {"max_batches", "3"}};
}  // namespace

BOOST_AUTO_TEST_CASE(sawtooth_4_3_4)
{
    checkScenario("thesis_4_3_4_sawtooth.yaml", {{"grid_spacing_m", "50,0,14.826"}});
}

BOOST_AUTO_TEST_CASE(opposing_current_4_4_1)
{
    checkScenario("thesis_4_4_1_opposing_current.yaml", kSmall);
}

BOOST_AUTO_TEST_CASE(dunes_4_4_2)
{
    const std::map<std::string, std::string> params{
        {"num_positions", "500"}, {"shot_seeds", "0"}, {"max_batches", "2"}};
    checkScenario("thesis_4_4_2_dunes_2.yaml", params);
    checkScenario("thesis_4_4_2_dunes_3.yaml", params);
}

BOOST_AUTO_TEST_CASE(source_sink_island_4_4_3)
{
    checkScenario("thesis_4_4_3_source_sink_island.yaml", kSmall);
}

BOOST_AUTO_TEST_CASE(taylor_green_4_4_4)
{
    checkScenario("thesis_4_4_4_taylor_green_500_250.yaml", kSmall);
    checkScenario("thesis_4_4_4_taylor_green_500_500.yaml", kSmall);
}
