"""A second implementation of `linesail size`, written from docs/guide/sizing.md's rules
alone (without the rounding probe, `--probes 0`, and without dispersions), each verdict one
`linesail run --json`: it must make the same verdicts, in the same order, and reach the
same answers with the same run counts as `linesail size --probes 0 --json`."""

from __future__ import annotations

from typing import Dict, List, Optional, Tuple

LO, HI, STEPS = 0.25, 8.0, 64
ANGLES = [0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0]


def _lattice(t: int) -> float:
    # Rule 1: a map axis's value, printed to 12 significant digits and read back.
    return float(f"{LO + (HI - LO) * t / STEPS:.11e}")


class _Point:
    def __init__(self, cli, aoa: float) -> None:
        self.cli, self.aoa = cli, aoa
        self.verdicts: Dict[int, bool] = {}
        self.made: List[Tuple[float, bool]] = []

    def holds(self, t: int) -> bool:
        # Rule 3: one run, every requirement (here no_sail) must hold; none made twice.
        if t not in self.verdicts:
            s = self.cli.json(
                "run", "f111", "--set", f"flight.aoa_deg={self.aoa!r}",
                "--set", f"pilot.cds_scale={_lattice(t)!r}", "--json",
            )
            self.verdicts[t] = not s["line_sail"]
            self.made.append((_lattice(t), self.verdicts[t]))
        return self.verdicts[t]


def _search(p: _Point, seed: Optional[int]) -> Optional[int]:
    h = p.holds
    lo: Optional[int] = None
    if seed is None:  # rule 4, a line's first point
        if not h(STEPS):
            return None
        hi = STEPS
    elif h(seed):
        hi, step = seed, 1
        while hi > 0:
            c = max(hi - step, 0)
            if not h(c):
                lo = c
                break
            hi, step = c, step * 2
    else:
        lo, step = seed, 1
        while True:
            if lo == STEPS:
                return None
            c = min(lo + step, STEPS)
            if h(c):
                hi = c
                break
            lo, step = c, step * 2
    while True:  # rule 5
        if lo is None:
            if hi == 0:
                break
            mid = 0
        elif hi - lo <= 1:
            break
        else:
            mid = lo + (hi - lo) // 2
        if h(mid):
            hi = mid
        else:
            lo = mid
    k = 1  # rule 7, the look below
    while hi - 2**k >= 0 and not h(hi - 2**k):
        k += 1
    return hi


def test_a_second_implementation_from_the_guide_gives_the_same_sizing(cli):
    theirs = cli.json(
        "size", "f111", "--vary", f"pilot.cds_scale={LO}:{HI:g}", "--smallest",
        "--over", "flight.aoa_deg=0:30:7", "--require", "no_sail", "--probes", "0", "--json",
    )
    assert theirs["design"]["steps"] == STEPS
    seed = None  # rule 2: each point starts from the answer of the one before
    worst = None
    for aoa, got in zip(ANGLES, theirs["points"]):
        p = _Point(cli, aoa)
        t = _search(p, seed)
        seed = t
        assert got["at"] == [aoa]
        assert [(e["value"], e["holds"]) for e in got["evaluations"]] == p.made, aoa
        assert got["runs"] == len(p.made)
        assert got["value"] == (None if t is None else _lattice(t))
        if t is not None and (worst is None or t > worst[0]):
            worst = (t, aoa)
    # Rule 9: the worst point's value, the first on ties.
    assert theirs["answer"]["value"] == _lattice(worst[0])
    assert theirs["answer"]["at"] == [worst[1]]
    assert theirs["runs"] == sum(p["runs"] for p in theirs["points"])
