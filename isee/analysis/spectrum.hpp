#pragma once
// Spectral analysis of neuron outputs during walking (thesis 4.2.2, Table 4.4 and 4.3.1, Fig. 4.12):
// Hanning-windowed FFT (kissfft), dominant frequency, amplitude as (max - min) / 2, and the phase
// shift of other signals relative to the first at the first one's dominant frequency.
#include <span>
#include <vector>

namespace isee::analysis {

struct Tone {
  double frequency_hz = 0;  // dominant frequency (peak of the windowed spectrum, DC excluded,
                            // refined by parabolic interpolation between bins)
  double amplitude = 0;     // (max - min) / 2 of the signal
  double phase_rad = 0;     // phase of the peak bin (for phase shifts)
};

// `samples` taken at `rate_hz`; at least 8 samples. Throws std::invalid_argument otherwise.
Tone dominant_tone(std::span<const double> samples, double rate_hz);

// Phase shift of each signal relative to signals[0], in degrees in [0, 360), measured at the
// dominant frequency of signals[0]; element 0 is 0.
std::vector<double> phase_shifts_deg(const std::vector<std::vector<double>>& signals);

}  // namespace isee::analysis
