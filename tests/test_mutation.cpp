// The primary-sample-space mutation (metropolis/mutation.h) against its
// offset law and its symmetry, its wrap at the float edges of [0,1), and the
// adaptation of its size d (metropolis/mutation_adaptation.h), including
// convergence of the acceptance rate to 0.234 on a smooth target.
#include "metropolis/mutation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "math/rng.h"
#include "metropolis/mutation_adaptation.h"
#include "paper/metropolis_equations.h"
#include "util/error.h"

namespace ps {
namespace {

// 0.999 quantiles of the chi-square distribution, computed with mpmath
// (findroot of the regularized lower incomplete gamma
// P(k/2, x/2) = 0.999); they agree with published tables.
constexpr double kChiSquare999Dof10 = 29.588298;

// Kolmogorov-Smirnov: P(sqrt(N) sup|F_N - F| > c) ~ 2 exp(-2 c^2), so the
// 0.999 level is c = sqrt(-ln(0.0005) / 2) = 1.9495. Evaluating the sup on a
// grid only makes the statistic smaller, so the threshold stays valid.
constexpr double kKolmogorov999 = 1.9495;

// The torus displacement t = u' - u mod 1 of a mutation of u, in [0, 1).
double torus_displacement(Real u, Real u_mutated) {
  double t = double(u_mutated) - double(u);  // exact: both are floats
  return t < 0 ? t + 1 : t;
}

// Law of the torus distance r = min(t, 1 - t) in [0, 1/2]: r <= x iff the
// offset s = xi^k (k = 1/d + 1) is <= x or >= 1 - x, whatever the sign, and
// P(s <= y) = y^(1/k).
double torus_distance_cdf(double x, double d) {
  double inv_k = 1.0 / (1.0 / d + 1.0);
  return std::pow(x, inv_k) + 1.0 - std::pow(1.0 - x, inv_k);
}

std::vector<double> torus_distance_grid() {
  std::vector<double> grid = {1e-6, 1e-5, 1e-4, 1e-3, 3e-3};
  for (int i = 1; i <= 50; ++i) grid.push_back(0.01 * i);
  return grid;
}

// sup over the grid of |empirical CDF - cdf| of the torus distances of n
// mutations of uniform u with size d.
template <class Cdf>
double kolmogorov_distance(uint64_t seed, double d, int n, Cdf&& cdf) {
  Rng rng(seed);
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) {
    Real u = rng.uniform(), u_mutated;
    mutate_primary_sample(rng, d, &u, &u_mutated, 1);
    double t = torus_displacement(u, u_mutated);
    r[i] = std::min(t, 1 - t);
  }
  std::sort(r.begin(), r.end());
  double worst = 0;
  for (double x : torus_distance_grid()) {
    double below = double(std::upper_bound(r.begin(), r.end(), x) - r.begin()) / n;
    worst = std::max(worst, std::abs(below - cdf(x)));
  }
  return worst;
}

// Wrap

TEST(Mutation, WrapNeverGivesOneOrNaN) {
  const Real below_one = next_down(Real(1));
  const double offset_below_one = std::nextafter(1.0, 0.0);
  const Real us[] = {Real(0), std::numeric_limits<Real>::denorm_min(), Real(1e-30), Real(0.5),
                     Real(0.999999), below_one};
  const double offsets[] = {0.0, 1e-300, 1e-20, 0x1p-25, 0x1p-24, 0.5, 1 - 1e-9, offset_below_one};
  for (Real u : us) {
    for (double s : offsets) {
      for (bool positive : {true, false}) {
        Real v = mutate_coordinate(u, positive, s);
        ASSERT_TRUE(v >= 0 && v < 1) << u << (positive ? " + " : " - ") << s << " -> " << v;
        // Within one float ulp of 1 of the exact point (u +/- s) mod 1, going round the circle.
        long double exact = (long double)u + (positive ? s : -(long double)s);
        exact -= std::floor(exact);
        long double gap = std::fabs((long double)v - exact);
        EXPECT_LE(std::min(gap, 1 - gap), 0x1p-24L) << u << (positive ? " + " : " - ") << s;
      }
    }
  }
}

TEST(Mutation, WrapHandValues) {
  // 0 - tiny is 1 - tiny in double, which rounds to 1.0f: the point 0.
  EXPECT_EQ(mutate_coordinate(0, false, 1e-12), Real(0));
  EXPECT_EQ(mutate_coordinate(0, false, 1e-300), Real(0));
  EXPECT_EQ(mutate_coordinate(0, false, 0.25), Real(0.75));
  EXPECT_EQ(mutate_coordinate(Real(0.75), true, 0.5), Real(0.25));
  const Real near_one = Real(0.999999);  // near_one - 0.5 is exact (Sterbenz)
  EXPECT_EQ(mutate_coordinate(near_one, true, 0.5), near_one - Real(0.5));
  EXPECT_EQ(mutate_coordinate(near_one, false, 0.5), near_one - Real(0.5));
  // The largest float below 1 plus 2^-24 is exactly 1: the point 0.
  EXPECT_EQ(mutate_coordinate(next_down(Real(1)), true, 0x1p-24), Real(0));
  EXPECT_EQ(mutate_coordinate(Real(0.5), false, 0.0), Real(0.5));
}

TEST(Mutation, BadArgumentsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mutate_coordinate(Real(1), true, 0.1), std::invalid_argument);
  EXPECT_THROW(mutate_coordinate(Real(-0.1), true, 0.1), std::invalid_argument);
  EXPECT_THROW(mutate_coordinate(Real(nan), true, 0.1), std::invalid_argument);
  EXPECT_THROW(mutate_coordinate(Real(0.5), true, 1.0), std::invalid_argument);
  EXPECT_THROW(mutate_coordinate(Real(0.5), true, nan), std::invalid_argument);
  EXPECT_THROW(wrap_to_unit_interval(2.0), std::invalid_argument);
  EXPECT_THROW(wrap_to_unit_interval(-1.0), std::invalid_argument);
  EXPECT_THROW(wrap_to_unit_interval(nan), std::invalid_argument);
  Rng rng(1);
  Real u[2] = {0.1f, 0.2f}, out[2];
  for (double d : {0.0, -1.0, nan, std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(mutate_primary_sample(rng, d, u, out, 2), std::invalid_argument);
    EXPECT_THROW(mutate_primary_sample(rng, d, u, out, 0), std::invalid_argument);
  }
  // A coordinate outside [0, 1) in what is to move throws before any draw;
  // after the prefix it is not read.
  Real bad[3] = {0.1f, 1.0f, 0.2f}, out3[3];
  Rng before = rng;
  EXPECT_THROW(mutate_primary_sample(rng, 1.0, bad, out3, 3), std::invalid_argument);
  EXPECT_THROW(mutate_prefix_and_resample_rest(rng, 1.0, bad, out3, 2, 3), std::invalid_argument);
  EXPECT_EQ(rng.next_u32(), before.next_u32());
  EXPECT_NO_THROW(mutate_prefix_and_resample_rest(rng, 1.0, bad, out3, 1, 3));
}

TEST(Mutation, NoNaNAtTheClampEndsOfD) {
  Rng rng(7);
  const int n = 64;
  std::vector<Real> u(n), out(n);
  for (double d : {kMinMutationSize, kMaxMutationSize}) {
    for (int rep = 0; rep < 2000; ++rep) {
      for (int j = 0; j < n; ++j) u[j] = rng.uniform();
      u[0] = 0;
      u[1] = next_down(Real(1));
      mutate_primary_sample(rng, d, u.data(), out.data(), n);
      for (int j = 0; j < n; ++j) ASSERT_TRUE(out[j] >= 0 && out[j] < 1) << "d " << d << " " << out[j];
    }
  }
}

// Draw order and in-place use

TEST(Mutation, DocumentedDrawOrder) {
  Rng rng(42), replay(42);
  const Real u[3] = {0.1f, 0.5f, 0.9f};
  Real out[3];
  const double d = 0.7;
  mutate_primary_sample(rng, d, u, out, 3);
  for (int j = 0; j < 3; ++j) {
    const MutationDraw draw = mutation_draw(replay.next_u32());
    EXPECT_EQ(out[j], mutate_coordinate(u[j], draw.positive,
                                        mutation_offset_in_float(draw.xi, mutation_exponent_in_float(d))));
  }
  EXPECT_EQ(rng.next_u32(), replay.next_u32());  // exactly 1 draw per coordinate
}

// The plain tier's move (one coordinate at a time) and the fast tier's (a
// group at a time) make the same numbers bit for bit and spend the same
// draws, for every length around the group's size (partial groups), every
// d from the clamp's ends, and numbers at 0 and just below 1 (the wraps).
TEST(Mutation, PlainAndGroupedMovesMakeTheSameNumbers) {
  Rng values(44);
  for (double d : {kMinMutationSize, 0.01, 0.3, 1.0, kMaxMutationSize}) {
    const float exponent = mutation_exponent_in_float(d);
    for (size_t n : {size_t(1), size_t(7), size_t(8), size_t(9), size_t(17), size_t(69)}) {
      std::vector<Real> u(n), fast(n), plain(n);
      for (int rep = 0; rep < 200; ++rep) {
        for (size_t j = 0; j < n; ++j) u[j] = values.uniform();
        u[0] = rep % 2 ? Real(0) : next_down(Real(1));
        Rng a(uint64_t(rep) * 31 + n), b(uint64_t(rep) * 31 + n);
        move_state_numbers(a, exponent, u.data(), fast.data(), n);
        move_state_numbers_plain(b, exponent, u.data(), plain.data(), n);
        for (size_t j = 0; j < n; ++j)
          ASSERT_EQ(real_to_bits(fast[j]), real_to_bits(plain[j])) << "d " << d << " n " << n << " j " << j;
        ASSERT_EQ(a.next_u32(), b.next_u32()) << "d " << d << " n " << n;  // the same draws spent
      }
    }
  }
}

// One 32-bit draw: the sign from its lowest bit, xi from its top 24 bits
// (the float rng.uniform() makes of the same draw).
TEST(Mutation, OneDrawGivesTheSignAndXi) {
  Rng a(77), b(77);
  int positive = 0;
  for (int i = 0; i < 1000; ++i) {
    const uint32_t bits = a.next_u32();
    const MutationDraw draw = mutation_draw(bits);
    EXPECT_EQ(draw.xi, b.uniform());
    EXPECT_EQ(draw.positive, (bits & 1u) == 1u);
    positive += draw.positive;
  }
  EXPECT_GT(positive, 430);  // 500 expected, sd 16
  EXPECT_LT(positive, 570);
  EXPECT_EQ(mutation_draw(0xffffffffu).xi, next_down(Real(1)));
  EXPECT_EQ(mutation_draw(0xffu).xi, Real(0));
}

// The chain's mutation of a prefix: the prefix as above, every number after
// it one fresh rng.uniform(), whatever it was before.
TEST(Mutation, PrefixMutatedAndTheRestDrawnFresh) {
  Rng rng(43), replay(43);
  const Real u[5] = {0.1f, 0.5f, 0.9f, 0.25f, 0.75f};
  Real out[5];
  const double d = 0.3;
  mutate_prefix_and_resample_rest(rng, d, u, out, 2, 5);
  for (int j = 0; j < 2; ++j) {
    const MutationDraw draw = mutation_draw(replay.next_u32());
    EXPECT_EQ(out[j], mutate_coordinate(u[j], draw.positive,
                                        mutation_offset_in_float(draw.xi, mutation_exponent_in_float(d))));
  }
  for (int j = 2; j < 5; ++j) EXPECT_EQ(out[j], replay.uniform());
  EXPECT_EQ(rng.next_u32(), replay.next_u32());  // 1 draw per number, prefix or not
  // The whole vector as prefix is mutate_primary_sample; an empty prefix a fresh uniform vector.
  Rng a(44), b(44);
  Real all_a[5], all_b[5];
  mutate_prefix_and_resample_rest(a, d, u, all_a, 5, 5);
  mutate_primary_sample(b, d, u, all_b, 5);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(all_a[j], all_b[j]);
  // The chain's unchecked moves with the exponent given are the same moves.
  Rng e(46), f(46);
  Real with_d[5], with_exponent[5];
  mutate_primary_sample(e, d, u, with_d, 5);
  move_state_numbers(f, mutation_exponent_in_float(d), u, with_exponent, 5);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(with_d[j], with_exponent[j]);
  EXPECT_EQ(e.next_u32(), f.next_u32());
  Rng c(45), fresh(45);
  mutate_prefix_and_resample_rest(c, d, u, out, 0, 5);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(out[j], fresh.uniform());
  EXPECT_THROW(mutate_prefix_and_resample_rest(rng, d, u, out, 6, 5), std::invalid_argument);
  EXPECT_THROW(mutate_prefix_and_resample_rest(rng, 0.0, u, out, 2, 5), std::invalid_argument);
}

TEST(Mutation, InPlaceEqualsOutOfPlace) {
  Rng a(5), b(5);
  std::vector<Real> u = {0.3f, 0.0f, 0.999f, 0.5f}, out(4), in_place = u;
  mutate_primary_sample(a, 1.0, u.data(), out.data(), 4);
  mutate_primary_sample(b, 1.0, in_place.data(), in_place.data(), 4);
  EXPECT_EQ(out, in_place);
}

TEST(Mutation, EveryCoordinateMoves) {
  // With d = 1 a coordinate stays put only if xi^2 < half an ulp of u,
  // about xi < 2e-4 near u = 1: a few in 37000.
  Rng rng(11);
  const int D = 37, reps = 1000;
  std::vector<Real> u(D), out(D);
  std::vector<int> moved(D, 0);
  for (int rep = 0; rep < reps; ++rep) {
    for (Real& v : u) v = rng.uniform();
    mutate_primary_sample(rng, 1.0, u.data(), out.data(), D);
    for (int j = 0; j < D; ++j) moved[j] += out[j] != u[j];
  }
  for (int j = 0; j < D; ++j) EXPECT_GE(moved[j], reps - 5) << "coordinate " << j;
}

// The offset law and symmetry

// T(u -> u') = T(u' -> u) on the torus iff the displacement t has the same
// law as 1 - t. Pairs bin j of t with its mirror bin 19 - j: under symmetry
// (c_j - c_mirror)^2 / (c_j + c_mirror) is chi-square with 1 degree of
// freedom, and the 10 pairs sum to chi-square with 10. t = 0 exactly (a step
// below float resolution) is its own mirror and is left out. plus_probability
// is the sign's: 0.5 is mutate_primary_sample, anything else a biased
// kernel built from mutate_coordinate that the statistic must reject.
double symmetry_statistic(uint64_t seed, double d, double plus_probability) {
  const int bins = 20, n = 200000;
  Rng rng(seed);
  std::vector<double> count(bins, 0);
  for (int i = 0; i < n; ++i) {
    Real u = rng.uniform(), v;
    if (plus_probability == 0.5) {
      mutate_primary_sample(rng, d, &u, &v, 1);
    } else {
      bool positive = rng.uniform() < plus_probability;
      v = mutate_coordinate(u, positive, mutation_offset(rng.uniform_double(), d));
    }
    double t = torus_displacement(u, v);
    if (t == 0) continue;
    count[std::min(bins - 1, int(t * bins))] += 1;
  }
  double chi2 = 0;
  for (int j = 0; j < bins / 2; ++j) {
    double a = count[j], b = count[bins - 1 - j];
    if (a + b > 0) chi2 += (a - b) * (a - b) / (a + b);
  }
  return chi2;
}

TEST(Mutation, ProposalIsSymmetric) {
  for (double d : {0.1, 1.0, 10.0})
    EXPECT_LT(symmetry_statistic(uint64_t(1000 * d) + 3, d, 0.5), kChiSquare999Dof10) << "d " << d;
  // The statistic sees a sign probability of 0.55 instead of 0.5 (measured 564).
  EXPECT_GT(symmetry_statistic(4, 1.0, 0.55), 10 * kChiSquare999Dof10);
}

TEST(Mutation, TorusDistanceFollowsTheOffsetLaw) {
  const int n = 100000;
  const double threshold = kKolmogorov999 / std::sqrt(double(n));
  for (double d : {kMinMutationSize, 0.1, 1.0, 10.0, kMaxMutationSize}) {
    double ks = kolmogorov_distance(uint64_t(d * 1e4) + 17, d, n,
                                    [d](double x) { return torus_distance_cdf(x, d); });
    EXPECT_LT(ks, threshold) << "d " << d;
  }
}

TEST(Mutation, LargeDJumpsNearlyUniformly) {
  // A uniform jump on the torus gives r = min(t, 1 - t) uniform on [0, 1/2].
  auto uniform_cdf = [](double x) { return 2 * x; };
  EXPECT_LT(kolmogorov_distance(23, kMaxMutationSize, 100000, uniform_cdf), 0.01);
  // ... and d = 1 is far from that (sqrt(x) + 1 - sqrt(1 - x) at x = 0.1 is 0.368, not 0.2).
  EXPECT_GT(kolmogorov_distance(29, 1.0, 100000, uniform_cdf), 0.1);
}

TEST(Mutation, SmallDTakesTinySteps) {
  // d = 1e-4, r the torus distance moved: P(r > 1e-3) = (1 - 1e-3)^(1/10001)
  // - (1e-3)^(1/10001) = 6.9e-4 and P(r <= 1e-6) = 0.9986.
  Rng rng(31);
  const int n = 100000;
  int far = 0, tiny = 0;
  for (int i = 0; i < n; ++i) {
    Real u = rng.uniform(), v;
    mutate_primary_sample(rng, kMinMutationSize, &u, &v, 1);
    double t = torus_displacement(u, v), r = std::min(t, 1 - t);
    far += r > 1e-3;
    tiny += r <= 1e-6;
  }
  EXPECT_LT(far, 150);  // expected 69
  EXPECT_GT(far, 20);
  EXPECT_GT(tiny, 0.995 * n);
}

// Adaptation of d

TEST(MutationAdaptation, InitialSizeMustBeInRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {0.0, -1.0, 1e-5, 1e4, nan, std::numeric_limits<double>::infinity()})
    EXPECT_THROW(MutationAdaptation{bad}, InputError) << bad;
  EXPECT_EQ(MutationAdaptation(kMinMutationSize).d(), kMinMutationSize);
  EXPECT_EQ(MutationAdaptation(kMaxMutationSize).d(), kMaxMutationSize);
  MutationAdaptation fresh;
  EXPECT_EQ(fresh.d(), 1.0);  // "d starts at 1"
  EXPECT_EQ(fresh.acceptance_rate(), 0.0);
  EXPECT_EQ(fresh.mutations(), 0u);
}

