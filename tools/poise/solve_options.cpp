#include "solve_options.hpp"

#include <cstdio>
#include <cstdlib>

namespace poise_cli {

const OptionGroup kRangeOption = {
    "range",
    {{"--range", nullptr, "START:END", "seconds of the clip to use (default: the whole clip)"}}};

const OptionGroup kCleanupOptions = {
    "cleanup",
    {{"--cyclic", nullptr, nullptr,
      "the motion repeats: the range's last frame is the first of the next cycle"},
     {"--cyclic-offset", nullptr, "YAW_DEG,DX,DZ",
      "the rotation about vertical and translation (m) between cycles (implies --cyclic); every frame is optimized"},
     {"--method", nullptr, "penalty|relaxation", "complementarity method (default penalty)"},
     {"--no-scaling", nullptr, nullptr, "solve in SI units instead of characteristic units"},
     {"--keep-ground", nullptr, nullptr,
      "keep the whole clip's ground (default: the range's lowest foot corner touches it)"},
     {"--in-place", nullptr, "auto|yes|no",
      "in-place input (hips stay, stance feet slide back): clean it travelling (default auto: when detected)"},
     {"--keep-travel", nullptr, nullptr,
      "the export of in-place input keeps the travel added (default: it comes back in place)"},
     {"--coarse-fps", nullptr, "N|off",
      "solve every continuation step but the last at about N fps first, then finish at the solve's rate "
      "(default off: every step at the solve's rate)"}}};

const OptionGroup kSolveOptions = {
    "solve",
    {{"--friction", nullptr, "MU", "Coulomb friction coefficient, > 0 (default 1)"},
     {"--schedule", nullptr, "P1,P2,...",
      "rho (penalty, default 1e3,1e5,1e6,1e7) or alpha (relaxation, default 1e-4,...,1e-8) per step"},
     {"--max-iterations", nullptr, "N", "per continuation step (default 3000)"},
     {"--max-seconds", nullptr, "S", "wall clock limit of the whole solve (default none)"},
     {"--load-spread", nullptr, "W",
      "weighs how unevenly each foot's load falls on its corners (1/N^2, default 0; 1e-5 spreads it)"},
     {"--weight", nullptr, "NAME=W",
      "an objective weight by its name, as poise_weight_name() gives them (link_position, torque, ...); repeatable"},
     {"--quiet", nullptr, nullptr, "no solver progress on stderr"}}};

const OptionGroup kEditWeightOptions = {
    "edit weight",
    {{"--knee", nullptr, "W", "knee direction weight (edits 0, transitions 1000)"},
     {"--foot-velocity", nullptr, "W", "weight of foot velocity near the ground (default 10)"},
     {"--min-foot-separation", nullptr, "M", "minimum distance between the feet (edits 0 = off, transitions 0.12)"},
     {"--min-hand-hip-separation", nullptr, "M", "minimum hand-hip distance (edits 0 = off, transitions 0.12)"},
     {"--increment-schedule", nullptr, "P1,...",
      "rho per warm edit increment (default 1e7; --schedule is the start's cleanup)"}}};

const OptionGroup kEditParameterOptions = {
    "edit",
    {{"--slope", nullptr, "DEG", "ground slope along the travel (gravity rotated), uphill > 0"},
     {"--heading", nullptr, "DEG", "turn per cycle (the cyclic rotation)"},
     {"--stride", nullptr, "M", "travel per cycle (the cyclic translation)"},
     {"--frames", nullptr, "N", "frames per cycle (time warping)"}}};

const OptionGroup kTransitionOptions = {
    "transition",
    {{"--gap", nullptr, "N", "frames without targets between A and B (default 30)"},
     {"--blend", nullptr, "K", "steepness of the initial sigmoid blend (default 10)"},
     {"--gap-angular-velocity", nullptr, "W",
      "holds the gap's joint angular velocities to the blend's (default 0.1; 0: free)"},
     {"--b-heading", nullptr, "DEG",
      "first clean B's range as a cycle and edit its heading, and transition into that turning copy"}}};

const OptionGroup kValidateOption = {
    "validation",
    {{"--validate", nullptr, nullptr,
      "play the result on the Bullet ragdoll and add its \"bullet\" section to the report"}}};

const OptionGroup kRagdollOptions = {
    "ragdoll",
    {{"--cycles", nullptr, "N", "cycles played (default: the library's)"},
     {"--substeps", nullptr, "N", "physics substeps per frame (default: the library's)"},
     {"--pd-hz", nullptr, "F", "joint motor PD frequency"},
     {"--no-self-collision", nullptr, nullptr, "links do not collide with each other"},
     {"--controller", nullptr, "pd|tracking",
      "pd: joint PD (+ the cleaned motion's torques); tracking: also the balance controller's runs (default pd)"}}};

namespace {

int32_t printProgress(void* user, const poise_progress* p) {
  const SolveOptions* settings = static_cast<const SolveOptions*>(user);
  if (!settings->quiet && p->iteration % 10 == 0)
    std::fprintf(stderr, "\rstep %d/%d  iteration %4d  objective %-12.6g infeasibility %-9.2g", p->step + 1,
                 p->step_count, p->iteration, p->objective, p->infeasibility);
  return 0;
}

// The settings every def shares, over the def's own defaults.
void applySolveSettings(const SolveOptions& s, poise_solve_settings& out, bool edit_weights = true) {
  for (const GivenWeight& w : s.weights)
    if (edit_weights || !w.edit_only) out.weights[w.index] = w.value;
  if (s.given_friction) out.friction = s.friction;
  if (s.min_foot_separation >= 0.0) out.min_foot_separation_m = s.min_foot_separation;
  if (s.min_hand_hip_separation >= 0.0) out.min_hand_hip_separation_m = s.min_hand_hip_separation;
  if (s.max_iterations > 0) out.max_iterations = s.max_iterations;
  out.max_seconds = s.max_seconds;
}

void setSchedule(const std::vector<double>& list, poise_solve_settings& out) {
  if (list.empty()) return;
  out.schedule_count = static_cast<int32_t>(list.size());
  for (size_t i = 0; i < list.size(); ++i) out.schedule[i] = list[i];
}

// The index of a weight's name in the library's list, or -1.
int weightIndex(const std::string& name) {
  for (int i = 0; i < POISE_WEIGHT_COUNT; ++i)
    if (name == poise_weight_name(i)) return i;
  return -1;
}

// A weight given by its own flag or by --weight NAME=W; the last one given wins.
bool readWeights(const Invocation& inv, std::vector<GivenWeight>& out) {
  static const struct {
    const char* flag;
    int index;
    bool edit_only;  // an edit's or transition's term: not given to the cleanup an edit starts from
  } kFlags[] = {{"--load-spread", POISE_WEIGHT_FOOT_LOAD_SPREAD, false},
                {"--knee", POISE_WEIGHT_KNEE_DIRECTION, true},
                {"--foot-velocity", POISE_WEIGHT_FOOT_GROUND_VELOCITY, true},
                {"--gap-angular-velocity", POISE_WEIGHT_GAP_ANGULAR_VELOCITY, true}};
  for (const GivenOption& given : inv.options) {
    const std::string name = given.spec->name;
    double value = 0.0;
    if (name == "--weight") {
      const size_t eq = given.value.find('=');
      const int index = eq == std::string::npos ? -1 : weightIndex(given.value.substr(0, eq));
      if (index < 0)
        return badValue(inv, "--weight takes NAME=W with NAME one of the library's weights (link_position, torque, "
                             "...), not '" + given.value + "'");
      if (!parseNumber(given.value.substr(eq + 1), value))
        return badValue(inv, "--weight " + given.value.substr(0, eq) + " takes a number, not '" +
                                 given.value.substr(eq + 1) + "'");
      if (value < 0.0) return badValue(inv, "--weight " + given.value.substr(0, eq) + " must be >= 0");
      out.push_back({index, value, false});
      continue;
    }
    for (const auto& f : kFlags)
      if (name == f.flag) {
        if (!parseNumber(given.value, value)) return badValue(inv, name + " takes a number, not '" + given.value + "'");
        // A usage error, like every bad value of a flag; the library checks the same again.
        if (value < 0.0) return badValue(inv, name + " must be >= 0");
        out.push_back({f.index, value, f.edit_only});
      }
  }
  return true;
}

bool readSchedule(const Invocation& inv, const char* name, std::vector<double>& out) {
  const std::string* value = inv.last(name);
  if (!value || parseNumberList(*value, POISE_MAX_SCHEDULE, out)) return true;
  return badValue(inv, std::string(name) + " takes up to " + std::to_string(POISE_MAX_SCHEDULE) +
                          " positive numbers separated by commas, not '" + *value + "'");
}

// "YAW_DEG,DX,DZ": three finite numbers.
bool parseCyclicOffset(const std::string& text, double& yaw, double& dx, double& dz) {
  const size_t first = text.find(',');
  const size_t second = first == std::string::npos ? first : text.find(',', first + 1);
  return second != std::string::npos && parseNumber(text.substr(0, first), yaw) &&
         parseNumber(text.substr(first + 1, second - first - 1), dx) && parseNumber(text.substr(second + 1), dz);
}

}  // namespace

bool parseTimeRange(const std::string& text, TimeRange& out) {
  const size_t colon = text.find(':');
  TimeRange r;
  if (colon == std::string::npos || !parseNumber(text.substr(0, colon), r.start) ||
      !parseNumber(text.substr(colon + 1), r.end) || r.end <= r.start)
    return false;
  out = r;
  return true;
}

bool readSolveOptions(const Invocation& inv, SolveOptions& out) {
  if (const std::string* range = inv.last("--range"))
    if (!parseTimeRange(*range, out.range))
      return badValue(inv, "--range takes START:END in seconds, END > START, not '" + *range + "'");
  if (const std::string* method = inv.last("--method")) {
    if (*method != "penalty" && *method != "relaxation")
      return badValue(inv, "--method takes penalty or relaxation, not '" + *method + "'");
    out.method = *method == "penalty" ? POISE_METHOD_PENALTY : POISE_METHOD_RELAXATION;
  }
  if (const std::string* offset = inv.last("--cyclic-offset")) {
    if (!parseCyclicOffset(*offset, out.yaw_deg, out.dx, out.dz))
      return badValue(inv, "--cyclic-offset takes YAW_DEG,DX,DZ, not '" + *offset + "'");
    out.given_offset = out.cyclic = true;
  }
  if (inv.has("--cyclic")) out.cyclic = true;
  if (inv.has("--no-scaling")) out.scaling = false;
  if (inv.has("--keep-ground")) out.keep_ground = true;
  if (const std::string* in_place = inv.last("--in-place")) {
    if (*in_place != "auto" && *in_place != "yes" && *in_place != "no")
      return badValue(inv, "--in-place takes auto, yes or no, not '" + *in_place + "'");
    out.in_place = *in_place == "yes" ? POISE_IN_PLACE_YES : *in_place == "no" ? POISE_IN_PLACE_NO : POISE_IN_PLACE_AUTO;
  }
  if (inv.has("--keep-travel")) out.keep_travel = true;
  if (const std::string* coarse = inv.last("--coarse-fps")) {
    if (*coarse == "off") {
      out.coarse_fps = 0.0;
    } else {
      char* end = nullptr;
      out.coarse_fps = std::strtod(coarse->c_str(), &end);
      if (coarse->empty() || *end != '\0' || !(out.coarse_fps > 0.0 && out.coarse_fps <= 1000.0))
        return badValue(inv, "--coarse-fps takes a rate in (0, 1000] or off, not '" + *coarse + "'");
    }
  }
  if (inv.has("--quiet")) out.quiet = true;
  out.given_friction = inv.has("--friction");
  return readNumber(inv, "--friction", out.friction) &&
         readInteger(inv, "--max-iterations", 1, 1000000000, out.max_iterations) &&
         readNumber(inv, "--max-seconds", out.max_seconds) && readSchedule(inv, "--schedule", out.schedule) &&
         readSchedule(inv, "--increment-schedule", out.increment_schedule) &&
         readWeights(inv, out.weights) && readNonNegative(inv, "--min-foot-separation", out.min_foot_separation) &&
         readNonNegative(inv, "--min-hand-hip-separation", out.min_hand_hip_separation);
}

bool readEditParameters(const Invocation& inv, EditParameters& out) {
  return readNumber(inv, "--slope", out.slope_deg) && readNumber(inv, "--heading", out.heading_deg) &&
         readNumber(inv, "--stride", out.stride_m) && readInteger(inv, "--frames", 1, 1000000000, out.frames);
}

bool readTransitionSettings(const Invocation& inv, TransitionSettings& out) {
  out.given_b_heading = inv.has("--b-heading");
  return readInteger(inv, "--gap", 1, 1000000000, out.gap_frames) && readNonNegative(inv, "--blend", out.blend) &&
         readNumber(inv, "--b-heading", out.b_heading_deg);
}

bool readRagdollSettings(const Invocation& inv, RagdollSettings& out) {
  out.validate = inv.has("--validate");
  out.no_self_collision = inv.has("--no-self-collision");
  if (const std::string* c = inv.last("--controller")) {
    if (*c == "pd") out.controller = POISE_CONTROLLER_PD;
    else if (*c == "tracking") out.controller = POISE_CONTROLLER_TRACKING;
    else return badValue(inv, "--controller is pd or tracking, not '" + *c + "'");
  }
  return readInteger(inv, "--cycles", 1, 1000, out.cycles) && readInteger(inv, "--substeps", 1, 1000, out.substeps) &&
         readNonNegative(inv, "--pd-hz", out.pd_hz);
}

void fillCleanupDef(const SolveOptions& s, poise_cleanup_def& def) {
  poise_cleanup_def_default(&def);
  def.settings.method = s.method;
  def.settings.scaling = s.scaling ? 1 : 0;
  def.cyclic = s.cyclic ? 1 : 0;
  def.keep_ground = s.keep_ground ? 1 : 0;
  def.in_place = s.in_place;
  def.keep_travel = s.keep_travel ? 1 : 0;
  if (s.coarse_fps >= 0.0) def.coarse_fps = s.coarse_fps;
  if (s.given_offset) {
    def.offset_from_reference = 0;
    def.cyclic_yaw = s.yaw_deg * 3.14159265358979323846 / 180.0;
    def.cyclic_translation[0] = s.dx;
    def.cyclic_translation[2] = s.dz;
  }
  def.range_start = s.range.start;
  def.range_end = s.range.end;
  applySolveSettings(s, def.settings, false);
  setSchedule(s.schedule, def.settings);
  def.progress = printProgress;
  def.progress_user_data = const_cast<SolveOptions*>(&s);
}

void fillEditDef(const SolveOptions& s, const EditParameters& edit, poise_edit_def& def) {
  poise_edit_def_default(&def);
  def.slope_deg = edit.slope_deg;
  def.heading_deg = edit.heading_deg;
  def.stride_m = edit.stride_m;
  def.frames = edit.frames;
  // The edit continues the start's solve, which these options made.
  def.settings.method = s.method;
  def.settings.scaling = s.scaling ? 1 : 0;
  applySolveSettings(s, def.settings);
  setSchedule(s.increment_schedule, def.settings);
  def.progress = printProgress;
  def.progress_user_data = const_cast<SolveOptions*>(&s);
}

void fillTransitionDef(const SolveOptions& s, const TransitionSettings& t, const TimeRange& a, const TimeRange& b,
                       poise_transition_def& def) {
  poise_transition_def_default(&def);
  def.a_start = a.start;
  def.a_end = a.end;
  def.b_start = b.start;
  def.b_end = b.end;
  if (t.gap_frames > 0) def.gap_frames = t.gap_frames;
  if (t.blend > 0.0) def.blend_steepness = t.blend;
  applySolveSettings(s, def.settings);
  setSchedule(s.schedule, def.settings);
  def.progress = printProgress;
  def.progress_user_data = const_cast<SolveOptions*>(&s);
}

poise_validate_def validateDef(const RagdollSettings& settings) {
  poise_validate_def d;
  poise_validate_def_default(&d);
  if (settings.cycles > 0) d.cycles = settings.cycles;
  if (settings.substeps > 0) d.substeps = settings.substeps;
  if (settings.pd_hz >= 0.0) d.pd_frequency_hz = settings.pd_hz;
  if (settings.no_self_collision) d.self_collision = 0;
  if (settings.controller >= 0) d.controller = settings.controller;
  return d;
}

}  // namespace poise_cli
