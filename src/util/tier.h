// Which twin of each accelerated part a run uses (--plain; notes/reading.md,
// "Two tiers"). The plain tier is the code to read first: short, scalar,
// one thing at a time. The fast tier, the default, gives the same answers
// bit for bit (tests hold every pair together), so a run's images, counters
// and dumps do not depend on the tier, only its time does.
#pragma once

namespace ps {

enum class Tier { fast, plain };

}  // namespace ps
