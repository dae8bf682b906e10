#!/usr/bin/env bash
# Writes tests/vectors/eq01.csv ... eq13.csv: for each numbered equation of
# the paper, rows of inputs and the expected output, hard cases included
# (limits, degenerate guards, huge and tiny values, inputs the function must
# refuse). notes/formats.md ("Equation test vectors") documents the layout;
# tests/test_equation_vectors.cpp checks src/paper/ against them.
#
#   bash tests/vectors/make_vectors.sh [DIR]      (DIR: tests/vectors)
#
# How: the inputs are written below as decimal literals; every expected
# value is computed from those literals by GNU bc (`bc -l`, package bc on
# every Debian) at 400 decimal digits (the closed form of Eq. (13) at 60,
# the error of its 10^6-term product staying below 1e-50), never by the
# project's code, then rounded to 20 significant digits. A literal that is
# not a binary fraction (0.7) reaches a C++ reader rounded to the nearest
# double, which moves a well-conditioned result by about 1e-16 relative;
# the hard cases near a branch (Eq. (9) at delta, Eq. (10)'s tiny range) use
# literals that are exact doubles. "error" in the output columns: the
# function must refuse the input (a parameter outside the equation's domain).
# The formulas are the readings of notes/equations.md.
set -euo pipefail
cd "$(dirname "$0")"
dir=${1:-.}
export BC_LINE_LENGTH=0

# The bc prelude: sci(x) prints x as "<sign> <20 digits> <exponent>", the
# digits rounded half up, and awk turns that into d.ddd...e<exponent>.
prelude='
scale = 400
define sci(x) {
  auto e, n, s
  if (x == 0) { print "0 0 0\n"; return 0 }
  if (x < 0) { print "- "; x = -x } else { print "+ " }
  e = 0
  while (x >= 10) { x = x / 10; e = e + 1 }
  while (x < 1) { x = x * 10; e = e - 1 }
  s = scale; scale = 0
  n = (x * 10^19 + 0.5) / 1
  if (n >= 10^20) { n = n / 10; e = e + 1 }
  scale = s
  print n, " ", e, "\n"
  return 0
}
define min(a, b) { if (a < b) return a; return b }
pi = 4 * a(1)
'

# "1.5e-300" -> "(1.5*10^(-300))": bc has no exponent notation.
to_bc() { sed -E 's/([0-9.]+)e([-+]?)([0-9]+)/(\1*10^(\2\3))/g' <<<"$1"; }

# value EXPR: EXPR (bc, with the literals already converted) to 20 digits.
value() {
  { echo "$prelude"; echo "z = sci($1)"; } | bc -l | awk '
    $1 == "0" { print "0"; next }
    { sign = ($1 == "-") ? "-" : ""; d = $2; e = $3
      m = substr(d, 1, 1) "." substr(d, 2); sub(/0+$/, "", m); sub(/\.$/, "", m)
      print sign m (e == 0 ? "" : "e" e) }'
}

