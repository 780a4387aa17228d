#pragma once

#include <vector>

namespace takt {

/// One impact record: uniformly sampled time [s] and displacement.
struct ImpactRecord {
  std::vector<double> t;
  std::vector<double> z;
};

/// A mode identified from impact tests.
struct ModalEstimate {
  double frequency = 0.0;  ///< natural frequency [Hz]
  double damping = 0.0;    ///< ζ
};

/// Identifies the dominant mode from one or several impacts (paper §3.2.1: 10 impacts, FFT). Per
/// record: the damped frequency is the FFT peak (Hann window, zero-padded to 10 mHz, refined by a
/// parabola through the log energies of the three top bins); the damping is the logarithmic
/// decrement, a least-squares line through the logarithms of the free decay's positive peaks
/// (those above 5 % of the largest). The records' estimates are averaged. Throws InputError on a
/// record that is too short, not uniformly sampled, or has no decaying oscillation.
[[nodiscard]] ModalEstimate identify_mode(const std::vector<ImpactRecord>& records);

}  // namespace takt
