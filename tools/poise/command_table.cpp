#include "command_table.hpp"

namespace poise_cli {

const std::vector<const Command*>& commandTable() {
  static const std::vector<const Command*> table = {
      &kCleanCommand, &kEditCommand,  &kTransitionCommand, &kRetargetCommand, &kInfoCommand,
      &kValidateCommand, &kBatchCommand, &kWindowSolveCommand, &kWindowJoinCommand, &kVersionCommand, &kHelpCommand};
  return table;
}

const Command* findCommand(const std::string& name) {
  for (const Command* command : commandTable())
    if (name == command->name) return command;
  return nullptr;
}

}  // namespace poise_cli
