"""The shape of the code: plugins use only the public API, uavdsl names no plugin, and the
import graph has no cycle — between files or between packages, ``TYPE_CHECKING`` and imports
inside functions included (a cycle there is a cycle of the design even when Python copes)."""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

from uavdsl.contract.registry import builtin_registry

ROOT = Path(__file__).resolve().parents[1]
PACKAGE, PLUGINS = ROOT / "uavdsl", ROOT / "plugins"

#: Modules outside ``uavdsl`` a built-in plugin may import besides ``uavdsl.plugin``.
THIRD_PARTY = {
    "numpy",
    "pyomo",
    "pydantic",
    "yaml",
    "typer",
    "matplotlib",
    "shapely",
    "pyproj",
    "networkx",
    "aerofiles",
}
#: Modules of uavdsl that write missions as a user would (YAML text with plugin sections): the
#: paper's benchmark family. They name sections, never import or read a plugin.
MISSION_WRITERS = {"uavdsl/bench/family.py"}


def _imports(path: Path) -> Iterator[tuple[int, str, list[str]]]:
    """(line, module, names) of every import in the file, at any depth."""
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name, []
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.lineno, node.module, [a.name for a in node.names]


def _module(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[0] == "plugins":
        parts[0] = "uavdsl_plugins"
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _files(folder: Path) -> list[Path]:
    return sorted(p for p in folder.rglob("*.py") if "__pycache__" not in p.parts)


def _requires(name: str) -> set[str]:
    """Everything plugin ``name`` requires, directly or not, and the core."""
    reg = builtin_registry()
    out, stack = {"core"}, list(reg[name].requires)
    while stack:
        dep = stack.pop()
        if dep not in out:
            out.add(dep)
            stack.extend(reg[dep].requires)
    return out


def _plugin_of(path: Path) -> str:
    return path.relative_to(PLUGINS).parts[0]


@pytest.mark.parametrize("path", _files(PLUGINS), ids=lambda p: str(p.relative_to(ROOT)))
def test_plugins_import_only_the_public_api(path: Path) -> None:
    """A built-in plugin imports ``uavdsl.plugin`` and nothing else of uavdsl; of another
    plugin, only the package's face (``uavdsl_plugins.core``), and only of one it requires."""
    if path.parent == PLUGINS:
        return  # plugins/__init__.py
    own = _plugin_of(path)
    bad = []
    for line, module, _ in _imports(path):
        top = module.split(".")[0]
        if module == "uavdsl.plugin":
            continue
        if top == "uavdsl":
            bad.append(f"{line}: {module} is private (use uavdsl.plugin)")
        elif top == "uavdsl_plugins":
            parts = module.split(".")
            other = parts[1] if len(parts) > 1 else ""
            if other == own:
                continue
            if len(parts) != 2:
                bad.append(f"{line}: {module} is another plugin's internals (import its package)")
            elif other not in _requires(own):
                bad.append(f"{line}: {module}: plugin {own!r} does not require {other!r}")
        elif top not in THIRD_PARTY and top not in _stdlib():
            bad.append(f"{line}: {module} is not a dependency a plugin may use")
    assert not bad, "\n".join(bad)


def _stdlib() -> frozenset[str]:
    import sys

    return frozenset(sys.stdlib_module_names) | {"__future__"}


def test_uavdsl_names_no_plugin() -> None:
    """No module of uavdsl imports a plugin or spells a plugin's name (the contract's base
    plugin only as ``CORE``, defined once): what a plugin adds reaches the engine through hooks
    and typed context."""
    names = {p.name for p in builtin_registry()}
    bad = []
    for path in _files(PACKAGE):
        rel = str(path.relative_to(ROOT))
        for line, module, _ in _imports(path):
            if module.split(".")[0] == "uavdsl_plugins":
                bad.append(f"{rel}:{line}: imports {module}")
        if rel in MISSION_WRITERS:
            continue
        # contract/plugin.py defines CORE = "core", the one spelling allowed
        names_here = names - {"core"} if rel == "uavdsl/contract/plugin.py" else names
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                head = node.value.split(".")[0]
                if head in names_here and (node.value == head or node.value[len(head)] == "."):
                    bad.append(f"{rel}:{node.lineno}: names plugin {node.value!r}")
    assert not bad, "\n".join(bad)


def _graph(files: list[Path], node_of: dict[str, str]) -> dict[str, set[str]]:
    """Edges between nodes (``node_of``: module → node) of every import among ``files``."""
    edges: dict[str, set[str]] = {n: set() for n in node_of.values()}
    for path in files:
        src = node_of[_module(path)]
        for _, module, names in _imports(path):
            targets = [f"{module}.{n}" for n in names if f"{module}.{n}" in node_of] or [module]
            for target in targets:
                if target in node_of and node_of[target] != src:
                    edges[src].add(node_of[target])
    return edges


def _cycle(edges: dict[str, set[str]]) -> list[str] | None:
    """One cycle of the directed graph, or ``None``."""
    state: dict[str, int] = {}
    trail: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        trail.append(n)
        for m in sorted(edges[n]):
            if state.get(m) == 1:
                return [*trail[trail.index(m) :], m]
            if m not in state and (found := visit(m)):
                return found
        state[n] = 2
        trail.pop()
        return None

    for n in sorted(edges):
        if n not in state and (found := visit(n)):
            return found
    return None


def test_no_import_cycle_between_files() -> None:
    files = _files(PACKAGE)
    modules = {_module(p): _module(p) for p in files}
    found = _cycle(_graph(files, modules))
    assert found is None, " -> ".join(found or [])


def test_no_import_cycle_between_packages() -> None:
    """The floors: ``uavdsl.mission`` below ``uavdsl.contract`` below ``uavdsl.loading`` and so
    on — no package imports one that imports it back."""
    files = _files(PACKAGE)
    nodes = {}
    for p in files:
        parts = _module(p).split(".")
        nodes[_module(p)] = ".".join(parts[:2])
    found = _cycle(_graph(files, nodes))
    assert found is None, " -> ".join(found or [])


@pytest.mark.parametrize(
    "path",
    [p for p in [*_files(PACKAGE), *_files(PLUGINS)] if not p.is_relative_to(PLUGINS / "core")],
    ids=lambda p: str(p.relative_to(ROOT)),
)
def test_only_the_core_reads_its_block_by_name(path: Path) -> None:
    """Outside ``plugins/core`` the core's variables are read as ``ctx.core`` / ``built.core``
    (``CoreVars``), never by name from its block: renaming one is then a type error."""
    text = path.read_text(encoding="utf-8")
    for pattern in ('block("core")', "model.core.", "model.core\n"):
        assert pattern not in text, f"{path.relative_to(ROOT)} reads the core's block by name"
