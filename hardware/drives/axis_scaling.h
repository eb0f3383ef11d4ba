// Conversions between SI units at the rod (m, rad, N, N·m) and the CANopen
// units of one drive (encoder counts, counts/s, ‰ of rated current), by the
// axis's AxisConfig. Positions saturate at the int32 range.
#pragma once

#include <cstdint>

#include "kicker/hardware/drives/drive_config.h"

namespace kicker {

std::int32_t to_counts(const AxisConfig& a, double position);      // m or rad → counts
double from_counts(const AxisConfig& a, std::int32_t counts);       // counts → m or rad
double velocity_from_counts(const AxisConfig& a, std::int32_t counts_per_s);
std::uint32_t speed_to_counts(const AxisConfig& a, double speed);   // |m/s| or |rad/s| → counts/s
std::uint32_t accel_to_counts(const AxisConfig& a, double accel);   // |m/s²| or |rad/s²| → counts/s²
// a force/torque limit → max current (0x6073, ‰ of rated), clipped to the
// axis's max_force; +inf → the axis's limit
std::uint16_t current_limit_permille(const AxisConfig& a, double force_limit);
// actual current (0x6078, ‰ of rated, signed) → force (N) or torque (N·m) in the axis's direction
double force_from_permille(const AxisConfig& a, std::int16_t permille);
std::uint32_t rated_current_ma(const AxisConfig& a);  // 0x6075

}  // namespace kicker
