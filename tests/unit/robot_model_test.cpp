// Robot models from URDF: the four shipped robots and the real descriptions in
// ../shared/data/urdf give the footprint, clearance, contacts and sensor mounts their
// geometry says; every mistake names file, line and the link, joint or key.
#include "platform/robot/robot_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

#include "drivers_test_support.hpp"
#include "platform/config/config_reader.hpp"
#include "platform/robot/mesh_bounds.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {
namespace {

// The files' rotations are written to 7 or 8 digits (1.5707963 for pi/2): geometry
// agrees to the micrometre.
constexpr double kMicrometre = 1e-6;

std::string text_of(const std::string& path) { return read_config_text(path); }

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigException& e) {
    return e.what();
  }
  return "(no error)";
}

std::size_t count_contacts(const RobotModel& m, ContactPoint::Kind kind) {
  std::size_t n = 0;
  for (const ContactPoint& c : m.contacts) n += c.kind == kind ? 1 : 0;
  return n;
}

TEST(ShippedRobots, HuskyStandsOnFourWheelsWithItsLidarOnTheMast) {
  const RobotConfig husky = load_robot_config("husky");
  EXPECT_TRUE(husky.model.footprint_from_urdf);
  EXPECT_NEAR(husky.length_m, 0.99, kMicrometre);
  EXPECT_NEAR(husky.width_m, 0.67, kMicrometre);
  EXPECT_NEAR(husky.ground_clearance_m, 0.13, kMicrometre);
  EXPECT_NEAR(husky.height_m, 0.26, kMicrometre);
  EXPECT_NEAR(husky.wheel_radius_m, 0.165, kMicrometre);
  EXPECT_NEAR(husky.track_width_m, 0.555, kMicrometre);
  EXPECT_EQ(count_contacts(husky.model, ContactPoint::Kind::kWheel), 4u);
  for (const ContactPoint& c : husky.model.contacts) EXPECT_NEAR(c.base_m.z, 0.0, kMicrometre);
  ASSERT_EQ(husky.lidars.size(), 1u);
  EXPECT_EQ(husky.lidars[0].model.name, "vlp16");
  EXPECT_EQ(husky.lidars[0].min_intensity, 5);  // the simulator's dust echoes are dimmer
  const drivers::Pose3 mount = husky.lidars[0].base_from_sensor.to_pose();
  EXPECT_NEAR(mount.z_m, 0.55, kMicrometre);
  EXPECT_NEAR(mount.x_m, 0.0, kMicrometre);
  EXPECT_EQ(husky.model.sensor("velodyne")->joints, (std::vector<std::string>{"sensor_mast_joint", "velodyne_joint"}));
}

TEST(ShippedRobots, TelemaxCarriesTwoLidarsOneTiltedDown) {
  const RobotConfig telemax = load_robot_config("telemax");
  ASSERT_EQ(telemax.lidars.size(), 2u);
  const drivers::Pose3 top = telemax.lidars[0].base_from_sensor.to_pose();
  const drivers::Pose3 front = telemax.lidars[1].base_from_sensor.to_pose();
  EXPECT_NEAR(top.z_m, 0.80, kMicrometre);
  EXPECT_NEAR(front.x_m, 0.50, kMicrometre);
  EXPECT_NEAR(front.z_m, 0.55, kMicrometre);
  EXPECT_NEAR(front.pitch_rad, 20.0 * std::numbers::pi / 180.0, 1e-6);
  // Its forward axis points 20 degrees below the horizon.
  const drivers::Vector3 ahead = telemax.lidars[1].base_from_sensor.rotate({1, 0, 0});
  EXPECT_NEAR(ahead.z, -std::sin(20.0 * std::numbers::pi / 180.0), 1e-6);
  EXPECT_EQ(count_contacts(telemax.model, ContactPoint::Kind::kWheel), 8u);
  EXPECT_NEAR(telemax.length_m, 1.10, kMicrometre);
  EXPECT_NEAR(telemax.width_m, 0.46, kMicrometre);
  EXPECT_NEAR(telemax.ground_clearance_m, 0.12, kMicrometre);
}

