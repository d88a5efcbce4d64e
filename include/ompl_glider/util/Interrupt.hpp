#ifndef OMPL_GLIDER_UTIL_INTERRUPT_
#define OMPL_GLIDER_UTIL_INTERRUPT_

namespace ompl
{
    namespace glider
    {
        /** \brief Make SIGINT (Ctrl-C) and SIGTERM request a clean stop instead of killing the process: planners
            that poll interruptRequested() end their search, keep the best solution so far, and the command writes
            it. A second signal gets the default action, so a stuck run can still be killed. Idempotent. */
        void installInterruptHandler();

        /** \brief True once SIGINT or SIGTERM arrived after installInterruptHandler() (or requestInterrupt()).
            Async-signal-safe and cheap enough to poll in a planner's termination condition. */
        bool interruptRequested();

        /** \brief Request a stop as the signal would (for a caller with its own reason, and for tests). */
        void requestInterrupt();

        /** \brief Forget a request, so that a long-lived process (the Python module, a test) can run again. */
        void clearInterrupt();
    }  // namespace glider
}  // namespace ompl

#endif
