// fuzzymorph._core: the C++ side of the Python package (pybind11). It reads
// outlines (WKT or GeoJSON text, arrays of points, files), builds
// Polygon_morpher_2 on Epick with options named as the CLI's, and hands back
// frames as numpy arrays. The pure-Python fuzzymorph/__init__.py chooses the
// reader for each input and turns frames into shapely or GeoJSON geometries.
//
// Long work (the morph, the correspondence, many frames) runs without the
// GIL; library errors become ParseError and InvalidOutlineError (both
// ValueError) or ValueError.
#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/option_names.h>
#include <fuzzymorph/io/read_outline.h>
#include <fuzzymorph/version.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace fuzzymorph::python {
namespace {

// The CLI's kernel: exact predicates, double coordinates kept as read.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using Morpher = Polygon_morpher_2<Kernel>;
using Point = std::array<double, 2>;

static_assert(sizeof(Point) == 2 * sizeof(double), "a vector of points is read as an (n, 2) array");

/// An input outline, read once and handed to morph() or correspond().
struct Outline {
  Polygon polygon;
};

/// `points` as an (n, 2) array that owns them: no copy, the vector moves
/// into the array's base object.
py::array_t<double> to_array(std::vector<Point>&& points) {
  auto* owned = new std::vector<Point>(std::move(points));
  py::capsule base(owned, [](void* p) { delete static_cast<std::vector<Point>*>(p); });
  const auto rows = static_cast<py::ssize_t>(owned->size());
  return py::array_t<double>({rows, py::ssize_t{2}},
                             {static_cast<py::ssize_t>(sizeof(Point)), static_cast<py::ssize_t>(sizeof(double))},
                             owned->empty() ? nullptr : owned->front().data(), base);
}

std::vector<Point> points_of(const Polygon& polygon) {
  std::vector<Point> points;
  points.reserve(polygon.size());
  for (const auto& p : polygon) points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return points;
}

/// t = k / (count - 1), the last exactly 1 (as `Polygon_morpher_2::frames`).
std::vector<double> frame_times(std::size_t count) {
  if (count < 2) throw Invalid_argument_error("a morph needs at least 2 frames, got " + std::to_string(count));
  std::vector<double> ts;
  for (std::size_t k = 0; k < count; ++k)
    ts.push_back(k + 1 == count ? 1.0 : static_cast<double>(k) / static_cast<double>(count - 1));
  return ts;
}

// ---- options, by the CLI's names --------------------------------------

/// A keyword's value as one of `names` (dashes or underscores alike), or a
/// ValueError listing them.
std::string choice(const std::string& option, const py::handle& value, const std::vector<std::string>& names) {
  if (!py::isinstance<py::str>(value))
    throw py::type_error(option + ": expected a string, got " + std::string(py::str(py::type::of(value).attr("__name__"))));
  std::string name = value.cast<std::string>();
  for (char& c : name)
    if (c == '_') c = '-';
  std::string listed;
  for (const std::string& n : names) {
    if (n == name) return name;
    listed += (listed.empty() ? "" : ", ") + n;
  }
  throw py::value_error(option + ": expected one of " + listed + ", got '" + value.cast<std::string>() + "'");
}

Vertex_pair hint_of(const py::handle& value) {
  const auto fail = [] { throw py::value_error("hint: expected a pair (i, j) of vertex indices, 0-based"); };
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value)) fail();
  const auto items = py::reinterpret_borrow<py::sequence>(value);
  if (items.size() != 2) fail();
  std::array<std::size_t, 2> indices{};
  for (std::size_t k = 0; k < 2; ++k) {
    const py::object item = items[k];
    // Whole numbers, numpy's included (anything with __index__), not True.
    if (py::isinstance<py::bool_>(item) || !PyIndex_Check(item.ptr())) fail();
    const auto index = py::reinterpret_steal<py::int_>(PyNumber_Index(item.ptr()));
    if (!index) throw py::error_already_set();
    int overflow = 0;
    const long long number = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (overflow != 0 || number < 0) fail();
    indices[k] = static_cast<std::size_t>(number);
  }
  return {indices[0], indices[1]};
}

