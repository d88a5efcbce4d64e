"""The source package is the real package: from the repository root, `import ompl_glider` finds the compiled module
in the build directory (OMPL_GLIDER_BUILD_DIR, set by the ctest registration, else the checkout's build/) and
re-exports its API, so that the README's command works; without the module the helpers still import and the API
says in one line how to build it."""
import os
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

# The README's command (README.md, "Python"), with a short time limit.
README_COMMAND = ("import ompl_glider as og; "
                  "og.plan(og.load_scenario('scenarios/default.yaml'), time_limit=3)")


def python(code, cwd, **env):
    """Run `python3 -c code` in cwd as a user would: no PYTHONPATH, only the given ompl_glider variables."""
    clean = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "OMPL_GLIDER_BUILD_DIR")}
    clean.update(env)
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, env=clean, capture_output=True, text=True,
                          timeout=300)


def build_env():
    build = os.environ.get("OMPL_GLIDER_BUILD_DIR")
    return {"OMPL_GLIDER_BUILD_DIR": build} if build else {}


def test_the_readme_command_works_from_the_repository_root():
    pytest.importorskip("ompl_glider._core", reason="ompl_glider._core not built")
    run = python(README_COMMAND, ROOT, **build_env())
    assert run.returncode == 0, run.stderr


def test_dir_lists_the_compiled_api():
    core = pytest.importorskip("ompl_glider._core", reason="ompl_glider._core not built")
    import ompl_glider as og

    public = {name for name in dir(core) if not name.startswith("_")}
    assert public == set(og._API)
    assert public <= set(dir(og))
    assert og.plan is core.plan and og.InputError is core.InputError


def test_the_default_build_directory_is_found(tmp_path):
    """A checkout with no OMPL_GLIDER_BUILD_DIR uses its own build/ (what users and CI have)."""
    core = pytest.importorskip("ompl_glider._core", reason="ompl_glider._core not built")
    shutil.copytree(os.path.join(ROOT, "ompl_glider"), tmp_path / "ompl_glider",
                    ignore=shutil.ignore_patterns("__pycache__"))
    built = tmp_path / "build" / "python" / "ompl_glider"
    built.mkdir(parents=True)
    os.symlink(core.__file__, built / os.path.basename(core.__file__))
    run = python("import ompl_glider as og; print(og._core.__file__); print(og.planners()[0])", tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stdout.splitlines()[0] == str(built / os.path.basename(core.__file__))


def test_without_the_compiled_module_the_helpers_work_and_the_api_says_how(tmp_path):
    pytest.importorskip("matplotlib")
    env = {"OMPL_GLIDER_BUILD_DIR": str(tmp_path), "MPLBACKEND": "Agg"}
    run = python("import ompl_glider.plots, ompl_glider.mission_plots, ompl_glider.page, ompl_glider.__main__",
                 ROOT, **env)
    assert run.returncode == 0, run.stderr
    run = python("import ompl_glider as og; og.plan", ROOT, **env)
    assert run.returncode == 1
    message = run.stderr.strip().splitlines()[-1]
    assert message.startswith("ImportError: ompl_glider.plan needs the compiled module")
    assert "./scripts/build.sh" in message and "OMPL_GLIDER_BUILD_DIR" in message
    # One exception, not a chain of them.
    assert run.stderr.count("Traceback") == 1
    run = python("import ompl_glider as og; print(hasattr(og, 'no_such_name'))", ROOT, **env)
    assert run.stdout.strip() == "False", run.stderr
    # A module built for another interpreter (a pyenv python3 ahead of Debian's) is named as such.
    built = tmp_path / "python" / "ompl_glider"
    built.mkdir(parents=True)
    (built / "_core.cpython-29-x86_64-linux-gnu.so").touch()
    run = python("import ompl_glider as og; og.plan", ROOT, **env)
    assert "is built for another Python than" in run.stderr.strip().splitlines()[-1]
