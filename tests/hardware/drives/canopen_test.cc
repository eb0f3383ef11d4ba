// CiA 301 communication objects, byte-exact: NMT, heartbeat / boot-up, SYNC
// and EMCY frames as the specification lays them out.
#include "kicker/hardware/drives/canopen.h"

#include <gtest/gtest.h>

namespace kicker::canopen {
namespace {

TEST(CanopenIds, PredefinedConnectionSet) {
  EXPECT_EQ(cob_id(kTpdo1Base, 0x21), 0x1A1u);
  EXPECT_EQ(cob_id(kRpdo1Base, 0x21), 0x221u);
  EXPECT_EQ(cob_id(kTpdo2Base, 0x21), 0x2A1u);
  EXPECT_EQ(cob_id(kRpdo2Base, 0x21), 0x321u);
  EXPECT_EQ(cob_id(kSdoTxBase, 0x21), 0x5A1u);
  EXPECT_EQ(cob_id(kSdoRxBase, 0x21), 0x621u);
  EXPECT_EQ(cob_id(kHeartbeatBase, 0x21), 0x721u);
  EXPECT_EQ(cob_id(kEmcyBase, 0x21), 0x0A1u);
  EXPECT_EQ(node_of(0x5A1), 0x21);
  EXPECT_EQ(function_of(0x5A1), kSdoTxBase);
}

TEST(Nmt, CommandFramesAreTwoBytesOnIdZero) {
  EXPECT_EQ(to_string(nmt_frame(NmtCommand::Start, 0x11)), "000 [2] 01 11");
  EXPECT_EQ(to_string(nmt_frame(NmtCommand::Stop, 0x11)), "000 [2] 02 11");
  EXPECT_EQ(to_string(nmt_frame(NmtCommand::EnterPreOperational, 0)), "000 [2] 80 00");
  EXPECT_EQ(to_string(nmt_frame(NmtCommand::ResetNode, 0x42)), "000 [2] 81 42");
  EXPECT_EQ(to_string(nmt_frame(NmtCommand::ResetCommunication, 0)), "000 [2] 82 00");
}

TEST(Nmt, DecodesCommandsAndRejectsOthers) {
  auto m = decode_nmt(nmt_frame(NmtCommand::ResetCommunication, 0x22));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->command, NmtCommand::ResetCommunication);
  EXPECT_EQ(m->node, 0x22);
  EXPECT_FALSE(decode_nmt(CanFrame::make(0x000, {0x03, 0x11})));  // no such command
  EXPECT_FALSE(decode_nmt(CanFrame::make(0x000, {0x01})));        // short
  EXPECT_FALSE(decode_nmt(CanFrame::make(0x001, {0x01, 0x11})));  // not the NMT id
}

TEST(Heartbeat, FramesCarryTheNmtState) {
  EXPECT_EQ(to_string(heartbeat_frame(0x11, NmtState::BootUp)), "711 [1] 00");
  EXPECT_EQ(to_string(heartbeat_frame(0x11, NmtState::Stopped)), "711 [1] 04");
  EXPECT_EQ(to_string(heartbeat_frame(0x11, NmtState::Operational)), "711 [1] 05");
  EXPECT_EQ(to_string(heartbeat_frame(0x11, NmtState::PreOperational)), "711 [1] 7F");
}

TEST(Heartbeat, DecodesStateAndSenderIgnoringTheToggleBit) {
  auto h = decode_heartbeat(CanFrame::make(0x742, {0x85}));  // node guarding toggle set
  ASSERT_TRUE(h);
  EXPECT_EQ(h->node, 0x42);
  EXPECT_EQ(h->state, NmtState::Operational);
  EXPECT_FALSE(decode_heartbeat(CanFrame::make(0x742, {0x06})));  // no such state
  EXPECT_FALSE(decode_heartbeat(CanFrame::make(0x700, {0x05})));  // node 0
  EXPECT_FALSE(decode_heartbeat(CanFrame::make(0x742, {0x05, 0})));
}

TEST(Sync, IsAnEmptyFrameOn080) {
  EXPECT_EQ(to_string(sync_frame()), "080 [0]");
  EXPECT_TRUE(is_sync(sync_frame()));
  EXPECT_TRUE(is_sync(CanFrame::make(0x080, {7})));  // with a SYNC counter
  EXPECT_FALSE(is_sync(CanFrame::make(0x081, {})));
}

TEST(Emcy, FrameIsCodeLittleEndianThenRegisterThenManufacturerBytes) {
  Emcy e;
  e.error_code = kEmcyOverCurrent;  // 0x2310
  e.error_register = 0x03;          // generic + current
  e.manufacturer = {0x01, 0x02, 0x03, 0x04, 0x05};
  EXPECT_EQ(to_string(emcy_frame(0x21, e)), "0A1 [8] 10 23 03 01 02 03 04 05");
  auto d = decode_emcy(CanFrame::make(0x0A1, {0x30, 0x81, 0x11, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->first, 0x21);
  EXPECT_EQ(d->second.error_code, kEmcyHeartbeat);
  EXPECT_EQ(d->second.error_register, 0x11);
  EXPECT_FALSE(decode_emcy(CanFrame::make(0x080, {0, 0, 0, 0, 0, 0, 0, 0})));  // that is SYNC
  EXPECT_FALSE(decode_emcy(CanFrame::make(0x0A1, {0x10, 0x23, 0x03})));        // short
}

TEST(Emcy, ErrorClassesFollowTheHighNibble) {
  EXPECT_STREQ(emcy_class_name(0x0000), "no error");
  EXPECT_STREQ(emcy_class_name(0x1000), "generic");
  EXPECT_STREQ(emcy_class_name(0x2310), "current");
  EXPECT_STREQ(emcy_class_name(0x3210), "voltage");
  EXPECT_STREQ(emcy_class_name(0x4210), "temperature");
  EXPECT_STREQ(emcy_class_name(0x8130), "communication");
  EXPECT_STREQ(emcy_class_name(0x8611), "control");
  EXPECT_STREQ(emcy_class_name(0xFF01), "device specific");
}

TEST(Emcy, ErrorRegisterBitsGoWithTheClass) {
  EXPECT_EQ(error_register_for(0x0000), 0x00);
  EXPECT_EQ(error_register_for(0x1000), 0x01);
  EXPECT_EQ(error_register_for(0x2310), 0x03);
  EXPECT_EQ(error_register_for(0x3210), 0x05);
  EXPECT_EQ(error_register_for(0x4210), 0x09);
  EXPECT_EQ(error_register_for(0x8130), 0x11);
}

}  // namespace
}  // namespace kicker::canopen
