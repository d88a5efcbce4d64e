"""ompl_glider: energy- and time-optimal planning for underwater gliders and surface vessels in ocean currents.

The plotting half (:mod:`ompl_glider.plots`) needs only NumPy and matplotlib and works from the files the command
writes (result.json, flow_samples.json, TDSP results, Planner Arena databases). The compiled half
(``ompl_glider._core``, pybind11) loads scenarios, plans and solves TDSP graphs in-process; it is imported lazily so
that plotting works without it.
"""

import os as _os

__version__ = "0.1.0"

# A source checkout can use a build tree's compiled module: OMPL_GLIDER_CORE_DIR names the build's python directory
# (the ctest registration sets it), whose ompl_glider/ holds _core.
if _os.environ.get("OMPL_GLIDER_CORE_DIR"):
    __path__.append(_os.path.join(_os.environ["OMPL_GLIDER_CORE_DIR"], "ompl_glider"))

_CORE_NAMES = ("load_scenario", "plan", "solve_tdsp", "planners", "plan_stats", "run_columns", "Scenario")


def __getattr__(name):
    if name in _CORE_NAMES:
        try:
            from . import _core
        except ImportError as error:
            raise ImportError(
                "ompl_glider.%s needs the compiled module ompl_glider._core; build the project with "
                "-DOMPL_GLIDER_BUILD_PYTHON=ON and put the build's python directory on PYTHONPATH (%s)"
                % (name, error)) from error
        return getattr(_core, name)
    raise AttributeError("module 'ompl_glider' has no attribute %r" % name)