TEST(ShippedRobots, XmaxxAndSpotHaveTheirPublishedGeometry) {
  const RobotConfig car = load_robot_config("xmaxx");
  EXPECT_NEAR(car.wheelbase_m, 0.51, kMicrometre);
  EXPECT_NEAR(car.track_width_m, 0.44, kMicrometre);
  EXPECT_NEAR(car.length_m, 0.78, kMicrometre);
  EXPECT_NEAR(car.width_m, 0.52, kMicrometre);
  EXPECT_NEAR(car.ground_clearance_m, 0.10, kMicrometre);
  const RobotConfig spot = load_robot_config("spot");
  EXPECT_EQ(count_contacts(spot.model, ContactPoint::Kind::kFoot), 4u);
  EXPECT_EQ(spot.model.base_link, "body");
  EXPECT_NEAR(spot.length_m, 1.10, kMicrometre);
  EXPECT_NEAR(spot.width_m, 0.50, kMicrometre);
  EXPECT_NEAR(spot.ground_clearance_m, 0.35, kMicrometre);
  EXPECT_NEAR(spot.track_width_m, 0.40, kMicrometre);
  EXPECT_NEAR(spot.lidars[0].base_from_sensor.to_pose().z_m, 0.70, kMicrometre);
}

TEST(RealUrdf, HuskyFootprintAndClearanceComeFromItsCollisionBoxAndWheels) {
  TALUS_REQUIRE_DATA_FILE(path, "urdf/husky.urdf");
  const RobotModel m = read_robot_model(text_of(path), path, {std::nullopt, {{"imu_link", {}}}, std::nullopt});
  EXPECT_EQ(m.name, "husky_robot");
  EXPECT_EQ(m.base_link, "base_link");
  EXPECT_TRUE(m.footprint_from_urdf);
  // Wheels of r = 0.17775 m on axles 0.03282 m above base_link: their bottoms 0.14493 m
  // under it, exactly the file's base_footprint offset.
  EXPECT_NEAR(m.base_link_height_m, 0.14493, kMicrometre);
  EXPECT_EQ(count_contacts(m, ContactPoint::Kind::kWheel), 4u);
  // Collision box 1.0074 x 0.5709 x 0.2675 centred 0.12498 m above base_link; wheels
  // 0.1143 m wide at y = ±0.2854 stick out sideways.
  EXPECT_NEAR(m.length_m(), 1.0074, kMicrometre);
  EXPECT_NEAR(m.width_m(), 2 * (0.2854 + 0.1143 / 2), kMicrometre);
  EXPECT_NEAR(m.ground_clearance_m(), 0.14493 + 0.12498 - 0.2675 / 2, kMicrometre);
  EXPECT_NEAR(m.chassis.max_m.z, 0.14493 + 0.12498 + 0.2675 / 2, kMicrometre);
  // The IMU: 0.19 m ahead, 0.149 m above base_link, through imu_joint.
  const SensorMount* imu = m.sensor("imu_link");
  ASSERT_NE(imu, nullptr);
  EXPECT_EQ(imu->joints, std::vector<std::string>{"imu_joint"});
  EXPECT_NEAR(imu->base_from_sensor.to_pose().x_m, 0.19, kMicrometre);
  EXPECT_NEAR(imu->base_from_sensor.to_pose().z_m, 0.14493 + 0.149, kMicrometre);
}

TEST(RealUrdf, SpotHasItsBodyBoxAndFourFeet) {
  TALUS_REQUIRE_DATA_FILE(path, "urdf/spot.urdf");
  const RobotModel m = read_robot_model(text_of(path), path, {});
  EXPECT_EQ(m.base_link, "base");  // there is no base_link: the root
  EXPECT_EQ(count_contacts(m, ContactPoint::Kind::kFoot), 4u);
  // Straight legs at zero joint positions: hip 0, knee 0.32 m and foot 0.335 m lower.
  EXPECT_NEAR(m.base_link_height_m, 0.32 + 0.335 + 0.035, kMicrometre);
  ASSERT_EQ(m.shapes.size(), 1u);
  EXPECT_EQ(m.shapes[0].kind, BodyShape::Kind::kBox);
  EXPECT_TRUE(m.shapes[0].on_chassis);
  EXPECT_NEAR(m.shapes[0].size_m.x, 0.7, kMicrometre);
  EXPECT_NEAR(m.shapes[0].size_m.y, 0.3, kMicrometre);
  EXPECT_NEAR(m.ground_clearance_m(), m.base_link_height_m - 0.1, kMicrometre);
  // The footprint: the body, widened by the feet (0.1658 + 0.035 m to each side) and
  // lengthened by the front feet (0.32285 + 0.035 m ahead).
  EXPECT_NEAR(m.width_m(), 2 * (0.055 + 0.1108 + 0.035), kMicrometre);
  EXPECT_NEAR(m.chassis.max_m.x, 0.29785 + 0.025 + 0.035, kMicrometre);
  for (const ContactPoint& c : m.contacts) {
    // Hips at x = ±0.29785, knees 0.025 m further forward.
    EXPECT_NEAR(c.base_m.x, (c.base_m.x > 0 ? 0.29785 : -0.29785) + 0.025, kMicrometre) << c.link;
    EXPECT_NEAR(std::abs(c.base_m.y), 0.055 + 0.1108, kMicrometre) << c.link;
    EXPECT_NEAR(c.radius_m, 0.035, 1e-12);
  }
}

