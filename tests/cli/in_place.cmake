# In-place input through the command line: the treadmill walk (tests/data/README.md) is
# detected, cleaned travelling, said so on stdout and in the report, and written back in place;
# a bad --in-place value is a usage error before any work.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${POISE} clean ${WALK} --in-place sometimes --report ${OUT}/bad.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--in-place takes auto, yes or no" OR EXISTS ${OUT}/bad.json)
  message(FATAL_ERROR "--in-place sometimes: exit ${rc}, ${err}")
endif()

execute_process(COMMAND ${POISE} clean ${WALK} --range 0.7:0.95 -o ${OUT}/walk.glb --report ${OUT}/walk.json --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "in place: cleaned travelling at [0-9.]+ m/s[^\n]*the export takes it off again")
  message(FATAL_ERROR "poise clean of the treadmill walk (${rc}):\n${out}\n${err}")
endif()
file(READ ${OUT}/walk.json json)
string(JSON applied GET "${json}" in_place applied)
string(JSON removed GET "${json}" in_place removed_on_export)
string(JSON speed GET "${json}" in_place travel_speed_m_s)
string(JSON sliding GET "${json}" feet sliding_mm_per_contact_frame)
if(NOT applied STREQUAL "ON" AND NOT applied STREQUAL "true")
  message(FATAL_ERROR "the report's in_place.applied is ${applied}")
endif()
if(NOT removed STREQUAL "ON" AND NOT removed STREQUAL "true")
  message(FATAL_ERROR "the report's in_place.removed_on_export is ${removed}")
endif()
if(speed LESS 0.7 OR speed GREATER 1.2)
  message(FATAL_ERROR "travel speed ${speed} m/s; the walk's is about 0.92")
endif()

# The export is in place: its pelvis travels much less than the solve did (0.25 s x speed).
execute_process(COMMAND ${POISE} retarget ${OUT}/walk.glb --report ${OUT}/back.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "poise retarget of the export (${rc}):\n${out}\n${err}")
endif()
file(READ ${OUT}/back.json back)
string(JSON n LENGTH "${back}" trajectory frames)
math(EXPR last "${n} - 1")
foreach(i 0 2)
  string(JSON a${i} GET "${back}" trajectory frames 0 links 0 p ${i})
  string(JSON b${i} GET "${back}" trajectory frames ${last} links 0 p ${i})
endforeach()
execute_process(COMMAND python3 -c "import math; print(math.hypot(${b0} - (${a0}), ${b2} - (${a2})))"
                OUTPUT_VARIABLE exported_travel OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND python3 -c "print(${speed} * 0.25)" OUTPUT_VARIABLE solved_travel
                OUTPUT_STRIP_TRAILING_WHITESPACE)
message(STATUS "in place: travel ${speed} m/s, sliding ${sliding} mm per contact frame; the export's pelvis "
               "moved ${exported_travel} m over ${n} frames (the solve's ${solved_travel} m)")
execute_process(COMMAND python3 -c "import sys; sys.exit(0 if ${exported_travel} < 0.4 * ${solved_travel} else 1)"
                RESULT_VARIABLE travelled)
if(NOT travelled EQUAL 0)
  message(FATAL_ERROR "the export travels ${exported_travel} m: not in place")
endif()
