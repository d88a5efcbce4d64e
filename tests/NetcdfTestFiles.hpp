// Small NetCDF files written by tests: dimensions with their coordinate variables and float variables whose values
// a function of the index gives, so that a test states the layout it loads (HYCOM, CMEMS, HF radar, ensembles).
#ifndef OMPL_GLIDER_TESTS_NETCDF_TEST_FILES_
#define OMPL_GLIDER_TESTS_NETCDF_TEST_FILES_

#include <netcdf.h>
#include <unistd.h>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace nctest
{
    namespace fs = std::filesystem;

    inline void ok(int status)
    {
        if (status != NC_NOERR)
            throw std::runtime_error(nc_strerror(status));
    }

    /** An empty directory for a test's files: TMP/ompl_glider_test_NAME_PID, emptied if it was there. */
    inline fs::path freshDirectory(const std::string &name)
    {
        const fs::path d = fs::temp_directory_path() / ("ompl_glider_test_" + name + "_" + std::to_string(::getpid()));
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }

    using Attributes = std::map<std::string, std::string>;

    /** A dimension and (unless values is empty) its coordinate variable of the same name. */
    struct Dim
    {
        std::string name;
        std::size_t length;
        std::vector<double> values;
        Attributes attributes;
    };

    /** A float variable over named dimensions; value(index) gives each element (indices in dimension order). */
    struct Var
    {
        std::string name;
        std::vector<std::string> dims;
        Attributes attributes;
        std::function<double(const std::vector<std::size_t> &)> value;
    };

    inline void writeFile(const fs::path &path, const std::vector<Dim> &dims, const std::vector<Var> &vars)
    {
        int nc;
        ok(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc));
        std::map<std::string, int> dimIds;
        std::map<std::string, std::size_t> lengths;
        std::vector<std::pair<int, const Dim *>> coordinates;
        for (const Dim &d : dims)
        {
            ok(nc_def_dim(nc, d.name.c_str(), d.length, &dimIds[d.name]));
            lengths[d.name] = d.length;
            if (d.values.empty())
                continue;
            int var;
            ok(nc_def_var(nc, d.name.c_str(), NC_DOUBLE, 1, &dimIds[d.name], &var));
            for (const auto &[k, v] : d.attributes)
                ok(nc_put_att_text(nc, var, k.c_str(), v.size(), v.c_str()));
            coordinates.emplace_back(var, &d);
        }
        std::vector<std::pair<int, const Var *>> data;
        for (const Var &v : vars)
        {
            std::vector<int> ids;
            for (const auto &d : v.dims)
                ids.push_back(dimIds.at(d));
            int var;
            ok(nc_def_var(nc, v.name.c_str(), NC_FLOAT, static_cast<int>(ids.size()), ids.data(), &var));
            for (const auto &[k, a] : v.attributes)
                ok(nc_put_att_text(nc, var, k.c_str(), a.size(), a.c_str()));
            data.emplace_back(var, &v);
        }
        ok(nc_enddef(nc));
        for (const auto &[var, d] : coordinates)
            ok(nc_put_var_double(nc, var, d->values.data()));
        for (const auto &[var, v] : data)
        {
            std::size_t total = 1;
            for (const auto &d : v->dims)
                total *= lengths.at(d);
            std::vector<float> values(total);
            std::vector<std::size_t> index(v->dims.size(), 0);
            for (std::size_t k = 0; k < total; ++k)
            {
                values[k] = static_cast<float>(v->value(index));
                for (std::size_t i = index.size(); i-- > 0;)
                    if (++index[i] < lengths.at(v->dims[i]))
                        break;
                    else
                        index[i] = 0;
            }
            ok(nc_put_var_float(nc, var, values.data()));
        }
        ok(nc_close(nc));
    }
}  // namespace nctest

#endif
