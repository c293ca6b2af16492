// CANopen and CiA 402: the SDO, NMT, heartbeat and EMCY codecs byte for byte, the power
// state machine from both sides, drive units, the SDO client's timeout and retries, and
// the master against drive emulators on the virtual bus — boot, configuration, velocity,
// and every safety case of issue 5 with the tick it is handled in.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "drivers/canopen_services.hpp"
#include "drivers/cia402_drive_emulator.hpp"
#include "drivers/cia402_master.hpp"
#include "drivers/cia402_power_state.hpp"
#include "drivers/drive_units.hpp"
#include "drivers/sdo_client.hpp"
#include "drivers/sdo_codec.hpp"
#include "drivers/virtual_can_bus.hpp"

namespace talus::drivers {
namespace {

using namespace canopen;
using namespace cia402;

std::vector<std::uint8_t> bytes_of(const CanFrame& frame) { return {frame.data.begin(), frame.data.begin() + frame.dlc}; }

CanFrame frame_of(std::uint32_t id, std::vector<std::uint8_t> bytes) {
  CanFrame frame;
  frame.id = id;
  frame.dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) frame.data[i] = bytes[i];
  return frame;
}

// ---------------------------------------------------------------- codecs

TEST(SdoCodec, ExpeditedRequestsAreTheStandardsBytes) {
  // Write 50 ms to 0x1017:00 (two bytes) on node 5: 2B 17 10 00 32 00 00 00 to 0x605.
  const CanFrame write = encode_sdo(5, true, {SdoKind::kDownloadRequest, {0x1017, 0}, 50, 2});
  EXPECT_EQ(write.id, 0x605u);
  EXPECT_EQ(bytes_of(write), (std::vector<std::uint8_t>{0x2B, 0x17, 0x10, 0x00, 0x32, 0x00, 0x00, 0x00}));
  const CanFrame four = encode_sdo(5, true, {SdoKind::kDownloadRequest, {0x1600, 1}, 0x60400010, 4});
  EXPECT_EQ(bytes_of(four), (std::vector<std::uint8_t>{0x23, 0x00, 0x16, 0x01, 0x10, 0x00, 0x40, 0x60}));
  const CanFrame one = encode_sdo(5, true, {SdoKind::kDownloadRequest, {0x6060, 0}, 9, 1});
  EXPECT_EQ(one.data[0], 0x2F);
  const CanFrame read = encode_sdo(5, true, {SdoKind::kUploadRequest, {0x6061, 0}, 0, 0});
  EXPECT_EQ(bytes_of(read), (std::vector<std::uint8_t>{0x40, 0x61, 0x60, 0x00, 0, 0, 0, 0}));
}

TEST(SdoCodec, RepliesDecodeWithTheirSizeAndAbortCode) {
  const SdoMessage value = decode_sdo(frame_of(0x585, {0x4F, 0x61, 0x60, 0x00, 0x09, 0xAA, 0xBB, 0xCC}));
  EXPECT_EQ(value.kind, SdoKind::kUploadResponse);
  EXPECT_EQ(value.object, (ObjectAddress{0x6061, 0}));
  EXPECT_EQ(value.size_bytes, 1);
  EXPECT_EQ(value.value, 9u);  // the bytes beyond the size are not the value's
  EXPECT_EQ(decode_sdo(frame_of(0x585, {0x42, 0x00, 0x10, 0x00, 0x92, 0x01, 0x02, 0x00})).value, 0x00020192u);
  EXPECT_EQ(decode_sdo(frame_of(0x585, {0x60, 0x17, 0x10, 0x00, 0, 0, 0, 0})).kind, SdoKind::kDownloadResponse);
  const SdoMessage abort = decode_sdo(frame_of(0x585, {0x80, 0x60, 0x60, 0x00, 0x30, 0x00, 0x09, 0x06}));
  EXPECT_EQ(abort.kind, SdoKind::kAbort);
  EXPECT_EQ(abort.value, 0x06090030u);
  EXPECT_EQ(describe_sdo_abort(abort.value), "invalid value for parameter");
  EXPECT_EQ(describe_sdo_abort(0x06020000), "object does not exist in the object dictionary");
  // A segmented upload (a string) is recognised and not spoken; a short frame is no SDO.
  EXPECT_EQ(decode_sdo(frame_of(0x585, {0x41, 0x08, 0x10, 0x00, 20, 0, 0, 0})).kind, SdoKind::kUnsupported);
  EXPECT_EQ(decode_sdo(frame_of(0x585, {0x60, 0x17, 0x10})).kind, SdoKind::kMalformed);
  EXPECT_EQ(decode_sdo(frame_of(0x585, {0xE0, 0, 0, 0, 0, 0, 0, 0})).kind, SdoKind::kMalformed);
  EXPECT_EQ(decode_sdo(frame_of(0x185, {0x60, 0, 0, 0, 0, 0, 0, 0})).kind, SdoKind::kMalformed);
}

TEST(CanopenServices, NmtHeartbeatSyncAndEmergencyFrames) {
  const CanFrame reset = nmt_frame(NmtCommand::kResetCommunication, 3);
  EXPECT_EQ(reset.id, 0u);
  EXPECT_EQ(bytes_of(reset), (std::vector<std::uint8_t>{0x82, 0x03}));
  ASSERT_TRUE(decode_nmt(reset));
  EXPECT_EQ(decode_nmt(reset)->command, NmtCommand::kResetCommunication);
  EXPECT_FALSE(decode_nmt(frame_of(0, {0x83, 0x03})));
  EXPECT_FALSE(decode_nmt(frame_of(0, {0x01, 0x80})));  // node 128
  EXPECT_EQ(sync_frame().id, 0x080u);
  EXPECT_EQ(sync_frame().dlc, 0);
  const CanFrame heartbeat = heartbeat_frame(4, NmtState::kPreOperational);
  EXPECT_EQ(heartbeat.id, 0x704u);
  EXPECT_EQ(bytes_of(heartbeat), (std::vector<std::uint8_t>{0x7F}));
  EXPECT_EQ(decode_heartbeat_state(frame_of(0x704, {0x85})), NmtState::kOperational);  // toggle bit
  EXPECT_FALSE(decode_heartbeat_state(frame_of(0x704, {0x06})));
  const auto emergency = decode_emergency(frame_of(0x084, {0x10, 0x23, 0x03, 1, 2, 3, 4, 5}));
  ASSERT_TRUE(emergency);
  EXPECT_EQ(emergency->error_code, 0x2310);
  EXPECT_EQ(emergency->error_register, 0x03);
  EXPECT_EQ(describe_emergency_code(0x2310), "current");
  EXPECT_EQ(describe_emergency_code(0x8130), "heartbeat or life guard error");
  EXPECT_EQ(describe_emergency_code(0x0000), "error reset");
  EXPECT_EQ(bytes_of(emergency_frame(4, *emergency)), (std::vector<std::uint8_t>{0x10, 0x23, 0x03, 1, 2, 3, 4, 5}));
}

// ---------------------------------------------------------------- power state machine

TEST(Cia402PowerState, StatuswordsDecodeByDesignsMasksWhateverTheOtherBits) {
  EXPECT_EQ(decode_statusword(0x0040), PowerState::kSwitchOnDisabled);
  EXPECT_EQ(decode_statusword(0x0250), PowerState::kSwitchOnDisabled);  // remote, voltage
  EXPECT_EQ(decode_statusword(0x0231), PowerState::kReadyToSwitchOn);
  EXPECT_EQ(decode_statusword(0x0233), PowerState::kSwitchedOn);
  EXPECT_EQ(decode_statusword(0x0637), PowerState::kOperationEnabled);  // target reached
  EXPECT_EQ(decode_statusword(0x0007), PowerState::kQuickStopActive);
  EXPECT_EQ(decode_statusword(0x0218), PowerState::kFault);
  EXPECT_EQ(decode_statusword(0x000F), PowerState::kFaultReactionActive);
  EXPECT_EQ(decode_statusword(0x0000), PowerState::kNotReadyToSwitchOn);
  for (const PowerState state : {PowerState::kSwitchOnDisabled, PowerState::kReadyToSwitchOn, PowerState::kSwitchedOn,
                                 PowerState::kOperationEnabled, PowerState::kQuickStopActive, PowerState::kFault}) {
    EXPECT_EQ(decode_statusword(statusword_bits(state)), state) << to_string(state);
  }
}

TEST(Cia402PowerState, TheMastersControlwordsWalkADriveToOperationEnabled) {
  PowerState drive = PowerState::kSwitchOnDisabled;
  std::uint16_t previous = 0;
  std::vector<std::uint16_t> sent;
  for (int i = 0; i < 3; ++i) {
    const std::uint16_t command = controlword_toward_enabled(drive, previous);
    sent.push_back(command);
    drive = apply_controlword(drive, command, previous);
    previous = command;
  }
  EXPECT_EQ(sent, (std::vector<std::uint16_t>{0x06, 0x07, 0x0F}));
  EXPECT_EQ(drive, PowerState::kOperationEnabled);
  // From fault: a rising edge of bit 7, prepared first if the bit was already set.
  EXPECT_EQ(controlword_toward_enabled(PowerState::kFault, 0x0F), 0x80);
  EXPECT_EQ(controlword_toward_enabled(PowerState::kFault, 0x80), 0x00);
  EXPECT_EQ(apply_controlword(PowerState::kFault, 0x80, 0x00), PowerState::kSwitchOnDisabled);
  EXPECT_EQ(apply_controlword(PowerState::kFault, 0x80, 0x80), PowerState::kFault);  // no edge
  EXPECT_EQ(apply_controlword(PowerState::kFault, 0x0F, 0x00), PowerState::kFault);
  // Leaving operation: disable operation, shutdown, disable voltage, quick stop.
  EXPECT_EQ(apply_controlword(PowerState::kOperationEnabled, 0x07, 0x0F), PowerState::kSwitchedOn);
  EXPECT_EQ(apply_controlword(PowerState::kOperationEnabled, 0x06, 0x0F), PowerState::kReadyToSwitchOn);
  EXPECT_EQ(apply_controlword(PowerState::kOperationEnabled, 0x00, 0x0F), PowerState::kSwitchOnDisabled);
  EXPECT_EQ(apply_controlword(PowerState::kOperationEnabled, 0x02, 0x0F), PowerState::kQuickStopActive);
  EXPECT_EQ(apply_controlword(PowerState::kQuickStopActive, 0x00, 0x02), PowerState::kSwitchOnDisabled);
  EXPECT_EQ(apply_controlword(PowerState::kSwitchOnDisabled, 0x0F, 0x00), PowerState::kSwitchOnDisabled);
}

TEST(DriveUnits, WheelSpeedInEachUnitAndBack) {
  DriveUnits units{VelocityUnit::kRpm, 4096, 10, 1};
  const double one_rev_per_s = 2 * std::numbers::pi;  // 10 motor rev/s = 600 rpm
  EXPECT_EQ(drive_velocity_from_wheel(units, one_rev_per_s), 600);
  EXPECT_NEAR(wheel_radps_from_drive(units, 600), one_rev_per_s, 1e-12);
  units.velocity_unit = VelocityUnit::kDeciRpm;
  EXPECT_EQ(drive_velocity_from_wheel(units, one_rev_per_s), 6000);
  units.velocity_unit = VelocityUnit::kCountsPerSecond;
  EXPECT_EQ(drive_velocity_from_wheel(units, one_rev_per_s), 40960);
  units.polarity = -1;
  EXPECT_EQ(drive_velocity_from_wheel(units, one_rev_per_s), -40960);
  EXPECT_NEAR(wheel_rad_from_counts(units, -40960), one_rev_per_s, 1e-12);
  EXPECT_EQ(drive_velocity_from_wheel(units, 1e300), -2147483647);
  EXPECT_EQ(drive_velocity_from_wheel(units, std::nan("")), 0);
}

// ---------------------------------------------------------------- SDO client

TEST(SdoClient, RetriesATimeoutThenGivesUpAbortingEachAttempt) {
  VirtualCanNetwork network;
  auto master = network.attach("can");
  auto wire = network.attach("can");
  SdoClient client(9, {50'000'000, 2});
  ASSERT_TRUE(client.write(*master, {0x6060, 0}, 9, 1, 0));
  EXPECT_FALSE(client.read(*master, {0x6061, 0}, 0));  // one at a time
  std::vector<std::uint8_t> commands;
  for (std::int64_t t = 0; t <= 200'000'000; t += 10'000'000) {
    client.poll(*master, t);
    CanFrame frame;
    while (wire->receive(frame)) commands.push_back(frame.data[0]);
  }
  EXPECT_EQ(client.outcome(), SdoOutcome::kTimedOut);
  EXPECT_EQ(client.attempts(), 3u);
  EXPECT_EQ(client.abort_code(), 0x05040000u);
  // request, then (abort, request) twice, then the last abort: 0x2F = write one byte.
  EXPECT_EQ(commands, (std::vector<std::uint8_t>{0x2F, 0x80, 0x2F, 0x80, 0x2F, 0x80}));
}

TEST(SdoClient, IgnoresRepliesForAnotherObject) {
  VirtualCanNetwork network;
  auto master = network.attach("can");
  SdoClient client(9, {});
  ASSERT_TRUE(client.read(*master, {0x6061, 0}, 0));
  client.on_reply(decode_sdo(frame_of(0x589, {0x4F, 0x60, 0x60, 0x00, 3, 0, 0, 0})));
  EXPECT_EQ(client.outcome(), SdoOutcome::kPending);
  EXPECT_EQ(client.stray_replies(), 1u);
  client.on_reply(decode_sdo(frame_of(0x589, {0x4F, 0x61, 0x60, 0x00, 3, 0, 0, 0})));
  EXPECT_EQ(client.outcome(), SdoOutcome::kDone);
  EXPECT_EQ(client.value(), 3u);
}

// ---------------------------------------------------------------- the emulator's SDO server

struct SdoBench {
  VirtualCanNetwork network;
  std::unique_ptr<VirtualCanBus> master = network.attach("can"), rack = network.attach("can");
  Cia402DriveEmulator drive{DriveEmulatorConfig{}};
  SdoClient client{1, {}};
  std::int64_t now_ns = 0;

