// The planner registry: names -> planners set up alike on one scenario, parameters through OMPL's ParamSet, errors
// that name the culprit, a planner added by downstream code, and the Plans rebuilt from stock planners' paths checked
// against an independent TrimShooter and the re-integration of PlanCheck.
#define BOOST_TEST_MODULE planner_registry
#include <boost/test/unit_test.hpp>
#include <algorithm>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl::glider;

namespace
{
    // A weak north-east current over a 240 m box: every planner solves it within a second or two.
    const char *const scenarioText = R"(
name: registry_test
vehicle: {type: glider}
flow: {type: uniform, velocity: [0.035, 0.035, 0.0]}
bounds: {x: [-20, 220], y: [-40, 40], z: [0, 80]}
start: {x: 0, y: 0, z: 10, glide_angle_deg: -11.46, heading_deg: 0, ballast: full}
goal: {x: 200, y: 0, z: 40, tolerance_m: 10}
objective: energy
planner: {name: TrimFMT, seed: 2, params: {sampler: random, num_positions: 150}}
)";

    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::RNG::setSeed(5);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };

    Scenario testScenario(const std::string &objective = "energy")
    {
        std::string text = scenarioText;
        text.replace(text.find("objective: energy"), 17, "objective: " + objective);
        return loadScenarioFromString(text, "registry_test.yaml", ".");
    }

    ob::ProblemDefinitionPtr problem(const ob::SpaceInformationPtr &si, const PlannerInputs &inputs)
    {
        auto pdef = inputs.problem->problemDefinition(si);
        // Stop at the first solution: this is about set-up.
        pdef->getOptimizationObjective()->setCostThreshold(ob::Cost(1e12));
        return pdef;
    }

    std::string messageOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_CASE(defaults_hold_ours_and_the_stock_planners_by_kind)
{
    const PlannerRegistry registry = PlannerRegistry::withDefaults();
    const std::vector<std::pair<std::string, SetupKind>> expected = {{"TrimFMT", SetupKind::Geometric},
                                                                     {"PFTDSP", SetupKind::Geometric},
                                                                     {"HierarchicalRRT", SetupKind::Geometric},
                                                                     {"TimeExpandedDijkstra", SetupKind::Geometric},
                                                                     {"ompl::geometric::RRTstar", SetupKind::Geometric},
                                                                     {"ompl::geometric::PRMstar", SetupKind::Geometric},
                                                                     {"ompl::geometric::FMT", SetupKind::Geometric},
                                                                     {"ompl::geometric::BITstar", SetupKind::Geometric},
                                                                     {"ompl::control::SST", SetupKind::Control},
                                                                     {"ompl::control::RRT", SetupKind::Control},
                                                                     {"ompl::control::KPIECE1", SetupKind::Control}};
    BOOST_CHECK_EQUAL(registry.names().size(), expected.size());

    const Mission mission = makeMission(testScenario()), timed = makeMission(testScenario("time"));
    const PlannerInputs energyInputs = makePlannerInputs(mission), timeInputs = makePlannerInputs(timed);
    const auto gsi = energyInputs.problem->spaceInformation(SetupKind::Geometric);
    const auto csi = energyInputs.problem->spaceInformation(SetupKind::Control);
    for (const auto &[name, kind] : expected)
    {
        BOOST_TEST_CONTEXT(name)
        {
            BOOST_REQUIRE(registry.contains(name));
            BOOST_CHECK(registry.at(name).kind == kind);
            BOOST_CHECK_EQUAL(registry.check(name), "");
            if (name == "TimeExpandedDijkstra")
                continue;  // a surface vessel's planner: this mission is a glider's
            const PlannerInputs &inputs =
                registry.at(name).minimises(ObjectiveKind::Energy) ? energyInputs : timeInputs;
            const auto &si = kind == SetupKind::Geometric ? gsi : csi;
            const ob::PlannerPtr planner = registry.make(name, si, inputs);
            BOOST_CHECK_EQUAL(planner->getName(), name);
            BOOST_CHECK_EQUAL(planner->getSpaceInformation().get(), si.get());
            // The wrong kind of SpaceInformation is refused, not crashed on later.
            BOOST_CHECK_THROW(registry.make(name, kind == SetupKind::Geometric ? csi : gsi, inputs), InputError);
        }
    }
    // The shared context is one cache for all: the objective and the propagator of both kinds use it.
    BOOST_CHECK(csi->getStateSpace().get() == gsi->getStateSpace().get());
}