TEST(RealUrdf, RacecarHasNoChassisCollisionSoTheFootprintComesFromTheYaml) {
  TALUS_REQUIRE_DATA_FILE(path, "urdf/racecar.urdf");
  const std::string text = text_of(path);
  EXPECT_EQ(error_of([&] { read_robot_model(text, path, {}); }).find(path + ":"), 0u);
  EXPECT_NE(error_of([&] { read_robot_model(text, path, {}); })
                .find("link base_link: no collision geometry on the chassis (base_link): give the body box in the "
                      "robot's YAML"),
            std::string::npos);
  RobotModelOptions options;
  options.fallback = FallbackFootprint{0.5, 0.3, 0.15, 0.04, {"racecar.yaml", 7}};
  options.sensor_frames = {{"laser", {}}};
  const RobotModel m = read_robot_model(text, path, options);
  EXPECT_FALSE(m.footprint_from_urdf);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_EQ(m.notes[0], "no collision geometry on the chassis (base_link): the footprint comes from racecar.yaml:7");
  EXPECT_NEAR(m.ground_clearance_m(), 0.04, 1e-12);
  EXPECT_EQ(count_contacts(m, ContactPoint::Kind::kWheel), 4u);
  // Wheels of radius 0.05 m on axles 0.05 m above base_link: it is on the ground.
  EXPECT_NEAR(m.base_link_height_m, 0.0, kMicrometre);
  double x_min = 1, x_max = -1;
  for (const ContactPoint& c : m.contacts) {
    x_min = std::min(x_min, c.base_m.x);
    x_max = std::max(x_max, c.base_m.x);
  }
  EXPECT_NEAR(x_max - x_min, 0.325, 1e-6);  // the wheelbase
  EXPECT_EQ(m.sensor("laser")->joints, (std::vector<std::string>{"base_link_joint", "hokuyo_joint"}));
  EXPECT_NEAR(m.sensor("laser")->base_from_sensor.to_pose().z_m, 0.05 + 0.075, kMicrometre);
}

TEST(RealUrdf, HuskyAsPublishedStopsNamingFileLineJointAndAttribute) {
  TALUS_REQUIRE_DATA_FILE(path, "urdf/husky_as_published.urdf");
  EXPECT_EQ(error_of([&] { read_robot_model(text_of(path), path, {}); }),
            path + ":97: joint imu_joint: origin xyz: '$(optenv HUSKY_IMU_XYZ 0.19 0 0.149)' is not 3 numbers (an "
                   "unexpanded xacro substitution: run xacro on the file first)");
}

constexpr const char* kTwoLinks = R"(<?xml version="1.0"?>
<robot name="t">
  <link name="base_link">
    <collision><geometry><box size="1 0.5 0.2"/></geometry></collision>
  </link>
  <link name="wheel">
    <collision><origin rpy="1.5707963 0 0"/><geometry><cylinder radius="0.1" length="0.05"/></geometry></collision>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="base_link"/><child link="wheel"/><origin xyz="0 0.3 -0.1"/><axis xyz="0 1 0"/>
  </joint>
  <link name="pan"/>
  <joint name="pan_joint" type="revolute">
    <parent link="base_link"/><child link="pan"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="camera"/>
  <joint name="camera_joint" type="fixed"><parent link="pan"/><child link="camera"/></joint>
  <link name="bumper">
    <collision><geometry><mesh filename="bumper.stl" scale="2 1 1"/></geometry></collision>
  </link>
  <joint name="bumper_joint" type="fixed"><parent link="base_link"/><child link="bumper"/><origin xyz="0.6 0 0"/></joint>
</robot>
)";