  SdoBench() {
    drive.power_on(0);
    run(30'000'000);
  }
  void run(std::int64_t until_ns) {
    for (; now_ns <= until_ns; now_ns += 1'000'000) {
      network.set_time_ns(now_ns);
      CanFrame frame;
      while (master->receive(frame)) {
        if (frame.id == 0x581) client.on_reply(decode_sdo(frame));
      }
      client.poll(*master, now_ns);
      CanFrame in;
      while (rack->receive(in)) drive.on_frame(in, *rack, now_ns);
      drive.update(*rack, now_ns);
    }
  }
  // The abort code of a write (0 when accepted).
  std::uint32_t write(ObjectAddress object, std::uint32_t value, std::uint8_t size) {
    client.clear();
    client.write(*master, object, value, size, now_ns);
    run(now_ns + 5'000'000);
    return client.outcome() == SdoOutcome::kAborted ? client.abort_code() : 0;
  }
};

TEST(Cia402DriveEmulator, RefusesWhatARealDriveRefuses) {
  SdoBench bench;
  EXPECT_TRUE(bench.drive.booted());
  EXPECT_EQ(bench.write({0x6060, 0}, 7, 1), 0x06090030u);  // no such mode here
  EXPECT_EQ(bench.write({0x6041, 0}, 0, 2), 0x06010002u);  // statusword is read-only
  EXPECT_EQ(bench.write({0x2000, 0}, 0, 2), 0x06020000u);
  EXPECT_EQ(bench.write({0x6060, 5}, 0, 1), 0x06090011u);
  EXPECT_EQ(bench.write({0x1017, 0}, 50, 4), 0x06070010u);  // a u16 written as four bytes
  // Remapping a valid PDO: CiA 301 wants it invalidated and its count zeroed first.
  EXPECT_EQ(bench.write({0x1600, 1}, 0x60FF0020, 4), 0x08000022u);
  EXPECT_EQ(bench.write({0x1400, 1}, 0x80000201, 4), 0u);
  EXPECT_EQ(bench.write({0x1600, 1}, 0x60FF0020, 4), 0x08000022u);  // count still 1
  EXPECT_EQ(bench.write({0x1600, 0}, 0, 1), 0u);
  EXPECT_EQ(bench.write({0x1600, 1}, 0x60410010, 4), 0x06040041u);  // statusword is not an output
  EXPECT_EQ(bench.write({0x1600, 1}, 0x60FF0010, 4), 0x06040041u);  // wrong length
  EXPECT_EQ(bench.write({0x1600, 1}, 0x60FF0020, 4), 0u);
  EXPECT_EQ(bench.write({0x1600, 0}, 1, 1), 0u);
  EXPECT_EQ(bench.write({0x1800, 2}, 255, 1), 0x06090030u);  // asynchronous TPDOs: not emulated
  EXPECT_EQ(bench.write({0x6060, 0}, 9, 1), 0u);
  bench.client.clear();
  bench.client.read(*bench.master, {0x6061, 0}, bench.now_ns);
  bench.run(bench.now_ns + 5'000'000);
  EXPECT_EQ(bench.client.value(), 9u);
  EXPECT_EQ(bench.drive.sdo_aborts(), 10u);
}

// ---------------------------------------------------------------- master and emulators

constexpr std::int64_t kPeriodNs = 10'000'000;

MasterConfig two_drives() {
  MasterConfig config;
  for (const auto& [name, node, polarity] : {std::tuple{"left", 1, 1}, std::tuple{"right", 2, -1}}) {
    DriveConfig drive;
    drive.name = name;
    drive.node = static_cast<NodeId>(node);
    drive.units = {VelocityUnit::kRpm, 4096, 10, polarity};
    config.drives.push_back(drive);
  }
  return config;
}

// Two drives behind one bus endpoint, the master on another, and a third endpoint that
// sees every frame the master sends.
struct DriveBench {
  explicit DriveBench(MasterConfig config = two_drives(), std::vector<DriveEmulatorConfig> emulated = {}) {
    if (emulated.empty()) {
      for (const DriveConfig& drive : config.drives) emulated.push_back(DriveEmulatorConfig{drive.node, drive.units, 0.05, 20'000'000});
    }
    for (const auto& e : emulated) drives.emplace_back(e);
    master = std::make_unique<Cia402Master>(*master_bus, std::move(config));
    for (auto& drive : drives) drive.power_on(0);
    master->start(0);
  }
  // One control period: the drives hear last period's RPDOs and SYNC and answer, then
  // the master steps.
  void tick(std::vector<double> wheels = {}, bool deadline_missed = false) {
    network.set_time_ns(now_ns);
    if (drives_running) serve_drives(*rack, drives, now_ns);
    if (master_running) {
      master->step(now_ns, wheels, deadline_missed);
      DriveEvent event;
      while (master->pop_event(event)) events.push_back(event);
    }
    CanFrame frame;
    sent.clear();
    while (sniffer->receive(frame)) sent.push_back(frame);
    now_ns += kPeriodNs;
  }
  void run_for(std::int64_t duration_ns, std::vector<double> wheels = {}) {
    for (const std::int64_t end = now_ns + duration_ns; now_ns < end;) tick(wheels);
  }
  // The target velocity in the RPDO the master sent to `node` this tick, if it sent one.
  std::optional<std::int32_t> rpdo_target(NodeId node) const {
    for (const CanFrame& frame : sent) {
      if (frame.id == kRpdo1Function + node) return static_cast<std::int32_t>(frame.data[2] | frame.data[3] << 8 | frame.data[4] << 16 | frame.data[5] << 24);
    }
    return std::nullopt;
  }
  std::vector<DriveEventKind> kinds(std::uint8_t drive) const {
    std::vector<DriveEventKind> out;
    for (const DriveEvent& event : events) {
      if (event.drive == drive) out.push_back(event.kind);
    }
    return out;
  }
  std::int64_t first(DriveEventKind kind, std::uint8_t drive, std::int64_t after_ns = -1) const {
    for (const DriveEvent& event : events) {
      if (event.kind == kind && event.drive == drive && event.time_ns > after_ns) return event.time_ns;
    }
    return -1;
  }
  std::size_t count(DriveEventKind kind, std::uint8_t drive) const {
    std::size_t n = 0;
    for (const DriveEvent& event : events) n += event.kind == kind && event.drive == drive;
    return n;
  }

