// The ensemble plan search against the closed form of uniform currents (issue 29). In a uniform-current member k a
// plan flown open loop ends at its through-water displacement plus c_k T, so if it ends at the goal in the current c
// it ends |c_k - c| T from the goal in member k: the members one plan serves together are those whose currents lie
// in a disc of radius tolerance / T. Eight members lie within 0.004 m/s of their mean (about 70 m over the plan's
// 5 h against a 300 m tolerance) and two far outside it and each other, so exactly eight can be served by one plan,
// while the plan on the mean of all ten, pulled 0.025 m/s (about 425 m) off by the two, serves none of them.
// TrimFMT runs one batch of 200 positions on one thread, so the work is bounded by counts, not by the clock.
#define BOOST_TEST_MODULE test_ensemble_robust
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include "ompl_glider/app/Ensemble.hpp"
#include "ompl_glider/app/Tradeoff.hpp"
#include "ompl_glider/flow/CorrectedFlow.hpp"
#include "ompl_glider/flow/EnsembleMean.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"

using namespace ompl::glider;

namespace
{
    const Eigen::Vector2d clusterMean(0.05, 0.0);
    // Offsets (m/s) from clusterMean; members 3 and 7 are the outliers.
    const std::vector<Eigen::Vector2d> offsets{{0.004, 0.0},     {-0.002, 0.003}, {0.0, -0.004}, {0.0, 0.25},
                                               {-0.003, -0.002}, {0.002, 0.002},  {-0.001, 0.0}, {-0.2, -0.1},
                                               {0.0, 0.001},     {0.0, 0.0}};
    const std::vector<std::size_t> cluster{0, 1, 2, 4, 5, 6, 8, 9};

    Mission ensembleMission(const std::string &ensembleKeys = "")
    {
        std::ostringstream text;
        text << "name: ensemble_disc_cover\n"
             << "vehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}\n"
             << "flow: {type: uniform, velocity: [0.05, 0, 0]}\n"
             << "bounds: {x: [0, 9000], y: [0, 9000], z: [50, 650]}\n"
             << "start: {x: 1500, y: 4500, z: 50}\n"
             << "goal: {x: 7500, y: 4500, z: 50, tolerance_m: 300}\n"
             << "objective: energy\n"
             << "planner: {name: TrimFMT, time_limit_s: 600, seed: 1, params: {num_positions: 200, max_batches: 1, "
                "threads: 1}}\n"
             << ensembleKeys;
        Mission m = makeMission(loadScenarioFromString(text.str(), "ensemble.yaml", "."), SolveOptions{});
        ForecastEnsemble e;
        for (std::size_t k = 0; k < offsets.size(); ++k)
        {
            const Eigen::Vector2d c = clusterMean + offsets[k];
            e.members.push_back(makeAnalyticFlow("uniform", {{"velocity", {c.x(), c.y(), 0.0}}}));
            e.sources.push_back("member " + std::to_string(k));
        }
        m.ensemble = e;
        return m;
    }

