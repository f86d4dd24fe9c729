"""The project's import graph keeps its layers: no cycles, and no module imports a higher layer.

Why a test: an import that reaches upwards (a component importing the closed loop, the
predictors importing the planner) ties parts together that the layout presents as separate,
and a function-level import that dodges a circle hides it from Python but not from a reader.
So every import counts here: module level, inside functions, and modules named by a string
that the code imports later (``importlib.import_module`` tables such as the CLI's commands).

Every ``.py`` file under ``p4p_sumo/`` and ``converters/`` is parsed with ``ast``; the
repository's ``converters/X`` is the module ``p4p_sumo.converters.X``, as installed.
"""

from __future__ import annotations

import ast
import functools
import itertools
from dataclasses import dataclass
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
ROOT_PACKAGE = "p4p_sumo"
#: Module name prefix -> folder of the repository that holds it.
SOURCE_DIRS = {"p4p_sumo": REPO_ROOT / "p4p_sumo", "p4p_sumo.converters": REPO_ROOT / "converters"}

#: Low -> high. A module may import modules of its own layer or below. An entry covers the module
#: of that name and, for a package, everything in it; the root package ``p4p_sumo`` covers only
#: its own ``__init__``. ``p4p_sumo.models`` is the lowest of the components (the shared
#: networks and training loop), hence a layer of its own below them.
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("core", ("p4p_sumo", "p4p_sumo.errors", "p4p_sumo.scenario", "p4p_sumo.trajectory", "p4p_sumo.geometry",
              "p4p_sumo.kinematics", "p4p_sumo.ego", "p4p_sumo.process")),
    ("converters", ("p4p_sumo.converters",)),
    ("synth", ("p4p_sumo.synth",)),
    ("sumo", ("p4p_sumo.sumo",)),
    ("evaluation", ("p4p_sumo.evaluation",)),
    ("models", ("p4p_sumo.models",)),
    ("components", ("p4p_sumo.relation", "p4p_sumo.trajectory_models", "p4p_sumo.predictors", "p4p_sumo.planner",
                    "p4p_sumo.agents")),
    ("simulation", ("p4p_sumo.simulation",)),
    ("outputs", ("p4p_sumo.batch", "p4p_sumo.render", "p4p_sumo.report")),
    ("commands", ("p4p_sumo.commands", "p4p_sumo.cli")),
)


@dataclass(frozen=True)
class ImportEdge:
    importer: str
    imported: str
    line: int
    how: str  # MODULE_LEVEL, IN_FUNCTION or BY_NAME

    def __str__(self) -> str:
        return f"{self.importer} -> {self.imported} (line {self.line}, {self.how})"


MODULE_LEVEL, IN_FUNCTION, BY_NAME = "module level", "inside a function", "named by a string"


