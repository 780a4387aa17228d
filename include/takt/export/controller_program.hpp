#pragma once

#include <span>
#include <string>
#include <string_view>

#include "takt/export/knot_file.hpp"

namespace takt {

/// Galil's time base in PV segments: servo samples at TM 1000, 1024 per second.
inline constexpr double kGalilSamplesPerSecond = 1024.0;
/// The segment times takt writes to a Galil PV buffer [samples]: even, 2 to 2048 (docs/export.md).
inline constexpr long long kGalilShortestSegment = 2;
inline constexpr long long kGalilLongestSegment = 2048;
/// A PV buffer's segments per axis, the closing zero segment included.
inline constexpr long long kGalilBufferSegments = 255;
/// The PMAC segment times takt writes [ms]: whole milliseconds up to this (docs/export.md).
inline constexpr long long kPmacLongestSegmentMs = 4095;

/// One lane of a knot file on a controller axis.
struct ControllerAxis {
  std::string letter;            ///< the controller's axis name: "A" … "H" (Galil), "X", "Y", … (PMAC)
  double counts_per_unit = 1.0;  ///< encoder counts per unit of the lane
};

/// A Galil DMC program of PV segments (`PVA=counts,counts_per_s,samples`, closed by a zero segment,
/// then `BT`): counts are differences of rounded absolute positions, so that they add up exactly;
/// end velocities whole counts/s. Throws InputError naming "--tolerance" when an axis needs more
/// segments than one PV buffer holds, and "--period" when a segment is not a whole, even number of
/// samples within the range.
[[nodiscard]] std::string galil_program(const KnotFile& file, std::span<const ControllerAxis> axes,
                                        std::string_view comment);

/// A Turbo PMAC PVT-mode motion program in absolute mode: `PVT{ms}` whenever the segment time
/// changes, then one `X{pos}:{vel}` line per knot (counts, counts/s with Isx90 = 1000). Throws
/// InputError naming "--period" when a segment is not a whole number of milliseconds in range.
[[nodiscard]] std::string pmac_program(const KnotFile& file, std::span<const ControllerAxis> axes,
                                       std::string_view comment);

}  // namespace takt
