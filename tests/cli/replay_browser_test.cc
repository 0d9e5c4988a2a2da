// Plays a replay page in headless Chromium and checks its screenshot: the pitch (green floor,
// dark green walls, black and blue goal stripes), the robot and the ball at their recorded
// positions at the step the playback stopped at, the tracer dashes and the camera strip; both
// panels (one controller in lut and in bullet). Skipped when /usr/bin/chromium is absent
// (Debian package `chromium`, in tools/install_deps). ctest label "browser".

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "io/trajectory_reader.h"

namespace evoball::cli {
namespace {

constexpr const char* kChromium = "/usr/bin/chromium";
constexpr int kScale = 600, kMargin = 14;  // the page's pixels per metre and wall band
constexpr double kLength = 0.8, kWidth = 0.7;

struct Rgb {
  int r, g, b;
};
constexpr Rgb kWall{0x1d, 0x4a, 0x2a}, kFloor{0xbc, 0xd9, 0xa8}, kRobot{0xd4, 0x2a, 0x2a},
    kBall{0xe4, 0xf0, 0x1e}, kBlack{0, 0, 0}, kBlue{0x1f, 0x3f, 0xd0};

bool Near(const cv::Vec3b& bgr, Rgb c, int tol = 6) {
  return std::abs(bgr[2] - c.r) <= tol && std::abs(bgr[1] - c.g) <= tol &&
         std::abs(bgr[0] - c.b) <= tol;
}

// Runs a shell command line; returns its exit status.
int Shell(const std::string& command) {
  const int s = std::system(command.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : 128;
}

std::string ChromiumArgs(const std::string& dir) {
  return std::string(kChromium) +
         " --headless=new --no-sandbox --disable-gpu --hide-scrollbars --no-first-run "
         "--disable-extensions --disable-dev-shm-usage --force-device-scale-factor=1 "
         "--user-data-dir=" +
         dir + "/profile";
}

// A panel's pitch on the screenshot: the bounding box of its wall colour.
struct PitchBox {
  int x = 0, y = 0, w = 0, h = 0;
  cv::Point At(double xm, double ym) const {
    return {x + kMargin + static_cast<int>(std::lround(xm * kScale)),
            y + kMargin + static_cast<int>(std::lround((kWidth - ym) * kScale))};
  }
};

std::vector<PitchBox> FindPitches(const cv::Mat& img) {
  cv::Mat mask(img.rows, img.cols, CV_8U, cv::Scalar(0));
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      if (Near(img.at<cv::Vec3b>(y, x), kWall, 2)) mask.at<std::uint8_t>(y, x) = 255;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  std::vector<PitchBox> boxes;
  for (int i = 1; i < n; ++i) {
    PitchBox b{stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
               stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)};
    if (b.w > 400 && b.h > 350) boxes.push_back(b);
  }
  std::sort(boxes.begin(), boxes.end(),
            [](const PitchBox& a, const PitchBox& b) { return a.x < b.x; });
  return boxes;
}

// Counts pixels of colour c in a square of half-size r around p.
int CountAround(const cv::Mat& img, cv::Point p, int r, Rgb c, int tol = 6) {
  int n = 0;
  for (int y = p.y - r; y <= p.y + r; ++y)
    for (int x = p.x - r; x <= p.x + r; ++x)
      if (y >= 0 && x >= 0 && y < img.rows && x < img.cols && Near(img.at<cv::Vec3b>(y, x), c, tol))
        ++n;
  return n;
}

// Counts dark pixels (tracer dashes and the path: every channel below 120; the floor is light)
// in a square of half-size r around p.
int CountDark(const cv::Mat& img, cv::Point p, int r) {
  int n = 0;
  for (int y = p.y - r; y <= p.y + r; ++y)
    for (int x = p.x - r; x <= p.x + r; ++x) {
      if (y < 0 || x < 0 || y >= img.rows || x >= img.cols) continue;
      const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
      n += v[0] < 120 && v[1] < 120 && v[2] < 120;
    }
  return n;
}

TEST(ReplayBrowserTest, PlayedPageShowsPitchRobotAndBall) {
  if (!std::filesystem::exists(kChromium))
    GTEST_SKIP() << kChromium << " is absent (Debian package chromium; tools/install_deps)";
  TempDir dir;
  const std::string controller = "docs/results/transfer-homing/controllers/homing-s1.sexpr";
  const std::string config = "configs/ball_homing.yaml";
  for (const char* backend : {"lut", "bullet"}) {
    const RunResult r = RunEvoball({"eval", controller, "--config", config, "--backend", backend,
                                    "--trials", "1", "--out", dir / backend},
                                   dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const RunResult replay =
      RunEvoball({"replay", dir / "lut/trajectory.csv", dir / "bullet/trajectory.csv", "--html",
                  dir / "page.html", "--config", config, "--max-trials", "2"},
                 dir.path());
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const bool frames = replay.err.find("no camera frames") == std::string::npos;

  const io::TrajectoryFile lut = io::LoadTrajectory(dir / "lut/trajectory.csv");
  const io::TrajectoryFile bullet = io::LoadTrajectory(dir / "bullet/trajectory.csv");
  const int last =
      static_cast<int>(std::min(lut.trials[0].points.size(), bullet.trials[0].points.size())) - 1;
  ASSERT_GE(last, 6);
  const int stop = std::min(20, last);  // playback stops here

  const std::string url =
      "file://" + dir / "page.html" + "?play=1&speed=40&stop=" + std::to_string(stop);
  const std::string base =
      ChromiumArgs(dir.path()) + " --window-size=1240,1400 " + "--virtual-time-budget=8000 ";
  ASSERT_EQ(Shell(base + "--screenshot=" + dir / "shot.png" + " '" + url + "' >" +
                  dir / "chromium.log" + " 2>&1"),
            0)
      << Slurp(dir / "chromium.log");
  // The DOM after playback says where it stopped.
  ASSERT_EQ(
      Shell(base + "--dump-dom '" + url + "' >" + dir / "dom.html" + " 2>" + dir / "chromium2.log"),
      0)
      << Slurp(dir / "chromium2.log");
  const std::string dom = Slurp(dir / "dom.html");
  EXPECT_NE(dom.find("data-step=\"" + std::to_string(stop) + "\""), std::string::npos)
      << dom.substr(0, 400);
  EXPECT_NE(dom.find("data-playing=\"0\""), std::string::npos);
  EXPECT_NE(dom.find("ball detector"), std::string::npos);

  const cv::Mat img = cv::imread(dir / "shot.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << "no screenshot";
  if (const char* keep = std::getenv("EVOBALL_KEEP_SCREENSHOT")) cv::imwrite(keep, img);
  const std::vector<PitchBox> boxes = FindPitches(img);
  ASSERT_EQ(boxes.size(), 2u) << "two pitches side by side";
  const io::TrajectoryFile* files[] = {&lut, &bullet};
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(k == 0 ? "lut panel" : "bullet panel");
    const PitchBox& b = boxes[k];
    EXPECT_NEAR(b.w, std::lround(kLength * kScale) + 2 * kMargin, 2);
    EXPECT_NEAR(b.h, std::lround(kWidth * kScale) + 2 * kMargin, 2);
    const auto& pts = files[k]->trials[0].points;
    const tasks::TrajectoryPoint& p = pts[stop];
    // Robot: behind its centre (the heading line points forward).
    const double rr = 0.0285;
    const cv::Point robot = b.At(p.robot.x - 0.5 * rr * std::cos(p.robot.theta),
                                 p.robot.y - 0.5 * rr * std::sin(p.robot.theta));
    EXPECT_GE(CountAround(img, robot, 2, kRobot), 20) << "robot at step " << stop;
    EXPECT_GE(CountAround(img, b.At(p.ball.x(), p.ball.y()), 2, kBall), 20) << "ball";
    // The robot is not where it started (the page played), unless it had not moved.
    if ((pts[0].robot.Position() - p.robot.Position()).norm() > 3 * rr) {
      const cv::Point start = b.At(pts[0].robot.x - 0.5 * rr * std::cos(pts[0].robot.theta),
                                   pts[0].robot.y - 0.5 * rr * std::sin(pts[0].robot.theta));
      EXPECT_LT(CountAround(img, start, 2, kRobot), 5) << "robot still at its start";
      // The tracer dash of step 0 across the start pose.
      EXPECT_GE(CountDark(img, b.At(pts[0].robot.x, pts[0].robot.y), 12), 15);
    }
    // The floor far from the paths, the walls and the goal stripes.
    int floor_points = 0;
    for (double x = 0.05; x < 0.8; x += 0.1)
      for (double y = 0.05; y < 0.7; y += 0.1) {
        bool clear = true;
        for (const auto& q : pts)
          clear = clear && (q.robot.Position() - Vec2(x, y)).norm() > 0.08 &&
                  (q.ball - Vec2(x, y)).norm() > 0.06 &&
                  (Vec2(0.4, 0.35) - Vec2(x, y)).norm() > 0.02 &&
                  (p.robot.Position() - Vec2(x, y)).norm() > 0.18;
        if (!clear) continue;
        EXPECT_GE(CountAround(img, b.At(x, y), 1, kFloor, 3), 9) << x << "," << y;
        ++floor_points;
      }
    EXPECT_GE(floor_points, 10);
    EXPECT_GE(CountAround(img, b.At(0.4, 0.712), 3, kWall, 2), 40) << "wall";
    int black = 0, blue = 0;
    for (double y = 0.21; y < 0.49; y += 0.0025) {
      const cv::Point g = b.At(0.8, y) + cv::Point(kMargin / 2, 0);
      black += Near(img.at<cv::Vec3b>(g), kBlack, 8);
      blue += Near(img.at<cv::Vec3b>(g), kBlue, 8);
    }
    EXPECT_GE(black, 30) << "black goal stripes";
    EXPECT_GE(blue, 30) << "blue goal stripes";
    // The camera strip under the pitch: many grey pixels of several levels.
    if (frames) {
      std::vector<int> levels(256, 0);
      for (int y = b.y + b.h; y < std::min(img.rows, b.y + b.h + 160); ++y)
        for (int x = b.x; x < std::min(img.cols, b.x + 64 * 6); ++x) {
          const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
          if (v[0] == v[1] && v[1] == v[2] && v[0] > 8 && v[0] < 245) ++levels[v[0]];
        }
      int distinct = 0, total = 0;
      for (int n : levels) {
        distinct += n >= 30;
        total += n;
      }
      EXPECT_GE(total, 64 * 6 * 20) << "camera strip";
      EXPECT_GE(distinct, 5) << "camera strip grey levels";
    }
  }
}

}  // namespace
}  // namespace evoball::cli
