#include "ompl_glider/util/Interrupt.hpp"

#include <atomic>
#include <csignal>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            // Lock-free atomics are the only state a signal handler may touch besides volatile sig_atomic_t.
            std::atomic<bool> requested{false};
            static_assert(std::atomic<bool>::is_always_lock_free, "the interrupt flag must be usable in a handler");

            extern "C" void onSignal(int /*signal*/)
            {
                requested.store(true, std::memory_order_relaxed);
            }
        }  // namespace

        void installInterruptHandler()
        {
            struct sigaction action = {};
            action.sa_handler = onSignal;
            sigemptyset(&action.sa_mask);
            // SA_RESETHAND: the second Ctrl-C kills as usual. No SA_RESTART is needed: the planners poll the flag.
            action.sa_flags = SA_RESETHAND;
            sigaction(SIGINT, &action, nullptr);
            sigaction(SIGTERM, &action, nullptr);
        }

        bool interruptRequested()
        {
            return requested.load(std::memory_order_relaxed);
        }

        void requestInterrupt()
        {
            requested.store(true, std::memory_order_relaxed);
        }

        void clearInterrupt()
        {
            requested.store(false, std::memory_order_relaxed);
        }
    }  // namespace glider
}  // namespace ompl
