// The replica-exchange Metropolis chain of Section 4 (metropolis/
// replica_exchange_chain.h) on toy targets with a known density on
// [0,1)^D, D = 1 and 2: the histogram of its states against the normalized
// target by chi-square, for the F-invariant exchange (mh) and the paper's
// unconditional one, whose bias on non-binary targets is measured and
// printed (lines starting "[chi-square]"). Then initialization,
// re-evaluation, counters, the documented order of random draws and the
// absence of per-step allocation.
#include "metropolis/replica_exchange_chain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/rng.h"
#include "metropolis/mutation.h"
#include "util/error.h"

namespace ps {
namespace {

// 0.999 quantiles of the chi-square distribution for the degrees of freedom
// used below, computed with mpmath (findroot of the regularized lower
// incomplete gamma P(k/2, x/2) = 0.999); they agree with published tables.
double chi_square_999(int dof) {
  switch (dof) {
    case 5: return 20.515006;
    case 7: return 24.321886;
    case 15: return 37.697298;
    case 19: return 43.820196;
    case 99: return 148.23036;
  }
  ADD_FAILURE() << "no tabulated chi-square quantile for " << dof << " degrees of freedom";
  return 0;
}

struct ToyPath {
  std::vector<Real> u;
  double F = 0;
  size_t used = 0;  // the chain starts it at D; the variable-prefix target below sets it
  uint64_t id = 0;  // caller data travelling with the path
};

using Target = std::function<double(const Real*)>;

// The toy targets (unnormalized F >= 0).
double ramp(double x) { return 1 + 3 * x; }
double tent(double x, double centre, double half_width) {
  return std::max(0.0, 1 - std::abs(x - centre) / half_width);
}
bool in_square(double x, double y, double lo, double hi) {
  return x >= lo && x < hi && y >= lo && y < hi;
}
// F = 1 + 3x on [0,1): positive everywhere, so every uniform path is visible.
double full_ramp(const Real* u) { return ramp(u[0]); }
// F = 1 + 3x with the unreachable gap [0.4, 0.6).
double ramp_with_gap(const Real* u) {
  double x = u[0];
  return (x >= 0.4 && x < 0.6) ? 0 : ramp(x);
}
// Two separated modes of different heights: tents on [0.05, 0.25] and
// [0.65, 0.85], F = 0 in between.
double two_modes(const Real* u) {
  double x = u[0];
  return tent(x, 0.15, 0.1) + 3 * tent(x, 0.75, 0.1);
}
// 2-D: (1 + 3x)(1 + y) on two separated squares, 0 elsewhere.
double two_squares(const Real* u) {
  double x = u[0], y = u[1];
  bool inside = in_square(x, y, 0.05, 0.35) || in_square(x, y, 0.55, 0.95);
  return inside ? ramp(x) * (1 + y) : 0;
}
// The 0/1 targets F = U of the same supports (RAPT's kind of target).
Target binary(Target F) {
  return [F](const Real* u) { return F(u) > 0 ? 1.0 : 0.0; };
}

// The bin of a point on a grid of bins_per_axis^D cells.
int bin_of(const Real* u, int D, int bins_per_axis) {
  int bin = 0;
  for (int j = D - 1; j >= 0; --j)
    bin = bin * bins_per_axis + std::min(bins_per_axis - 1, int(double(u[j]) * bins_per_axis));
  return bin;
}

// Integral of F over every bin, by 3-point Gauss-Legendre per axis in each
// cell (exact for polynomials of degree <= 5 per axis; the targets are
// piecewise linear with every break on a cell boundary, and the Gauss nodes
// never sit on a boundary, where F jumps).
std::vector<double> bin_integrals(const Target& F, int D, int bins_per_axis) {
  const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const double h = 1.0 / bins_per_axis;
  int cells = D == 1 ? bins_per_axis : bins_per_axis * bins_per_axis;
  std::vector<double> mass(cells, 0);
  for (int cell = 0; cell < cells; ++cell) {
    int ix = cell % bins_per_axis, iy = cell / bins_per_axis;
    int ny = D == 1 ? 1 : 3;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < ny; ++b) {
        Real u[2];
        u[0] = Real(h * (ix + 0.5 + 0.5 * nodes[a]));
        double w = weights[a] * h / 2;
        if (D == 2) {
          u[1] = Real(h * (iy + 0.5 + 0.5 * nodes[b]));
          w *= weights[b] * h / 2;
        }
        mass[cell] += w * F(u);
      }
    }
  }
  return mass;
}

struct ChiSquare {
  double value = 0;
  int dof = 0;
  double in_empty_bins = 0;  // states recorded where the target has no mass
  // 1/2 sum |c_i / n - mass_i / total|: the bias as a distance between laws,
  // independent of the number of samples (unlike the chi-square).
  double total_variation = 0;
};

// Pearson's chi-square of counts against the bin masses, over the bins of
// positive mass; their number minus one is the number of degrees of freedom.
ChiSquare chi_square(const std::vector<double>& counts, const std::vector<double>& mass) {
  double n = 0, total_mass = 0;
  for (double c : counts) n += c;
  for (double m : mass) total_mass += m;
  ChiSquare result;
  int used = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    if (mass[i] <= 0) {
      result.in_empty_bins += counts[i];
      result.total_variation += 0.5 * counts[i] / n;
      continue;
    }
    double expected = n * mass[i] / total_mass;
    result.total_variation += 0.5 * std::abs(counts[i] - expected) / n;
    result.value += (counts[i] - expected) * (counts[i] - expected) / expected;
    ++used;
  }
  result.dof = used - 1;
  return result;
}

