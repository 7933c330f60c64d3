// `poise help [COMMAND]` (and `poise --help`): the list of commands, generated from the
// command table, or one command's help.
#include <cstdio>
#include <cstring>

#include "command_table.hpp"
#include "help_text.hpp"

namespace poise_cli {
namespace {

int runHelp(const Invocation& inv) {
  if (inv.positionals.empty()) {
    std::fputs(programHelp().c_str(), stdout);
    return 0;
  }
  if (inv.positionals.size() > 1) return usageError(inv, "one command at most");
  const Command* command = findCommand(inv.positionals[0]);
  if (!command) return unknownCommand(inv.positionals[0]);
  std::fputs(commandHelp(*command).c_str(), stdout);
  return 0;
}

}  // namespace

const Command kHelpCommand = {
    "help", "print this list, or a command's options", "help [COMMAND]",
    "Print the list of commands, or COMMAND's usage and options (as poise COMMAND --help).\n", {}, runHelp};

}  // namespace poise_cli
