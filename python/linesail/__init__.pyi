"""Type stubs for linesail: units in every docstring, and the case's field paths as a
Literal, so that an editor completes them. The paths between the markers are checked
against the package by tests/test_stubs.py (LINESAIL_UPDATE_STUBS=1 rewrites them)."""

import os
from typing import Any, Dict, Iterator, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

__version__: str

DEFAULT_METRIC: str

Value = Union[bool, int, float, str]

# field paths: begin
FieldPath = Literal[
    "aero.chain",
    "aero.crossflow_mach",
    "aero.cylinder_cd_vs_mach",
    "aero.cylinder_cd_vs_reynolds",
    "aero.flat_plate_cd",
    "aero.forebody",
    "aero.node_load",
    "aero.pilot",
    "aero.reynolds_factor",
    "aero.skin_friction",
    "bag.cds_ft2",
    "bag.crossflow",
    "bag.diameter_ft",
    "bag.ejection_speed_ft_s",
    "bag.exit_velocity",
    "bag.extraction_stroke_ft",
    "bag.lip_friction",
    "bag.model",
    "bag.packing_density_lb_ft3",
    "bag.payout",
    "bag.weight_lb",
    "canopy.bag_friction_lb",
    "canopy.break_strain",
    "canopy.bundle_width_ft",
    "canopy.length_ft",
    "canopy.nodes",
    "canopy.normal_force",
    "canopy.skin_friction",
    "canopy.total_strength_lb",
    "canopy.weight_lb",
    "flight.altitude_ft",
    "flight.aoa_deg",
    "flight.gravity",
    "flight.mach",
    "forebody.cds_ft2",
    "forebody.diameter_ft",
    "forebody.fixed",
    "forebody.length_ft",
    "forebody.weight_lb",
    "lines.bag_friction_lb",
    "lines.bending_stiffness_lb_ft2",
    "lines.break_strain",
    "lines.count",
    "lines.hourglass_damping",
    "lines.length_ft",
    "lines.line_sail_threshold_ft",
    "lines.nodes",
    "lines.rated_strength_lb",
    "lines.weight_lb_per_ft",
    "lines.width_ft",
    "lines.zigzag_damping",
    "loads.filter_hz",
    "loads.snatch_window_s",
    "name",
    "notes",
    "pilot.after_canopy_stretch",
    "pilot.bridle_elongation",
    "pilot.bridle_length_ft",
    "pilot.bridle_strength_lb",
    "pilot.cds_ft2_vs_mach",
    "pilot.cds_scale",
    "pilot.fill_time_s",
    "pilot.weight_lb",
    "solver.allow_long",
    "solver.courant",
    "solver.damping_b0",
    "solver.dt_s",
    "solver.integrator",
    "solver.sample_interval_s",
    "solver.t_end_s",
    "ties.positions_ft",
    "ties.spacing_ft",
    "ties.strength_lb",
]
# field paths: end

Path = Union[FieldPath, str]
Axis = Union[str, Tuple[Path, float, float, int]]

class CaseError(ValueError):
    """Bad input: a case file (file:line:column), a field path or value (the field and what
    is allowed), or a study argument. The message is the command line's."""

class RunError(RuntimeError):
    """A run that failed: the runaway guard, a non-finite state, or an internal error."""

class RenderError(RuntimeError):
    """No picture: built without the `render` feature, or no graphics adapter."""

def cases() -> Dict[str, str]:
    """The built-in cases, name to a line saying what each is (``linesail cases``)."""

def field_paths() -> List[str]:
    """Every case field that ``Case.set`` and the studies can change."""

def has_renderer() -> bool:
    """Whether this build can draw (``Run.render``)."""

class Case:
    """A deployment case. Fields are set in their own unit, named by the path's ending:
    ``_deg`` degrees, ``_ft`` ft, ``_lb`` lbf, ``_s`` s, ``_ft2`` ft^2, ``_ft_s`` ft/s."""

    @property
    def name(self) -> str:
        """The case's name."""
    @property
    def overrides(self) -> List[Tuple[str, str]]:
        """The fields changed since it was built or read, (PATH, VALUE) in order."""
    def set(self, path: Path, value: Value) -> "Case":
        """Sets one field in place (``"flight.aoa_deg"``, deg) and returns the case; raises
        ``CaseError`` and leaves the case as it was if the path or value is bad."""
    def with_(self, **fields: Value) -> "Case":
        """A copy with ``fields`` set: ``case.with_(**{"pilot.cds_scale": 2})``."""
    def get(self, path: Path) -> Any:
        """The value at a field path, in its unit."""
    def to_ron(self) -> str:
        """The case as RON, every default filled in (``linesail case --ron``)."""
    def to_dict(self) -> Dict[str, Any]:
        """The case as nested dicts (``linesail case``)."""
    def copy(self) -> "Case":
        """An independent copy."""
    def __copy__(self) -> "Case": ...
    def __deepcopy__(self, memo: Dict[int, Any]) -> "Case": ...
    def __eq__(self, other: object) -> bool: ...
    __hash__: None  # type: ignore[assignment]

