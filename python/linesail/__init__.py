"""linesail in Python: lines-first parachute deployment and line sail, from the Rust core.

Units are the paper's: ft, s, slug, lbf (lb), with angles in degrees in cases. A case is
changed by field path (``flight.aoa_deg``), as ``linesail run CASE --set PATH=VALUE`` does,
and every study gives what the command line's ``--json`` prints for the same arguments and
seed. See docs/guide/python.md.

    >>> import linesail
    >>> run = linesail.run(linesail.case("f111"))
    >>> run.summary["line_stretch_s"]          # doctest: +SKIP
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import CaseError, RenderError, RunError

__version__: str = _native.__version__

__all__ = [
    "Case",
    "CaseError",
    "Chain",
    "History",
    "RenderError",
    "Run",
    "RunError",
    "case",
    "cases",
    "converge",
    "field_paths",
    "has_renderer",
    "load",
    "map",
    "montecarlo",
    "run",
    "size",
    "sweep",
]

#: The summary figure a map shows unless told otherwise (``linesail map --metric``).
DEFAULT_METRIC = "max_overshoot_ft"

# How long one GIL-free wait lasts, s: the longest a Ctrl-C waits to be seen.
_SLICE_S = 0.05

Value = Union[bool, int, float, str]


def _text(value: Value) -> str:
    """A Python value as the text ``--set PATH=VALUE`` would take."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def cases() -> Dict[str, str]:
    """The built-in cases, name to a line saying what each is, as ``linesail cases``."""
    return dict(_native.builtin_cases())


def field_paths() -> List[str]:
    """Every case field that ``Case.set`` and the studies can change (``flight.aoa_deg``)."""
    return list(_native.field_paths())


def has_renderer() -> bool:
    """Whether this build can draw (``Run.render``): built with the ``render`` feature."""
    return bool(_native.has_renderer())


class Case:
    """A deployment case: forebody, lines, canopy, bag, pilot, ties, flight and solver.

    ``set`` changes a field in place and returns the case; ``with_`` returns a changed
    copy. Values are given in the field's own unit (its path ends in it: ``_deg``,
    ``_lb``, ``_ft``, ``_s``).
    """

    __slots__ = ("_data",)

    def __init__(self, data: "_native.CaseData") -> None:
        self._data = data

    @property
    def name(self) -> str:
        """The case's name."""
        return self._data.name

    @property
    def overrides(self) -> List[Tuple[str, str]]:
        """The fields changed since the case was built or read, (PATH, VALUE) in order."""
        return list(self._data.sets)

    def set(self, path: str, value: Value) -> "Case":
        """Sets the field at ``path`` (``"flight.aoa_deg"``) to ``value``; returns the case.

        Raises ``CaseError`` naming the field and what is allowed, and leaves the case as
        it was.
        """
        self._data = self._data.with_overrides([(path, _text(value))])
        return self

    def with_(self, **fields: Value) -> "Case":
        """A copy with ``fields`` set, given as ``**{"pilot.cds_scale": 2}``; in order."""
        return Case(self._data.with_overrides([(p, _text(v)) for p, v in fields.items()]))

    def get(self, path: str) -> Any:
        """The value at a field path, as ``to_dict`` holds it."""
        node: Any = self.to_dict()
        for key in path.split("."):
            if not isinstance(node, dict) or key not in node:
                raise CaseError(f"{path}: no such field; `linesail.field_paths()` lists them")
            node = node[key]
        return node

    def to_ron(self) -> str:
        """The case as RON, every default filled in (``linesail case CASE --ron``)."""
        return self._data.to_ron()

    def to_dict(self) -> Dict[str, Any]:
        """The case as nested dicts (``linesail case CASE``)."""
        return json.loads(self._data.to_json())

    def copy(self) -> "Case":
        """An independent copy."""
        return Case(self._data)

    __copy__ = copy

    def __deepcopy__(self, memo: Dict[int, Any]) -> "Case":
        return Case(self._data)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Case) and self.to_ron() == other.to_ron()

    # `set` changes a case in place, so a case is not hashable.
    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        changed = ", ".join(f"{p}={v}" for p, v in self._data.sets)
        return f"<linesail.Case {self.name!r}{' with ' + changed if changed else ''}>"


def case(name: str) -> Case:
    """The built-in case ``name`` (see ``cases()``); ``CaseError`` lists them if unknown."""
    return Case(_native.CaseData.builtin(name))


