// Which variant of a Markov-chain method a render runs (notes/metropolis.md,
// "Defaults and --paper"), from the options it resolved (util/option_table.h):
//   consistent  every variant option at the table's default (each converges);
//   paper       every one at its published value (kPaperChoices; --paper);
//   custom      any other mix.
// The EXR header and the --stats file record it; a note on stderr names the
// choices known to be biased (kBiasedChoices).
#pragma once

#include <string>

#include "cli/options.h"

namespace ps {

// "consistent", "paper" or "custom"; "" for a method that reads no variant
// option (pt, ups, eyelight: each has one variant).
std::string run_variant(const Args& args);

// One line naming the biased choices the run makes and why, or "" when it
// makes none.
std::string bias_note(const Args& args);

}  // namespace ps
