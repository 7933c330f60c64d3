// `poise version` (and `poise --version`): the library's version, from the C API.
#include <cstdio>

#include "command_table.hpp"
#include "poise.h"

namespace poise_cli {
namespace {

int runVersion(const Invocation& inv) {
  if (!inv.positionals.empty()) return usageError(inv, "no arguments");
  std::printf("poise %s\n", poise_version_string());
  return 0;
}

}  // namespace

const Command kVersionCommand = {
    "version", "print the library version", "version", "Print the version of the Poise library this program runs with.\n",
    {}, runVersion};

}  // namespace poise_cli
