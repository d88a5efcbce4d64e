// The glider missions bundled on the real forecast files of data/real/ (data/README.md), planned in-process by the
// scenario's planner, shared by test_real_forecasts and test_real_weak_currents.
#ifndef OMPL_GLIDER_TESTS_REAL_MISSION_SUPPORT_
#define OMPL_GLIDER_TESTS_REAL_MISSION_SUPPORT_

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <string>
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/io/Scenario.hpp"

namespace realMission
{
    /** \brief A scenario of scenarios/ planned with its own planner params (\a own) or with none (the settings the
        planner derives from the vehicle, depth band and current), for \a seed and \a seconds. It must reach the goal
        with a plan that passes the consistency check, ends (its last waypoint) within the goal's tolerance and
        costs no less than the planner's lower bound on the energy (stats energy_lower_bound_J). Returns the plan. */
    inline ompl::glider::Plan requireSolvedMission(const std::string &file, bool own, unsigned long seed,
                                                   double seconds)
    {
        using namespace ompl::glider;
        ompl::glider::Plan plan;
        BOOST_TEST_CONTEXT(file << (own ? ", its params" : ", no params") << ", seed " << seed)
        {
            Scenario scenario =
                loadScenario((std::filesystem::path(OMPL_GLIDER_SOURCE_DIR) / "scenarios" / file).string());
            if (!own)
                scenario.planner.params.clear();
            scenario.planner.seed = seed;
            SolveOptions options;
            options.timeLimit = seconds;
            plan = solveScenario(scenario, options);
            BOOST_REQUIRE_MESSAGE(plan.solved, plan.failureReason);
            const PlanCheckReport check = checkScenarioPlan(plan, scenario);
            BOOST_TEST(check.ok(), check.summary());
            BOOST_REQUIRE(!plan.waypoints.empty());
            BOOST_TEST((plan.waypoints.back().state.position - scenario.goal.position).norm() <=
                       scenario.goal.tolerance);
            BOOST_REQUIRE(plan.stats.has(PlanStat::EnergyLowerBound));
            BOOST_TEST(plan.energy.total() >= plan.stats.get(PlanStat::EnergyLowerBound));
            auto stat = [&](PlanStat name) { return plan.stats.get(name, -1.0); };
            BOOST_TEST_MESSAGE(file << (own ? " own params" : " no params") << " seed " << seed << ": energy "
                                    << plan.energy.total() << " J, plan/bound "
                                    << plan.energy.total() / stat(PlanStat::EnergyLowerBound) << ", first solution "
                                    << stat(PlanStat::FirstSolutionTime) << " s, solve " << stat(PlanStat::SolveTime)
                                    << " s");
        }
        return plan;
    }
}  // namespace realMission

#endif