Similarity_weights weights_of(const py::handle& value) {
  const auto fail = [] { throw py::value_error("weights: expected (w1, w2), two numbers in [0, 1] summing to 1"); };
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value)) fail();
  const auto items = py::reinterpret_borrow<py::sequence>(value);
  if (items.size() != 2) fail();
  Similarity_weights weights;
  try {
    weights = {items[0].cast<double>(), items[1].cast<double>()};
  } catch (const py::cast_error&) {
    fail();
  }
  check_similarity_weights(weights);  // Invalid_argument_error: a ValueError naming the rule
  return weights;
}

/// A True/False keyword; anything else is a TypeError (a string "no" is true).
bool flag(const std::string& option, const py::handle& value) {
  if (!py::isinstance<py::bool_>(value))
    throw py::type_error(option + ": expected True or False, got " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  return value.cast<bool>();
}

const std::vector<std::string> correspondence_keywords = {"correspondence", "solver", "hint", "weights"};
const std::vector<std::string> morph_keywords = {
    "method", "correspondence", "transformation", "solver", "hint", "weights", "collapse",
    "matrix_blend", "pivot", "area_units", "intrinsic_closure", "position", "no_fallback", "paper"};

/// TypeError for a keyword `function` does not take, as Python words it.
void check_keywords(const py::kwargs& kwargs, const std::vector<std::string>& known, const std::string& function) {
  for (const auto& item : kwargs) {
    const std::string key = item.first.cast<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw py::type_error(function + "() got an unexpected keyword argument '" + key + "'");
  }
}

/// The keyword's value, or nothing when it is absent or None.
std::optional<py::handle> given(const py::kwargs& kwargs, const char* key) {
  if (!kwargs.contains(key)) return std::nullopt;
  const py::handle value = kwargs[key];
  if (value.is_none()) return std::nullopt;
  return value;
}

Correspondence_solver solver_named(const std::string& name) {
  return name == "dijkstra"   ? Correspondence_solver::dijkstra
         : name == "dp"       ? Correspondence_solver::dynamic_programming
         : name == "multires" ? Correspondence_solver::multiresolution
                              : Correspondence_solver::divide_and_conquer;
}

struct Correspondence_settings {
  Correspondence_options options;
  std::string solver = "dc";
};

Correspondence_settings correspondence_settings(const py::kwargs& kwargs) {
  Correspondence_settings s;
  if (auto v = given(kwargs, "solver")) s.solver = choice("solver", *v, {"dc", "dp", "dijkstra", "multires"});
  s.options.solver = solver_named(s.solver);
  if (auto v = given(kwargs, "hint")) s.options.hint = hint_of(*v);
  if (auto v = given(kwargs, "weights")) s.options.weights = weights_of(*v);
  return s;
}

/// Morph_options from the keywords, as `fuzzymorph morph` maps its options:
/// the library's defaults (or the paper's with paper=True), then each given.
Morph_options morph_options(const py::kwargs& kwargs) {
  check_keywords(kwargs, morph_keywords, "morph");
  const std::optional<py::handle> paper_given = given(kwargs, "paper");
  const bool paper = paper_given && flag("paper", *paper_given);
  Morph_options o = paper ? Morph_options::paper() : Morph_options{};
  o.correspondence = correspondence_settings(kwargs).options;
  if (auto v = given(kwargs, "method"))
    o.method = method_named(choice("method", *v, {"fuzzy", "linear", "intrinsic", "fuzzy-intrinsic", "rigid", "convex-combination"}));
  if (auto v = given(kwargs, "correspondence")) {
    const std::string name = choice("correspondence", *v, {"auto", "fuzzy", "physical"});
    o.correspondence_method = name == "physical" ? Correspondence_method::physical
                              : name == "fuzzy"  ? Correspondence_method::fuzzy
                                                 : Correspondence_method::automatic;
  }
  if (auto v = given(kwargs, "position"))
    o.position = position_rule_named(choice("position", *v, {"auto", "always", "never"}));
  if (auto v = given(kwargs, "transformation")) {
    const std::string name = choice("transformation", *v, {"affine", "similarity", "triple"});
    o.transformation = name == "affine"       ? Transformation_rule::least_squares_affine
                       : name == "similarity" ? Transformation_rule::least_squares_similarity
                                              : Transformation_rule::control_triple;
  }
  if (auto v = given(kwargs, "collapse"))
    o.collapse = choice("collapse", *v, {"converge", "spread"}) == "spread" ? Collapse_rule::spread
                                                                             : Collapse_rule::converge;
  if (auto v = given(kwargs, "matrix_blend"))
    o.blend = choice("matrix_blend", *v, {"shoemake-duff", "paper"}) == "paper" ? Matrix_blend::paper
                                                                                : Matrix_blend::shoemake_duff;
  if (auto v = given(kwargs, "pivot"))
    o.pivot = choice("pivot", *v, {"centroid", "origin"}) == "origin" ? Interpolation_pivot::origin
                                                                      : Interpolation_pivot::source_centroid;
  if (auto v = given(kwargs, "area_units"))
    o.smoothness.area_units =
        choice("area_units", *v, {"normalized", "input"}) == "input" ? Area_units::input : Area_units::normalized;
  if (auto v = given(kwargs, "intrinsic_closure"))
    o.intrinsic_closure = choice("intrinsic_closure", *v, {"lengths-and-angles", "lengths"}) == "lengths"
                              ? Intrinsic_closure::lengths
                              : Intrinsic_closure::lengths_and_angles;
  if (auto v = given(kwargs, "no_fallback"); v && flag("no_fallback", *v)) o.fallback.clear();
  return o;
}

// ---- results as Python data -------------------------------------------

py::tuple pair_tuple(const Vertex_pair& p) { return py::make_tuple(p.source, p.target); }

py::dict correspondence_dict(const Vertex_correspondence& c) {
  py::list pairs;
  for (const Vertex_pair& p : c.pairs) pairs.append(pair_tuple(p));
  py::dict d;
  d["source_vertices"] = c.source_vertices;
  d["target_vertices"] = c.target_vertices;
  d["pairs"] = pairs;
  d["similarity"] = c.similarity;
  d["cost"] = c.cost;
  d["start"] = pair_tuple(c.start);
  return d;
}

/// The fields `fuzzymorph correspond` prints: the solver only for the fuzzy
/// search, as the physical one has its own.
py::dict correspondence_dict(const Vertex_correspondence& c, bool physical, const std::string& solver) {
  py::dict d = correspondence_dict(c);
  d["correspondence"] = physical ? "physical" : "fuzzy";
  if (!physical) d["solver"] = solver;
  return d;
}

py::list matrix_list(const Matrix_2& m) {
  py::list rows;
  for (const auto& row : m) rows.append(py::make_tuple(row[0], row[1]));
  return rows;
}

/// The fields of `fuzzymorph morph --explain` for a polygon morph.
py::dict explanation(const Morpher& m) {
  const Control_triple& triple = m.control_triple();
  // A control triple only where T comes from one; a fitted T has none.
  py::dict control;
  control["rule"] = control_triple_rule_name(triple.rule);
  if (triple.rule != Control_triple_rule::none) {
    py::list triple_pairs;
    for (int k = 0; k < 3; ++k) {
      py::dict pair;
      pair["source"] = triple.pairs[k].source;
      pair["target"] = triple.pairs[k].target;
      pair["smooth_a"] = triple.smoothness[k];
      triple_pairs.append(pair);
    }
    control["pairs"] = triple_pairs;
    control["smooth_t"] = triple.product;
  }
  const auto& t = m.transformation();
  const auto at = [&](int i, int j) { return CGAL::to_double(t.cartesian(i, j)); };
  py::dict affine;
  affine["matrix"] = matrix_list(Matrix_2{{{at(0, 0), at(0, 1)}, {at(1, 0), at(1, 1)}}});
  affine["translation"] = py::make_tuple(at(0, 2), at(1, 2));
  py::dict decomposition;
  decomposition["theta_degrees"] = m.decomposition().theta;
  decomposition["stretch"] = matrix_list(m.decomposition().stretch);
  py::list fallback;
  for (const Interpolation_method method : m.options().fallback) fallback.append(method_name(method));
  const Vertex_correspondence& c = m.correspondence();
  py::dict d;
  d["similarity"] = c.similarity;
  d["source_vertices"] = c.source_vertices;
  d["target_vertices"] = c.target_vertices;
  d["pairs"] = correspondence_dict(c)["pairs"];
  d["control_triple"] = control;
  d["affine"] = affine;
  d["decomposition"] = decomposition;
  d["pivot"] = py::make_tuple(m.pivot()[0], m.pivot()[1]);
  d["matrix_blend"] = m.options().blend == Matrix_blend::paper ? "paper" : "shoemake-duff";
  d["collapse"] = m.options().collapse == Collapse_rule::spread ? "spread" : "converge";
  d["method"] = method_name(m.options().method);
  d["correspondence"] = m.correspondence_method() == Correspondence_method::physical ? "physical" : "fuzzy";
  d["positional"] = m.used_positional_correspondence();
  py::object turn = py::none();
  if (const auto& measured = m.outline_turn()) {
    py::dict test;
    test["turned"] = measured->turned;
    test["turn_degrees"] = measured->turn_degrees;
    test["unturned_mean_distance"] = measured->unturned_mean_distance;
    test["turned_mean_distance"] = measured->turned_mean_distance;
    turn = test;
  }
  d["outline_turn"] = turn;
  d["transformation"] = transformation_name(m.options().transformation);
  d["fallback"] = fallback;
  d["intrinsic_closure"] = m.options().intrinsic_closure == Intrinsic_closure::lengths ? "lengths" : "lengths-and-angles";
  return d;
}

// ---- reading ----------------------------------------------------------

/// WKT, or GeoJSON text when it starts with '{' (after white space).
Outline outline_from_text(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  // A UTF-8 byte order mark is the readers' to skip: it is not '{'.
  const bool json = first != std::string::npos && text[first] == '{';
  Outline o;
  {
    py::gil_scoped_release unlocked;
    o.polygon = read_outline<Kernel>(text, json ? Outline_format::geojson : Outline_format::wkt);
  }
  return o;
}

/// Points of an (n, 2) array (a closing point repeating the first is
/// allowed, as in every input); read in place, whatever its strides.
Outline outline_from_array(const py::array_t<double, py::array::forcecast>& array) {
  if (array.ndim() != 2 || array.shape(1) != 2) {
    std::string shape;
    for (py::ssize_t k = 0; k < array.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(array.shape(k));
    throw py::value_error("expected an array of points of shape (n, 2), got shape (" + shape +
                          (array.ndim() == 1 ? ",)" : ")"));
  }
  const auto points = array.unchecked<2>();
  Outline o;
  for (py::ssize_t k = 0; k < points.shape(0); ++k) o.polygon.push_back(Kernel::Point_2(points(k, 0), points(k, 1)));
  return o;
}

Outline outline_from_file(const std::string& path) {
  Outline o;
  py::gil_scoped_release unlocked;
  o.polygon = read_outline_file<Kernel>(path);
  return o;
}

// ---- the morph ----------------------------------------------------------

class Morph {
public:
  Morph(const Outline& source, const Outline& target, const py::kwargs& kwargs)
      : solver_(correspondence_settings(kwargs).solver) {
    const Morph_options options = morph_options(kwargs);
    py::gil_scoped_release unlocked;
    morpher_.emplace(source.polygon, target.polygon, options);
  }

  py::array_t<double> polygon_at(double t) const {
    std::vector<Point> points;
    {
      py::gil_scoped_release unlocked;
      points = points_of(morpher_->polygon_at(t));
    }
    return to_array(std::move(points));
  }

  py::array_t<double> vertices_at(double t, bool extrapolate) const {
    std::vector<Point> points;
    {
      py::gil_scoped_release unlocked;
      points = morpher_->vertices_at(t, extrapolate ? Extrapolation::continued : Extrapolation::none);
    }
    return to_array(std::move(points));
  }

  /// `count` frames at t = k / (count - 1): polygons, or (paired) one
  /// vertex per pair.
  py::list frames(std::size_t count, bool paired) const {
    std::vector<std::vector<Point>> frames;
    {
      py::gil_scoped_release unlocked;
      for (const double t : frame_times(count))
        frames.push_back(paired ? morpher_->vertices_at(t) : points_of(morpher_->polygon_at(t)));
    }
    py::list out;
    for (std::vector<Point>& frame : frames) out.append(to_array(std::move(frame)));
    return out;
  }

  py::dict correspondence() const {
    return correspondence_dict(morpher_->correspondence(),
                               morpher_->correspondence_method() == Correspondence_method::physical, solver_);
  }

  py::dict explain() const { return explanation(*morpher_); }

private:
  std::string solver_;
  std::optional<Morpher> morpher_;  // always set once constructed
};

/// As `fuzzymorph correspond`: the fuzzy search alone, or the one the morph
/// with these options uses (auto, physical).
py::dict correspond(const Outline& source, const Outline& target, const py::kwargs& kwargs) {
  check_keywords(kwargs, correspondence_keywords, "correspond");
  const Correspondence_settings settings = correspondence_settings(kwargs);
  std::string name = "auto";
  if (auto v = given(kwargs, "correspondence")) name = choice("correspondence", *v, {"auto", "fuzzy", "physical"});
  Vertex_correspondence result;
  bool physical = false;
  {
    py::gil_scoped_release unlocked;
    if (name == "fuzzy") {
      result = compute_vertex_correspondence(source.polygon, target.polygon, settings.options);
    } else {
      Morph_options morph;
      morph.correspondence = settings.options;
      morph.correspondence_method =
          name == "physical" ? Correspondence_method::physical : Correspondence_method::automatic;
      const Morpher morpher(source.polygon, target.polygon, morph);
      result = morpher.correspondence();
      physical = morpher.correspondence_method() == Correspondence_method::physical;
    }
  }
  return correspondence_dict(result, physical, settings.solver);
}

const char* defect_name(Outline_defect defect) { return outline_defect_name(defect); }

}  // namespace
}  // namespace fuzzymorph::python

