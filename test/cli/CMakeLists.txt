# Tests of the fuzzymorph command: output format, exit codes, error messages.
set(data "${PROJECT_SOURCE_DIR}/test/data")
set(E "${data}/glyph_sans_E.wkt")
set(F "${data}/glyph_sans_F.wkt")

function(cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXIT;STDOUT;STDERR;FORBID_STDOUT;STDIN;FILE;FILE_CONTENT" "ARGS")
  set(defines "-DEXPECT_EXIT=${arg_EXIT}")
  if(DEFINED arg_STDOUT)
    list(APPEND defines "-DEXPECT_STDOUT=${arg_STDOUT}")
  endif()
  if(DEFINED arg_STDERR)
    list(APPEND defines "-DEXPECT_STDERR=${arg_STDERR}")
  endif()
  if(DEFINED arg_FORBID_STDOUT)
    list(APPEND defines "-DFORBID_STDOUT=${arg_FORBID_STDOUT}")
  endif()
  if(DEFINED arg_STDIN)
    list(APPEND defines "-DSTDIN_FILE=${arg_STDIN}")
  endif()
  if(DEFINED arg_FILE)
    list(APPEND defines "-DEXPECT_FILE=${arg_FILE}")
  endif()
  if(DEFINED arg_FILE_CONTENT)
    list(APPEND defines "-DEXPECT_FILE_CONTENT=${arg_FILE_CONTENT}")
  endif()
  # The command travels as one argument with @@ between its words.
  list(JOIN arg_ARGS "@@" words)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:fuzzymorph_cli>@@${words}" ${defines}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake")
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# The JSON contract, with the E to F pairs checked in the unit tests.
set(e_to_f_pairs [=[\[\[0,9\],\[1,0\],\[2,1\],\[3,2\],\[4,2\],\[5,3\],\[6,4\],\[7,5\],\[8,6\],\[9,7\],\[10,8\],\[11,9\]\]]=])
cli_test(correspond_json EXIT 0 ARGS correspond ${E} ${F} --correspondence fuzzy
  STDOUT "^{\"correspondence\":\"fuzzy\",\"cost\":[0-9.e-]+,\"pairs\":${e_to_f_pairs},\"similarity\":0\\.937[0-9]*,\"solver\":\"dc\",\"source_vertices\":12,\"start\":\\[0,9\\],\"target_vertices\":10}\n$")
# By default correspond prints the correspondence morph uses (here the physical
# one); morph --explain lists the same pairs.
set(e_to_f_physical_pairs [=[\[\[0,0\],\[1,1\],\[2,1\],\[3,2\],\[4,2\],\[5,3\],\[6,4\],\[7,5\],\[8,6\],\[9,7\],\[10,8\],\[11,9\]\]]=])
cli_test(correspond_default_is_what_morph_uses EXIT 0 ARGS correspond ${E} ${F}
  STDOUT "^{\"correspondence\":\"physical\",\"cost\":[0-9.e-]+,\"pairs\":${e_to_f_physical_pairs},\"similarity\":0\\.897[0-9]*,\"source_vertices\":12,")
foreach(case IN ITEMS "glyph_sans_E|glyph_sans_F|" "icon_cow|icon_deer|" "glyph_sans_L|glyph_sans_T|--hint@0:0"
                      "state_colorado|state_wyoming|" "glyph_sans_E|glyph_sans_F|--correspondence@physical")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 a)
  list(GET case 1 b)
  list(GET case 2 extra)
  string(REPLACE "@" ";" extra "${extra}")
  string(REGEX REPLACE "[^a-z0-9]+" "_" variant "${a}_${b}_${extra}")
  add_test(NAME cli.correspond_matches_morph_${variant}
    COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:fuzzymorph_cli>" "-DSOURCE=${data}/${a}.wkt"
            "-DTARGET=${data}/${b}.wkt" "-DOPTIONS=${extra}" -P "${CMAKE_CURRENT_SOURCE_DIR}/same_correspondence.cmake")
  set_tests_properties(cli.correspond_matches_morph_${variant} PROPERTIES LABELS cli)
endforeach()
# The frames of cow to deer (most of them mended by the convex-combination
# fallback) computed on 4 threads are those of 1.
add_test(NAME cli.morph_frames_in_parallel_are_the_same
  COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:fuzzymorph_cli>" "-DSOURCE=${data}/icon_cow.wkt"
          "-DTARGET=${data}/icon_deer.wkt" -P "${CMAKE_CURRENT_SOURCE_DIR}/same_frames_in_parallel.cmake")
set_tests_properties(cli.morph_frames_in_parallel_are_the_same PROPERTIES LABELS cli)
cli_test(morph_jobs_zero EXIT 2 ARGS morph ${E} ${F} --jobs 0 STDERR "--jobs")
cli_test(morph_explain_lists_the_pairs EXIT 0 ARGS morph ${E} ${F} --explain
  STDOUT "\"pairs\": \\[\n *\\[\n *0,\n *0\n *\\],\n *\\[\n *1,\n *1\n *\\],.*\"similarity\"")
cli_test(morph_explain_has_no_placeholder_control_pairs EXIT 0 ARGS morph ${E} ${F} --explain
  STDOUT "\"control_triple\": {\n *\"rule\": \"none \\(T fitted to all pairs\\)\"\n *}")
cli_test(correspond_dijkstra EXIT 0 ARGS correspond ${E} ${F} --solver dijkstra --correspondence fuzzy
  STDOUT "\"pairs\":${e_to_f_pairs}.*\"solver\":\"dijkstra\"")
cli_test(correspond_multires EXIT 0 ARGS correspond ${E} ${F} --solver multires --correspondence fuzzy
  STDOUT "\"pairs\":${e_to_f_pairs}.*\"solver\":\"multires\"")
cli_test(correspond_dp EXIT 0 ARGS correspond ${E} ${F} --solver dp --correspondence fuzzy
  STDOUT "\"pairs\":${e_to_f_pairs}.*\"solver\":\"dp\"")
cli_test(correspond_hint EXIT 0 ARGS correspond ${E} ${F} --hint 0:0 --correspondence fuzzy
  STDOUT "\"pairs\":\\[\\[0,0\\],\\[1,0\\],.*\"start\":\\[0,0\\]")
cli_test(correspond_swapped_roles EXIT 0 ARGS correspond ${F} ${E} --correspondence fuzzy
  STDOUT "\"pairs\":\\[\\[9,0\\],\\[0,1\\],\\[1,2\\],\\[2,3\\],\\[2,4\\],.*\"source_vertices\":10,.*\"target_vertices\":12")
cli_test(correspond_weights EXIT 0 ARGS correspond ${E} ${F} --weights 0.25,0.75 --correspondence fuzzy
  STDOUT "\"similarity\":0\\.9")
