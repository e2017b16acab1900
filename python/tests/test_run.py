"""Runs: the summary, events, history and chain at an instant against the command line's
JSON and CSV; failures; and the GIL left free while a run goes."""

from __future__ import annotations

import csv
import math
import threading
import time

import linesail
import numpy as np
import pytest


@pytest.mark.parametrize("name", list(linesail.cases()))
def test_every_built_in_summary_equals_the_command_lines_json(cli, name):
    run = linesail.run(linesail.case(name))
    assert run.summary == cli.json("run", name, "--json")


def test_a_changed_case_runs_as_with_set(cli):
    c = linesail.case("f111").with_(**{"flight.aoa_deg": 10, "pilot.cds_scale": 2})
    assert linesail.run(c).summary == cli.json(
        "run", "f111", "--set", "flight.aoa_deg=10", "--set", "pilot.cds_scale=2", "--json"
    )


def test_run_takes_a_name_or_a_file(cli, tmp_path):
    path = tmp_path / "g.ron"
    path.write_text(linesail.case("ground").set("ties.strength_lb", 120).to_ron())
    assert linesail.run(str(path)).summary == cli.json("run", str(path), "--json")
    assert linesail.run("ground").summary == cli.json("run", "ground", "--json")
    # A name that is neither is refused as the command line refuses it.
    with pytest.raises(linesail.CaseError) as e:
        linesail.run("no_such_case")
    assert str(e.value) == cli.error("run", "no_such_case")


def _csv(cli, tmp_path, name):
    path = tmp_path / f"{name}.csv"
    p = cli.run("run", name, "--csv", str(path))
    assert p.returncode == 0, p.stderr
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.mark.parametrize("name", ["f111", "ground"])
def test_every_history_array_equals_its_csv_column(cli, tmp_path, name):
    header, rows = _csv(cli, tmp_path, name)
    h = linesail.run(name).history
    assert h.columns == header
    assert h.rows == len(rows)
    for j, col in enumerate(header):
        expected = np.array([float(r[j]) if r[j] != "" else math.nan for r in rows])
        got = h[col]
        assert got.dtype == np.float64
        assert np.array_equal(got, expected, equal_nan=True), col
    # The columns are views of one block, not copies.
    assert h["t_s"].base is not None
    assert np.shares_memory(h["t_s"], h.to_numpy())


def test_history_to_pandas():
    pd = pytest.importorskip("pandas")
    h = linesail.run("ground").history
    df = h.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == h.columns
    assert np.array_equal(df["riser_tension_lb"].to_numpy(), h["riser_tension_lb"])


def test_events_are_the_summarys_in_order():
    run = linesail.run("f111")
    ev = run.events
    assert ev == run.summary["events"]
    times = [e["t_s"] for e in ev]
    assert times == sorted(times)
    stretch = [e for e in ev if e["kind"] == "line_stretch"]
    assert len(stretch) == 1 and stretch[0]["t_s"] == run.summary["line_stretch_s"], stretch
    assert {e["kind"] for e in ev} >= {"deploy", "line_stretch", "canopy_stretch"}


def test_positions_are_the_nearest_sample_of_the_history():
    run = linesail.run("f111")
    h = run.history
    t_ls = run.summary["line_stretch_s"]
    ch = run.positions(t_ls)
    i = int(np.argmin(np.abs(h["t_s"] - t_ls)))
    assert ch.t_s == h["t_s"][i]
    assert ch.deployed == int(h["deployed"][i])
    assert ch.nodes.shape == (ch.deployed, 2)
    for j in range(ch.deployed):
        assert ch.nodes[j, 0] == h[f"n{j + 1}_x_ft"][i]
        assert ch.nodes[j, 1] == h[f"n{j + 1}_y_ft"][i]
    assert tuple(ch.forebody) == (h["forebody_x_ft"][i], h["forebody_y_ft"][i])
    assert tuple(ch.bag) == (h["bag_x_ft"][i], h["bag_y_ft"][i])
    assert ch.tensions_lb[0] == h["riser_tension_lb"][i]
    assert len(ch.tensions_lb) == ch.deployed + 1
    # The next node is not out yet: its column is blank (NaN) in that sample.
    assert math.isnan(h[f"n{ch.deployed + 1}_x_ft"][i])


def test_a_time_outside_the_run_raises_case_error():
    run = linesail.run("ground")
    end = run.history["t_s"][-1]
    with pytest.raises(linesail.CaseError, match="outside the run"):
        run.positions(end + 1.0)
    with pytest.raises(linesail.CaseError, match="outside the run"):
        run.positions(float("nan"))


def test_a_failed_run_raises_run_error_with_the_command_lines_message(cli):
    # A 1e-300 lb store with a 1e6 ft^2 drag area, each in its range: the first step's
    # acceleration overflows.
    p = cli.run(
        "run", "f111", "--set", "forebody.weight_lb=1e-300", "--set", "forebody.cds_ft2=1e6"
    )
    assert p.returncode == 1
    expected = p.stderr.strip()[len("run failed: "):]
    with pytest.raises(linesail.RunError) as e:
        linesail.run(
            linesail.case("f111")
            .set("forebody.weight_lb", 1e-300)
            .set("forebody.cds_ft2", 1e6)
        )
    assert str(e.value) == expected
    assert "non-finite" in str(e.value)
    assert isinstance(e.value, RuntimeError)


def _spin_rate(alive) -> float:
    ticks, t = 0, time.perf_counter()
    while alive():
        ticks += 1
    return ticks / (time.perf_counter() - t)


def test_the_gil_is_free_while_a_run_goes():
    # Eight times the nodes: a run of about a second on one core.
    c = linesail.case("f111").with_(**{"lines.nodes": 240, "canopy.nodes": 160})
    # How fast this thread spins beside a thread that only sleeps.
    idle = threading.Thread(target=time.sleep, args=(0.3,))
    idle.start()
    alone = _spin_rate(idle.is_alive)
    idle.join()
    done = {}

    def go():
        t = time.perf_counter()
        done["run"] = linesail.run(c)
        done["s"] = time.perf_counter() - t

    worker = threading.Thread(target=go)
    worker.start()
    beside = _spin_rate(worker.is_alive)
    worker.join()
    assert done["s"] > 0.2, done["s"]
    # Held by the waiting thread, the GIL would come back to this one for a switch interval
    # (5 ms) per wait slice (50 ms): a tenth of its speed. Free, it spins at about its own.
    assert beside > 0.4 * alone, (beside, alone)
    assert done["run"].summary["line_nodes"] == 240