TEST(MutationAdaptation, HandSequence) {
  MutationAdaptation a;
  a.record(true);  // m = 1, A = 1
  EXPECT_DOUBLE_EQ(a.d(), 1.766);
  a.record(false);  // m = 2, A = 1/2
  EXPECT_DOUBLE_EQ(a.d(), 1.766 + (0.5 - 0.234) / 2);
  a.record(false);  // m = 3, A = 1/3
  EXPECT_DOUBLE_EQ(a.d(), 1.766 + (0.5 - 0.234) / 2 + (1.0 / 3 - 0.234) / 3);
  EXPECT_EQ(a.mutations(), 3u);
  EXPECT_EQ(a.accepted(), 1u);
  EXPECT_DOUBLE_EQ(a.acceptance_rate(), 1.0 / 3);
}

TEST(MutationAdaptation, StaysWithinTheClamp) {
  // Refusing everything drives d down by 0.234 H_m: below 0 after ~40 steps.
  MutationAdaptation down;
  for (int i = 0; i < 10000; ++i) {
    down.record(false);
    ASSERT_GE(down.d(), kMinMutationSize);
  }
  EXPECT_EQ(down.d(), kMinMutationSize);
  MutationAdaptation up(999.5);
  for (int i = 0; i < 100; ++i) {
    up.record(true);
    ASSERT_LE(up.d(), kMaxMutationSize);
  }
  EXPECT_EQ(up.d(), kMaxMutationSize);
  Rng rng(3);
  MutationAdaptation coin;
  for (int i = 0; i < 100000; ++i) {
    coin.record(rng.uniform() < Real(0.5));
    ASSERT_TRUE(coin.d() >= kMinMutationSize && coin.d() <= kMaxMutationSize);
  }
}