// A binary STL of one triangle.
void write_triangle_stl(const std::string& path, const float (&v)[9]) {
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const std::uint32_t count = 1;
  out.write(reinterpret_cast<const char*>(&count), 4);
  const float normal[3] = {0, 0, 1};
  out.write(reinterpret_cast<const char*>(normal), 12);
  out.write(reinterpret_cast<const char*>(v), 36);
  const std::uint16_t attribute = 0;
  out.write(reinterpret_cast<const char*>(&attribute), 2);
}

class UrdfMistakes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("talus-urdf-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    file_ = (dir_ / "t.urdf").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string file_;
};

TEST_F(UrdfMistakes, MeshesAreReducedToTheirBoundingBoxes) {
  write_triangle_stl((dir_ / "bumper.stl").string(), {0, -0.2f, 0, 0.1f, 0.2f, 0, 0.05f, 0, 0.1f});
  std::string error;
  const auto bounds = stl_bounds((dir_ / "bumper.stl").string(), error);
  ASSERT_TRUE(bounds) << error;
  EXPECT_FLOAT_EQ(static_cast<float>(bounds->max_m.y), 0.2f);
  const RobotModel m = read_robot_model(kTwoLinks, file_, {});
  const BodyShape* bumper = nullptr;
  for (const BodyShape& s : m.shapes) bumper = s.link == "bumper" ? &s : bumper;
  ASSERT_NE(bumper, nullptr);
  EXPECT_EQ(bumper->kind, BodyShape::Kind::kMesh);
  // x doubled by the scale: 0.6 + [0, 0.2]; y [-0.2, 0.2]; z 0.2 above the ground + [0, 0.1].
  EXPECT_NEAR(bumper->bounds.min_m.x, 0.6, 1e-6);
  EXPECT_NEAR(bumper->bounds.max_m.x, 0.8, 1e-6);
  EXPECT_NEAR(bumper->bounds.max_m.y, 0.2, 1e-6);
  EXPECT_NEAR(bumper->bounds.min_m.z, 0.2, 1e-6);
  EXPECT_NEAR(bumper->bounds.max_m.z, 0.3, 1e-6);
  EXPECT_FALSE(bumper->on_chassis);
  // A vertex that is not a number is refused, not turned into infinite bounds.
  write_triangle_stl((dir_ / "nan.stl").string(), {0, 0, 0, 1, 0, 0, 0, NAN, 0});
  EXPECT_FALSE(stl_bounds((dir_ / "nan.stl").string(), error));
  EXPECT_EQ(error, "a vertex is not a finite number");
}

TEST_F(UrdfMistakes, EachNamesWhereItIs) {
  EXPECT_EQ(error_of([&] { read_robot_model(kTwoLinks, file_, {}); }),
            file_ + ":18: link bumper: collision mesh: '" + (dir_ / "bumper.stl").string() + "': cannot open");
  write_triangle_stl((dir_ / "bumper.stl").string(), {0, 0, 0, 1, 0, 0, 0, 1, 0});
  RobotModelOptions options;
  options.sensor_frames = {{"camera", {"robot.yaml", 9}}};
  EXPECT_EQ(error_of([&] { read_robot_model(kTwoLinks, file_, options); }),
            file_ + ":13: joint pan_joint: type: moves, and carries the sensor frame 'camera': a sensor needs a fixed mount");
  options.sensor_frames = {{"lidar", {"robot.yaml", 9}}};
  EXPECT_EQ(error_of([&] { read_robot_model(kTwoLinks, file_, options); }),
            "robot.yaml:9: frame: no link 'lidar' in " + file_);
  options = {};
  options.base_link = NamedLink{"chassis", {"robot.yaml", 4}};
  EXPECT_EQ(error_of([&] { read_robot_model(kTwoLinks, file_, options); }),
            "robot.yaml:4: base_link: no link 'chassis' in " + file_ + " (its root is 'base_link')");
  std::string bad = kTwoLinks;
  bad.replace(bad.find("radius=\"0.1\""), 12, "radius=\"r\"");
  EXPECT_EQ(error_of([&] { read_robot_model(bad, file_, {}); }), file_ + ":7: link wheel: cylinder radius: 'r' is not a number");
  EXPECT_EQ(error_of([&] { read_robot_model("<robot name=\"t\"><link name=\"a\"></robot>", file_, {}); }).rfind(file_ + ":1: xml: ", 0), 0u);
  EXPECT_EQ(error_of([&] { read_robot_model("<robot name=\"t\"><link name=\"a\"/></robot>", file_, {}); }),
            file_ + ":1: robot t: no wheel or foot contacts: a wheel is a cylinder on a continuous or revolute joint, a "
                    "foot a sphere on a moving link");
}

