// Structure-aware mutations for the import fuzzer: byte flips rarely get a BVH file past its
// grammar or an FBX file's lengths past their checks, so these edit the structure itself.
// Each works on the input without the harness's first (format) byte and returns the new text,
// or an empty string when the input is not of its kind.
#pragma once
#include <cstdint>
#include <random>
#include <string>

namespace poise::fuzz {

// BVH: drop, duplicate or nest joints (with or without their motion columns), remove OFFSET
// or CHANNELS lines, change channel counts and names, set Frames: and Frame Time to extreme
// values, add or remove motion lines and values, put bad numbers in, truncate at a token.
std::string mutateBvh(const std::string& text, std::minstd_rand& rng);

// Binary FBX: set one length, offset, count or array field of a walked record to an extreme
// (0, 1, 0x7FFFFFFF, 0xFFFFFFFF, off by one, the file size), or its type code or version.
std::string mutateFbx(const std::string& bytes, std::minstd_rand& rng);

}  // namespace poise::fuzz