def load(path: Union[str, "os.PathLike[str]"]) -> Case:
    """The case in a RON file. A syntax error raises ``CaseError`` with file:line:column."""
    return Case(_native.CaseData.read(os.fspath(path)))


def _as_case(c: Union[Case, str]) -> Case:
    if isinstance(c, Case):
        return c
    if isinstance(c, str):
        return Case(_native.CaseData.find(c))
    raise TypeError(f"expected a linesail.Case or a case name, got {type(c).__name__}")


def _progress_bar(total: int, desc: str, unit: str, show: Optional[bool]) -> Any:
    """A tqdm bar when tqdm is installed and ``show`` is not False; else None."""
    if show is False:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, desc=desc, unit=unit)


def _wait(job: "_native.Job", desc: str, progress: Optional[bool], unit: str = "run") -> Any:
    """Waits for a job in short GIL-free slices; Ctrl-C cancels it and is raised."""
    bar = _progress_bar(job.total, desc, unit, progress)
    shown = 0
    try:
        while not job.wait(_SLICE_S):
            if bar is not None:
                done = job.done()
                bar.update(done - shown)
                shown = done
        if bar is not None:
            bar.update(job.total - shown)
    except BaseException:
        job.cancel()
        raise
    finally:
        if bar is not None:
            bar.close()
    return job.result()


@dataclass(frozen=True)
class Chain:
    """The chain at one recorded instant, in the earth frame (ft; tensions lb)."""

    #: The sample's time, s (the recorded sample nearest to the time asked).
    t_s: float
    #: The forebody's position, ft, shape (2,).
    forebody: np.ndarray
    #: The bag's position (a body bag's centre), ft, shape (2,).
    bag: np.ndarray
    #: The deployed chain nodes 1..=k, ft, shape (k, 2): line nodes first, then canopy.
    nodes: np.ndarray
    #: Tension of segments 0..=k at the start of the step that ended here, lb.
    tensions_lb: np.ndarray
    #: The last deployed node k.
    deployed: int