BOOST_AUTO_TEST_CASE(unknown_names_and_parameters_are_errors_that_name_them)
{
    const PlannerRegistry registry = PlannerRegistry::withDefaults();
    const std::string unknown = messageOf([&] { registry.at("RRTsharp"); });
    BOOST_CHECK_NE(unknown.find("unknown planner 'RRTsharp'"), std::string::npos);
    BOOST_CHECK_NE(unknown.find("ompl::geometric::RRTstar"), std::string::npos);
    BOOST_CHECK_NE(unknown.find("TrimFMT"), std::string::npos);
    BOOST_CHECK_EQUAL(registry.check("RRTsharp"), unknown);

    const Mission mission = makeMission(testScenario());
    const PlannerInputs inputs = makePlannerInputs(mission);
    const auto si = inputs.problem->spaceInformation(SetupKind::Geometric);
    const std::string badKey = messageOf(
        [&] {
            registry.make("ompl::geometric::RRTstar", si, inputs, {{"ranje", "5", "f.yaml:3: "}});
        });
    BOOST_CHECK_EQUAL(badKey.rfind("f.yaml:3: ", 0), 0u);
    BOOST_CHECK_NE(badKey.find("'ranje'"), std::string::npos);
    BOOST_CHECK_NE(badKey.find("range"), std::string::npos);  // the known names are listed
    const std::string badValue = messageOf(
        [&] {
            registry.make("ompl::geometric::RRTstar", si, inputs, {{"range", "far", ""}});
        });
    BOOST_CHECK_MESSAGE(badValue.find("'far'") != std::string::npos, badValue);

    auto rrt = registry.make("ompl::geometric::RRTstar", si, inputs, {{"range", "42.5", ""}, {"goal_bias", "0.1", ""}});
    BOOST_CHECK_EQUAL(std::static_pointer_cast<og::RRTstar>(rrt)->getRange(), 42.5);
    BOOST_CHECK_EQUAL(std::static_pointer_cast<og::RRTstar>(rrt)->getGoalBias(), 0.1);
    // Without parameters it gets the registry's fair default: a tenth of the bounds' diagonal.
    auto plain = registry.make("ompl::geometric::RRTstar", si, inputs);
    BOOST_CHECK_CLOSE(std::static_pointer_cast<og::RRTstar>(plain)->getRange(),
                      0.1 * Eigen::Vector3d(240, 80, 80).norm(), 1e-9);

    // TrimFMT minimises energy only; asking it for time is an error at the scenario's objective line.
    const Mission timed = makeMission(testScenario("time"));
    const PlannerInputs timedInputs = makePlannerInputs(timed);
    const std::string objective = messageOf(
        [&] { registry.make("TrimFMT", timedInputs.problem->spaceInformation(SetupKind::Geometric), timedInputs); });
    BOOST_CHECK_NE(objective.find("registry_test.yaml:"), std::string::npos);
    BOOST_CHECK_NE(objective.find("objective"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(downstream_code_adds_its_own_planner)
{
    PlannerRegistry registry = PlannerRegistry::withDefaults();
    registry.add({"my::RRTConnect",
                  SetupKind::Geometric,
                  [](const ob::SpaceInformationPtr &si, const PlannerInputs &inputs)
                  {
                      auto planner = std::make_shared<og::RRTConnect>(si);
                      planner->setRange(
                          0.1 * (inputs.context().space->upperBounds() - inputs.context().space->lowerBounds()).norm());
                      return planner;
                  },
                  {},
                  "RRT-Connect on shots"});
    BOOST_CHECK_THROW(registry.add({"my::RRTConnect",
                                    SetupKind::Geometric,
                                    [](const ob::SpaceInformationPtr &si, const PlannerInputs &)
                                    { return std::make_shared<og::RRTConnect>(si); },
                                    {},
                                    ""}),
                      InputError);
    BOOST_CHECK_THROW(registry.add({"no-factory", SetupKind::Geometric, {}, {}, ""}), InputError);
    BOOST_CHECK_NE(registry.check("nope").find("my::RRTConnect"), std::string::npos);

    const Mission mission = makeMission(testScenario());
    const PlannerInputs inputs = makePlannerInputs(mission);
    const auto si = inputs.problem->spaceInformation(SetupKind::Geometric);
    const ob::PlannerAllocator allocate = registry.allocator("my::RRTConnect", inputs);
    const ob::PlannerPtr planner = allocate(si);
    BOOST_CHECK_EQUAL(planner->getName(), "my::RRTConnect");
    planner->setProblemDefinition(problem(si, inputs));
    planner->setup();
    BOOST_REQUIRE(planner->solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION);

    // Its Plan comes from the default geometric extractor: every edge's trim and duration are those of an
    // independent shooter, and the plan re-integrates consistently.
    const Plan plan = registry.at("my::RRTConnect").plan(*planner, inputs);
    BOOST_REQUIRE(plan.solved);
    BOOST_REQUIRE_GE(plan.segments.size(), 1u);
    const TrimShooter oracle(mission.glider, mission.energyModel(), mission.flow, mission.environment);
    double energy = 0.0;
    for (std::size_t i = 0; i < plan.segments.size(); ++i)
    {
        const Shot shot = oracle.shoot(plan.waypoints[i].state, plan.waypoints[i + 1].state, 0.0);
        BOOST_REQUIRE(shot.feasible());
        BOOST_CHECK_CLOSE(plan.segments[i].duration, shot.duration, 1e-6);
        energy += shot.energy.total();
    }
    BOOST_CHECK_CLOSE(plan.energy.total(), energy, 1e-6);
    const PlanCheckReport report =
        checkPlan(plan, *mission.flow, mission.glider, mission.energyModel(), mission.checkTarget());
    BOOST_CHECK_MESSAGE(report.ok(), report.summary());
    BOOST_CHECK_EQUAL(plan.stats.get(PlanStat::Shots), static_cast<double>(inputs.context().cache->misses()));
}

BOOST_AUTO_TEST_CASE(a_planner_added_to_the_global_registry_plans_a_scenario_with_no_other_edit)
{
    // solveMission, behind `ompl_glider plan` and Python's plan(), makes planners only through the registry.
    PlannerRegistry::global().add({"test::RRTConnect",
                                   SetupKind::Geometric,
                                   [](const ob::SpaceInformationPtr &si, const PlannerInputs &)
                                   { return std::make_shared<og::RRTConnect>(si); },
                                   {},
                                   "RRT-Connect on shots"});
    BOOST_CHECK_EQUAL(checkSolvablePlanner("test::RRTConnect"), "");
    SolveOptions options;
    options.planner = "test::RRTConnect";
    options.timeLimit = 30.0;
    const Mission mission = makeMission(testScenario(), options);
    const Plan plan = solveMission(mission);
    BOOST_REQUIRE_MESSAGE(plan.solved, plan.failureReason);
    BOOST_CHECK_EQUAL(plan.planner, "test::RRTConnect");
    const PlanCheckReport report = checkMissionPlan(plan, mission);
    BOOST_CHECK_MESSAGE(report.ok(), report.summary());
}

BOOST_AUTO_TEST_CASE(ours_and_a_control_planner_give_consistent_plans)
{
    const PlannerRegistry registry = PlannerRegistry::withDefaults();
    const Mission mission = makeMission(testScenario());
    const PlannerInputs inputs = makePlannerInputs(mission);
    for (const std::string name : {"TrimFMT", "ompl::control::SST"})
    {
        BOOST_TEST_CONTEXT(name)
        {
            const SetupKind kind = registry.at(name).kind;
            const auto si = inputs.problem->spaceInformation(kind);
            inputs.context().cache->clear();
            const ob::PlannerPtr planner = registry.make(
                name, si, inputs, name == std::string("TrimFMT") ? mission.params : std::vector<PlannerSetting>{});
            planner->setProblemDefinition(problem(si, inputs));
            planner->setup();
            BOOST_REQUIRE(planner->solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION);
            const Plan plan = registry.at(name).plan(*planner, inputs);
            BOOST_REQUIRE(plan.solved);
            BOOST_CHECK_GT(plan.stats.get(PlanStat::Shots), 0.0);
            BOOST_CHECK_GT(plan.energy.total(), 0.0);
            const PlanCheckReport report =
                checkPlan(plan, *mission.flow, mission.glider, mission.energyModel(), mission.checkTarget());
            BOOST_CHECK_MESSAGE(report.ok(), report.summary());
        }
    }
}

BOOST_AUTO_TEST_CASE(bitstar_reports_only_its_best_cost_as_progress)
{
    // OMPL 1.5.2's other BIT* progress properties read its graph unlocked and crash ompl::tools::Benchmark's
    // collector thread; the registry's BIT* keeps the one that reads a plain cost.
    const PlannerRegistry registry = PlannerRegistry::withDefaults();
    const Mission mission = makeMission(testScenario());
    const PlannerInputs inputs = makePlannerInputs(mission);
    const auto bit =
        registry.make("ompl::geometric::BITstar", inputs.problem->spaceInformation(SetupKind::Geometric), inputs);
    const auto &progress = bit->getPlannerProgressProperties();
    BOOST_REQUIRE_EQUAL(progress.size(), 1u);
    BOOST_CHECK_EQUAL(progress.begin()->first, "best cost DOUBLE");  // OMPL 1.5.2 BIT*'s own type name
    BOOST_CHECK_EQUAL(std::static_pointer_cast<og::BITstar>(bit)->getUseKNearest(), false);
}

BOOST_AUTO_TEST_CASE(the_ompl_version_is_the_one_built_against)
{
    BOOST_CHECK_EQUAL(omplVersion(), std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                                         "." + std::to_string(OMPL_PATCH_VERSION));
    BOOST_CHECK_EQUAL(omplVersion().empty(), false);
}
