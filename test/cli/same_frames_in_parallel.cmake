# morph computes its frames on --jobs threads: the output must be the same
# byte for byte as on one thread, for the polygons (wkt) and the vertex lists
# (svg-anim). Variables (-D): PROGRAM, SOURCE, TARGET.
foreach(format wkt svg-anim)
  # One variable per run: an SVG holds semicolons, which a CMake list would split on.
  foreach(jobs 1 4)
    execute_process(COMMAND "${PROGRAM}" morph "${SOURCE}" "${TARGET}" --frames 21 --format ${format} --jobs ${jobs}
      RESULT_VARIABLE status OUTPUT_VARIABLE out_${jobs} ERROR_VARIABLE err TIMEOUT 300)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "morph --format ${format} --jobs ${jobs} exited ${status}: ${err}")
    endif()
  endforeach()
  string(LENGTH "${out_1}" length)
  if(length LESS 1000)
    message(FATAL_ERROR "morph --format ${format} wrote only ${length} characters")
  endif()
  if(NOT out_1 STREQUAL out_4)
    message(FATAL_ERROR "morph --format ${format}: the frames on 4 threads differ from those on 1")
  endif()
endforeach()
message(STATUS "the same frames on 1 and 4 threads")
