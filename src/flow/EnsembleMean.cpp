// An ensemble's members compared and averaged on their common grid (the scenario's flow.ensemble, docs/scenario.md).
#include "ompl_glider/flow/EnsembleMean.hpp"
#include <algorithm>
#include <cmath>
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::string describe(const std::vector<double> &axis, const std::string &unit)
            {
                return std::to_string(axis.size()) + (axis.size() == 1 ? " value, " : " values, ") +
                       formatSignificant(axis.front(), 10) + " to " + formatSignificant(axis.back(), 10) + unit;
            }

            /** The first node at which axis \a a differs from \a b (b's size if a is longer or shorter), a.size()
                if none: values within a millionth of b's smallest spacing (or of 1 on a one-value axis) are the
                same node, so that a float copy of a double axis still matches. */
            std::size_t firstDifference(const std::vector<double> &a, const std::vector<double> &b)
            {
                if (a.size() != b.size())
                    return b.size();
                double spacing = 1.0;
                for (std::size_t i = 1; i < b.size(); ++i)
                    spacing = i == 1 ? b[1] - b[0] : std::min(spacing, b[i] - b[i - 1]);
                for (std::size_t i = 0; i < a.size(); ++i)
                    if (!(std::abs(a[i] - b[i]) <= 1e-6 * spacing))
                        return i;
                return a.size();
            }
        }  // namespace

        std::string gridDifference(const GriddedFlow &member, const GriddedFlow &first)
        {
            const bool geographic = first.mapping() != nullptr;
            const struct
            {
                const char *name;
                const std::vector<double> &mine, &theirs;
                const char *unit;
            } axes[] = {{geographic ? "longitude" : "x", member.xs(), first.xs(), geographic ? " deg" : " m"},
                        {geographic ? "latitude" : "y", member.ys(), first.ys(), geographic ? " deg" : " m"},
                        {"depth", member.depths(), first.depths(), " m"},
                        {"time", member.times(), first.times(), " s"}};
            for (const auto &axis : axes)
                if (const std::size_t i = firstDifference(axis.mine, axis.theirs); i != axis.mine.size())
                    return std::string("its ") + axis.name + " axis (" + describe(axis.mine, axis.unit) +
                           ") differs from member 0's (" + describe(axis.theirs, axis.unit) + ")" +
                           (axis.mine.size() == axis.theirs.size()
                                ? " at node " + std::to_string(i) + ": " + formatSignificant(axis.mine[i], 10) +
                                      " against " + formatSignificant(axis.theirs[i], 10) + axis.unit
                                : "");
            return "";
        }

        std::shared_ptr<GriddedFlow> ensembleMean(const std::vector<std::shared_ptr<GriddedFlow>> &members,
                                                  const std::string &name)
        {
            if (members.empty())
                throw InputError(name + ": an ensemble mean needs members");
            const GriddedFlow &first = *members.front();
            for (std::size_t k = 1; k < members.size(); ++k)
                if (const std::string difference = gridDifference(*members[k], first); !difference.empty())
                    throw InputError(name + ": member " + std::to_string(k) + ": " + difference);
            GriddedFlow::Grid grid;
            grid.times = first.times();
            grid.depths = first.depths();
            grid.ys = first.ys();
            grid.xs = first.xs();
            const std::size_t nt = grid.times.size(), nz = grid.depths.size(), ny = grid.ys.size(), nx = grid.xs.size(),
                              spatial = nz * ny * nx;
            const bool vertical =
                std::any_of(members.begin(), members.end(), [](const auto &m) { return m->maxVerticalSpeed() > 0.0; });
            grid.land.assign(spatial, 0);
            for (std::size_t iz = 0; iz < nz; ++iz)
                for (std::size_t iy = 0; iy < ny; ++iy)
                    for (std::size_t ix = 0; ix < nx; ++ix)
                        grid.land[(iz * ny + iy) * nx + ix] = std::any_of(
                            members.begin(), members.end(), [&](const auto &m) { return m->nodeIsLand(iz, iy, ix); });
            grid.u.assign(nt * spatial, 0.0f);
            grid.v.assign(nt * spatial, 0.0f);
            if (vertical)
                grid.w.assign(nt * spatial, 0.0f);
            const double count = static_cast<double>(members.size());
            for (std::size_t it = 0; it < nt; ++it)
                for (std::size_t iz = 0; iz < nz; ++iz)
                    for (std::size_t iy = 0; iy < ny; ++iy)
                        for (std::size_t ix = 0; ix < nx; ++ix)
                        {
                            const std::size_t node = (iz * ny + iy) * nx + ix, n = it * spatial + node;
                            if (grid.land[node])
                                continue;
                            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                            for (const auto &m : members)
                                sum += m->nodeVelocity(it, iz, iy, ix);
                            const Eigen::Vector3d mean = sum / count;
                            grid.u[n] = static_cast<float>(mean.x());
                            grid.v[n] = static_cast<float>(mean.y());
                            if (vertical)
                                grid.w[n] = static_cast<float>(mean.z());
                        }
            return std::make_shared<GriddedFlow>(grid, first.beyondWindow(), name, first.mapping(), first.typeName());
        }
    }  // namespace glider
}  // namespace ompl
