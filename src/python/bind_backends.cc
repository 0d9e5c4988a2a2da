// evoball.TrialStart, Observation, Backend (one trial stepped from Python) and VectorBackend
// (n slots stepped in C++ in one call, without the GIL, over a thread pool).

#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/thread_pool.h"
#include "python/bindings.h"
#include "python/episode.h"
#include "tasks/module.h"
#include "tasks/trial.h"

namespace evoball::python {
namespace {

const char* TerminationName(world::Termination t) {
  switch (t) {
    case world::Termination::kNone:
      return "none";
    case world::Termination::kRobotWall:
      return "robot_wall";
    case world::Termination::kBallInGoal:
      return "ball_in_goal";
    case world::Termination::kNumericError:
      return "numeric_error";
  }
  return "none";
}

world::MotorCommand CheckedCommand(int left, int right) {
  if (left < 0 || left >= world::kNumSpeedLevels || right < 0 || right >= world::kNumSpeedLevels)
    throw InputError("", 0,
                     left < 0 || left >= world::kNumSpeedLevels ? "left_level" : "right_level",
                     "speed levels are indices 0..7, got (" + std::to_string(left) + ", " +
                         std::to_string(right) + ")");
  return {left, right};
}

world::TrialStart MakeStart(const std::vector<double>& robot,
                            std::optional<std::vector<double>> ball) {
  if (robot.size() != 3) throw InputError("", 0, "robot", "must be (x_m, y_m, theta_rad)");
  world::TrialStart s;
  s.robot = {robot[0], robot[1], robot[2]};
  s.has_ball = ball.has_value();
  if (ball) {
    if (ball->size() != 2) throw InputError("", 0, "ball", "must be (x_m, y_m) or None");
    s.ball = {(*ball)[0], (*ball)[1]};
  }
  for (double v : robot)
    if (!std::isfinite(v)) throw InputError("", 0, "robot", "must be finite");
  return s;
}

/// evoball.Backend.
struct PyBackend {
  PyBackend(const Config& config, const std::string& backend)
      : setup(ReadRobotSetup(config.source, backend)),
        episode(setup.factory, setup.config.world, setup.config.task.fitness) {
    episode.Reset(setup.config.task.trials.starts.front(), tasks::TrialSeed(setup.seed, 0, 0, 0));
  }
  RobotSetup setup;
  Episode episode;
};

PyObservation Snapshot(const Episode& e, double reward) {
  return {e.observation(), reward, e.fitness(), e.terminated(), e.truncated()};
}

world::TrialStart StartArgument(const RobotSetup& setup, const py::object& start) {
  const auto& starts = setup.config.task.trials.starts;
  if (start.is_none()) return starts.front();
  if (py::isinstance<world::TrialStart>(start)) return start.cast<world::TrialStart>();
  if (py::isinstance<py::int_>(start)) {
    const int i = start.cast<int>();
    if (i < 0 || i >= static_cast<int>(starts.size()))
      throw InputError("", 0, "start",
                       "start index " + std::to_string(i) + " is not in [0, " +
                           std::to_string(starts.size()) + ") (the config's trials.starts)");
    return starts[static_cast<std::size_t>(i)];
  }
  throw InputError("", 0, "start",
                   "must be None, an index into the config's starts or a TrialStart");
}

/// evoball.VectorBackend.
struct PyVectorBackend {
  PyVectorBackend(const Config& config, int n, const std::string& backend, int threads)
      : setup(ReadRobotSetup(config.source, backend)) {
    if (n < 1 || n > 1000000) throw InputError("", 0, "n", "must be in [1, 1000000]");
    CheckThreadCount(threads, "threads");
    episodes = std::make_shared<VectorEpisodes>(setup.factory, setup.config.world,
                                                setup.config.task.fitness,
                                                setup.config.task.trials.starts, n, threads);
    commands.assign(2 * static_cast<std::size_t>(n), 3);
    views = MakeViews();
  }

  // Read-only arrays over the episodes' buffers, made once (the buffers never move). Their
  // base owns a reference to the episodes, not to this object, so there is no cycle.
  py::dict MakeViews() {
    auto* owner = new std::shared_ptr<VectorEpisodes>(episodes);
    py::capsule base(owner,
                     [](void* p) { delete static_cast<std::shared_ptr<VectorEpisodes>*>(p); });
    VectorBuffers& b = episodes->mutable_buffers();
    const auto n = static_cast<py::ssize_t>(episodes->size());
    py::dict d;
    d["ir"] = ReadOnlyView(b.ir.data(), {n, world::kNumIr}, base);
    d["sensors"] = ReadOnlyView(b.sensors.data(), {n, 3}, base);
    d["robot"] = ReadOnlyView(b.robot.data(), {n, 3}, base);
    d["ball"] = ReadOnlyView(b.ball.data(), {n, 2}, base);
    d["reward"] = ReadOnlyView(b.reward.data(), {n}, base);
    d["fitness"] = ReadOnlyView(b.fitness.data(), {n}, base);
    d["terminated"] = ReadOnlyView(reinterpret_cast<bool*>(b.terminated.data()), {n}, base);
    d["truncated"] = ReadOnlyView(reinterpret_cast<bool*>(b.truncated.data()), {n}, base);
    d["contacts"] = ReadOnlyView(reinterpret_cast<bool*>(b.contacts.data()), {n, 4}, base);
    d["steps"] = ReadOnlyView(b.steps.data(), {n}, base);
    d["episode"] = ReadOnlyView(b.episode.data(), {n}, base);
    return d;
  }

