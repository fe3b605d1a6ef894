"""The correspondence is the one the command prints."""

import json

import pytest

import fuzzymorph
from conftest import DATA, wkt


def plain(result):
    return json.loads(json.dumps(result))


@pytest.mark.parametrize(
    "options, flags",
    [
        ({}, []),
        ({"correspondence": "fuzzy"}, ["--correspondence", "fuzzy"]),
        ({"correspondence": "fuzzy", "solver": "dijkstra"}, ["--correspondence", "fuzzy", "--solver", "dijkstra"]),
        ({"correspondence": "fuzzy", "hint": (3, 2)}, ["--correspondence", "fuzzy", "--hint", "3:2"]),
        ({"correspondence": "fuzzy", "weights": (0.3, 0.7)}, ["--correspondence", "fuzzy", "--weights", "0.3,0.7"]),
        ({"correspondence": "physical"}, ["--correspondence", "physical"]),
    ],
)
def test_e_to_f_equals_the_cli(cli, options, flags):
    ours = fuzzymorph.correspond(wkt("glyph_sans_E"), wkt("glyph_sans_F"), **options)
    theirs = cli("correspond", DATA / "glyph_sans_E.wkt", DATA / "glyph_sans_F.wkt", *flags)
    assert plain(ours) == theirs


def test_the_fuzzy_correspondence_of_e_and_f_is_optimal_and_in_input_indices():
    result = fuzzymorph.correspond(wkt("glyph_sans_E"), wkt("glyph_sans_F"), correspondence="fuzzy")
    assert (result["source_vertices"], result["target_vertices"]) == (12, 10)
    pairs = result["pairs"]
    assert len(pairs) == 12 and result["start"] == pairs[0]
    # Every source vertex once, every target vertex at least once, in order.
    assert sorted(i for i, _ in pairs) == list(range(12)) and {j for _, j in pairs} == set(range(10))
    # All solvers find the same optimal cost.
    for solver in ("dp", "dijkstra"):
        other = fuzzymorph.correspond(wkt("glyph_sans_E"), wkt("glyph_sans_F"), correspondence="fuzzy", solver=solver)
        assert other["cost"] == pytest.approx(result["cost"], rel=1e-12)
        assert other["solver"] == solver
    assert result["similarity"] == pytest.approx(1 - result["cost"] / 12, rel=1e-12)


def test_the_morphs_correspondence_is_corresponds():
    for options in ({}, {"correspondence": "fuzzy"}, {"correspondence": "physical"}, {"hint": (7, 5)}):
        m = fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F"), **options)
        assert m.correspondence == fuzzymorph.correspond(wkt("glyph_sans_E"), wkt("glyph_sans_F"), **options), options
        assert len(m.vertices(0.5)) == len(m.correspondence["pairs"])
