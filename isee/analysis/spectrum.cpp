#include "isee/analysis/spectrum.hpp"

#include <kissfft/kiss_fftr.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <stdexcept>

namespace isee::analysis {
namespace {

// Real FFT of the Hanning-windowed, mean-removed signal (kissfft needs an even length).
std::vector<std::complex<double>> windowed_spectrum(std::span<const double> x) {
  const std::size_t n = x.size() & ~std::size_t{1};
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) mean += x[i];
  mean /= static_cast<double>(n);
  std::vector<kiss_fft_scalar> in(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(i) / static_cast<double>(n - 1));
    in[i] = static_cast<kiss_fft_scalar>((x[i] - mean) * w);
  }
  std::unique_ptr<std::remove_pointer_t<kiss_fftr_cfg>, decltype(&kiss_fftr_free)> cfg(
      kiss_fftr_alloc(static_cast<int>(n), 0, nullptr, nullptr), &kiss_fftr_free);
  if (!cfg) throw std::runtime_error("kissfft could not plan a transform of " + std::to_string(n) + " samples");
  std::vector<kiss_fft_cpx> out(n / 2 + 1);
  kiss_fftr(cfg.get(), in.data(), out.data());
  std::vector<std::complex<double>> s(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) s[k] = {out[k].r, out[k].i};
  return s;
}

std::size_t peak_bin(const std::vector<std::complex<double>>& s) {
  std::size_t best = 1;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (std::abs(s[k]) > std::abs(s[best])) best = k;
  return best;
}

}  // namespace

Tone dominant_tone(std::span<const double> samples, double rate_hz) {
  if (samples.size() < 8) throw std::invalid_argument("at least 8 samples are needed for a spectrum");
  if (!(rate_hz > 0)) throw std::invalid_argument("the sample rate must be positive");
  const auto s = windowed_spectrum(samples);
  const std::size_t n = samples.size() & ~std::size_t{1};
  const std::size_t k = peak_bin(s);
  // Parabolic interpolation of the log magnitude around the peak (bins are rate/n apart).
  double offset = 0;
  if (k > 0 && k + 1 < s.size()) {
    const double a = std::log(std::abs(s[k - 1]) + 1e-300), b = std::log(std::abs(s[k]) + 1e-300),
                 c = std::log(std::abs(s[k + 1]) + 1e-300);
    const double d = a - 2 * b + c;
    if (d < 0) offset = 0.5 * (a - c) / d;
  }
  Tone t;
  t.frequency_hz = (static_cast<double>(k) + offset) * rate_hz / static_cast<double>(n);
  const auto [lo, hi] = std::minmax_element(samples.begin(), samples.end());
  t.amplitude = (*hi - *lo) / 2;
  t.phase_rad = std::arg(s[k]);
  return t;
}

std::vector<double> phase_shifts_deg(const std::vector<std::vector<double>>& signals) {
  std::vector<double> out;
  if (signals.empty()) return out;
  const auto ref = windowed_spectrum(signals[0]);
  const std::size_t k = peak_bin(ref);
  for (const auto& sig : signals) {
    if (sig.size() != signals[0].size()) throw std::invalid_argument("signals of different lengths");
    const auto s = windowed_spectrum(sig);
    // A signal lagging the reference by d has phase arg(ref) - d at the same bin.
    double d = (std::arg(ref[k]) - std::arg(s[k])) * 180.0 / M_PI;
    d = std::fmod(d, 360.0);
    if (d < 0) d += 360.0;
    if (d >= 359.9995) d = 0;
    out.push_back(d);
  }
  return out;
}

}  // namespace isee::analysis