// The robot's YAML: lidar models and frames, with file:line:key errors.
std::string husky_yaml_with(const std::string& lidars) {
  std::string text = text_of(std::string(TALUS_SOURCE_DIR) + "/config/robots/husky.yaml");
  const std::size_t at = text.find("  - {frame: velodyne, model: vlp16");
  text.replace(at, text.find('\n', at) + 1 - at, lidars);
  return text;
}

RobotConfig parse_husky(const std::string& yaml) {
  const std::string urdf = std::string(TALUS_SOURCE_DIR) + "/config/robots/husky.urdf";
  return parse_robot_config(yaml, "husky.yaml", text_of(urdf), urdf);
}

TEST(RobotYaml, AnNbeamLidarTakesItsBeamsAndFieldOfView) {
  const RobotConfig c = parse_husky(husky_yaml_with("  - {frame: velodyne, model: nbeam, beams: 64, lowest_deg: -30, highest_deg: 10}\n"));
  EXPECT_EQ(c.lidars[0].model.name, "nbeam");
  EXPECT_EQ(c.lidars[0].model.lasers, 64u);
  EXPECT_EQ(c.lidars[0].model.banks, 2u);
  EXPECT_DOUBLE_EQ(c.lidars[0].model.elevation_deg[0], -30.0);
  EXPECT_DOUBLE_EQ(c.lidars[0].model.elevation_deg[63], 10.0);
  EXPECT_EQ(c.lidars[0].min_intensity, 0);  // every echo kept unless the YAML says
}

TEST(RobotYaml, LidarMistakesNameFileLineAndKey) {
  const auto error = [](const std::string& lidars) { return error_of([&] { parse_husky(husky_yaml_with(lidars)); }); };
  // The lidars list starts on line 9.
  EXPECT_EQ(error("  - {frame: velodyne, model: vls16}\n"),
            "husky.yaml:9: lidars[0].model: unknown lidar model 'vls16' (known: vlp16, hdl32e, nbeam)");
  EXPECT_EQ(error("  - {frame: velodyne, model: nbeam, beams: 100, lowest_deg: -25, highest_deg: 15}\n"),
            "husky.yaml:9: lidars[0].beams: 100 beams: an N-beam lidar has 16, 32, 64, 96 or 128");
  EXPECT_EQ(error("  - {frame: velodyne, model: nbeam, beams: 128, lowest_deg: 5, highest_deg: -5}\n"),
            "husky.yaml:9: lidars[0].highest_deg: must be above lowest_deg (5.000000)");
  EXPECT_EQ(error("  - {frame: velodyne, model: vlp16, beams: 16}\n"),
            "husky.yaml:9: lidars[0].beams: only an nbeam lidar takes this key");
  EXPECT_EQ(error("  - {frame: velodyne, model: vlp16}\n  - {frame: velodyne, model: vlp16}\n"),
            "husky.yaml:10: lidars[1].frame: 'velodyne' carries another lidar already");
  EXPECT_EQ(error("  - {frame: velodyne, model: vlp16, min_intensity: 256}\n"),
            "husky.yaml:9: lidars[0].min_intensity: value 256 is outside [0, 255]");
  EXPECT_EQ(error("  - {frame: lidar, model: vlp16}\n"), "husky.yaml:9: frame: no link 'lidar' in " +
                                                            std::string(TALUS_SOURCE_DIR) + "/config/robots/husky.urdf");
}

TEST(ShippedRobots, HuskyMastersTwoCia402DrivesOneMountedReversed) {
  const RobotConfig c = load_robot_config("husky");
  ASSERT_TRUE(c.can);
  EXPECT_EQ(c.can->bus, "virtual:husky");
  ASSERT_EQ(c.can->master.drives.size(), 2u);
  const auto& right = c.can->master.drives[1];
  EXPECT_EQ(right.name, "right");
  EXPECT_EQ(right.node, 2);
  EXPECT_EQ(c.can->roles[1], DriveRole::kRight);
  EXPECT_EQ(right.mode, drivers::cia402::OperationMode::kCyclicSyncVelocity);
  EXPECT_EQ(right.units.velocity_unit, drivers::cia402::VelocityUnit::kRpm);
  EXPECT_DOUBLE_EQ(right.units.gear_ratio, 50.0);
  EXPECT_EQ(right.units.polarity, -1);
  EXPECT_EQ(right.heartbeat_timeout_ms, 150);  // defaults where the YAML is silent
  EXPECT_EQ(right.on_master_lost, drivers::cia402::AbortConnectionOption::kQuickStop);
  EXPECT_EQ(c.can->master.boot_attempts, 3u);
  EXPECT_EQ(load_robot_config("xmaxx").can->roles, std::vector<DriveRole>{DriveRole::kTraction});
  EXPECT_FALSE(load_robot_config("spot").can);
}