cli_test(help EXIT 0 ARGS --help STDOUT "correspond.*Exit codes")
cli_test(correspond_help EXIT 0 ARGS correspond --help STDOUT "--hint.*--solver.*--weights")
cli_test(version EXIT 0 ARGS --version STDOUT "^fuzzymorph ${PROJECT_VERSION}\n$")

# Usage errors: exit 2, one line naming the problem.
cli_test(no_subcommand EXIT 2 ARGS STDERR "subcommand")
cli_test(unknown_option EXIT 2 ARGS correspond ${E} ${F} --frobnicate
  STDERR "^fuzzymorph: unknown option or extra argument: --frobnicate\n\\(run 'fuzzymorph correspond --help' for usage\\)")
cli_test(unknown_subcommand EXIT 2 ARGS transmogrify STDERR "unknown subcommand 'transmogrify'")
cli_test(missing_argument EXIT 2 ARGS correspond ${E} STDERR "^fuzzymorph: the argument DST is missing\n")
cli_test(bad_solver EXIT 2 ARGS correspond ${E} ${F} --solver astar
  STDERR "^fuzzymorph: --solver: expected one of dc, dp, dijkstra, multires, got 'astar'\n")
cli_test(malformed_hint EXIT 2 ARGS correspond ${E} ${F} --hint 3-4 STDERR "--hint: expected I:J")
cli_test(negative_hint EXIT 2 ARGS correspond ${E} ${F} --hint -1:2 STDERR "--hint: expected I:J")
cli_test(hint_out_of_range EXIT 2 ARGS correspond ${E} ${F} --hint 0:10
  STDERR "target vertex 10 is out of range")
cli_test(bad_weights EXIT 2 ARGS correspond ${E} ${F} --weights 0.7,0.7 STDERR "sum to 1")
cli_test(malformed_weights EXIT 2 ARGS correspond ${E} ${F} --weights half STDERR "expected W1,W2")

# Input errors: exit 3, one line naming the file and the problem.
cli_test(missing_file EXIT 3 ARGS correspond ${data}/no_such_file.wkt ${F}
  STDERR "no_such_file\\.wkt: cannot open")
cli_test(directory EXIT 3 ARGS correspond ${data} ${F} STDERR "is a directory")
foreach(case IN ITEMS
    "truncated|line 1, column 39: expected ',' or '\\)' after a ring \\(reached the end"
    "not_wkt|expected POLYGON or MULTIPOLYGON"
    "nan|line 1, column 25: expected a number"
    "huge_number|range of a double"
    "two_vertices|2 distinct vertices"
    "collinear|zero area"
    "bow_tie|edge 0-1 and edge 2-3 intersect at \\(1, 1\\)"
    "empty|empty input")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 file)
  list(GET case 1 message)
  cli_test(bad_input_${file} EXIT 3 ARGS correspond ${E} ${data}/bad/${file}.wkt
    STDERR "^fuzzymorph: [^\n]*bad/${file}\\.wkt: [^\n]*${message}" FORBID_STDOUT ".")
endforeach()

# fuzzymorph morph: frames as WKT lines, exact endpoints, the explanation.
set(e_wkt [=[POLYGON \(\(201 0, 1163 0, 1163 170, 403 170, 403 711, 1114 711, 1114 881, 403 881, 403 1323, 1145 1323, 1145 1493, 201 1493, 201 0\)\)]=])
set(f_wkt_from_9 [=[POLYGON \(\(201 1493, 201 0, 403 0, 403 713, 995 713, 995 883, 403 883, 403 1323, 1059 1323, 1059 1493, 201 1493\)\)]=])
cli_test(morph_frames EXIT 0 ARGS morph ${E} ${F} --frames 3 --paper
  STDOUT "^${e_wkt}\nPOLYGON \\(\\([^\n]+\\)\\)\n${f_wkt_from_9}\n$")
cli_test(morph_single_t EXIT 0 ARGS morph ${E} ${F} --t 0.5 STDOUT "^POLYGON \\(\\([^\n]+\\)\\)\n$")
cli_test(morph_t_zero_is_the_source EXIT 0 ARGS morph ${E} ${F} --t 0 STDOUT "^${e_wkt}\n$")
cli_test(morph_paper_options EXIT 0 ARGS morph ${E} ${F} --frames 4 --paper --matrix-blend paper --pivot origin
  --collapse spread --area-units input --hint 0:0 --solver dijkstra
  STDOUT "^POLYGON [^\n]+\nPOLYGON [^\n]+\nPOLYGON [^\n]+\nPOLYGON [^\n]+\n$")
cli_test(morph_explain EXIT 0 ARGS morph ${E} ${F} --explain --paper
  STDOUT "\"collapse\": \"converge\".*\"control_triple\".*\"rule\": \"smoothness\".*\"smooth_t\".*\"correspondence\": \"fuzzy\".*\"decomposition\".*\"theta_degrees\".*\"fallback\": \\[\\].*\"similarity\".*\"transformation\": \"triple\"")
cli_test(morph_explain_default EXIT 0 ARGS morph ${E} ${F} --explain
  STDOUT "\"collapse\": \"spread\".*\"rule\": \"none \\(T fitted to all pairs\\)\".*\"correspondence\": \"physical\".*\"fallback\": \\[[ \n]*\"convex-combination\"[ \n]*\\].*\"transformation\": \"affine\"")
cli_test(morph_explain_paper_with_a_change EXIT 0 ARGS morph ${E} ${F} --explain --paper --method fuzzy-intrinsic --no-fallback
  STDOUT "\"correspondence\": \"fuzzy\".*\"method\": \"fuzzy-intrinsic\".*\"transformation\": \"triple\"")
cli_test(morph_help EXIT 0 ARGS morph --help STDOUT "--frames.*--matrix-blend.*--explain")
cli_test(morph_needs_frames_or_t EXIT 2 ARGS morph ${E} ${F} STDERR "exactly one of --frames N and --t T")
cli_test(morph_frames_and_t EXIT 2 ARGS morph ${E} ${F} --frames 3 --t 0.5
  STDERR "--frames and --t exclude each other: give one of them")
cli_test(morph_one_frame EXIT 2 ARGS morph ${E} ${F} --frames 1 STDERR "--frames: expected a whole number from 2 to 100000, got '1'")
cli_test(morph_t_out_of_range EXIT 2 ARGS morph ${E} ${F} --t 1.5 STDERR "--t: expected a number in \\[0, 1\\]")
cli_test(morph_t_not_a_number EXIT 2 ARGS morph ${E} ${F} --t half STDERR "^fuzzymorph: --t: expected a number, got 'half'\n")
cli_test(morph_bad_blend EXIT 2 ARGS morph ${E} ${F} --frames 3 --matrix-blend linear STDERR "linear")
cli_test(morph_bad_input EXIT 3 ARGS morph ${E} ${data}/bad/bow_tie.wkt --frames 3
  STDERR "bad/bow_tie\\.wkt: the ring is not simple" FORBID_STDOUT ".")

