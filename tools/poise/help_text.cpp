#include "help_text.hpp"

#include <cstdio>

#include "command_table.hpp"

namespace poise_cli {

namespace {

const char* kEveryCommand =
    "\n"
    "--import-in-process (any command, before or after it) reads input files inside this\n"
    "process; by default each is read in a child process, poise-import-worker, so that a\n"
    "file reader that crashes or hangs on a broken file fails that file only (reading it\n"
    "costs a process start more; docs/ARCHITECTURE.md, \"Import in a child process\").\n"
    "\n"
    "exit codes:\n"
    "  0  done: every clip solved (clean, batch), or the command succeeded\n"
    "  1  a file could not be processed or a solve did not reach an optimum (its report is\n"
    "     still written, with its status); batch: at least one clip failed\n"
    "  2  bad usage: unknown command or option, bad or missing value, missing argument,\n"
    "     unreadable IN_DIR\n"
    "  130  batch: interrupted (SIGINT/SIGTERM); clips not run are listed as interrupted\n";

}  // namespace

std::string programHelp() {
  std::string text = "usage: poise <command> [options]   (poise <command> --help: its options)\n\ncommands:\n";
  for (const Command* command : commandTable())
    text += std::string("  ") + command->synopsis + "\n        " + command->summary + "\n";
  return text + kEveryCommand;
}

int unknownCommand(const std::string& name) {
  std::fprintf(stderr, "poise: unknown command: %s (poise --help lists the commands)\n", name.c_str());
  return 2;
}

}  // namespace poise_cli