  RobotSetup setup;
  std::shared_ptr<VectorEpisodes> episodes;
  std::vector<std::int32_t> commands;
  py::dict views;
  std::mutex mutex;
};

// A new dict of the (shared) views: callers may change their dict without affecting others.
py::dict Arrays(PyVectorBackend& v) { return py::dict(v.views); }

}  // namespace

void BindBackends(py::module_& m) {
  py::class_<world::TrialStart>(m, "TrialStart",
                                "A trial's start: robot pose (x m, y m, theta rad), ball centre "
                                "(x m, y m) or None for no ball.")
      .def(py::init(&MakeStart), py::arg("robot"), py::arg("ball") = py::none())
      .def_property_readonly(
          "robot",
          [](const world::TrialStart& s) {
            return py::make_tuple(s.robot.x, s.robot.y, s.robot.theta);
          },
          "Robot pose (x m, y m, theta rad).")
      .def_property_readonly(
          "ball",
          [](const world::TrialStart& s) -> py::object {
            if (!s.has_ball) return py::none();
            return py::make_tuple(s.ball.x(), s.ball.y());
          },
          "Ball centre (x m, y m), or None.")
      .def("__repr__", [](const world::TrialStart& s) {
        return "TrialStart(robot=(" + std::to_string(s.robot.x) + ", " + std::to_string(s.robot.y) +
               ", " + std::to_string(s.robot.theta) + "), ball=" +
               (s.has_ball
                    ? "(" + std::to_string(s.ball.x()) + ", " + std::to_string(s.ball.y()) + ")"
                    : std::string("None")) +
               ")";
      });

  py::class_<PyObservation>(m, "Observation",
                            "What the robot and an observer see after a reset or step, with the "
                            "task's reward (fitness gained in the step) and end flags.")
      .def_property_readonly(
          "step", [](const PyObservation& o) { return o.obs.step; }, "Control steps since reset.")
      .def_property_readonly(
          "ir",
          [](const PyObservation& o) {
            py::array_t<float> a(world::kNumIr);
            float* p = a.mutable_data();
            for (int i = 0; i < world::kNumIr; ++i) p[i] = static_cast<float>(o.obs.ir[i]);
            return a;
          },
          "The 8 IR readings, float32 in [0, 1] (0 left, 2-3 front, 5 right, 6-7 back).")
      .def_property_readonly(
          "ball_detector", [](const PyObservation& o) { return o.obs.sensors.ball_detector; },
          "Ball detector: 1 when it fires, else 0.")
      .def_property_readonly(
          "goal_detector", [](const PyObservation& o) { return o.obs.sensors.goal_detector; },
          "Goal detector: 1 when it fires, else 0.")
      .def_property_readonly(
          "ball_position", [](const PyObservation& o) { return o.obs.sensors.ball_position; },
          "Ball-position sensor in [0, 1] (0.5 when none).")
      .def_property_readonly(
          "robot",
          [](const PyObservation& o) {
            return py::make_tuple(o.obs.robot.x, o.obs.robot.y, o.obs.robot.theta);
          },
          "Robot pose (x m, y m, theta rad).")
      .def_property_readonly(
          "ball",
          [](const PyObservation& o) { return py::make_tuple(o.obs.ball.x(), o.obs.ball.y()); },
          "Ball centre (x m, y m).")
      .def_property_readonly(
          "ball_velocity",
          [](const PyObservation& o) {
            return py::make_tuple(o.obs.ball_velocity.x(), o.obs.ball_velocity.y());
          },
          "Ball velocity (m/s, m/s).")
      .def_property_readonly(
          "has_ball", [](const PyObservation& o) { return o.obs.has_ball; },
          "Whether there is a ball.")
      .def_property_readonly(
          "command",
          [](const PyObservation& o) {
            return py::make_tuple(o.obs.command.left, o.obs.command.right);
          },
          "The (left, right) levels applied in the last step.")
      .def_property_readonly(
          "contacts",
          [](const PyObservation& o) {
            py::dict d;
            d["robot_wall"] = o.obs.contacts.robot_wall;
            d["robot_ball"] = o.obs.contacts.robot_ball;
            d["ball_wall"] = o.obs.contacts.ball_wall;
            d["ball_in_goal"] = o.obs.contacts.ball_in_goal;
            return d;
          },
          "Contacts in the last step: robot_wall, robot_ball, ball_wall, ball_in_goal (bools).")
      .def_property_readonly(
          "termination", [](const PyObservation& o) { return TerminationName(o.obs.termination); },
          "The backend's end reason: none, robot_wall, ball_in_goal or numeric_error.")
      .def_readonly("reward", &PyObservation::reward, "Fitness gained in the last step.")
      .def_readonly("fitness", &PyObservation::fitness, "The trial's fitness so far.")
      .def_readonly("terminated", &PyObservation::terminated,
                    "The trial ended by the task (goal reached, wall hit, backend termination).")
      .def_readonly("truncated", &PyObservation::truncated,
                    "The trial ran out of time (T control steps).");

  py::class_<PyBackend>(m, "Backend",
                        "One simulated robot and ball of a robot-task config, stepped from Python.")
      .def(py::init<const Config&, const std::string&>(), py::arg("config"),
           py::arg("backend") = "",
           "Builds the config's backend ('lut' or 'bullet' overrides the config's `backend:`).")
      .def(
          "reset",
          [](PyBackend& b, const py::object& start, std::optional<std::uint64_t> seed) {
            b.episode.Reset(StartArgument(b.setup, start),
                            seed ? *seed : tasks::TrialSeed(b.setup.seed, 0, 0, 0));
            return Snapshot(b.episode, 0.0);
          },
          py::arg("start") = py::none(), py::arg("seed") = py::none(),
          "Starts a trial from start (None: the config's first start; an index into starts; a "
          "TrialStart) with this trial seed (None: trial_seed(config seed, 0, 0, 0)). Returns the "
          "initial Observation.")
      .def(
          "step",
          [](PyBackend& b, int left, int right) {
            const double reward = b.episode.Step(CheckedCommand(left, right));
            return Snapshot(b.episode, reward);
          },
          py::arg("left_level"), py::arg("right_level"),
          "Applies wheel speed levels (indices 0..7 into speed_levels) for one control step "
          "(control_step_s) and returns the Observation.")
      .def_property_readonly(
          "observation", [](const PyBackend& b) { return Snapshot(b.episode, 0.0); },
          "The observation after the last reset or step (reward 0).")
      .def_property_readonly(
          "name", [](PyBackend& b) { return std::string(b.episode.backend().name()); },
          "The backend's name: lut or bullet.")
      .def_property_readonly(
          "starts", [](const PyBackend& b) { return b.setup.config.task.trials.starts; },
          "The config's start states (trials.starts), as TrialStart.")
      .def_property_readonly(
          "max_steps", [](const PyBackend& b) { return b.setup.config.task.fitness.steps; },
          "T, the control steps of a trial.")
      .def_property_readonly(
          "control_step_s",
          [](const PyBackend& b) { return b.setup.config.world.robot.control_step_s; },
          "Duration of a control step, s.")
      .def_property_readonly(
          "speed_levels_mps",
          [](const PyBackend& b) {
            std::vector<double> v;
            for (int i = 0; i < world::kNumSpeedLevels; ++i)
              v.push_back(b.setup.config.world.robot.LevelSpeed(i));
            return v;
          },
          "Wheel speed of each level index 0..7, m/s.")
      .def_property_readonly(
          "task", [](const PyBackend& b) { return std::string(b.setup.config.kind.name); },
          "The config's task name.")
      .def_property_readonly(
          "module",
          [](const PyBackend& b) {
            return std::string(tasks::ModuleName(b.setup.config.kind.module));
          },
          "The evolved module of the task (the controller language).")
      .def_property_readonly(
          "seed", [](const PyBackend& b) { return b.setup.seed; }, "The config's run seed.");

  py::class_<PyVectorBackend>(
      m, "VectorBackend",
      "n backends of a robot-task config stepped together in C++ (without the GIL, over a thread "
      "pool), with per-slot seeds and starts and next-step auto-reset: a slot whose trial ended "
      "is reset by the following step (its command ignored, reward 0).")
      .def(py::init<const Config&, int, const std::string&, int>(), py::arg("config"), py::arg("n"),
           py::arg("backend") = "", py::arg("threads") = 1,
           "n slots; backend 'lut' or 'bullet' overrides the config's; threads workers (results "
           "do not depend on it).")
      .def(
          "reset",
          [](PyVectorBackend& v, const py::object& seeds, const py::object& starts) {
            const int n = v.episodes->size();
            std::vector<std::uint64_t> s(static_cast<std::size_t>(n));
            std::vector<std::int32_t> st(static_cast<std::size_t>(n));
            if (seeds.is_none() || py::isinstance<py::int_>(seeds)) {
              const std::uint64_t base =
                  seeds.is_none() ? v.setup.seed : seeds.cast<std::uint64_t>();
              for (int i = 0; i < n; ++i)
                s[static_cast<std::size_t>(i)] =
                    tasks::TrialSeed(base, 0, 0, static_cast<std::uint64_t>(i));
            } else {
              const auto list = seeds.cast<std::vector<std::uint64_t>>();
              if (static_cast<int>(list.size()) != n)
                throw InputError("", 0, "seeds",
                                 "needs one seed per slot (" + std::to_string(n) + ")");
              s = list;
            }
            const int num_starts = static_cast<int>(v.episodes->starts().size());
            if (starts.is_none()) {
              for (int i = 0; i < n; ++i) st[static_cast<std::size_t>(i)] = i % num_starts;
            } else {
              const auto list = starts.cast<std::vector<std::int32_t>>();
              if (static_cast<int>(list.size()) != n)
                throw InputError("", 0, "starts",
                                 "needs one start index per slot (" + std::to_string(n) + ")");
              st = list;
            }
            {
              py::gil_scoped_release release;  // before the lock: another thread may hold it
              std::lock_guard<std::mutex> lock(v.mutex);
              v.episodes->Reset(s, st);
            }
            return Arrays(v);
          },
          py::arg("seeds") = py::none(), py::arg("starts") = py::none(),
          "Resets every slot. seeds: n trial seeds, or an int base B (slot i gets "
          "trial_seed(B, 0, 0, i)), or None (B = the config's seed). starts: n indices into the "
          "config's trials.starts, or None (slot i gets start i mod len(starts)). Returns the "
          "arrays dict (see step).")
      .def(
          "step",
          [](PyVectorBackend& v, const py::array& commands) {
            const auto n = static_cast<py::ssize_t>(v.episodes->size());
            if (commands.ndim() != 2 || commands.shape(0) != n || commands.shape(1) != 2)
              throw InputError(
                  "", 0, "commands",
                  "must have shape (" + std::to_string(n) + ", 2) (left, right level per slot)");
            const char kind = commands.dtype().kind();
            if (kind != 'i' && kind != 'u')
              throw InputError(
                  "", 0, "commands",
                  std::string("must be an integer array of level indices 0..7, got dtype kind '") +
                      kind + "'");
            const auto c =
                py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>::ensure(
                    commands);
            const std::int32_t* p = c.data();
            for (py::ssize_t i = 0; i < 2 * n; ++i)
              if (p[i] < 0 || p[i] >= world::kNumSpeedLevels)
                throw InputError("", 0, "commands",
                                 "slot " + std::to_string(i / 2) + ": level " +
                                     std::to_string(p[i]) + " is not in 0..7");
            {
              py::gil_scoped_release release;  // before the lock: another thread may hold it
              std::lock_guard<std::mutex> lock(v.mutex);
              std::copy(p, p + 2 * n, v.commands.begin());
              v.episodes->Step(v.commands);
            }
            return Arrays(v);
          },
          py::arg("commands"),
          "One control step of every slot. commands: integer array (n, 2) of (left, right) level "
          "indices 0..7. Returns a dict of read-only arrays that the next call overwrites (copy "
          "to keep): ir (n, 8) float32, sensors (n, 3) float32 (ball detector, goal detector, "
          "ball position), robot (n, 3) float64 (x m, y m, theta rad), ball (n, 2) float64 m, "
          "reward (n,) float64 (fitness gained), fitness (n,) float64 (trial so far), terminated "
          "and truncated (n,) bool, contacts (n, 4) bool (robot-wall, robot-ball, ball-wall, "
          "ball-in-goal), steps (n,) int32, episode (n,) int64.")
      .def_property_readonly(
          "n", [](const PyVectorBackend& v) { return v.episodes->size(); }, "Number of slots.")
      .def_property_readonly(
          "starts", [](const PyVectorBackend& v) { return v.episodes->starts(); },
          "The config's start states.")
      .def_property_readonly(
          "max_steps", [](const PyVectorBackend& v) { return v.setup.config.task.fitness.steps; },
          "T, the control steps of a trial.")
      .def_property_readonly(
          "seed", [](const PyVectorBackend& v) { return v.setup.seed; }, "The config's run seed.")
      .def_property_readonly(
          "module",
          [](const PyVectorBackend& v) {
            return std::string(tasks::ModuleName(v.setup.config.kind.module));
          },
          "The evolved module of the task.");
}

}  // namespace evoball::python
