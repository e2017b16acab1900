"""Ctrl-C during a study raises KeyboardInterrupt at once, and the progress bar follows."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import linesail
import pytest

from conftest import ROOT

SCRIPT = """
import sys, time, linesail
print("started", flush=True)
try:
    linesail.map("f111", "flight.aoa_deg=0:40:40", "pilot.cds_scale=0.25:4:40", progress=False)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(3)
print("finished", flush=True)
"""


def test_sigint_during_a_map_raises_keyboard_interrupt_within_a_second():
    p = subprocess.Popen(
        [sys.executable, "-c", SCRIPT], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert p.stdout.readline().strip() == "started"
    # Well into the map (1600 runs, minutes on two cores).
    time.sleep(1.0)
    sent = time.perf_counter()
    p.send_signal(signal.SIGINT)
    line = p.stdout.readline().strip()
    after = time.perf_counter() - sent
    p.wait(timeout=30)
    assert line == "interrupted", (line, p.stderr.read())
    assert after < 1.0, after
    assert p.returncode == 3


def test_a_study_drives_a_tqdm_bar_to_its_total(monkeypatch):
    tqdm_auto = pytest.importorskip("tqdm.auto")
    seen = {}

    class Bar:
        def __init__(self, total, desc, unit):
            seen.update(total=total, desc=desc, n=0, closed=False)

        def update(self, k):
            seen["n"] += k

        def close(self):
            seen["closed"] = True

    monkeypatch.setattr(tqdm_auto, "tqdm", Bar)
    linesail.sweep("ground", "ties.strength_lb", [50, 100, 150, 200])
    assert seen == {"total": 4, "desc": "sweeping", "n": 4, "closed": True}
    seen.clear()
    linesail.sweep("ground", "ties.strength_lb", [50, 100], progress=False)
    assert seen == {}
