# The C# sample under Mono against libpoise: struct layouts equal the C compiler's, and a
# tiny range is cleaned with a progress callback, its results read back and played on the
# Bullet ragdoll.
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND ${LAYOUT} OUTPUT_FILE ${OUT}.layout.txt RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "struct_layout failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${LIBDIR}
                ${MONO} ${EXE} ${CLIP} ${OUT}.layout.txt 0 0.034
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "0 differ" OR NOT out MATCHES "solved: 3 frames" OR NOT out MATCHES "ragdoll: cleaned" OR NOT out MATCHES "edit binding" OR NOT out MATCHES "is BVH, .obj: POISE_ERROR_INVALID_ARGUMENT")
  message(FATAL_ERROR "mono CleanClip.exe (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")