# In-between methods, frame validity, the quality benchmark.
set(quality "${data}/quality")
set(triangle "${data}/prim_triangle.wkt")
set(turned "${quality}/triangle_turned.wkt")
cli_test(morph_method_linear EXIT 0 ARGS morph ${E} ${F} --t 0.5 --method linear STDOUT "^POLYGON \\(\\([^\n]*\\)\\)\n$")
cli_test(morph_method_intrinsic EXIT 0 ARGS morph ${E} ${F} --frames 3 --method intrinsic
  STDOUT "^POLYGON[^\n]*\nPOLYGON[^\n]*\nPOLYGON[^\n]*\n$")
cli_test(morph_correspondence_physical EXIT 0 ARGS morph ${E} ${F} --explain --correspondence physical --method linear
  STDOUT "\"correspondence\": \"physical\".*\"method\": \"linear\"")
cli_test(morph_method_rigid EXIT 0 ARGS morph ${E} ${F} --frames 3 --method rigid
  STDOUT "^POLYGON[^\n]*\nPOLYGON[^\n]*\nPOLYGON[^\n]*\n$")
cli_test(morph_method_rigid_explains_its_triangulation EXIT 0 ARGS morph ${E} ${F} --explain --method rigid
  STDOUT "\"method\": \"rigid\".*\"triangulation\": {[^}]*\"mean_smallest_angle_degrees\": [0-9.e+-]+,[^}]*\"smallest_angle_degrees\": [0-9.e+-]+,[^}]*\"steiner_points\": [0-9]+,[^}]*\"triangles\": [1-9][0-9]*")
cli_test(morph_method_rigid_needs_spread EXIT 2 ARGS morph ${E} ${F} --t 0.5 --method rigid --collapse converge
  STDERR "rigid method needs the spread collapse")
set(italy_coarse "${data}/country_italy_110m.wkt")
set(italy_fine "${data}/country_italy_10m.wkt")
cli_test(morph_position_auto_pairs_two_scales_by_position EXIT 0 ARGS morph ${italy_coarse} ${italy_fine} --explain
  STDOUT "\"theta_degrees\": -?([01]\\.[0-9]*|[0-9.]+e-[0-9]+|0)\n.*\"positional\": true")
cli_test(morph_position_never_pairs_by_shape EXIT 0 ARGS morph ${italy_coarse} ${italy_fine} --explain --position never
  STDOUT "\"positional\": false")
cli_test(morph_position_auto_pairs_upright_shapes_by_position EXIT 0 ARGS morph ${E} ${F} --explain
  STDOUT "\"positional\": true")
cli_test(morph_position_never_keeps_shape_pairing EXIT 0 ARGS morph ${E} ${F} --explain --position never
  STDOUT "\"positional\": false")
# The L turned by 165 degrees lies nearer the T than the L does: seen as turned, paired by shape.
cli_test(morph_position_auto_explains_its_turn_test EXIT 0 ARGS morph ${data}/glyph_sans_L.wkt ${data}/glyph_sans_T.wkt --explain
  STDOUT "\"outline_turn\": {[^}]*\"turn_degrees\": 165\.0,[^}]*\"turned\": true,[^}]*}.*\"positional\": false")
cli_test(morph_position_never_makes_no_turn_test EXIT 0 ARGS morph ${E} ${F} --explain --position never
  STDOUT "\"outline_turn\": null")
cli_test(morph_bad_position EXIT 2 ARGS morph ${E} ${F} --t 0.5 --position sometimes STDERR "sometimes")
cli_test(morph_method_convex_combination EXIT 0 ARGS morph ${E} ${F} --frames 5 --method convex-combination --strict
  STDOUT "^POLYGON[^\n]*\nPOLYGON[^\n]*\nPOLYGON[^\n]*\nPOLYGON[^\n]*\nPOLYGON[^\n]*\n$")
cli_test(morph_bad_method EXIT 2 ARGS morph ${E} ${F} --t 0.5 --method spline STDERR "spline")
cli_test(morph_intrinsic_closure_default EXIT 0 ARGS morph ${E} ${F} --explain
  STDOUT "\"intrinsic_closure\": \"lengths-and-angles\"")
cli_test(morph_intrinsic_closure_paper EXIT 0 ARGS morph ${E} ${F} --explain --paper
  STDOUT "\"intrinsic_closure\": \"lengths\"")
cli_test(morph_intrinsic_closure_given EXIT 0 ARGS morph ${E} ${F} --explain --paper --intrinsic-closure lengths-and-angles
  STDOUT "\"intrinsic_closure\": \"lengths-and-angles\"")
cli_test(morph_intrinsic_closure_frames EXIT 0 ARGS morph ${E} ${F} --frames 3 --method intrinsic --intrinsic-closure lengths
  STDOUT "^POLYGON[^\n]*\nPOLYGON[^\n]*\nPOLYGON[^\n]*\n$")
cli_test(morph_bad_intrinsic_closure EXIT 2 ARGS morph ${E} ${F} --t 0.5 --intrinsic-closure angles STDERR "angles")
cli_test(morph_bad_correspondence EXIT 2 ARGS morph ${E} ${F} --t 0.5 --correspondence elastic STDERR "elastic")
cli_test(morph_invalid_frames_are_reported EXIT 0 ARGS morph ${triangle} ${turned} --hint 0:0 --paper --method linear --frames 3
  STDOUT "^POLYGON" STDERR "warning: 1 of 3 frames are not valid outlines; the first at t = 0.5: the ring has 1 distinct vertices.*--strict makes this an error")
cli_test(morph_strict_fails_on_an_invalid_frame EXIT 5 ARGS morph ${triangle} ${turned} --hint 0:0 --paper --method linear --frames 3
  --strict STDERR "1 of 3 frames are not valid outlines.*\\(--strict\\)" FORBID_STDOUT ".")
cli_test(morph_strict_passes_valid_frames EXIT 0 ARGS morph ${triangle} ${turned} --hint 0:0 --frames 3 --strict
  STDOUT "^POLYGON[^\n]*\nPOLYGON[^\n]*\nPOLYGON[^\n]*\n$")