  VirtualCanNetwork network;
  std::unique_ptr<VirtualCanBus> master_bus = network.attach("can"), rack = network.attach("can"), sniffer = network.attach("can", 4096);
  std::vector<Cia402DriveEmulator> drives;
  std::unique_ptr<Cia402Master> master;
  std::vector<DriveEvent> events;
  std::vector<CanFrame> sent;
  std::int64_t now_ns = 0;
  bool drives_running = true, master_running = true;
};

TEST(Cia402Master, BootsConfiguresAndEnablesEveryDrive) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  ASSERT_TRUE(bench.master->all_enabled());
  EXPECT_EQ(bench.master->stop_reasons(), 0u);
  using K = DriveEventKind;
  // The first TPDO (switch on disabled) answers the SYNC after NMT start, before the
  // drive's first heartbeat in operational.
  const std::vector<K> expected = {K::kResetSent, K::kBootUp, K::kConfigured, K::kPowerState, K::kStarted,
                                   K::kPowerState, K::kPowerState, K::kPowerState, K::kEnabled};
  EXPECT_EQ(bench.kinds(0), expected);
  EXPECT_EQ(bench.kinds(1), expected);
  // Boot-up after the 20 ms boot delay; one configuration SDO per period, 28 of them;
  // NMT start; the first heartbeat in operational (every 50 ms from 0x1017's write at
  // 30 ms: 330 ms); then one period for each of 0x06, 0x07, 0x0F.
  EXPECT_EQ(bench.first(K::kBootUp, 0), 20'000'000);
  EXPECT_EQ(bench.first(K::kConfigured, 0), 300'000'000);
  EXPECT_EQ(bench.first(K::kStarted, 0), 330'000'000);
  EXPECT_EQ(bench.first(K::kEnabled, 0), 360'000'000);
  for (const auto& drive : bench.drives) {
    EXPECT_EQ(drive.mode(), 9);
    EXPECT_EQ(drive.power_state(), PowerState::kOperationEnabled);
    EXPECT_EQ(drive.nmt_state(), NmtState::kOperational);
  }
  EXPECT_EQ(bench.master->drive(0).sdo().timeouts(), 0u);
}

