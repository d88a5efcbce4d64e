#ifndef OMPL_GLIDER_UTIL_ERROR_
#define OMPL_GLIDER_UTIL_ERROR_

#include <stdexcept>
#include <string>

namespace ompl
{
    namespace glider
    {
        /** \brief \a message with control characters (a newline in a quoted key, a tab in a value) written as
            \xNN, so that a message quoting user input stays one line. */
        std::string printableMessage(const std::string &message);

        /** \brief Bad user input (a file, a key, a value). The command reports what() as one line and exits 1. The
            message already says where: "FILE:LINE: key 'x': problem". Control characters from the input are escaped
            (printableMessage), so every message is one line whatever it quotes. */
        class InputError : public std::runtime_error
        {
        public:
            /** \brief The message, escaped. */
            explicit InputError(const std::string &message) : std::runtime_error(printableMessage(message)) {}
        };

        /** \brief A query outside the valid extent of a data set, e.g. a time beyond the forecast window. */
        class OutOfDomainError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
        };
    }  // namespace glider
}  // namespace ompl

#endif
