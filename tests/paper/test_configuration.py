"""Tests of verifier.paper.configuration: configurations as multisets, lambda, input forms, rendering."""

from __future__ import annotations

import json
from collections import Counter

import pytest
from hypothesis import given, settings

from strategies import configurations, grid_symmetries, translations
from verifier.paper.grid import IDENTITY
from verifier.paper.configuration import (
    ConfigError,
    Configuration,
    parse_config,
    render_ascii,
    to_json_list,
    to_pairs_string,
)

# ------------------------------------------------------------------------------------------
# The multiset and lambda (Section 2, "System Configuration")
# ------------------------------------------------------------------------------------------


def test_multiset_queries():
    R = Configuration([(0, 0), (2, 1), (0, 0), (0, 0), (-1, 5)])
    assert R.n == 5 and len(R) == 3
    assert R.nodes == [(-1, 5), (0, 0), (2, 1)]
    assert R.multiplicity((0, 0)) == 3 and R.multiplicity((9, 9)) == 0
    # lambda: 0 empty, 1 single robot, 2 a multiplicity (whatever its size)
    assert [R.lam(v) for v in [(9, 9), (2, 1), (0, 0)]] == [0, 1, 2]
    assert R.weak().multiplicity((0, 0)) == 2 and R.weak().n == 4
    assert R.has_multiplicity() and R.multiplicity_nodes() == [(0, 0)]
    assert R.robots() == sorted([(0, 0)] * 3 + [(2, 1), (-1, 5)])
    assert (2, 1) in R and (2, 2) not in R
    assert Configuration({(0, 0): 3, (2, 1): 1, (-1, 5): 1, (7, 7): 0}) == R
    assert hash(Configuration(list(reversed(R.robots())))) == hash(R)


def test_negative_multiplicity_rejected():
    with pytest.raises(ConfigError):
        Configuration({(0, 0): -1})


@given(configurations())
def test_lambda_against_counts(R):
    counts = Counter(R.robots())
    for v in list(counts) + [(1000, 1000)]:
        c = counts.get(v, 0)
        assert R.lam(v) == (0 if c == 0 else 1 if c == 1 else 2)
        assert R.weak().lam(v) == R.lam(v)
    assert R.n == sum(counts.values())


@given(configurations(), grid_symmetries, translations)
def test_map_shift_normalized(R, g, t):
    img = R.map(g, t)
    assert Counter(img.robots()) == Counter((g(v)[0] + t[0], g(v)[1] + t[1]) for v in R.robots())
    assert R.shift(t) == R.map(IDENTITY, t)
    assert R.shift(t).normalized() == R.normalized()
    N = R.normalized()
    assert min(x for x, _ in N.nodes) == 0 and min(y for _, y in N.nodes) == 0
    assert img.map(g.inverse(), (0, 0)).shift((-g.inverse()(t)[0], -g.inverse()(t)[1])) == R


@given(configurations())
def test_move_one_robot(R):
    src = R.nodes[0]
    dst = (src[0] + 1, src[1])
    S = R.move(src, dst)
    assert S.n == R.n
    assert S.multiplicity(src) == R.multiplicity(src) - 1
    assert S.multiplicity(dst) == R.multiplicity(dst) + 1
    with pytest.raises(ValueError):
        R.move((10**6, 0), dst)


# ------------------------------------------------------------------------------------------
# Input forms
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "0,0 1,0 2,1",
        "0,0;1,0;2,1",
        "0,0 ; 1,0  2,1",
        "(0,0) (1,0) (2,1)",
        "0, 0 1, 0 2, 1",
        "\n 0,0 1,0\n2,1 \n",
    ],
)
def test_pairs_forms(text):
    assert parse_config(text) == Configuration([(0, 0), (1, 0), (2, 1)])


def test_pairs_negative_and_repeated():
    R = parse_config("-1,-2 3,-4 3,-4")
    assert R.multiplicity((3, -4)) == 2 and R.multiplicity((-1, -2)) == 1


def test_json_forms():
    want = Configuration([(0, 0), (1, 0), (1, 0)])
    assert parse_config("[[0, 0], [1, 0], [1, 0]]") == want
    assert parse_config('{"robots": [[0, 0], [1, 0], [1, 0]]}') == want


