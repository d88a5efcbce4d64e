// libFuzzer target: the scenario loader (YAML). Every input must either load into a scenario with finite start and
// goal inside its bounds, or be refused with a one-line InputError naming the file. Relative data paths resolve
// against the source tree's scenarios/ directory, so seeds can name the bundled forecasts.
#include <cstddef>
#include <cstdint>
#include <string>
#include "FuzzSupport.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/util/Error.hpp"

namespace fz = ompl::glider::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    const std::string source = "fuzz.yaml";
    try
    {
        const ompl::glider::Scenario scenario =
            ompl::glider::loadScenarioFromString(text, source, OMPL_GLIDER_SOURCE_DIR "/scenarios");
        if (!scenario.start.position.allFinite() || !scenario.goal.position.allFinite())
            fz::fail("accepted a non-finite start or goal");
        if (!(scenario.planner.timeLimit > 0.0))
            fz::fail("accepted a non-positive time limit");
    }
    catch (const ompl::glider::InputError &e)
    {
        fz::checkOneLine(e.what(), source);
    }
    return 0;
}
