// The paper's equations against the test vectors of tests/vectors/eqNN.csv,
// whose expected values bc computed from the literals, independently of this
// code (tests/vectors/make_vectors.sh; layout in notes/formats.md).
// Tolerance: |got - expect| <= 1e-14 |expect| (about 45 ulps; each function
// rounds a handful of times, and a literal like 0.7 reaches us rounded to a
// double, moving the results by ~1e-16); Eq. (13)'s closed form 1e-11 (its
// lgamma of n ~ n ln n = 1.4e7 at n = 10^6 in long double leaves ~1e-12).
// An "error" cell: the function must throw.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "paper/importance_equations.h"
#include "paper/metropolis_equations.h"
#include "paper/sppm_equations.h"

namespace ps {
namespace {

constexpr double kRelativeTolerance = 1e-14;
constexpr double kClosedFormTolerance = 1e-11;

struct VectorFile {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  return cells;
}

VectorFile read_vectors(const std::string& name) {
  const std::string path = testing::source_path("tests/vectors/" + name);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  VectorFile file;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells = split(line);
    if (file.columns.empty()) {
      file.columns = cells;
    } else {
      if (cells.size() != file.columns.size())
        throw std::runtime_error(path + ": a row of " + std::to_string(cells.size()) + " cells under " +
                                 std::to_string(file.columns.size()) + " columns: " + line);
      file.rows.push_back(cells);
    }
  }
  return file;
}

double number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw std::runtime_error("not a number: '" + text + "'");
  return v;
}

int64_t whole(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) throw std::runtime_error("not an integer: '" + text + "'");
  return v;
}

uint64_t count(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE)
    throw std::runtime_error("not a count: '" + text + "'");
  return v;
}

// One row's inputs, by column name.
struct Row {
  const VectorFile& file;
  const std::vector<std::string>& cells;
  const std::string& text(const std::string& column) const {
    for (size_t c = 0; c < file.columns.size(); ++c)
      if (file.columns[c] == column) return cells[c];
    throw std::runtime_error("no column " + column);
  }
  double operator[](const std::string& column) const { return number(text(column)); }
  Rgb rgb(const std::string& prefix) const { return Rgb((*this)[prefix + "_r"], (*this)[prefix + "_g"], (*this)[prefix + "_b"]); }
};

using Evaluate = std::function<std::vector<double>(const Row&)>;

std::vector<double> channels(const Rgb& c) { return {c.r, c.g, c.b}; }

// Checks every row of `name`: the last `outputs` columns are the expected values.
void check_file(const std::string& name, size_t outputs, const Evaluate& evaluate,
                const std::function<double(const Row&)>& tolerance = [](const Row&) { return kRelativeTolerance; }) {
  const VectorFile file = read_vectors(name);
  ASSERT_GT(file.columns.size(), outputs) << name;
  ASSERT_GE(file.rows.size(), 5u) << name;
  const size_t first_output = file.columns.size() - outputs;
  for (const std::vector<std::string>& cells : file.rows) {
    const Row row{file, cells};
    std::string line;
    for (const std::string& c : cells) line += (line.empty() ? "" : ",") + c;
    if (cells[first_output] == "error") {
      EXPECT_THROW(evaluate(row), std::logic_error) << name << ": " << line;
      continue;
    }
    std::vector<double> got;
    try {
      got = evaluate(row);
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": " << line << " threw " << e.what();
      continue;
    }
    ASSERT_EQ(got.size(), outputs) << name;
    const double tol = tolerance(row);
    for (size_t k = 0; k < outputs; ++k) {
      const double want = number(cells[first_output + k]);
      EXPECT_LE(std::abs(got[k] - want), tol * std::abs(want))
          << name << ": " << line << ": column " << file.columns[first_output + k] << " got "
          << ::testing::PrintToString(got[k]);
    }
  }
}

TEST(EquationVectors, Eq01AccumulatedPhotonCount) {
  check_file("eq01.csv", 1, [](const Row& r) {
    return std::vector<double>{accumulated_photon_count(r["N_i"], r["M_i"], r["alpha"])};
  });
}

