#ifndef OMPL_GLIDER_UTIL_PROGRESS_
#define OMPL_GLIDER_UTIL_PROGRESS_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <string>

namespace ompl
{
    namespace glider
    {
        /** \brief How a Progress draws itself. */
        enum class ProgressStyle
        {
            /** \brief A bar when the stream is stderr and stderr is a terminal, plain lines otherwise. */
            Automatic,
            /** \brief A bar redrawn in place with carriage returns. */
            Bar,
            /** \brief Periodic plain lines, for logs and pipes. */
            Lines
        };

        /** \brief Settings of a Progress. */
        struct ProgressOptions
        {
            /** \brief Print nothing at all. Defaults to Progress::defaultQuiet(). */
            bool quiet;
            /** \brief Bar or lines. */
            ProgressStyle style{ProgressStyle::Automatic};
            /** \brief Where to print; nullptr means std::cerr. */
            std::ostream *out{nullptr};
            /** \brief Seconds between redraws of the bar. */
            double barIntervalS{0.1};
            /** \brief Seconds between plain lines; work that ends sooner prints nothing. */
            double lineIntervalS{5.0};

            /** \brief Defaults, quiet as set by Progress::setDefaultQuiet. */
            ProgressOptions();
        };

        /** \brief Progress of long work (graph building, shooting, expansion) on stderr: a bar with percentage and
            ETA on a terminal, periodic plain lines otherwise. tick() is safe to call from many threads and costs
            one relaxed atomic add and one relaxed load; the clock is read only when the count passes a threshold
            that is re-aimed after each reading so that readings happen about ten times per redraw interval. */
        class Progress
        {
        public:
            /** \brief Start reporting \a label over \a total units of work (0 = unknown total: count and rate only). */
            Progress(std::string label, std::uint64_t total, const ProgressOptions &options = ProgressOptions());
            /** \brief Calls finish(). */
            ~Progress();
            Progress(const Progress &) = delete;
            Progress &operator=(const Progress &) = delete;

            /** \brief Count \a n units of work done. */
            void tick(std::uint64_t n = 1)
            {
                const std::uint64_t done = count_.fetch_add(n, std::memory_order_relaxed) + n;
                if (done >= nextCheck_.load(std::memory_order_relaxed))
                    check(done);
            }

            /** \brief Change the total (e.g. once the number of edges is known). */
            void setTotal(std::uint64_t total);
            /** \brief Units done so far. */
            std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
            /** \brief How often the clock has been read so far (for tests and benchmarks of the overhead). */
            std::uint64_t clockReadings() const { return clockReadings_.load(std::memory_order_relaxed); }
            /** \brief Print the final state (once; later calls do nothing). */
            void finish();

            /** \brief Set the default of ProgressOptions::quiet, e.g. from a command's --quiet flag. */
            static void setDefaultQuiet(bool quiet);
            /** \brief The default of ProgressOptions::quiet. */
            static bool defaultQuiet();

            /** \brief "1:02:03" or "2:03" for a number of seconds. */
            static std::string formatDuration(double seconds);

        private:
            using Clock = std::chrono::steady_clock;
            void check(std::uint64_t done);
            void draw(std::uint64_t done, double elapsed, bool final);

            std::string label_;
            std::atomic<std::uint64_t> total_;
            ProgressOptions options_;
            bool bar_;
            std::ostream *out_;
            Clock::time_point start_;
            std::atomic<std::uint64_t> count_{0};
            std::atomic<std::uint64_t> nextCheck_{1};
            std::atomic<std::uint64_t> clockReadings_{0};
            std::mutex mutex_;
            double lastDraw_{0.0};
            double lastCheck_{0.0};
            std::uint64_t lastCheckCount_{0};
            bool drawn_{false};
            bool finished_{false};
            std::size_t lastWidth_{0};
        };
        /** \brief A per-thread batch of ticks for loops whose items take only nanoseconds: counts in a plain
            integer and passes the count to the shared Progress every \a every ticks and on destruction, so that
            threads do not contend for the shared counter's cache line. */
        class ProgressBatch
        {
        public:
            /** \brief Batch ticks for \a progress. */
            explicit ProgressBatch(Progress &progress, std::uint32_t every = 256) : progress_(progress), every_(every)
            {
            }
            /** \brief Flushes the remaining ticks. */
            ~ProgressBatch() { flush(); }
            ProgressBatch(const ProgressBatch &) = delete;
            ProgressBatch &operator=(const ProgressBatch &) = delete;

            /** \brief Count one unit of work. */
            void tick()
            {
                if (++pending_ >= every_)
                    flush();
            }
            /** \brief Pass the pending ticks on now. */
            void flush()
            {
                if (pending_ > 0)
                    progress_.tick(pending_);
                pending_ = 0;
            }

        private:
            Progress &progress_;
            std::uint32_t every_;
            std::uint32_t pending_{0};
        };
    }  // namespace glider
}  // namespace ompl

#endif