TEST(Cia402Master, CommandsWheelSpeedsAndReadsThemBack) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  const double wheel_radps = 2 * std::numbers::pi;  // 600 rpm at the motor
  bench.tick({wheel_radps, wheel_radps});
  EXPECT_EQ(bench.rpdo_target(1), 600);
  EXPECT_EQ(bench.rpdo_target(2), -600);  // the right motor is mounted the other way
  bench.run_for(1'000'000'000, {wheel_radps, wheel_radps});
  EXPECT_EQ(bench.drives[0].target_velocity(), 600);
  for (std::size_t i = 0; i < 2; ++i) {
    const DriveFeedback& feedback = bench.master->drive(i).feedback();
    EXPECT_NEAR(feedback.wheel_radps, wheel_radps, 0.02);
    // One second at one wheel revolution per second, after a 50 ms motor lag.
    EXPECT_NEAR(feedback.wheel_rad, wheel_radps * 0.95, 0.1);
  }
}

TEST(Cia402Master, ADriveFaultStopsEveryDriveThenTheFaultIsResetAndDrivingResumes) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  const std::vector<double> wheels = {3.0, 3.0};
  bench.run_for(500'000'000, wheels);
  const std::int64_t fault_ns = bench.now_ns;
  bench.drives[1].inject_fault(0x2310);
  std::int64_t stopped_ns = -1;
  while (bench.now_ns < fault_ns + 100'000'000) {
    bench.tick(wheels);
    if (stopped_ns < 0 && bench.master->stop_reasons() != 0) {
      stopped_ns = bench.now_ns - kPeriodNs;
      // The period that sees the fault sends zero to every drive.
      EXPECT_EQ(bench.rpdo_target(1), 0);
      EXPECT_EQ(bench.rpdo_target(2), 0);
    }
  }
  // The fault is in the TPDO answering the next SYNC, which the master reads in the
  // period it arrives: that period's RPDOs are already zero.
  EXPECT_EQ(stopped_ns, fault_ns);
  bench.run_for(1'000'000'000, wheels);
  using K = DriveEventKind;
  EXPECT_EQ(bench.first(K::kSafetyStop, kWholeBus), stopped_ns);
  EXPECT_EQ(bench.first(K::kEmergency, 1), fault_ns);
  EXPECT_EQ(bench.first(K::kFault, 1), stopped_ns);
  EXPECT_EQ(bench.count(K::kFaultReset, 1), 1u);
  EXPECT_GT(bench.first(K::kSafetyStopCleared, kWholeBus, stopped_ns), stopped_ns);
  EXPECT_TRUE(bench.master->all_enabled());
  EXPECT_EQ(bench.drives[1].error_code(), 0);
  EXPECT_NE(bench.rpdo_target(1).value_or(0), 0);
}