// The Husky's YAML with its `can:` section (line 19 on) replaced.
std::string husky_yaml_with_can(const std::string& can) {
  std::string text = text_of(std::string(TALUS_SOURCE_DIR) + "/config/robots/husky.yaml");
  return text.substr(0, text.find("\ncan:") + 1) + can;
}

TEST(RobotYaml, CanMistakesNameFileLineAndKey) {
  const auto error = [](const std::string& can) { return error_of([&] { parse_husky(husky_yaml_with_can(can)); }); };
  const std::string left = "    - {name: left, node_id: 1, wheel: left, counts_per_rev: 4096, gear_ratio: 50}\n";
  const std::string right = "    - {name: right, node_id: 2, wheel: right, counts_per_rev: 4096, gear_ratio: 50}\n";
  EXPECT_EQ(error("can:\n  bus: can0\n  drives:\n" + left + right),
            "husky.yaml:20: can.bus: bus 'can0': expected socketcan:IF, slcan:PATH, slcan-tcp:HOST:PORT or virtual:NAME "
            "(e.g. socketcan:can0, slcan:/dev/ttyACM0, slcan-tcp:127.0.0.1:5000, virtual:sim)");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  drives:\n" + left + left),
            "husky.yaml:23: can.drives[1].node_id: 1 is 'left''s already");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  drives:\n" + left),
            "husky.yaml:22: can.drives: a skid_steer robot needs a left and a right drive");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  drives:\n" + left +
                  "    - {name: r, node_id: 2, wheel: traction, counts_per_rev: 1, gear_ratio: 1}\n"),
            "husky.yaml:23: can.drives[1].wheel: a skid_steer robot's drives are left or right");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  drives:\n" + left +
                  "    - {name: r, node_id: 2, wheel: right, counts_per_rev: 1, gear_ratio: 1, velocity_unit: rps}\n"),
            "husky.yaml:23: can.drives[1].velocity_unit: 'rps' is not one of rpm, 0.1rpm, counts_per_s");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  drives:\n" + left +
                  "    - {name: r, node_id: 2, wheel: right, counts_per_rev: 1, gear_ratio: 1, heartbeat_timeout_ms: 40}\n"),
            "husky.yaml:23: can.drives[1].heartbeat_timeout_ms: must exceed heartbeat_period_ms (50)");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  master_node_id: 2\n  drives:\n" + left + right),
            "husky.yaml:24: can.drives[1].node_id: is the master's own node id");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  sdo_timeout_ms: 0\n  drives:\n" + left + right),
            "husky.yaml:21: can.sdo_timeout_ms: value 0 is outside [1, 10000]");
  EXPECT_EQ(error("can:\n  bus: virtual:x\n  drive: []\n"),
            "husky.yaml:21: can.drive: unknown key (expected one of: bus, master_node_id, heartbeat_period_ms, "
            "boot_timeout_ms, boot_attempts, sdo_timeout_ms, sdo_retries, enable_timeout_ms, enable_attempts, "
            "fault_resets, node_resets, drives)");
}

TEST(RobotYaml, ALeggedRobotHasNoCanDrives) {
  std::string text = text_of(std::string(TALUS_SOURCE_DIR) + "/config/robots/spot.yaml");
  text += "can:\n  bus: virtual:spot\n  drives: []\n";
  const std::string urdf = std::string(TALUS_SOURCE_DIR) + "/config/robots/spot.urdf";
  // spot.yaml has 16 lines: `can:` is line 17, and its map, which the error names, 18.
  EXPECT_EQ(error_of([&] { parse_robot_config(text, "spot.yaml", text_of(urdf), urdf); }),
            "spot.yaml:18: can: a legged robot takes its body velocity from Talus over UDP, not from CAN drives");
}

}  // namespace
}  // namespace talus::platform
