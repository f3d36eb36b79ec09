// The level-2 Daubechies-4 transform and equation 9: filter values and vanishing moments by hand,
// and every coefficient against PyWavelets (Debian's python3-pywt), an independent
// implementation, when it is installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lf/core/wavelet_focus.h"

namespace lf {
namespace {

TEST(Daubechies4, FiltersMatchThePublishedDb2Values) {
  // PyWavelets' db2 dec_lo / dec_hi, as printed in its documentation.
  const double lo[4] = {-0.12940952255126037, 0.2241438680420134, 0.8365163037378079,
                        0.48296291314453416};
  const double hi[4] = {-0.48296291314453416, 0.8365163037378079, -0.2241438680420134,
                        -0.12940952255126037};
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(daubechies4().low[j], lo[j], 1e-14);
    EXPECT_NEAR(daubechies4().high[j], hi[j], 1e-14);
  }
}

TEST(Dwt1d, KillsLinearRampsAwayFromTheEdges) {
  // Two vanishing moments: sum hi[j] = 0 and sum j hi[j] = 0, so an interior detail coefficient
  // of a + b n is 0; the approximation of a constant c is c (lo[0] + .. + lo[3]) = c sqrt 2.
  std::vector<double> ramp(16), ones(16, 3.0);
  for (int n = 0; n < 16; ++n) ramp[n] = 5.0 + 0.25 * n;
  std::vector<double> a(static_cast<std::size_t>(dwt_length(16))), d(a.size());
  dwt_1d(ramp, a, d);
  for (std::size_t k = 1; k + 1 < d.size() - 1; ++k) EXPECT_NEAR(d[k], 0.0, 1e-13) << k;
  dwt_1d(ones, a, d);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k], 3.0 * std::sqrt(2.0), 1e-13);
    EXPECT_NEAR(d[k], 0.0, 1e-13);
  }
  EXPECT_EQ(dwt_length(16), 9);  // floor((16 + 4 - 1) / 2), PyWavelets' symmetric length
}

TEST(WaveletRatio, IsDetailOverTheRestOfTheEnergy) {
  // Equation 9 assembled from the two levels' detail sub-bands: a constant with one brighter
  // pixel, whose details are all that pixel's.
  std::vector<double> v(8 * 8, 2.0);
  v[27] = 3.0;
  const GrayWindow w(v, 8, 8);
  const Dwt2 l1 = dwt2(w);
  const Dwt2 l2 = dwt2(GrayWindow(l1.approx, l1.rows, l1.cols));
  double energy = 0;
  for (double x : v) energy += x * x;
  const double h = l1.detail_energy() + l2.detail_energy();
  EXPECT_GT(h, 0.0);
  EXPECT_DOUBLE_EQ(wavelet_ratio(w), h / (energy - h));
}

// Runs /usr/bin/python3 on a small script that prints PyWavelets' wavedec2 of the window.
// Returns "" when python3 or pywt is missing.
std::string pywt_coefficients(const std::vector<double>& v, int rows, int cols) {
  const std::string dir = std::string(LF_BINARY_DIR) + "/test-work";
  std::system(("mkdir -p '" + dir + "'").c_str());
  const std::string in = dir + "/pywt_in.txt", out = dir + "/pywt_out.txt";
  {
    std::ofstream f(in);
    f << rows << " " << cols << "\n";
    f.precision(17);
    for (double x : v) f << x << "\n";
  }
  const std::string cmd = "/usr/bin/python3 '" + std::string(LF_SOURCE_DIR) +
                          "/tests/unit/pywt_wavedec2.py' '" + in + "' > '" + out + "' 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) return "";
  std::ifstream f(out);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<double> numbers(std::istream& in, std::size_t n) {
  std::vector<double> out(n);
  for (double& x : out) in >> x;
  return out;
}

TEST(Dwt2, MatchesPyWaveletsWavedec2) {
  for (const auto& [rows, cols] : {std::pair{20, 40}, std::pair{7, 13}, std::pair{21, 201}}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(rows * 1000 + cols));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> v(static_cast<std::size_t>(rows * cols));
    for (double& x : v) x = u(rng);
    const std::string text = pywt_coefficients(v, rows, cols);
    if (text.empty()) {
      GTEST_SKIP() << "python3-pywt not installed (apt-get install python3-pywt): the DWT is "
                      "not compared with PyWavelets";
    }
    const Dwt2 l1 = dwt2(GrayWindow(v, rows, cols));
    const Dwt2 l2 = dwt2(GrayWindow(l1.approx, l1.rows, l1.cols));
    // wavedec2 order: cA2, (cH2, cV2, cD2), (cH1, cV1, cD1); each "r c" then its values.
    std::istringstream in(text);
    auto expect_band = [&](const std::vector<double>& ours, int r, int c, const char* what) {
      int pr = 0, pc = 0;
      in >> pr >> pc;
      ASSERT_EQ(pr, r) << what;
      ASSERT_EQ(pc, c) << what;
      const std::vector<double> theirs = numbers(in, ours.size());
      for (std::size_t i = 0; i < ours.size(); ++i) {
        ASSERT_NEAR(ours[i], theirs[i], 1e-12) << what << " [" << i << "] of " << rows << "x"
                                               << cols;
      }
    };
    expect_band(l2.approx, l2.rows, l2.cols, "cA2");
    expect_band(l2.horizontal, l2.rows, l2.cols, "cH2");
    expect_band(l2.vertical, l2.rows, l2.cols, "cV2");
    expect_band(l2.diagonal, l2.rows, l2.cols, "cD2");
    expect_band(l1.horizontal, l1.rows, l1.cols, "cH1");
    expect_band(l1.vertical, l1.rows, l1.cols, "cV1");
    expect_band(l1.diagonal, l1.rows, l1.cols, "cD1");
    // And equation 9 from PyWavelets' coefficients, printed last.
    double their_ratio = 0;
    in >> their_ratio;
    EXPECT_NEAR(wavelet_ratio(GrayWindow(v, rows, cols)), their_ratio, 1e-12 * their_ratio);
  }
}

}  // namespace
}  // namespace lf