TEST(Cia402Master, AFaultOnlyANodeResetClearsIsResetThatWay) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  bench.drives[0].inject_fault(0x5530, true);
  bench.run_for(4'000'000'000);
  using K = DriveEventKind;
  EXPECT_EQ(bench.count(K::kFaultReset, 0), 3u);
  EXPECT_EQ(bench.count(K::kNodeReset, 0), 1u);
  EXPECT_EQ(bench.count(K::kBootUp, 0), 2u);
  EXPECT_TRUE(bench.master->all_enabled());
}

TEST(Cia402Master, ALostHeartbeatStopsEveryDriveWithinOnePeriodOfItsTimeout) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  bench.drives[0].set_heartbeat_silent(true);
  const std::int64_t silent_ns = bench.now_ns;
  std::int64_t stopped_ns = -1;
  while (bench.now_ns < silent_ns + 400'000'000) {
    bench.tick({2.0, 2.0});
    if (stopped_ns < 0 && bench.master->stop_reasons() != 0) {
      stopped_ns = bench.now_ns - kPeriodNs;
      EXPECT_EQ(bench.rpdo_target(1), 0);
      EXPECT_EQ(bench.rpdo_target(2), 0);
    }
  }
  using K = DriveEventKind;
  const std::int64_t lost_ns = bench.first(K::kHeartbeatLost, 0);
  EXPECT_EQ(lost_ns, stopped_ns);
  // The last heartbeat came at most one 50 ms period before silence; lost once 150 ms
  // have passed since it, on the first tick after.
  EXPECT_GT(lost_ns - silent_ns, 100'000'000);
  EXPECT_LE(lost_ns - silent_ns, 160'000'000);
  bench.drives[0].set_heartbeat_silent(false);
  bench.run_for(1'000'000'000, {2.0, 2.0});
  EXPECT_GT(bench.first(K::kHeartbeatBack, 0), lost_ns);
  EXPECT_TRUE(bench.master->all_enabled());
  EXPECT_NE(bench.rpdo_target(1).value_or(0), 0);
}

