#include "io/trajectory.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace evoball::io {
namespace {

std::string MetaLine(const TrajectoryMeta& m) {
  return fmt::format("# task {} backend {} controller {} seed {} steps {} fitness {}\n", m.task,
                     m.backend, m.controller.empty() ? "-" : m.controller, m.seed, m.steps,
                     m.fitness);
}

int B(bool b) { return b ? 1 : 0; }

nlohmann::json OutcomeJson(const tasks::TrialOutcome& o, tasks::Task task) {
  return {{"fitness", o.fitness},
          {"steps_run", o.steps_run},
          {"termination", static_cast<int>(o.termination)},
          {"robot_hit_wall", o.robot_hit_wall},
          {"reached_ball", o.reached_ball},
          {"reach_step", o.reach_step},
          {"ball_hit_wall", o.ball_hit_wall},
          {"pushed_into_wall", o.pushed_into_wall},
          {"wall_step", o.wall_step},
          {"sectors_visited", o.sectors_visited},
          {"all_sectors", o.all_sectors},
          {"all_sectors_step", o.all_sectors_step},
          {"scored", o.scored},
          {"score_step", o.score_step},
          {"goal_distance_m", o.goal_distance_m},
          {"success", tasks::Succeeded(task, o)}};
}

}  // namespace

std::string FormatTrajectoryCsv(const std::vector<tasks::TrialRecord>& records,
                                const TrajectoryMeta& meta) {
  std::string out = fmt::format("# evoball_trajectory_csv {}\n", kTrajectoryFormatVersion);
  out += MetaLine(meta);
  out +=
      "trial,start,repeat,step,robot_x_m,robot_y_m,robot_theta_rad,ball_x_m,ball_y_m,"
      "ir0,ir1,ir2,ir3,ir4,ir5,ir6,ir7,ball_detector,goal_detector,ball_position,"
      "left_level,right_level,robot_wall,robot_ball,ball_wall,ball_in_goal,primitive,fitness\n";
  for (const tasks::TrialRecord& r : records) {
    for (const tasks::TrajectoryPoint& p : r.points) {
      out +=
          fmt::format("{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}", r.trial, r.start, r.repeat,
                      p.step, p.robot.x, p.robot.y, p.robot.theta, p.ball.x(), p.ball.y());
      for (double v : p.ir) out += fmt::format(",{:.5f}", v);
      out +=
          fmt::format(",{},{},{:.5f},{},{},{},{},{},{},{},{:.6f}\n", p.sensors.ball_detector,
                      p.sensors.goal_detector, p.sensors.ball_position, p.command.left,
                      p.command.right, B(p.contacts.robot_wall), B(p.contacts.robot_ball),
                      B(p.contacts.ball_wall), B(p.contacts.ball_in_goal), p.primitive, p.fitness);
    }
  }
  return out;
}

std::string FormatTrialSummaryCsv(const std::vector<tasks::TrialRecord>& records, tasks::Task task,
                                  const TrajectoryMeta& meta) {
  std::string out = fmt::format("# evoball_trials_csv {}\n", kTrajectoryFormatVersion);
  out += MetaLine(meta);
  out +=
      "trial,start,repeat,seed,fitness,steps_run,termination,robot_hit_wall,reached_ball,"
      "reach_step,ball_hit_wall,pushed_into_wall,wall_step,sectors_visited,all_sectors,"
      "all_sectors_step,scored,score_step,goal_distance_m,success\n";
  for (const tasks::TrialRecord& r : records) {
    const tasks::TrialOutcome& o = r.outcome;
    out += fmt::format("{},{},{},{},{:.6f},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.6f},{}\n",
                       r.trial, r.start, r.repeat, r.seed, o.fitness, o.steps_run,
                       static_cast<int>(o.termination), B(o.robot_hit_wall), B(o.reached_ball),
                       o.reach_step, B(o.ball_hit_wall), B(o.pushed_into_wall), o.wall_step,
                       o.sectors_visited, B(o.all_sectors), o.all_sectors_step, B(o.scored),
                       o.score_step, o.goal_distance_m, B(tasks::Succeeded(task, o)));
  }
  return out;
}

