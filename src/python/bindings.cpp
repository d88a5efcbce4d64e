// ompl_glider._core: the high-level API for Python (docs/python.md). Scenarios load from a file or a dict, plans
// come back as the result.json dict with NumPy arrays, TDSP graphs solve from the issue-6 graph dict.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/app/RunColumns.hpp"
#include "ompl_glider/app/ScenarioSummary.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/app/Tradeoff.hpp"
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/io/TdspJson.hpp"
#include "ompl_glider/steer/PlanStats.hpp"
#include "ompl_glider/tdsp/PfTdspSolver.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Progress.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using namespace ompl::glider;

namespace
{
    // JSON crosses the boundary as text through Python's json module: exact for every JSON value, no hand-written
    // converter to keep in step with nlohmann.
    py::object toPython(const nlohmann::json &value)
    {
        return py::module_::import("json").attr("loads")(value.dump());
    }

    std::string jsonText(const py::object &value)
    {
        return py::module_::import("json").attr("dumps")(value).cast<std::string>();
    }

    // The arrays a script computes with: trajectory (n x 4), and waypoints and segments as plain dicts.
    py::dict withArrays(const py::dict &result)
    {
        py::module_ np = py::module_::import("numpy");
        result["trajectory"] = np.attr("asarray")(result["trajectory"], "float64").attr("reshape")(-1, 4);
        if (result.contains("trajectory_lonlat"))
            result["trajectory_lonlat"] =
                np.attr("asarray")(result["trajectory_lonlat"], "float64").attr("reshape")(-1, 2);
        return result;
    }

    // A table of the C++ side (statistics, benchmark columns) as a list of dicts, one a row.
    template <typename Row, typename ToDict>
    py::list rowsToPython(const std::vector<Row> &rows, const ToDict &toDict)
    {
        py::list out;
        for (const Row &row : rows)
            out.append(toDict(row));
        return out;
    }

    struct PyScenario
    {
        std::shared_ptr<const Scenario> scenario;
    };

    PyScenario loadFromPython(const py::object &source, const std::string &baseDir)
    {
        std::shared_ptr<Scenario> scenario;
        if (py::isinstance<py::dict>(source))
            // JSON is YAML, so a dict goes through the same loader and the same checks as a file.
            scenario = std::make_shared<Scenario>(loadScenarioFromString(jsonText(source), "<dict>", baseDir));
        else if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__"))
            scenario = std::make_shared<Scenario>(
                loadScenario(py::module_::import("os").attr("fspath")(source).cast<std::string>()));
        else
            throw py::type_error("load_scenario: expected a path or a dict, got " +
                                 py::str(source.get_type()).cast<std::string>());
        return PyScenario{scenario};
    }

    /** Scenario and load_scenario. */
    void bindScenario(py::module_ &m)
    {
        py::class_<PyScenario>(m, "Scenario", "A loaded, validated scenario (see docs/scenario.md).")
            .def_property_readonly("name", [](const PyScenario &s) { return s.scenario->name; })
            .def_property_readonly("path", [](const PyScenario &s) { return s.scenario->path; })
            .def_property_readonly("vehicle", [](const PyScenario &s) { return toString(s.scenario->vehicle); })
            .def_property_readonly("objective", [](const PyScenario &s) { return toString(s.scenario->objective); })
            .def_property_readonly("planner", [](const PyScenario &s) { return s.scenario->planner.name; })
            .def_property_readonly("geographic", [](const PyScenario &s) { return s.scenario->geo.has_value(); })
            .def_property_readonly("origin",
                                   [](const PyScenario &s) -> py::object
                                   {
                                       if (!s.scenario->geo)
                                           return py::none();
                                       return py::make_tuple(s.scenario->geo->lon0(), s.scenario->geo->lat0());
                                   })
            .def_property_readonly("source", [](const PyScenario &s)
                                   { return toPython(nlohmann::json::parse(s.scenario->sourceJson, nullptr, false)); })
            .def("summary", [](const PyScenario &s) { return summarizeScenario(*s.scenario); })
            .def(
                "flow",
                [](const PyScenario &s, const py::object &points, double t)
                {
                    // (u, v, w) at an (n x 3) array of (x, y, z) positions.
                    py::module_ np = py::module_::import("numpy");
                    py::object p = np.attr("asarray")(points, "float64").attr("reshape")(-1, 3);
                    const auto rows = p.attr("shape").cast<py::tuple>()[0].cast<std::size_t>();
                    py::list out;
                    for (std::size_t i = 0; i < rows; ++i)
                    {
                        py::object row = p[py::int_(i)];
                        const Eigen::Vector3d q(row[py::int_(0)].cast<double>(), row[py::int_(1)].cast<double>(),
                                                row[py::int_(2)].cast<double>());
                        const Eigen::Vector3d v = s.scenario->flow->velocity(q, t);
                        out.append(py::make_tuple(v.x(), v.y(), v.z()));
                    }
                    return np.attr("asarray")(out, "float64").attr("reshape")(-1, 3);
                },
                py::arg("points"), py::arg("t") = 0.0, "Flow (u east, v north, w up) in m/s at (n x 3) positions.")
            .def("__repr__",
                 [](const PyScenario &s)
                 {
                     return "<ompl_glider.Scenario '" + s.scenario->name + "' " + toString(s.scenario->vehicle) + ", " +
                            toString(s.scenario->objective) + ", planner " + s.scenario->planner.name + ">";
                 });

        m.def("load_scenario", &loadFromPython, py::arg("source"), py::arg("base_dir") = std::string("."),
              "Load and validate a scenario from a YAML/JSON file or from a dict (relative data paths resolve against "
              "base_dir). Raises InputError (a ValueError) naming the key and the problem.");
    }

