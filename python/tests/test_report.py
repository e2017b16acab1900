"""Run.report writes the page `linesail report` writes: the same embedded JSON, and the
same bytes but for the lines that say when, how long and by which command (and, where
one side has the renderer and the other not, the deployment's pictures)."""

from __future__ import annotations

import json
import re

import linesail
import pytest

VARYING = ('<tr class="date">', '<tr class="wall">', "<tr><th>command</th>")


def _data(html: str):
    m = re.search(r'<script type="application/json" id="linesail-data">(.*?)</script>', html, re.S)
    assert m, "the page embeds its JSON"
    return json.loads(m.group(1))


def _steady(html: str, pictures: bool) -> str:
    if not pictures:
        start, stop = html.index('<h2 id="deployment">'), html.index('<h2 id="histories">')
        html = html[:start] + html[stop:]
    return "\n".join(l for l in html.splitlines() if not l.startswith(VARYING))


def test_report_equals_the_command_lines(cli, tmp_path):
    ours, theirs = tmp_path / "py.html", tmp_path / "cli.html"
    c = linesail.case("ground").with_(**{"ties.strength_lb": 200})
    linesail.run(c).report(ours)
    p = cli.run("report", "ground", "--set", "ties.strength_lb=200", "--out", str(theirs))
    assert p.returncode == 0, p.stderr
    a, b = ours.read_text(), theirs.read_text()
    assert _data(a) == _data(b)
    assert _data(a)["run"] == cli.json("run", "ground", "--set", "ties.strength_lb=200", "--json", "--check")
    same_pictures = ("data:image/png" in a) == ("data:image/png" in b)
    assert _steady(a, same_pictures) == _steady(b, same_pictures)
    assert "python: linesail.run(" in a


def test_report_refuses_a_file_that_is_not_html_and_writes_nothing(tmp_path):
    run = linesail.run("ground")
    with pytest.raises(linesail.CaseError, match=r"must end in \.html"):
        run.report(tmp_path / "r.png")
    with pytest.raises(linesail.CaseError, match="No such file"):
        run.report(tmp_path / "r.html", data=tmp_path / "missing.csv")
    assert list(tmp_path.iterdir()) == []
