// The command line of one `poise` command: its option table (groups of options, shared groups
// defined once), the parser that refuses any option not in the table, and strict readers of
// the values given.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace poise_cli {

struct OptionSpec {
  const char* name;        // "--max-iterations"
  const char* alias;       // "-o", or nullptr
  const char* value_name;  // "N"; nullptr: a flag without a value
  const char* help;        // one line
};

struct OptionGroup {
  const char* title;  // "solve", "input", ...
  std::vector<OptionSpec> options;
};

struct Invocation;

struct Command {
  const char* name;
  const char* summary;   // one line, in `poise --help`
  const char* synopsis;  // "clean [IN] [options]"
  const char* description;
  std::vector<const OptionGroup*> options;
  int (*run)(const Invocation&);
  // Options this command refuses with a reason of their own (taken by a related command).
  std::vector<std::pair<const char*, const char*>> refusal_reasons = {};
};

struct GivenOption {
  const OptionSpec* spec;
  std::string value;          // empty for a flag
  size_t positionals_before;  // how many positional arguments came before it
};

// One parsed command line: what was given, in order, each option found in the command's table.
struct Invocation {
  const Command* command = nullptr;
  std::vector<std::string> positionals;
  std::vector<GivenOption> options;
  bool import_in_process = false;  // global: files are read in a child process otherwise

  bool has(const char* name) const;
  // The last value given for the option, or nullptr when it was not given.
  const std::string* last(const char* name) const;
};

// The global option any command takes, before or after its name.
extern const char* const kImportInProcess;

// Parses args (everything after the command's name) against the command's table. On bad usage
// prints "poise: COMMAND: ..." with a hint and returns false.
bool parseInvocation(const Command& command, const std::vector<std::string>& args, Invocation& out);

// Prints "poise: COMMAND: what (see poise COMMAND --help)" to stderr; returns 2, the exit code
// of bad usage.
int usageError(const Invocation& inv, const std::string& what);
int usageError(const Command& command, const std::string& what);
// The same, for the readers of values: returns false.
bool badValue(const Invocation& inv, const std::string& what);

// `poise COMMAND --help`: the synopsis, the description and the option table.
std::string commandHelp(const Command& command);

// Strict parsing: the whole string is the number, and it is finite.
bool parseNumber(const std::string& text, double& out);
bool parseInteger(const std::string& text, int& out);
// Comma-separated positive numbers, at most max_count of them.
bool parseNumberList(const std::string& text, size_t max_count, std::vector<double>& out);

// Readers of a given option's value: true when it was not given (out untouched) or parsed;
// false, after a usage error naming the option, when the value is not one.
bool readNumber(const Invocation& inv, const char* name, double& out);
bool readNonNegative(const Invocation& inv, const char* name, double& out);  // weights, separations
bool readInteger(const Invocation& inv, const char* name, int min, int max, int& out);
bool readString(const Invocation& inv, const char* name, std::string& out);

}  // namespace poise_cli