class History(Mapping[str, np.ndarray]):
    """A run's sampled history: one float64 array per CSV column (``linesail run --csv``).

    Columns are views into one block, made without a copy; NaN stands where the CSV is
    blank (a node not yet deployed, a measure not yet defined).
    """

    def __init__(self, names: Sequence[str], rows: int, block: bytearray) -> None:
        self._names = list(names)
        self._index = {n: i for i, n in enumerate(self._names)}
        self._block = np.frombuffer(block, dtype=np.float64).reshape(len(self._names), rows)

    @property
    def columns(self) -> List[str]:
        """The column names, in the CSV's order."""
        return list(self._names)

    @property
    def rows(self) -> int:
        """The number of samples."""
        return int(self._block.shape[1])

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._block[self._index[name]]
        except KeyError:
            raise KeyError(f"{name}: no such column; the columns are {', '.join(self._names[:16])}, ...") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    def to_numpy(self) -> np.ndarray:
        """All columns as one (rows, columns) array (a view)."""
        return self._block.T

    def to_pandas(self) -> Any:
        """A pandas DataFrame of the columns (pandas is needed for this call only)."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("History.to_pandas needs pandas: pip install pandas") from e
        return pd.DataFrame({n: self[n] for n in self._names})

    def __repr__(self) -> str:
        return f"<linesail.History {self.rows} samples x {len(self)} columns>"


class Run:
    """A finished run: its summary, events, sampled history, and the chain at any time."""

    def __init__(self, case: Case, data: "_native.RunData") -> None:
        self._case = case
        self._data = data
        self._summary: Optional[Dict[str, Any]] = None
        self._history: Optional[History] = None

    @property
    def case(self) -> Case:
        """The case that was run."""
        return self._case

    @property
    def summary(self) -> Dict[str, Any]:
        """The summary: the same keys and values as ``linesail run CASE --json``.

        Times in s, lengths ft, speeds ft/s, loads lb; a figure not reached is None.
        """
        if self._summary is None:
            self._summary = json.loads(self._data.summary_json())
        return self._summary

    @property
    def events(self) -> List[Dict[str, Any]]:
        """Every deployment event in order (``t_s``, ``kind``, ...), as in the summary."""
        return list(self.summary["events"])

    @property
    def history(self) -> History:
        """The sampled history as NumPy arrays, the CSV's columns."""
        if self._history is None:
            rows, block = self._data.history()
            self._history = History(self._data.history_names(), rows, block)
        return self._history

    def positions(self, t: float) -> Chain:
        """The chain at the recorded sample nearest ``t`` s (the earlier on a tie).

        Raises ``CaseError`` if ``t`` is outside the run.
        """
        t_s, fore, bag, nodes, tensions, deployed = self._data.chain_at(float(t))
        return Chain(
            t_s=t_s,
            forebody=np.array(fore),
            bag=np.array(bag),
            nodes=np.frombuffer(nodes, dtype=np.float64).reshape(-1, 2),
            tensions_lb=np.array(tensions, dtype=np.float64),
            deployed=deployed,
        )

    def render(
        self,
        t: Union[None, float, Sequence[float]] = None,
        size: Tuple[int, int] = (1600, 900),
    ) -> bytes:
        """The deployment view as PNG bytes, ``size`` (width, height) px, as ``linesail
        render``: at ``t`` s (several overlaid if a sequence; line stretch, or the run's
        end, if None).

        Needs the package built with its renderer (``has_renderer()``) and a graphics
        adapter (Mesa's lavapipe will do); raises ``RenderError`` naming what is missing.
        """
        if t is None:
            ls = self.summary.get("line_stretch_s")
            times = [ls if ls is not None else float(self.history["t_s"][-1])]
        elif isinstance(t, (int, float)):
            times = [float(t)]
        else:
            times = [float(x) for x in t]
        width, height = size
        return self._data.render_png(times, int(width), int(height))

    def report(self, path: Union[str, "os.PathLike[str]"], data: Union[None, str, "os.PathLike[str]"] = None) -> None:
        """Writes the run's report to ``path`` (an .html file), the page ``linesail report``
        writes: the case in full, the deployment's pictures, the time histories, the events
        and loads, the resolution check and the rounding probe (run here, on every core),
        and the provenance. ``data`` is a measured-data CSV to set the run against.

        The pictures are the renderer's in the ``render`` build, else drawn as SVG. Bad
        input raises ``CaseError`` before anything is written; the file is written whole
        or not at all.
        """
        self._data.write_report(os.fspath(path), None if data is None else os.fspath(data))

    def _repr_png_(self) -> Optional[bytes]:
        # Jupyter shows the view at line stretch; without a renderer it falls back to text.
        if not has_renderer():
            return None
        try:
            return self.render(size=(1200, 675))
        except RenderError:
            return None

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<linesail.Run {s['case']!r}: line stretch {s.get('line_stretch_s')} s, "
            f"canopy stretch {s.get('canopy_stretch_s')} s, line sail {s.get('line_sail')}>"
        )


def run(case: Union[Case, str], *, progress: Optional[bool] = None) -> Run:
    """Runs a case (a ``Case``, or a built-in name or RON path) start to end.

    The GIL is released while it runs, and Ctrl-C stops the wait at once. A failed run
    raises ``RunError``.
    """
    c = _as_case(case)
    data = _wait(_native.start_run(c._data), "running", False if progress is None else progress)
    return Run(c, data)


def _values_spec(values: Union[str, Sequence[Value]]) -> str:
    if isinstance(values, str):
        return values
    return ",".join(_text(v) for v in values)


def sweep(
    case: Union[Case, str],
    path: str,
    values: Union[str, Sequence[Value]],
    *,
    progress: Optional[bool] = None,
) -> List[Dict[str, Any]]:
    """One run per value of the field ``path``: a row per value, as ``linesail sweep CASE
    --vary PATH=VALUES --json``.

    ``values`` is a list, or the command line's ``"START:STOP:COUNT"`` or ``"A,B,C"``.
    """
    job = _native.start_sweep(_as_case(case)._data, path, _values_spec(values))
    return json.loads(_wait(job, "sweeping", progress))


def _axis(spec: Union[str, Tuple[str, float, float, int]]) -> str:
    if isinstance(spec, str):
        return spec
    path, lo, hi, n = spec
    return f"{path}={_text(lo)}:{_text(hi)}:{int(n)}"


