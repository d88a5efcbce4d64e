#ifndef OMPL_GLIDER_UTIL_ERROR_
#define OMPL_GLIDER_UTIL_ERROR_

#include <stdexcept>
#include <string>

namespace ompl
{
    namespace glider
    {
        /** \brief Bad user input (a file, a key, a value). The command reports what() as one line and exits 1. The
            message already says where: "FILE:LINE: key 'x': problem". */
        class InputError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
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
