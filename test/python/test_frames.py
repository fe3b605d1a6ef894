"""Frames, paired frames, explain() and the options' effect."""

import concurrent.futures
import json

import numpy as np
import pytest
import shapely.geometry
import shapely.wkt

import fuzzymorph
from conftest import wkt

EXPLAIN_KEYS = {
    "similarity", "source_vertices", "target_vertices", "pairs", "control_triple", "affine", "decomposition",
    "pivot", "matrix_blend", "collapse", "method", "correspondence", "transformation", "fallback",
    "intrinsic_closure", "positional", "outline_turn",
}


@pytest.fixture(scope="module")
def cow_deer():
    return shapely.wkt.loads(wkt("icon_cow")), shapely.wkt.loads(wkt("icon_deer"))


def test_paired_frames_have_one_vertex_per_pair_and_end_on_the_inputs(cow_deer):
    cow, deer = cow_deer
    m = fuzzymorph.morph(cow, deer)
    pairs = len(m.correspondence["pairs"])
    paired = m.frames(7, paired=True)
    plain = m.frames(7)
    assert all(len(frame.exterior.coords) == pairs + 1 for frame in paired)
    # The polygons at the ends merge vertices that share a partner: fewer.
    assert len(plain[0].exterior.coords) - 1 == len(cow.exterior.coords) - 1 < pairs
    size = max(cow.bounds[2] - cow.bounds[0], cow.bounds[3] - cow.bounds[1])
    for point in paired[0].exterior.coords:
        assert cow.exterior.distance(shapely.geometry.Point(point)) < 1e-9 * size
    for point in paired[-1].exterior.coords:
        assert deer.exterior.distance(shapely.geometry.Point(point)) < 1e-9 * size
    # In between, the paired frame is the frame.
    for k in range(1, 6):
        assert list(paired[k].exterior.coords) == list(plain[k].exterior.coords)
        assert np.array_equal(np.array(paired[k].exterior.coords)[:-1], m.vertices(k / 6))


def test_frames_are_at_k_over_n_minus_1():
    m = fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F"))
    frames = m.frames(5)
    for k, t in enumerate([0, 0.25, 0.5, 0.75, 1]):
        assert frames[k] == m(t)


def test_explain_has_the_cli_fields_and_reflects_the_options():
    e, f = wkt("glyph_sans_E"), wkt("glyph_sans_F")
    default = fuzzymorph.morph(e, f).explain()
    assert set(default) == EXPLAIN_KEYS
    assert default["transformation"] == "affine" and default["collapse"] == "spread"
    assert default["control_triple"] == {"rule": "none (T fitted to all pairs)"}
    assert default["fallback"] == ["convex-combination"]
    # E and F are drawn upright: the turn test finds no turn, so they pair by position.
    assert default["outline_turn"]["turned"] is False and default["positional"] is True
    assert default["outline_turn"]["turned_mean_distance"] > 0.5 * default["outline_turn"]["unturned_mean_distance"]
    paper = fuzzymorph.morph(e, f, paper=True).explain()
    assert set(paper) == EXPLAIN_KEYS
    assert (paper["correspondence"], paper["transformation"], paper["collapse"], paper["fallback"]) == (
        "fuzzy", "triple", "converge", [])
    assert paper["outline_turn"] is None  # the fuzzy correspondence knows no position
    assert paper["control_triple"]["rule"] == "smoothness" and len(paper["control_triple"]["pairs"]) == 3
    assert paper["control_triple"]["smooth_t"] > 0
    # Options given with paper=True still apply, as on the command line.
    assert fuzzymorph.morph(e, f, paper=True, collapse="spread").explain()["collapse"] == "spread"
    # The affine map takes the pivot... somewhere finite, and the matrix is 2 x 2.
    assert np.array(default["affine"]["matrix"]).shape == (2, 2)
    json.dumps(default)  # plain data


def test_explain_equals_the_cli_explain(cli):
    e, f = "glyph_sans_E", "glyph_sans_F"
    from conftest import DATA

    for options, flags in [({}, []), ({"paper": True}, ["--paper"]),
                           ({"method": "intrinsic", "pivot": "origin"}, ["--method", "intrinsic", "--pivot", "origin"]),
                           ({"matrix_blend": "paper", "hint": (3, 2)}, ["--matrix-blend", "paper", "--hint", "3:2"])]:
        ours = json.loads(json.dumps(fuzzymorph.morph(wkt(e), wkt(f), **options).explain()))
        theirs = cli("morph", DATA / f"{e}.wkt", DATA / f"{f}.wkt", "--explain", *flags)
        assert ours == theirs, options


def test_linear_without_fallback_moves_every_vertex_on_a_straight_line():
    m = fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F"), method="linear", no_fallback=True)
    a, b = m.vertices(0), m.vertices(1)
    assert np.allclose(m.vertices(0.25), 0.75 * a + 0.25 * b, rtol=0, atol=1e-9)


def test_a_hint_is_kept_among_the_pairs():
    m = fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F"), hint=(3, 2), correspondence="fuzzy")
    assert (3, 2) in m.correspondence["pairs"]
    assert m.correspondence["pairs"][0][0] == 0
    # numpy's integers are indices too.
    other = fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F"), hint=np.array([3, 2]), correspondence="fuzzy")
    assert other.correspondence == m.correspondence


def test_morphs_in_threads_give_the_same_frames(cow_deer):
    # The GIL is released during the work; the morph object is read-only.
    cow, deer = cow_deer
    m = fuzzymorph.morph(cow, deer)
    ts = [k / 20 for k in range(21)]
    alone = [m.vertices(t) for t in ts]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        together = list(pool.map(m.vertices, ts))
        built = list(pool.map(lambda _: fuzzymorph.morph(cow, deer).vertices(0.5), range(3)))
    assert all(np.array_equal(x, y) for x, y in zip(alone, together))
    assert all(np.array_equal(x, alone[10]) for x in built)
