#include "cli/options.h"

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "util/error.h"

namespace ps {

namespace {

bool takes(const Option& o, const std::string& command) {
  std::istringstream words(o.commands);
  std::string w;
  while (words >> w)
    if (w == command) return true;
  return false;
}

const Option* find_option(const std::string& name, const std::string& command) {
  for (const Option* o : kOptionTable)
    if (name == o->name && takes(*o, command)) return o;
  return nullptr;
}

bool is_number(OptionKind kind) {
  return kind == OptionKind::integer || kind == OptionKind::odd_integer || kind == OptionKind::real;
}

// Integers in full; reals in the fewest digits that read back as the same
// double, so a default's text parses to exactly the settings' default.
std::string format_number(OptionKind kind, double v) {
  if (kind != OptionKind::real) return std::to_string(int64_t(v));
  std::ostringstream s;
  for (int digits = 1; digits <= 17; ++digits) {
    s.str("");
    s.precision(digits);
    s << v;
    if (std::strtod(s.str().c_str(), nullptr) == v) break;
  }
  return s.str();
}

// The default as the command line would spell it ("" for none).
std::string default_text(const Option& o) {
  if (is_number(o.kind)) return format_number(o.kind, o.number);
  if (o.kind == OptionKind::choice) return o.choices[size_t(o.number)];
  return o.text;
}

std::string method_list(MethodSet methods) {
  if (methods == kEveryMethod) return "every method";
  std::string list;
  for (size_t i = 0; i < kMethodNames.size(); ++i)
    if (methods & (1u << i)) list += (list.empty() ? "" : " ") + std::string(kMethodNames[i]);
  return list;
}

std::string choice_list(const Option& o) {
  std::string list;
  for (const char* c : o.choices)
    if (c) list += (list.empty() ? "" : ", ") + std::string(c);
  return list;
}

bool has_two_ranges(const Option& o) { return o.ranges[1].methods != 0; }

// The range that applies to `method`; a command without --method (method
// 0) takes the values every method allows, the ranges' intersection.
OptionRange range_for(const Option& o, MethodSet method) {
  if (method == 0) {
    OptionRange all = o.ranges[0];
    for (const OptionRange& r : o.ranges) {
      if (!r.methods) continue;
      all.lo = std::max(all.lo, r.lo);
      all.hi = std::min(all.hi, r.hi);
    }
    return all;
  }
  for (const OptionRange& r : o.ranges)
    if (r.methods & method) return r;
  return o.ranges[0];
}

std::string range_text(const Option& o, const OptionRange& r) {
  return "[" + format_number(o.kind, r.lo) + ", " + format_number(o.kind, r.hi) + "]";
}

// Throws InputError when `value` is not a value of `o` for `method`; else
// returns what is recorded (the EXR header, --stats): a number in one
// spelling of the value it parsed to (`--seed 01`, `+1` and ` 1` all read
// 1, and compare's same-seed guard compares this text), anything else as given.
std::string checked_value(const Option& o, const std::string& value, MethodSet method) {
  const std::string name = o.name;
  if (o.kind == OptionKind::choice) {
    for (const char* c : o.choices)
      if (c && value == c) return value;
    throw InputError(name + ": unknown value '" + value + "' (" + choice_list(o) + ")");
  }
  // A file name given empty (`--stats=`, `--stats ""`) would switch the
  // output off without a word: refused.
  if (o.kind == OptionKind::text && value.empty()) throw InputError(name + " needs a value " + o.value_name + ", got ''");
  if (!is_number(o.kind)) return value;
  const OptionRange r = range_for(o, method);
  bool inside = false;
  char* end = nullptr;
  std::string canonical;
  if (o.kind == OptionKind::real) {
    double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError(name + ": expected a finite number, got '" + value + "'");
    inside = (v >= r.lo && v <= r.hi) || (o.zero_is_automatic && v == 0);
    canonical = format_number(o.kind, v + 0.0);  // + 0.0: -0 reads 0
  } else {
    errno = 0;
    long long v = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || errno == ERANGE)
      throw InputError(name + ": expected a whole number, got '" + value + "'");
    inside = v >= int64_t(r.lo) && v <= int64_t(r.hi);  // every bound is a whole double (option_table.h)
    if (inside && o.kind == OptionKind::odd_integer && v % 2 == 0)
      throw InputError(name + ": " + value + " is even; it must be odd");
    canonical = std::to_string(v);
  }
  if (!inside) {
    std::string which;
    if (has_two_ranges(o)) {
      for (size_t i = 0; i < kMethodNames.size(); ++i)
        if (method == (1u << i)) which = std::string(" for --method ") + kMethodNames[i];
    }
    throw InputError(name + ": " + value + " is out of range " + range_text(o, r) + which +
                     (o.zero_is_automatic ? " (or 0: automatic)" : ""));
  }
  return canonical;
}

// The help's second line of a row: [default], the values allowed and, for
// render, the methods that read it.
std::string values_text(const Option& o, const std::string& command) {
  std::string s;
  if (o.kind == OptionKind::flag) {
    s = "a flag";
  } else {
    const std::string d = default_text(o);
    s = "[" + (d.empty() ? std::string("none") : d) + "]";
  }
  if (o.kind == OptionKind::choice) s += " one of " + choice_list(o);
  if (is_number(o.kind)) {
    s += o.kind == OptionKind::real ? " a number" : o.kind == OptionKind::odd_integer ? " an odd whole number" : " a whole number";
    if (o.zero_is_automatic) s += ", 0 or";
    if (!takes(option::method, command)) s += " in " + range_text(o, range_for(o, 0));
    for (const OptionRange& r : o.ranges) {
      if (!r.methods || !takes(option::method, command)) continue;
      if (&r != &o.ranges[0]) s += ",";
      s += " in " + range_text(o, r);
      if (has_two_ranges(o)) s += " for " + method_list(r.methods);
    }
  }
  if (takes(option::method, command)) s += "; read by " + method_list(o.methods);
  return s;
}

std::string usage_line(const std::string& command) {
  if (command == "render") return "photonshoot render SCENE.gltf [options]";
  if (command == "trace-rays") return "photonshoot trace-rays SCENE.gltf IN.rays OUT.hits [options]";
  if (command == "trace-photons")
    return "photonshoot trace-photons SCENE.gltf IN.u OUT.photons [options]";
  if (command == "compare")
    return "photonshoot compare REFERENCE.exr TEST.exr [options], or compare A1.exr A2.exr ... -- B1.exr B2.exr ... "
           "[options]";
  if (command == "info") return "photonshoot info SCENE.gltf [options]";
  return "photonshoot COMMAND ...";
}

}  // namespace