def test_ascii_forms():
    # first line is the top row; '.' empty, 'o' one robot, digits 2-9 that many robots
    want = Configuration({(0, 1): 1, (2, 1): 3, (1, 0): 1})
    assert parse_config("o.3\n.o.") == want
    assert parse_config("o.3/.o.") == want
    assert parse_config("  o.3 / .o.  ") == want
    assert parse_config("o.3\n\n.o.\n") == want
    # a grid holding only multiplicities (no '.' or 'o') is still a grid
    assert parse_config("2") == Configuration({(0, 0): 2})
    assert parse_config("23/45") == Configuration({(0, 1): 2, (1, 1): 3, (0, 0): 4, (1, 0): 5})


def test_file_path(tmp_path):
    p = tmp_path / "c.txt"
    p.write_text("o.\n.o\n")
    assert parse_config(str(p)) == Configuration([(0, 1), (1, 0)])
    q = tmp_path / "c.json"
    q.write_text("[[5, 5], [6, 7]]")
    assert parse_config(str(q)) == Configuration([(5, 5), (6, 7)])
    r = tmp_path / "pairs"
    r.write_text("1,1 2,2\n")
    assert parse_config(str(r)) == Configuration([(1, 1), (2, 2)])


BAD_INPUTS = {
    "empty": "",
    "blank": "   \n ",
    "malformed pair": "0,0 1,x",
    "half pair": "0,0 1,",
    "bad json": "[[0, 0], [1, 0]",
    "json not a list": '"0,0"',
    "json empty list": "[]",
    "json triple": "[[1, 2, 3]]",
    "json float": "[[1.5, 2]]",
    "json bool": "[[true, 1]]",
    "json flat": "[1, 2]",
    "json object without robots": '{"a": [[0, 0]]}',
    "ascii bad char": "o.x\n.o.",
    "ascii bad char slash": ".o./.#.",
    "ascii no robot": ".../...",
    "missing file": "/nonexistent/dir/config.txt",
    "junk": "hello",
}


@pytest.mark.parametrize("name", sorted(BAD_INPUTS))
def test_bad_input_one_line_error(name):
    with pytest.raises(ConfigError) as exc:
        parse_config(BAD_INPUTS[name])
    msg = str(exc.value)
    assert msg and "\n" not in msg


def test_error_messages_name_the_problem(tmp_path):
    with pytest.raises(ConfigError, match="'1,x'"):
        parse_config("0,0 1,x")
    with pytest.raises(ConfigError, match="'x' at column 3"):
        parse_config("o.x")
    with pytest.raises(ConfigError, match="JSON"):
        parse_config("[[0, 0]")
    with pytest.raises(ConfigError, match="config.txt"):
        parse_config("/nonexistent/dir/config.txt")
    empty = tmp_path / "empty.txt"
    empty.write_text("\n")
    with pytest.raises(ConfigError, match="empty"):
        parse_config(str(empty))
    bad = tmp_path / "bad.txt"
    bad.write_text("0,0 1,q")
    with pytest.raises(ConfigError, match="bad.txt"):
        parse_config(str(bad))


# ------------------------------------------------------------------------------------------
# Rendering and round trips
# ------------------------------------------------------------------------------------------


def test_render_hand_example():
    R = Configuration({(0, 0): 1, (2, 0): 2, (1, 2): 1})
    assert render_ascii(R) == ".o.\n...\no.2"
    assert render_ascii(R, {(1, 1): "*", (0, 0): "*"}) == ".o.\n.*.\nO.2"
    assert render_ascii(R, margin=1).splitlines()[0] == "....."


@settings(max_examples=150)
@given(configurations(max_mult=9))
def test_ascii_round_trip(R):
    text = render_ascii(R)
    assert parse_config(text) == R.normalized()
    assert parse_config(text.replace("\n", "/")) == R.normalized()


@given(configurations())
def test_json_and_pairs_round_trip(R):
    assert parse_config(json.dumps(to_json_list(R))) == R
    assert parse_config(to_pairs_string(R)) == R
