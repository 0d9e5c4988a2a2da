#include "report/replay_page.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "report/web_assets.h"
#include "world/visibility.h"

namespace evoball::report {

namespace {

// The data as JSON text, safe inside a <script> element: "<" only occurs inside strings, where
// \u003c stands for it, so "</" never appears. Invalid UTF-8 is replaced.
std::string ScriptJson(const nlohmann::ordered_json& data) {
  const std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(json.size());
  for (char c : json) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

// A number as JSON: an integer when it has no fraction (3, not 3.0), else the double.
nlohmann::ordered_json Real(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return static_cast<std::int64_t>(v);
  return v;
}

// A number rounded to `decimals` decimals as printed in fixed notation (0.25, 3, -0.0001; never
// -0): the double nearest to that decimal, so the JSON shows those digits.
nlohmann::ordered_json Rounded(double v, int decimals) {
  return Real(std::strtod(fmt::format("{:.{}f}", v, decimals).c_str(), nullptr));
}

// A JSON array of n values.
template <typename Fn>
nlohmann::ordered_json Array(std::size_t n, Fn value) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < n; ++i) out.push_back(value(i));
  return out;
}

}  // namespace

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Base64(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t v = bytes[i] << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string ReplayViewerHtml(const std::vector<ReplayTrack>& tracks,
                             const world::WorldParams& world, const ReplayOptions& options) {
  if (tracks.empty()) throw InputError("", 0, "", "replay: no trajectories");
  if (options.dash_every < 1)
    throw InputError("", 0, "--dash-every",
                     fmt::format("must be at least 1, got {}", options.dash_every));
  if (!(options.speed_sps > 0.0 && options.speed_sps <= 1000.0))
    throw InputError("", 0, "--speed",
                     fmt::format("must be in (0, 1000], got {}", options.speed_sps));
  using Json = nlohmann::ordered_json;
  const world::PitchParams& pitch = world.pitch;
  Json data;
  data["title"] = options.title;
  data["pitch"] = {{"length_m", Real(pitch.length_m)},
                   {"width_m", Real(pitch.width_m)},
                   {"goal_width_m", Real(pitch.goal_width_m)},
                   {"goal_stripe_m", Real(pitch.goal_stripe_m)},
                   {"goal_centre_y_m", Real(pitch.GoalCentre().y())},
                   {"spot", {Real(pitch.CentreSpot().x()), Real(pitch.CentreSpot().y())}},
                   {"goal_starts_black", options.goal_starts_black}};
  data["robot_radius_m"] = Real(world.robot.radius_m);
  data["ball_radius_m"] = Real(world.ball.radius_m);
  data["fov_deg"] = Real(world.robot.camera_fov_deg);
  data["camera_forward_m"] = Real(world.robot.camera_forward_m);
  data["step_s"] = Real(world.robot.control_step_s);
  data["dash_every"] = options.dash_every;
  data["speed_sps"] = Real(options.speed_sps);
  data["speed_levels_mps"] = Array(world::kNumSpeedLevels, [&](std::size_t i) {
    return Rounded(world.robot.LevelSpeed(static_cast<int>(i)), 6);
  });
  data["classes"] = Array(world::NumImageClasses(), [](std::size_t i) {
    return Json(std::string(world::ImageClassName(static_cast<int>(i))));
  });
  Json& json_tracks = data["tracks"] = Json::array();
  for (const ReplayTrack& tk : tracks) {
    const io::TrajectoryFile& f = tk.trajectory;
    const std::string& file = f.name;
    if (f.trials.empty()) throw InputError(file, 0, "", "the trajectory has no trials");
    if (tk.frame_pixels != 0 && tk.frame_pixels != 16 && tk.frame_pixels != 32 &&
        tk.frame_pixels != 64)
      throw InputError(file, 0, "",
                       fmt::format("frame pixels {} is not 0, 16, 32 or 64", tk.frame_pixels));
    if (tk.frame_pixels != 0 && tk.frames.size() != f.trials.size())
      throw InputError(
          file, 0, "",
          fmt::format("{} camera frame sets for {} trials", tk.frames.size(), f.trials.size()));
    Json track;
    track["label"] = tk.label.empty() ? file : tk.label;
    track["source"] = file;
    track["task"] = f.meta.task;
    track["backend"] = f.meta.backend;
    track["controller"] = f.meta.controller;
    track["seed"] = f.meta.seed;
    track["steps"] = f.meta.steps;
    track["fitness"] = Rounded(f.meta.fitness, 3);
    track["pixels"] = tk.frame_pixels;
    Json& json_trials = track["trials"] = Json::array();
    for (std::size_t r = 0; r < f.trials.size(); ++r) {
      const tasks::TrialRecord& t = f.trials[r];
      const auto& pts = t.points;
      const std::size_t n = pts.size();
      if (n == 0) throw InputError(file, 0, "", fmt::format("trial {} has no steps", t.trial));
      for (const tasks::TrajectoryPoint& p : pts)
        if (!std::isfinite(p.robot.x) || !std::isfinite(p.robot.y) ||
            !std::isfinite(p.robot.theta) || !std::isfinite(p.ball.x()) ||
            !std::isfinite(p.ball.y()))
          throw InputError(file, 0, "",
                           fmt::format("non-finite pose in trial {} step {}", t.trial, p.step));
      if (tk.frame_pixels != 0 && tk.frames[r].size() != n * tk.frame_pixels)
        throw InputError(file, 0, "",
                         fmt::format("trial {}: {} camera bytes for {} steps of {} pixels", t.trial,
                                     tk.frames[r].size(), n, tk.frame_pixels));
      std::vector<world::CameraView> views(n);
      for (std::size_t i = 0; i < n; ++i)
        views[i] = world::ComputeView(world, pts[i].robot, &pts[i].ball);
      const auto sees = [&](std::size_t i, bool ball) {
        const world::ImageClassParts parts = world::ImageClassPartsOf(views[i].image_class);
        return (ball ? parts.ball : parts.goal) != world::EdgeState::kNone ? 1 : 0;
      };
      Json trial;
      trial["trial"] = t.trial;
      trial["start"] = t.start;
      trial["repeat"] = t.repeat;
      trial["x"] = Array(n, [&](std::size_t i) { return Rounded(pts[i].robot.x, 5); });
      trial["y"] = Array(n, [&](std::size_t i) { return Rounded(pts[i].robot.y, 5); });
      trial["th"] = Array(n, [&](std::size_t i) { return Rounded(pts[i].robot.theta, 4); });
      trial["bx"] = Array(n, [&](std::size_t i) { return Rounded(pts[i].ball.x(), 5); });
      trial["by"] = Array(n, [&](std::size_t i) { return Rounded(pts[i].ball.y(), 5); });
      trial["bd"] =
          Array(n, [&](std::size_t i) { return Rounded(pts[i].sensors.ball_detector, 3); });
      trial["gd"] =
          Array(n, [&](std::size_t i) { return Rounded(pts[i].sensors.goal_detector, 3); });
      trial["bp"] =
          Array(n, [&](std::size_t i) { return Rounded(pts[i].sensors.ball_position, 3); });
      trial["l"] = Array(n, [&](std::size_t i) { return Json(pts[i].command.left); });
      trial["r"] = Array(n, [&](std::size_t i) { return Json(pts[i].command.right); });
      trial["ir"] = Array(n * world::kNumIr, [&](std::size_t i) {
        return Rounded(pts[i / world::kNumIr].ir[i % world::kNumIr], 3);
      });
      trial["c"] = Array(n, [&](std::size_t i) {
        const world::Contacts& c = pts[i].contacts;
        return Json((c.robot_wall ? 1 : 0) | (c.robot_ball ? 2 : 0) | (c.ball_wall ? 4 : 0) |
                    (c.ball_in_goal ? 8 : 0));
      });
      trial["prim"] = Array(n, [&](std::size_t i) { return Json(pts[i].primitive); });
      trial["fit"] = Array(n, [&](std::size_t i) { return Rounded(pts[i].fitness, 3); });
      trial["gb"] = Array(n, [&](std::size_t i) { return Json(sees(i, true)); });
      trial["gg"] = Array(n, [&](std::size_t i) { return Json(sees(i, false)); });
      trial["gp"] = Array(n, [&](std::size_t i) { return Rounded(views[i].ball_position, 3); });
      trial["cls"] = Array(n, [&](std::size_t i) { return Json(views[i].image_class); });
      trial["cam"] = tk.frame_pixels ? Base64(tk.frames[r]) : std::string();
      json_trials.push_back(std::move(trial));
    }
    json_tracks.push_back(std::move(track));
  }
  std::string out = "\n<style>\n";
  out += kReplayViewerCss;
  out += "</style>\n<div id=\"evoball-replay\"></div>\n";
  out += "<script type=\"application/json\" id=\"evoball-replay-data\">";
  out += ScriptJson(data);
  out += "</script>\n\n<script>\n";
  out += kReplayViewerJs;
  out += "</script>\n";
  return out;
}

std::string HtmlPage(std::string_view title, std::string_view body) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"generator\" content=\"evoball\">\n<title>";
  out += HtmlEscape(title);
  out += "</title>\n<style>\n";
  out += kPageCss;
  out += "</style>\n</head>\n<body>\n";
  out += body;
  out += "</body>\n</html>\n";
  return out;
}

std::string FormatReplayPage(const std::vector<ReplayTrack>& tracks,
                             const world::WorldParams& world, const ReplayOptions& options) {
  std::string body = "<h1>" + HtmlEscape(options.title) + "</h1>\n";
  body += "<div class=\"evr-meta\">";
  for (std::size_t i = 0; i < tracks.size(); ++i)
    body += (i ? " &middot; " : "") + HtmlEscape(tracks[i].trajectory.name);
  body += "</div>\n";
  body += ReplayViewerHtml(tracks, world, options);
  return HtmlPage(options.title, body);
}

}  // namespace evoball::report
