#ifndef OMPL_GLIDER_STEER_SAWTOOTH_
#define OMPL_GLIDER_STEER_SAWTOOTH_

#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/steer/PlanBuilder.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief One regular sawtooth (thesis 4.3.4): how it was made and what it costs. */
        struct SawtoothResult
        {
            /** \brief Frequency (cycles per km of horizontal track). */
            double cyclesPerKm{0.0};
            /** \brief Inversion depth below the start depth (m). */
            double depth{0.0};
            /** \brief True if every leg could be flown (shot feasible within the limits). */
            bool feasible{false};
            /** \brief Why not, when infeasible. */
            std::string reason;
            /** \brief True if every turning point lies on the grid the table was asked about. */
            bool onGrid{false};
            /** \brief The plan (waypoints at the start, every turning point and the goal). */
            Plan plan;
        };

        /** \brief What a sawtooth table covers. */
        struct SawtoothTableSettings
        {
            /** \brief Frequencies (cycles per km); those that give no whole number of cycles over the track are left
                out. */
            std::vector<double> cyclesPerKm{1, 2, 3, 4, 5};
            /** \brief Depth step (m) from the shallowest depth the glide-angle limit allows. */
            double depthStep{7.5};
            /** \brief Deepest inversion (m below the start depth). */
            double maxDepth{150.0};
            /** \brief Grid spacing (m) along the track and in depth, if the table should also list the sawtooths
                whose turning points lie on a planner's grid (origin at the start). */
            std::optional<Eigen::Vector2d> grid;
        };

        /** \brief Regular sawtooth baselines between a start and a goal node at the same depth (thesis 4.3.4): the
            glider dives from the start depth to a fixed inversion depth and climbs back at one glide angle per
            half cycle, for a whole number of cycles along the horizontal line from start to goal. Each leg is a
            TrimShooter shot (so the baseline also works in a current). Every turning node takes the cheapest attitude
            within the change limits of both trims: the arriving trim when the inversion is within the glide-change
            limit, else an attitude in between (a -17 to +17 degree inversion exceeds 30 degrees in one change). */
        class SawtoothBaseline
        {
        public:
            /** \brief Build for a shooter, a plan builder (same model, energy and flow), the end nodes and the
                departure time (s). */
            SawtoothBaseline(const TrimShooter &shooter, const PlanBuilder &builder, const VehicleState &start,
                             const VehicleState &goal, double departureTime);

            /** \brief Horizontal track length (m). */
            double trackLength() const { return length_; }

            /** \brief The shallowest inversion depth (m below the start) that the smallest allowed glide angle
                admits at this frequency. */
            double shallowestDepth(double cyclesPerKm) const;

            /** \brief The sawtooth with this frequency and inversion depth. Throws std::invalid_argument if the
                frequency does not give a whole number of cycles. */
            SawtoothResult make(double cyclesPerKm, double depth) const;

            /** \brief Every sawtooth of the table: per frequency, depths from shallowestDepth() in depthStep steps
                to maxDepth (onGrid false) and, with a grid, the grid depths from the shallowest admissible one in
                grid steps for the frequencies whose turning points fall on grid columns (onGrid true). */
            std::vector<SawtoothResult> table(const SawtoothTableSettings &settings) const;

        private:
            /** \brief The change limits of the shooter between a node attitude and a trim. */
            bool withinLimits(const Attitude &node, const Attitude &trim) const;
            /** \brief The cheapest node attitude at a turning point within the limits of both trims. */
            std::optional<Attitude> turningAttitude(const Attitude &in, const Attitude &out, double depth) const;

            const TrimShooter &shooter_;
            /** \brief The shooter without change limits: a leg's trim depends on its ends only. */
            TrimShooter free_;
            const PlanBuilder &builder_;
            VehicleState start_;
            VehicleState goal_;
            double departureTime_;
            double length_;
        };

        /** \brief The physical lower bound on pumping (J) for gliding a horizontal distance L (m) from and back to
            one depth at glide angles of at least gamma_min: the dives must reach a total depth of at least
            (L / 2) tan(gamma_min) below it, and every metre of it is paid once when the ballast is pumped out:
            eta_pump g m_bmax (L / 2) tan(gamma_min) (641.18 J for 1 km with table A.1). */
        double inversionLowerBound(const GliderModel &model, const EnergyCoefficients &coefficients, double length);

        /** \brief The cheapest feasible result, optionally only among those on the grid; nothing if none. */
        std::optional<SawtoothResult> cheapestSawtooth(const std::vector<SawtoothResult> &table, bool onGridOnly);

        /** \brief The table as aligned text: frequency, depth, on grid, energy (J) or the reason it failed. */
        std::string formatSawtoothTable(const std::vector<SawtoothResult> &table);
    }  // namespace glider
}  // namespace ompl

#endif
