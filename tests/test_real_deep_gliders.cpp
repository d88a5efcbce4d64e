// 1000 m gliders on the real forecasts of data/real/ (data/README.md) in the weak water within their depth rating:
// a Slocum G2 and a Seaglider 25 km east at 700-950 m off Cape Hatteras (HYCOM) and a Slocum G2 98 km across the
// Rockall Trough at 50-950 m (GLORYS12). TrimFMT used to stop with no chain of feasible shots to the goal on the first
// two and with an unfinished first batch on the third (issue 14); its glide chains give a first plan within a second.
// With the scenario's params and with none, two seeds: each plan solved, consistent, ending within the goal's
// tolerance and costing no less than the planner's energy bound. Its own executable, beside test_real_weak_currents,
// so that ctest runs the two in parallel.
#define BOOST_TEST_MODULE test_real_deep_gliders
#include <boost/test/unit_test.hpp>
#include "RealMissionSupport.hpp"

BOOST_AUTO_TEST_CASE(trim_fmt_plans_1000_m_gliders_in_weak_currents_with_their_params_and_with_none)
{
    for (const char *file : {"real_hycom_hatteras_deep_slocum.yaml", "real_hycom_hatteras_deep_seaglider.yaml",
                             "real_glorys_rockall_slocum.yaml"})
        for (unsigned long seed = 1; seed <= 2; ++seed)
        {
            realMission::requireSolvedMission(file, true, seed, 20.0);
            realMission::requireSolvedMission(file, false, seed, 20.0);
        }
}