set(bench_out "${CMAKE_CURRENT_BINARY_DIR}/bench_quality")
cli_test(bench_quality_report EXIT 0 ARGS bench-quality ${quality}/pairs.tsv --frames 5 --out ${bench_out}
  STDOUT "### Summary over 3 pairs, 5 frames each.*\\| default \\| 3 \\|.*\\| physical/intrinsic \\| 3 \\|.*half_turn \\| default \\| 0 of 5 \\|.*half_turn \\| fuzzy/linear \\| 1 of 5 \\| 1 \\| 0 \\| 1 \\|.*1 large pairs skipped"
  FILE ${bench_out}/quality.csv FILE_CONTENT "^pair_id,method,status,frames.*\n\"half_turn\",\"fuzzy/linear\",ok,5,3,1,")
# detour: the half turn's linear frames pass through a point, 100 from every
# vertex of both triangles, which are 50 apart: (100 + 100) / 50 = 4. The CSV
# has it as its last column.
cli_test(bench_quality_detour EXIT 0 ARGS bench-quality ${quality}/pairs.tsv --frames 5 --only half_turn --out ${bench_out}_detour
  STDOUT "\\| median detour \\|.*\\| half_turn \\| fuzzy/linear \\| 1 of 5 \\|[^\n]*\\| (4|3\\.9999[0-9]*) \\| [0-9.e+-]+ \\|\n"
  FILE ${bench_out}_detour/quality.csv
  FILE_CONTENT "^pair_id,[^\n]*,turn_degrees,seconds,error,detour\n(\"half_turn\",[^\n]*,ok,[^\n]*,,[0-9][0-9.e+-]*\n)+$")
cli_test(bench_quality_html EXIT 0 ARGS bench-quality ${quality}/pairs.tsv --frames 3 --only half_turn --out ${bench_out}_html
  STDOUT "Summary over 1 pairs" FILE ${bench_out}_html/quality.html FILE_CONTENT "<h2>half_turn</h2>.*<polygon class=\"invalid\"")
cli_test(bench_quality_all_runs_large_pairs EXIT 0 ARGS bench-quality ${quality}/pairs.tsv --frames 3 --all
  STDOUT "Summary over 4 pairs.*\\| big \\| default \\|")
cli_test(bench_quality_peer EXIT 0 ARGS bench-quality ${quality}/pairs.tsv --frames 3 --only e_to_f --peer ${quality}/stub_peer.json
  STDOUT "\\| stub \\| 0 \\|.*\\| e_to_f \\| stub \\| failed: stub failure")
cli_test(bench_quality_bad_peer EXIT 3 ARGS bench-quality ${quality}/pairs.tsv --peer ${data}/SOURCES.md STDERR "SOURCES\\.md: not JSON")
cli_test(bench_quality_unknown_pair EXIT 2 ARGS bench-quality ${quality}/pairs.tsv --only nope STDERR "--only: no pair 'nope'")
cli_test(bench_quality_missing_pairs EXIT 3 ARGS bench-quality ${quality}/none.tsv STDERR "none\\.tsv: cannot open")
cli_test(bench_quality_too_few_frames EXIT 2 ARGS bench-quality ${quality}/pairs.tsv --frames 2
  STDERR "--frames: expected a whole number from 3 to 1000, got '2'")

# Formats in: the same E and F in WKT, GeoJSON and SVG give the same correspondence.
set(io "${data}/io")
cli_test(correspond_geojson_and_svg_inputs EXIT 0 ARGS correspond ${io}/glyph_sans_E_feature.geojson --correspondence fuzzy
  ${io}/glyph_sans_EF_collection.geojson --target-feature 1 STDOUT "\"pairs\":${e_to_f_pairs}")
cli_test(correspond_svgpath_input EXIT 0 ARGS correspond ${io}/glyph_sans_E.svgpath ${F} --correspondence fuzzy
  STDOUT "\"pairs\":${e_to_f_pairs}")
cli_test(correspond_svg_document_input EXIT 0 ARGS correspond ${io}/glyph_sans_E.svg ${F} --correspondence fuzzy
  STDOUT "\"pairs\":${e_to_f_pairs}")
cli_test(correspond_stdin EXIT 0 ARGS correspond - ${F} --input-format wkt --correspondence fuzzy STDIN ${E}
  STDOUT "\"pairs\":${e_to_f_pairs}")
cli_test(stdin_needs_a_format EXIT 2 ARGS correspond - ${F} STDIN ${E} STDERR "reading standard input needs --input-format")
cli_test(stdin_only_once EXIT 2 ARGS morph - - --input-format wkt --frames 2 STDIN ${E} STDERR "only one of SRC and DST")
cli_test(unknown_extension EXIT 2 ARGS correspond ${data}/SOURCES.md ${F} STDERR "SOURCES\\.md: cannot tell the format")
cli_test(feature_out_of_range EXIT 2 ARGS correspond ${E} ${io}/glyph_sans_EF_collection.geojson --feature 5
  STDERR "feature index 5 is out of range")
cli_test(geojson_collection_needs_a_feature EXIT 2 ARGS correspond ${E} ${io}/glyph_sans_EF_collection.geojson
  STDERR "pass a feature index")
cli_test(correspond_takes_polygons_only EXIT 3 ARGS correspond ${E} ${io}/bad_curve.svg
  STDERR "bad_curve\\.svg: the outline has curves; this command takes polygons")
cli_test(bad_geojson_syntax EXIT 3 ARGS correspond ${E} ${data}/bad/truncated.geojson
  STDERR "truncated\\.geojson: line 1, column [0-9]+: expected valid JSON")

# Formats out.
cli_test(morph_geojson EXIT 0 ARGS morph ${E} ${F} --frames 3 --format geojson
  STDOUT "^{\"features\":\\[{\"geometry\":{\"coordinates\":\\[\\[\\[201\\.0,0\\.0\\],.*\"t\":0\\.5.*\"type\":\"FeatureCollection\"}\n$")
cli_test(morph_svg_filmstrip EXIT 0 ARGS morph ${E} ${F} --frames 4 --format svg --lines
  STDOUT "^<svg .*class=\"correspondence\".*<g class=\"frame\">.*<g class=\"frame\">.*<g class=\"frame\">.*<g class=\"frame\">.*</svg>\n$")
cli_test(morph_svg_animation EXIT 0 ARGS morph ${E} ${F} --frames 5 --format svg-anim
  STDOUT "^<svg .*<animate attributeName=\"d\" dur=\"8s\" repeatCount=\"indefinite\" values=\"M[^\"]+\"/>.*</svg>\n$")
cli_test(morph_svg_animation_needs_frames EXIT 2 ARGS morph ${E} ${F} --t 0.5 --format svg-anim
  STDERR "an animation needs --frames")
cli_test(morph_output_file EXIT 0 ARGS morph ${E} ${F} --frames 2 --paper -o ${CMAKE_CURRENT_BINARY_DIR}/two_frames.wkt
  FORBID_STDOUT "." FILE ${CMAKE_CURRENT_BINARY_DIR}/two_frames.wkt FILE_CONTENT "^${e_wkt}\n${f_wkt_from_9}\n$")
