// The `poise` command: the asset-pipeline face of Poise. It uses only the public C API, so
// everything it can do an engine plugin can do too. This file only dispatches: each command,
// with its options and help, is in its own file, listed in command_table.cpp.
#include <cstdio>
#include <string>
#include <vector>

#include "../common/openblas_kernel.hpp"
#include "command_table.hpp"
#include "help_text.hpp"
#include "poise.h"

int main(int argc, char** argv) {
  using namespace poise_cli;
  poise_tools::useFastOpenBlasKernel(argv);
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) {
    std::fprintf(stderr, "poise: library %s does not match this program's header\n", poise_version_string());
    return 1;
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  // --import-in-process is global: given before the command, it goes among the command's options.
  if (args.size() > 1 && args[0] == kImportInProcess) std::swap(args[0], args[1]);
  if (args.empty()) {
    std::fputs(programHelp().c_str(), stderr);
    return 2;
  }
  const std::string& name = args[0];
  if (name == "--help" || name == "-h") args[0] = "help";
  if (name == "--version") args[0] = "version";
  const Command* command = findCommand(args[0]);
  if (!command) return unknownCommand(args[0]);
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const std::string& word : rest)
    if (word == "--help" || word == "-h") {
      std::fputs(commandHelp(*command).c_str(), stdout);
      return 0;
    }
  Invocation inv;
  if (!parseInvocation(*command, rest, inv)) return 2;
  return command->run(inv);
}
