#define BOOST_TEST_MODULE test_plots_runner
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include "ompl_glider/io/Plots.hpp"

using namespace ompl::glider;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(a_result_gets_its_figures_next_to_it)
{
    const fs::path dir = fs::temp_directory_path() / "ompl_glider_test_plots_runner";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path data = fs::path(OMPL_GLIDER_SOURCE_DIR) / "tests" / "data";
    fs::copy_file(data / "geo_result.json", dir / "result.json");
    fs::copy_file(data / "flow_samples.json", dir / "flow_samples.json");
    const PlotOutcome outcome = plotResult((dir / "result.json").string(), dir.string());
    if (!outcome.available)
    {
        // Without matplotlib the plan must still succeed; the message says why there are no pictures.
        BOOST_TEST_MESSAGE(outcome.message);
        BOOST_CHECK(outcome.message.find("plots skipped") == 0);
        return;
    }
    BOOST_CHECK_MESSAGE(outcome.ok, outcome.message);
    BOOST_CHECK_EQUAL(outcome.files.size(), 3u);
    for (const char *name : {"top_view.png", "view_3d.png", "depth_profile.png"})
        BOOST_CHECK_MESSAGE(fs::file_size(dir / name) > 20000, name);
    fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(a_bad_result_is_a_one_line_failure_not_an_exception)
{
    const fs::path dir = fs::temp_directory_path() / "ompl_glider_test_plots_runner_bad";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const PlotOutcome outcome = plotResult((dir / "missing.json").string(), dir.string());
    if (outcome.available)
    {
        BOOST_CHECK(!outcome.ok);
        BOOST_CHECK(outcome.message.find("missing.json") != std::string::npos);
        BOOST_CHECK(outcome.message.find('\n') == std::string::npos);
    }
    fs::remove_all(dir);
}