cli_test(morph_unwritable_output EXIT 4 ARGS morph ${E} ${F} --frames 2 -o /proc/no/such/dir/x.wkt
  STDERR "cannot write '/proc/no/such/dir/x\\.wkt'")

# demo and batch.
cli_test(demo EXIT 0 ARGS demo --out ${CMAKE_CURRENT_BINARY_DIR}/demo
  STDOUT "wrote [^\n]*/demo/index\\.html \\(9 morphs\\)\n  e-to-f: 12 to 10 vertices"
  FILE ${CMAKE_CURRENT_BINARY_DIR}/demo/e-to-f/frames.wkt FILE_CONTENT "^${e_wkt}\n")
cli_test(demo_unwritable EXIT 4 ARGS demo --out /proc/no/such/dir STDERR "cannot create '/proc/no/such/dir'")
cli_test(batch_ok EXIT 0 ARGS batch ${data}/batch/ok.tsv --out ${CMAKE_CURRENT_BINARY_DIR}/batch_ok --jobs 2 --max-vertices 100
  STDOUT "\\| e_to_f \\| ok \\| 12 to 10 \\| 0\\.8973.*\\| cow_to_deer \\| skipped \\|.*2 ok, 0 failed, 1 skipped"
  FILE ${CMAKE_CURRENT_BINARY_DIR}/batch_ok/e_to_f.wkt FILE_CONTENT "^${e_wkt}\n")
cli_test(batch_errors_do_not_stop_the_rest EXIT 3 ARGS batch ${data}/batch/mixed.tsv --out ${CMAKE_CURRENT_BINARY_DIR}/batch_mixed
  STDOUT "\\| missing \\| failed \\|[^\n]*cannot open.*\\| bow_tie \\| failed \\|[^\n]*not simple.*\\| f_to_e \\| ok \\|.*1 ok, 2 failed, 0 skipped"
  STDERR "2 of 3 pairs failed")
# A file name longer than the system allows (a fuzz finding was the harness's,
# test/fuzz/regressions): the pair fails with the reason, the batch goes on.
cli_test(batch_file_name_too_long EXIT 3 ARGS batch ${data}/batch/file_name_too_long.tsv
  --out ${CMAKE_CURRENT_BINARY_DIR}/batch_long_name
  STDOUT "\\| long_name \\| failed \\|[^\n]*x\\.wkt: cannot open.*0 ok, 1 failed"
  STDERR "1 of 1 pairs failed")
cli_test(batch_bad_header EXIT 3 ARGS batch ${data}/batch/bad_header.tsv --out ${CMAKE_CURRENT_BINARY_DIR}/batch_bad
  STDERR "line 1: expected the columns pair_id, source_file and target_file")
cli_test(batch_zero_jobs EXIT 2 ARGS batch ${data}/batch/ok.tsv --out ${CMAKE_CURRENT_BINARY_DIR}/batch_zero --jobs 0
  STDERR "--jobs: expected a whole number from 1 to 1024, got '0'")
cli_test(batch_missing_file EXIT 3 ARGS batch ${data}/batch/none.tsv --out ${CMAKE_CURRENT_BINARY_DIR}/batch_none
  STDERR "none\\.tsv: cannot open for reading")
cli_test(batch_help EXIT 0 ARGS batch --help STDOUT "--jobs.*--max-vertices")
cli_test(demo_help EXIT 0 ARGS demo --help STDOUT "--out")

# What happens to the user's files (doc/robustness.md, "What happens to your files").
set(out "${CMAKE_CURRENT_BINARY_DIR}/files")
set(italy_110m "${data}/country_italy_110m.wkt")
set(italy_10m "${PROJECT_SOURCE_DIR}/demo/data/country_italy_10m.wkt")
cli_test(batch_refuses_an_id_that_leaves_the_folder EXIT 3
  ARGS batch ${data}/batch/escaping_id.tsv --out ${out}/escaping/inside
  STDERR "escaping_id\\.tsv: line 2: pair_id '\\.\\./escaped' contains '/' \\(a pair_id must be a plain file name\\)")
cli_test(batch_refuses_an_absolute_id_before_writing_anything EXIT 3
  ARGS batch ${data}/batch/absolute_id.tsv --out ${out}/absolute
  STDERR "line 3: pair_id '/tmp/fuzzymorph_absolute_id' contains '/'")
cli_test(batch_refuses_duplicate_ids EXIT 3 ARGS batch ${data}/batch/duplicate_ids.tsv --out ${out}/duplicates
  STDERR "1 pair_id used more than once: 'e_to_f' \\(lines 2, 4\\); each pair_id names one output file")
cli_test(batch_reads_a_byte_order_mark EXIT 0 ARGS batch ${data}/batch/byte_order_mark.tsv --out ${out}/bom
  STDOUT "\\| e_to_f \\| ok \\|" FILE ${out}/bom/e_to_f.wkt FILE_CONTENT "^${e_wkt}\n")
cli_test(batch_names_utf16 EXIT 3 ARGS batch ${data}/batch/utf16.tsv --out ${out}/utf16
  STDERR "utf16\\.tsv: the input is UTF-16 \\(little-endian, with a byte order mark\\); save it as UTF-8")
# Z to S has invalid frames under the default method (2 of 11 at the time of
# writing); the row and the summary say so, --strict fails the pair alone.
# Without the fallback (whose last method cannot fold) Z into S has invalid frames.
cli_test(batch_reports_invalid_frames EXIT 0 ARGS batch ${data}/batch/invalid_frames.tsv --out ${out}/invalid --no-fallback
  STDOUT "\\| z_to_s \\| ok \\| 10 to 158 \\| [0-9.]+ \\| [1-9][0-9]* \\| [0-9.]+ \\| [1-9][0-9]* of 11 frames are not valid outlines; the first at t = [^\n]*\n\\| e_to_f \\| ok \\| 12 to 10 \\| [0-9.]+ \\| 0 \\|.*2 ok, 0 failed, 0 skipped, 1 with invalid frames"
  STDERR "warning: 1 of 2 pairs have frames that are not valid outlines")
cli_test(batch_strict_fails_the_pair_with_invalid_frames EXIT 5
  ARGS batch ${data}/batch/invalid_frames.tsv --out ${out}/strict --strict --no-fallback
  STDOUT "\\| z_to_s \\| failed \\|[^\n]*\\(--strict: not written\\).*\\| e_to_f \\| ok \\|.*1 ok, 1 failed"
  STDERR "1 of 2 pairs have frames that are not valid outlines and were not written \\(--strict\\)"
  FILE ${out}/strict/e_to_f.wkt FILE_CONTENT "^${e_wkt}\n")