// Chain samples: every kThin-th state after kBurnIn steps, kSamples of them.
// kThin is above the chains' correlation time on these targets, so the
// recorded states are close to independent and Pearson's statistic keeps
// its chi-square law: over 20 seeds its mean was within 15 % of the degrees
// of freedom for every F-invariant case below (e.g. 16.9 for 15, 6.4 for 7,
// 109.9 for 99).
constexpr int kBurnIn = 1000;
constexpr int kThin = 8;
constexpr int kSamples = 50000;
constexpr int kBinsPerAxis = 20;

struct ChainHistogram {
  std::vector<double> counts;
  ChainCounters counters;
};

ChainHistogram run_chain(const Target& F, int D, ExchangeRule rule, uint64_t seed) {
  ReplicaExchangeChain<ToyPath> chain(D, rule);
  Rng rng(seed);
  auto eval = [&F](ToyPath& p) { p.F = F(p.u.data()); };
  auto ignore = [](const ToyPath&) {};
  ChainHistogram h;
  h.counts.assign(D == 1 ? kBinsPerAxis : kBinsPerAxis * kBinsPerAxis, 0);
  if (!chain.initialize(rng, eval, 1000)) {
    ADD_FAILURE() << "no visible uniform path in 1000";
    return h;
  }
  for (int i = 0; i < kBurnIn; ++i) chain.step(rng, eval, ignore);
  for (int s = 0; s < kSamples; ++s) {
    for (int t = 0; t < kThin; ++t) chain.step(rng, eval, ignore);
    h.counts[bin_of(chain.current().u.data(), D, kBinsPerAxis)] += 1;
  }
  h.counters = chain.counters();
  return h;
}

const char* rule_name(ExchangeRule rule) { return rule == ExchangeRule::mh ? "mh" : "paper"; }

ChiSquare measure(const char* target_name, const Target& F, int D, ExchangeRule rule,
                  uint64_t seed) {
  ChainHistogram h = run_chain(F, D, rule, seed);
  ChiSquare x = chi_square(h.counts, bin_integrals(F, D, kBinsPerAxis));
  std::printf("[chi-square] target %-22s D=%d rule %-5s chi2 %8.1f dof %3d (0.999 quantile %5.1f)"
              " TV distance %.4f, states in F=0 bins %.0f\n",
              target_name, D, rule_name(rule), x.value, x.dof, chi_square_999(x.dof),
              x.total_variation, x.in_empty_bins);
  return x;
}

// The references themselves, against hand integrals.
TEST(ReplicaExchangeChain, ReferenceBinMassesMatchHandIntegrals) {
  auto total = [](const std::vector<double>& m) {
    double s = 0;
    for (double v : m) s += v;
    return s;
  };
  // int_0^1 (1 + 3x) = 2.5; without [0.4, 0.6): 2.5 - (0.2 + 1.5 (0.36 - 0.16)) = 2.0.
  EXPECT_NEAR(total(bin_integrals(full_ramp, 1, kBinsPerAxis)), 2.5, 1e-6);
  EXPECT_NEAR(total(bin_integrals(ramp_with_gap, 1, kBinsPerAxis)), 2.0, 1e-6);
  // Tents of half width 0.1: areas 0.1 and 3 * 0.1.
  EXPECT_NEAR(total(bin_integrals(two_modes, 1, kBinsPerAxis)), 0.4, 1e-6);
  // [0.3 + 1.5 (0.35^2 - 0.05^2)] [0.3 + 0.5 (0.35^2 - 0.05^2)] = 0.48 * 0.36, plus
  // [0.4 + 1.5 (0.95^2 - 0.55^2)] [0.4 + 0.5 (0.95^2 - 0.55^2)] = 1.3 * 0.7.
  EXPECT_NEAR(total(bin_integrals(two_squares, 2, kBinsPerAxis)), 0.1728 + 0.91, 1e-6);
  EXPECT_NEAR(total(bin_integrals(binary(two_squares), 2, kBinsPerAxis)), 0.09 + 0.16, 1e-6);
}

// The F-invariant exchange samples F on every non-binary target.
TEST(ReplicaExchangeChain, MhExchangeMatchesNonBinaryTargets) {
  struct Case { const char* name; Target F; int D; };
  const Case cases[] = {{"full ramp", full_ramp, 1},
                        {"ramp with gap", ramp_with_gap, 1},
                        {"two modes", two_modes, 1},
                        {"two squares", two_squares, 2}};
  uint64_t seed = 100;
  for (const Case& c : cases) {
    ChiSquare x = measure(c.name, c.F, c.D, ExchangeRule::mh, ++seed);
    EXPECT_LT(x.value, chi_square_999(x.dof)) << c.name;
    EXPECT_EQ(x.in_empty_bins, 0) << c.name;
  }
}

// The published unconditional swap is not F-invariant for non-binary F: the
// chi-square is far above the 0.999 quantile (10 times is a safe margin;
// the printed values are the measured bias).
TEST(ReplicaExchangeChain, PaperExchangeIsBiasedOnNonBinaryTargets) {
  struct Case { const char* name; Target F; int D; };
  const Case cases[] = {{"full ramp", full_ramp, 1},
                        {"ramp with gap", ramp_with_gap, 1},
                        {"two modes", two_modes, 1},
                        {"two squares", two_squares, 2}};
  uint64_t seed = 200;
  for (const Case& c : cases) {
    ChiSquare x = measure(c.name, c.F, c.D, ExchangeRule::paper, ++seed);
    EXPECT_GT(x.value, 10 * chi_square_999(x.dof)) << c.name;
    EXPECT_EQ(x.in_empty_bins, 0) << c.name;
  }
}

