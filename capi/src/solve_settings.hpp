// Translation between poise_solve_settings and the core's settings.
#pragma once
#include <vector>

#include "poise.h"
#include "poise/settings.hpp"

namespace poise::capi {

// The C struct of the core's settings (schedule_count 0: the method's default schedule).
poise_solve_settings settingsOf(const SolveSettings& settings);
// Overwrites `settings` with the C struct's values; throws for what cannot be translated
// (an unknown method, a schedule_count out of range). Ranges are the core's to check.
void applySettings(const poise_solve_settings& c_settings, SolveSettings& settings);
// The schedule given (empty: the default).
std::vector<double> scheduleOf(const poise_solve_settings& c_settings);

}  // namespace poise::capi
