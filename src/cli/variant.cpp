#include "cli/variant.h"

namespace ps {

std::string run_variant(const Args& args) {
  if (!(args.method & option::paper.methods)) return "";
  bool all_default = true, all_paper = true;
  for (const VariantChoice& c : kPaperChoices) {
    if (!(c.methods & args.method)) continue;
    const std::string value = args.text(*c.option);
    all_default = all_default && value == c.option->choices[size_t(c.option->number)];
    all_paper = all_paper && value == c.value;
  }
  // --paper has set every published value (cli/options.cpp).
  if (args.flag(option::paper) || all_paper) return "paper";
  return all_default ? "consistent" : "custom";
}

std::string bias_note(const Args& args) {
  std::string choices;
  for (const BiasedChoice& b : kBiasedChoices) {
    if (!(b.choice.methods & args.method) || args.text(*b.choice.option) != b.choice.value) continue;
    choices += (choices.empty() ? "" : "; ") + std::string(b.choice.option->name) + " " + b.choice.value + " (" + b.why + ")";
  }
  if (choices.empty()) return "";
  return "note: this variant is known to be biased: " + choices +
         "; the defaults converge (notes/metropolis.md)";
}

}  // namespace ps
