#ifndef OMPL_GLIDER_UTIL_CLOCK_
#define OMPL_GLIDER_UTIL_CLOCK_

#include <chrono>

namespace ompl
{
    namespace glider
    {
        /** \brief Wall-clock seconds since \a begin, on the steady clock every time limit and statistic uses. */
        inline double secondsSince(std::chrono::steady_clock::time_point begin)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        }
    }  // namespace glider
}  // namespace ompl

#endif
