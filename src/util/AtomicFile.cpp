#include "ompl_glider/util/AtomicFile.hpp"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        void writeFileAtomically(const std::string &path, const std::string &contents)
        {
            namespace fs = std::filesystem;
            const fs::path target(path);
            std::error_code ec;
            if (target.has_parent_path())
            {
                fs::create_directories(target.parent_path(), ec);
                if (ec)
                    throw InputError(path + ": cannot create directory: " + ec.message());
            }
            // The temporary lives beside the target so that rename() stays within one file system (atomic).
            const std::string temporary = path + ".tmp." + std::to_string(::getpid());
            {
                std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
                if (!out)
                    throw InputError(path + ": cannot write: " + std::strerror(errno));
                out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
                out.flush();
                if (!out)
                {
                    std::remove(temporary.c_str());
                    throw InputError(path + ": write failed: " + std::strerror(errno));
                }
            }
            if (std::rename(temporary.c_str(), path.c_str()) != 0)
            {
                const std::string reason = std::strerror(errno);
                std::remove(temporary.c_str());
                throw InputError(path + ": cannot rename into place: " + reason);
            }
        }
    }  // namespace glider
}  // namespace ompl
