// Tail probabilities of the standard normal and Student's t distributions,
// and the normal score of a tail probability: what the noise-aware
// comparison (image/noise_test.h) turns its per-pixel statistics into.
// Logarithms wherever a tail can underflow a double. Student's t through
// the continued fraction of the incomplete beta function (Numerical
// Recipes, 3rd ed., Section 6.4).
#pragma once

namespace ps {

// log P(|Z| > z), Z standard normal: log erfc(|z| / sqrt 2), past erfc's
// underflow (|z| > 36) from its asymptotic series. 0 at z = 0.
double log_normal_two_sided_tail(double z);

// The z >= 0 with log P(|Z| > z) = log_p (the normal score of a two-sided
// tail probability p = exp(log_p)); log_p >= 0 gives 0. Newton's method,
// from the right of the root, where the log tail's concavity makes it
// converge monotonically.
double normal_score_of_log_tail(double log_p);

// log P(|T| > |t|), T Student's t with nu > 0 degrees of freedom (nu real,
// as Welch-Satterthwaite gives it; +inf or nu > 1e7: the normal tail, off
// by less than (t^4 + 2 t^2) / (4 nu) relative). nu <= 0 or NaN throws
// std::invalid_argument.
double log_student_t_two_sided_tail(double t, double nu);

}  // namespace ps
