#include "ompl_glider/steer/ArrivalMap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** The 16 neighbours: the eight adjacent cells and the eight a knight's move away, so that headings
                come in steps of at most 26.6 deg. */
            constexpr std::array<std::array<int, 2>, 16> kOffsets{{{1, 0},
                                                                   {0, 1},
                                                                   {-1, 0},
                                                                   {0, -1},
                                                                   {1, 1},
                                                                   {-1, 1},
                                                                   {-1, -1},
                                                                   {1, -1},
                                                                   {2, 1},
                                                                   {1, 2},
                                                                   {-1, 2},
                                                                   {-2, 1},
                                                                   {-2, -1},
                                                                   {-1, -2},
                                                                   {1, -2},
                                                                   {2, -1}}};

            /** The speed over ground along unit direction \a along of a vehicle of through-water speed \a speed
                that crabs against \a current to hold the line; none when the current across the line beats it or
                the current ahead stops it. */
            std::optional<double> groundSpeed(const Eigen::Vector2d &current, const Eigen::Vector2d &along,
                                              double speed)
            {
                const double cross = along.x() * current.y() - along.y() * current.x();
                if (std::abs(cross) >= speed)
                    return std::nullopt;
                const double ground = current.dot(along) + std::sqrt(speed * speed - cross * cross);
                // Slower than a twentieth of the vehicle's speed is no way on: it would take the lattice's time
                // for itself and say nothing of where the vehicle can go.
                if (!(ground > 0.05 * speed))
                    return std::nullopt;
                return ground;
            }

            /** Square cells, query.cellsAcross along the box's longer side, and how many cover each side. */
            struct LatticeShape
            {
                double cell;
                int nx, ny;
            };

            LatticeShape latticeShape(const ArrivalQuery &query)
            {
                const Eigen::Vector2d extent = (query.upper - query.lower).cwiseMax(0.0);
                const double cell = std::max(extent.maxCoeff() / query.cellsAcross, 1e-9);
                return {cell, std::max(1, static_cast<int>(std::ceil(extent.x() / cell - 1e-9))),
                        std::max(1, static_cast<int>(std::ceil(extent.y() / cell - 1e-9)))};
            }

            struct Label
            {
                double t;
                int cell;
                bool operator>(const Label &o) const { return t > o.t || (t == o.t && cell > o.cell); }
            };
            using LabelQueue = std::priority_queue<Label, std::vector<Label>, std::greater<Label>>;
            constexpr double kBoundInfinity = std::numeric_limits<double>::infinity();

            /** The current at \a xy averaged over \a depths at \a t (land left out); none beyond the forecast or on
                land at every depth. */
            std::optional<Eigen::Vector2d> meanCurrent(const FlowField &flow, const std::vector<double> &depths,
                                                       const Eigen::Vector2d &xy, double t)
            {
                Eigen::Vector2d sum = Eigen::Vector2d::Zero();
                int n = 0;
                try
                {
                    for (double z : depths)
                    {
                        const Eigen::Vector3d p(xy.x(), xy.y(), z);
                        if (flow.isLand(p))
                            continue;
                        sum += flow.velocity(p, t).head<2>();
                        ++n;
                    }
                }
                catch (const OutOfDomainError &)
                {
                    return std::nullopt;  // beyond the forecast: no way on
                }
                if (n == 0)
                    return std::nullopt;
                return Eigen::Vector2d(sum / n);
            }

            // The edge's time departing at t: the current at its midpoint, first at t, then at the midpoint's
            // passing time.
            double edgeTime(const FlowField &flow, const ArrivalQuery &query, const Eigen::Vector2d &a,
                            const Eigen::Vector2d &b, double t)
            {
                const Eigen::Vector2d d = b - a;
                const double length = d.norm();
                const Eigen::Vector2d along = d / length, mid = 0.5 * (a + b);
                double passing = t;
                std::optional<double> ground;
                for (int pass = 0; pass < 2; ++pass)
                {
                    const auto c = meanCurrent(flow, query.depths, mid, passing);
                    if (!c || !(ground = groundSpeed(*c, along, query.speed)))
                        return std::numeric_limits<double>::infinity();
                    passing = t + 0.5 * length / *ground;
                }
                return length / *ground;
            }
        }  // namespace

        /** The forward search's labels: each cell's earliest arrival and the cell it came from, each settled cell's
            edges timed at its arrival (per neighbour offset; +infinity where none), and which cells settled. */
        struct ArrivalMap::ForwardSearch
        {
            std::vector<double> arrival;
            std::vector<int> parent;
            std::vector<float> edge;
            std::vector<char> settled;
        };

        ArrivalMap::ArrivalMap(const FlowField &flow, const Environment &environment, const ArrivalQuery &query,
                               const std::function<bool()> &stop)
            : lower_(query.lower), goal_(query.goal), goalTolerance_(query.goalTolerance)
        {
            if (!(query.speed > 0.0) || query.depths.empty() || query.cellsAcross < 1)
                throw InputError("arrival map: needs a positive speed, a depth and at least one cell across");
            const LatticeShape shape = latticeShape(query);
            cell_ = shape.cell;
            nx_ = shape.nx;
            ny_ = shape.ny;
            const int cells = nx_ * ny_;

            const int startCell = cellOf(query.start);
            std::vector<char> goalCell(cells, 0);
            const int centreCell = cellOf(query.goal);
            if (centreCell >= 0)
                goalCell[centreCell] = 1;
            for (int c = 0; c < cells; ++c)
                if ((centre(c) - query.goal).norm() <= query.goalTolerance)
                    goalCell[c] = 1;

            ForwardSearch forward = searchForward(flow, environment, query, startCell, stop);
            searchBackward(forward, goalCell);
            extractRoute(forward, goalCell, query, startCell);
        }

        ArrivalMap::ForwardSearch ArrivalMap::searchForward(const FlowField &flow, const Environment &environment,
                                                            const ArrivalQuery &query, int startCell,
                                                            const std::function<bool()> &stop)
        {
            const int cells = nx_ * ny_;
            std::vector<char> open(cells, 0);
            for (int c = 0; c < cells; ++c)
            {
                const Eigen::Vector2d xy = centre(c);
                for (double z : query.depths)
                    if (environment.isValid(Eigen::Vector3d(xy.x(), xy.y(), z)))
                    {
                        open[c] = 1;
                        break;
                    }
            }
            auto isOpen = [&](int i, int j) { return i >= 0 && j >= 0 && i < nx_ && j < ny_ && open[j * nx_ + i]; };
            // An edge is open when the cells it crosses are: both sides of a diagonal's corner, and the two cells a
            // knight's move passes.
            auto edgeOpen = [&](int i, int j, int dx, int dy)
            {
                if (!isOpen(i + dx, j + dy))
                    return false;
                if (std::abs(dx) + std::abs(dy) == 2 && dx != 0 && dy != 0)
                    return isOpen(i + dx, j) && isOpen(i, j + dy);
                if (std::abs(dx) == 2)
                    return isOpen(i + dx / 2, j) && isOpen(i + dx / 2, j + dy);
                if (std::abs(dy) == 2)
                    return isOpen(i, j + dy / 2) && isOpen(i + dx, j + dy / 2);
                return true;
            };

            // Forward: each cell's earliest arrival, and each settled cell's edges timed at it.
            ForwardSearch forward;
            std::vector<double> &arrival = forward.arrival;
            std::vector<int> &parent = forward.parent;
            std::vector<float> &edge = forward.edge;
            std::vector<char> &settled = forward.settled;
            arrival.assign(cells, kInfinity);
            parent.assign(cells, -1);
            edge.assign(static_cast<std::size_t>(cells) * kOffsets.size(), std::numeric_limits<float>::infinity());
            settled.assign(cells, 0);
            LabelQueue queue;
            if (startCell >= 0)
            {
                arrival[startCell] = query.departure;
                queue.push({query.departure, startCell});
            }
            std::size_t pops = 0;
            while (!queue.empty())
            {
                const Label label = queue.top();
                queue.pop();
                if (settled[label.cell])
                    continue;
                if ((++pops & 63u) == 0 && stop && stop())
                    break;
                settled[label.cell] = 1;
                ++reached_;
                const int i = label.cell % nx_, j = label.cell / nx_;
                const Eigen::Vector2d a = label.cell == startCell ? query.start : centre(label.cell);
                for (std::size_t k = 0; k < kOffsets.size(); ++k)
                {
                    const int dx = kOffsets[k][0], dy = kOffsets[k][1];
                    if (!edgeOpen(i, j, dx, dy))
                        continue;
                    const int to = (j + dy) * nx_ + i + dx;
                    if (settled[to])
                        continue;
                    const double dt = edgeTime(flow, query, a, centre(to), label.t);
                    if (!std::isfinite(dt))
                        continue;
                    edge[static_cast<std::size_t>(label.cell) * kOffsets.size() + k] = static_cast<float>(dt);
                    if (label.t + dt < arrival[to])
                    {
                        arrival[to] = label.t + dt;
                        parent[to] = label.cell;
                        queue.push({arrival[to], to});
                    }
                }
            }
            return forward;
        }

        void ArrivalMap::searchBackward(const ForwardSearch &forward, const std::vector<char> &goalCell)
        {
            // Backward: the time to go over the same edges, from the goal's cells.
            const int cells = nx_ * ny_;
            toGo_.assign(cells, kInfinity);
            next_.assign(cells, -1);
            std::vector<char> done(cells, 0);
            // Its own queue: labels a stop left in the forward one are arrival times, not times to go.
            LabelQueue queue;
            for (int c = 0; c < cells; ++c)
                if (goalCell[c] && forward.settled[c])
                {
                    toGo_[c] = 0.0;
                    queue.push({0.0, c});
                }
            while (!queue.empty())
            {
                const Label label = queue.top();
                queue.pop();
                if (done[label.cell])
                    continue;
                done[label.cell] = 1;
                const int i = label.cell % nx_, j = label.cell / nx_;
                for (std::size_t k = 0; k < kOffsets.size(); ++k)
                {
                    const int fi = i - kOffsets[k][0], fj = j - kOffsets[k][1];
                    if (fi < 0 || fj < 0 || fi >= nx_ || fj >= ny_)
                        continue;
                    const int from = fj * nx_ + fi;
                    const float dt = forward.edge[static_cast<std::size_t>(from) * kOffsets.size() + k];
                    if (done[from] || !std::isfinite(dt))
                        continue;
                    if (label.t + dt < toGo_[from])
                    {
                        toGo_[from] = label.t + dt;
                        next_[from] = label.cell;
                        queue.push({toGo_[from], from});
                    }
                }
            }
        }

        void ArrivalMap::extractRoute(const ForwardSearch &forward, const std::vector<char> &goalCell,
                                      const ArrivalQuery &query, int startCell)
        {
            const std::vector<double> &arrival = forward.arrival;
            int best = -1;
            for (int c = 0; c < nx_ * ny_; ++c)
                if (goalCell[c] && std::isfinite(arrival[c]) && (best < 0 || arrival[c] < arrival[best]))
                    best = c;
            if (best < 0)
                return;
            for (int c = best; c >= 0; c = forward.parent[c])
                route_.push_back({c == startCell ? query.start : centre(c), arrival[c]});
            std::reverse(route_.begin(), route_.end());
            if ((route_.back().xy - query.goal).norm() > 1e-9)
                route_.push_back({query.goal, route_.back().t});
        }

        double fastestArrivalBound(const FlowField &flow, const ArrivalQuery &query, double zTop, double zBottom,
                                   int piece)
        {
            if (!(query.speed > 0.0) || query.cellsAcross < 1 || piece < 1)
                throw InputError("arrival bound: needs a positive speed, a cell across and a piece of a cell");
            const LatticeShape shape = latticeShape(query);
            const double cell = shape.cell, length = piece * cell;
            const int nx = shape.nx, ny = shape.ny;
            auto index = [&](const Eigen::Vector2d &p)
            {
                const Eigen::Vector2d s = (p - query.lower) / cell;
                return std::clamp(static_cast<int>(std::floor(s.y())), 0, ny - 1) * nx +
                       std::clamp(static_cast<int>(std::floor(s.x())), 0, nx - 1);
            };
            // Offsets of the cells within one piece length of a cell (rectangle to rectangle).
            std::vector<std::array<int, 2>> near;
            for (int dy = -piece - 1; dy <= piece + 1; ++dy)
                for (int dx = -piece - 1; dx <= piece + 1; ++dx)
                {
                    const double gx = std::max(0, std::abs(dx) - 1), gy = std::max(0, std::abs(dy) - 1);
                    if (std::hypot(gx, gy) <= piece)
                        near.push_back({dx, dy});
                }
            std::vector<double> current(static_cast<std::size_t>(nx) * ny);
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                {
                    const Eigen::Vector2d a = query.lower + cell * Eigen::Vector2d(i, j);
                    current[j * nx + i] = flow.maxSpeedIn(Eigen::Vector3d(a.x(), a.y(), zTop),
                                                          Eigen::Vector3d(a.x() + cell, a.y() + cell, zBottom));
                }
            std::vector<double> step(current.size());
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                {
                    double strongest = 0.0;
                    for (const auto &o : near)
                        if (i + o[0] >= 0 && j + o[1] >= 0 && i + o[0] < nx && j + o[1] < ny)
                            strongest = std::max(strongest, current[(j + o[1]) * nx + i + o[0]]);
                    step[j * nx + i] = length / (query.speed + strongest);
                }
            // A cell within one piece length of the goal circle ends the chain: the path's last, shorter piece is
            // free.
            auto atGoal = [&](int c)
            {
                const Eigen::Vector2d a = query.lower + cell * Eigen::Vector2d(c % nx, c / nx);
                const Eigen::Vector2d gap = (a - query.goal).cwiseMax(query.goal - a - Eigen::Vector2d::Constant(cell));
                return gap.cwiseMax(0.0).norm() <= query.goalTolerance + length;
            };
            std::vector<double> best(current.size(), kBoundInfinity);
            LabelQueue queue;
            const int start = index(query.start);
            best[start] = 0.0;
            queue.push({0.0, start});
            while (!queue.empty())
            {
                const Label label = queue.top();
                queue.pop();
                if (label.t > best[label.cell])
                    continue;
                if (atGoal(label.cell))
                    return label.t;
                const int i = label.cell % nx, j = label.cell / nx;
                for (const auto &o : near)
                {
                    if (i + o[0] < 0 || j + o[1] < 0 || i + o[0] >= nx || j + o[1] >= ny)
                        continue;
                    const int to = (j + o[1]) * nx + i + o[0];
                    if (label.t + step[label.cell] < best[to])
                    {
                        best[to] = label.t + step[label.cell];
                        queue.push({best[to], to});
                    }
                }
            }
            return kBoundInfinity;
        }

        int ArrivalMap::cellOf(const Eigen::Vector2d &p) const
        {
            const Eigen::Vector2d s = (p - lower_) / cell_;
            const int i = std::min(static_cast<int>(std::floor(s.x())), nx_ - 1);
            const int j = std::min(static_cast<int>(std::floor(s.y())), ny_ - 1);
            // A point on the upper edge (or a degenerate axis) belongs to the last cell.
            if (!(s.x() >= 0.0) || !(s.y() >= 0.0) || s.x() > nx_ + 1e-9 || s.y() > ny_ + 1e-9)
                return -1;
            return j * nx_ + i;
        }

        Eigen::Vector2d ArrivalMap::centre(int cell) const
        {
            return lower_ + cell_ * Eigen::Vector2d(cell % nx_ + 0.5, cell / nx_ + 0.5);
        }

        std::optional<Eigen::Vector2d> ArrivalMap::aim(const Eigen::Vector2d &p, double distance) const
        {
            int c = cellOf(p);
            if (c < 0 || !std::isfinite(toGo_[c]))
                return std::nullopt;
            Eigen::Vector2d last = p;
            double travelled = 0.0;
            while (next_[c] >= 0 && travelled < distance)
            {
                const Eigen::Vector2d ahead = centre(next_[c]);
                travelled += (ahead - last).norm();
                last = ahead;
                c = next_[c];
            }
            return next_[c] < 0 ? goal_ : last;
        }

        double ArrivalMap::timeToGo(const Eigen::Vector2d &p) const
        {
            const int c = cellOf(p);
            return c < 0 ? kInfinity : toGo_[c];
        }
    }  // namespace glider
}  // namespace ompl
