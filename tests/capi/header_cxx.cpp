// Compiles the public header as C++ and makes one call through it.
#include "poise.h"

int main() { return poise_check_version(POISE_HEADER_VERSION) == POISE_OK ? 0 : 1; }
