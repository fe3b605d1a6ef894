"""fuzzymorph: morph one 2D outline into another (Zhang 1996, with the
quality benchmark's defaults), from Python.

    m = fuzzymorph.morph(source, target)      # shapely, GeoJSON dict, WKT, (n, 2) array
    m(0.5)                                    # one frame, a geometry
    m.frames(9)                               # frames at t = 0, 1/8, ..., 1
    f = fuzzymorph.interpolate(source, target, extrapolate=True)
    f(1.2)                                    # (k, 2) array, every t the same k

Inputs: anything with ``__geo_interface__`` (shapely), GeoJSON-like dicts
(Polygon, Feature, a one-part MultiPolygon), WKT or GeoJSON text,
``os.PathLike`` files (.wkt, .geojson, .json, .svg, .svgpath: polygonal
paths) and arrays of shape (n, 2) (the closing point optional).
Options are the ``fuzzymorph morph`` command's, with underscores for dashes.
See doc/python.md.
"""

import json
import os
from collections.abc import Mapping

from . import _core
from ._core import InvalidOutlineError, ParseError, __version__

__all__ = [
    "Frame",
    "Interpolator",
    "InvalidOutlineError",
    "Morph",
    "ParseError",
    "correspond",
    "interpolate",
    "morph",
    "__version__",
]


class Frame(dict):
    """A frame as a GeoJSON Polygon: ``{"type": "Polygon", "coordinates":
    [ring]}``, the ring closed and counter-clockwise. ``__geo_interface__``
    makes ``shapely.geometry.shape(frame)`` work."""

    @property
    def __geo_interface__(self):
        return self

    @classmethod
    def from_points(cls, points):
        ring = points.tolist()
        ring.append(list(ring[0]))
        return cls(type="Polygon", coordinates=[ring])


def _is_shapely(obj):
    return type(obj).__module__.split(".")[0] == "shapely"


def _jsonable(value):
    # numpy arrays and scalars inside a GeoJSON-like dict
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"cannot read a {type(value).__name__} as a coordinate")


def _read(obj):
    if isinstance(obj, _core.Outline):
        return obj
    if isinstance(obj, str):
        return _core.Outline.from_text(obj)
    if isinstance(obj, os.PathLike):
        return _core.Outline.from_file(os.fspath(obj))
    geometry = getattr(obj, "__geo_interface__", None)
    if geometry is not None:
        obj = geometry
    if isinstance(obj, Mapping):
        # Through the library's GeoJSON reader, so a dict obeys the rules a
        # file does (closed rings, no holes, one part).
        return _core.Outline.from_text(json.dumps(obj, default=_jsonable))
    return _core.Outline.from_array(obj)


def _outline(obj, role):
    try:
        return _read(obj)
    except ValueError as error:
        if hasattr(error, "add_note"):  # Python 3.11
            error.add_note(f"(reading the {role})")
        raise


def _shapely_polygon(points):
    from shapely.geometry import Polygon

    return Polygon(points)


class Morph:
    """The morph of ``source`` into ``target``: correspondence, T and the
    local coordinates computed once (``fuzzymorph::Polygon_morpher_2``).

    ``m(t)`` is the frame at t in [0, 1]: exactly the source at 0 and the
    target at 1 (their own vertices), one vertex per corresponding pair in
    between. Frames are shapely polygons when either input is a shapely
    geometry, otherwise ``Frame`` dicts (GeoJSON Polygons)."""

    def __init__(self, source, target, **options):
        self._shapely = _is_shapely(source) or _is_shapely(target)
        self._core = _core.Morph(_outline(source, "source"), _outline(target, "target"), **options)

    def _geometry(self, points):
        return _shapely_polygon(points) if self._shapely else Frame.from_points(points)

    def __call__(self, t):
        return self._geometry(self._core.polygon_at(t))

    def vertices(self, t):
        """The positions at t of every corresponding pair, a (k, 2) array
        with the same k at every t (spread points at 0 and 1)."""
        return self._core.vertices_at(t)

    def frames(self, count, paired=False):
        """``count`` >= 2 frames at t = k / (count - 1). ``paired``: every
        frame has one vertex per pair (``vertices``), 0 and 1 included."""
        return [self._geometry(points) for points in self._core.frames(count, paired)]

    @property
    def correspondence(self):
        """The correspondence the morph uses, as ``correspond`` gives it:
        ``{"pairs": [(i, j), ...], "similarity", "cost", "start",
        "source_vertices", "target_vertices", "correspondence"}`` (and
        "solver" where the correspondence is "fuzzy"); input indices, the
        closing point excluded."""
        return self._core.correspondence

    def explain(self):
        """The data of ``fuzzymorph morph --explain``: control triple,
        transformation, decomposition, pivot and the options used."""
        return self._core.explain()


def morph(source, target, **options):
    """``Morph(source, target, **options)``. Options (the CLI's names):
    method, correspondence, transformation, solver, hint=(i, j),
    weights=(w1, w2), collapse, matrix_blend, pivot, area_units,
    intrinsic_closure, no_fallback, paper."""
    return Morph(source, target, **options)


class Interpolator:
    """A function of t giving the frame as a (k, 2) array of points, one per
    corresponding pair, the same k at every t (flubber's interpolate)."""

    def __init__(self, source, target, extrapolate=False, **options):
        self.morph = Morph(source, target, **options)
        self.extrapolate = bool(extrapolate)

    def __call__(self, t):
        t = float(t)
        if not 0.0 <= t <= 1.0 and not self.extrapolate:
            raise ValueError(f"t must lie in [0, 1], got {t!r} (interpolate(..., extrapolate=True) continues the morph)")
        return self.morph._core.vertices_at(t, self.extrapolate)


def interpolate(source, target, extrapolate=False, **options):
    """A flubber-style interpolator: ``f(t)`` is a (k, 2) array for t in
    [0, 1], and with ``extrapolate=True`` also beyond (the formula continued,
    unchecked: for easings that overshoot). Options as for ``morph``."""
    return Interpolator(source, target, extrapolate=extrapolate, **options)


def correspond(source, target, **options):
    """The vertex correspondence, as ``fuzzymorph correspond`` prints it:
    the one ``morph`` uses with the same options. ``{"pairs": [(i, j),
    ...], "similarity", "cost", "start", "source_vertices",
    "target_vertices", "correspondence": "physical" or "fuzzy"}``, and
    "solver" for the fuzzy one. Options: correspondence ("auto", "fuzzy",
    "physical"), solver ("dc", "dp", "dijkstra", "multires": the fuzzy
    search's), hint=(i, j), weights=(w1, w2)."""
    return _core.correspond(_outline(source, "source"), _outline(target, "target"), **options)
