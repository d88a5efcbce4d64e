// Helpers over the netCDF C API shared by the forecast (flow) and bathymetry (env) loaders; no netCDF header needed.
#ifndef OMPL_GLIDER_NETCDF_NETCDF_FILE_
#define OMPL_GLIDER_NETCDF_NETCDF_FILE_

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ompl
{
    namespace glider
    {
        namespace netcdf
        {
            /** An open NetCDF file; every failure is an InputError "PATH: problem". */
            class File
            {
            public:
                explicit File(const std::string &path);
                ~File();
                File(const File &) = delete;
                File &operator=(const File &) = delete;

                const std::string &path() const { return path_; }
                /** Throws InputError "PATH: what (netCDF message)" unless status is NC_NOERR. */
                void check(int status, const std::string &what) const;
                /** Throws InputError "PATH: problem". */
                [[noreturn]] void fail(const std::string &problem) const;

                std::optional<int> findVariable(const std::string &name) const;
                /** Variables whose standard_name attribute equals \a standardName, in file order. */
                std::vector<int> variablesWithStandardName(const std::string &standardName) const;
                std::string variableName(int var) const;
                /** The variable's nc_type. */
                int type(int var) const;
                std::vector<int> dimensions(int var) const;
                /** Number of dimensions in the file (ids 0 .. n-1 in the root group). */
                int dimensionCount() const;
                std::string dimensionName(int dim) const;
                std::size_t dimensionLength(int dim) const;
                /** The 1-D coordinate variable named like the dimension, if any. */
                std::optional<int> coordinateVariable(int dim) const;
                std::optional<std::string> text(int var, const std::string &attribute) const;
                std::vector<double> numbers(int var, const std::string &attribute) const;
                /** A whole variable as doubles (raw, unpacked values). */
                std::vector<double> read(int var) const;
                /** A hyperslab as doubles (raw). */
                void read(int var, const std::vector<std::size_t> &start, const std::vector<std::size_t> &count,
                          double *out) const;

            private:
                void checkClassicHeader() const;

                std::string path_;
                int id_{-1};
            };

            /** CF packing and fill of a variable: value = raw * scale + offset unless raw is a fill value or
                outside the valid range (then NaN). */
            struct Packing
            {
                double scale{1.0};
                double offset{0.0};
                std::vector<double> fills;
                double validMin{-1e300};
                double validMax{1e300};

                static Packing of(const File &file, int var);
                double decode(double raw) const;
            };

            /** Lower-case copy. */
            std::string lower(std::string s);

            /** Role of a coordinate variable from its CF attributes (axis, standard_name, units, positive). */
            enum class Role
            {
                Time,
                Depth,
                Latitude,
                Longitude,
                Unknown
            };
            Role roleOf(const File &file, int coordinateVar);

            /** Fail unless a coordinate taken as latitude or longitude is in degrees: a projected x/y axis
                (standard_name projection_x/y_coordinate, or units that are not degrees, e.g. km) is refused with a
                message saying how to regrid. Absent units are accepted (the values are range-checked later). */
            void requireDegrees(const File &file, int coordinateVar, Role role);

            /** Seconds since 1970-01-01T00:00:00Z of an ISO-8601 date-time ("YYYY-MM-DD[(T| )hh:mm[:ss[.f]]]
                [Z|UTC|(+|-)hh[:mm]]"); nullopt if malformed. */
            std::optional<double> parseIsoTime(const std::string &text);
            /** ISO-8601 UTC text of epoch seconds ("YYYY-MM-DDThh:mm:ssZ"). */
            std::string isoTime(double epochSeconds);
            /** CF time units "UNIT since DATE": seconds per unit and the epoch of DATE; nullopt if malformed. */
            std::optional<std::pair<double, double>> parseTimeUnits(const std::string &units);
            /** Factor to m/s of a velocity unit, or nullopt if not a velocity unit. */
            std::optional<double> velocityUnitFactor(const std::string &units);
            /** Factor to metres of a length unit, or nullopt. */
            std::optional<double> lengthUnitFactor(const std::string &units);
        }  // namespace netcdf
    }      // namespace glider
}  // namespace ompl

#endif
