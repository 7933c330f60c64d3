// `poise --help`: the commands and their summaries from the command table, and what holds for
// every command (the global option, the exit codes).
#pragma once
#include <string>

namespace poise_cli {

std::string programHelp();

// Prints "poise: unknown command: NAME" and a hint to stderr; returns 2.
int unknownCommand(const std::string& name);

}  // namespace poise_cli