def map(  # noqa: A001 - the study's name on the command line
    case: Union[Case, str],
    x: Union[str, Tuple[str, float, float, int]],
    y: Union[str, Tuple[str, float, float, int]],
    metric: str = DEFAULT_METRIC,
    *,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """A summary figure over a grid of two inputs, every cell a full run on all cores, as
    ``linesail map CASE --x X --y Y --metric METRIC --json``.

    Each axis is ``(path, lo, hi, n)`` or the command line's ``"PATH=LO:HI:N"``. The result
    holds every cell, the line-sail boundary and, when one axis is ``pilot.cds_scale``, the
    smallest pilot factor without sail per value of the other.
    """
    job = _native.start_map(_as_case(case)._data, _axis(x), _axis(y), metric)
    return json.loads(_wait(job, "mapping", progress))


def montecarlo(
    case: Union[Case, str],
    spread: Union[str, "os.PathLike[str]"],
    n: int = 1000,
    seed: int = 1,
    *,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """Runs over random draws of the uncertain inputs in the ``spread`` file (RON), as
    ``linesail montecarlo CASE --spread FILE --n N --seed SEED --json``: the same seed
    gives the same samples, whatever the thread count.
    """
    name = os.fspath(spread)
    try:
        with open(name, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise CaseError(f"spread: cannot read {name}: {e.strerror}") from None
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise CaseError(f"n must be a whole number from 1, got {n!r}")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**64:
        raise CaseError(f"seed must be a whole number from 0 to 2**64 - 1, got {seed!r}")
    job = _native.start_montecarlo(_as_case(case)._data, text, name, n, seed)
    return json.loads(_wait(job, "sampling", progress))


def size(
    case: Union[Case, str],
    vary: Union[str, Tuple[str, float, float]],
    require: Union[str, Sequence[str]],
    *,
    better: str = "smallest",
    over: Sequence[Union[str, Tuple[str, float, float, int]]] = (),
    tol: Optional[float] = None,
    spread: Optional[Union[str, "os.PathLike[str]"]] = None,
    n: int = 300,
    p: float = 0.01,
    confidence: float = 0.9,
    seed: int = 1,
    probes: int = 12,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """The best value of one design input that meets every requirement at every envelope
    point, as ``linesail size CASE --vary VARY --smallest|--largest --over ... --require ...
    --json`` (docs/guide/sizing.md).

    ``vary`` is ``(path, lo, hi)`` or ``"PATH=LO:HI"``; ``better`` is ``"smallest"`` or
    ``"largest"``; each ``over`` axis is ``(path, lo, hi, n)`` or ``"PATH=LO:HI:N"``; each
    requirement is ``"no_sail"`` or ``"FIGURE<=X"``. With ``spread`` (a spread file), a
    requirement holds where its probability of failing over ``n`` draws is under ``p`` at
    ``confidence``. An infeasible sizing raises CaseError with the command line's message.
    """
    if not isinstance(vary, str):
        path, lo, hi = vary
        vary = f"{path}={_text(lo)}:{_text(hi)}"
    reqs = [require] if isinstance(require, str) else list(require)
    text = None
    if spread is not None:
        name = os.fspath(spread)
        try:
            with open(name, encoding="utf-8") as f:
                text = (f.read(), name)
        except OSError as e:
            raise CaseError(f"--spread: cannot read {name}: {e.strerror}") from None
    for label, v in (("n", n), ("probes", probes)):
        if not isinstance(v, int) or isinstance(v, bool) or v < 0:
            raise CaseError(f"{label} must be a whole number from 0, got {v!r}")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**64:
        raise CaseError(f"seed must be a whole number from 0 to 2**64 - 1, got {seed!r}")
    job = _native.start_size(
        _as_case(case)._data,
        vary,
        better,
        None if tol is None else float(tol),
        [_axis(a) for a in over],
        reqs,
        text,
        n,
        float(p),
        float(confidence),
        seed,
        probes,
    )
    return json.loads(_wait(job, "sizing", progress, unit="point"))


def converge(
    case: Union[Case, str],
    levels: int = 4,
    refine: str = "both",
    compare: Union[Mapping[str, Value], Sequence[Tuple[str, Value]]] = (),
    *,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """A refinement study, as ``linesail converge CASE --levels N --refine R --json``: the
    case at 1x, 2x, ... its nodes with the step following (``"both"``), its step alone
    refined (``"time"``) or its nodes alone (``"space"``), with each figure's finest
    change, observed order and Richardson limit. Each ``compare`` entry (PATH, VALUE) adds
    a variant, as ``--compare PATH=VALUE``.
    """
    pairs = compare.items() if isinstance(compare, Mapping) else compare
    job = _native.start_converge(
        _as_case(case)._data, int(levels), refine, [(p, _text(v)) for p, v in pairs]
    )
    return json.loads(_wait(job, "refining", progress, unit="node-step"))