// On a 0/1 target (RAPT's F = V) both exchanges are exact.
TEST(ReplicaExchangeChain, BothExchangesMatchBinaryTargets) {
  struct Case { const char* name; Target F; int D; };
  const Case cases[] = {{"binary ramp with gap", binary(ramp_with_gap), 1},
                        {"binary two modes", binary(two_modes), 1},
                        {"binary two squares", binary(two_squares), 2}};
  uint64_t seed = 300;
  for (const Case& c : cases) {
    for (ExchangeRule rule : {ExchangeRule::paper, ExchangeRule::mh}) {
      ChiSquare x = measure(c.name, c.F, c.D, rule, ++seed);
      EXPECT_LT(x.value, chi_square_999(x.dof)) << c.name << " " << rule_name(rule);
      EXPECT_EQ(x.in_empty_bins, 0) << c.name;
    }
  }
}

// The paper's chain, derived (replica_exchange_chain.h): its stationary law
// is pi = p sum_n (1 - p)^n U_V K^n. With F > 0 everywhere, p = 1 and
// pi = uniform, whatever F: the chain's histogram must match the uniform
// law, not F.
TEST(ReplicaExchangeChain, PaperExchangeSamplesUniformWhenEverythingIsVisible) {
  ChainHistogram h = run_chain(full_ramp, 1, ExchangeRule::paper, 401);
  EXPECT_EQ(h.counters.mutations, 0u);
  ChiSquare against_uniform = chi_square(h.counts, std::vector<double>(kBinsPerAxis, 1.0));
  std::printf("[chi-square] paper exchange, full ramp, against the UNIFORM law: chi2 %.1f dof %d\n",
              against_uniform.value, against_uniform.dof);
  EXPECT_LT(against_uniform.value, chi_square_999(against_uniform.dof));
}

// The paper's chain's stationary law on a 1-D target, from the derivation
// pi = p U_V + (1 - p) pi K (replica_exchange_chain.h), solved by the
// fixed-point iteration pi <- p U_V + (1 - p) pi K, which contracts by
// (1 - p) per round. K is the mutation kernel at a fixed size d on `cells`
// cells of [0,1): F at the cell centres, the move by m cells has the
// probability of the torus displacement t in [(m - 1/2) h, (m + 1/2) h),
// from its law P(t <= x) = (x^(1/k) + 1 - (1 - x)^(1/k)) / 2, k = 1/d + 1.
// Returned as the masses of kBinsPerAxis bins.
std::vector<double> paper_exchange_stationary_law(const Target& F, double d, int cells) {
  const double h = 1.0 / cells, inv_k = 1.0 / (1.0 / d + 1.0);
  auto t_cdf = [inv_k](double x) {
    return 0.5 * std::pow(x, inv_k) + 0.5 * (1 - std::pow(1 - x, inv_k));
  };
  std::vector<double> F_cell(cells), move(cells);
  int visible = 0;
  for (int i = 0; i < cells; ++i) {
    Real u = Real((i + 0.5) * h);
    F_cell[i] = F(&u);
    visible += F_cell[i] > 0;
  }
  for (int m = 0; m < cells; ++m) {
    double lo = (m - 0.5) * h, hi = (m + 0.5) * h;
    move[m] = m == 0 ? t_cdf(hi) + 1 - t_cdf(1 + lo) : t_cdf(std::min(hi, 1.0)) - t_cdf(lo);
  }
  const double p = double(visible) / cells;
  std::vector<double> uniform_on_V(cells), pi(cells), next(cells);
  for (int i = 0; i < cells; ++i) uniform_on_V[i] = F_cell[i] > 0 ? 1.0 / visible : 0;
  pi = uniform_on_V;
  for (int round = 0; round < 80; ++round) {  // (1 - p)^80 < 1e-17 for p >= 0.4
    for (int j = 0; j < cells; ++j) next[j] = p * uniform_on_V[j];
    for (int i = 0; i < cells; ++i) {
      if (pi[i] == 0) continue;
      double refused = 0;
      for (int m = 0; m < cells; ++m) {
        int j = (i + m) % cells;
        double a = std::min(1.0, F_cell[j] / F_cell[i]);  // Eq. (12)
        next[j] += (1 - p) * pi[i] * move[m] * a;
        refused += move[m] * (1 - a);
      }
      next[i] += (1 - p) * pi[i] * refused;
    }
    pi.swap(next);
  }
  std::vector<double> bins(kBinsPerAxis, 0);
  for (int i = 0; i < cells; ++i) bins[i * kBinsPerAxis / cells] += pi[i];
  return bins;
}

