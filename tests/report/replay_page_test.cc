#include "report/replay_page.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "world/visibility.h"

namespace evoball::report {
namespace {

// A trajectory of two trials: the robot drives along x towards the ball at the centre spot.
io::TrajectoryFile Trajectory(const std::string& backend) {
  io::TrajectoryFile f;
  f.name = "runs/" + backend + "/trajectory.csv";
  f.meta.task = "ball_homing";
  f.meta.backend = backend;
  f.meta.controller = "c.txt";
  f.meta.seed = 3;
  f.meta.steps = 200;
  f.meta.fitness = 170.5;
  for (int t = 0; t < 2; ++t) {
    tasks::TrialRecord r;
    r.trial = t;
    r.start = t;
    for (int s = 0; s <= 10; ++s) {
      tasks::TrajectoryPoint p;
      p.step = s;
      p.robot = {0.1 + 0.02 * s, 0.35 + 0.05 * t, 0.0};
      p.ball = {0.4, 0.35};
      p.ir[1] = 0.01 * s;
      p.sensors.ball_detector = s > 2 ? 1.0 : 0.0;
      p.sensors.ball_position = 0.5;
      p.command = {6, 6};
      p.fitness = 0.5 * s;
      r.points.push_back(p);
    }
    f.trials.push_back(r);
  }
  return f;
}

std::vector<ReplayTrack> Tracks(bool with_frames) {
  std::vector<ReplayTrack> tracks;
  for (const char* backend : {"lut", "bullet"}) {
    ReplayTrack tk;
    tk.label = std::string(backend) + " side";
    tk.trajectory = Trajectory(backend);
    if (with_frames) {
      tk.frame_pixels = 16;
      for (const auto& trial : tk.trajectory.trials) {
        std::vector<std::uint8_t> bytes;
        for (std::size_t i = 0; i < trial.points.size() * 16; ++i)
          bytes.push_back(static_cast<std::uint8_t>((i * 7 + trial.trial) % 256));
        tk.frames.push_back(bytes);
      }
    }
    tracks.push_back(std::move(tk));
  }
  return tracks;
}

// The JSON inside the data element of a page.
nlohmann::json PageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"evoball-replay-data\">";
  const std::size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = html.find("</script>", a);
  EXPECT_NE(b, std::string::npos);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

std::size_t Count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

TEST(ReplayPageTest, Base64AndEscapes) {
  const auto b64 = [](const std::string& s) {
    return Base64(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
  };
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
  const std::vector<std::uint8_t> high = {0xff, 0xfe, 0x00};
  EXPECT_EQ(Base64(high), "//4A");
  EXPECT_EQ(HtmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
}

TEST(ReplayPageTest, PageIsSelfContainedAndCarriesTheTrajectories) {
  const world::WorldParams world;
  const std::vector<ReplayTrack> tracks = Tracks(true);
  const std::string html = FormatReplayPage(tracks, world, ReplayOptions{});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n<html", 0), 0u);
  EXPECT_NE(html.find("</html>\n"), std::string::npos);
  EXPECT_EQ(Count(html, "<script"), Count(html, "</script>"));
  EXPECT_EQ(Count(html, "<style"), Count(html, "</style>"));
  EXPECT_EQ(html.find("http://"), std::string::npos);  // nothing fetched at view time
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);

  const nlohmann::json d = PageData(html);
  EXPECT_DOUBLE_EQ(d["pitch"]["length_m"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(d["pitch"]["width_m"].get<double>(), 0.7);
  ASSERT_EQ(d["tracks"].size(), 2u);
  EXPECT_EQ(d["tracks"][1]["backend"], "bullet");
  EXPECT_EQ(d["tracks"][1]["label"], "bullet side");
  EXPECT_EQ(d["tracks"][0]["pixels"], 16);
  EXPECT_EQ(d["classes"].size(), static_cast<std::size_t>(world::NumImageClasses()));
  for (int k = 0; k < 2; ++k) {
    const auto& trials = d["tracks"][k]["trials"];
    ASSERT_EQ(trials.size(), 2u);
    for (int t = 0; t < 2; ++t) {
      const auto& src = tracks[k].trajectory.trials[t].points;
      ASSERT_EQ(trials[t]["x"].size(), src.size());
      for (std::size_t i = 0; i < src.size(); ++i) {
        EXPECT_NEAR(trials[t]["x"][i].get<double>(), src[i].robot.x, 1e-5);
        EXPECT_NEAR(trials[t]["y"][i].get<double>(), src[i].robot.y, 1e-5);
        EXPECT_NEAR(trials[t]["bx"][i].get<double>(), src[i].ball.x(), 1e-5);
        EXPECT_NEAR(trials[t]["ir"][i * 8 + 1].get<double>(), src[i].ir[1], 1e-3);
        EXPECT_EQ(trials[t]["l"][i].get<int>(), 6);
      }
      EXPECT_EQ(trials[t]["cam"].get<std::string>(), Base64(tracks[k].frames[t]));
      // Geometric ground truth beside the sensors: facing the ball and the goal along +x.
      EXPECT_EQ(trials[t]["gb"][0], 1);
      EXPECT_EQ(trials[t]["gg"][0], 1);
      if (t == 0) {
        EXPECT_NEAR(trials[t]["gp"][0].get<double>(), 0.5, 1e-3);
      }
      EXPECT_GE(trials[t]["cls"][0].get<int>(), 0);
    }
  }
}

TEST(ReplayPageTest, LabelsCannotBreakOutOfTheScript) {
  std::vector<ReplayTrack> tracks = Tracks(false);
  tracks[0].label = "</script><script>alert(1)</script>";
  tracks[0].trajectory.meta.controller = "<!-- x";
  ReplayOptions o;
  o.title = "<b>title</b>";
  const std::string html = FormatReplayPage(tracks, world::WorldParams{}, o);
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
  EXPECT_EQ(html.find("<!-- x"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;title&lt;/b&gt;"), std::string::npos);
  const nlohmann::json d = PageData(html);
  EXPECT_EQ(d["tracks"][0]["label"], "</script><script>alert(1)</script>");
  EXPECT_EQ(d["tracks"][0]["pixels"], 0);
  EXPECT_EQ(d["tracks"][0]["trials"][0]["cam"], "");
}

TEST(ReplayPageTest, RejectsBadInput) {
  const world::WorldParams world;
  EXPECT_THROW(FormatReplayPage({}, world, ReplayOptions{}), InputError);
  {
    auto tracks = Tracks(false);
    tracks[1].trajectory.trials.clear();
    try {
      FormatReplayPage(tracks, world, ReplayOptions{});
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "runs/bullet/trajectory.csv");
    }
  }
  {
    auto tracks = Tracks(true);
    tracks[0].frames[1].pop_back();  // one byte short
    EXPECT_THROW(FormatReplayPage(tracks, world, ReplayOptions{}), InputError);
  }
  {
    auto tracks = Tracks(true);
    tracks[0].frames.pop_back();  // frames of one trial missing
    EXPECT_THROW(FormatReplayPage(tracks, world, ReplayOptions{}), InputError);
  }
  {
    auto tracks = Tracks(true);
    tracks[0].frame_pixels = 7;
    EXPECT_THROW(FormatReplayPage(tracks, world, ReplayOptions{}), InputError);
  }
  {
    auto tracks = Tracks(false);
    tracks[0].trajectory.trials[0].points[3].robot.x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(FormatReplayPage(tracks, world, ReplayOptions{}), InputError);
  }
  {
    ReplayOptions o;
    o.dash_every = 0;
    EXPECT_THROW(FormatReplayPage(Tracks(false), world, o), InputError);
    o.dash_every = 5;
    o.speed_sps = 0.0;
    EXPECT_THROW(FormatReplayPage(Tracks(false), world, o), InputError);
  }
}

TEST(ReplayPageTest, GoalStripePhaseComesFromTheScene) {
  ReplayOptions o;
  EXPECT_EQ(PageData(FormatReplayPage(Tracks(false), world::WorldParams{},
                                      o))["pitch"]["goal_starts_black"],
            true);
  o.goal_starts_black = false;
  const std::string html = FormatReplayPage(Tracks(false), world::WorldParams{}, o);
  EXPECT_EQ(PageData(html)["pitch"]["goal_starts_black"], false);
  // The script draws stripe i black exactly when its parity matches the phase.
  EXPECT_NE(html.find("((i % 2 === 0) === P.goal_starts_black) ? C.black : C.blue"),
            std::string::npos);
}

TEST(ReplayPageTest, GoldenHash) {
  const std::string html = FormatReplayPage(Tracks(true), world::WorldParams{}, ReplayOptions{});
  Fnv1a h;
  h.Add(html);
  EXPECT_EQ(h.value(), 0xe32aea0c5cf58adfULL)
      << std::hex << h.value() << " (" << std::dec << html.size() << " bytes)";
}

}  // namespace
}  // namespace evoball::report
