"""The studies equal the command line's `--json` for the same arguments and seed."""

from __future__ import annotations

import linesail
import pytest


def test_sweep_equals_the_command_line(cli):
    expected = cli.json("sweep", "f111", "--vary", "flight.aoa_deg=0:20:3", "--json")
    assert linesail.sweep("f111", "flight.aoa_deg", "0:20:3", progress=False) == expected
    listed = cli.json("sweep", "ground", "--vary", "ties.strength_lb=50,100,150", "--json")
    assert linesail.sweep(linesail.case("ground"), "ties.strength_lb", [50, 100, 150]) == listed
    assert [r["ties.strength_lb"] for r in listed] == ["50", "100", "150"]


def test_a_sweep_with_a_bad_field_raises_case_error():
    with pytest.raises(linesail.CaseError, match="flight.aoa_deg"):
        linesail.sweep("f111", "flight.aoa", [1, 2])


def test_map_equals_the_command_line(cli):
    args = ("--x", "flight.aoa_deg=0:20:3", "--y", "pilot.cds_scale=0.5:2:2")
    expected = cli.json("map", "f111", *args, "--metric", "line_stretch_s", "--json")
    got = linesail.map(
        "f111", ("flight.aoa_deg", 0, 20, 3), "pilot.cds_scale=0.5:2:2", metric="line_stretch_s"
    )
    assert got == expected
    assert len(got["cells"]) == 6
    assert got["smallest_pilot_factor_without_sail"] is not None
    # The default metric is the command line's.
    plain = cli.json("map", "ground", "--x", "flight.aoa_deg=0:10:2", "--y", "ties.strength_lb=0:300:2", "--json")
    assert linesail.map("ground", "flight.aoa_deg=0:10:2", "ties.strength_lb=0:300:2") == plain


def test_map_refuses_one_field_twice_and_an_unknown_metric():
    with pytest.raises(linesail.CaseError, match="two different fields"):
        linesail.map("ground", "flight.aoa_deg=0:10:2", "flight.aoa_deg=0:5:2")
    with pytest.raises(linesail.CaseError, match="no such figure"):
        linesail.map("ground", "flight.aoa_deg=0:10:2", "ties.strength_lb=0:300:2", metric="nope")


def test_montecarlo_equals_the_command_line_for_the_same_seed(cli):
    spread = "cases/f111_dispersions.ron"
    expected = cli.json("montecarlo", "f111", "--spread", spread, "--n", "12", "--seed", "7", "--json")
    got = linesail.montecarlo("f111", spread, n=12, seed=7)
    assert got == expected
    assert got["samples"] == 12
    other = linesail.montecarlo("f111", spread, n=12, seed=8)
    assert other["figures"] != got["figures"]


def test_montecarlo_refuses_a_missing_spread_file():
    with pytest.raises(linesail.CaseError, match="cannot read"):
        linesail.montecarlo("f111", "cases/absent.ron", n=2)


@pytest.mark.parametrize("refine", ["both", "time", "space"])
def test_converge_equals_the_command_line(cli, refine):
    expected = cli.json(
        "converge", "ground", "--set", "ties.strength_lb=150", "--levels", "2", "--refine", refine,
        "--compare", "aero.node_load=paper", "--json",
    )
    c = linesail.case("ground").set("ties.strength_lb", 150)
    got = linesail.converge(c, levels=2, refine=refine, compare={"aero.node_load": "paper"})
    assert got == expected
    assert got["variants"][0]["variant"].endswith("ties.strength_lb=150")


def test_converge_refuses_too_many_levels(cli):
    with pytest.raises(linesail.CaseError) as e:
        linesail.converge("ground", levels=9)
    assert str(e.value) == cli.error("converge", "ground", "--levels", "9")


def test_size_equals_the_command_line(cli):
    over = "flight.aoa_deg=0:30:4"
    expected = cli.json(
        "size", "f111", "--vary", "pilot.cds_scale=0.25:8", "--smallest",
        "--over", over, "--over", "flight.mach=1.0:1.4:2", "--require", "no_sail", "--json",
    )
    got = linesail.size(
        "f111", ("pilot.cds_scale", 0.25, 8), "no_sail",
        over=[over, ("flight.mach", 1.0, 1.4, 2)],
    )
    assert got == expected
    assert got["answer"]["binding"] == ["no_sail"]


def test_size_with_a_spread_equals_the_command_line(cli):
    spread = "cases/f111_dispersions.ron"
    expected = cli.json(
        "size", "f111", "--vary", "pilot.cds_scale=0.25:8", "--largest",
        "--require", "line_stretch_s>=0.11", "--spread", spread, "--n", "30",
        "--p", "0.2", "--seed", "5", "--json",
    )
    got = linesail.size(
        "f111", "pilot.cds_scale=0.25:8", ["line_stretch_s>=0.11"], better="largest",
        spread=spread, n=30, p=0.2, seed=5,
    )
    assert got == expected


def test_size_refuses_what_the_command_line_refuses():
    with pytest.raises(linesail.CaseError, match="names the design input itself"):
        linesail.size("f111", "pilot.cds_scale=0.25:8", "no_sail", over=["pilot.cds_scale=1:2:3"])
    with pytest.raises(linesail.CaseError, match="strictly between 0 and 1"):
        linesail.size("f111", "pilot.cds_scale=0.25:8", "no_sail", spread="cases/f111_dispersions.ron", p=0)
    with pytest.raises(linesail.CaseError, match="better must be"):
        linesail.size("f111", "pilot.cds_scale=0.25:8", "no_sail", better="biggest")
    with pytest.raises(linesail.CaseError, match="infeasible"):
        linesail.size("f111", "pilot.cds_scale=0.25:8", "canopy_stretch_snatch_lb<=120000")