// The derived law, checked where p < 1 (the mutation runs): the paper
// chain's histogram matches pi (at the chain's final, adapted d; d drifts
// only logarithmically) and not F. Also prints the mass of the upper part
// [0.6, 1): for the ramp with gap 0.5 under U_V and 1.36 / 2 = 0.68 under
// F; for the two modes (the taller one) 0.5 under U_V and 0.3 / 0.4 = 0.75
// under F.
TEST(ReplicaExchangeChain, PaperExchangeMatchesItsDerivedStationaryLaw) {
  struct Case { const char* name; Target F; double upper_uniform, upper_target; };
  const Case cases[] = {{"ramp with gap", ramp_with_gap, 0.5, 0.68},
                        {"two modes", two_modes, 0.5, 0.75}};
  uint64_t seed = 500;
  for (const Case& c : cases) {
    ChainHistogram h = run_chain(c.F, 1, ExchangeRule::paper, ++seed);
    std::vector<double> pi = paper_exchange_stationary_law(c.F, h.counters.d, 400);
    std::vector<double> target = bin_integrals(c.F, 1, kBinsPerAxis);
    ChiSquare against_pi = chi_square(h.counts, pi);
    ChiSquare against_F = chi_square(h.counts, target);
    std::printf("[chi-square] paper exchange, %s, against its derived law (d = %.3f): chi2 %.1f"
                " dof %d, TV %.4f; against F: chi2 %.1f, TV %.4f\n",
                c.name, h.counters.d, against_pi.value, against_pi.dof, against_pi.total_variation,
                against_F.value, against_F.total_variation);
    EXPECT_LT(against_pi.value, chi_square_999(against_pi.dof)) << c.name;
    EXPECT_GT(against_F.value, 10 * chi_square_999(against_F.dof)) << c.name;
    // K did take part: on the ramp with gap 1 - p = 0.2 of the steps mutate,
    // so the bound sits below that mean (steps / 5 was the mean itself).
    EXPECT_GT(h.counters.mutations, h.counters.steps / 6) << c.name;
    double upper = 0, all = 0, upper_pi = 0, upper_F = 0, all_F = 0;
    for (int b = 0; b < kBinsPerAxis; ++b) {
      all += h.counts[b];
      all_F += target[b];
      if (b >= 12) upper += h.counts[b], upper_pi += pi[b], upper_F += target[b];
    }
    EXPECT_NEAR(upper_F / all_F, c.upper_target, 1e-9) << c.name;
    std::printf("[paper exchange] %s: mass of [0.6,1) %.4f (derived law %.4f, uniform on V %.2f,"
                " target %.2f)\n",
                c.name, upper / all, upper_pi, c.upper_uniform, c.upper_target);
  }
}

// A target that reads a prefix of u of varying length, as a photon path
// does (D = 3): u[0] < 0.5 is a "short path" that reads u[0] only, with
// F = 1 + 3 u[0] on [0.4, 0.5); otherwise a "long path" that reads u[0]
// and u[1], with F = 4 (1 + 3 u[1]) for u[0] in [0.5, 0.6) and u[1] in
// [0, 0.3). u[2] is never read. 13 % of uniform paths are visible, so the
// mutation runs in most steps, and it must draw every number after the
// state's prefix fresh: a short state's u[1] is not part of it, and a long
// proposal made from it reads a new u[1]. Leaving u[1] as it was instead
// (a stale number, conditioned on the refused proposals that read it) is
// not F-invariant (measured with that variant: chi-square 250 against the
// 0.999 quantile 24.3, TV distance 0.035 against 0.004).
double short_or_long(CandidateNumbers& u) {
  double x = u.read(0, 1)[0];
  if (x < 0.5) return x >= 0.4 ? ramp(x) : 0;
  double y = u.read(1, 1)[0];  // made only now: a short path never reads it
  return x < 0.6 && y < 0.3 ? 4 * ramp(y) : 0;
}

// Cells: short states by u[0] in 2 bins of [0.4, 0.5), long states by u[1]
// in 6 bins of [0, 0.3), each with its exact mass (int (1 + 3x) dx =
// (b - a) + 1.5 (b^2 - a^2); a long cell spans u[0] in [0.5, 0.6), width 0.1).
TEST(ReplicaExchangeChain, MutationDrawsTheNumbersAfterThePrefixFresh) {
  auto ramp_integral = [](double a, double b) { return (b - a) + 1.5 * (b * b - a * a); };
  std::vector<double> mass;
  for (int i = 0; i < 2; ++i) mass.push_back(ramp_integral(0.4 + 0.05 * i, 0.45 + 0.05 * i));
  for (int k = 0; k < 6; ++k) mass.push_back(0.1 * 4 * ramp_integral(0.05 * k, 0.05 * (k + 1)));
  std::vector<double> counts(mass.size() + 1, 0);  // the last cell: states with F = 0
  ReplicaExchangeChain<ToyPath> chain(3, ExchangeRule::mh);
  Rng rng(601);
  size_t short_prefixes = 0, long_prefixes = 0;
  auto eval = [&](ToyPath& p, CandidateNumbers& u) {
    p.F = short_or_long(u);
    (u.read() == 1 ? short_prefixes : long_prefixes) += 1;
  };
  auto ignore = [](const ToyPath&) {};
  ASSERT_TRUE(chain.initialize(rng, eval, 1000));
  for (int i = 0; i < kBurnIn; ++i) chain.step(rng, eval, ignore);
  for (int s = 0; s < kSamples; ++s) {
    for (int t = 0; t < kThin; ++t) chain.step(rng, eval, ignore);
    const ToyPath& x = chain.current();
    double u0 = x.u[0], u1 = x.u[1];
    size_t cell = mass.size();
    if (u0 >= 0.4 && u0 < 0.5) cell = std::min<size_t>(1, size_t((u0 - 0.4) / 0.05));
    if (u0 >= 0.5 && u0 < 0.6 && u1 < 0.3) cell = 2 + std::min<size_t>(5, size_t(u1 / 0.05));
    counts[cell] += 1;
  }
  mass.push_back(0);
  ChiSquare x = chi_square(counts, mass);
  std::printf("[chi-square] variable prefix (short or long path), mh: chi2 %.1f dof %d (0.999 quantile %.1f),"
              " TV %.4f; mutations %llu of %llu steps\n",
              x.value, x.dof, chi_square_999(x.dof), x.total_variation,
              (unsigned long long)chain.counters().mutations, (unsigned long long)chain.counters().steps);
  EXPECT_EQ(x.dof, 7);
  EXPECT_LT(x.value, chi_square_999(x.dof));
  EXPECT_EQ(x.in_empty_bins, 0);
  EXPECT_GT(chain.counters().mutations, chain.counters().steps / 2);
  EXPECT_GT(short_prefixes, 1000u);
  EXPECT_GT(long_prefixes, 1000u);
}

