#include "ompl_glider/planners/Sawtooth.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** \brief The number closest to x, if x is a whole number (to rounding). */
            std::optional<long> wholeNumber(double x)
            {
                const double r = std::round(x);
                if (std::abs(x - r) > 1e-9 * std::max(1.0, std::abs(x)))
                    return std::nullopt;
                return static_cast<long>(r);
            }
        }  // namespace

        SawtoothBaseline::SawtoothBaseline(const TrimShooter &shooter, const PlanBuilder &builder,
                                           const VehicleState &start, const VehicleState &goal, double departureTime)
            : shooter_(shooter),
              builder_(builder),
              start_(start),
              goal_(goal),
              departureTime_(departureTime),
              length_((goal.position - start.position).head<2>().norm())
        {
            if (!(length_ > 0.0))
                throw std::invalid_argument("SawtoothBaseline: start and goal share a horizontal position");
        }

        double SawtoothBaseline::shallowestDepth(double cyclesPerKm) const
        {
            const double halfCycle = 1000.0 / (2.0 * cyclesPerKm);
            return halfCycle * std::tan(shooter_.model().glideAngleMin());
        }

        SawtoothResult SawtoothBaseline::make(double cyclesPerKm, double depth) const
        {
            SawtoothResult result;
            result.cyclesPerKm = cyclesPerKm;
            result.depth = depth;
            const auto cycles = wholeNumber(cyclesPerKm * length_ / 1000.0);
            if (!cycles || *cycles < 1)
                throw std::invalid_argument("SawtoothBaseline: " + std::to_string(cyclesPerKm) +
                                            " cycles/km is not a whole number of cycles over the track");
            const long turns = 2 * *cycles;
            std::vector<VehicleState> nodes{start_};
            std::vector<PlanLeg> legs;
            for (long k = 1; k <= turns; ++k)
            {
                const VehicleState &from = nodes.back();
                const double s = static_cast<double>(k) / static_cast<double>(turns);
                Shot shot;
                VehicleState to;
                if (k == turns)
                {
                    to = goal_;
                    shot = shooter_.shoot(from, goal_, departureTime_);
                }
                else
                {
                    to.position.head<2>() =
                        start_.position.head<2>() + s * (goal_.position.head<2>() - start_.position.head<2>());
                    to.position.z() = start_.position.z() + (k % 2 == 1 ? depth : 0.0);
                    shot = shooter_.shoot(from, to.position, departureTime_);
                    to.attitude = shot.trim;
                }
                if (!shot.feasible())
                {
                    result.reason = std::string("leg ") + std::to_string(k) + ": " + toString(shot.status);
                    return result;
                }
                legs.push_back({shot.trim, shot.duration});
                nodes.push_back(to);
            }
            result.plan = builder_.build(nodes, legs, departureTime_);
            result.plan.solved = true;
            result.plan.planner = "sawtooth";
            result.feasible = true;
            return result;
        }

        std::vector<SawtoothResult> SawtoothBaseline::table(const SawtoothTableSettings &settings) const
        {
            std::vector<SawtoothResult> rows;
            for (double f : settings.cyclesPerKm)
            {
                // A hair deeper than the limit, so that rounding cannot push the glide angle below gamma_min.
                const double shallowest = shallowestDepth(f) * (1.0 + 1e-9);
                for (double d = shallowest; d <= settings.maxDepth + 1e-9; d += settings.depthStep)
                    rows.push_back(make(f, d));
                if (!settings.grid)
                    continue;
                const double dx = settings.grid->x();
                const double dz = settings.grid->y();
                const auto cycles = wholeNumber(f * length_ / 1000.0);
                if (!cycles || !wholeNumber(length_ / (2.0 * *cycles * dx)))
                    continue;
                for (double d = std::ceil(shallowest / dz - 1e-9) * dz; d <= settings.maxDepth + 1e-9; d += dz)
                {
                    SawtoothResult row = make(f, d);
                    row.onGrid = true;
                    rows.push_back(std::move(row));
                }
            }
            return rows;
        }

        double inversionLowerBound(const GliderModel &model, const EnergyCoefficients &coefficients, double length)
        {
            return coefficients.etaPump * model.params().g * model.params().mbMax * 0.5 * length *
                   std::tan(model.glideAngleMin());
        }

        std::optional<SawtoothResult> cheapestSawtooth(const std::vector<SawtoothResult> &table, bool onGridOnly)
        {
            std::optional<SawtoothResult> best;
            for (const SawtoothResult &row : table)
            {
                if (!row.feasible || (onGridOnly && !row.onGrid))
                    continue;
                if (!best || row.plan.energy.total() < best->plan.energy.total())
                    best = row;
            }
            return best;
        }

        std::string formatSawtoothTable(const std::vector<SawtoothResult> &table)
        {
            std::string out = "cycles/km  depth_m  grid  energy_J  (buoyancy, moving_mass, heading, hotel)\n";
            char line[200];
            for (const SawtoothResult &row : table)
            {
                if (row.feasible)
                {
                    const EnergyBreakdown &e = row.plan.energy;
                    std::snprintf(line, sizeof line, "%9.0f  %7.3f  %4s  %8.4f  (%.4f, %.4f, %.4f, %.4f)\n",
                                  row.cyclesPerKm, row.depth, row.onGrid ? "yes" : "no", e.total(), e.buoyancy,
                                  e.movingMass, e.heading, e.hotel);
                }
                else
                    std::snprintf(line, sizeof line, "%9.0f  %7.3f  %4s  infeasible (%s)\n", row.cyclesPerKm, row.depth,
                                  row.onGrid ? "yes" : "no", row.reason.c_str());
                out += line;
            }
            return out;
        }
    }  // namespace glider
}  // namespace ompl
