"""Every kind of input gives the same morph; shapely in, shapely out."""

import json
import os
import pathlib

import numpy as np
import pytest
import shapely.geometry
import shapely.wkt

import fuzzymorph
from conftest import DATA, wkt


@pytest.fixture(scope="module")
def e_f():
    return shapely.wkt.loads(wkt("glyph_sans_E")), shapely.wkt.loads(wkt("glyph_sans_F"))


def ring(polygon):
    return list(polygon.exterior.coords)


def same_cycle(a, b):
    """The closed rings a and b list the same points in the same cyclic order."""
    a, b = a[:-1], b[:-1]
    if len(a) != len(b) or b[0] not in a:
        return False
    k = a.index(b[0])
    return a[k:] + a[:k] == b


def test_shapely_in_gives_valid_shapely_frames_with_the_inputs_at_the_ends(e_f):
    e, f = e_f
    frames = fuzzymorph.morph(e, f).frames(9)
    assert len(frames) == 9
    for frame in frames:
        assert isinstance(frame, shapely.geometry.Polygon)
        assert frame.is_valid and frame.area > 0
    # Frame 0 is the source exactly, from its vertex 0; the last the target's
    # own vertices in its order.
    assert ring(frames[0]) == ring(e)
    assert same_cycle(ring(f), ring(frames[-1]))
    # In between: neither end.
    assert not frames[4].equals(e) and not frames[4].equals(f)


def test_numpy_in_gives_geojson_frames_and_numpy_vertices(e_f):
    e, f = e_f
    a = np.array(ring(e)[:-1])  # no closing point
    b = np.array(ring(f))  # with it
    m = fuzzymorph.morph(a, b)
    frame = m(0.0)
    assert isinstance(frame, dict) and frame["type"] == "Polygon"
    assert frame.__geo_interface__ is frame
    coordinates = frame["coordinates"][0]
    assert coordinates[0] == coordinates[-1]
    assert np.array_equal(np.array(coordinates[:-1]), a)
    assert shapely.geometry.shape(m(0.5)).is_valid
    v = m.vertices(0.5)
    assert isinstance(v, np.ndarray) and v.dtype == np.float64 and v.shape == (len(m.correspondence["pairs"]), 2)
    # The same morph as from shapely.
    assert np.array_equal(np.array(m(0.5)["coordinates"][0]), np.array(ring(fuzzymorph.morph(e, f)(0.5))))


def test_arrays_are_read_through_their_strides_and_cast(e_f):
    e, f = e_f
    a = np.array(ring(e))
    wide = np.zeros((len(a), 5))
    wide[:, 1] = a[:, 0]
    wide[:, 3] = a[:, 1]
    view = wide[:, 1:4:2]  # a view with a row stride of 5 doubles
    assert not view.flags["C_CONTIGUOUS"]
    reference = fuzzymorph.morph(a, np.array(ring(f))).vertices(0.5)
    assert np.array_equal(fuzzymorph.morph(view, np.array(ring(f))).vertices(0.5), reference)
    # Lists and integers are converted (forcecast).
    square = [[0, 0], [4, 0], [4, 4], [0, 4]]
    triangle = np.array([[0, 0], [6, 0], [3, 5]], dtype=np.int32)
    m = fuzzymorph.morph(square, triangle)
    assert np.array_equal(m.vertices(0.0)[:1], np.array([[0.0, 0.0]]))


def test_geojson_dicts_wkt_text_and_files_give_the_same_morph(e_f):
    e, f = e_f
    reference = fuzzymorph.morph(e, f).vertices(0.5)
    polygon = shapely.geometry.mapping(e)
    inputs = [
        polygon,
        {"type": "Feature", "properties": {"name": "E"}, "geometry": polygon},
        {"type": "MultiPolygon", "coordinates": [polygon["coordinates"]]},
        json.loads(json.dumps(polygon)),  # lists instead of tuples
        {"type": "Polygon", "coordinates": [np.array(ring(e))]},  # numpy inside a dict
        wkt("glyph_sans_E"),
        json.dumps(polygon),  # GeoJSON text
        DATA / "glyph_sans_E.wkt",  # a path
    ]
    for source in inputs:
        assert np.array_equal(fuzzymorph.morph(source, f).vertices(0.5), reference), type(source)
    # Dict in: dicts out.
    assert type(fuzzymorph.morph(polygon, shapely.geometry.mapping(f))(0.5)) is fuzzymorph.Frame


def test_wkt_in_gives_the_files_coordinates_exactly():
    m = fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F"))
    expected = [list(p) for p in shapely.wkt.loads(wkt("glyph_sans_E")).exterior.coords]
    assert m(0)["coordinates"][0] == expected
    assert m(1) == fuzzymorph.morph(wkt("glyph_sans_E"), wkt("glyph_sans_F")).frames(2)[1]


def test_the_module_is_the_one_built_here():
    # PYTHONPATH names the build tree; an installed fuzzymorph must not win.
    expected = os.environ.get("PYTHONPATH", "").split(os.pathsep)[0]
    if expected:
        assert pathlib.Path(fuzzymorph.__file__).resolve().is_relative_to(pathlib.Path(expected).resolve())
