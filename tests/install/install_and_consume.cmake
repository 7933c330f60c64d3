# `cmake --install` into a temporary prefix, then a separate C project built against it
# twice: with find_package(Poise) (Poise::poise) and with pkg-config (poise.pc). Both
# programs run and load the default clip through the installed library, which reads it
# with the installed import worker (libexec/poise, found from the library's own folder).
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${OUT})
set(prefix ${OUT}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f include/poise.h lib/libpoise.so lib/libpoise.so.0.2 lib/pkgconfig/poise.pc
          lib/cmake/Poise/PoiseConfig.cmake lib/cmake/Poise/PoiseConfigVersion.cmake
          libexec/poise/poise-import-worker)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB private_headers ${prefix}/include/*.hpp ${prefix}/include/poise/*)
if(private_headers)
  message(FATAL_ERROR "internal headers installed: ${private_headers}")
endif()

# 1. find_package(Poise)
run("configure consumer" ${CMAKE_COMMAND} -S ${SOURCE} -B ${OUT}/cmake_build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release)
run("build consumer" ${CMAKE_COMMAND} --build ${OUT}/cmake_build)
run("run consumer (find_package)" ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib
    ${OUT}/cmake_build/consumer ${CLIP})
if(NOT last_out MATCHES "20 links")
  message(FATAL_ERROR "find_package consumer printed: ${last_out}")
endif()

# 2. pkg-config
run("pkg-config" ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${prefix}/lib/pkgconfig
    pkg-config --cflags --libs poise)
string(STRIP "${last_out}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
if(NOT flags MATCHES "-lpoise")
  message(FATAL_ERROR "pkg-config flags: ${flags}")
endif()
run("pkg-config includedir" ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${prefix}/lib/pkgconfig
    pkg-config --variable=includedir poise)
string(STRIP "${last_out}" includedir)
file(REAL_PATH "${includedir}" includedir)
file(REAL_PATH "${prefix}/include" want)
if(NOT includedir STREQUAL want)
  message(FATAL_ERROR "poise.pc's includedir ${includedir} is not ${prefix}/include")
endif()
run("pkg-config --modversion" ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${prefix}/lib/pkgconfig
    pkg-config --modversion poise)
string(STRIP "${last_out}" version)
if(NOT version STREQUAL VERSION)
  message(FATAL_ERROR "poise.pc says ${version}, the project ${VERSION}")
endif()
run("cc with pkg-config flags" ${CC} -std=c99 -pedantic -Werror ${SOURCE}/main.c ${flags}
    -o ${OUT}/consumer_pc)
run("run consumer (pkg-config)" ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib ${OUT}/consumer_pc ${CLIP})
if(NOT last_out MATCHES "20 links")
  message(FATAL_ERROR "pkg-config consumer printed: ${last_out}")
endif()
# The worker the library found is the installed one: without it the load is UNAVAILABLE.
file(RENAME ${prefix}/libexec/poise/poise-import-worker ${prefix}/libexec/poise/moved-away)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib ${OUT}/consumer_pc ${CLIP}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(RENAME ${prefix}/libexec/poise/moved-away ${prefix}/libexec/poise/poise-import-worker)
if(rc EQUAL 0 OR NOT err MATCHES "libexec/poise/poise-import-worker")
  message(FATAL_ERROR "without its installed worker the consumer gave ${rc}:\n${out}\n${err}")
endif()
message(STATUS "installed to ${prefix}; find_package and pkg-config consumers both run")
