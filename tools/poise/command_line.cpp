#include "command_line.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace poise_cli {

const char* const kImportInProcess = "--import-in-process";

bool Invocation::has(const char* name) const { return last(name) != nullptr; }

const std::string* Invocation::last(const char* name) const {
  const std::string* found = nullptr;
  for (const GivenOption& given : options)
    if (std::strcmp(given.spec->name, name) == 0) found = &given.value;
  return found;
}

namespace {

const OptionSpec* findOption(const Command& command, const std::string& word) {
  for (const OptionGroup* group : command.options)
    for (const OptionSpec& spec : group->options)
      if (word == spec.name || (spec.alias && word == spec.alias)) return &spec;
  return nullptr;
}

const char* refusalReason(const Command& command, const std::string& word) {
  for (const auto& reason : command.refusal_reasons)
    if (word == reason.first) return reason.second;
  return nullptr;
}

}  // namespace

int usageError(const Command& command, const std::string& what) {
  std::fprintf(stderr, "poise: %s: %s (see poise %s --help)\n", command.name, what.c_str(), command.name);
  return 2;
}

int usageError(const Invocation& inv, const std::string& what) { return usageError(*inv.command, what); }

bool badValue(const Invocation& inv, const std::string& what) {
  usageError(inv, what);
  return false;
}

bool parseInvocation(const Command& command, const std::vector<std::string>& args, Invocation& out) {
  out.command = &command;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word == kImportInProcess) {
      out.import_in_process = true;
      continue;
    }
    if (word.size() < 2 || word[0] != '-') {  // "-" alone is a positional (a file name)
      out.positionals.push_back(word);
      continue;
    }
    const OptionSpec* spec = findOption(command, word);
    if (!spec) {
      const char* reason = refusalReason(command, word);
      usageError(command, "unknown option " + word + (reason ? std::string(": ") + reason : std::string()));
      return false;
    }
    GivenOption given{spec, std::string(), out.positionals.size()};
    if (spec->value_name) {
      if (i + 1 >= args.size()) {
        usageError(command, std::string(spec->name) + " needs a value, " + spec->value_name);
        return false;
      }
      given.value = args[++i];
    }
    out.options.push_back(given);
  }
  return true;
}

namespace {

// Words of `text` in lines of at most `width` characters, each after `indent` spaces but the first.
std::string wrapped(const std::string& text, size_t indent, size_t width) {
  std::string out, line;
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t space = std::min(text.find(' ', pos), text.size());
    const std::string word = text.substr(pos, space - pos);
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    pos = space + 1;
  }
  return out + line;
}

}  // namespace

std::string commandHelp(const Command& command) {
  std::string text = std::string("usage: poise ") + command.synopsis + "\n\n" + command.description;
  const size_t column = 32, width = 100;
  for (const OptionGroup* group : command.options) {
    if (!group->title) continue;  // internal options, given by poise to itself
    text += std::string("\n") + group->title + " options:\n";
    for (const OptionSpec& spec : group->options) {
      std::string left = std::string("  ") + (spec.alias ? std::string(spec.alias) + ", " : std::string()) + spec.name;
      if (spec.value_name) left += std::string(" ") + spec.value_name;
      left += left.size() + 2 <= column ? std::string(column - left.size(), ' ') : "\n" + std::string(column, ' ');
      text += left + wrapped(spec.help, column, width) + "\n";
    }
  }
  text += std::string("\n") + kImportInProcess + ": read input files inside this process (any command; see poise --help)\n";
  return text;
}

bool parseNumber(const std::string& text, double& out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (!end || *end || !std::isfinite(value)) return false;
  out = value;
  return true;
}

bool parseInteger(const std::string& text, int& out) {
  double value;
  if (!parseNumber(text, value) || value != std::floor(value) || std::abs(value) > 1e9) return false;
  out = static_cast<int>(value);
  return true;
}

bool parseNumberList(const std::string& text, size_t max_count, std::vector<double>& out) {
  std::vector<double> list;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t comma = std::min(text.find(',', pos), text.size());
    double x;
    if (!parseNumber(text.substr(pos, comma - pos), x) || !(x > 0.0) || list.size() >= max_count) return false;
    list.push_back(x);
    pos = comma + 1;
  }
  out = list;
  return true;
}

bool readNumber(const Invocation& inv, const char* name, double& out) {
  const std::string* value = inv.last(name);
  if (!value) return true;
  if (parseNumber(*value, out)) return true;
  return badValue(inv, std::string(name) + " takes a finite number, not '" + *value + "'");
}

bool readNonNegative(const Invocation& inv, const char* name, double& out) {
  double value = 0.0;
  if (!inv.has(name)) return true;
  if (!readNumber(inv, name, value)) return false;
  // A negative weight would otherwise read as "the default".
  if (value < 0.0) return badValue(inv, std::string(name) + " must be >= 0");
  out = value;
  return true;
}

bool readInteger(const Invocation& inv, const char* name, int min, int max, int& out) {
  const std::string* value = inv.last(name);
  if (!value) return true;
  int n = 0;
  if (parseInteger(*value, n) && n >= min && n <= max) {
    out = n;
    return true;
  }
  return badValue(inv, std::string(name) + " takes a whole number from " + std::to_string(min) + " to " +
                          std::to_string(max) + ", not '" + *value + "'");
}

bool readString(const Invocation& inv, const char* name, std::string& out) {
  if (const std::string* value = inv.last(name)) out = *value;
  return true;
}

}  // namespace poise_cli