def _module_name(path: Path) -> str:
    for prefix, folder in sorted(SOURCE_DIRS.items(), key=lambda kv: -len(kv[0])):
        if path.is_relative_to(folder):
            parts = list(path.relative_to(folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            return ".".join([prefix, *parts])
    raise ValueError(path)


@functools.cache
def project_modules() -> dict[str, Path]:
    """Module name -> source file, for every module of the project."""
    files = {path for folder in SOURCE_DIRS.values() for path in folder.rglob("*.py")}
    return {_module_name(path): path for path in sorted(files)}


class _ImportCollector(ast.NodeVisitor):
    """Project modules one file imports, with the line and whether the import runs in a function."""

    def __init__(self, module: str, is_package: bool, modules: dict[str, Path]):
        self.module, self.modules = module, modules
        self.package = module if is_package else module.rpartition(".")[0]
        self.edges: list[ImportEdge] = []
        self._function_depth = 0

    def _add(self, name: str, node: ast.AST) -> None:
        if name in self.modules and name != self.module:
            self.edges.append(ImportEdge(self.module, name, node.lineno, IN_FUNCTION if self._function_depth else MODULE_LEVEL))

    def _in_function(self, node: ast.AST) -> None:
        self._function_depth += 1
        self.generic_visit(node)
        self._function_depth -= 1

    visit_FunctionDef = visit_AsyncFunctionDef = visit_Lambda = _in_function

    def visit_Import(self, node: ast.Import) -> None:
        for alias in node.names:
            self._add(alias.name, node)

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        if node.level:  # relative: from the package, one level up per extra dot
            base = self.package.split(".")[: len(self.package.split(".")) - (node.level - 1)]
            source = ".".join(base + ([node.module] if node.module else []))
        else:
            source = node.module
        # Both run: the module named after ``from``, and each imported name that is a submodule.
        self._add(source, node)
        for alias in node.names:
            self._add(f"{source}.{alias.name}", node)

    def visit_Constant(self, node: ast.Constant) -> None:
        # "p4p_sumo.x.y" or "p4p_sumo.x.y:Name": a module the code imports by name when needed.
        if isinstance(node.value, str) and node.value.startswith(ROOT_PACKAGE + "."):
            name = node.value.partition(":")[0]
            if name in self.modules and name != self.module:
                self.edges.append(ImportEdge(self.module, name, node.lineno, BY_NAME))


@functools.cache
def import_edges() -> tuple[ImportEdge, ...]:
    modules = project_modules()
    edges: list[ImportEdge] = []
    for name, path in modules.items():
        collector = _ImportCollector(name, path.name == "__init__.py", modules)
        collector.visit(ast.parse(path.read_text(), filename=str(path)))
        edges.extend(collector.edges)
    return tuple(edges)


def layer_of(module: str) -> int | None:
    """Index in ``LAYERS`` of the longest entry covering ``module``; None if none does."""
    best: tuple[int, int] | None = None  # (entry length, layer)
    for index, (_, entries) in enumerate(LAYERS):
        for entry in entries:
            covers = module == entry or (entry != ROOT_PACKAGE and module.startswith(entry + "."))
            if covers and (best is None or len(entry) > best[0]):
                best = (len(entry), index)
    return None if best is None else best[1]


def _strongly_connected(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's strongly connected components with more than one module (iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    components.append(sorted(component))
    return components


def _one_cycle(component: list[str], edges: dict[tuple[str, str], ImportEdge]) -> list[ImportEdge]:
    """A shortest import circle through the component's first module, edge by edge."""
    members = set(component)
    start = component[0]
    came_from: dict[str, str] = {}
    frontier = [start]
    while frontier:
        following = []
        for node in frontier:
            for (a, b) in edges:
                if a == node and b in members and b not in came_from:
                    came_from[b] = node
                    following.append(b)
        if start in came_from:
            break
        frontier = following
    path = [start]
    while len(path) == 1 or path[-1] != start:
        path.append(came_from[path[-1]])
    path.reverse()
    return [edges[(a, b)] for a, b in itertools.pairwise(path)]


def _imports_between(importers: tuple[str, ...], imported: tuple[str, ...]) -> list[str]:
    def inside(module: str, packages: tuple[str, ...]) -> bool:
        return any(module == p or module.startswith(p + ".") for p in packages)

    return [str(e) for e in import_edges() if inside(e.importer, importers) and inside(e.imported, imported)]


def test_every_module_has_a_layer():
    unplaced = sorted(m for m in project_modules() if layer_of(m) is None)
    assert not unplaced, f"modules missing from LAYERS: {unplaced}"


def test_the_collector_sees_every_kind_of_import():
    edges = {(e.importer, e.imported): e for e in import_edges()}
    # module level, "from package import submodule", and a command named by string in the CLI
    assert ("p4p_sumo.synth", "p4p_sumo.synth.maps") in edges
    assert ("p4p_sumo.synth.generate", "p4p_sumo.synth.signals") in edges
    assert edges[("p4p_sumo.cli", "p4p_sumo.commands.run")].how == BY_NAME
    # function level, converters/ as p4p_sumo.converters
    assert edges[("p4p_sumo.batch.worker", "p4p_sumo.simulation.runner")].how == IN_FUNCTION
    assert ("p4p_sumo.simulation.runner", "p4p_sumo.converters.convert") in edges


def test_no_import_cycles():
    edges: dict[tuple[str, str], ImportEdge] = {}
    for e in import_edges():
        edges.setdefault((e.importer, e.imported), e)
    graph: dict[str, set[str]] = {m: set() for m in project_modules()}
    for a, b in edges:
        graph[a].add(b)
    cycles = _strongly_connected(graph)
    report = [f"{component}: " + "; ".join(str(e) for e in _one_cycle(component, edges)) for component in cycles]
    assert not cycles, "import cycles:\n" + "\n".join(report)


def test_no_module_imports_a_higher_layer():
    upward = []
    for e in import_edges():
        low, high = layer_of(e.importer), layer_of(e.imported)
        if low is not None and high is not None and high > low:
            upward.append(f"{e} [{LAYERS[low][0]} imports {LAYERS[high][0]}]")
    assert not upward, "imports of a higher layer:\n" + "\n".join(upward)


def test_relation_and_trajectory_models_import_nothing_from_each_other():
    found = (_imports_between(("p4p_sumo.relation",), ("p4p_sumo.trajectory_models",))
             + _imports_between(("p4p_sumo.trajectory_models",), ("p4p_sumo.relation",)))
    assert not found, "relation <-> trajectory_models:\n" + "\n".join(found)


def test_predictors_do_not_import_the_planner():
    found = _imports_between(("p4p_sumo.predictors",), ("p4p_sumo.planner",))
    assert not found, "predictors -> planner:\n" + "\n".join(found)


def test_models_import_no_component_above_them():
    found = _imports_between(("p4p_sumo.models",), ("p4p_sumo.relation", "p4p_sumo.trajectory_models",
                                                    "p4p_sumo.predictors"))
    assert not found, "models -> relation / trajectory_models / predictors:\n" + "\n".join(found)
