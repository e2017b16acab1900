"""Cases: the built-in list, reading files, changing fields, and the errors, each against
the command line's own output."""

from __future__ import annotations

import copy
import json

import linesail
import pytest


def test_cases_lists_the_command_lines_built_ins(cli):
    lines = [l for l in cli.run("cases").stdout.splitlines() if l.strip()]
    expected = {l.split(None, 1)[0]: l.split(None, 1)[1].strip() for l in lines}
    assert linesail.cases() == expected
    assert "f111" in expected and "ground" in expected


@pytest.mark.parametrize("name", list(linesail.cases()))
def test_a_built_in_case_serialises_as_the_command_line_prints_it(cli, name):
    c = linesail.case(name)
    assert c.to_dict() == cli.json("case", name)
    assert c.to_ron() == cli.run("case", name, "--ron").stdout


def test_set_changes_the_case_and_with_returns_a_changed_copy(cli):
    base = linesail.case("f111")
    changed = base.with_(**{"flight.aoa_deg": 10, "pilot.cds_scale": 2.5, "aero.node_load": "paper"})
    assert base.get("flight.aoa_deg") == 20.0
    assert changed.get("flight.aoa_deg") == 10.0
    assert changed.get("pilot.cds_scale") == 2.5
    assert changed.to_dict() == cli.json(
        "case", "f111", "--set", "flight.aoa_deg=10", "--set", "pilot.cds_scale=2.5",
        "--set", "aero.node_load=paper",
    )
    assert changed.overrides == [("flight.aoa_deg", "10"), ("pilot.cds_scale", "2.5"), ("aero.node_load", "paper")]
    same = base.copy().set("flight.aoa_deg", 10).set("pilot.cds_scale", 2.5).set("aero.node_load", "paper")
    assert same == changed and same is not changed
    assert base != changed
    # A bool goes in as the command line spells it.
    assert base.with_(**{"forebody.fixed": True}).get("forebody.fixed") is True
    assert copy.deepcopy(changed) == changed
    # `set` changes a case in place, so it has no hash.
    with pytest.raises(TypeError):
        hash(changed)


def test_a_bad_path_raises_case_error_with_the_command_lines_message(cli):
    expected = cli.error("case", "f111", "--set", "flight.nope=1")
    c = linesail.case("f111")
    with pytest.raises(linesail.CaseError) as e:
        c.set("flight.nope", 1)
    assert str(e.value) == expected
    assert "flight.aoa_deg" in str(e.value)
    assert isinstance(e.value, ValueError)
    # The case is left as it was.
    assert c == linesail.case("f111")


def test_a_value_out_of_range_names_the_field(cli):
    expected = cli.error("case", "f111", "--set", "lines.nodes=0")
    with pytest.raises(linesail.CaseError) as e:
        linesail.case("f111").set("lines.nodes", 0)
    assert str(e.value) == expected
    assert "lines.nodes: must be" in str(e.value)


def test_an_unknown_built_in_raises_case_error_naming_them(cli):
    with pytest.raises(linesail.CaseError) as e:
        linesail.case("no_such_case")
    assert str(e.value) == cli.error("case", "no_such_case")
    assert "f111" in str(e.value)


def test_a_syntax_error_in_a_file_gives_its_line_and_column(cli, tmp_path):
    text = linesail.case("ground").to_ron().splitlines()
    # Line 4 loses its value: `key: ,`.
    key = text[3].split(":")[0]
    text[3] = f"{key}: ,"
    path = tmp_path / "broken.ron"
    path.write_text("\n".join(text) + "\n")
    expected = cli.error("case", str(path))
    with pytest.raises(linesail.CaseError) as e:
        linesail.load(path)
    assert str(e.value) == expected
    assert f"{path}:4:" in str(e.value)


def test_a_file_round_trips(cli, tmp_path):
    c = linesail.case("mach124").set("flight.aoa_deg", 3)
    path = tmp_path / "mine.ron"
    path.write_text(c.to_ron())
    back = linesail.load(str(path))
    assert back == c
    assert back.to_dict() == cli.json("case", str(path))


def test_a_missing_file_raises_case_error(tmp_path):
    with pytest.raises(linesail.CaseError, match="no such file"):
        linesail.load(tmp_path / "absent.ron")


def test_field_paths_are_the_command_lines(cli):
    paths = linesail.field_paths()
    assert "flight.aoa_deg" in paths and "pilot.cds_scale" in paths
    # An unknown path in a section lists that section's fields, as the command line has them.
    for section in sorted({p.split(".")[0] for p in paths if "." in p}):
        listed = cli.error("case", "f111", "--set", f"{section}.zzz=1")
        ours = [p for p in paths if p.startswith(section + ".")]
        assert ours and all(f"  {p}\n" in listed + "\n" for p in ours), (section, listed)
