"""The include rule of docs/architecture.md: a layer includes only itself and the layers below it, always by its
"ompl_glider/..." name (never a relative "../" path), and the pure layers (and io) include no OMPL. Checked on every
header and source of the library, the CLI and the bindings, and against the layer targets of CMakeLists.txt, which
make the build itself refuse an upward include."""
import os
import pathlib
import re

ROOT = pathlib.Path(os.environ.get("OMPL_GLIDER_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))

PURE = ["util", "model", "netcdf", "flow", "env", "steer", "tdsp"]
# Each layer and what it may include besides itself, lowest first.
ALLOWED = {
    "util": [],
    "model": ["util"],
    "netcdf": ["util", "model"],
    "flow": ["util", "model", "netcdf"],
    "env": ["util", "model", "netcdf", "flow"],
    "steer": ["util", "model", "netcdf", "flow", "env"],
    "tdsp": ["util", "model", "netcdf", "flow", "env", "steer"],
    "base": PURE,
    "planners": PURE + ["base"],
    "io": PURE,
    "app": PURE + ["base", "planners", "io"],
    "cli": PURE + ["base", "planners", "io", "app"],
    "python": PURE + ["base", "planners", "io", "app"],
}
NO_OMPL = PURE + ["io"]
OWN = re.compile(r'^\s*#\s*include\s+"ompl_glider/([a-z_]+)/')
OMPL = re.compile(r"^\s*#\s*include\s+<ompl/")
RELATIVE = re.compile(r'^\s*#\s*include\s+"\.\.?/')
# A layer target in CMakeLists.txt: ompl_glider_add_layer(NAME [OMPL] [BELOW LAYER...] [USES TARGET...]).
CMAKE_LAYER = re.compile(r"^ompl_glider_add_layer\((\w+)([^)]*)\)", re.MULTILINE)


def files_of(layer):
    dirs = [ROOT / "include" / "ompl_glider" / layer, ROOT / "src" / layer]
    return [p for d in dirs if d.is_dir() for p in sorted(d.rglob("*")) if p.suffix in (".hpp", ".cpp")]


def violations():
    found = []
    for layer, allowed in ALLOWED.items():
        for path in files_of(layer):
            for number, line in enumerate(path.read_text().splitlines(), 1):
                where = "%s:%d" % (path.relative_to(ROOT), number)
                own = OWN.match(line)
                if own and own.group(1) != layer and own.group(1) not in allowed:
                    found.append("%s: %s includes %s" % (where, layer, own.group(1)))
                if layer in NO_OMPL and OMPL.match(line):
                    found.append("%s: %s must not include OMPL" % (where, layer))
                if RELATIVE.match(line):
                    found.append("%s: %s includes a relative path" % (where, layer))
    return found


def cmake_layers():
    """The layers below each layer target of CMakeLists.txt, as {layer: [layers below]}."""
    text = (ROOT / "CMakeLists.txt").read_text()
    layers = {}
    for name, arguments in CMAKE_LAYER.findall(text):
        words = arguments.split()
        below = words[words.index("BELOW") + 1:] if "BELOW" in words else []
        layers[name] = below[:below.index("USES")] if "USES" in below else below
    return layers


def test_every_layer_exists():
    for layer in ALLOWED:
        assert files_of(layer), "no files for layer " + layer


def test_no_layer_includes_a_layer_above_it():
    assert violations() == []


def test_the_rule_catches_an_upward_include(tmp_path, monkeypatch):
    # The check itself: a planners file that includes io is reported.
    (tmp_path / "include" / "ompl_glider" / "planners").mkdir(parents=True)
    (tmp_path / "src").mkdir()
    for layer in ALLOWED:
        (tmp_path / "src" / layer).mkdir(exist_ok=True)
        (tmp_path / "src" / layer / "X.cpp").write_text("// empty\n")
    (tmp_path / "src" / "planners" / "X.cpp").write_text('#include "ompl_glider/io/Scenario.hpp"\n')
    (tmp_path / "src" / "tdsp" / "X.cpp").write_text("#include <ompl/base/Planner.h>\n")
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    found = violations()
    assert any("planners includes io" in v for v in found)
    assert any("tdsp must not include OMPL" in v for v in found)


def test_the_rule_catches_a_relative_include(tmp_path, monkeypatch):
    # A relative path reaches another layer's private files without naming the layer, so it is refused everywhere.
    for layer in ALLOWED:
        (tmp_path / "src" / layer).mkdir(parents=True)
        (tmp_path / "src" / layer / "X.cpp").write_text("// empty\n")
    (tmp_path / "src" / "env" / "X.cpp").write_text('#include "../flow/Private.hpp"\n')
    (tmp_path / "src" / "io" / "X.cpp").write_text('#include "./Private.hpp"\n#include "Private.hpp"\n')
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    found = violations()
    assert found == ["src/env/X.cpp:1: env includes a relative path", "src/io/X.cpp:1: io includes a relative path"]


def test_the_layer_targets_follow_the_rule():
    # The build's layer targets (CMakeLists.txt) are the library's layers, each seeing exactly the layers this file
    # allows it, so the compiler refuses what violations() reports.
    library = {layer: allowed for layer, allowed in ALLOWED.items() if layer not in ("cli", "python")}
    assert cmake_layers() == library
