# `poise clean --html` end to end on a moving window of the default clip (a few solver
# iterations: the page needs a result, not an optimum): one self-contained file with the
# data the viewer draws, never written over the input, errors reported. The page itself is
# then opened in headless Chromium by the test browser.html_report (tools/report-viewer/).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(opts --range 0.8:1.2 --max-iterations 5 --quiet)
execute_process(COMMAND ${POISE} clean ${CLIP} ${opts} --report ${OUT}/jump.json --html ${OUT}/jump.html
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# Exit 1: the iteration limit stops the solve; the report and the page still hold its result.
if(NOT rc EQUAL 1 OR NOT out MATCHES "html: ${OUT}/jump.html" OR NOT EXISTS ${OUT}/jump.html)
  message(FATAL_ERROR "poise clean --html (${rc}): ${out} ${err}")
endif()
file(READ ${OUT}/jump.html html)
string(LENGTH "${html}" size)
# Self-contained: three.js and the scripts travel in the file (an import map of data: URLs),
# and nothing names a network address.
foreach(needle "<!DOCTYPE html>" "<script type=\"importmap\">" "\"three\":\"data:text/javascript;base64,"
               "\"three/addons/loaders/GLTFLoader.js\":\"data:" "<script type=\"module\">")
  string(FIND "${html}" "${needle}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the HTML report lacks '${needle}'")
  endif()
endforeach()
foreach(needle "http:" "https:" "src=\"")
  string(FIND "${html}" "${needle}" at)
  if(NOT at LESS 0)
    message(FATAL_ERROR "the HTML report refers to something outside itself: '${needle}' at ${at}")
  endif()
endforeach()
if(size LESS 1000000)
  message(FATAL_ERROR "the HTML report is ${size} bytes: three.js cannot be in it")
endif()
# The embedded data: the report, the raw input and the solver's iterations, frame counts agreeing.
string(REGEX MATCH "<script type=\"application/json\" id=\"poise-data\">([^<]*)</script>" _ "${html}")
set(data "${CMAKE_MATCH_1}")
string(JSON frames GET "${data}" report frames)
string(JSON input_frames LENGTH "${data}" input)
string(JSON input_links LENGTH "${data}" input 0)
string(JSON output_frames LENGTH "${data}" report trajectory frames)
string(JSON corners LENGTH "${data}" contacts)
string(JSON iterations LENGTH "${data}" progress)
string(JSON hog LENGTH "${data}" hand_of_god input_bw)
string(JSON mesh TYPE "${data}" mesh)
if(NOT frames EQUAL 25 OR NOT input_frames EQUAL 25 OR NOT output_frames EQUAL 25 OR NOT input_links EQUAL 20
   OR NOT corners EQUAL 8 OR NOT hog EQUAL 23 OR NOT mesh STREQUAL "NULL")
  message(FATAL_ERROR "HTML data: frames ${frames}/${input_frames}/${output_frames}, links ${input_links}, "
                      "corners ${corners}, hand of god ${hog}, mesh ${mesh}")
endif()
if(iterations LESS 5)
  message(FATAL_ERROR "the solver plot has ${iterations} iterations, the solve made 5")
endif()

# Never over an input: the page named like the input file is refused and the file kept.
file(COPY_FILE ${CLIP} ${OUT}/in.bvh)
file(SHA256 ${OUT}/in.bvh before)
execute_process(COMMAND ${POISE} clean ${OUT}/in.bvh ${opts} --report ${OUT}/in.json --html ${OUT}/in.bvh
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(SHA256 ${OUT}/in.bvh after)
if(NOT rc EQUAL 1 OR NOT err MATCHES "input file" OR NOT before STREQUAL after)
  message(FATAL_ERROR "--html over the input (${rc}): ${err}")
endif()
# An unwritable path is an error with a message; --html naming the report is bad usage.
execute_process(COMMAND ${POISE} clean ${CLIP} ${opts} --report ${OUT}/x.json --html ${OUT}/no/such/dir/x.html
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "POISE_ERROR_IO")
  message(FATAL_ERROR "unwritable --html (${rc}): ${err}")
endif()
execute_process(COMMAND ${POISE} clean ${CLIP} --report ${OUT}/same.json --html ${OUT}/same.json
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 2 OR EXISTS ${OUT}/same.json)
  message(FATAL_ERROR "--html equal to --report must exit 2 and write nothing, got ${rc}")
endif()
execute_process(COMMAND ${POISE} clean --html RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "--html without a value should exit 2, got ${rc}")
endif()
message(STATUS "HTML report: ${size} bytes, ${iterations} solver iterations plotted")
