// Shared by the libFuzzer targets: what counts as a finding.
#ifndef OMPL_GLIDER_TESTS_FUZZ_FUZZ_SUPPORT_
#define OMPL_GLIDER_TESTS_FUZZ_FUZZ_SUPPORT_

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ompl
{
    namespace glider
    {
        namespace fuzz
        {
            /** \brief Report a finding and abort, so that libFuzzer saves the input as a crash. */
            [[noreturn]] inline void fail(const std::string &what)
            {
                std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
                std::abort();
            }

            /** \brief A user-facing error must be one line that says where: a loader's message never spans lines
                (the command prints it as one) and is never empty. */
            inline void checkOneLine(const std::string &message, const std::string &source)
            {
                if (message.empty())
                    fail("empty error message");
                if (message.find('\n') != std::string::npos)
                    fail("multi-line error message: " + message);
                if (message.find(source) == std::string::npos)
                    fail("error message does not name '" + source + "': " + message);
            }
        }  // namespace fuzz
    }      // namespace glider
}  // namespace ompl

#endif