const std::string& Args::value_of(const Option& o) const {
  auto it = values.find(o.name);
  if (it == values.end())
    throw std::logic_error(command + " reads " + o.name + ", which the option table does not give it" +
                           (method ? " for --method " + values.at(option::method.name) : std::string()));
  read_.insert(o.name);
  return it->second;
}

bool Args::given(const Option& o) const { return given_.count(o.name) > 0; }

bool Args::has(const Option& o) const { return !value_of(o).empty(); }

bool Args::flag(const Option& o) const { return has(o); }

std::string Args::text(const Option& o) const { return value_of(o); }

int64_t Args::integer(const Option& o) const { return std::strtoll(value_of(o).c_str(), nullptr, 10); }

double Args::real(const Option& o) const { return std::strtod(value_of(o).c_str(), nullptr); }

int Args::choice_index(const Option& o) const {
  const std::string& v = value_of(o);
  for (size_t i = 0; i < o.choices.size(); ++i)
    if (o.choices[i] && v == o.choices[i]) return int(i);
  throw std::logic_error(std::string(o.name) + ": '" + v + "' is not a choice");
}

std::vector<std::string> Args::unread() const {
  std::vector<std::string> names;
  for (const auto& [name, value] : values)
    if (!read_.count(name)) names.push_back(name);
  return names;
}

