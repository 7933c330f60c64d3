# Cleanup's defaults put stance soles down flat and keep them still (docs/method.md, "The
# feet"): the same short window cleaned with the defaults and with 0.2's objective
# (--load-spread 0 --weight foot_ground_velocity=0). The figures are the report's `feet`
# section, measured by the independent check from the output, not by the formulation.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
foreach(run defaults old)
  set(extra)
  if(run STREQUAL "old")
    set(extra --load-spread 0 --weight foot_ground_velocity=0)
  endif()
  execute_process(COMMAND ${POISE} clean ${CLIP} --range ${RANGE} ${extra} --report ${OUT}/${run}.json --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "poise clean (${run}) failed (${rc}): ${out} ${err}")
  endif()
  file(READ ${OUT}/${run}.json json)
  string(JSON status_${run} GET "${json}" status)
  string(JSON force_${run} GET "${json}" residuals force_max_bw)
  string(JSON compl_${run} GET "${json}" residuals complementarity_max)
  string(JSON stance_${run} GET "${json}" feet stance_foot_frames)
  string(JSON single_${run} GET "${json}" feet single_corner_frames)
  string(JSON share_${run} GET "${json}" feet max_corner_share_mean)
  string(JSON slide_${run} GET "${json}" feet sliding_mm_per_contact_frame)
  string(JSON slide_max_${run} GET "${json}" feet sliding_max_mm)
  message(STATUS "${run}: ${status_${run}}, residual ${force_${run}} bw, complementarity ${compl_${run}}, "
                 "${single_${run}} of ${stance_${run}} stance foot-frames on one corner (share ${share_${run}}), "
                 "sliding ${slide_${run}} mm per contact frame, ${slide_max_${run}} mm at worst")
endforeach()
if(NOT status_defaults STREQUAL "solved")
  message(FATAL_ERROR "the window did not solve with the defaults: ${status_defaults}")
endif()
if(force_defaults GREATER 0.001 OR compl_defaults GREATER 0.0001)
  message(FATAL_ERROR "with the defaults the motion is not valid: ${force_defaults} bw, complementarity ${compl_defaults}")
endif()
# Flat: under 10 % of the stance foot-frames on one corner, and fewer than with 0.2's objective.
math(EXPR single_limit "${stance_defaults} / 10")
if(stance_defaults LESS 4 OR single_defaults GREATER single_limit OR NOT share_defaults LESS share_old)
  message(FATAL_ERROR "not flat: ${single_defaults} of ${stance_defaults} stance foot-frames on one corner, "
                      "share ${share_defaults} against ${share_old} with 0.2's objective")
endif()
if(NOT single_old GREATER single_defaults)
  message(FATAL_ERROR "0.2's objective should stand on one corner more often: ${single_old} against ${single_defaults}")
endif()
# Still: at most 5 mm at worst and less than 0.2's objective's sliding. (The take-off
# measured 0.46 mm per contact frame, 1.9 mm at worst, against 1.53 and 9.0 mm; its corners
# rolling onto the toes count as contact frames, so the mean is bounded at 0.6, not 0.5.)
if(slide_defaults GREATER 0.6 OR slide_max_defaults GREATER 5.0 OR NOT slide_max_defaults LESS slide_max_old
   OR NOT slide_defaults LESS slide_old)
  message(FATAL_ERROR "not still: ${slide_defaults} mm per contact frame, ${slide_max_defaults} mm at worst "
                      "(0.2's objective: ${slide_old}, ${slide_max_old})")
endif()
