# GIS habits in the inputs: features chosen by property (--where), Z coordinates
# dropped with a warning, EWKT SRIDs kept. Included from CMakeLists.txt (cli_test, ${data}, ${io}).
set(by_name "${io}/glyphs_by_name.geojson")  # E, F and a triangle, with properties name, kind, sides, serif
# The vertex counts tell which features were read: E has 12, F 10, the triangle 3.
set(e_and_f "\"source_vertices\":12,.*\"target_vertices\":10[,}]")

# --where KEY=VALUE, --source-where, --target-where.
cli_test(where_chooses_each_feature_by_property EXIT 0
  ARGS correspond ${by_name} ${by_name} --source-where name=E --target-where name=F STDOUT "${e_and_f}")
cli_test(where_applies_to_the_geojson_file EXIT 0 ARGS correspond ${E} ${by_name} --where name=F STDOUT "${e_and_f}")
cli_test(where_compares_a_number_by_its_json_text EXIT 0 ARGS correspond ${E} ${by_name} --where sides=10
  STDOUT "${e_and_f}")
cli_test(where_compares_a_boolean_by_its_json_text EXIT 2 ARGS correspond ${E} ${by_name} --where serif=false
  STDERR "--where serif=false: 2 of the 3 features have the property serif = 'false' \\(features 0, 1\\)")
cli_test(where_reads_the_feature_chosen EXIT 0 ARGS morph ${by_name} ${F} --source-where name=E --t 0
  STDOUT "^${e_wkt}\n$")
cli_test(where_overridden_for_one_file EXIT 0 ARGS correspond ${by_name} ${by_name} --where name=F --source-feature 0
  STDOUT "${e_and_f}")
cli_test(where_without_a_match EXIT 2 ARGS correspond ${E} ${by_name} --where name=G
  STDERR "^fuzzymorph: [^\n]*glyphs_by_name\\.geojson: --where name=G: no feature has the property name = 'G' \\(0 of 3 match\\); the values of name are 'E', 'F', 'triangle'\n"
  FORBID_STDOUT ".")
cli_test(where_without_the_property EXIT 2 ARGS correspond ${E} ${by_name} --where colour=red
  STDERR "no feature has the property colour = 'red' \\(0 of 3 match\\); no feature has a property 'colour', the properties are 'kind', 'name', 'serif', 'sides'")
cli_test(where_with_several_matches EXIT 2 ARGS correspond ${E} ${by_name} --target-where kind=letter
  STDERR "glyphs_by_name\\.geojson: --target-where kind=letter: 2 of the 3 features have the property kind = 'letter' \\(features 0, 1\\); choose by a property whose value is unique, or by index"
  FORBID_STDOUT ".")
cli_test(where_and_feature_together EXIT 2 ARGS correspond ${by_name} ${by_name} --where name=E --feature 1
  STDERR "--feature and --where both choose the feature of SRC and DST; give one of them")
cli_test(source_where_and_source_feature_together EXIT 2
  ARGS correspond ${by_name} ${by_name} --source-where name=E --source-feature 0 --target-feature 1
  STDERR "--source-feature and --source-where both choose the feature of SRC; give one of them")
cli_test(where_on_a_wkt_file EXIT 2 ARGS correspond ${E} ${F} --source-where name=E
  STDERR "--source-where selects a feature of a GeoJSON FeatureCollection, and SRC is not GeoJSON; leave it out")
cli_test(where_on_neither EXIT 2 ARGS correspond ${E} ${F} --where name=E STDERR "--where selects a feature of a GeoJSON FeatureCollection, and neither SRC nor DST is GeoJSON")
cli_test(where_malformed EXIT 2 ARGS correspond ${E} ${by_name} --where name
  STDERR "--where: expected KEY=VALUE \\(a property of the GeoJSON features and the value of the one to read\\), got 'name'")
cli_test(where_on_a_bare_geometry EXIT 2 ARGS correspond ${E} ${io}/glyph_sans_E_feature.geojson --where name=E
  STDERR "--where name=E: no feature has the property name = 'E' \\(0 of 1 match\\); the values of name are 'glyph_sans_E'")
cli_test(where_in_the_help EXIT 0 ARGS correspond --help STDOUT "--where KEY=VALUE.*JSON text.*--source-where.*--target-where")

# A FeatureCollection of several features, nothing chosen: the message names the options for that file.
cli_test(collection_names_the_options_for_dst EXIT 2 ARGS correspond ${E} ${by_name}
  STDERR "glyphs_by_name\\.geojson: the FeatureCollection has 3 features; pass a feature index \\(--feature K or --target-feature K, K from 0 to 2\\) or a property \\(--where KEY=VALUE or --target-where KEY=VALUE\\) to choose the one to read")
cli_test(collection_names_the_options_for_src EXIT 2 ARGS morph ${by_name} ${F} --t 0.5
  STDERR "the FeatureCollection has 3 features; pass a feature index \\(--feature K or --source-feature K, K from 0 to 2\\) or a property \\(--where KEY=VALUE or --source-where KEY=VALUE\\)")

# Z coordinates: read, dropped, one warning line per file.
cli_test(polygon_z_is_read_with_a_warning EXIT 0 ARGS morph ${io}/glyph_sans_E_z.wkt ${F} --t 0
  STDOUT "^${e_wkt}\n$"
  STDERR "^fuzzymorph: warning: [^\n]*/glyph_sans_E_z\\.wkt: Z coordinates dropped \\(fuzzymorph morphs in 2D\\)\n$")
cli_test(z_in_wkt_and_geojson_one_warning_each EXIT 0 ARGS correspond ${io}/glyph_sans_E_z.wkt ${io}/glyph_sans_F_z.geojson
  STDOUT "${e_and_f}"
  STDERR "^fuzzymorph: warning: [^\n]*/glyph_sans_E_z\\.wkt: Z coordinates dropped \\(fuzzymorph morphs in 2D\\)\nfuzzymorph: warning: [^\n]*/glyph_sans_F_z\\.geojson: Z coordinates dropped \\(fuzzymorph morphs in 2D\\)\n$")

# EWKT: the SRID is read; two different SRIDs are refused.
cli_test(ewkt_is_read EXIT 0 ARGS correspond ${io}/glyph_sans_E_srid4326.wkt ${io}/glyph_sans_F_srid4326.wkt
  STDOUT "${e_and_f}")
cli_test(ewkt_with_plain_wkt EXIT 0 ARGS morph ${io}/glyph_sans_E_srid4326.wkt ${F} --t 0 STDOUT "^SRID=4326;${e_wkt}\n$")
cli_test(different_srids_are_refused EXIT 2 ARGS correspond ${io}/glyph_sans_E_srid4326.wkt ${io}/glyph_sans_F_srid3857.wkt
  STDERR "^fuzzymorph: SRC has SRID 4326 and DST SRID 3857: reproject one of them first\n" FORBID_STDOUT ".")
cli_test(different_srids_are_refused_by_morph EXIT 2
  ARGS morph ${io}/glyph_sans_F_srid3857.wkt ${io}/glyph_sans_E_srid4326.wkt --frames 3
  STDERR "SRC has SRID 3857 and DST SRID 4326: reproject one of them first" FORBID_STDOUT ".")
cli_test(malformed_srid EXIT 3 ARGS correspond ${io}/bad_srid.wkt ${F}
  STDERR "bad_srid\\.wkt: line 1, column 6: expected the SRID, a whole number, after 'SRID=' \\(found 'EPSG'\\)")
