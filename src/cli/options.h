// The parser that reads argv against the one table of options
// (util/option_table.h) and the --help text printed from it. Refused with
// InputError (exit 2): an unknown option or dash word, an option given
// twice, an option the command does not take or the chosen --method does
// not read, a value of the wrong kind or out of its range, a wrong number
// of positional arguments.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "util/option_table.h"
#include "util/tier.h"

namespace ps {

// argv after the command word, checked against the table.
struct Args {
  std::string command;
  MethodSet method = 0;  // render: the chosen method's bit; other commands: 0
  std::vector<std::string> positional;
  // Every option the command (render: the method) reads, given or default;
  // what the EXR header and --stats record: numbers in one spelling of the
  // value they parsed to ("01" is "1", "1e-3" is "0.001"), the rest as given.
  std::map<std::string, std::string> values;

  // Each accessor reads an option of `values` (std::logic_error for one the
  // table says this command or method does not read) and marks it read.
  bool given(const Option& o) const;  // on the command line (does not mark it read)
  bool has(const Option& o) const;   // given, or has a non-empty default
  bool flag(const Option& o) const;  // a flag that was given
  std::string text(const Option& o) const;
  int64_t integer(const Option& o) const;
  double real(const Option& o) const;
  // A choice as the enum that lists the choices in the table's order.
  template <class Enum>
  Enum choice(const Option& o) const {
    return Enum(choice_index(o));
  }

  // Options of `values` no accessor has read: the command ignored them
  // although the table says it reads them (main treats any as a bug).
  std::vector<std::string> unread() const;

 private:
  int choice_index(const Option& o) const;
  const std::string& value_of(const Option& o) const;
  mutable std::set<std::string> read_;
  std::set<std::string> given_;
  friend Args parse_args(const std::string&, const std::vector<std::string>&, size_t);
};

// --plain: the tier of the structures a command runs on (util/tier.h).
inline Tier tier_of(const Args& args) { return args.flag(option::plain) ? Tier::plain : Tier::fast; }

// compare's two sets of images, A1 ... -- B1 ...: the bare -- stays in
// `positional` between them (and then any count of arguments is taken).
inline constexpr const char* kSetSeparator = "--";

// Throws InputError as listed above (`positional_count` arguments expected).
Args parse_args(const std::string& command, const std::vector<std::string>& argv, size_t positional_count);

// --help text of one command (usage line, then its rows of the table with
// default, range or choices and, for render, the methods that read each),
// or of the whole program when command is empty.
std::string help_text(const std::string& command);

}  // namespace ps
