"""The Python surface of the settings tables (core/setting.hpp): every Env keyword and attack
option is a row of EnvDef's, VehicleDef's or AttackDef's table, listed by starling._core.settings();
each refuses the outside neighbours of its bounds with starling.InputError in the one message format
("<keyword> must be <range>, got <value>") before SUMO starts, and the Env takes every keyword at
its default. The CLI surface is tests/cli/settings_test.cpp."""
import math

import pytest

import starling
from starling import _core
from conftest import scenario, SMALL


def rows():
    return _core.settings()


def declared(row, v):
    """Whether v is in the row's declared range (written from its fields, not from the checker)."""
    if not math.isfinite(v):
        return False
    if row["off"] is not None and v == row["off"]:
        return True
    lo_ok = v > row["lo"] if row["lo_open"] else v >= row["lo"]
    hi_ok = v < row["hi"] if row["hi_open"] else v <= row["hi"]
    return lo_ok and hi_ok


def neighbours(row):
    integer = row["type"] != "double"
    out = []

    def around(b):
        if integer:
            out.extend([int(b) - 1, int(b), int(b) + 1])
        else:
            out.extend([math.nextafter(b, -math.inf), b, math.nextafter(b, math.inf)])

    if math.isfinite(row["lo"]):
        around(row["lo"])
    if math.isfinite(row["hi"]):
        around(row["hi"])
    elif integer:
        out.append(2**64)  # past every integer type
    else:
        out.append(math.inf)
    if row["off"] is not None:
        around(row["off"])
    return out


def test_the_tables_are_what_python_offers():
    names = {(r["def"], r["python"]) for r in rows()}
    assert ("env", "agents") in names and ("vehicle", "max_brake") in names and ("attack", "threshold") in names
    assert len(names) == len(rows()), "a keyword listed twice"
    for r in rows():
        assert r["help"], r
        if r["numeric"]:
            assert declared(r, r["default"]), f"{r['python']}'s default {r['default']} is outside {r['range']}"


@pytest.mark.parametrize("row", [r for r in _core.settings() if r["numeric"]], ids=lambda r: f"{r['def']}.{r['python']}")
def test_each_bound_refuses_its_outside_neighbour(row):
    checked = 0
    for v in neighbours(row):
        if declared(row, v):
            continue
        kwargs = dict(SMALL)
        if row["def"] == "attack":
            kwargs.update(attack="random", attack_options={row["python"]: v})
        else:
            kwargs[row["python"]] = v
        with pytest.raises(starling.InputError, match=rf"^{row['python']} must be .*, got "):
            starling.BatchEnv(scenario(), **kwargs)
        checked += 1
    assert checked >= 1


def test_wrong_types_and_unknown_keywords_are_refused_in_plain_words():
    with pytest.raises(starling.InputError, match=r"^agents must be an integer \(in 0\.\.1000\), got 2\.5"):
        starling.BatchEnv(scenario(), agents=2.5)
    with pytest.raises(starling.InputError, match=r"^neighbour_radius must be a number"):
        starling.BatchEnv(scenario(), neighbour_radius="ten")
    with pytest.raises(starling.InputError, match=r"^record_intended must be True or False, got 1"):
        starling.BatchEnv(scenario(), attack="random", attack_options={"record_intended": 1})
    with pytest.raises(starling.InputError, match=r"^Env: unknown keyword 'horizn'; valid: .*horizon"):
        starling.BatchEnv(scenario(), horizn=10)


def test_every_keyword_at_its_default_is_taken():
    kwargs = {r["python"]: r["default"] for r in rows() if r["def"] in ("env", "vehicle")}
    options = {r["python"]: r["default"] for r in rows() if r["def"] == "attack"}
    env = starling.BatchEnv(scenario(), attack="human-like", attack_options=options, **kwargs)
    try:
        assert env.agents > 0
    finally:
        env.close()
