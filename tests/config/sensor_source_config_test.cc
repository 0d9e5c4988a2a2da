#include "config/sensor_source_config.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/backend_setup.h"
#include "config/task_config.h"
#include "core/error.h"
#include "io/sensor_file.h"
#include "render/factory.h"
#include "world/visibility.h"

namespace evoball::config {
namespace {

// The sections a bullet backend with live sensors needs (world and tables at their defaults).
std::string LiveConfig(const std::string& extra_sensors = "", const std::string& camera = "") {
  return "backend: bullet\n"
         "sensors:\n"
         "  source: live\n" +
         extra_sensors + camera;
}

void ExpectErrorAt(const std::string& yaml, int line, const std::string& key) {
  ConfigReader root = ConfigReader::FromString(yaml, "bad.yaml");
  try {
    app::ReadBackendSetup(root);
    FAIL() << "no error for\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml") << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
  }
}

TEST(SensorSourceConfigTest, DefaultsAreTheTablesAndTheShippedTrainedSensors) {
  ConfigReader root = ConfigReader::FromString("sensors: {}\n", "s.yaml");
  ConfigReader s = root.Child("sensors");
  const SensorSourceConfig c = ReadSensorSourceConfig(s);
  EXPECT_EQ(c.source, "tables");
  EXPECT_FALSE(c.live());
  EXPECT_EQ(c.ball_detector, "ball_detector");
  EXPECT_EQ(c.goal_detector, "goal_detector");
  EXPECT_EQ(c.ball_position, "ball_position");
  EXPECT_EQ(c.appearance, kDefaultAppearancePath);
  EXPECT_DOUBLE_EQ(c.light_level, 1.0);
}

TEST(SensorSourceConfigTest, ReadsEveryKey) {
  ConfigReader root = ConfigReader::FromString(
      "sensors:\n  source: live\n  ball_detector: a.yaml\n  goal_detector: ''\n"
      "  ball_position: p\n  appearance: x.yaml\n  light_level: 0.7\n",
      "s.yaml");
  ConfigReader s = root.Child("sensors");
  const SensorSourceConfig c = ReadSensorSourceConfig(s);
  EXPECT_TRUE(c.live());
  EXPECT_EQ(c.ball_detector, "a.yaml");
  EXPECT_EQ(c.goal_detector, "");
  EXPECT_EQ(c.ball_position, "p");
  EXPECT_EQ(c.appearance, "x.yaml");
  EXPECT_DOUBLE_EQ(c.light_level, 0.7);
}

TEST(SensorSourceConfigTest, BadKeysAndValuesNameFileLineAndKey) {
  ExpectErrorAt("backend: bullet\nsensors:\n  source: camera\n", 3, "source");
  ExpectErrorAt("backend: bullet\nsensors:\n  source: live\n  ball_detectr: x\n", 4,
                "ball_detectr");
  ExpectErrorAt("sensors:\n  light_level: 0\n", 2, "light_level");
  // a sensor that does not exist, of the wrong kind, an appearance that does not exist.
  ExpectErrorAt(LiveConfig("  goal_detector: no_such_sensor\n"), 4, "goal_detector");
  ExpectErrorAt(LiveConfig("  ball_detector: goal_detector\n"), 4, "ball_detector");
  ExpectErrorAt(LiveConfig("  appearance: nowhere/appearance.yaml\n"), 4, "appearance");
  // the camera section is checked with its own keys.
  ExpectErrorAt(LiveConfig("", "camera:\n  blur:\n    max_subframes: 0\n"), 6, "max_subframes");
  ExpectErrorAt(LiveConfig("", "camera:\n  irs: {}\n"), 5, "irs");
}

TEST(SensorSourceConfigTest, TheShippedTrainedSensorsLoad) {
  for (const char* name : {"ball_detector", "goal_detector", "ball_position"}) {
    const vision::Sensor s = io::LoadSensor(name);
    EXPECT_EQ(vision::SensorKindName(s.kind), name);
    EXPECT_EQ(s.pixels(), 32);
  }
}

// Runs a bullet trial with live sensors along a turning, driving path and counts how often the
// detectors agree with what the geometry says is visible.
struct Agreement {
  int steps = 0, ball_ok = 0, goal_ok = 0, ball_visible = 0, goal_visible = 0;
  int ball_hits = 0, goal_hits = 0;
  std::vector<world::VirtualReadings> readings;
};

Agreement RunLiveTrial(const std::string& yaml, std::uint64_t seed) {
  ConfigReader root = ConfigReader::FromString(yaml, "live.yaml");
  app::BackendSetup setup = app::ReadBackendSetup(root);
  EXPECT_EQ(setup.name, "bullet");
  auto backend = setup.factory();
  Agreement a;
  const std::vector<world::TrialStart> starts = {
      {{0.2, 0.35, 0.0}, {0.45, 0.38}, true},
      {{0.6, 0.2, 2.0}, {0.4, 0.5}, true},
      {{0.3, 0.55, -0.5}, {0.6, 0.3}, true},
  };
  for (std::size_t s = 0; s < starts.size(); ++s) {
    backend->Reset(starts[s], seed + s);
    for (int step = 0; step < 60; ++step) {
      // turn on the spot for a while, then drive forward a little, alternating.
      const world::MotorCommand cmd =
          (step / 10) % 2 == 0 ? world::MotorCommand{2, 5} : world::MotorCommand{5, 5};
      backend->Step(cmd);
      const world::Observation& o = backend->observation();
      if (o.termination != world::Termination::kNone) break;
      const world::CameraView view = world::ComputeView(setup.world, o.robot, &o.ball);
      const bool ball_fired = o.sensors.ball_detector > 0.5;
      const bool goal_fired = o.sensors.goal_detector > 0.5;
      ++a.steps;
      a.ball_ok += ball_fired == view.ball.visible();
      a.goal_ok += goal_fired == view.goal.visible();
      a.ball_visible += view.ball.visible();
      a.goal_visible += view.goal.visible();
      a.ball_hits += ball_fired && view.ball.visible();
      a.goal_hits += goal_fired && view.goal.visible();
      a.readings.push_back(o.sensors);
    }
  }
  return a;
}

TEST(SensorSourceConfigTest, BulletWithLiveSensorsAgreesWithGeometryMostOfTheTime) {
  std::string why;
  if (!render::RenderAvailable(&why)) GTEST_SKIP() << "no off-screen GL: " << why;
  const Agreement a = RunLiveTrial(LiveConfig(), 11);
  ASSERT_GT(a.steps, 100);
  // the path must show both objects and also neither, or the test would prove nothing.
  ASSERT_GT(a.ball_visible, 10);
  ASSERT_LT(a.ball_visible, a.steps - 10);
  ASSERT_GT(a.goal_visible, 10);
  ASSERT_LT(a.goal_visible, a.steps - 10);
  const double ball_acc = static_cast<double>(a.ball_ok) / a.steps;
  const double goal_acc = static_cast<double>(a.goal_ok) / a.steps;
  EXPECT_GT(ball_acc, 0.75) << a.ball_ok << " of " << a.steps;
  EXPECT_GT(goal_acc, 0.75) << a.goal_ok << " of " << a.steps;
  EXPECT_GT(static_cast<double>(a.ball_hits) / a.ball_visible, 0.5);
  EXPECT_GT(static_cast<double>(a.goal_hits) / a.goal_visible, 0.5);
  // the position sensor is live too: it reads something other than its "none" value.
  bool position_moved = false;
  for (const auto& r : a.readings) position_moved |= r.ball_position != a.readings[0].ball_position;
  EXPECT_TRUE(position_moved);
}

TEST(SensorSourceConfigTest, LiveTrialsAreDeterministicAndBlurMatters) {
  std::string why;
  if (!render::RenderAvailable(&why)) GTEST_SKIP() << "no off-screen GL: " << why;
  const Agreement a = RunLiveTrial(LiveConfig(), 5);
  const Agreement b = RunLiveTrial(LiveConfig(), 5);
  ASSERT_EQ(a.readings.size(), b.readings.size());
  for (std::size_t i = 0; i < a.readings.size(); ++i) {
    EXPECT_EQ(a.readings[i].ball_detector, b.readings[i].ball_detector) << i;
    EXPECT_EQ(a.readings[i].goal_detector, b.readings[i].goal_detector) << i;
    EXPECT_EQ(a.readings[i].ball_position, b.readings[i].ball_position) << i;
  }
  // without blur (and without camera noise) the frames, so some readings, differ.
  const Agreement still = RunLiveTrial(
      LiveConfig("", "camera:\n  blur: {enabled: false}\n  noise: {temporal_sd: 0, prnu_sd: 0}\n"),
      5);
  ASSERT_EQ(still.readings.size(), a.readings.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.readings.size(); ++i)
    differ += a.readings[i].ball_position != still.readings[i].ball_position ||
              a.readings[i].goal_detector != still.readings[i].goal_detector ||
              a.readings[i].ball_detector != still.readings[i].ball_detector;
  EXPECT_GT(differ, 0);
}

TEST(SensorSourceConfigTest, TablesRemainTheDefault) {
  // no sensors section: characterised sensors, no camera needed.
  ConfigReader root = ConfigReader::FromString("backend: lut\n", "t.yaml");
  const app::BackendSetup setup = app::ReadBackendSetup(root);
  auto backend = setup.factory();
  backend->Reset({{0.2, 0.35, 0.0}, {0.45, 0.35}, true}, 1);
  backend->Step({5, 5});
  EXPECT_EQ(backend->observation().step, 1);
}

}  // namespace
}  // namespace evoball::config
