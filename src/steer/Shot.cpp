#include "ompl_glider/steer/Shot.hpp"

namespace ompl
{
    namespace glider
    {
        const char *toString(ShotStatus status)
        {
            switch (status)
            {
                case ShotStatus::Ok:
                    return "ok";
                case ShotStatus::Unreachable:
                    return "unreachable";
                case ShotStatus::AngleLimits:
                    return "angle_limits";
                case ShotStatus::Collision:
                    return "collision";
                case ShotStatus::BeyondForecast:
                    return "beyond_forecast";
            }
            return "unknown";
        }
    }  // namespace glider
}  // namespace ompl
