// The command line's one table of options and defaults (printed with
// --help and written into every run's EXR header and statistics; README,
// "Defaults"), and the parser that reads argv against it. An option a
// command does not take is an error, as is a value out of its range.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace ps {

struct OptionSpec {
  const char* name;           // "--spp"
  const char* value_name;     // "N"; empty for a flag
  const char* default_value;  // as text; empty: no default (unset)
  const char* commands;       // space-separated commands that take it
  const char* help;           // one line; the paper's value where it has one
};

const std::vector<OptionSpec>& option_table();

// argv after the command word, checked against the table.
struct Args {
  std::string command;
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // every option of the command: given or default

  bool has(const std::string& name) const;     // given, or has a non-empty default
  bool flag(const std::string& name) const;    // a flag that was given
  std::string text(const std::string& name) const;
  long long integer(const std::string& name, long long lo, long long hi) const;
  double real(const std::string& name, double lo, double hi) const;
  // The value, which must be one of `choices` (InputError listing them otherwise).
  std::string choice(const std::string& name, const std::vector<std::string>& choices) const;
};

// Throws InputError for an unknown option, a missing value, or a wrong
// number of positional arguments (`positional_count` of them expected).
Args parse_args(const std::string& command, const std::vector<std::string>& argv, size_t positional_count);

// --help text of one command (usage line, then its rows of the table), or
// of the whole program when command is empty.
std::string help_text(const std::string& command);

}  // namespace ps
