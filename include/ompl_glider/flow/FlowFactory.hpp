#ifndef OMPL_GLIDER_FLOW_FLOW_FACTORY_
#define OMPL_GLIDER_FLOW_FLOW_FACTORY_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/flow/GeoFrame.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Parameters of an analytic flow: key -> numbers (a scalar is a one-element vector). */
        using FlowParams = std::map<std::string, std::vector<double>>;

        /** \brief Names of the analytic flow types: none, uniform, linear_shear, depth_decaying, source_sink,
            taylor_green, taylor_green_sweeping, vortex_sequence, double_gyre, tide. */
        std::vector<std::string> analyticFlowTypes();

        /** \brief Build an analytic flow by type name from its parameters (defaults documented in docs/flows.md).
            Throws InputError "key 'k': problem" for an unknown type, an unknown key, a wrong arity or a non-finite
            value; the caller prefixes the file and line. */
        std::shared_ptr<FlowField> makeAnalyticFlow(const std::string &type, const FlowParams &params);

        /** \brief Options of a CF-convention NetCDF current file (HYCOM, CMEMS, ...). */
        struct NetcdfFlowOptions
        {
            /** \brief File path. */
            std::string path;
            /** \brief Variable-name overrides for u, v, w ("" = find by CF standard_name / known names). */
            std::string uName, vName, wName;
            /** \brief If true, times beyond the last field hold it (the thesis's assumption); else an error. */
            bool holdBeyondForecast{false};
            /** \brief The scenario's departure epoch as ISO-8601 UTC; empty if departureTimeS is used instead. */
            std::string departureIso;
            /** \brief Departure time (s) after the file's first time, when departureIso is empty. */
            double departureTimeS{0.0};
            /** \brief The departure epoch (s since 1970-01-01T00:00Z), over departureIso and departureTimeS: how the
                later forecasts and the truth of one mission share the clock of its first file. */
            std::optional<double> departureEpoch;
        };

        /** \brief The departure epoch (s since 1970-01-01T00:00Z) that loadNetcdfFlow() gives \a options: scenario
            time 0. Throws InputError as loadNetcdfFlow() does for an unreadable file or a bad departure. */
        double netcdfDepartureEpoch(const NetcdfFlowOptions &options);

        /** \brief Load a NetCDF forecast into a gridded flow in the local frame; scenario time 0 is the departure
            epoch. Throws InputError "FILE: problem" for a missing, truncated or garbage file, missing variables or
            wrong units. */
        std::shared_ptr<FlowField> loadNetcdfFlow(const NetcdfFlowOptions &options, const GeoFrame &frame);

        class GriddedFlow;

        /** \brief The members of a NetCDF ensemble file (loadNetcdfMembers()). */
        struct NetcdfMembers
        {
            /** \brief Each member as loadNetcdfFlow() loads one field, in the order of the member dimension. */
            std::vector<std::shared_ptr<GriddedFlow>> flows;
            /** \brief Where each came from: "FILE[DIM=K]" for the K-th (0-based) along the member dimension DIM,
                or FILE for a file without one; also the flow's name in its messages. */
            std::vector<std::string> sources;
        };

        /** \brief The members of a NetCDF ensemble file: along its member dimension (one named realization, member,
            ensemble or number, or whose coordinate has the CF standard_name realization), or the file as a single
            member when it has none; loadNetcdfFlow() refuses a file with a member dimension. Throws InputError
            "FILE: problem" as loadNetcdfFlow() does, and for a member dimension of fewer than 2. */
        NetcdfMembers loadNetcdfMembers(const NetcdfFlowOptions &options, const GeoFrame &frame);

        /** \brief Seconds since 1970-01-01T00:00Z of an ISO-8601 UTC time, or nothing if it is not one. */
        std::optional<double> isoEpoch(const std::string &iso);

        /** \brief The ISO-8601 UTC text ("YYYY-MM-DDThh:mm:ssZ") of seconds since 1970-01-01T00:00Z. */
        std::string isoText(double epoch);

        /** \brief The (lon, lat) (deg) of the centre of a NetCDF forecast's horizontal grid, for a default frame. */
        std::pair<double, double> netcdfFlowCenter(const std::string &path);
    }  // namespace glider
}  // namespace ompl

#endif