// The proposal's numbers are made as its evaluation reads them: a number
// below the state's prefix is the state's moved (one draw), one from the
// prefix on is fresh (one draw), one never read is never made. The target
// reads u[0] and, when u[0] >= 0.3, u[1] (D = 6): a short state's prefix is
// 1, so a long proposal from it reads a fresh u[1]; a long state's u[1] is
// moved; u[2..5] are never read.
TEST(ReplicaExchangeChain, ProposalMakesOnlyTheNumbersItReads) {
  const size_t D = 6;
  ReplicaExchangeChain<ToyPath> chain(D, ExchangeRule::mh);
  Rng rng(8);
  auto eval = [](ToyPath& p, CandidateNumbers& u) {
    const double x = u.read(0, 1)[0];
    p.F = x < 0.3 ? 1.0 : (u.read(1, 1)[0] < 0.5 ? 2.0 : 0.0);
  };
  ASSERT_TRUE(chain.initialize(rng, eval, 100));
  int fresh_second = 0, moved_second = 0, short_proposals = 0;
  for (int step = 0; step < 400; ++step) {
    Rng before = rng;
    const ToyPath state = chain.current();
    const double d = chain.mutation_size();
    const ChainCounters counters = chain.counters();
    chain.step(rng, eval, [](const ToyPath&) {});
    const ToyPath& after = chain.current();
    ASSERT_EQ(after.used, after.u[0] < 0.3 ? 1u : 2u) << "step " << step;
    Rng replay = before;
    if (replay.uniform() >= Real(0.3)) replay.uniform();  // y's numbers, made as read too
    if (chain.counters().mutations == counters.mutations) {  // an exchange: one draw for its acceptance
      replay.uniform_double();
    } else {
      Real proposal[D];
      mutate_prefix_and_resample_rest(replay, d, state.u.data(), proposal, 1, 1);
      if (proposal[0] >= Real(0.3)) {
        mutate_prefix_and_resample_rest(replay, d, state.u.data() + 1, proposal + 1, state.used >= 2 ? 1 : 0, 1);
        (state.used >= 2 ? moved_second : fresh_second) += 1;
      } else {
        ++short_proposals;
      }
      replay.uniform_double();
      if (chain.counters().mutations_accepted > counters.mutations_accepted) {
        ASSERT_EQ(after.u[0], proposal[0]) << "step " << step;
        if (after.used == 2) {
          ASSERT_EQ(after.u[1], proposal[1]) << "step " << step;
        }
      }
    }
    ASSERT_EQ(rng.next_u32(), replay.next_u32()) << "step " << step;
    rng = replay;
  }
  EXPECT_GT(fresh_second, 10);
  EXPECT_GT(moved_second, 10);
  EXPECT_GT(short_proposals, 10);
}

// The uniform candidate's numbers are made as its evaluation reads them:
// one uniform() per number read, in index order, none for a number never
// read (D = 8; the target reads 1, 3 or 6 numbers, the last blocks asked
// for in one read each, as a photon path's). Checked in initialize and in
// every step, before the step's other draws: on_uniform sees the generator
// right after y's evaluation, so the draws y made must be exactly the
// next y.used uniform() of the stream, equal to y's numbers.
TEST(ReplicaExchangeChain, UniformCandidateMakesOnlyTheNumbersItReads) {
  const size_t D = 8;
  std::vector<size_t> reads;  // u.read() at the end of each evaluation
  auto eval = [&reads](ToyPath& p, CandidateNumbers& u) {
    p.F = 0;
    if (u.read(0, 1)[0] >= 0.4) {
      const Real* b = u.read(1, 2);
      if (b[1] >= 0.5) p.F = u.read(3, 3)[2] < 0.5 ? 1.0 : 0.0;
    }
    reads.push_back(u.read());
  };
  for (ExchangeRule rule : {ExchangeRule::paper, ExchangeRule::mh}) {
    ReplicaExchangeChain<ToyPath> chain(D, rule);
    Rng rng(21), replay(21);
    reads.clear();
    ASSERT_TRUE(chain.initialize(rng, eval, 1000));
    ASSERT_GT(reads.size(), 3u);
    for (size_t k = 0; k + 1 < reads.size(); ++k)
      for (size_t j = 0; j < reads[k]; ++j) replay.uniform();
    ASSERT_EQ(chain.current().used, reads.back());  // the first visible candidate, the last evaluated
    for (size_t j = 0; j < reads.back(); ++j) ASSERT_EQ(chain.current().u[j], replay.uniform()) << "u[" << j << "]";
    ASSERT_EQ(replay.next_u32(), Rng(rng).next_u32()) << "initialize drew other than one number per number read";
    size_t seen[D + 1] = {};
    for (int step = 0; step < 2000; ++step) {
      Rng before = rng;
      bool checked = false;
      chain.step(rng, eval, [&](const ToyPath& y) {
        Rng expected = before;
        ASSERT_TRUE(y.used == 1 || y.used == 3 || y.used == 6) << y.used;
        for (size_t j = 0; j < y.used; ++j) ASSERT_EQ(y.u[j], expected.uniform()) << "step " << step << " u[" << j << "]";
        ASSERT_EQ(expected.next_u32(), Rng(rng).next_u32()) << "step " << step << ": y drew other than its "
                                                            << y.used << " numbers";
        ++seen[y.used];
        checked = true;
      });
      ASSERT_TRUE(checked);
    }
    EXPECT_GT(seen[1], 100u);
    EXPECT_GT(seen[3], 100u);
    EXPECT_GT(seen[6], 100u);
  }
}

