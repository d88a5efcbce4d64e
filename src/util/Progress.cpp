#include "ompl_glider/util/Progress.hpp"
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::atomic<bool> &quietFlag()
            {
                static std::atomic<bool> flag{false};
                return flag;
            }

            constexpr int barWidth = 30;
        }  // namespace

        ProgressOptions::ProgressOptions() : quiet(Progress::defaultQuiet()) {}

        void Progress::setDefaultQuiet(bool quiet)
        {
            quietFlag().store(quiet);
        }

        bool Progress::defaultQuiet()
        {
            return quietFlag().load();
        }

        std::string Progress::formatDuration(double seconds)
        {
            if (!std::isfinite(seconds) || seconds < 0.0)
                return "?";
            const auto total = static_cast<long long>(std::llround(seconds));
            const long long h = total / 3600, m = (total / 60) % 60, s = total % 60;
            std::ostringstream os;
            if (h > 0)
                os << h << ':' << std::setw(2) << std::setfill('0') << m;
            else
                os << m;
            os << ':' << std::setw(2) << std::setfill('0') << s;
            return os.str();
        }

        Progress::Progress(std::string label, std::uint64_t total, const ProgressOptions &options)
            : label_(std::move(label)), total_(total), options_(options), start_(Clock::now())
        {
            out_ = options_.out ? options_.out : &std::cerr;
            bar_ = options_.style == ProgressStyle::Bar ||
                   (options_.style == ProgressStyle::Automatic && out_ == &std::cerr && isatty(STDERR_FILENO));
            if (options_.quiet)
                nextCheck_.store(UINT64_MAX, std::memory_order_relaxed);
        }

        Progress::~Progress()
        {
            finish();
        }

        void Progress::setTotal(std::uint64_t total)
        {
            total_.store(total, std::memory_order_relaxed);
        }

        void Progress::check(std::uint64_t done)
        {
            std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
            if (!lock.owns_lock() || finished_)
                return;
            clockReadings_.fetch_add(1, std::memory_order_relaxed);
            const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
            const double interval = bar_ ? options_.barIntervalS : options_.lineIntervalS;

            // Re-aim the next clock reading at about a tenth of the redraw interval from now, at the current rate;
            // growth is capped so that a burst of fast ticks cannot push the next reading far past a slow phase.
            const double period = std::max(interval / 10.0, 1e-3);
            const double dt = elapsed - lastCheck_;
            const std::uint64_t units = done > lastCheckCount_ ? done - lastCheckCount_ : 1;
            const double wanted = dt > 0.0 ? units * period / dt : 2.0 * units;
            const double step = std::clamp(wanted, 1.0, 4.0 * units);
            nextCheck_.store(done + static_cast<std::uint64_t>(step), std::memory_order_relaxed);
            lastCheck_ = elapsed;
            lastCheckCount_ = done;

            if (elapsed - lastDraw_ >= interval)
            {
                draw(done, elapsed, false);
                lastDraw_ = elapsed;
            }
        }

        void Progress::draw(std::uint64_t done, double elapsed, bool final)
        {
            const std::uint64_t total = total_.load(std::memory_order_relaxed);
            std::ostringstream os;
            os << label_;
            if (total > 0)
            {
                const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
                if (bar_)
                {
                    const int filled = static_cast<int>(fraction * barWidth);
                    os << " [" << std::string(filled, '#') << std::string(barWidth - filled, '-') << ']';
                }
                else
                    os << ':';
                os << ' ' << std::fixed << std::setprecision(1) << std::setw(5) << 100.0 * fraction << "% " << done
                   << '/' << total;
                if (final)
                    os << " in " << formatDuration(elapsed);
                else
                {
                    const double eta = done > 0 ? elapsed * (1.0 - fraction) / fraction : -1.0;
                    os << ", " << formatDuration(elapsed) << " elapsed, ETA " << formatDuration(eta);
                }
            }
            else
            {
                const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
                os << ": " << done << " done, " << std::fixed << std::setprecision(rate < 10.0 ? 2 : 0) << rate
                   << "/s, " << formatDuration(elapsed) << (final ? " total" : " elapsed");
            }
            std::string line = os.str();
            if (bar_)
            {
                // Pad over the remains of a longer previous line, which \r alone does not erase.
                const std::size_t width = line.size();
                if (width < lastWidth_)
                    line += std::string(lastWidth_ - width, ' ');
                lastWidth_ = width;
                *out_ << '\r' << line << (final ? "\n" : "") << std::flush;
            }
            else
                *out_ << line << '\n' << std::flush;
            drawn_ = true;
        }

        void Progress::finish()
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (finished_)
                return;
            finished_ = true;
            nextCheck_.store(UINT64_MAX, std::memory_order_relaxed);
            if (options_.quiet)
                return;
            const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
            // Work too short to have been drawn stays silent; anything that showed progress ends with a summary.
            if (drawn_ || (bar_ && elapsed >= options_.barIntervalS))
                draw(count_.load(std::memory_order_relaxed), elapsed, true);
        }
    }  // namespace glider
}  // namespace ompl
