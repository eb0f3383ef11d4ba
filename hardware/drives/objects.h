// The object dictionary entries the drive master uses (CiA 301 communication
// profile, CiA 402 drive profile), with their data sizes in bytes.
#pragma once

#include <cstdint>

namespace kicker::canopen {

struct ObjectId {
  std::uint16_t index;
  std::uint8_t subindex;
  std::uint8_t size;  // bytes: 1, 2 or 4
};

namespace od {
// CiA 301
inline constexpr ObjectId kDeviceType{0x1000, 0, 4};
inline constexpr ObjectId kErrorRegister{0x1001, 0, 1};
inline constexpr ObjectId kConsumerHeartbeat{0x1016, 1, 4};  // (node << 16) | time in ms
inline constexpr ObjectId kProducerHeartbeat{0x1017, 0, 2};  // ms, 0 = off
inline constexpr std::uint16_t kRpdoCommunication = 0x1400;  // + PDO number − 1; sub 1 COB-ID, sub 2 type
inline constexpr std::uint16_t kRpdoMapping = 0x1600;        // sub 0 count, sub 1.. (index << 16 | sub << 8 | bits)
inline constexpr std::uint16_t kTpdoCommunication = 0x1800;
inline constexpr std::uint16_t kTpdoMapping = 0x1A00;
inline constexpr std::uint32_t kPdoCobIdInvalid = 0x80000000;  // bit 31: PDO disabled
// CiA 402
inline constexpr ObjectId kAbortConnectionOption{0x6007, 0, 2};  // 0 none, 1 fault, 2 disable voltage, 3 quick stop
inline constexpr ObjectId kErrorCode{0x603F, 0, 2};
inline constexpr ObjectId kControlword{0x6040, 0, 2};
inline constexpr ObjectId kStatusword{0x6041, 0, 2};
inline constexpr ObjectId kModesOfOperation{0x6060, 0, 1};
inline constexpr ObjectId kModesOfOperationDisplay{0x6061, 0, 1};
inline constexpr ObjectId kPositionActual{0x6064, 0, 4};        // counts
inline constexpr ObjectId kVelocityActual{0x606C, 0, 4};        // counts/s
inline constexpr ObjectId kMaxCurrent{0x6073, 0, 2};            // ‰ of the motor rated current
inline constexpr ObjectId kMotorRatedCurrent{0x6075, 0, 4};     // mA
inline constexpr ObjectId kCurrentActual{0x6078, 0, 2};         // ‰ of the motor rated current, signed
inline constexpr ObjectId kTargetPosition{0x607A, 0, 4};        // counts
inline constexpr ObjectId kSoftwareLimitMin{0x607D, 1, 4};      // counts
inline constexpr ObjectId kSoftwareLimitMax{0x607D, 2, 4};      // counts
inline constexpr ObjectId kMaxProfileVelocity{0x607F, 0, 4};    // counts/s
inline constexpr ObjectId kProfileVelocity{0x6081, 0, 4};       // counts/s
inline constexpr ObjectId kProfileAcceleration{0x6083, 0, 4};   // counts/s²
inline constexpr ObjectId kProfileDeceleration{0x6084, 0, 4};   // counts/s²
inline constexpr ObjectId kInterpolationPeriodValue{0x60C2, 1, 1};  // cycle = value · 10^index s
inline constexpr ObjectId kInterpolationPeriodIndex{0x60C2, 2, 1};  // signed exponent, −3 = ms
inline constexpr ObjectId kMaxAcceleration{0x60C5, 0, 4};       // counts/s²
inline constexpr ObjectId kMaxDeceleration{0x60C6, 0, 4};       // counts/s²
}  // namespace od

// modes of operation (0x6060)
enum class OperationMode : std::int8_t { ProfilePosition = 1, CyclicSynchronousPosition = 8 };

}  // namespace kicker::canopen
