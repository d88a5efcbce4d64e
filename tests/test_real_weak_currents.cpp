// Glider missions planned by TrimFMT where the real forecasts of data/real/ (data/README.md) have weak currents,
// as most of the ocean does (issue 14): with the scenario's params and with none, several seeds, each plan solved,
// consistent, ending within the goal's tolerance and costing no less than the planner's energy bound. Its own
// executable, so that these long missions (tens of hours of flight, shots of up to three hours) have ctest's time
// limit to themselves.
#define BOOST_TEST_MODULE test_real_weak_currents
#include <boost/test/unit_test.hpp>
#include "RealMissionSupport.hpp"

BOOST_AUTO_TEST_CASE(trim_fmt_plans_the_abyssal_and_midwater_missions_with_their_params_and_with_none)
{
    // With its params a run ends after its first refinement; with none it runs to the limit, which leaves its first
    // batch (shots of up to 3.2 h of flight) room on a loaded two-core machine.
    for (const char *file : {"real_hycom_hatteras_abyssal_glider.yaml", "real_hycom_hatteras_midwater_glider.yaml"})
        for (unsigned long seed = 1; seed <= 3; ++seed)
        {
            realMission::requireSolvedMission(file, true, seed, 120.0);
            realMission::requireSolvedMission(file, false, seed, 60.0);
        }
}
