// The scenario loader's reader, shared by the files that read its key groups (Scenario.cpp: vehicle, bounds,
// environment, start, goal, planner; ScenarioFlow.cpp: flow, forecasts, truth, simulation). Private to io.
#ifndef OMPL_GLIDER_IO_SCENARIO_READER_
#define OMPL_GLIDER_IO_SCENARIO_READER_

#include <exception>
#include <memory>
#include <optional>
#include <string>
#include "YamlReader.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"

namespace ompl
{
    namespace glider
    {
        namespace scenario_io
        {
            constexpr double degToRad = 0.017453292519943295;
            /** The thesis's node glide angle (|gamma| = 0.2 rad) when a scenario gives only a ballast, or nothing. */
            constexpr double defaultGlide = 0.2;
            /** Default land-mask sampling along a segment for a NetCDF flow (m): well under a forecast cell. */
            constexpr double defaultLandMaskSpacing = 250.0;
            /** Default seabed clearance for real bathymetry (m), issue 3. */
            constexpr double defaultBathymetryClearance = 10.0;

            /** "(x, y, z)" of \a p for messages. */
            std::string point(const Eigen::Vector3d &p);
            /** Re-throw a lower layer's message "key 'k': problem" at key k of \a block (at the block's line if k is
                absent there); any other message at the block itself. */
            [[noreturn]] void rethrowAt(const std::exception &e, const YamlValue &block);
            /** \a path relative to \a baseDir unless absolute. */
            std::string resolvePath(const std::string &baseDir, const std::string &path);
            /** A 2-D point: [x, y] in metres, or {lon, lat} in degrees through the frame. */
            Eigen::Vector2d readPoint2(const YamlValue &v, const std::optional<GeoFrame> &frame);
            /** ISO-8601 UTC: YYYY-MM-DD[T ]hh:mm[:ss[.fff]] with Z, +00:00 or nothing. */
            void checkIso(const YamlValue &v);

            /** The scenario under construction and the blocks that several steps read. */
            struct Reader
            {
                std::shared_ptr<YamlOrigin> origin;
                std::string baseDir;
                const ScenarioLoadOptions &options;
                Scenario s;
                std::optional<YamlValue> startBlock, goalBlock;
                /** True when the flow came from a file and so carries a land mask. */
                bool gridded{false};
                /** The departure epoch (s since 1970) of a NetCDF flow: the clock later forecasts and the truth share.
                 */
                std::optional<double> epoch;

                void vehicle(const YamlValue &root);
                void frame(const YamlValue &root);
                void flow(const YamlValue &root, std::optional<YamlValue> departureKey);
                /** The key and resolved path of the file that sets a NetCDF flow block's clock and frame: `path`, or
                    without it the first file of `ensemble`. */
                std::pair<YamlValue, std::string> flowFile(const YamlValue &block) const;
                NetcdfFlowOptions netcdfOptions(const YamlValue &block, const std::string &path, bool hold) const;
                std::shared_ptr<FlowField> netcdf(const YamlValue &block, const std::string &path, bool hold) const;
                /** The block's `ensemble` (a file with a member dimension, or a list of files), read as the block's
                    own file is (variables, beyond_forecast, or \a hold), with paths relative to \a dir. */
                ForecastEnsemble ensemble(const YamlValue &block, const std::string &dir, bool hold) const;
                void ensembleOptions(const YamlValue &root);
                std::shared_ptr<FlowField> analytic(const YamlValue &block, const std::string &type) const;
                void forecasts(const YamlValue &flowBlock);
                void forecastList(const YamlValue &list, const std::string &dir);
                void truth(const YamlValue &root);
                void simulation(const YamlValue &root);
                void bounds(const YamlValue &root);
                void environment(const YamlValue &root);
                void startAndGoal();
                void planner(const YamlValue &root);
                void checkPlanner(const YamlValue &at, const std::string &name) const;
                Attitude attitude(const YamlValue &block, double defaultGlideAngle, double defaultHeading) const;
                void checkPlacement(const YamlValue &block, const Eigen::Vector3d &p, bool anyDepth) const;
            };
        }  // namespace scenario_io
    }      // namespace glider
}  // namespace ompl

#endif