Args parse_args(const std::string& command, const std::vector<std::string>& argv, size_t positional_count) {
  Args args;
  args.command = command;
  std::map<std::string, std::string> given;
  std::vector<const Option*> given_order;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.empty() || a[0] != '-' || (a == kSetSeparator && command == "compare")) {
      args.positional.push_back(a);
      continue;
    }
    std::string name = a, value;
    const size_t eq = a.find('=');
    const bool inline_value = a.compare(0, 2, "--") == 0 && eq != std::string::npos;
    if (inline_value) {
      name = a.substr(0, eq);
      value = a.substr(eq + 1);
    }
    const Option* o = find_option(name, command);
    if (!o) throw InputError(command + ": unknown option " + name + " (see photonshoot " + command + " --help)");
    if (given.count(name)) throw InputError(name + " is given twice");
    if (o->kind == OptionKind::flag) {
      if (inline_value) throw InputError(name + " takes no value");
      value = "1";
    } else if (!inline_value) {
      if (i + 1 >= argv.size()) throw InputError(name + " needs a value " + o->value_name);
      value = argv[++i];
    }
    given[name] = value;
    given_order.push_back(o);
    args.given_.insert(name);
  }
  const auto separator = std::find(args.positional.begin(), args.positional.end(), kSetSeparator);
  if (separator != args.positional.end()) {
    if (separator == args.positional.begin() || separator + 1 == args.positional.end() ||
        std::find(separator + 1, args.positional.end(), kSetSeparator) != args.positional.end())
      throw InputError(command + ": one -- between two sets of images, each of one or more; usage: " +
                       usage_line(command));
  } else if (args.positional.size() != positional_count) {
    throw InputError(command + ": expected " + std::to_string(positional_count) + " argument(s), got " +
                     std::to_string(args.positional.size()) + "; usage: " + usage_line(command));
  }
  // render: the method decides which options are read.
  if (takes(option::method, command)) {
    auto m = given.find(option::method.name);
    const std::string method = m != given.end() ? m->second : default_text(option::method);
    checked_value(option::method, method, 0);
    for (size_t i = 0; i < kMethodNames.size(); ++i)
      if (method == kMethodNames[i]) args.method = 1u << i;
    for (const Option* o : given_order)
      if (!(o->methods & args.method))
        throw InputError(std::string(o->name) + ": --method " + method + " does not read it (read by " +
                         method_list(o->methods) + ")");
  }
  for (const Option* o : kOptionTable) {
    if (!takes(*o, command) || (args.method && !(o->methods & args.method))) continue;
    auto g = given.find(o->name);
    const std::string value = g != given.end() ? g->second : default_text(*o);
    args.values[o->name] = g != given.end() || !value.empty() ? checked_value(*o, value, args.method) : value;
  }
  // --paper: the published choices (kPaperChoices) for the options the
  // method reads; one given explicitly with another value contradicts it.
  if (given.count(option::paper.name)) {
    for (const VariantChoice& c : kPaperChoices) {
      if (!(c.methods & args.method)) continue;
      const std::string name = c.option->name;
      auto g = given.find(name);
      if (g != given.end() && g->second != c.value)
        throw InputError("--paper sets " + name + " " + c.value + ", so " + name + " " + g->second + " contradicts it");
      args.values[name] = c.value;
    }
  }
  return args;
}

std::string help_text(const std::string& command) {
  std::ostringstream out;
  if (command.empty()) {
    out << "photonshoot " << PHOTONSHOOT_VERSION
        << ": stochastic progressive photon mapping with Metropolis photon shooting (reference implementation)\n\n"
        << "commands:\n"
        << "  render         render a glTF scene to EXR (+ PNG preview)\n"
        << "  trace-rays     trace a .rays file, write a .hits file (notes/formats.md)\n"
        << "  trace-photons  trace the photon paths of a .u file (or of a UPS pass: --write-u), write their\n"
        << "                 deposits to a .photons file (notes/formats.md)\n"
        << "  compare        error metrics of an EXR against a reference EXR\n"
        << "  info           what a scene holds: triangles, materials, emitters, camera\n\n"
        << "photonshoot COMMAND --help shows a command's options, defaults and ranges.\n"
        << "exit status: 0 success, 1 failed run, 2 bad input or bad arguments\n";
    return out.str();
  }
  out << "usage: " << usage_line(command) << "\n";
  bool any = false;
  for (const Option* o : kOptionTable) {
    if (!takes(*o, command)) continue;
    if (!any)
      out << "\noptions (under each: [default], the values allowed"
          << (takes(option::method, command) ? ", the methods that read it" : "") << "):\n";
    any = true;
    std::string left = std::string(o->name) + (o->value_name[0] ? std::string(" ") + o->value_name : "");
    out << "  " << left;
    for (size_t pad = left.size(); pad < 22; ++pad) out << ' ';
    out << o->help << "\n" << std::string(24, ' ') << values_text(*o, command) << "\n";
  }
  return out.str();
}

}  // namespace ps