# row INPUTS... -- EXPR...: one CSV line, the inputs as given, then each
# expected value. In EXPR, $1..$n name the inputs (converted for bc).
row() {
  local inputs=() exprs=() out=() seen=0 a e i
  for a in "$@"; do
    if [ "$a" = "--" ]; then seen=1; continue; fi
    if [ $seen = 0 ]; then inputs+=("$a"); else exprs+=("$a"); fi
  done
  for e in "${exprs[@]}"; do
    if [ "$e" = error ]; then out+=(error); continue; fi
    for ((i = ${#inputs[@]}; i >= 1; --i)); do e=${e//\$$i/$(to_bc "${inputs[i-1]}")}; done
    out+=("$(value "$e")")
  done
  local IFS=,
  echo "${inputs[*]},${out[*]}"
}

# error_row INPUTS... COUNT: inputs the function must refuse, COUNT outputs.
error_row() {
  local n=${!#} inputs=("${@:1:$#-1}") out=() k
  for ((k = 0; k < n; ++k)); do out+=(error); done
  local IFS=,
  echo "${inputs[*]},${out[*]}"
}

eq01() {
  echo "# Eq. (1): N_next = N_i + alpha M_i; alpha in (0, 1]"
  echo "N_i,M_i,alpha,N_next"
  for r in "0 0 0.7" "10 5 0.7" "100 0 0.7" "0 3 0.7" "7 3 1" "2.5 4 0.7" "5 3 0.000001" \
           "1e16 1 0.7" "1e300 1e300 0.7" "1e-300 2e-300 0.7"; do
    row $r -- '$1 + $3 * $2'
  done
  for r in "1 1 0" "1 1 1.5" "1 1 -0.7" "1 1 nan"; do error_row $r 1; done
}

eq02() {
  echo "# Eq. (2): R_next = R_i sqrt((N_i + alpha M_i) / (N_i + M_i)); N_i = M_i = 0 keeps R_i"
  echo "R_i,N_i,M_i,alpha,R_next"
  for r in "1 10 5 0.7" "0.01 0 5 0.7" "0.01 50 0 0.7" "2 10 5 1" "1 1e15 1 0.7" \
           "1e-300 3 4 0.7" "1e300 3 4 0.7" "0.125 1e12 1e12 0.5"; do
    row $r -- '$1 * sqrt(($2 + $4 * $3) / ($2 + $3))'
  done
  row 0.01 0 0 0.7 -- '0.01'
  for r in "1 -1 5 0.7" "1 5 -1 0.7" "1 10 5 0" "1 10 5 1.25"; do error_row $r 1; done
}

eq03() {
  echo "# Eq. (3): one photon's term f_r phi_p per channel (uniform shooting, F = 1)"
  echo "f_r_r,f_r_g,f_r_b,phi_p_r,phi_p_g,phi_p_b,phi_r,phi_g,phi_b"
  for r in "0.23077466748725573 0.22599999 0.21645 1.5 1.2 0.3" "0 0 0 5 5 5" "0.5 0.25 0.125 0 2 1e-5" \
           "1e-100 2e-100 3e-100 1e200 1e200 1e200" "1e-200 1e-150 1 1e-100 1e-150 1e-300" "1 1 1 12.75 9 3"; do
    row $r -- '$1 * $4' '$2 * $5' '$3 * $6'
  done
}

eq04() {
  echo "# Eq. (4): tau_next = (tau_i + phi_i) (R_next / R_i)^2 per channel; R_i > 0"
  echo "tau_r,tau_g,tau_b,phi_r,phi_g,phi_b,R_next,R_i,tau_next_r,tau_next_g,tau_next_b"
  for r in "1 2 3 0.5 0.5 0.5 0.9 1" "4 5 6 1 1 1 0.3 0.3" "0 0 0 0 0 0 0.5 1" \
           "2 0 1 0 3 1 0.92195444572928873100 1" "1 1 1 1 1 1 1e200 2e200" "1 1 1 1 1 1 1e-200 2e-200" \
           "1e300 1e-300 7 1e300 1e-300 0 0.75 1"; do
    row $r -- '($1 + $4) * ($7 / $8)^2' '($2 + $5) * ($7 / $8)^2' '($3 + $6) * ($7 / $8)^2'
  done
  for r in "1 1 1 1 1 1 0.5 0" "1 1 1 1 1 1 0.5 -1" "1 1 1 1 1 1 0.5 nan"; do error_row $r 3; done
}

eq05() {
  echo "# Eq. (5): one photon's term f_r phi_p / F(P) per channel, given inv_F = 1 / F(P) finite and > 0"
  echo "f_r_r,f_r_g,f_r_b,phi_p_r,phi_p_g,phi_p_b,inv_F,phi_r,phi_g,phi_b"
  for r in "0.2 0.3 0.4 1 2 3 1" "0.2 0.3 0.4 1 2 3 0.25" "0.2 0.3 0.4 1 2 3 1000000" \
           "0.5 0.5 0.5 8 8 8 1e-9" "1e-100 1 0 1e100 1e-300 1 1e150" "0.1 0.1 0.1 3 3 3 7.5"; do
    row $r -- '$1 * $4 * $7' '$2 * $5 * $7' '$3 * $6 * $7'
  done
  for w in 0 -1 inf nan; do error_row 0.2 0.3 0.4 1 2 3 "$w" 3; done
}

eq06() {
  echo "# Eqs. (6)/(7): importance of a hit point I = W_e * luminance(T), Rec. 709 (0.2126, 0.7152, 0.0722)"
  echo "T_r,T_g,T_b,W_e,I"
  for r in "1 1 1 1" "1 0 0 1" "0 1 0 1" "0 0 1 1" "0.5 0.25 0.125 2" "0 0 0 1" "1 1 1 0" \
           "0.725 0.71 0.68 1" "1e300 1e300 1e300 1" "1e-300 0 0 1" "3 2 1 1e-6"; do
    row $r -- '$4 * (0.2126 * $1 + 0.7152 * $2 + 0.0722 * $3)'
  done
  for r in "-0.1 1 1 1" "1 nan 1 1" "1 1 inf 1" "1 1 1 -1" "1 1 1 inf"; do error_row $r 1; done
}

eq07() {
  echo "# Eq. (7), its Monte Carlo estimate, one scattering event: T_next = T f_r |cos| / (pdf q), q the Russian roulette survival probability (1: no roulette)"
  echo "T_r,T_g,T_b,f_r_r,f_r_g,f_r_b,cos_abs,pdf,q,T_next_r,T_next_g,T_next_b"
  # Lambertian (f_r = albedo / pi, pdf = cos / pi): the throughput times the albedo.
  for r in "1 1 1 0.23077466748725573 0.22599999 0.21645 0.6 0.19098593171027440 1" \
           "0.5 0.25 1 0.2 0.2 0.2 0.8 0.25464790894703254 0.5" \
           "1 1 1 0.9 0.9 0.9 1 1 1" "2 2 2 0.3 0.3 0.3 0 0.1 1" "1 1 1 0.5 0.5 0.5 0.5 0.5 0.05" \
           "1e-200 1 1e100 1e-100 1 1e-100 1 1e-100 0.25" "3 3 3 0.1 0.2 0.3 1e-12 1e-12 1"; do
    row $r -- '$1 * $4 * $7 / ($8 * $9)' '$2 * $5 * $7 / ($8 * $9)' '$3 * $6 * $7 / ($8 * $9)'
  done
  for r in "1 1 1 0.2 0.2 0.2 0.5 0 1" "1 1 1 0.2 0.2 0.2 0.5 -1 1" "1 1 1 0.2 0.2 0.2 0.5 0.5 0" \
           "1 1 1 0.2 0.2 0.2 0.5 0.5 1.5" "1 1 1 -0.2 0.2 0.2 0.5 0.5 1" "1 1 1 0.2 0.2 0.2 -0.5 0.5 1" \
           "1 1 1 0.2 nan 0.2 0.5 0.5 1"; do error_row $r 3; done
}

eq08() {
  echo "# Eq. (8): I(x) = importance_sum / (pi d^2), d = R_0 finite and > 0"
  echo "importance_sum,d,I"
  for r in "1 1" "3.5 0.01" "0 0.5" "1e-300 1" "1 1e-150" "1e100 1e150" "12 0.0625"; do
    row $r -- '$1 / (pi * $2^2)'
  done
  for r in "1 0" "1 -0.5" "1 inf" "1 nan"; do error_row $r 1; done
}

eq09() {
  echo "# Eq. (9): s = 1 if r > 1; exp(1 - r) if delta < r <= 1; 1 + k exp(1 - r) if r <= delta"
  echo "r,delta,k,s"
  for r in "2 0.3 4" "1.0000000000000002 0.3 4" "1e300 0.3 4"; do row $r -- '1'; done
  for r in "1 0.3 4" "0.5 0.3 4" "0.30000000000000004 0.3 4" "0.75 0.5 0"; do row $r -- 'e(1 - $1)'; done
  for r in "0.3 0.3 4" "0.1 0.3 4" "0 0.3 4" "0 0.3 0" "1 1 4" "1e-300 0.3 4" "0.2 0.3 1000000"; do
    row $r -- '1 + $3 * e(1 - $1)'
  done
  for r in "-0.1 0.3 4" "nan 0.3 4" "inf 0.3 4" "0.5 0 4" "0.5 1.5 4" "0.5 0.3 -1" "0.5 0.3 inf"; do
    error_row $r 1
  done
}

eq10() {
  echo "# Eq. (10): m = v_i + (v_max - v_i) (s_i - s_min) / (s_max - s_min), held to v_max; s_max = s_min gives v_i"
  echo "v_i,v_max,s_i,s_min,s_max,m"
  for r in "0.4 0.85 1 1 9" "0.4 0.85 9 1 9" "0.4 0.85 5 1 9" "0.1 0.85 9.055 1 9.055" "0.2 0.8 2 1.5 3.5" \
           "0.85 0.85 5 1 9" "0.25 0.75 1.0000000000004547473508864641189575195312 1 1.0000000000009094947017729282379150390625" \
           "1e-300 1e-200 2 1 3"; do
    row $r -- '$1 + ($2 - $1) * ($3 - $4) / ($5 - $4)'
  done
  row 0.5 0.85 3 3 3 -- '0.5'
  for r in "0.9 0.85 2 1 3" "0.4 0.85 0.5 1 3" "0.4 0.85 4 1 3" "nan 0.85 2 1 3" "0.4 0.85 2 1 inf"; do
    error_row $r 1
  done
}

eq11() {
  echo "# Eq. (11): f = sum_MU / n over n uniform paths; n = 0 gives 0 (not yet available)"
  echo "sum_MU,n,f"
  for r in "10 4" "0 10" "1e300 3" "1e-300 10" "123.456 18446744073709551615" "7 1"; do
    row $r -- '$1 / $2'
  done
  row 5 0 -- '0'
  row 0 0 -- '0'
  for r in "-1 5" "inf 5" "nan 5"; do error_row $r 1; done
}

eq12() {
  echo "# Eq. (12): a = min(1, F_proposed / F_current); F_proposed = 0 gives 0; F_current = 0 < F_proposed gives 1"
  echo "F_current,F_proposed,a"
  for r in "2 1" "1 2" "1 1" "1e-300 1e300" "1e200 1e-100" "3 2.9999999999999996" "0.75 0.5"; do
    row $r -- 'min(1, $2 / $1)'
  done
  for r in "3 0" "0 0"; do row $r -- '0'; done
  row 0 5 -- '1'
  for r in "-1 1" "1 -1" "nan 1" "1 nan" "inf 1" "1 inf"; do error_row $r 1; done
}

eq13() {
  echo "# Eq. (13), i 1-based: kind step: expect = R_{i+1} = R sqrt((i + alpha) / (i + 1)) with R = R_i;"
  echo "# kind closed_form: expect = R_n = R prod_{j=1}^{n-1} sqrt((j + alpha) / (j + 1)) with R = R_1, n = i"
  echo "kind,R,i,alpha,expect"
  for r in "1 1 0.7" "1 2 0.7" "0.05 10 0.7" "1 5 1" "1 1 0.000001" "1e-300 3 0.7" "1e300 3 0.7" \
           "1 1000000000000000 0.7" "1 4611686018427387904 0.7"; do
    row step $r -- '$2 * sqrt(($3 + $4) / ($3 + 1))'
  done
  local closed='$2 * sqrt(p(($3), ($4)))'
  prelude+='
define p(n, a) {
  auto j, q, s
  s = scale; scale = 60; q = 1
  for (j = 1; j < n; ++j) q = q * (j + a) / (j + 1)
  scale = s
  return q
}'
  for r in "1 1 0.7" "1 2 0.7" "2 10 0.7" "1 1000 0.7" "3 100 1" "0.01 1000000 0.7" "1 100000 0.5"; do
    row closed_form $r -- "$closed"
  done
  for r in "step 1 0 0.7" "step 1 -5 0.7" "step 1 1 0" "step 1 1 1.5" "closed_form 1 0 0.7" "closed_form 1 5 0"; do
    error_row $r 1
  done
}

for n in 01 02 03 04 05 06 07 08 09 10 11 12 13; do
  "eq$n" > "$dir/eq$n.csv"
  echo "wrote $dir/eq$n.csv ($(grep -vc '^#' "$dir/eq$n.csv") lines)"
done