    /** What the core offers: planners, plan_stats, run_columns. */
    void bindCatalogues(py::module_ &m)
    {
        m.def(
            "planners", [] { return PlannerRegistry::global().names(); },
            "Names of the planners plan() can run: every planner of the registry.");

        m.def(
            "plan_stats",
            []
            {
                return rowsToPython(planStats(),
                                    [](const PlanStatInfo &info) {
                                        return py::dict("name"_a = info.name, "unit"_a = info.unit,
                                                        "description"_a = info.description);
                                    });
            },
            "Every statistic a plan's 'stats' may hold, in a fixed order: [{name, unit, description}] "
            "(docs/result-json.md).");

        m.def(
            "run_columns",
            []
            {
                return rowsToPython(runColumns(),
                                    [](const RunColumnInfo &info) {
                                        return py::dict("name"_a = databaseColumn(info.column), "type"_a = info.type,
                                                        "description"_a = info.description);
                                    });
            },
            "The columns `ompl_glider benchmark` adds to every run, by their database names: [{name, type, "
            "description}].");
    }

    /** plan: a scenario planned as the CLI plans it. */
    void bindPlan(py::module_ &m)
    {
        m.def(
            "plan",
            [](const PyScenario &s, const py::object &planner, const py::object &timeLimit, const py::dict &params,
               const py::object &outDir, bool flowSamples, bool quiet)
            {
                const Scenario &scenario = *s.scenario;
                SolveOptions options;
                if (!planner.is_none())
                {
                    options.planner = planner.cast<std::string>();
                    const std::string problem = checkSolvablePlanner(*options.planner);
                    if (!problem.empty())
                        throw InputError("plan: planner: " + problem);
                }
                if (!timeLimit.is_none())
                    options.timeLimit = timeLimit.cast<double>();
                for (const auto &item : params)
                    options.params[py::str(item.first).cast<std::string>()] = py::str(item.second).cast<std::string>();
                MissionOutcome outcome;
                nlohmann::json result, samples;
                {
                    py::gil_scoped_release release;
                    // quiet silences progress and OMPL's console for this call only.
                    const bool wasQuiet = Progress::defaultQuiet();
                    const ompl::msg::LogLevel wasLevel = ompl::msg::getLogLevel();
                    Progress::setDefaultQuiet(quiet || wasQuiet);
                    if (quiet)
                        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
                    auto restore = [&]
                    {
                        Progress::setDefaultQuiet(wasQuiet);
                        ompl::msg::setLogLevel(wasLevel);
                    };
                    try
                    {
                        // The CLI's entry: the deadline, the departure window, the replay and the front alike.
                        outcome = planMission(makeMission(scenario, options));
                    }
                    catch (...)
                    {
                        restore();
                        throw;
                    }
                    restore();
                    result = planToJson(outcome.plan, &scenario, outcome.extras);
                    if (flowSamples && scenario.flow)
                        samples = flowSamplesToJson(outcome.plan, scenario);
                    if (!outDir.is_none())
                    {
                        py::gil_scoped_acquire acquire;
                        const std::string dir = py::module_::import("os").attr("fspath")(outDir).cast<std::string>();
                        py::gil_scoped_release again;
                        writeResultJson(outcome.plan, scenario, dir + "/result.json", outcome.extras);
                    }
                }
                py::dict out = withArrays(toPython(result).cast<py::dict>());
                if (!samples.is_null())
                    out["flow_samples"] = toPython(samples);
                return out;
            },
            py::arg("scenario"), py::arg("planner") = py::none(), py::arg("time_limit") = py::none(),
            py::arg("params") = py::dict(), py::arg("out_dir") = py::none(), py::arg("flow_samples") = true,
            py::arg("quiet") = true,
            "Plan a scenario with its planner (or `planner`) as `ompl_glider plan` does (goal.arrive_by_s, "
            "departure_window_s, the replay in the true flow and the energy-time front included), returning the "
            "result.json dict (docs/result-json.md) with trajectory as an (n x 4) NumPy array [t, x, y, z] and, with "
            "flow_samples, the flow_samples.json dict the plots draw. With out_dir, also writes result.json and "
            "flow_samples.json there.");
    }

    /** solve_tdsp: a time-dependent graph solved by PF-TDSP. */
    void bindTdsp(py::module_ &m)
    {
        m.def(
            "solve_tdsp",
            [](const py::object &graph, std::size_t maxIterations)
            {
                std::string text, source;
                if (py::isinstance<py::dict>(graph))
                {
                    text = jsonText(graph);
                    source = "<dict>";
                }
                else
                {
                    source = py::module_::import("os").attr("fspath")(graph).cast<std::string>();
                    text = py::module_::import("pathlib").attr("Path")(source).attr("read_text")().cast<std::string>();
                }
                std::string result;
                {
                    py::gil_scoped_release release;
                    const TdspProblem problem = parseTdspProblem(text, source);
                    PfTdspSolver solver(problem.graph);
                    const auto start = std::chrono::steady_clock::now();
                    solver.solve(maxIterations);
                    const double seconds =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                    result = writeTdspResult(problem, solver, seconds);
                }
                return toPython(nlohmann::json::parse(result));
            },
            py::arg("graph"), py::arg("max_iterations") = 100000,
            "Solve a time-dependent graph (issue 6's graph JSON, as a dict or a file) with the PF-TDSP solver; returns "
            "the result dict (travel_time, policy, queries, departure_windows).");
    }
}  // namespace

PYBIND11_MODULE(_core, m)
{
    m.doc() = "ompl_glider's C++ core: scenarios, planning, TDSP";
    py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
    py::register_exception<OutOfDomainError>(m, "OutOfDomainError", PyExc_ValueError);

    bindScenario(m);
    bindCatalogues(m);
    bindPlan(m);
    bindTdsp(m);
}