// Re-evaluating the state against new hit points re-judges the path it
// read: its prefix stays, whatever the re-evaluation reads again.
TEST(ReplicaExchangeChain, ReevaluationKeepsTheStatesPrefix) {
  ReplicaExchangeChain<ToyPath> chain(6, ExchangeRule::mh);
  Rng rng(9);
  auto eval = [](ToyPath& p, CandidateNumbers& u) { p.F = u.read(0, 2)[1] < 0.5 ? 1.0 : 0.0; };
  ASSERT_TRUE(chain.initialize(rng, eval, 100));
  for (int i = 0; i < 20; ++i) chain.step(rng, eval, [](const ToyPath&) {});
  ASSERT_EQ(chain.current().used, 2u);
  chain.reevaluate_current([](ToyPath& p, CandidateNumbers&) { p.F = 0.5; });
  EXPECT_EQ(chain.current().used, 2u);
  EXPECT_EQ(chain.current().F, 0.5);
  // Reading past what the state read is a logic error: those numbers are stale.
  EXPECT_THROW(chain.reevaluate_current([](ToyPath& p, CandidateNumbers& u) { p.F = u.read(0, 3)[2]; }),
               std::logic_error);
}

// Initialization

TEST(ReplicaExchangeChain, InitializeFailsOnUnreachableTargetWithoutHanging) {
  for (int K : {1, 8}) {
    ReplicaExchangeChain<ToyPath> chain(3, ExchangeRule::mh);
    Rng rng(5);
    uint64_t evals = 0;
    auto never = [&evals](ToyPath& p) {
      ++evals;
      p.F = 0;
    };
    EXPECT_FALSE(chain.initialize(rng, never, 1000, K));
    EXPECT_EQ(evals, K == 1 ? 1000u : 8u);
    EXPECT_EQ(chain.counters().initialization_candidates, evals);
    EXPECT_FALSE(chain.initialized());
    EXPECT_THROW(chain.step(rng, never, [](const ToyPath&) {}), std::logic_error);
    EXPECT_THROW(chain.reevaluate_current(never), std::logic_error);
  }
}

// A search ended by stop_before (a time budget, an interrupt: issue 26,
// defect 4) returns false having drawn exactly the candidates before the
// stop, and a later search goes on with the same stream: together they
// find the state one search finds. K > 1 stopped picks nothing.
TEST(ReplicaExchangeChain, AStoppedSearchConsumesOnlyItsCandidatesAndResumesTheStream) {
  auto corner = [](ToyPath& p) { p.F = p.u[0] >= 0.9 && p.u[1] >= 0.9 ? 2.0 : 0.0; };
  ReplicaExchangeChain<ToyPath> whole(2, ExchangeRule::mh), stopped(2, ExchangeRule::mh);
  Rng a(77), b(77);
  ASSERT_TRUE(whole.initialize(a, corner, 100000));
  const uint64_t needed = whole.counters().initialization_candidates;
  ASSERT_GT(needed, 5u);
  EXPECT_FALSE(stopped.initialize(b, corner, 100000, 1, [](uint64_t t) { return t == 5; }));
  EXPECT_EQ(stopped.counters().initialization_candidates, 5u);
  EXPECT_FALSE(stopped.initialized());
  ASSERT_TRUE(stopped.initialize(b, corner, 100000));
  EXPECT_EQ(stopped.counters().initialization_candidates, needed);
  EXPECT_EQ(stopped.current().u, whole.current().u);
  EXPECT_EQ(a.next_u32(), b.next_u32());

  ReplicaExchangeChain<ToyPath> resampled(2, ExchangeRule::mh);
  Rng c(78);
  auto always = [](ToyPath& p) { p.F = 1.0; };
  EXPECT_FALSE(resampled.initialize(c, always, 8, 8, [](uint64_t t) { return t == 3; }));
  EXPECT_EQ(resampled.counters().initialization_candidates, 3u);
  EXPECT_FALSE(resampled.initialized());
}

TEST(ReplicaExchangeChain, InitializeTakesTheFirstVisibleUniformPath) {
  ReplicaExchangeChain<ToyPath> chain(2, ExchangeRule::paper);
  Rng rng(77), replay(77);
  auto corner = [](ToyPath& p) { p.F = p.u[0] >= 0.9 && p.u[1] >= 0.9 ? 2.0 : 0.0; };
  ASSERT_TRUE(chain.initialize(rng, corner, 100000));
  uint64_t draws = 0;
  Real u0, u1;
  do {
    u0 = replay.uniform();
    u1 = replay.uniform();
    ++draws;
  } while (!(u0 >= 0.9 && u1 >= 0.9));
  EXPECT_EQ(chain.current().u[0], u0);
  EXPECT_EQ(chain.current().u[1], u1);
  EXPECT_EQ(chain.current().F, 2.0);
  EXPECT_EQ(chain.counters().initialization_candidates, draws);
  EXPECT_GT(draws, 10u);  // the corner has probability 0.01: the search did run
}