// Plain Metropolis (no exchange) on a smooth positive target on the 2-D
// torus, a Gaussian bump of width 0.02 around (0.5, 0.5); returns the
// acceptance rate of the last half of the steps. With adaptation != nullptr
// d adapts from 1 by the rule, else d stays fixed.
double bump_acceptance(uint64_t seed, double fixed_d, MutationAdaptation* adaptation) {
  const double sigma = 0.02;
  auto F = [sigma](const Real* u) {
    double r2 = 0;
    for (int j = 0; j < 2; ++j) {
      double t = std::abs(double(u[j]) - 0.5);
      t = std::min(t, 1 - t);
      r2 += t * t;
    }
    return 1e-12 + std::exp(-r2 / (2 * sigma * sigma));  // the floor keeps F > 0
  };
  Rng rng(seed);
  Real x[2] = {0.5f, 0.5f}, y[2];
  double Fx = F(x);
  const int steps = 200000, late = steps / 2;
  int accepted_late = 0;
  for (int i = 0; i < steps; ++i) {
    double d = adaptation ? adaptation->d() : fixed_d;
    mutate_primary_sample(rng, d, x, y, 2);
    double Fy = F(y);
    bool accepted = rng.uniform_double() < acceptance_probability(Fx, Fy);
    if (accepted) {
      x[0] = y[0];
      x[1] = y[1];
      Fx = Fy;
    }
    if (adaptation) adaptation->record(accepted);
    if (i >= late) accepted_late += accepted;
  }
  return double(accepted_late) / (steps - late);
}

TEST(MutationAdaptation, AcceptanceConvergesToTarget) {
  MutationAdaptation adaptation;
  double late_rate = bump_acceptance(2024, 0, &adaptation);
  EXPECT_NEAR(adaptation.acceptance_rate(), kTargetAcceptanceRate, 0.05);
  EXPECT_NEAR(late_rate, kTargetAcceptanceRate, 0.05);
  // Without adaptation, d = 1 is far too large for this bump (measured 0.036)...
  EXPECT_LT(bump_acceptance(2024, 1.0, nullptr), 0.1);
  // ... while the d the rule found (about 0.25) gives 0.234 on its own.
  EXPECT_LT(adaptation.d(), 0.5);
  EXPECT_NEAR(bump_acceptance(77, adaptation.d(), nullptr), kTargetAcceptanceRate, 0.05);
}

}  // namespace
}  // namespace ps
