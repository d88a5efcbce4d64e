#ifndef OMPL_GLIDER_UTIL_ATOMIC_FILE_
#define OMPL_GLIDER_UTIL_ATOMIC_FILE_

#include <string>

namespace ompl
{
    namespace glider
    {
        /** \brief Write \a contents to \a path through a temporary file in the same directory and a rename, so that
            a reader sees the old file or the new one, never a torn one. Creates missing parent directories. Throws
            InputError naming the path on failure. */
        void writeFileAtomically(const std::string &path, const std::string &contents);
    }  // namespace glider
}  // namespace ompl

#endif
