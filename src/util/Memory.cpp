#include "ompl_glider/util/Memory.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::atomic<double> limitMb{0.0};

            std::string megabytes(double bytes)
            {
                char buffer[64];
                std::snprintf(buffer, sizeof buffer, "%.0f MB", bytes / (1024.0 * 1024.0));
                return buffer;
            }
        }  // namespace

        void setMemoryLimitMb(double megabytes)
        {
            limitMb.store(megabytes > 0.0 ? megabytes : 0.0);
        }

        double memoryLimitMb()
        {
            return limitMb.load();
        }

        std::size_t availableMemoryBytes()
        {
            std::ifstream in("/proc/meminfo");
            std::string line;
            while (std::getline(in, line))
            {
                std::istringstream fields(line);
                std::string key;
                std::size_t kilobytes = 0;
                if (fields >> key >> kilobytes && key == "MemAvailable:")
                    return kilobytes * 1024;
            }
            return 0;
        }

        std::size_t memoryBudgetBytes()
        {
            const std::size_t available = availableMemoryBytes();
            const double limit = memoryLimitMb();
            if (limit <= 0.0)
                return available;
            const auto limitBytes = static_cast<std::size_t>(limit * 1024.0 * 1024.0);
            return available == 0 ? limitBytes : std::min(available, limitBytes);
        }

        void checkMemoryEstimate(const std::string &what, double bytes, const std::string &hint)
        {
            const std::size_t budget = memoryBudgetBytes();
            if (budget == 0 || bytes <= static_cast<double>(budget))
                return;
            const double limit = memoryLimitMb();
            const bool byLimit = limit > 0.0 && limit * 1024.0 * 1024.0 <= static_cast<double>(availableMemoryBytes());
            throw InputError(what + " needs about " + megabytes(bytes) + ", more than " +
                             (byLimit ? "the memory limit of " + megabytes(static_cast<double>(budget)) +
                                            " (benchmark.memory_limit_mb)"
                                      : "the " + megabytes(static_cast<double>(budget)) + " of memory available") +
                             "; " + hint);
        }
    }  // namespace glider
}  // namespace ompl
