// The one table of `poise`'s commands: each defined in its own file, listed here in the order
// `poise --help` shows them.
#pragma once
#include <string>
#include <vector>

#include "command_line.hpp"

namespace poise_cli {

extern const Command kCleanCommand;
extern const Command kEditCommand;
extern const Command kTransitionCommand;
extern const Command kRetargetCommand;
extern const Command kInfoCommand;
extern const Command kValidateCommand;
extern const Command kBatchCommand;
extern const Command kWindowSolveCommand;
extern const Command kWindowJoinCommand;
extern const Command kVersionCommand;
extern const Command kHelpCommand;

const std::vector<const Command*>& commandTable();

// nullptr when there is no such command.
const Command* findCommand(const std::string& name);

}  // namespace poise_cli