TEST(Cia402Master, ADriveThatStopsSendingTpdosIsZeroedAndReconfigured) {
  DriveBench bench;
  bench.run_for(1'000'000'000, {2.0, 2.0});
  const std::int64_t silent_ns = bench.now_ns;
  bench.drives[0].set_tpdo_silent(true);
  std::int64_t stopped_ns = -1;
  while (bench.now_ns < silent_ns + 300'000'000) {
    bench.tick({2.0, 2.0});
    if (stopped_ns < 0 && bench.master->stop_reasons() != 0) {
      stopped_ns = bench.now_ns - kPeriodNs;
      EXPECT_EQ(bench.rpdo_target(1), 0);  // the silent drive too, before its remapping
      EXPECT_EQ(bench.rpdo_target(2), 0);
    }
  }
  using K = DriveEventKind;
  // The last TPDO came the period before the silence; stale once more than 150 ms have
  // passed since it.
  EXPECT_EQ(bench.first(K::kFeedbackStale, 0), stopped_ns);
  EXPECT_EQ(stopped_ns - silent_ns, 150'000'000);
  bench.drives[0].set_tpdo_silent(false);
  bench.run_for(1'000'000'000, {2.0, 2.0});
  EXPECT_EQ(bench.count(K::kFeedbackStale, 0), 1u);
  EXPECT_EQ(bench.count(K::kConfigured, 0), 2u);
  EXPECT_TRUE(bench.master->all_enabled());
  // Silent for good: the boot and the reconfigurations share boot_attempts (3), so the
  // third stale feedback gives up.
  bench.drives[1].set_tpdo_silent(true);
  bench.run_for(5'000'000'000, {2.0, 2.0});
  EXPECT_EQ(bench.count(K::kFeedbackStale, 1), 3u);
  EXPECT_EQ(bench.master->drive(1).phase(), LinkPhase::kFailed);
}

TEST(Cia402Master, ADriveThatWillNotEnableFailsAfterItsAttemptsAndTheOthersStayAtZero) {
  DriveBench bench;
  bench.drives[1].set_refuse_enable(true);
  bench.run_for(3'000'000'000, {2.0, 2.0});
  using K = DriveEventKind;
  EXPECT_EQ(bench.count(K::kEnableRefused, 1), 3u);
  EXPECT_EQ(bench.count(K::kFailed, 1), 1u);
  EXPECT_EQ(bench.master->drive(1).phase(), LinkPhase::kFailed);
  EXPECT_TRUE(bench.master->drive(0).enabled());
  EXPECT_EQ(bench.master->stop_reasons(), safety_reason::kDriveNotEnabled);
  EXPECT_EQ(bench.rpdo_target(1), 0);
  EXPECT_EQ(bench.drives[0].velocity(), 0.0);
}

TEST(Cia402Master, AnAbsentDriveTimesOutItsBootEveryAttemptThenFails) {
  MasterConfig config = two_drives();
  std::vector<DriveEmulatorConfig> only_left = {DriveEmulatorConfig{1, config.drives[0].units, 0.05, 20'000'000}};
  DriveBench bench(config, only_left);
  bench.run_for(7'000'000'000);
  using K = DriveEventKind;
  EXPECT_EQ(bench.kinds(1), (std::vector<K>{K::kResetSent, K::kBootTimeout, K::kResetSent, K::kBootTimeout,
                                            K::kResetSent, K::kBootTimeout, K::kFailed}));
  EXPECT_EQ(bench.first(K::kFailed, 1), 6'000'000'000);
  EXPECT_TRUE(bench.master->drive(0).enabled());
}

TEST(Cia402Master, ARefusedConfigurationNamesTheObjectAndTheAbortCode) {
  MasterConfig config = two_drives();
  std::vector<DriveEmulatorConfig> emulated;
  for (const auto& drive : config.drives) emulated.push_back(DriveEmulatorConfig{drive.node, drive.units, 0.05, 20'000'000, false});
  DriveBench bench(config, emulated);
  bench.run_for(1'000'000'000);
  using K = DriveEventKind;
  ASSERT_EQ(bench.count(K::kSdoAborted, 0), 1u);
  for (const DriveEvent& event : bench.events) {
    if (event.kind == K::kSdoAborted && event.drive == 0) {
      EXPECT_EQ(describe(event), "sdo aborted 0x6060:00: 0x06090030 invalid value for parameter");
    }
  }
  EXPECT_EQ(bench.master->drive(0).phase(), LinkPhase::kFailed);
}

TEST(Cia402Master, AMissedDeadlineZeroesThatPeriodOnly) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  bench.tick({2.0, 2.0});
  EXPECT_EQ(bench.rpdo_target(1), 191);
  bench.tick({2.0, 2.0}, true);
  EXPECT_EQ(bench.rpdo_target(1), 0);
  EXPECT_EQ(bench.master->stop_reasons(), safety_reason::kDeadlineMiss);
  bench.tick({2.0, 2.0});
  EXPECT_EQ(bench.rpdo_target(1), 191);
  using K = DriveEventKind;
  EXPECT_EQ(bench.count(K::kDeadlineMiss, kWholeBus), 1u);
  EXPECT_EQ(bench.count(K::kSafetyStopCleared, kWholeBus), 1u);
}

TEST(Cia402Master, BusOffStopsEverythingAndTheDrivesComeBackAfterIt) {
  MasterConfig config = two_drives();
  config.bus_off_restarts = 0;  // the bus comes back by itself here
  DriveBench bench(config);
  bench.run_for(1'000'000'000);
  bench.network.set_state("can", CanBusState::kBusOff);
  bench.tick({2.0, 2.0});
  EXPECT_EQ(bench.master->stop_reasons() & safety_reason::kBusOff, safety_reason::kBusOff);
  bench.run_for(500'000'000, {2.0, 2.0});
  bench.network.set_state("can", CanBusState::kErrorActive);
  bench.run_for(1'500'000'000, {2.0, 2.0});
  using K = DriveEventKind;
  EXPECT_EQ(bench.count(K::kBusOff, kWholeBus), 1u);
  EXPECT_EQ(bench.count(K::kBusRecovered, kWholeBus), 1u);
  EXPECT_EQ(bench.count(K::kHeartbeatLost, 0), 1u);
  EXPECT_TRUE(bench.master->all_enabled());
  EXPECT_EQ(bench.rpdo_target(1), 191);
}

TEST(Cia402Master, ABusThatStaysOffIsAskedToRestartWithBackOffThenLeftAlone) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  const std::int64_t off_ns = bench.now_ns;
  // A persistent fault: the bus falls off again after every restart.
  for (int i = 0; i < 500; ++i) {
    bench.network.set_state("can", CanBusState::kBusOff);
    bench.tick({2.0, 2.0});
  }
  using K = DriveEventKind;
  std::vector<std::int64_t> asked;
  for (const DriveEvent& event : bench.events) {
    if (event.kind == K::kBusRestart) asked.push_back(event.time_ns - off_ns);
  }
  // 100 ms, then 200, 400, 800 and 1600 ms more: five tries, none after.
  EXPECT_EQ(asked, (std::vector<std::int64_t>{100'000'000, 300'000'000, 700'000'000, 1'500'000'000, 3'100'000'000}));
  EXPECT_EQ(bench.master->stop_reasons() & safety_reason::kBusOff, safety_reason::kBusOff);
}

TEST(Cia402Master, ATransientBusOffIsRestartedAndDrivingResumes) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  const std::int64_t off_ns = bench.now_ns;
  bench.network.set_state("can", CanBusState::kBusOff);
  bench.run_for(1'000'000'000, {2.0, 2.0});
  using K = DriveEventKind;
  EXPECT_EQ(bench.first(K::kBusRestart, kWholeBus) - off_ns, 100'000'000);
  EXPECT_EQ(bench.first(K::kBusRecovered, kWholeBus) - off_ns, 110'000'000);  // seen the period after
  EXPECT_TRUE(bench.master->all_enabled());
  EXPECT_EQ(bench.rpdo_target(1), 191);
}

TEST(Cia402Master, WhenTalusStopsTheDrivesStopThemselves) {
  DriveBench bench;
  bench.run_for(1'000'000'000);
  bench.run_for(500'000'000, {3.0, 3.0});
  ASSERT_GT(bench.drives[0].velocity(), 250.0);
  bench.master_running = false;  // the process died with a setpoint out
  bench.run_for(1'000'000'000);
  for (const auto& drive : bench.drives) {
    EXPECT_EQ(drive.consumer_timeouts(), 1u);
    EXPECT_EQ(drive.power_state(), PowerState::kSwitchOnDisabled);  // quick stop, then disabled
    EXPECT_LT(std::abs(drive.velocity()), 0.5);
  }
}

TEST(Cia402Master, ProducesItsHeartbeatAndSync) {
  DriveBench bench;
  std::size_t heartbeats = 0, syncs = 0;
  for (int i = 0; i < 100; ++i) {
    bench.tick();
    for (const CanFrame& frame : bench.sent) {
      heartbeats += frame.id == 0x77F;
      syncs += frame.id == 0x080;
    }
  }
  EXPECT_EQ(heartbeats, 10u);  // every 100 ms over one second
  EXPECT_EQ(syncs, 100u);
}

}  // namespace
}  // namespace talus::drivers
