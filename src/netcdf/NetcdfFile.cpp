#include "ompl_glider/netcdf/NetcdfFile.hpp"
#include <netcdf.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace netcdf
        {
            File::File(const std::string &path) : path_(path)
            {
                std::error_code ec;
                if (!std::filesystem::exists(path, ec))
                    throw InputError(path + ": no such file");
                if (std::filesystem::is_directory(path, ec))
                    throw InputError(path + ": is a directory, not a NetCDF file");
                checkClassicHeader();
                const int status = nc_open(path.c_str(), NC_NOWRITE, &id_);
                if (status != NC_NOERR)
                {
                    id_ = -1;
                    throw InputError(path + ": not a readable NetCDF file, or truncated (" + nc_strerror(status) + ")");
                }
            }

            namespace
            {
                /** What the netCDF-3 header says (big-endian, see the NetCDF classic format specification). */
                struct ClassicHeader
                {
                    /** max(begin + vsize) over the variables, record variables repeated over numrecs; 0 if the
                        header cannot be walked (nc_open would have refused it anyway). */
                    std::uintmax_t dataEnd{0};
                    /** Why the header cannot be handed to libnetcdf, or "". */
                    std::string problem;
                };

                /** Walks the header, seeking over names and values so that only the header is read, before
                    libnetcdf sees it. libnetcdf 4.9.0 trusts the header's sizes: it accepts a name longer than
                    NC_MAX_NAME and then copies it into the caller's NC_MAX_NAME + 1 buffer in nc_inq_dimname (a
                    stack overflow; Debian's ncdump crashes on the same file), and it mallocs counts and ranks as
                    read (12.9 GB for one mutated rank). Both found by fuzz_netcdf_flow. So counts that the file
                    cannot hold are refused here. */
                ClassicHeader walkClassicHeader(const std::string &path)
                {
                    std::ifstream in(path, std::ios::binary);
                    std::uint64_t at = 3;
                    bool bad = !in;
                    ClassicHeader header;
                    std::error_code ec;
                    const std::uint64_t fileSize = std::filesystem::file_size(path, ec);
                    // Every element of a list takes at least 4 bytes of the file.
                    auto plausible = [&](std::uint64_t count, const char *what, std::uint64_t bytesEach)
                    {
                        if (bad || count <= (fileSize - std::min(fileSize, at)) / bytesEach)
                            return true;
                        header.problem = std::string("a count of ") + std::to_string(count) + " " + what + " at byte " +
                                         std::to_string(at) + " in a file of " + std::to_string(fileSize) + " bytes";
                        bad = true;  // nothing after it can be trusted
                        return false;
                    };
                    auto integer = [&](int bytes) -> std::uint64_t
                    {
                        unsigned char raw[8];
                        if (!bad)
                        {
                            in.seekg(static_cast<std::streamoff>(at));
                            bad = !in.read(reinterpret_cast<char *>(raw), bytes);
                            // libnetcdf reads a cut header past the end of the file and mallocs whatever it finds
                            // there (13.7 GB seen), so a header that does not fit is refused here.
                            if (bad)
                                header.problem = "the header is cut short: it continues past byte " +
                                                 std::to_string(at) + " of a " + std::to_string(fileSize) +
                                                 "-byte file";
                        }
                        if (bad)
                            return 0;
                        at += static_cast<std::uint64_t>(bytes);
                        std::uint64_t v = 0;
                        for (int i = 0; i < bytes; ++i)
                            v = (v << 8) | raw[i];
                        return v;
                    };
                    const int version = static_cast<int>(integer(1));
                    const int sizeBytes = version == 5 ? 8 : 4, offsetBytes = version == 1 ? 4 : 8;
                    const std::uint64_t numrecs = integer(sizeBytes);
                    auto skipName = [&](const char *what)
                    {
                        const std::uint64_t n = integer(sizeBytes);
                        if (!bad && n > NC_MAX_NAME)
                        {
                            header.problem = std::string("a ") + what + " name of " + std::to_string(n) +
                                             " bytes at byte " + std::to_string(at - sizeBytes) + " (at most " +
                                             std::to_string(NC_MAX_NAME) + ")";
                            bad = true;
                        }
                        at += (n + 3) / 4 * 4;
                    };
                    // Types 1-6 in CDF-1 and CDF-2, up to 11 (the unsigned and 64-bit integers) in CDF-5. libnetcdf
                    // takes the size of any other as 0 and divides by it in nc_open (NC_check_vlen: a SIGFPE on a
                    // variable of type 12, fuzz finding).
                    auto checkType = [&](std::uint64_t type, const char *what)
                    {
                        const std::uint64_t last = version == 5 ? 11 : 6;
                        if (!bad && (type < 1 || type > last))
                        {
                            header.problem = std::string(what) + " of type " + std::to_string(type) + " at byte " +
                                             std::to_string(at - 4) + " (CDF-" + std::to_string(version) +
                                             " types are 1 to " + std::to_string(last) + ")";
                            bad = true;
                        }
                    };
                    auto typeSize = [](std::uint64_t type) -> std::uint64_t
                    {
                        static const std::uint64_t sizes[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
                        return type < 12 ? sizes[type] : 1;
                    };
                    auto skipAttributes = [&]
                    {
                        integer(4);
                        const std::uint64_t n = integer(sizeBytes);
                        plausible(n, "attributes", 4);
                        for (std::uint64_t i = 0; i < n && !bad; ++i)
                        {
                            skipName("attribute");
                            const std::uint64_t type = integer(4);
                            checkType(type, "an attribute");
                            const std::uint64_t count = integer(sizeBytes);
                            if (plausible(count, "attribute values", std::max<std::uint64_t>(1, typeSize(type))))
                                at += (count * typeSize(type) + 3) / 4 * 4;
                        }
                    };
                    integer(4);
                    const std::uint64_t ndims = integer(sizeBytes);
                    plausible(ndims, "dimensions", 4);
                    std::vector<std::uint64_t> lengths;
                    for (std::uint64_t i = 0; i < ndims && !bad; ++i)
                    {
                        skipName("dimension");
                        lengths.push_back(integer(sizeBytes));
                    }
                    skipAttributes();
                    integer(4);
                    const std::uint64_t nvars = integer(sizeBytes);
                    plausible(nvars, "variables", 4);
                    std::uint64_t recsize = 0, end = 0;
                    std::vector<std::pair<std::uint64_t, std::uint64_t>> records;  // (begin, vsize)
                    for (std::uint64_t i = 0; i < nvars && !bad; ++i)
                    {
                        skipName("variable");
                        const std::uint64_t rank = integer(sizeBytes);
                        if (!bad && rank > NC_MAX_VAR_DIMS)
                        {
                            header.problem = "a variable of rank " + std::to_string(rank) + " at byte " +
                                             std::to_string(at - sizeBytes) + " (at most " +
                                             std::to_string(NC_MAX_VAR_DIMS) + ")";
                            bad = true;
                        }
                        bool record = false;
                        for (std::uint64_t d = 0; d < rank && !bad; ++d)
                        {
                            const std::uint64_t id = integer(sizeBytes);
                            if (d == 0 && id < lengths.size() && lengths[id] == 0)
                                record = true;
                        }
                        skipAttributes();
                        checkType(integer(4), "a variable");
                        const std::uint64_t vsize = integer(sizeBytes);
                        const std::uint64_t begin = integer(offsetBytes);
                        if (record)
                        {
                            recsize += vsize;
                            records.emplace_back(begin, vsize);
                        }
                        else
                            end = std::max(end, begin + vsize);
                    }
                    for (const auto &[begin, vsize] : records)
                        if (numrecs > 0)
                            end = std::max(end, begin + (numrecs - 1) * recsize + vsize);
                    header.dataEnd = bad ? 0 : end;
                    return header;
                }
            }  // namespace

            void File::checkClassicHeader() const
            {
                // netCDF-3 (CDF-1, -2, -5; netCDF-4 files are HDF5) readers return fill values past the end of a cut
                // file instead of failing, so compare the file's size with where its header says the data ends.
                char magic[4] = {0, 0, 0, 0};
                std::ifstream(path_, std::ios::binary).read(magic, 4);
                if (magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F' ||
                    (magic[3] != 1 && magic[3] != 2 && magic[3] != 5))
                    return;
                const ClassicHeader header = walkClassicHeader(path_);
                if (!header.problem.empty())
                    fail("malformed header: " + header.problem);
                const std::uintmax_t size = std::filesystem::file_size(path_), needed = header.dataEnd;
                if (size < needed)
                    fail("truncated: the file has " + std::to_string(size) + " bytes, its header describes " +
                         std::to_string(needed));
            }

            File::~File()
            {
                if (id_ >= 0)
                    nc_close(id_);
            }

            void File::check(int status, const std::string &what) const
            {
                if (status != NC_NOERR)
                    throw InputError(path_ + ": " + what + " (" + nc_strerror(status) + ")");
            }

            void File::fail(const std::string &problem) const
            {
                throw InputError(path_ + ": " + problem);
            }

            std::optional<int> File::findVariable(const std::string &name) const
            {
                int var;
                if (nc_inq_varid(id_, name.c_str(), &var) != NC_NOERR)
                    return std::nullopt;
                return var;
            }

            std::vector<int> File::variablesWithStandardName(const std::string &standardName) const
            {
                int count;
                check(nc_inq_nvars(id_, &count), "cannot list variables");
                std::vector<int> found;
                for (int var = 0; var < count; ++var)
                    if (text(var, "standard_name") == standardName)
                        found.push_back(var);
                return found;
            }

            int File::type(int var) const
            {
                nc_type t;
                check(nc_inq_vartype(id_, var, &t), "cannot read the type of '" + variableName(var) + "'");
                return t;
            }

            std::string File::variableName(int var) const
            {
                char name[NC_MAX_NAME + 1];
                check(nc_inq_varname(id_, var, name), "cannot read a variable name");
                return name;
            }

            std::vector<int> File::dimensions(int var) const
            {
                int n;
                check(nc_inq_varndims(id_, var, &n), "cannot read the dimensions of '" + variableName(var) + "'");
                std::vector<int> dims(static_cast<std::size_t>(n));
                if (n > 0)
                    check(nc_inq_vardimid(id_, var, dims.data()),
                          "cannot read the dimensions of '" + variableName(var) + "'");
                return dims;
            }

            int File::dimensionCount() const
            {
                int n;
                check(nc_inq_ndims(id_, &n), "cannot list dimensions");
                return n;
            }

            std::string File::dimensionName(int dim) const
            {
                char name[NC_MAX_NAME + 1];
                check(nc_inq_dimname(id_, dim, name), "cannot read a dimension name");
                return name;
            }

            std::size_t File::dimensionLength(int dim) const
            {
                std::size_t n;
                check(nc_inq_dimlen(id_, dim, &n), "cannot read the length of dimension '" + dimensionName(dim) + "'");
                return n;
            }

            std::optional<int> File::coordinateVariable(int dim) const
            {
                const auto var = findVariable(dimensionName(dim));
                if (!var)
                    return std::nullopt;
                const auto dims = dimensions(*var);
                if (dims.size() != 1 || dims[0] != dim)
                    return std::nullopt;
                return var;
            }

            std::optional<std::string> File::text(int var, const std::string &attribute) const
            {
                nc_type type;
                std::size_t length;
                if (nc_inq_att(id_, var, attribute.c_str(), &type, &length) != NC_NOERR ||
                    (type != NC_CHAR && type != NC_STRING))
                    return std::nullopt;
                std::string value;
                if (type == NC_STRING)
                {
                    // NetCDF-4 string attributes: what the Copernicus Marine toolbox (v2) and its web form write.
                    if (length != 1)
                        fail("attribute '" + attribute + "' of '" + variableName(var) + "' holds " +
                             std::to_string(length) + " strings, expected one");
                    char *strings[1] = {nullptr};
                    check(nc_get_att_string(id_, var, attribute.c_str(), strings),
                          "cannot read attribute '" + attribute + "'");
                    value = strings[0] ? strings[0] : "";
                    nc_free_string(1, strings);
                }
                else
                {
                    value.assign(length, '\0');
                    check(nc_get_att_text(id_, var, attribute.c_str(), value.data()),
                          "cannot read attribute '" + attribute + "'");
                }
                while (!value.empty() &&
                       (value.back() == '\0' || std::isspace(static_cast<unsigned char>(value.back()))))
                    value.pop_back();
                return value;
            }

            std::vector<double> File::numbers(int var, const std::string &attribute) const
            {
                nc_type type;
                std::size_t length;
                if (nc_inq_att(id_, var, attribute.c_str(), &type, &length) != NC_NOERR || type == NC_CHAR ||
                    type == NC_STRING)
                    return {};
                std::vector<double> values(length);
                check(nc_get_att_double(id_, var, attribute.c_str(), values.data()),
                      "cannot read attribute '" + attribute + "' of '" + variableName(var) + "'");
                return values;
            }

            std::vector<double> File::read(int var) const
            {
                std::size_t total = 1;
                for (int dim : dimensions(var))
                    total *= dimensionLength(dim);
                std::vector<double> values(total);
                check(nc_get_var_double(id_, var, values.data()), "cannot read variable '" + variableName(var) + "'");
                return values;
            }

            void File::read(int var, const std::vector<std::size_t> &start, const std::vector<std::size_t> &count,
                            double *out) const
            {
                check(nc_get_vara_double(id_, var, start.data(), count.data(), out),
                      "cannot read variable '" + variableName(var) + "'");
            }

            Packing Packing::of(const File &file, int var)
            {
                Packing p;
                if (const auto s = file.numbers(var, "scale_factor"); !s.empty())
                    p.scale = s[0];
                if (const auto o = file.numbers(var, "add_offset"); !o.empty())
                    p.offset = o[0];
                p.fills = file.numbers(var, "_FillValue");
                if (p.fills.empty())
                {
                    // Without _FillValue the library's default fill for the type marks unwritten values.
                    switch (file.type(var))
                    {
                        case NC_BYTE:
                            p.fills.push_back(NC_FILL_BYTE);
                            break;
                        case NC_SHORT:
                            p.fills.push_back(NC_FILL_SHORT);
                            break;
                        case NC_INT:
                            p.fills.push_back(NC_FILL_INT);
                            break;
                        case NC_FLOAT:
                            p.fills.push_back(static_cast<double>(NC_FILL_FLOAT));
                            break;
                        case NC_DOUBLE:
                            p.fills.push_back(NC_FILL_DOUBLE);
                            break;
                        default:
                            break;
                    }
                }
                const auto missing = file.numbers(var, "missing_value");
                p.fills.insert(p.fills.end(), missing.begin(), missing.end());
                if (const auto range = file.numbers(var, "valid_range"); range.size() == 2)
                {
                    p.validMin = range[0];
                    p.validMax = range[1];
                }
                if (const auto v = file.numbers(var, "valid_min"); !v.empty())
                    p.validMin = v[0];
                if (const auto v = file.numbers(var, "valid_max"); !v.empty())
                    p.validMax = v[0];
                return p;
            }

            double Packing::decode(double raw) const
            {
                if (std::isnan(raw) || raw < validMin || raw > validMax)
                    return std::nan("");
                for (double f : fills)
                    if (raw == f)
                        return std::nan("");
                return raw * scale + offset;
            }

            std::string lower(std::string s)
            {
                std::transform(s.begin(), s.end(), s.begin(),
                               [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
                return s;
            }

            Role roleOf(const File &file, int var)
            {
                const std::string axis = lower(file.text(var, "axis").value_or(""));
                const std::string standard = lower(file.text(var, "standard_name").value_or(""));
                const std::string units = lower(file.text(var, "units").value_or(""));
                if (axis == "t" || standard == "time" || units.find(" since ") != std::string::npos)
                    return Role::Time;
                if (axis == "z" || standard == "depth" || standard == "altitude" || standard == "height" ||
                    file.text(var, "positive"))
                    return Role::Depth;
                static const std::vector<std::string> north = {"degrees_north", "degree_north", "degree_n",
                                                               "degrees_n",     "degreen",      "degreesn"};
                static const std::vector<std::string> east = {"degrees_east", "degree_east", "degree_e",
                                                              "degrees_e",    "degreee",     "degreese"};
                if (axis == "y" || standard == "latitude" ||
                    std::find(north.begin(), north.end(), units) != north.end())
                    return Role::Latitude;
                if (axis == "x" || standard == "longitude" || std::find(east.begin(), east.end(), units) != east.end())
                    return Role::Longitude;
                return Role::Unknown;
            }

            void requireDegrees(const File &file, int var, Role role)
            {
                const std::string standard = lower(file.text(var, "standard_name").value_or(""));
                const auto units = file.text(var, "units");
                const std::string u = lower(units.value_or(""));
                const bool projected = standard == "projection_x_coordinate" || standard == "projection_y_coordinate";
                const bool degrees = !units || u.rfind("degree", 0) == 0;
                if (!projected && degrees)
                    return;
                file.fail("coordinate '" + file.variableName(var) + "' is a projected " +
                          (role == Role::Latitude ? "y" : "x") + " axis (" +
                          (standard.empty() ? std::string("axis ") + (role == Role::Latitude ? "Y" : "X")
                                            : "standard_name " + standard) +
                          ", units '" + units.value_or("") +
                          "'), not longitude/latitude in degrees; only lon/lat grids are supported: regrid the file "
                          "to a regular lon/lat grid first (e.g. cdo remapbil or xESMF)");
            }

            namespace
            {
                /** Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's algorithm). */
                long long daysFromCivil(long long y, unsigned m, unsigned d)
                {
                    y -= m <= 2;
                    const long long era = (y >= 0 ? y : y - 399) / 400;
                    const unsigned yoe = static_cast<unsigned>(y - era * 400);
                    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
                    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
                    return era * 146097 + static_cast<long long>(doe) - 719468;
                }
            }  // namespace

            std::optional<double> parseIsoTime(const std::string &text)
            {
                static const std::regex pattern(
                    R"(^\s*(-?\d{1,4})-(\d{1,2})-(\d{1,2})(?:[T ]+(\d{1,2}):(\d{2})(?::(\d{2}(?:\.\d*)?))?)?\s*(Z|UTC|GMT|[+-]\d{1,2}(?::?\d{2})?)?\s*$)",
                    std::regex::icase);
                std::smatch m;
                if (!std::regex_match(text, m, pattern))
                    return std::nullopt;
                const long long year = std::stoll(m[1]);
                const unsigned month = static_cast<unsigned>(std::stoul(m[2])),
                               day = static_cast<unsigned>(std::stoul(m[3]));
                if (month < 1 || month > 12 || day < 1 || day > 31)
                    return std::nullopt;
                const double hour = m[4].matched ? std::stod(m[4]) : 0.0, minute = m[5].matched ? std::stod(m[5]) : 0.0;
                const double second = m[6].matched ? std::stod(m[6]) : 0.0;
                if (hour > 24 || minute > 59 || second >= 61)
                    return std::nullopt;
                double zone = 0.0;
                if (m[7].matched)
                {
                    const std::string z = m[7];
                    if (z[0] == '+' || z[0] == '-')
                    {
                        const std::string digits = std::regex_replace(z.substr(1), std::regex(":"), "");
                        const double hh =
                            std::stod(digits.substr(0, digits.size() > 2 ? digits.size() - 2 : digits.size()));
                        const double mm = digits.size() > 2 ? std::stod(digits.substr(digits.size() - 2)) : 0.0;
                        zone = (z[0] == '-' ? -1.0 : 1.0) * (hh * 3600.0 + mm * 60.0);
                    }
                }
                return static_cast<double>(daysFromCivil(year, month, day)) * 86400.0 + hour * 3600.0 + minute * 60.0 +
                       second - zone;
            }

            std::string isoTime(double epochSeconds)
            {
                const long long total = static_cast<long long>(std::floor(epochSeconds));
                long long days = total / 86400, rest = total % 86400;
                if (rest < 0)
                {
                    rest += 86400;
                    --days;
                }
                // Inverse of daysFromCivil.
                const long long z = days + 719468;
                const long long era = (z >= 0 ? z : z - 146096) / 146097;
                const unsigned doe = static_cast<unsigned>(z - era * 146097);
                const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
                const long long y = static_cast<long long>(yoe) + era * 400;
                const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
                const unsigned mp = (5 * doy + 2) / 153;
                const unsigned d = doy - (153 * mp + 2) / 5 + 1;
                const unsigned mo = mp < 10 ? mp + 3 : mp - 9;
                char buffer[64];
                std::snprintf(buffer, sizeof buffer, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", y + (mo <= 2), mo, d,
                              rest / 3600, (rest / 60) % 60, rest % 60);
                return buffer;
            }

            std::optional<std::pair<double, double>> parseTimeUnits(const std::string &units)
            {
                static const std::regex pattern(R"(^\s*(\w+)\s+since\s+(.+)$)", std::regex::icase);
                std::smatch m;
                if (!std::regex_match(units, m, pattern))
                    return std::nullopt;
                const std::string unit = lower(m[1]);
                double seconds;
                if (unit == "seconds" || unit == "second" || unit == "secs" || unit == "sec" || unit == "s")
                    seconds = 1.0;
                else if (unit == "minutes" || unit == "minute" || unit == "mins" || unit == "min")
                    seconds = 60.0;
                else if (unit == "hours" || unit == "hour" || unit == "hrs" || unit == "hr" || unit == "h")
                    seconds = 3600.0;
                else if (unit == "days" || unit == "day" || unit == "d")
                    seconds = 86400.0;
                else
                    return std::nullopt;
                const auto epoch = parseIsoTime(m[2]);
                if (!epoch)
                    return std::nullopt;
                return std::make_pair(seconds, *epoch);
            }

            namespace
            {
                /** Canonical unit text: lower case, unit words shortened, separators removed. */
                std::string canonicalUnit(const std::string &units)
                {
                    std::string s = lower(units);
                    for (const auto &[from, to] :
                         std::vector<std::pair<std::string, std::string>>{{"centimeters", "cm"},
                                                                          {"centimetres", "cm"},
                                                                          {"centimeter", "cm"},
                                                                          {"centimetre", "cm"},
                                                                          {"meters", "m"},
                                                                          {"metres", "m"},
                                                                          {"meter", "m"},
                                                                          {"metre", "m"},
                                                                          {"seconds", "s"},
                                                                          {"second", "s"},
                                                                          {"sec", "s"},
                                                                          {"**", ""},
                                                                          {"^", ""},
                                                                          {".", ""},
                                                                          {" ", ""}})
                    {
                        for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
                            s.replace(at, from.size(), to);
                    }
                    return s;
                }
            }  // namespace

            std::optional<double> velocityUnitFactor(const std::string &units)
            {
                const std::string s = canonicalUnit(units);
                if (s == "m/s" || s == "ms-1")
                    return 1.0;
                if (s == "cm/s" || s == "cms-1")
                    return 0.01;
                return std::nullopt;
            }

            std::optional<double> lengthUnitFactor(const std::string &units)
            {
                const std::string s = canonicalUnit(units);
                if (s == "m")
                    return 1.0;
                if (s == "km")
                    return 1000.0;
                return std::nullopt;
            }
        }  // namespace netcdf
    }      // namespace glider
}  // namespace ompl
