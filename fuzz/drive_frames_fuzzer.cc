// Fuzz target: every CAN frame the drive master and the emulated drive
// decode (SDO, PDO, EMCY, heartbeat, NMT, SYNC; hardware/drives). Each input
// is a first byte of options and then 12-byte records:
//   bytes 0-1  identifier (big-endian; bit 15 remote frame, bit 14 extended,
//              the rest the 11-bit id or the low bits of a 29-bit one)
//   byte 2     data length (low 4 bits, values above 8 are clipped)
//   bytes 3-10 data
//   byte 11    milliseconds to run after the frame (mod 40)
// The frames go to every decoder directly and onto an in-process bus shared
// by a DriveMaster and, with option bit 0, the eight emulated drives it
// boots and enables (option bit 1), stepped in 1 ms ticks on a manual clock.
#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/canopen.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/drive_master.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"
#include "kicker/hardware/drives/pdo.h"
#include "kicker/hardware/drives/sdo.h"

namespace {

using namespace kicker;

const DrivesConfig& drives_config() {
  static const DrivesConfig c =
      DrivesConfig::load(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "hardware.json");
  return c;
}

CanFrame frame_of(const std::uint8_t* r) {
  CanFrame f;
  const std::uint32_t head = (std::uint32_t{r[0]} << 8) | r[1];
  f.rtr = (head & 0x8000) != 0;
  f.extended = (head & 0x4000) != 0;
  f.id = f.extended ? (head & 0x3FFF) * 0x8001u % (CanFrame::kMaxExtendedId + 1) : (head & 0x7FF);
  f.length = static_cast<std::uint8_t>(std::min(r[2] & 0x0F, 8));
  if (!f.rtr) std::copy(r + 3, r + 3 + f.length, f.data.begin());
  return f;
}

void decode_everywhere(const CanFrame& f) {
  const std::uint8_t node = canopen::node_of(f.id);
  (void)canopen::decode_nmt(f);
  (void)canopen::decode_heartbeat(f);
  (void)canopen::is_sync(f);
  if (auto e = canopen::decode_emcy(f)) (void)canopen::emcy_class_name(e->second.error_code);
  if (auto m = canopen::decode_sdo_request(f, node)) (void)canopen::sdo_abort_text(m->abort_code);
  if (auto m = canopen::decode_sdo_response(f, node)) (void)canopen::sdo_abort_text(m->abort_code);
  (void)canopen::decode_rpdo1(f, node);
  (void)canopen::decode_rpdo2(f, node);
  (void)canopen::decode_tpdo1(f, node);
  (void)canopen::decode_tpdo2(f, node);
  (void)to_string(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kRecord = 12, kMaxRecords = 64;
  if (size < 1) return 0;
  const bool with_drives = data[0] & 1, enable = data[0] & 2;
  const DrivesConfig& config = drives_config();

  ManualClock clock(100.0);
  InProcessBus bus(clock);
  std::unique_ptr<CanTransport> master_port = bus.attach("master");
  std::unique_ptr<CanTransport> intruder = bus.attach("fuzz");
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  if (with_drives) {
    for (const AxisConfig& a : config.axes) {
      ports.push_back(bus.attach(a.name));
      drives.push_back(std::make_unique<FakeCia402Drive>(
          FakeCia402Drive::params_for(a, a.kind == AxisKind::Slide ? 1.4 : 0.003), *ports.back()));
    }
  }
  DriveMaster master(config, *master_port);
  std::array<AxisSetpoint, kAxes> setpoints{};
  long ticks = 0;
  const long cycle_ticks = std::lround(config.sync_period / 0.001);
  auto tick = [&] {
    clock.advance(0.001);
    for (auto& d : drives) d->poll();
    if (++ticks % cycle_ticks == 0) {
      master.cycle(setpoints);
      for (int i = 0; i < kAxes; ++i)  // the rods wander a little
        setpoints[static_cast<std::size_t>(i)].position = 0.01 * std::sin(0.05 * static_cast<double>(ticks + i));
    } else {
      master.poll();
    }
  };
  master.start();
  master.set_enabled(enable);
  if (with_drives)  // the boot, so that the frames meet a running master
    for (int k = 0; k < 1000 && master.phase() != DriveMaster::Phase::Operational; ++k) tick();

  const std::size_t records = std::min((size - 1) / kRecord, kMaxRecords);
  for (std::size_t i = 0; i < records; ++i) {
    const std::uint8_t* r = data + 1 + i * kRecord;
    const CanFrame f = frame_of(r);
    decode_everywhere(f);
    (void)intruder->send(f, clock.now());
    for (int k = 0; k <= r[11] % 40; ++k) tick();
    for (CanEvent e = intruder->receive(0); e.kind != CanEvent::Kind::None; e = intruder->receive(0)) {
    }
  }
  for (int i = 0; i < kAxes; ++i) (void)master.axis(i).feedback();
  return 0;
}
