#include "ompl_glider/steer/Sawtooth.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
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

            ShooterSettings unlimitedChanges(ShooterSettings settings)
            {
                settings.maxGlideChange = 4.0 * M_PI;
                settings.maxHeadingChange = 4.0 * M_PI;
                return settings;
            }
        }  // namespace

        SawtoothBaseline::SawtoothBaseline(const TrimShooter &shooter, const PlanBuilder &builder,
                                           const VehicleState &start, const VehicleState &goal, double departureTime)
            : shooter_(shooter),
              free_(shooter.model(), shooter.energyModel(), shooter.flow(), shooter.environment(),
                    unlimitedChanges(shooter.settings())),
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

        bool SawtoothBaseline::withinLimits(const Attitude &node, const Attitude &trim) const
        {
            const ShooterSettings &limits = shooter_.settings();
            return std::abs(trim.glideAngle - node.glideAngle) <= limits.maxGlideChange &&
                   std::abs(wrapAngle(trim.heading - node.heading)) <= limits.maxHeadingChange;
        }

        std::optional<Attitude> SawtoothBaseline::turningAttitude(const Attitude &in, const Attitude &out,
                                                                  double depth) const
        {
            const GliderModel &model = shooter_.model();
            const EnergyModel &energy = shooter_.energyModel();
            std::vector<Attitude> candidates{in, out};
            // An inversion from -gamma to +gamma may exceed the glide-change limit; a node attitude in between
            // (0.1 degree steps over the allowed glide angles) makes it two admissible changes.
            const double step = 0.1 * M_PI / 180.0;
            for (double g = model.glideAngleMin(); g <= model.glideAngleMax(); g += step)
                for (double sign : {-1.0, 1.0})
                    candidates.push_back({sign * g, in.heading, model.ballastFor(sign * g)});
            std::optional<Attitude> best;
            double bestCost = std::numeric_limits<double>::infinity();
            for (const Attitude &a : candidates)
            {
                if (!withinLimits(a, in) || !withinLimits(a, out))
                    continue;
                const double cost = energy.transition(in, a, depth).total() + energy.transition(a, out, depth).total();
                if (cost < bestCost)
                {
                    bestCost = cost;
                    best = a;
                }
            }
            return best;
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
            std::vector<VehicleState> nodes(turns + 1);
            nodes.front() = start_;
            nodes.back() = goal_;
            for (long k = 1; k < turns; ++k)
            {
                const double s = static_cast<double>(k) / static_cast<double>(turns);
                nodes[k].position.head<2>() =
                    start_.position.head<2>() + s * (goal_.position.head<2>() - start_.position.head<2>());
                nodes[k].position.z() = start_.position.z() + (k % 2 == 1 ? depth : 0.0);
            }
            // The legs' trims follow from the turning points alone; the node attitudes are chosen afterwards.
            std::vector<PlanLeg> legs;
            Attitude previous = start_.attitude;
            for (long k = 1; k <= turns; ++k)
            {
                const Shot shot =
                    free_.shoot(VehicleState{nodes[k - 1].position, previous}, nodes[k].position, departureTime_);
                if (!shot.feasible())
                {
                    result.reason = "leg " + std::to_string(k) + ": " + toString(shot.status);
                    return result;
                }
                legs.push_back({shot.trim, shot.duration});
                previous = shot.trim;
            }
            if (!withinLimits(start_.attitude, legs.front().trim) || !withinLimits(goal_.attitude, legs.back().trim))
            {
                result.reason = "change limits at the start or the goal";
                return result;
            }
            for (long k = 1; k < turns; ++k)
            {
                const auto a = turningAttitude(legs[k - 1].trim, legs[k].trim, nodes[k].position.z());
                if (!a)
                {
                    result.reason = "turn " + std::to_string(k) + ": no attitude within the change limits";
                    return result;
                }
                nodes[k].attitude = *a;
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
                // A track that is not a whole number of kilometres takes only the frequencies that fit it.
                const auto cycles = wholeNumber(f * length_ / 1000.0);
                if (!cycles || *cycles < 1)
                    continue;
                // A hair deeper than the limit, so that rounding cannot push the glide angle below gamma_min.
                const double shallowest = shallowestDepth(f) * (1.0 + 1e-9);
                for (int k = 0; shallowest + k * settings.depthStep <= settings.maxDepth + 1e-9; ++k)
                    rows.push_back(make(f, shallowest + k * settings.depthStep));
                if (!settings.grid)
                    continue;
                const double dx = settings.grid->x();
                const double dz = settings.grid->y();
                if (!wholeNumber(length_ / (2.0 * *cycles * dx)))
                    continue;
                const long first = static_cast<long>(std::ceil(shallowest / dz - 1e-9));
                for (long k = first; k * dz <= settings.maxDepth + 1e-9; ++k)
                {
                    SawtoothResult row = make(f, k * dz);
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
