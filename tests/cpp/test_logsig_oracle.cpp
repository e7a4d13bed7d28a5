// Signatures, log-signatures and Lyndon basis labels against iisignature 0.24 (method 'S'),
// read from ../shared/reference/iisignature (never copied into the repository).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/csv_reader.hpp"
#include "signature/log_signature.hpp"
#include "signature/lyndon_basis.hpp"
#include "signature/lyndon_words.hpp"
#include "signature/path_signature.hpp"
#include "file_text.hpp"

using namespace lieshape;
using namespace lieshape::signature;

namespace {

const std::string kDir = std::string(LIESHAPE_SHARED_DIR) + "/reference/iisignature/";

bool data_required() {
  const char* v = std::getenv("LIESHAPE_REQUIRE_DATA");
  return v != nullptr && std::string(v) == "1";
}

using lieshape::testutil::slurp;  // the file's text, "" when it cannot be read

#define LOAD_OR_SKIP(var, path)                                                        \
  const std::string var = slurp(path);                                                 \
  if (var.empty()) {                                                                   \
    if (data_required()) FAIL() << "reference file missing: " << (path);               \
    GTEST_SKIP() << "reference file " << (path) << " not found; skipping oracle test"; \
  }

RowMatrix to_matrix(const nlohmann::json& rows) {
  RowMatrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c].get<double>();
  return m;
}

// Relative error measured against the scale of each tensor level: max over the entries of level
// m of |a_i - b_i| / max_{j in level m} |b_j|. Element-wise relative errors are meaningless for
// entries that are near zero by cancellation, and the stored paths are rounded to 12 decimals
// (checked: their level-1 signatures differ from `sig` by ~1e-13), which bounds the achievable
// agreement at ~1e-12 of each level's scale.
struct LevelwiseError {
  double normwise = 0.0;   // the statistic above
  double elementwise = 0.0;  // max |a_i - b_i| / |b_i| (reported only)
};
LevelwiseError compare(const VectorXd& a, const std::vector<double>& b, const std::vector<size_t>& level_sizes) {
  LevelwiseError e;
  size_t begin = 0;
  for (size_t n : level_sizes) {
    double scale = 0.0;
    for (size_t i = begin; i < begin + n; ++i) scale = std::max(scale, std::abs(b[i]));
    for (size_t i = begin; i < begin + n; ++i) {
      const double diff = std::abs(a[static_cast<Eigen::Index>(i)] - b[i]);
      e.normwise = std::max(e.normwise, diff / scale);
      if (b[i] != 0.0) e.elementwise = std::max(e.elementwise, diff / std::abs(b[i]));
    }
    begin += n;
  }
  return e;
}
std::vector<size_t> signature_level_sizes(int d, int L) {
  std::vector<size_t> out;
  for (int m = 1; m <= L; ++m) out.push_back(TensorShape(d, m).level_size(m));
  return out;
}
std::vector<size_t> logsig_level_sizes(int d, int L) {
  std::vector<size_t> out;
  for (int m = 1; m <= L; ++m) out.push_back(lyndon_word_count(d, m));
  return out;
}

}  // namespace

TEST(LogSignatureOracle, TwentyTwoCasesSignatureLogSignatureAndBasis) {
  LOAD_OR_SKIP(text, kDir + "logsig_cases.json");
  const auto doc = nlohmann::json::parse(text);
  const auto& cases = doc.at("cases");
  ASSERT_EQ(cases.size(), 22u);
  double worst_sig = 0.0, worst_logsig = 0.0, worst_sig_elementwise = 0.0, worst_logsig_elementwise = 0.0;
  for (size_t k = 0; k < cases.size(); ++k) {
    const auto& c = cases[k];
    const int d = c.at("dim"), L = c.at("level");
    SCOPED_TRACE("case " + std::to_string(k) + ": d=" + std::to_string(d) + " L=" + std::to_string(L));
    const RowMatrix path = to_matrix(c.at("path"));
    ASSERT_EQ(path.cols(), d);

    const auto sig_ref = c.at("sig").get<std::vector<double>>();
    const VectorXd sig = path_signature(path, L).without_unit();
    ASSERT_EQ(static_cast<size_t>(sig.size()), sig_ref.size());
    ASSERT_EQ(sig.size(), c.at("siglength").get<long>());
    const LevelwiseError e_sig = compare(sig, sig_ref, signature_level_sizes(d, L));
    EXPECT_LT(e_sig.normwise, 1e-9);
    worst_sig = std::max(worst_sig, e_sig.normwise);
    worst_sig_elementwise = std::max(worst_sig_elementwise, e_sig.elementwise);

    const auto ls_ref = c.at("logsig").get<std::vector<double>>();
    const VectorXd ls = log_signature(path, L);
    ASSERT_EQ(static_cast<size_t>(ls.size()), ls_ref.size());
    ASSERT_EQ(ls.size(), c.at("logsiglength").get<long>());
    const LevelwiseError e_ls = compare(ls, ls_ref, logsig_level_sizes(d, L));
    EXPECT_LT(e_ls.normwise, 1e-9);
    worst_logsig = std::max(worst_logsig, e_ls.normwise);
    worst_logsig_elementwise = std::max(worst_logsig_elementwise, e_ls.elementwise);

    const auto labels_ref = c.at("basis").get<std::vector<std::string>>();
    EXPECT_EQ(LyndonBasis::cached(d, L)->labels(), labels_ref);
  }
  std::cout << "max level-relative error vs iisignature: sig " << worst_sig << ", logsig " << worst_logsig
            << " (element-wise: sig " << worst_sig_elementwise << ", logsig " << worst_logsig_elementwise << ")\n";
}

TEST(LogSignatureOracle, MotionSizedPathD69Level3) {
  LOAD_OR_SKIP(path_text, kDir + "path_d69_n131.csv");
  LOAD_OR_SKIP(ref_text, kDir + "logsig_d69_l3.csv");
  const RowMatrix path = io::read_numeric_csv(path_text, "path_d69_n131.csv").values;
  ASSERT_EQ(path.rows(), 131);
  ASSERT_EQ(path.cols(), 69);
  const RowMatrix ref = io::read_numeric_csv(ref_text, "logsig_d69_l3.csv").values;
  ASSERT_EQ(ref.size(), 111895);
  const std::vector<double> expected(ref.data(), ref.data() + ref.size());
  const VectorXd ls = log_signature(path, 3);
  ASSERT_EQ(ls.size(), 111895);
  const LevelwiseError e = compare(ls, expected, logsig_level_sizes(69, 3));
  std::cout << "d=69 L=3: max level-relative error " << e.normwise << " (element-wise " << e.elementwise << ")\n";
  EXPECT_LT(e.normwise, 1e-9);
}