cli_test(morph_output_error_gives_the_reason EXIT 4 ARGS morph ${E} ${F} --frames 2 -o ${out}/no/such/folder/x.wkt
  STDERR "cannot write '[^']*/no/such/folder/x\\.wkt': No such file or directory \\(nothing was changed\\)")
cli_test(morph_full_device EXIT 4 ARGS morph ${E} ${F} --frames 2 -o /dev/full
  STDERR "cannot write '/dev/full': No space left on device")
foreach(signal IN ITEMS INT TERM)
  add_test(NAME cli.batch_interrupted_by_sig${signal}_leaves_no_partial_file
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/interrupted_write.sh" "$<TARGET_FILE:fuzzymorph_cli>" "${data}"
            "${out}/interrupted_${signal}" ${signal})
  set_tests_properties(cli.batch_interrupted_by_sig${signal}_leaves_no_partial_file PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
add_test(NAME cli.failed_writes_keep_the_files
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/output_safety.sh" "$<TARGET_FILE:fuzzymorph_cli>" "${data}" "${out}/safety")
set_tests_properties(cli.failed_writes_keep_the_files PROPERTIES LABELS cli TIMEOUT 300)

# Limits: counts in their range, bounded output, bounded input.
cli_test(morph_negative_frames EXIT 2 ARGS morph ${E} ${F} --frames -1
  STDERR "--frames: expected a whole number from 2 to 100000, got '-1'")
cli_test(morph_frames_beyond_2_to_the_64 EXIT 2 ARGS morph ${E} ${F} --frames 18446744073709551616
  STDERR "--frames: expected a whole number from 2 to 100000, got '18446744073709551616'")
cli_test(morph_output_budget EXIT 2 ARGS morph ${italy_110m} ${italy_10m} --frames 100000
  STDERR "--frames 100000: 100000 frames of [0-9]+ vertices are [0-9.e+]+ vertices, more than one command writes \\(5e\\+07\\)"
  FORBID_STDOUT ".")
cli_test(batch_negative_frames EXIT 2 ARGS batch ${data}/batch/ok.tsv --out ${out}/negative --frames -1
  STDERR "--frames: expected a whole number from 2 to 100000, got '-1'")
cli_test(negative_feature EXIT 2 ARGS correspond ${io}/glyph_sans_EF_collection.geojson ${F} --feature -1
  STDERR "--feature: expected a whole number from 0 to 1000000000, got '-1'")
cli_test(feature_option_on_wkt EXIT 2 ARGS correspond ${E} ${F} --source-feature 0
  STDERR "--source-feature selects a feature of a GeoJSON FeatureCollection, and SRC is not GeoJSON; leave it out")
cli_test(feature_option_on_neither EXIT 2 ARGS morph ${E} ${F} --t 0.5 --feature 1
  STDERR "neither SRC nor DST is GeoJSON")
# An empty argument (or one with ';') cannot travel through run_cli.cmake's
# list: these run directly.
add_test(NAME cli.empty_hint COMMAND fuzzymorph_cli morph ${E} ${F} --t 0.5 --hint "")
set_tests_properties(cli.empty_hint PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "--hint: expected I:J with two vertex indices \\(0-based\\), got ''")
cli_test(tolerance_on_polygons EXIT 2 ARGS morph ${E} ${F} --t 0.5 --tolerance -1
  STDERR "--tolerance sets how closely curves are flattened, and SRC and DST have no curves")
cli_test(pairing_on_polygons EXIT 2 ARGS morph ${E} ${F} --t 0.5 --pairing nearest
  STDERR "--pairing pairs the points of curved outlines, and SRC and DST are polygons")
add_test(NAME cli.keys_without_pairs COMMAND fuzzymorph_cli morph ${E} ${F} --t 0.5 "--keys=; ;")
set_tests_properties(cli.keys_without_pairs PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "--keys: no key pairs in '; ;'")
cli_test(endless_input_is_cut_at_the_limit EXIT 3 ARGS morph /dev/zero ${F} --t 0.5 --input-format wkt --max-input-size 1M
  STDERR "/dev/zero: '/dev/zero' has more than 1 MiB, the input size limit; --max-input-size raises it" FORBID_STDOUT ".")
cli_test(endless_input_default_limit EXIT 3 ARGS correspond /dev/zero ${F} --input-format wkt
  STDERR "has more than 256 MiB, the input size limit")
cli_test(large_file_refused_before_reading EXIT 3 ARGS correspond ${E} ${F} --max-input-size 100
  STDERR "glyph_sans_E\\.wkt: '[^']*' has [0-9]+ bytes, more than 100 bytes, the input size limit")
cli_test(malformed_input_size EXIT 2 ARGS correspond ${E} ${F} --max-input-size lots
  STDERR "--max-input-size: expected a size such as 300M, 2G or 1048576 \\(bytes\\), got 'lots'")
cli_test(batch_input_limit EXIT 3 ARGS batch ${data}/batch/ok.tsv --out ${out}/limit --max-input-size 100 --max-vertices 100
  STDOUT "\\| e_to_f \\| failed \\|[^\n]*more than 100 bytes, the input size limit")
# With a known pair, frame 0 is still the source from its vertex 0.
cli_test(morph_hint_keeps_frame_0_the_source EXIT 0 ARGS morph ${E} ${F} --t 0 --hint 3:2 STDOUT "^${e_wkt}\n$")

# Curved outlines (SVG paths with curves), morphed through key points.
set(circle "${data}/prim_circle64.svgpath")
set(hexagon "${data}/prim_hexagon.wkt")
set(three_keys "100,0:0 -50,86.6:2 -50,-86.6:4")
cli_test(morph_circle_to_hexagon_with_keys EXIT 0 ARGS morph ${circle} ${hexagon} --keys ${three_keys} --frames 3
  STDOUT "^POLYGON \\(\\(100 0, [^\n]+\\)\\)\nPOLYGON \\(\\([^\n]+\\)\\)\nPOLYGON \\(\\(100 0, 50 86\\.60254, -50 86\\.60254, -100 0, -50 -86\\.60254, 50 -86\\.60254, 100 0\\)\\)\n$")
cli_test(morph_curves_explain EXIT 0 ARGS morph ${circle} ${hexagon} --keys ${three_keys} --explain
  STDOUT "\"curved\": true.*\"key_points\".*\"point_pairs\"")
cli_test(morph_curves_automatic_svg EXIT 0 ARGS morph ${data}/glyph_sans_C.svgpath ${data}/glyph_sans_G.svgpath
  --frames 3 --format svg STDOUT "^<svg .*<g class=\"frame\">.*</svg>\n$")
cli_test(morph_curves_nearest_pairing EXIT 0 ARGS morph ${circle} ${hexagon} --keys ${three_keys} --t 1
  --pairing nearest STDOUT "^POLYGON \\(\\(100 0,")
# At tolerance 10 each quarter of the circle is cut in 4 (the control points of a 22.5-degree piece lie
# within 10 of its chord, those of a 45-degree piece do not): 16 points.
string(REPEAT "[-0-9.e]+ [-0-9.e]+, " 16 sixteen_points)
cli_test(morph_curves_tolerance_sets_density EXIT 0 ARGS morph ${circle} ${hexagon} --tolerance 10 --t 0
  STDOUT "^POLYGON \\(\\(${sixteen_points}[-0-9.e]+ [-0-9.e]+\\)\\)\n$")
cli_test(morph_curves_bad_tolerance EXIT 2 ARGS morph ${circle} ${hexagon} --tolerance -1 --t 0
  STDERR "--tolerance: expected a positive distance")
cli_test(morph_curves_bad_keys EXIT 2 ARGS morph ${circle} ${hexagon} --keys "0:0,1:2" --t 0.5
  STDERR "--keys: expected pairs A:B separated by ';' or spaces")
cli_test(morph_curves_too_few_keys EXIT 2 ARGS morph ${circle} ${hexagon} --keys "0:0 1:2" --t 0.5
  STDERR "at least 3 key point pairs")
cli_test(morph_curves_keys_out_of_order EXIT 2 ARGS morph ${circle} ${hexagon} --keys "0:0 1:4 2:2" --t 0.5
  STDERR "not in the same order along both outlines")
cli_test(morph_curves_no_hint EXIT 2 ARGS morph ${circle} ${hexagon} --hint 0:0 --t 0.5
  STDERR "--hint names vertices of polygons")
# morph reads every subpath: two parts here, the curved one flattened.
cli_test(morph_svg_subpaths_are_parts EXIT 0 ARGS morph ${io}/two_subpaths.svgpath ${hexagon} --t 0.5
  STDOUT "^MULTIPOLYGON \\(\\(\\([^\n]+\\)\\), \\(\\([^\n]+\\)\\)\\)\n$")
cli_test(morph_curves_malformed_path EXIT 3 ARGS morph ${data}/bad/truncated_cubic.svgpath ${hexagon} --t 0.5
  STDERR "truncated_cubic\\.svgpath: line 3, column 1: expected")
include("${CMAKE_CURRENT_SOURCE_DIR}/gis_inputs.cmake")

# Output options: one vertex count, digits, the animation's timing, and
# options that do not apply to the chosen output.
# E has 12 vertices, F 10: 12 pairs, so every frame has 12 points (13 with the closing one).
string(REPEAT "[-0-9.e]+ [-0-9.e]+, " 12 twelve_points)
string(REPEAT "[-0-9.e]+ [-0-9.e]+, " 11 eleven_points)
cli_test(morph_paired_endpoints_one_vertex_count EXIT 0 ARGS morph ${E} ${F} --frames 3 --paired-endpoints
  STDOUT "^POLYGON \\(\\(201 0, ${eleven_points}201 0\\)\\)\nPOLYGON \\(\\(${twelve_points}[-0-9.e]+ [-0-9.e]+\\)\\)\nPOLYGON \\(\\(${twelve_points}[-0-9.e]+ [-0-9.e]+\\)\\)\n$")
# Every coordinate of the frame has at most 2 significant digits (the
# unrounded frame has numbers such as 218.73504).
set(two_digits "-?([1-9][0-9]?0*|[1-9]\\.[0-9]|0\\.0*[1-9][0-9]?|0)(e[-+][0-9]+)?")
cli_test(morph_precision EXIT 0 ARGS morph ${E} ${F} --t 0.5 --precision 2
  STDOUT "^POLYGON \\(\\((${two_digits} ${two_digits}, )+${two_digits} ${two_digits}\\)\\)\n$")
cli_test(morph_precision_out_of_range EXIT 2 ARGS morph ${E} ${F} --t 0.5 --precision 30
  STDERR "--precision: expected a number of significant digits from 1 to 17")
cli_test(morph_svg_animation_once_with_easing EXIT 0
  ARGS morph ${E} ${F} --frames 3 --format svg-anim --once --easing ease-in-out --duration 2 --size 120 --fill teal
  STDOUT "width=\"120\".*fill=\"teal\".*dur=\"2s\" fill=\"freeze\" calcMode=\"spline\" keyTimes=\"0;0\\.5;1\" keySplines=\"0\\.42 0 0\\.71 0\\.5;0\\.29 0\\.5 0\\.58 1\"")
cli_test(morph_svg_animation_loops_by_default EXIT 0 ARGS morph ${E} ${F} --frames 3 --format svg-anim
  STDOUT "dur=\"8s\" repeatCount=\"indefinite\" values=")
cli_test(morph_bad_colour EXIT 2 ARGS morph ${E} ${F} --frames 3 --format svg --fill "red\"/><script>"
  STDERR "--fill: expected a colour")
cli_test(morph_bad_easing EXIT 2 ARGS morph ${E} ${F} --frames 3 --format svg-anim --easing 0.5,1.5,0.5,1
  STDERR "--easing: expected a name or X1,Y1,X2,Y2")
cli_test(morph_explain_with_format EXIT 2 ARGS morph ${E} ${F} --explain --format svg
  STDERR "--format shapes the frames, and --explain prints the explanation \\(JSON\\) instead of frames; leave it out")
cli_test(morph_lines_without_svg EXIT 2 ARGS morph ${E} ${F} --frames 3 --format geojson --lines
  STDERR "--lines draws the correspondence in the svg filmstrip, and --format is geojson")
cli_test(morph_easing_without_animation EXIT 2 ARGS morph ${E} ${F} --frames 3 --easing ease
  STDERR "--easing times the svg-anim animation, and --format is wkt")
cli_test(morph_precision_with_svg EXIT 2 ARGS morph ${E} ${F} --frames 3 --format svg --precision 3
  STDERR "--precision sets the digits of wkt and geojson coordinates, and --format is svg")

# The README and the manual name only options the program has, and the
# README's headline figure is the quality benchmark's.
add_test(NAME cli.docs_say_what_the_program_does
  COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:fuzzymorph_cli>" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake")
set_tests_properties(cli.docs_say_what_the_program_does PROPERTIES LABELS cli)

# batch takes the morph options (here --paper: F's last frame starts at its
# vertex 9, as morph --paper writes it) and per-row GeoJSON features.
cli_test(batch_takes_the_morph_options EXIT 0 ARGS batch ${data}/batch/ok.tsv --out ${out}/paper --paper --frames 3
  --max-vertices 100
  FILE ${out}/paper/e_to_f.wkt FILE_CONTENT "^${e_wkt}\nPOLYGON \\(\\([^\n]+\\)\\)\n${f_wkt_from_9}\n$")
cli_test(batch_feature_columns EXIT 3 ARGS batch ${data}/batch/features.tsv --out ${out}/features
  STDOUT "\\| e_from_collection \\| ok \\| 12 to 10 \\|.*\\| e_by_name \\| ok \\| 12 to 10 \\|.*\\| bad_feature \\| failed \\| - \\| - \\| - \\|[^\n]*line 4: a feature column holds a feature index.*\\| no_such_name \\| failed \\|[^\n]*no feature has the property name = 'Q'"
  FILE ${out}/features/e_by_name.wkt FILE_CONTENT "^${e_wkt}\n")
# An SRID read is written back.
cli_test(morph_keeps_the_srid EXIT 0 ARGS morph ${io}/glyph_sans_E_srid4326.wkt ${io}/glyph_sans_F_srid4326.wkt --t 0
  STDOUT "^SRID=4326;POLYGON \\(\\(201 0, ")
cli_test(morph_keeps_the_srid_in_geojson EXIT 0 ARGS morph ${io}/glyph_sans_E_srid4326.wkt ${F} --t 0 --format geojson
  STDOUT "\"crs\":{\"properties\":{\"name\":\"urn:ogc:def:crs:EPSG::4326\"},\"type\":\"name\"}")

# Outlines with holes and several parts: frames, matching, options.
set(multi "${data}/multi")
set(dk110 "${multi}/country_denmark_110m.wkt")
set(dk50 "${multi}/country_denmark_50m.wkt")
string(REPEAT "MULTIPOLYGON \\(\\(\\([^\n]+\\)\\)\\)\n" 3 three_multipolygons)
cli_test(morph_multipolygon_frames EXIT 0 ARGS morph ${dk110} ${dk50} --frames 3 --strict
  STDOUT "^${three_multipolygons}$")
cli_test(morph_polygon_with_hole EXIT 0 ARGS morph ${multi}/glyph_sans_P.wkt ${multi}/glyph_sans_R.wkt --t 0.5 --strict
  STDOUT "^POLYGON \\(\\([^()]+\\), \\([^()]+\\)\\)\n$")
cli_test(morph_multipolygon_explain EXIT 0 ARGS morph ${dk110} ${dk50} --explain
  STDOUT "\"matched_parts\": 2,.*\"exists_in\": \"target\".*\"unmatched\": \"shrink\"")
cli_test(morph_part_hint_pins_a_pair EXIT 0 ARGS morph ${dk110} ${dk50} --explain --part-hint 0:3
  STDOUT "\"parts\": \\[\n *{\n *\"cost\": [0-9.e-]+,\n *\"holes\": \\[\\],\n *\"source\": 0,\n *\"target\": 3\n")
cli_test(morph_part_hint_malformed EXIT 2 ARGS morph ${dk110} ${dk50} --t 0.5 --part-hint 0-3
  STDERR "--part-hint: expected I:J")
cli_test(morph_part_hint_out_of_range EXIT 2 ARGS morph ${dk110} ${dk50} --t 0.5 --part-hint 0:9
  STDERR "the source has 2 part\\(s\\) and the target 8")
cli_test(morph_unmatched_toward_nearest EXIT 0 ARGS morph ${dk110} ${dk50} --explain --unmatched toward-nearest
  STDOUT "\"unmatched\": \"toward-nearest\"")
cli_test(morph_unmatched_needs_several_parts EXIT 2 ARGS morph ${E} ${F} --t 0.5 --unmatched shrink
  STDERR "--unmatched applies to outlines with holes or several parts")
cli_test(morph_multipolygon_no_vertex_hint EXIT 2 ARGS morph ${dk110} ${dk50} --t 0.5 --hint 0:0
  STDERR "--hint names a vertex pair of two polygons")
cli_test(morph_fill_rule_needs_svg EXIT 2 ARGS morph ${dk110} ${dk50} --t 0.5 --fill-rule evenodd
  STDERR "--fill-rule decides the holes of SVG paths")
cli_test(morph_multipolygon_geojson EXIT 0 ARGS morph ${dk110} ${dk50} --frames 2 --format geojson
  STDOUT "\"type\":\"MultiPolygon\"")
cli_test(morph_multipolygon_svg_anim EXIT 0 ARGS morph ${multi}/glyph_sans_P.wkt ${multi}/glyph_sans_R.wkt --frames 5
  --format svg-anim STDOUT "fill-rule=\"evenodd\".*<animate attributeName=\"d\"")
cli_test(morph_multipolygon_svg_filmstrip EXIT 0 ARGS morph ${dk110} ${dk50} --frames 3 --format svg
  STDOUT "<path d=\"M[^\"]+ Z M[^\"]+\" fill=\"#9ecae1\" fill-rule=\"evenodd\"")
cli_test(morph_multipolygon_defect EXIT 3 ARGS morph ${data}/bad/hole_outside.wkt ${dk50} --t 0.5
  STDERR "hole_outside\\.wkt: .*a hole must lie inside the outer ring of its polygon")
cli_test(correspond_prints_the_part_matching EXIT 0 ARGS correspond ${dk110} ${dk50}
  STDOUT "^{\"cost\":[0-9.e-]+,\"matched_parts\":2,\"parts\":\\[{\"cost\":[0-9.e-]+,\"holes\":\\[\\],\"source\":0,\"target\":[0-9]}")
cli_test(correspond_matches_a_hole_with_none EXIT 0 ARGS correspond ${multi}/glyph_sans_P.wkt ${E}
  STDOUT "\"holes\":\\[{\"cost\":[0-9.e-]+,\"source\":0,\"target\":null}\\]")
cli_test(bench_quality_multipolygon_section EXIT 0 ARGS bench-quality ${multi}/pairs.tsv --frames 3
  --only glyph_sans_P_to_sans_R --only country_denmark_110m_to_denmark_50m
  STDOUT "Outlines with holes and several parts: summary over 2 pairs, 3 frames each.*\\| default \\| 2 \\| 2 \\| 0 \\|")
cli_test(batch_multipolygons EXIT 0 ARGS batch ${data}/batch/multi.tsv --out ${CMAKE_CURRENT_BINARY_DIR}/batch_multi
  --frames 5 --strict
  STDOUT "\\| p_to_r \\| ok \\| [0-9]+ to [0-9]+ \\| - \\| 0 \\|.*\\| denmark \\| ok \\|.*2 ok, 0 failed"
  FILE ${CMAKE_CURRENT_BINARY_DIR}/batch_multi/p_to_r.wkt FILE_CONTENT "^POLYGON \\(\\([^()]+\\), \\([^()]+\\)\\)\n")