TEST(ReplicaExchangeChain, InitializeResamplesInProportionToF) {
  // The k-th evaluated path of each initialization gets F = weight[k], so
  // the pick must be candidate k with probability weight[k] / 12.
  const double weight[8] = {1, 0, 3, 0.5, 2.5, 0, 1, 4};
  const int K = 8, inits = 30000;
  std::vector<double> picked(K, 0);
  Rng rng(9);
  uint64_t calls = 0;
  auto scripted = [&](ToyPath& p) {
    p.id = calls % K;
    p.F = weight[p.id];
    ++calls;
  };
  ReplicaExchangeChain<ToyPath> chain(1, ExchangeRule::mh);
  for (int i = 0; i < inits; ++i) {
    ASSERT_TRUE(chain.initialize(rng, scripted, K, K));
    picked[chain.current().id] += 1;
  }
  EXPECT_EQ(calls, uint64_t(K) * inits);
  ChiSquare x = chi_square(picked, std::vector<double>(weight, weight + K));
  EXPECT_EQ(x.in_empty_bins, 0);
  EXPECT_EQ(x.dof, 5);
  EXPECT_LT(x.value, chi_square_999(x.dof));
  // The check can fail: the first-visible rule would pick candidate 0 every time.
  EXPECT_GT(picked[7], 2 * picked[0]);
}

TEST(ReplicaExchangeChain, ParameterErrors) {
  EXPECT_THROW(ReplicaExchangeChain<ToyPath>(0, ExchangeRule::mh), std::invalid_argument);
  EXPECT_THROW(ReplicaExchangeChain<ToyPath>(2, ExchangeRule::mh, 0.0), InputError);
  EXPECT_THROW(ReplicaExchangeChain<ToyPath>(2, ExchangeRule::mh, -1.0), InputError);
  ReplicaExchangeChain<ToyPath> chain(2, ExchangeRule::mh);
  Rng rng(1);
  auto one = [](ToyPath& p) { p.F = 1; };
  EXPECT_THROW(chain.initialize(rng, one, 10, 0), std::invalid_argument);
  EXPECT_THROW(chain.initialize(rng, one, 3, 4), std::invalid_argument);
  EXPECT_THROW(chain.initialize(rng, one, 0), std::invalid_argument);
  auto negative = [](ToyPath& p) { p.F = -1; };
  auto nan = [](ToyPath& p) { p.F = std::nan(""); };
  auto resize = [](ToyPath& p) {
    p.u.push_back(0);
    p.F = 1;
  };
  EXPECT_THROW(chain.initialize(rng, negative, 10), std::invalid_argument);
  EXPECT_THROW(chain.initialize(rng, nan, 10), std::invalid_argument);
  EXPECT_THROW(chain.initialize(rng, resize, 10), std::invalid_argument);
}

// Re-evaluation

// The target moves from [0, 0.5) to [0.5, 1) (SPPM's new hit points): the
// re-evaluated state has F = 0 and must give way to the first proposal with
// F > 0, whether that is a visible uniform path or a mutation.
TEST(ReplicaExchangeChain, ReevaluatedInvisibleStateTakesTheNextVisibleProposal) {
  int by_exchange = 0, by_mutation = 0;
  for (ExchangeRule rule : {ExchangeRule::paper, ExchangeRule::mh}) {
    for (uint64_t seed = 1; seed <= 40; ++seed) {
      double lo = 0, hi = 0.5;
      ToyPath last_evaluated;
      auto eval = [&](ToyPath& p) {
        p.F = p.u[0] >= lo && p.u[0] < hi ? 1 + double(p.u[0]) : 0;
        last_evaluated.u = p.u;
        last_evaluated.F = p.F;
      };
      ToyPath last_uniform;
      auto on_uniform = [&](const ToyPath& y) {
        last_uniform.u = y.u;
        last_uniform.F = y.F;
      };
      ReplicaExchangeChain<ToyPath> chain(1, rule);
      Rng rng(seed);
      ASSERT_TRUE(chain.initialize(rng, eval, 1000));
      for (int i = 0; i < 50; ++i) chain.step(rng, eval, on_uniform);
      ASSERT_LT(chain.current().u[0], 0.5);
      lo = 0.5;
      hi = 1.0;
      chain.reevaluate_current(eval);
      ASSERT_EQ(chain.current().F, 0.0);
      for (int i = 0; i < 1000 && chain.current().F == 0; ++i) {
        ChainCounters before = chain.counters();
        chain.step(rng, eval, on_uniform);
        bool exchanged = chain.counters().exchanges_proposed > before.exchanges_proposed;
        const ToyPath& proposal = exchanged ? last_uniform : last_evaluated;
        if (proposal.F > 0) {
          ASSERT_EQ(chain.current().u, proposal.u) << "a visible proposal was refused";
          ASSERT_EQ(chain.current().F, proposal.F);
          ++(exchanged ? by_exchange : by_mutation);
        } else {
          ASSERT_EQ(chain.current().F, 0.0);
        }
      }
      EXPECT_GT(chain.current().F, 0) << "never left the invisible state";
    }
  }
  // Both ways out were exercised.
  EXPECT_GT(by_exchange, 0);
  EXPECT_GT(by_mutation, 0);
}

// Counters, draw order, determinism, allocation