TEST(EquationVectors, Eq02PpmRadius) {
  check_file("eq02.csv", 1, [](const Row& r) {
    return std::vector<double>{ppm_radius_update(r["R_i"], r["N_i"], r["M_i"], r["alpha"])};
  });
}

// Eq. (3) is Eq. (5) with F = 1 (uniform photon shooting).
TEST(EquationVectors, Eq03PhotonTermOfUniformShooting) {
  check_file("eq03.csv", 3, [](const Row& r) { return channels(photon_flux_contribution(r.rgb("f_r"), r.rgb("phi_p"), 1.0)); });
}

TEST(EquationVectors, Eq04SharedFlux) {
  check_file("eq04.csv", 3, [](const Row& r) {
    return channels(shared_flux_update(r.rgb("tau"), r.rgb("phi"), r["R_next"], r["R_i"]));
  });
}

TEST(EquationVectors, Eq05WeightedPhotonTerm) {
  check_file("eq05.csv", 3, [](const Row& r) {
    return channels(photon_flux_contribution(r.rgb("f_r"), r.rgb("phi_p"), r["inv_F"]));
  });
}

TEST(EquationVectors, Eq06HitPointImportance) {
  check_file("eq06.csv", 1, [](const Row& r) { return std::vector<double>{hit_point_importance(r.rgb("T"), r["W_e"])}; });
}

// Eq. (7)'s estimate, one scattering event: T times the sampled bounce's
// weight f_r |cos| / pdf, then the roulette's 1/q.
TEST(EquationVectors, Eq07EyePathThroughputStep) {
  check_file("eq07.csv", 3, [](const Row& r) {
    const Rgb weight = r.rgb("f_r") * (r["cos_abs"] / r["pdf"]);
    return channels(eye_path_throughput_survived(eye_path_throughput_scattered(r.rgb("T"), weight), r["q"]));
  });
}

TEST(EquationVectors, Eq08ImportanceDensity) {
  check_file("eq08.csv", 1, [](const Row& r) { return std::vector<double>{importance_density(r["importance_sum"], r["d"])}; });
}

TEST(EquationVectors, Eq09ScaleValue) {
  check_file("eq09.csv", 1, [](const Row& r) { return std::vector<double>{scale_value(r["r"], r["delta"], r["k"])}; });
}

TEST(EquationVectors, Eq10ScalarImportance) {
  check_file("eq10.csv", 1, [](const Row& r) {
    return std::vector<double>{scalar_importance(r["v_i"], r["v_max"], r["s_i"], r["s_min"], r["s_max"])};
  });
}

TEST(EquationVectors, Eq11Normalization) {
  check_file("eq11.csv", 1, [](const Row& r) {
    return std::vector<double>{normalization_factor(r["sum_MU"], count(r.text("n")))};
  });
}

TEST(EquationVectors, Eq12AcceptanceProbability) {
  check_file("eq12.csv", 1, [](const Row& r) {
    return std::vector<double>{acceptance_probability(r["F_current"], r["F_proposed"])};
  });
}

TEST(EquationVectors, Eq13RadiusSequence) {
  check_file(
      "eq13.csv", 1,
      [](const Row& r) {
        const std::string& kind = r.text("kind");
        const int64_t i = whole(r.text("i"));
        if (kind == "step") return std::vector<double>{kz_radius_update(r["R"], i, r["alpha"])};
        if (kind == "closed_form") return std::vector<double>{kz_radius_closed_form(r["R"], i, r["alpha"])};
        throw std::runtime_error("unknown kind " + kind);
      },
      [](const Row& r) { return r.text("kind") == "closed_form" ? kClosedFormTolerance : kRelativeTolerance; });
}

// Every equation has its file, named by its number, made by the script.
TEST(EquationVectors, EveryEquationHasAFile) {
  for (int n = 1; n <= 13; ++n) {
    char name[16];
    std::snprintf(name, sizeof name, "eq%02d.csv", n);
    EXPECT_NO_THROW(read_vectors(name)) << name;
  }
}

}  // namespace
}  // namespace ps
