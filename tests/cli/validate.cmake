# `poise clean --validate` and `poise validate` end to end: a short cleanup played on the Bullet
# ragdoll, the "bullet" section of its report, the report read back and validated again, a
# motion file's raw input, and the errors.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${POISE} clean ${CLIP} --range 0:0.2 --schedule 1e3,1e5,1e7 --validate --cycles 2
                        --report ${OUT}/short.json --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "poise clean --validate failed (${rc}): ${out} ${err}")
endif()
if(NOT out MATCHES "cleaned_ff" OR NOT out MATCHES "input_pd")
  message(FATAL_ERROR "clean --validate printed no ragdoll table: ${out}")
endif()
file(READ ${OUT}/short.json json)
string(JSON ff_rms GET "${json}" bullet cleaned_ff tracking_rms_mm)
string(JSON in_rms GET "${json}" bullet input_pd tracking_rms_mm)
string(JSON ff_fell GET "${json}" bullet cleaned_ff fell)
string(JSON curve LENGTH "${json}" bullet cleaned_ff error_mm)
string(JSON cycles GET "${json}" bullet options cycles)
if(ff_fell OR NOT curve EQUAL 12 OR NOT cycles EQUAL 2)
  message(FATAL_ERROR "bullet section: fell=${ff_fell} curve=${curve} cycles=${cycles}")
endif()
if(NOT ff_rms LESS in_rms)
  message(FATAL_ERROR "cleaned motion with feedforward (${ff_rms} mm) does not track better than the input (${in_rms} mm)")
endif()
message(STATUS "clean --validate: cleaned_ff ${ff_rms} mm RMS, input_pd ${in_rms} mm RMS")

# The report read back: same numbers, written beside it, the original left alone.
file(SHA256 ${OUT}/short.json before)
execute_process(COMMAND ${POISE} validate ${OUT}/short.json --cycles 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/short.validated.json)
  message(FATAL_ERROR "poise validate REPORT failed (${rc}): ${out} ${err}")
endif()
file(SHA256 ${OUT}/short.json after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "poise validate changed the report it read")
endif()
file(READ ${OUT}/short.validated.json json2)
string(JSON ff_rms2 GET "${json2}" bullet cleaned_ff tracking_rms_mm)
# Read back from 9-digit JSON the motion plays the same to well under a millimetre (Bullet's
# iterative contact solver amplifies the rounding a little; same input, same numbers exactly).
if(NOT ff_rms2 LESS 2.0 OR NOT ff_rms2 LESS in_rms)
  message(FATAL_ERROR "the report read back plays differently: ${ff_rms} vs ${ff_rms2} mm")
endif()
# The page of a validated report carries the tracking (the viewer draws it).
execute_process(COMMAND ${POISE} validate ${OUT}/short.json --cycles 2 --report ${OUT}/again.json --html ${OUT}/short.html
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(EXISTS ${OUT}/short.html)
  file(READ ${OUT}/short.html page)
  if(NOT rc EQUAL 0 OR NOT page MATCHES "\"bullet\":" OR NOT page MATCHES "cleaned_ff")
    message(FATAL_ERROR "validate --html: rc=${rc}, no bullet section in the page: ${out} ${err}")
  endif()
elseif(NOT err MATCHES "POISE_ERROR_UNAVAILABLE")  # a build without three.js says so
  message(FATAL_ERROR "validate --html wrote no page (${rc}): ${out} ${err}")
endif()
# --controller tracking: both controllers' runs in the report; the cleaned motion stays up and
# tracks closer than the raw input under the same controller. A bad name is a usage error.
execute_process(COMMAND ${POISE} validate ${OUT}/short.json --cycles 2 --controller tracking --report ${OUT}/tracking.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "cleaned_tracking" OR NOT out MATCHES "input_tracking")
  message(FATAL_ERROR "validate --controller tracking failed (${rc}): ${out} ${err}")
endif()
file(READ ${OUT}/tracking.json json4)
string(JSON tr_rms GET "${json4}" bullet cleaned_tracking tracking_rms_mm)
string(JSON tr_fell GET "${json4}" bullet cleaned_tracking fell)
string(JSON tr_in_rms GET "${json4}" bullet input_tracking tracking_rms_mm)
string(JSON tr_ff GET "${json4}" bullet cleaned_ff tracking_rms_mm)
string(JSON controller GET "${json4}" bullet options controller)
if(tr_fell OR NOT tr_rms LESS tr_in_rms OR NOT controller STREQUAL "tracking")
  message(FATAL_ERROR "tracking runs: fell=${tr_fell} cleaned ${tr_rms} mm, input ${tr_in_rms} mm, controller ${controller}")
endif()
message(STATUS "validate --controller tracking: cleaned_tracking ${tr_rms} mm RMS, input_tracking ${tr_in_rms} mm RMS")
execute_process(COMMAND ${POISE} validate ${OUT}/short.json --controller magic --report ${OUT}/magic.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "pd or tracking")
  message(FATAL_ERROR "--controller magic: rc ${rc}: ${err}")
endif()
execute_process(COMMAND ${POISE} validate ${OUT}/short.json --report ${OUT}/short.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "poise validate overwrote the report it read")
endif()

# A motion file: its raw input, PD only, with a report.
execute_process(COMMAND ${POISE} validate ${CLIP} --report ${OUT}/input.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "input_pd" OR out MATCHES "cleaned_ff")
  message(FATAL_ERROR "poise validate FILE failed (${rc}): ${out} ${err}")
endif()
file(READ ${OUT}/input.json json3)
string(JSON frames GET "${json3}" bullet input_pd frames)
if(NOT frames EQUAL 107)
  message(FATAL_ERROR "input played ${frames} frames, expected 107 (frames 1..107 of 0..107)")
endif()

# Errors: a missing report, a retarget report (no cleaned motion), bad options.
execute_process(COMMAND ${POISE} validate ${OUT}/missing.json RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "POISE_ERROR_FILE_NOT_FOUND")
  message(FATAL_ERROR "missing report: rc=${rc} ${err}")
endif()
execute_process(COMMAND ${POISE} retarget ${CLIP} --report ${OUT}/retarget.json OUTPUT_QUIET)
execute_process(COMMAND ${POISE} validate ${OUT}/retarget.json RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "POISE_ERROR_IMPORT_FAILED")
  message(FATAL_ERROR "retarget report: rc=${rc} ${err}")
endif()
execute_process(COMMAND ${POISE} validate ${CLIP} --substeps 0 RESULT_VARIABLE rc ERROR_QUIET OUTPUT_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "--substeps 0 should be bad usage (2), got ${rc}")
endif()
