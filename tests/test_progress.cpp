#define BOOST_TEST_MODULE test_progress
#include <boost/test/unit_test.hpp>
#include <sstream>
#include <thread>
#include <vector>
#include "ompl_glider/util/Progress.hpp"

using namespace ompl::glider;

namespace
{
    ProgressOptions to(std::ostringstream &os, ProgressStyle style)
    {
        ProgressOptions options;
        options.quiet = false;
        options.out = &os;
        options.style = style;
        options.barIntervalS = 0.01;
        options.lineIntervalS = 0.02;
        return options;
    }

    // Slow ticks, so that the clock is read and lines are due several times.
    void slowWork(Progress &progress, int ticks)
    {
        for (int i = 0; i < ticks; ++i)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            progress.tick();
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(durations_are_formatted_like_a_clock)
{
    BOOST_CHECK_EQUAL(Progress::formatDuration(5.0), "0:05");
    BOOST_CHECK_EQUAL(Progress::formatDuration(63.4), "1:03");
    BOOST_CHECK_EQUAL(Progress::formatDuration(3723.0), "1:02:03");
    BOOST_CHECK_EQUAL(Progress::formatDuration(-1.0), "?");
}

BOOST_AUTO_TEST_CASE(lines_show_percentage_eta_and_a_final_summary)
{
    std::ostringstream os;
    {
        Progress progress("shots", 100, to(os, ProgressStyle::Lines));
        slowWork(progress, 100);
    }
    const std::string text = os.str();
    BOOST_TEST_MESSAGE(text);
    BOOST_CHECK(text.find('\r') == std::string::npos);
    BOOST_CHECK(text.find("shots:") == 0);
    BOOST_CHECK(text.find("ETA") != std::string::npos);
    BOOST_CHECK(text.find("100.0% 100/100 in ") != std::string::npos);
    BOOST_CHECK(text.back() == '\n');
}

BOOST_AUTO_TEST_CASE(bar_redraws_in_place_and_ends_the_line)
{
    std::ostringstream os;
    {
        Progress progress("graph", 50, to(os, ProgressStyle::Bar));
        slowWork(progress, 50);
    }
    const std::string text = os.str();
    BOOST_CHECK(text.find('\r') != std::string::npos);
    BOOST_CHECK(text.find("[##############################]") != std::string::npos);
    BOOST_CHECK_EQUAL(std::count(text.begin(), text.end(), '\n'), 1);
    BOOST_CHECK(text.back() == '\n');
}

BOOST_AUTO_TEST_CASE(unknown_total_reports_count_and_rate)
{
    std::ostringstream os;
    {
        Progress progress("expansion", 0, to(os, ProgressStyle::Lines));
        slowWork(progress, 30);
    }
    BOOST_CHECK(os.str().find("30 done") != std::string::npos);
    BOOST_CHECK(os.str().find("/s") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(quiet_prints_nothing_and_never_reads_the_clock)
{
    std::ostringstream os;
    ProgressOptions options = to(os, ProgressStyle::Lines);
    options.quiet = true;
    Progress progress("quiet", 10, options);
    slowWork(progress, 20);
    progress.finish();
    BOOST_CHECK(os.str().empty());
    BOOST_CHECK_EQUAL(progress.clockReadings(), 0u);
    BOOST_CHECK_EQUAL(progress.count(), 20u);
}

BOOST_AUTO_TEST_CASE(default_quiet_applies_to_new_options)
{
    Progress::setDefaultQuiet(true);
    BOOST_CHECK(ProgressOptions().quiet);
    Progress::setDefaultQuiet(false);
    BOOST_CHECK(!ProgressOptions().quiet);
}

BOOST_AUTO_TEST_CASE(short_work_in_lines_mode_stays_silent)
{
    std::ostringstream os;
    ProgressOptions options = to(os, ProgressStyle::Lines);
    options.lineIntervalS = 60.0;
    {
        Progress progress("fast", 1000, options);
        for (int i = 0; i < 1000; ++i)
            progress.tick();
    }
    BOOST_CHECK(os.str().empty());
}

BOOST_AUTO_TEST_CASE(fast_ticks_read_the_clock_rarely)
{
    std::ostringstream os;
    ProgressOptions options = to(os, ProgressStyle::Lines);
    options.lineIntervalS = 1.0;
    Progress progress("hot", 0, options);
    const std::uint64_t ticks = 20000000;
    for (std::uint64_t i = 0; i < ticks; ++i)
        progress.tick();
    BOOST_TEST_MESSAGE("clock readings: " << progress.clockReadings());
    BOOST_CHECK_EQUAL(progress.count(), ticks);
    // About ten readings per second of work plus the geometric ramp-up from the first tick.
    BOOST_CHECK_LT(progress.clockReadings(), 2000u);
    BOOST_CHECK_GT(progress.clockReadings(), 0u);
}

BOOST_AUTO_TEST_CASE(ticks_from_many_threads_are_all_counted)
{
    std::ostringstream os;
    Progress progress("parallel", 4000000, to(os, ProgressStyle::Lines));
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k)
        threads.emplace_back(
            [&]
            {
                for (int i = 0; i < 1000000; ++i)
                    progress.tick();
            });
    for (auto &t : threads)
        t.join();
    progress.finish();
    BOOST_CHECK_EQUAL(progress.count(), 4000000u);
}

BOOST_AUTO_TEST_CASE(batched_ticks_all_arrive_when_the_batches_end)
{
    std::ostringstream os;
    Progress progress("batched", 0, to(os, ProgressStyle::Lines));
    std::vector<std::thread> threads;
    for (int k = 0; k < 2; ++k)
        threads.emplace_back(
            [&]
            {
                ProgressBatch batch(progress, 100);
                for (int i = 0; i < 12345; ++i)
                    batch.tick();
                // 123 full batches have been passed on; the last 45 ticks wait for the destructor.
                BOOST_CHECK_GE(progress.count(), 12300u);
            });
    for (auto &t : threads)
        t.join();
    BOOST_CHECK_EQUAL(progress.count(), 2u * 12345u);
}