TEST(ReplicaExchangeChain, CountersAddUp) {
  for (ExchangeRule rule : {ExchangeRule::paper, ExchangeRule::mh}) {
    ReplicaExchangeChain<ToyPath> chain(2, rule);
    Rng rng(12);
    uint64_t evals = 0, uniform_seen = 0, visible_seen = 0;
    ToyPath last_evaluated, last_uniform;
    auto eval = [&](ToyPath& p) {
      p.F = two_squares(p.u.data());
      ++evals;
      last_evaluated.u = p.u;
    };
    auto on_uniform = [&](const ToyPath& y) {
      ++uniform_seen;
      visible_seen += y.F > 0;
      last_uniform.u = y.u;
    };
    ASSERT_TRUE(chain.initialize(rng, eval, 1000));
    const uint64_t init_evals = evals;
    uint64_t took_uniform = 0, took_proposal = 0;
    for (int i = 0; i < 20000; ++i) {
      ChainCounters before = chain.counters();
      chain.step(rng, eval, on_uniform);
      const ChainCounters& after = chain.counters();
      if (after.exchanges_proposed > before.exchanges_proposed)
        took_uniform += chain.current().u == last_uniform.u;
      else
        took_proposal += chain.current().u == last_evaluated.u;
    }
    const ChainCounters& c = chain.counters();
    EXPECT_EQ(c.steps, 20000u);
    EXPECT_EQ(c.steps, c.exchanges_proposed + c.mutations);
    EXPECT_EQ(c.uniform_candidates, c.steps);
    EXPECT_EQ(c.uniform_candidates, uniform_seen);
    EXPECT_EQ(c.uniform_visible, visible_seen);
    EXPECT_EQ(c.uniform_visible, c.exchanges_proposed);
    EXPECT_EQ(c.initialization_candidates, init_evals);
    EXPECT_EQ(evals, init_evals + c.steps + c.mutations);
    EXPECT_EQ(c.exchanges_accepted, took_uniform);
    EXPECT_EQ(c.mutations_accepted, took_proposal);
    EXPECT_LE(c.mutations_accepted, c.mutations);
    EXPECT_GT(c.mutations_accepted, 0u);
    EXPECT_EQ(c.d, chain.mutation_size());
    // The supports cover 0.25 of the square.
    EXPECT_NEAR(double(c.uniform_visible) / c.uniform_candidates, 0.25, 0.01);
    if (rule == ExchangeRule::paper)
      EXPECT_EQ(c.exchanges_accepted, c.exchanges_proposed);
    else
      EXPECT_LT(c.exchanges_accepted, c.exchanges_proposed);  // F varies: some refused
  }
}

// The documented draw order: one uniform() per number y reads (here all D:
// an eval of the path alone); then for a visible y one
// uniform_double() (mh) or none (paper); for an invisible y one 32-bit
// draw per number the proposal reads (here all D: an eval of the path
// alone) and one uniform_double().
TEST(ReplicaExchangeChain, DocumentedDrawOrder) {
  const uint64_t D = 3;
  for (ExchangeRule rule : {ExchangeRule::paper, ExchangeRule::mh}) {
    ReplicaExchangeChain<ToyPath> chain(D, rule);
    Rng rng(8);
    auto eval = [](ToyPath& p) { p.F = p.u[0] < 0.5 ? 1 + double(p.u[1]) : 0; };
    ASSERT_TRUE(chain.initialize(rng, eval, 100));
    for (int i = 0; i < 500; ++i) {
      Rng expected = rng;
      ChainCounters before = chain.counters();
      chain.step(rng, eval, [](const ToyPath&) {});
      bool exchanged = chain.counters().exchanges_proposed > before.exchanges_proposed;
      uint64_t draws = D;
      if (exchanged)
        draws += rule == ExchangeRule::mh ? 2 : 0;
      else
        draws += D + 2;
      for (uint64_t k = 0; k < draws; ++k) expected.next_u32();
      Rng actual = rng;
      ASSERT_EQ(actual.next_u32(), expected.next_u32()) << "step " << i;
    }
  }
}

TEST(ReplicaExchangeChain, SameSeedSameChain) {
  auto run = [](uint64_t seed) {
    ReplicaExchangeChain<ToyPath> chain(2, ExchangeRule::mh);
    Rng rng(seed);
    auto eval = [](ToyPath& p) { p.F = two_squares(p.u.data()); };
    std::vector<Real> trace;
    chain.initialize(rng, eval, 1000, 4);
    for (int i = 0; i < 2000; ++i) {
      chain.step(rng, eval, [](const ToyPath&) {});
      trace.insert(trace.end(), chain.current().u.begin(), chain.current().u.end());
    }
    trace.push_back(Real(chain.mutation_size()));
    return trace;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(ReplicaExchangeChain, StepsSwapTheirThreeBuffersAndNeverAllocate) {
  ReplicaExchangeChain<ToyPath> chain(5, ExchangeRule::mh);
  Rng rng(6);
  std::set<const Real*> buffers;
  auto eval = [&](ToyPath& p) {
    buffers.insert(p.u.data());
    p.F = p.u[0] < 0.3 ? 1 + double(p.u[1]) : 0;
  };
  ASSERT_TRUE(chain.initialize(rng, eval, 100));
  for (int i = 0; i < 5000; ++i) {
    chain.step(rng, eval, [](const ToyPath&) {});
    buffers.insert(chain.current().u.data());
  }
  EXPECT_LE(buffers.size(), 3u);
  EXPECT_EQ(chain.current().u.size(), 5u);
}

}  // namespace
}  // namespace ps