def case(name: str) -> Case:
    """The built-in case ``name`` (``cases()`` lists them)."""

def load(path: Union[str, "os.PathLike[str]"]) -> Case:
    """The case in a RON file; a syntax error raises ``CaseError`` with file:line:column."""

class Chain:
    """The chain at one recorded instant, earth frame."""

    t_s: float
    """The sample's time, s."""
    forebody: np.ndarray
    """The forebody's position, ft, shape (2,)."""
    bag: np.ndarray
    """The bag's position (a body bag's centre), ft, shape (2,)."""
    nodes: np.ndarray
    """Deployed chain nodes 1..=k, ft, shape (k, 2): line nodes, then canopy nodes."""
    tensions_lb: np.ndarray
    """Tension of segments 0..=k (0: the riser), lb."""
    deployed: int
    """The last deployed node k."""

class History(Mapping[str, np.ndarray]):
    """A run's sampled history, one float64 array per CSV column (``t_s`` s, ``*_ft`` ft,
    ``*_lb`` lb, ``*_ft_s`` ft/s, ``*_deg`` deg); NaN where the CSV is blank."""

    @property
    def columns(self) -> List[str]:
        """The column names, in the CSV's order."""
    @property
    def rows(self) -> int:
        """The number of samples."""
    def __getitem__(self, name: str) -> np.ndarray: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_numpy(self) -> np.ndarray:
        """All columns as one (rows, columns) array (a view)."""
    def to_pandas(self) -> Any:
        """A pandas DataFrame of the columns (needs pandas)."""

class Run:
    """A finished run."""

    @property
    def case(self) -> Case:
        """The case that was run."""
    @property
    def summary(self) -> Dict[str, Any]:
        """The summary, as ``linesail run --json``: times s, lengths ft, speeds ft/s,
        loads lb; a figure not reached is None."""
    @property
    def events(self) -> List[Dict[str, Any]]:
        """Every deployment event in order, ``t_s`` in s."""
    @property
    def history(self) -> History:
        """The sampled history as NumPy arrays."""
    def positions(self, t: float) -> Chain:
        """The chain at the recorded sample nearest ``t`` s."""
    def render(
        self, t: Union[None, float, Sequence[float]] = None, size: Tuple[int, int] = (1600, 900)
    ) -> bytes:
        """The view as PNG bytes, ``size`` (width, height) px, at ``t`` s (several
        overlaid; line stretch if None). Needs the ``render`` build."""
    def report(
        self, path: Union[str, "os.PathLike[str]"], data: Union[None, str, "os.PathLike[str]"] = None
    ) -> None:
        """Writes the run's report to ``path`` (.html), the page ``linesail report``
        writes, its checks run here; ``data``: a measured-data CSV."""
    def _repr_png_(self) -> Optional[bytes]: ...

def run(case: Union[Case, str], *, progress: Optional[bool] = None) -> Run:
    """Runs a case start to end, the GIL released; ``RunError`` if the run fails."""

def sweep(
    case: Union[Case, str],
    path: Path,
    values: Union[str, Sequence[Value]],
    *,
    progress: Optional[bool] = None,
) -> List[Dict[str, Any]]:
    """One run per value of ``path``, as ``linesail sweep --json``."""

def map(
    case: Union[Case, str],
    x: Axis,
    y: Axis,
    metric: str = ...,
    *,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """A figure over a grid of two inputs, ``(path, lo, hi, n)`` each, as ``linesail map
    --json``."""

def montecarlo(
    case: Union[Case, str],
    spread: Union[str, "os.PathLike[str]"],
    n: int = 1000,
    seed: int = 1,
    *,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """Random draws of the spread file's inputs, as ``linesail montecarlo --json``."""

def size(
    case: Union[Case, str],
    vary: Union[str, Tuple[Path, float, float]],
    require: Union[str, Sequence[str]],
    *,
    better: Literal["smallest", "largest"] = "smallest",
    over: Sequence[Union[str, Tuple[Path, float, float, int]]] = (),
    tol: Optional[float] = None,
    spread: Optional[Union[str, "os.PathLike[str]"]] = None,
    n: int = 300,
    p: float = 0.01,
    confidence: float = 0.9,
    seed: int = 1,
    probes: int = 12,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """The best design value meeting every requirement over an envelope, as ``linesail size --json``."""

def converge(
    case: Union[Case, str],
    levels: int = 4,
    refine: Literal["both", "time", "space"] = "both",
    compare: Union[Mapping[Path, Value], Sequence[Tuple[Path, Value]]] = (),
    *,
    progress: Optional[bool] = None,
) -> Dict[str, Any]:
    """A refinement study, as ``linesail converge --json``."""