    std::vector<std::size_t> arrivedIn(const EnsembleCandidate &c)
    {
        std::vector<std::size_t> out;
        for (std::size_t k = 0; k < c.members.size(); ++k)
            if (c.members[k].arrived)
                out.push_back(k);
        return out;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(robust_plan_serves_the_cluster_the_mean_plan_misses)
{
    const Mission mission = ensembleMission();
    const EnsembleOutcome outcome = planOnEnsemble(mission);
    const EnsembleReport &r = outcome.report;
    for (const std::string &line : outcome.notes)
        BOOST_TEST_MESSAGE(line);
    BOOST_REQUIRE(outcome.plan.solved);
    BOOST_TEST(arrivedIn(r.chosen) == cluster, boost::test_tools::per_element());
    BOOST_TEST(r.meanPlan.arrivals(r.planning) == 0u);
    BOOST_TEST(r.chosen.basis == cluster, boost::test_tools::per_element());
    BOOST_TEST(r.predictedArrival == 0.8, boost::test_tools::tolerance(1e-12));

    // The closed form: each member's replay ends (c_k - c_plan) T from where the plan ends in its own flow.
    const double T = outcome.plan.duration();
    const Eigen::Vector2d planned = clusterMean;  // the mean of the cluster's offsets is 0 to 1e-4 m/s
    const Eigen::Vector2d end = outcome.plan.waypoints.back().state.position.head<2>();
    for (std::size_t k = 0; k < offsets.size(); ++k)
    {
        const Eigen::Vector2d predicted = end + (clusterMean + offsets[k] - planned) * T;
        const double miss = (predicted - mission.goal.position.head<2>()).norm();
        BOOST_TEST_INFO("member " << k);
        BOOST_TEST(std::abs(r.chosen.members[k].goalDistance - miss) <= 1.0);
    }
}

BOOST_AUTO_TEST_CASE(min_arrival_beyond_what_one_plan_serves_is_reported_not_met)
{
    Mission mission = ensembleMission();
    mission.ensembleSpec.minArrival = 0.9;
    const EnsembleOutcome outcome = planOnEnsemble(mission);
    BOOST_TEST(arrivedIn(outcome.report.chosen) == cluster, boost::test_tools::per_element());
    BOOST_TEST(std::any_of(outcome.notes.begin(), outcome.notes.end(),
                           [](const std::string &line) { return line.find("NOT MET") != std::string::npos; }));
}

BOOST_AUTO_TEST_CASE(held_out_members_measure_the_choice)
{
    Mission mission = ensembleMission();
    mission.ensembleSpec.planMembers = 6;  // members 0-5 choose (outlier 3 among them); 6-9 are held out
    const EnsembleOutcome outcome = planOnEnsemble(mission);
    const EnsembleReport &r = outcome.report;
    BOOST_TEST(r.heldOut == (std::vector<std::size_t>{6, 7, 8, 9}), boost::test_tools::per_element());
    BOOST_TEST(r.chosen.arrivals(r.planning) == 5u);
    // Held-out 6, 8 and 9 are in the cluster, 7 is not: the prediction is what the held-out members say.
    BOOST_TEST(r.chosen.arrivals(r.heldOut) == 3u);
    BOOST_TEST(r.predictedArrival == 0.75, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(plan_mission_records_the_search_and_the_flow_planned_in)
{
    const MissionOutcome outcome = planMission(ensembleMission());
    BOOST_REQUIRE(outcome.extras.ensemble);
    BOOST_REQUIRE(outcome.plannedIn);
    BOOST_TEST(outcome.plannedIn->velocity(Eigen::Vector3d::Zero(), 0.0).x() == 0.05,
               boost::test_tools::tolerance(1e-3));
    BOOST_TEST(outcome.extras.ensemble->chosen.members.size() == 10u);
}

BOOST_AUTO_TEST_CASE(a_deadline_with_an_ensemble_is_refused_with_one_line)
{
    Mission mission = ensembleMission();
    mission.arriveBy = 20000.0;
    try
    {
        planOnEnsemble(mission);
        BOOST_FAIL("expected an InputError");
    }
    catch (const std::exception &e)
    {
        const std::string what = e.what();
        BOOST_TEST(what.find('\n') == std::string::npos);
        BOOST_TEST(what.find("deadline") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(the_mean_of_members_corrected_at_the_same_dives_is_their_pointwise_mean)
{
    // Each member corrected by its own innovations at the same two dives, as the closed loop with assimilation
    // corrects an ensemble; the closed form must equal the average of the members' own look-ups.
    const std::vector<double> weights{1.0, 0.0, 2.0, 1.0};
    std::vector<FlowFieldPtr> members;
    for (std::size_t k = 0; k < weights.size(); ++k)
    {
        const Eigen::Vector2d c = clusterMean + offsets[k];
        std::vector<CurrentObservation> dives{{{2000.0, 4000.0}, 3600.0, {0.1 * static_cast<double>(k), -0.05}},
                                              {{9000.0, 1000.0}, 20000.0, {-0.02, 0.03 * static_cast<double>(k)}}};
        members.push_back(std::make_shared<CorrectedFlow>(
            makeAnalyticFlow("uniform", {{"velocity", {c.x(), c.y(), 0.0}}}), std::move(dives)));
    }
    const FlowFieldPtr mean = ensembleMean(members, weights);
    BOOST_TEST(dynamic_cast<const CorrectedFlow *>(mean.get()) != nullptr);
    for (const Eigen::Vector3d p :
         {Eigen::Vector3d(0, 0, 100), Eigen::Vector3d(2500, 3500, 300), Eigen::Vector3d(8000, 2000, 600)})
        for (double t : {0.0, 5000.0, 40000.0})
        {
            Eigen::Vector3d expected = Eigen::Vector3d::Zero();
            for (std::size_t k = 0; k < members.size(); ++k)
                expected += weights[k] / 4.0 * members[k]->velocity(p, t);
            BOOST_TEST((mean->velocity(p, t) - expected).norm() <= 1e-12);
        }
    // Members corrected at other dives are averaged look-up by look-up, to the same definition.
    members[1] =
        std::make_shared<CorrectedFlow>(members[1], std::vector<CurrentObservation>{{{0.0, 0.0}, 0.0, {0.2, 0.2}}});
    const FlowFieldPtr other = ensembleMean(members, std::vector<double>(4, 1.0));
    BOOST_TEST(dynamic_cast<const CorrectedFlow *>(other.get()) == nullptr);
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (const FlowFieldPtr &m : members)
        expected += 0.25 * m->velocity(Eigen::Vector3d(100, 200, 300), 700.0);
    BOOST_TEST((other->velocity(Eigen::Vector3d(100, 200, 300), 700.0) - expected).norm() <= 1e-12);
}