PYBIND11_MODULE(_core, m) {
  using namespace fuzzymorph::python;
  namespace fm = fuzzymorph;
  m.doc() = "fuzzymorph's C++ core; use the fuzzymorph package, which wraps it.";
  m.attr("__version__") = FUZZYMORPH_VERSION;

  // Both subclass ValueError: bad input, as Python's own parsers report it.
  // Their instances get the library's fields as attributes.
  static py::exception<fm::Parse_error> parse_error(m, "ParseError", PyExc_ValueError);
  static py::exception<fm::Invalid_outline_error> invalid_outline_error(m, "InvalidOutlineError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr thrown) {
    // An instance made by calling the class (py::exception's own call
    // would raise at once, with no attributes), then raised.
    const auto make = [](const py::handle& type, const char* message) {
      return py::reinterpret_borrow<py::object>(type)(message);
    };
    const auto raise = [](const py::handle& type, const py::object& instance) {
      PyErr_SetObject(type.ptr(), instance.ptr());
    };
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const fm::Parse_error& e) {
      py::object error = make(parse_error, e.what());
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("reason") = e.reason();
      raise(parse_error, error);
    } catch (const fm::Invalid_outline_error& e) {
      py::object error = make(invalid_outline_error, e.what());
      error.attr("defect") = defect_name(e.defect());
      raise(invalid_outline_error, error);
    } catch (const fm::Invalid_argument_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const fm::Input_too_large_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const fm::Error& e) {
      // What is left: files that cannot be opened or read.
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<Outline>(m, "Outline", "An outline as read, before normalization.")
      .def_static("from_text", &outline_from_text, py::arg("text"), "WKT, or GeoJSON text starting with '{'.")
      .def_static("from_array", &outline_from_array, py::arg("points"), "An (n, 2) array of points.")
      .def_static("from_file", &outline_from_file, py::arg("path"),
                  "A file, its format by extension (.wkt, .geojson, .json, .svg, .svgpath).")
      .def("__len__", [](const Outline& o) { return o.polygon.size(); })
      .def("points", [](const Outline& o) { return to_array(points_of(o.polygon)); },
           "The vertices as read, an (n, 2) array.");

  py::class_<Morph>(m, "Morph", "Polygon_morpher_2 on Epick.")
      .def(py::init<const Outline&, const Outline&, const py::kwargs&>(), py::arg("source"), py::arg("target"))
      .def("polygon_at", &Morph::polygon_at, py::arg("t"))
      .def("vertices_at", &Morph::vertices_at, py::arg("t"), py::arg("extrapolate") = false)
      .def("frames", &Morph::frames, py::arg("count"), py::arg("paired") = false)
      .def_property_readonly("correspondence", &Morph::correspondence)
      .def("explain", &Morph::explain);

  m.def("correspond", &correspond, py::arg("source"), py::arg("target"));
}
