#ifndef OMPL_GLIDER_UTIL_MEMORY_
#define OMPL_GLIDER_UTIL_MEMORY_

#include <cstddef>
#include <string>

namespace ompl
{
    namespace glider
    {
        /** \brief Set the process's memory limit (MB; <= 0 = none beyond the machine's available memory), e.g. from
            benchmark.memory_limit_mb. Planners refuse, before allocating, a graph or sample count whose estimate
            exceeds memoryBudgetBytes(). */
        void setMemoryLimitMb(double megabytes);

        /** \brief The limit set by setMemoryLimitMb() (MB), or 0 if none. */
        double memoryLimitMb();

        /** \brief Memory the system can give without swapping (MemAvailable of /proc/meminfo, bytes), or 0 when
            unknown. */
        std::size_t availableMemoryBytes();

        /** \brief The smaller of the set limit and the available memory (bytes); 0 if neither is known. */
        std::size_t memoryBudgetBytes();

        /** \brief Throw InputError "WHAT needs about X MB, more than ... MB; HINT" if \a bytes exceeds
            memoryBudgetBytes(). Call before the allocation it estimates. */
        void checkMemoryEstimate(const std::string &what, double bytes, const std::string &hint);
    }  // namespace glider
}  // namespace ompl

#endif
