// Versions and status names.
#include "poise.h"

extern "C" {

POISE_API uint32_t poise_version(void) { return POISE_HEADER_VERSION; }

POISE_API const char* poise_version_string(void) {
#define POISE_STR2(x) #x
#define POISE_STR(x) POISE_STR2(x)
  return POISE_STR(POISE_VERSION_MAJOR) "." POISE_STR(POISE_VERSION_MINOR) "." POISE_STR(POISE_VERSION_PATCH);
}

POISE_API poise_status poise_check_version(uint32_t header_version) {
  const uint32_t lib = POISE_HEADER_VERSION;
  if (POISE_VERSION_GET_MAJOR(header_version) != POISE_VERSION_GET_MAJOR(lib)) return POISE_ERROR_VERSION_MISMATCH;
  if (POISE_VERSION_GET_MINOR(header_version) > POISE_VERSION_GET_MINOR(lib)) return POISE_ERROR_VERSION_MISMATCH;
  // Before 1.0 a minor may change the ABI (0.2 nested the solve settings in every def).
  if (POISE_VERSION_GET_MAJOR(lib) == 0 && POISE_VERSION_GET_MINOR(header_version) != POISE_VERSION_GET_MINOR(lib))
    return POISE_ERROR_VERSION_MISMATCH;
  return POISE_OK;
}

POISE_API const char* poise_status_name(poise_status s) {
  switch (s) {
    case POISE_OK: return "POISE_OK";
    case POISE_ERROR_INVALID_ARGUMENT: return "POISE_ERROR_INVALID_ARGUMENT";
    case POISE_ERROR_INVALID_HANDLE: return "POISE_ERROR_INVALID_HANDLE";
    case POISE_ERROR_STRUCT_SIZE: return "POISE_ERROR_STRUCT_SIZE";
    case POISE_ERROR_VERSION_MISMATCH: return "POISE_ERROR_VERSION_MISMATCH";
    case POISE_ERROR_FILE_NOT_FOUND: return "POISE_ERROR_FILE_NOT_FOUND";
    case POISE_ERROR_IMPORT_FAILED: return "POISE_ERROR_IMPORT_FAILED";
    case POISE_ERROR_NO_ANIMATION: return "POISE_ERROR_NO_ANIMATION";
    case POISE_ERROR_NOT_HUMANOID: return "POISE_ERROR_NOT_HUMANOID";
    case POISE_ERROR_IO: return "POISE_ERROR_IO";
    case POISE_ERROR_OUT_OF_RANGE: return "POISE_ERROR_OUT_OF_RANGE";
    case POISE_ERROR_BUFFER_TOO_SMALL: return "POISE_ERROR_BUFFER_TOO_SMALL";
    case POISE_ERROR_SOLVER_FAILED: return "POISE_ERROR_SOLVER_FAILED";
    case POISE_ERROR_CANCELLED: return "POISE_ERROR_CANCELLED";
    case POISE_ERROR_OUT_OF_MEMORY: return "POISE_ERROR_OUT_OF_MEMORY";
    case POISE_ERROR_UNAVAILABLE: return "POISE_ERROR_UNAVAILABLE";
    case POISE_ERROR_INTERNAL: return "POISE_ERROR_INTERNAL";
    default: return "POISE_ERROR_UNKNOWN";
  }
}

}  // extern "C"
