# `poise info` on bone maps and mass: the map read from the names of a character whose feet
# hang under IK control bones (tests/data/ik_feet_character.glb), the map written as a template
# with --map-template and given back with --map (the same clip, bit for bit in the JSON), the
# template never written over the input, and the mass from the stature unless --mass says.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)

# The IK-foot character maps by names and retargets closely (world transforms, not parents).
run(0 info ${IK} --json)
string(JSON map GET "${out}" detected_bone_map)
string(JSON foot GET "${out}" clip mapping foot_l joint)
string(JSON shin GET "${out}" clip mapping shin_r joint)
string(JSON chest GET "${out}" clip mapping chest joint)
string(JSON rms GET "${out}" clip retarget_rms_mm)
string(JSON from_stature GET "${out}" clip mass_from_stature)
string(JSON warnings LENGTH "${out}" clip warnings)
if(NOT map STREQUAL "names" OR NOT foot STREQUAL "Foot.L" OR NOT shin STREQUAL "LowerLeg.R" OR NOT chest STREQUAL "Spine2"
   OR rms GREATER 5 OR NOT from_stature STREQUAL "ON" OR NOT warnings EQUAL 0)
  message(FATAL_ERROR "IK-foot character: map=${map} foot_l=${foot} shin_r=${shin} chest=${chest} rms=${rms} "
                      "from_stature=${from_stature} warnings=${warnings}")
endif()
string(JSON ik_clip GET "${out}" clip)
run(0 info ${IK})
expect_in("${out}" "detected bone map: names")
expect_in("${out}" "foot_l       Foot.L")

# Template round trips: the map written, edited by nobody, given back: the same clip.
foreach(input IK CLIP)
  run(0 info ${${input}} --json)
  string(JSON before GET "${out}" clip)
  run(0 info ${${input}} --map-template ${OUT}/${input}_map.json)
  expect_in("${out}" "bone map template written to ${OUT}/${input}_map.json")
  file(READ ${OUT}/${input}_map.json template)
  string(JSON links LENGTH "${template}" links)
  if(NOT links EQUAL 20)
    message(FATAL_ERROR "${input}: the template has ${links} links, not 20:\n${template}")
  endif()
  run(0 info ${${input}} --map ${OUT}/${input}_map.json --json)
  string(JSON after GET "${out}" clip)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "${input}: the clip differs with its own template as --map:\n${before}\n${after}")
  endif()
endforeach()

# Never over the input: refused (exit 1, IO error), the input unchanged.
file(SIZE ${IK} size_before)
run(1 info ${IK} --map-template ${IK})
expect_in("${err}" "POISE_ERROR_IO")
file(SIZE ${IK} size_after)
if(NOT size_before EQUAL size_after)
  message(FATAL_ERROR "--map-template wrote over the input")
endif()

# A given mass wins over the stature.
run(0 info ${CLIP} --mass 80 --json)
string(JSON mass GET "${out}" clip total_mass_kg)
string(JSON from_stature GET "${out}" clip mass_from_stature)
if(NOT mass EQUAL 80 OR NOT from_stature STREQUAL "OFF")
  message(FATAL_ERROR "--mass 80: mass=${mass} from_stature=${from_stature}")
endif()
