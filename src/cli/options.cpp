#include "cli/options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "util/error.h"

namespace ps {

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = {
      {"--method", "NAME", "pt", "render",
       "pt (path-traced reference); SPPM with ups (uniform photon shooting), rapt, or ours (the paper's method); eyelight (preview)"},
      {"--spp", "N", "16", "render", "pt: paths per pixel"},
      {"--iterations", "N", "16", "render", "sppm: iterations (eye pass + photon pass each)"},
      {"--seconds", "T", "0", "render", "sppm: stop after T seconds of rendering (0: no time limit)"},
      {"--photons", "N", "50000", "render", "sppm: photon paths per pass (paper: Door 200K, Dark Room 100K, Cornell 50K)"},
      {"--alpha", "A", "0.7", "render", "sppm: alpha of Eq. (1), (2), (13) (paper: 0.7)"},
      {"--radius", "R", "0", "render", "sppm: initial radius R_0 in metres (0: four pixel footprints)"},
      {"--radius-rule", "RULE", "kz", "render", "sppm: kz (Eq. (13), as the paper renders) or ppm (Eq. (2))"},
      {"--reference", "REF.exr", "", "render", "sppm: write RMSE/relMSE per checkpoint (iterations 1, 2, 4, ...) to OUT.convergence.csv"},
      {"--dump", "DIR", "", "render", "sppm: dump the last iteration's hit points and the per-pixel statistics (notes/formats.md)"},
      {"--exchange", "RULE", "paper", "render", "rapt/ours: replica exchange: paper (a visible uniform path becomes the state, as published) or mh (accepted with min(1, F(y)/F(x)))"},
      {"--normalization", "MODE", "frozen", "render", "ours: f of Eq. (11) frozen after 10 iterations (paper) or running"},
      {"--initial-state", "K", "1", "render", "rapt/ours: 1: first visible uniform path (paper); K > 1: resampled by F among K uniform paths"},
      {"--preprocess-passes", "N", "10", "render", "ours: UPS passes before the maps, pooled into the image (paper: 10)"},
      {"--visibility-radius", "R", "0", "render", "ours: fixed visibility radius r_vis >= R_0 (0: R_0, four pixel footprints; Section 4.3)"},
      {"--delta", "D", "0.3", "render", "ours: delta of Eq. (9) (paper: 0.3)"},
      {"--k", "K", "4", "render", "ours: k of Eq. (9) (paper: 4)"},
      {"--rho-mid", "READING", "mean", "render", "ours: rho_mid of Eq. (9): mean, median or midrange"},
      {"--median-window", "W", "3", "render", "ours: median filter window of the maps, odd (3: 3x3)"},
      {"--width", "W", "256", "render", "image width in pixels"},
      {"--height", "H", "256", "render", "image height in pixels"},
      {"--seed", "S", "1", "render", "random seed: the same seed and arguments give a bit-identical image"},
      {"--max-depth", "D", "16", "render", "scattering events per path at most (pt, eye and photon paths)"},
      {"--camera", "N", "0", "render", "perspective camera of the scene, in node order"},
      {"--out", "FILE.exr", "out/render.exr", "render", "output EXR; the PNG preview lands beside it"},
      {"--exposure", "STOPS", "0", "render", "exposure of the PNG preview, in stops"},
      {"--stats", "FILE.json", "", "render trace-rays", "write counters, timings and every parameter as JSON"},
      {"--quiet", "", "", "render", "no progress line on stderr"},
      {"--diff", "FILE.exr", "", "compare", "also write |B - A| per channel as an EXR (and PNG preview)"},
  };
  return table;
}

namespace {

bool takes(const OptionSpec& spec, const std::string& command) {
  std::istringstream words(spec.commands);
  std::string w;
  while (words >> w)
    if (w == command) return true;
  return false;
}

const OptionSpec* find_option(const std::string& name, const std::string& command) {
  for (const OptionSpec& spec : option_table())
    if (name == spec.name && takes(spec, command)) return &spec;
  return nullptr;
}

std::string usage_line(const std::string& command) {
  if (command == "render") return "photonshoot render SCENE.gltf [options]";
  if (command == "trace-rays") return "photonshoot trace-rays SCENE.gltf IN.rays OUT.hits [options]";
  if (command == "compare") return "photonshoot compare REFERENCE.exr TEST.exr [options]";
  if (command == "info") return "photonshoot info SCENE.gltf";
  return "photonshoot COMMAND ...";
}

}  // namespace

