#include "ompl_glider/util/Error.hpp"

#include <cstdio>

namespace ompl
{
    namespace glider
    {
        std::string printableMessage(const std::string &message)
        {
            std::string out;
            out.reserve(message.size());
            for (const char c : message)
            {
                const auto u = static_cast<unsigned char>(c);
                if (u < 0x20 || u == 0x7f)
                {
                    char escaped[8];
                    std::snprintf(escaped, sizeof escaped, "\\x%02X", u);
                    out += escaped;
                }
                else
                    out += c;
            }
            return out;
        }
    }  // namespace glider
}  // namespace ompl
