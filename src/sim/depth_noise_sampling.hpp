#pragma once

// The random and tabulated pieces of the depth camera's noise model (DepthNoise), private to the simulator:
// uniform and standard normal deviates from raw std::mt19937_64 draws, and the incidence-angle factor.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace veer::sim::noise_sampling {

// Uniform in [0, 1) from the top 53 bits of a 64-bit draw.
inline double uniform53(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// Tables of the ziggurat method for the standard normal (Marsaglia & Tsang, "The Ziggurat Method for
// Generating Random Variables", J. Stat. Softw. 5(8), 2000), 128 layers.
struct ZigguratTables {
  static constexpr int kLayers = 128;
  // Right edge of the base layer and the common area of every layer, for f(x) = exp(-x^2 / 2); with these
  // values the layers' recursion closes at the top (f = 1) to 1e-14.
  static constexpr double kR = 3.4426198558966514;
  static constexpr double kArea = 0.009912563035336481;

  ZigguratTables() {
    // x[i] is the width of layer i, which spans f(x[i]) <= y <= f(x[i + 1]); layer 0 is the base strip plus
    // the tail, widened to the same area.
    x[0] = kArea / f(kR);
    x[1] = kR;
    for (int i = 1; i < kLayers - 1; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(f(x[i]) + kArea / x[i]));
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) fx[i] = f(x[i]);
  }
  static double f(double x) { return std::exp(-0.5 * x * x); }

  double x[kLayers + 1];
  double fx[kLayers + 1];
};

inline const ZigguratTables& ziggurat_tables() {
  static const ZigguratTables tables;
  return tables;
}

// Standard normal deviates from a std::mt19937_64 by the ziggurat method: each 64-bit draw gives two 32-bit
// words, and a word gives a deviate with one multiplication in 98.8 % of the cases (7 bits pick the layer,
// 1 the sign, 24 the position; the rare wedge and tail cases take extra draws), exact in distribution up to
// the 24-bit position grid (3e-7 sigma). Built on raw outputs rather than std::normal_distribution, whose
// algorithm differs between standard libraries, so the same seed gives the same image with any of them.
class NormalSource {
 public:
  explicit NormalSource(std::mt19937_64& rng) : rng_(rng), z_(ziggurat_tables()) {}

  double operator()() {
    for (;;) {
      const std::uint32_t word = next_word();
      const int i = static_cast<int>(word & 0x7F);
      const double sign = (word & 0x80) ? -1.0 : 1.0;
      const double x = static_cast<double>(word >> 8) * 0x1.0p-24 * z_.x[i];
      if (x < z_.x[i + 1]) return sign * x;  // inside the layer's part wholly under the curve
      if (i == 0) return sign * tail();
      // The wedge between the curve and the layer's rectangle: accept under the curve.
      const double y = z_.fx[i] + uniform53(rng_()) * (z_.fx[i + 1] - z_.fx[i]);
      if (y < ZigguratTables::f(x)) return sign * x;
    }
  }

 private:
  std::uint32_t next_word() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const std::uint64_t bits = rng_();
    spare_ = static_cast<std::uint32_t>(bits >> 32);
    has_spare_ = true;
    return static_cast<std::uint32_t>(bits);
  }
  // Marsaglia's exact sampler of the normal tail beyond kR.
  double tail() {
    for (;;) {
      const double a = -std::log(1.0 - uniform53(rng_())) / ZigguratTables::kR;  // 1 - u in (0, 1]: finite log
      const double b = -std::log(1.0 - uniform53(rng_()));
      if (2.0 * b > a * a) return ZigguratTables::kR + a;
    }
  }

  std::mt19937_64& rng_;
  const ZigguratTables& z_;
  std::uint32_t spare_{0};
  bool has_spare_{false};
};

// theta^2 / (pi/2 - theta)^2 of the noise model as a function of c = cos(theta): equal to (acos c / asin c)^2,
// tabulated on [kAngleTableFrom, 1] and interpolated linearly; with the default coefficients the resulting sigma
// is within 0.02 % of the exact one for every depth in 0.5-4.5 m (checked offline on a fine grid). The table
// is small enough (8 KB) to stay in the L1 cache. Below kAngleTableFrom (86 degrees), where the factor diverges,
// it is computed exactly.
class AngleFactor {
 public:
  static constexpr double kAngleTableFrom = 0.0625;
  static constexpr int kSteps = 1024;

  AngleFactor() {
    for (int i = 0; i <= kSteps; ++i) table_[i] = exact(kAngleTableFrom + (1.0 - kAngleTableFrom) * i / kSteps);
  }
  double operator()(double c) const {
    if (c < kAngleTableFrom) return exact(c);
    const double s = (std::min(c, 1.0) - kAngleTableFrom) * (kSteps / (1.0 - kAngleTableFrom));
    const int i = std::min(static_cast<int>(s), kSteps - 1);
    return table_[i] + (s - i) * (table_[i + 1] - table_[i]);
  }
  static double exact(double c) {
    const double theta = std::acos(c);
    const double grazing = 0.5 * std::numbers::pi - theta;
    return theta * theta / (grazing * grazing);
  }

 private:
  double table_[kSteps + 1];
};

inline const AngleFactor& angle_factor() {
  static const AngleFactor a;
  return a;
}

}  // namespace veer::sim::noise_sampling