std::string FormatTrajectoryJson(const std::vector<tasks::TrialRecord>& records, tasks::Task task,
                                 const TrajectoryMeta& meta, bool with_points) {
  nlohmann::json j;
  j["format"] = "evoball_trajectory_json";
  j["version"] = kTrajectoryFormatVersion;
  j["task"] = meta.task;
  j["backend"] = meta.backend;
  j["controller"] = meta.controller;
  j["seed"] = meta.seed;
  j["steps"] = meta.steps;
  j["fitness"] = meta.fitness;
  std::vector<tasks::TrialOutcome> outcomes;
  for (const auto& r : records) outcomes.push_back(r.outcome);
  const tasks::Verdicts v = tasks::Judge(task, outcomes);
  j["verdicts"] = {{"trials", v.trials},
                   {"reached_ball", v.reached_ball},
                   {"pushed_into_wall", v.pushed_into_wall},
                   {"all_sectors", v.all_sectors},
                   {"scored", v.scored},
                   {"robot_hit_wall", v.robot_hit_wall},
                   {"mean_fitness", v.mean_fitness},
                   {"all_succeeded", v.all_succeeded},
                   {"any_succeeded", v.any_succeeded}};
  nlohmann::json trials = nlohmann::json::array();
  for (const tasks::TrialRecord& r : records) {
    nlohmann::json t{{"trial", r.trial},
                     {"start", r.start},
                     {"repeat", r.repeat},
                     {"seed", r.seed},
                     {"outcome", OutcomeJson(r.outcome, task)}};
    if (with_points) {
      nlohmann::json cols;
      std::vector<int> step, left, right, prim;
      std::vector<double> rx, ry, rt, bx, by, bd, gd, bp, fit;
      std::vector<std::vector<double>> ir(world::kNumIr);
      std::vector<int> rw, rb, bw, bg;
      for (const auto& p : r.points) {
        step.push_back(p.step);
        rx.push_back(p.robot.x);
        ry.push_back(p.robot.y);
        rt.push_back(p.robot.theta);
        bx.push_back(p.ball.x());
        by.push_back(p.ball.y());
        for (int i = 0; i < world::kNumIr; ++i) ir[i].push_back(p.ir[i]);
        bd.push_back(p.sensors.ball_detector);
        gd.push_back(p.sensors.goal_detector);
        bp.push_back(p.sensors.ball_position);
        left.push_back(p.command.left);
        right.push_back(p.command.right);
        rw.push_back(B(p.contacts.robot_wall));
        rb.push_back(B(p.contacts.robot_ball));
        bw.push_back(B(p.contacts.ball_wall));
        bg.push_back(B(p.contacts.ball_in_goal));
        prim.push_back(p.primitive);
        fit.push_back(p.fitness);
      }
      cols["step"] = step;
      cols["robot_x_m"] = rx;
      cols["robot_y_m"] = ry;
      cols["robot_theta_rad"] = rt;
      cols["ball_x_m"] = bx;
      cols["ball_y_m"] = by;
      for (int i = 0; i < world::kNumIr; ++i) cols[fmt::format("ir{}", i)] = ir[i];
      cols["ball_detector"] = bd;
      cols["goal_detector"] = gd;
      cols["ball_position"] = bp;
      cols["left_level"] = left;
      cols["right_level"] = right;
      cols["robot_wall"] = rw;
      cols["robot_ball"] = rb;
      cols["ball_wall"] = bw;
      cols["ball_in_goal"] = bg;
      cols["primitive"] = prim;
      cols["fitness"] = fit;
      t["points"] = cols;
    }
    trials.push_back(std::move(t));
  }
  j["trials"] = std::move(trials);
  return j.dump(1) + "\n";
}

void CheckTrajectoryHeader(std::string_view text, std::string_view expected_format,
                           const std::string& name) {
  const std::string_view first = text.substr(0, text.find('\n'));
  const std::string want = fmt::format("# {} {}", expected_format, kTrajectoryFormatVersion);
  if (first != want) {
    if (first.rfind(fmt::format("# {} ", expected_format), 0) == 0)
      throw InputError(name, 1, "",
                       fmt::format("format version '{}' is not supported (this build "
                                   "reads '{}')",
                                   first, want));
    throw InputError(name, 1, "",
                     fmt::format("not a {} file (expected '{}')", expected_format, want));
  }
}

std::vector<std::pair<std::string, std::string>> BestTrajectoryFiles(
    const std::vector<tasks::TrialRecord>& records, const tasks::RobotTaskConfig& config,
    std::uint64_t seed) {
  TrajectoryMeta meta;
  meta.task = config.kind.name;
  meta.backend = config.backend;
  meta.controller = "best_primitive.txt";
  meta.seed = seed;
  meta.steps = config.task.fitness.steps;
  std::vector<double> f;
  for (const auto& r : records) f.push_back(r.outcome.fitness);
  std::vector<double> scratch;
  meta.fitness = tasks::CombineFitness(config.task.trials.combination, f, &scratch,
                                       config.task.trials.repeats);
  return {{"best_trajectory.csv", FormatTrajectoryCsv(records, meta)},
          {"best_trials.csv", FormatTrialSummaryCsv(records, config.kind.task, meta)},
          {"best_trials.json", FormatTrajectoryJson(records, config.kind.task, meta, false)}};
}

}  // namespace evoball::io