bool Args::has(const std::string& name) const {
  auto it = values.find(name);
  return it != values.end() && !it->second.empty();
}

bool Args::flag(const std::string& name) const { return has(name); }

std::string Args::text(const std::string& name) const {
  auto it = values.find(name);
  return it == values.end() ? std::string() : it->second;
}

long long Args::integer(const std::string& name, long long lo, long long hi) const {
  std::string s = text(name);
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE)
    throw InputError(name + ": expected a whole number, got '" + s + "'");
  if (v < lo || v > hi)
    throw InputError(name + ": " + s + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

double Args::real(const std::string& name, double lo, double hi) const {
  std::string s = text(name);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(name + ": expected a finite number, got '" + s + "'");
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << name << ": " << s << " is out of range [" << lo << ", " << hi << "]";
    throw InputError(msg.str());
  }
  return v;
}

std::string Args::choice(const std::string& name, const std::vector<std::string>& choices) const {
  std::string v = text(name), list;
  for (const std::string& c : choices) {
    if (v == c) return v;
    list += (list.empty() ? "" : ", ") + c;
  }
  throw InputError(name + ": unknown value '" + v + "' (" + list + ")");
}

Args parse_args(const std::string& command, const std::vector<std::string>& argv, size_t positional_count) {
  Args args;
  args.command = command;
  for (const OptionSpec& spec : option_table())
    if (takes(spec, command)) args.values[spec.name] = spec.default_value;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a, value;
      size_t eq = a.find('=');
      bool inline_value = eq != std::string::npos;
      if (inline_value) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
      }
      const OptionSpec* spec = find_option(name, command);
      if (!spec) throw InputError(command + ": unknown option " + name + " (see photonshoot " + command + " --help)");
      if (spec->value_name[0] == '\0') {
        if (inline_value) throw InputError(name + " takes no value");
        value = "1";
      } else if (!inline_value) {
        if (i + 1 >= argv.size()) throw InputError(name + " needs a value " + spec->value_name);
        value = argv[++i];
      }
      args.values[name] = value;
    } else {
      args.positional.push_back(a);
    }
  }
  if (args.positional.size() != positional_count) {
    throw InputError(command + ": expected " + std::to_string(positional_count) + " argument(s), got " +
                     std::to_string(args.positional.size()) + "; usage: " + usage_line(command));
  }
  return args;
}

std::string help_text(const std::string& command) {
  std::ostringstream out;
  if (command.empty()) {
    out << "photonshoot " << PHOTONSHOOT_VERSION
        << ": stochastic progressive photon mapping with Metropolis photon shooting (reference implementation)\n\n"
        << "commands:\n"
        << "  render      render a glTF scene to EXR (+ PNG preview)\n"
        << "  trace-rays  trace a .rays file, write a .hits file (conventions/rays-hits.md)\n"
        << "  compare     error metrics of an EXR against a reference EXR\n"
        << "  info        what a scene holds: triangles, materials, emitters, camera\n\n"
        << "photonshoot COMMAND --help shows a command's options and defaults.\n"
        << "exit status: 0 success, 1 failed run, 2 bad input or bad arguments\n";
    return out.str();
  }
  out << "usage: " << usage_line(command) << "\n\noptions (default in brackets):\n";
  for (const OptionSpec& spec : option_table()) {
    if (!takes(spec, command)) continue;
    std::string left = std::string(spec.name) + (spec.value_name[0] ? std::string(" ") + spec.value_name : "");
    out << "  " << left;
    for (size_t pad = left.size(); pad < 22; ++pad) out << ' ';
    out << spec.help;
    if (spec.default_value[0]) out << " [" << spec.default_value << "]";
    out << "\n";
  }
  return out.str();
}

}  // namespace ps
