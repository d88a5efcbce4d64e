#ifndef OMPL_GLIDER_STEER_ARRIVAL_MAP_
#define OMPL_GLIDER_STEER_ARRIVAL_MAP_

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <vector>
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowField.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief What an arrival map is asked: a vehicle of a given through-water speed from a start at a departure
            to a goal circle, over a horizontal box and a depth band whose average current it meets. */
        struct ArrivalQuery
        {
            /** \brief Lower corner (x, y) of the box (m). */
            Eigen::Vector2d lower{Eigen::Vector2d::Zero()};
            /** \brief Upper corner (x, y) of the box (m). */
            Eigen::Vector2d upper{Eigen::Vector2d::Zero()};
            /** \brief Depths (m) whose mean current the vehicle meets and at least one of which must be valid
                water for a cell to be open (one depth for a surface vessel). */
            std::vector<double> depths{0.0};
            /** \brief Horizontal through-water speed (m/s). */
            double speed{0.0};
            /** \brief Start (x, y) (m). */
            Eigen::Vector2d start{Eigen::Vector2d::Zero()};
            /** \brief Departure time (s). */
            double departure{0.0};
            /** \brief Goal centre (x, y) (m). */
            Eigen::Vector2d goal{Eigen::Vector2d::Zero()};
            /** \brief Goal radius (m). */
            double goalTolerance{0.0};
            /** \brief Cells across the longer side of the box. */
            int cellsAcross{96};
        };

        /** \brief A lower bound (s) on the time a vehicle of horizontal through-water speed \a query.speed takes
            from query.start to the goal circle within the box, over depths [\a zTop, \a zBottom], whatever it does.
            A path of length L is \a piece cells long pieces (all but the last); each lies within one piece length of
            its start and so flies no faster than the speed plus the strongest current (FlowField::maxSpeedIn, any
            time) of the cells within that distance of its start's cell. The least sum of piece times over chains of
            cells, each within one piece length of the last, to a cell within one piece length of the goal circle,
            bounds every path's time from below. Unlike the top ground speed over the whole box, it lets only the
            currents near a route help. */
        double fastestArrivalBound(const FlowField &flow, const ArrivalQuery &query, double zTop, double zBottom,
                                   int piece = 8);

        /** \brief A coarse earliest-arrival lattice over a time-varying flow, and the time to go from it: the guide
            of a time-aware search. A forward label-setting search over the cells of the box (16 neighbours, each
            edge flown at full speed, crabbing against the depth-averaged current at its midpoint as it is when the
            edge is flown) gives every cell's earliest arrival; a backward search over the same edges, each timed
            at its cell's earliest arrival, gives the time to go from every cell to the goal. Time-dependent edges
            are FIFO only approximately and the lattice restricts the headings, so neither time is a bound: they
            say where a vehicle can go and when, and the route they give is a way through currents stronger than
            the vehicle, islands and zones that a straight line misses. Plain C++; immutable after construction. */
        class ArrivalMap
        {
        public:
            /** \brief Build the map; \a stop (polled between cells) ends it early, leaving the cells settled so
                far. */
            ArrivalMap(const FlowField &flow, const Environment &environment, const ArrivalQuery &query,
                       const std::function<bool()> &stop = std::function<bool()>());

            /** \brief One point of the fastest route: a cell centre (the goal itself last) and when it is reached. */
            struct RoutePoint
            {
                /** \brief Position (x, y) (m). */
                Eigen::Vector2d xy;
                /** \brief Earliest arrival (s). */
                double t;
            };

            /** \brief True if some route reaches the goal circle. */
            bool reachesGoal() const { return !route_.empty(); }
            /** \brief Earliest arrival at the goal circle on the lattice (s); +infinity if none. */
            double fastestArrival() const { return reachesGoal() ? route_.back().t : kInfinity; }
            /** \brief The fastest route from the start to the goal; empty if none. */
            const std::vector<RoutePoint> &route() const { return route_; }
            /** \brief The point \a distance (m) ahead of \a p along the fastest way on from p's cell to the goal, or
                the goal when nearer; none where no way on is known (a closed cell, one never reached, or outside
                the box). */
            std::optional<Eigen::Vector2d> aim(const Eigen::Vector2d &p, double distance) const;
            /** \brief Time to go (s) from p's cell to the goal when leaving at that cell's earliest arrival;
                +infinity where unknown. */
            double timeToGo(const Eigen::Vector2d &p) const;
            /** \brief Edge length of a cell (m). */
            double cellSize() const { return cell_; }
            /** \brief Cells settled by the forward search (reached from the start). */
            std::size_t cellsReached() const { return reached_; }

        private:
            static constexpr double kInfinity = std::numeric_limits<double>::infinity();
            /** Index of the cell holding \a p, or -1 outside the box. */
            int cellOf(const Eigen::Vector2d &p) const;
            Eigen::Vector2d centre(int cell) const;
            /** Each cell's earliest arrival and the edges timed at it, defined in ArrivalMap.cpp. */
            struct ForwardSearch;
            /** The forward search from \a startCell at query.departure over the cells open at one of query.depths,
                until every reachable cell settles or \a stop; counts reached_. */
            ForwardSearch searchForward(const FlowField &flow, const Environment &environment,
                                        const ArrivalQuery &query, int startCell, const std::function<bool()> &stop);
            /** toGo_ and next_: the time to go over the forward search's timed edges from the goal cells it settled. */
            void searchBackward(const ForwardSearch &forward, const std::vector<char> &goalCell);
            /** route_: the forward search's earliest way into a goal cell, then on to the goal itself. */
            void extractRoute(const ForwardSearch &forward, const std::vector<char> &goalCell,
                              const ArrivalQuery &query, int startCell);

            Eigen::Vector2d lower_;
            Eigen::Vector2d goal_;
            double goalTolerance_{0.0};
            double cell_{1.0};
            int nx_{1}, ny_{1};
            /** Time to go per cell and the neighbour the fastest way on takes (-1 at the goal or none). */
            std::vector<double> toGo_;
            std::vector<int> next_;
            std::vector<RoutePoint> route_;
            std::size_t reached_{0};
        };
    }  // namespace glider
}  // namespace ompl

#endif
