// The Bullet ragdoll check of a result through the C API, and its table on stdout.
#pragma once
#include "poise.h"
#include "solve_options.hpp"

namespace poise_cli {

// Validates a result and prints the three runs; returns 0, or 1 when the cleaned motion with
// feedforward fell or the call failed.
int validateResult(poise_context* ctx, poise_result* result, const RagdollSettings& settings);

// Prints one validation's runs as a table.
void printValidation(const poise_validation_info& info);

}  // namespace poise_cli
