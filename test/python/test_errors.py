"""Library errors arrive as typed Python exceptions."""

import numpy as np
import pytest
import shapely.geometry

import fuzzymorph
from conftest import DATA, wkt

SQUARE = "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))"


def test_bad_wkt_is_a_parse_error_with_its_position():
    with pytest.raises(fuzzymorph.ParseError) as caught:
        fuzzymorph.morph("POLYGON ((0 0, 4 0,\n  4 4, x 4, 0 0))", SQUARE)
    error = caught.value
    assert isinstance(error, ValueError)
    assert (error.line, error.column) == (2, 8)
    assert error.reason and error.reason in str(error)


def test_an_unclosed_geojson_ring_is_a_parse_error():
    ring = [[0, 0], [4, 0], [4, 4], [0, 4]]
    with pytest.raises(fuzzymorph.ParseError, match="not closed"):
        fuzzymorph.morph({"type": "Polygon", "coordinates": [ring]}, SQUARE)


def test_a_bow_tie_is_an_invalid_outline():
    with pytest.raises(fuzzymorph.InvalidOutlineError) as caught:
        fuzzymorph.morph((DATA / "bad" / "bow_tie.wkt").read_text(), SQUARE)
    assert isinstance(caught.value, ValueError)
    assert caught.value.defect == "not_simple"
    assert "edge 0-1 and edge 2-3 intersect" in str(caught.value)
    # The same from an array, for the target.
    with pytest.raises(fuzzymorph.InvalidOutlineError) as caught:
        fuzzymorph.morph(SQUARE, np.array([[0, 0], [2, 2], [2, 0], [0, 2]]))
    assert caught.value.defect == "not_simple"


def test_holes_too_few_vertices_and_non_finite_points_are_named():
    holed = shapely.geometry.Polygon([(0, 0), (9, 0), (9, 9), (0, 9)], [[(3, 3), (6, 3), (6, 6), (3, 6)]])
    cases = [
        (holed, "has_holes"),
        (np.array([[0.0, 0.0], [1.0, 0.0]]), "too_few_vertices"),
        (np.array([[0.0, 0.0], [1.0, 0.0], [np.nan, 1.0]]), "non_finite_coordinate"),
        (np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]), "zero_area"),
    ]
    for source, defect in cases:
        with pytest.raises(fuzzymorph.InvalidOutlineError) as caught:
            fuzzymorph.morph(source, SQUARE)
        assert caught.value.defect == defect


def test_unknown_keywords_are_type_errors_naming_them():
    with pytest.raises(TypeError, match="'max_segment_length'"):
        fuzzymorph.morph(SQUARE, SQUARE, max_segment_length=10)
    with pytest.raises(TypeError, match="'methd'"):
        fuzzymorph.interpolate(SQUARE, SQUARE, methd="linear")
    with pytest.raises(TypeError, match="'collapse'"):
        fuzzymorph.correspond(SQUARE, SQUARE, collapse="spread")


def test_bad_option_values_are_value_errors():
    e, f = wkt("glyph_sans_E"), wkt("glyph_sans_F")
    with pytest.raises(ValueError, match="method: expected one of fuzzy, linear, intrinsic, fuzzy-intrinsic"):
        fuzzymorph.morph(e, f, method="cubic")
    with pytest.raises(ValueError, match="hint"):
        fuzzymorph.morph(e, f, hint=(1,))
    with pytest.raises(ValueError, match="hint"):
        fuzzymorph.morph(e, f, hint=(-1, 2))
    with pytest.raises(ValueError):  # the library's range check
        fuzzymorph.morph(e, f, hint=(40, 2))
    with pytest.raises(ValueError, match="hint"):
        fuzzymorph.morph(e, f, hint=(10**30, 2))
    with pytest.raises(ValueError, match="hint"):
        fuzzymorph.morph(e, f, hint=(True, 2))
    with pytest.raises(ValueError, match="weights"):
        fuzzymorph.correspond(e, f, weights=(0.7, 0.7))
    with pytest.raises(ValueError, match="weights"):
        fuzzymorph.correspond(e, f, weights=("a", 0.5))
    with pytest.raises(TypeError):
        fuzzymorph.morph(e, f, paper="yes")
    with pytest.raises(ValueError, match=r"shape \(n, 2\)"):
        fuzzymorph.morph(np.zeros((4, 3)), f)
    # Underscores and dashes alike in values.
    assert fuzzymorph.morph(e, f, method="fuzzy_intrinsic").explain()["method"] == "fuzzy-intrinsic"


def test_t_outside_zero_one_and_too_few_frames_are_value_errors():
    m = fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F"))
    for t in (-0.1, 1.2, float("nan")):
        with pytest.raises(ValueError):
            m(t)
        with pytest.raises(ValueError):
            m.vertices(t)
    with pytest.raises(ValueError, match="at least 2 frames"):
        m.frames(1)
