// Every public header compiles on its own and the basic plan bookkeeping holds.
#define BOOST_TEST_MODULE headers
#include <boost/test/unit_test.hpp>
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"
#include "ompl_glider/util/AtomicFile.hpp"
#include "ompl_glider/util/Error.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace ompl::glider;

BOOST_AUTO_TEST_CASE(plan_counts_inversions_and_length)
{
    Plan plan;
    PlanWaypoint a, b, c;
    a.state.attitude.ballast = 2.0;
    b.t = 10.0;
    b.state.attitude.ballast = 0.0;
    c.t = 30.0;
    c.state.attitude.ballast = 2.0;
    plan.waypoints = {a, b, c};
    PlanSegment s0, s1;
    s0.trim.ballast = 2.0;
    s1.trim.ballast = 0.0;
    plan.segments = {s0, s1};
    plan.trajectory = {{0.0, {0, 0, 0}}, {10.0, {3, 4, 0}}, {30.0, {3, 4, 12}}};
    BOOST_TEST(plan.duration() == 30.0);
    BOOST_TEST(plan.inversions() == 2);
    BOOST_TEST(plan.length() == 17.0);
}

BOOST_AUTO_TEST_CASE(atomic_write_replaces_whole_file)
{
    const std::string path = std::string(OMPL_GLIDER_BINARY_DIR) + "/atomic_test/out.txt";
    writeFileAtomically(path, "first");
    writeFileAtomically(path, "second");
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    BOOST_TEST(ss.str() == "second");
    BOOST_CHECK_THROW(writeFileAtomically("/proc/definitely/not/here.txt", "x"), InputError);
}
