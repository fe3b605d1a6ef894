// fuzzymorph: morph one 2D outline into another (Zhang 1996, "A Fuzzy
// Approach to Digital Image Warping"). This header includes the public API.
#ifndef FUZZYMORPH_FUZZYMORPH_H
#define FUZZYMORPH_FUZZYMORPH_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/version.h>

#include <fuzzymorph/io/read_geojson_multipolygon.h>
#include <fuzzymorph/io/read_geojson_polygon.h>
#include <fuzzymorph/io/read_multipolygon_outline.h>
#include <fuzzymorph/io/read_outline.h>
#include <fuzzymorph/io/read_svg_path_curve.h>
#include <fuzzymorph/io/read_svg_path_multipolygon.h>
#include <fuzzymorph/io/read_svg_path_polygon.h>
#include <fuzzymorph/io/read_wkt_multipolygon.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/io/write_frames.h>
#include <fuzzymorph/io/write_wkt_polygon.h>

#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>
#include <fuzzymorph/polygon/check_multipolygon.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>
#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/correspondence/outlines_coincide.h>
#include <fuzzymorph/correspondence/physical_correspondence.h>
#include <fuzzymorph/correspondence/polygon_similarity.h>
#include <fuzzymorph/correspondence/similarity_graph.h>
#include <fuzzymorph/correspondence/triangle_similarity.h>

#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/affine_transformation.h>
#include <fuzzymorph/interpolation/angle_smoothness.h>
#include <fuzzymorph/interpolation/check_frames.h>
#include <fuzzymorph/interpolation/choose_control_triple.h>
#include <fuzzymorph/interpolation/convex_combination_morph.h>
#include <fuzzymorph/interpolation/fit_affine_transformation.h>
#include <fuzzymorph/interpolation/interpolate_transformation.h>
#include <fuzzymorph/interpolation/intrinsic_in_between.h>
#include <fuzzymorph/interpolation/linear_in_between.h>
#include <fuzzymorph/interpolation/morph_interpolator.h>
#include <fuzzymorph/interpolation/option_names.h>
#include <fuzzymorph/interpolation/polar_decomposition.h>
#include <fuzzymorph/interpolation/rigid_interpolation.h>
#include <fuzzymorph/curve/Curve_morpher_2.h>
#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/curve/choose_key_points.h>
#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/triangulation/compatible_triangulation.h>
#include <fuzzymorph/quality/hausdorff_distance.h>

#include <fuzzymorph/quality/morph_quality.h>

#endif  // FUZZYMORPH_FUZZYMORPH_H
