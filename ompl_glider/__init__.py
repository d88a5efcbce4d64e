"""ompl_glider: energy- and time-optimal planning for underwater gliders and surface vessels in ocean currents.

The compiled API (``load_scenario``, ``plan``, ``solve_tdsp``, ...) comes from the extension ``ompl_glider._core``
(pybind11) and is re-exported here. It is found next to this file (an installed package, or the build tree's copy)
or, for the source package of a checkout, in the build directory: ``$OMPL_GLIDER_BUILD_DIR`` when set, else the
checkout's ``build/``. The plotting half (:mod:`ompl_glider.plots`, :mod:`ompl_glider.page`,
:mod:`ompl_glider.mission_plots`) needs only NumPy and matplotlib and works without the extension; the API then
raises an ImportError saying how to build it.
"""

import glob as _glob
import importlib.machinery as _machinery
import os as _os
import sys as _sys

__version__ = "0.1.0"

# The names the compiled API provides (docs/python.md); without the extension they raise the build hint rather than
# AttributeError. tests/python/test_package.py checks that this covers every public name of _core.
_API = ("load_scenario", "plan", "solve_tdsp", "planners", "plan_stats", "run_columns", "Scenario", "InputError",
        "OutOfDomainError")

_BUILD_HINT = ("build it from the repository root with ./scripts/build.sh (or: cmake -S . -B build && "
               "cmake --build build), or set OMPL_GLIDER_BUILD_DIR to your build directory")


def _has_core(directory):
    suffixes = _machinery.EXTENSION_SUFFIXES
    return any(_os.path.isfile(_os.path.join(directory, "_core" + suffix)) for suffix in suffixes)


def _core_directory():
    """The directory holding _core for this package, or None (with why, for the hint)."""
    here = _os.path.dirname(_os.path.abspath(__file__))
    if _has_core(here):
        return here, None
    build = _os.environ.get("OMPL_GLIDER_BUILD_DIR")
    if build:
        origin = "OMPL_GLIDER_BUILD_DIR=%s" % build
    else:
        build = _os.path.join(_os.path.dirname(here), "build")
        origin = build
    candidate = _os.path.join(build, "python", "ompl_glider")
    if _has_core(candidate):
        return candidate, None
    other = _glob.glob(_os.path.join(_glob.escape(candidate), "_core.*"))
    if other:
        # A pyenv or venv python3 ahead of Debian's on PATH: the build is for /usr/bin/python3.
        return None, ("%s is built for another Python than %s (the build's is /usr/bin/python3 unless "
                      "-DPython_EXECUTABLE names another)" % (other[0], _sys.executable))
    return None, "no compiled module in %s" % origin


def _load_core():
    directory, problem = _core_directory()
    if directory is None:
        return None, problem
    if directory not in __path__:
        # The build tree's package directory becomes part of this package, so that `ompl_glider._core` is the
        # submodule the docs and the tests name; the source files stay first on the path.
        __path__.append(directory)
    try:
        from . import _core
    except ImportError as error:
        # Built for another Python, or its libraries are missing: say why in one line.
        return None, "it failed to load: %s" % str(error).splitlines()[0]
    return _core, None


_core, _core_problem = _load_core()
if _core is not None:
    globals().update({name: getattr(_core, name) for name in dir(_core) if not name.startswith("_")})


def __getattr__(name):
    if name in _API:
        raise ImportError("ompl_glider.%s needs the compiled module ompl_glider._core: %s; %s"
                          % (name, _core_problem, _BUILD_HINT), name="ompl_glider._core")
    raise AttributeError("module 'ompl_glider' has no attribute %r" % name)
