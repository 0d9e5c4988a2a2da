// evoball.Camera: the rendered K213 line camera (render/line_camera.h) from a config's
// `world:`, `camera:` and `sensors:` sections, frames as uint8 numpy arrays.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "python/bindings.h"
#include "render/factory.h"
#include "render/line_camera.h"

namespace evoball::python {
namespace {

/// The frame noise stream of seed, as `evoball render --seed` draws it ("REND").
constexpr std::uint64_t kRenderKey = 0x52454e44ULL;
/// Poses over a spinning control step, as `evoball render --spin-dps` uses.
constexpr int kSpinSubsteps = 21;
/// Frames rendered between checks for Ctrl-C.
constexpr py::ssize_t kFramesPerChunk = 256;

struct PyCamera {
  explicit PyCamera(const Config* config)
      : setup(ReadCameraSetup(config ? &config->source : nullptr)) {
    setenv("LP_NUM_THREADS", "0", 0);  // llvmpipe on the calling thread: fastest for tiny images
    camera = render::MakeLineCamera(setup.camera, setup.world, setup.appearance);
  }
  CameraSetup setup;
  std::unique_ptr<render::LineCamera> camera;
  std::mutex mutex;
  render::Frame frame;
  std::vector<world::Substep> substeps;
};

void CheckFinite(const double* v, int n, const char* key) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) throw InputError("", 0, key, "must be finite");
}

// Renders one frame into cam.frame (camera mutex held, GIL released).
void RenderOne(PyCamera& cam, const Pose2& robot, const Vec2* ball, double spin_dps, double light,
               std::uint64_t seed) {
  render::Lighting lighting;
  lighting.level = light;
  Rng rng = Rng::Derive(seed, {kRenderKey});
  if (spin_dps != 0.0) {
    cam.substeps = render::SpinSubsteps(robot, ball ? *ball : Vec2(0.0, 0.0), spin_dps,
                                        cam.setup.world.robot.control_step_s, kSpinSubsteps);
    cam.camera->RenderMotion(cam.substeps, ball != nullptr, lighting, rng, &cam.frame);
  } else {
    cam.camera->Render(robot, ball, lighting, rng, &cam.frame);
  }
}

double LightArgument(const PyCamera& cam, std::optional<double> light) {
  const double l = light ? *light : cam.setup.light_level;
  if (!(l > 0.0 && l <= 100.0))
    throw InputError("", 0, "light", "light level must be in (0, 100], got " + std::to_string(l));
  return l;
}

}  // namespace

void BindCamera(py::module_& m) {
  py::class_<PyCamera>(m, "Camera",
                       "The rendered K213 line camera (OSMesa or EGL, off-screen) of a config.")
      .def(py::init([](const Config* config) { return std::make_unique<PyCamera>(config); }),
           py::arg("config") = py::none(),
           "Reads the config's world:, camera: and sensors: (appearance, light_level) sections "
           "(None: the defaults). Raises RenderUnavailable when no GL context can be made.")
      .def(
          "render",
          [](PyCamera& cam, const std::vector<double>& robot_pose,
             std::optional<std::vector<double>> ball_xy, double spin_dps,
             std::optional<double> light, std::uint64_t seed) {
            if (robot_pose.size() != 3)
              throw InputError("", 0, "robot_pose", "must be (x_m, y_m, theta_rad)");
            CheckFinite(robot_pose.data(), 3, "robot_pose");
            Vec2 ball(0.0, 0.0);
            if (ball_xy) {
              if (ball_xy->size() != 2)
                throw InputError("", 0, "ball_xy", "must be (x_m, y_m) or None");
              CheckFinite(ball_xy->data(), 2, "ball_xy");
              ball = {(*ball_xy)[0], (*ball_xy)[1]};
            }
            if (!std::isfinite(spin_dps)) throw InputError("", 0, "spin_dps", "must be finite");
            const double l = LightArgument(cam, light);
            const Pose2 pose{robot_pose[0], robot_pose[1], robot_pose[2]};
            py::array_t<std::uint8_t> out;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(cam.mutex);
              RenderOne(cam, pose, ball_xy ? &ball : nullptr, spin_dps, l, seed);
            }
            out = py::array_t<std::uint8_t>(static_cast<py::ssize_t>(cam.frame.pixels.size()));
            std::copy(cam.frame.pixels.begin(), cam.frame.pixels.end(), out.mutable_data());
            return out;
          },
          py::arg("robot_pose"), py::arg("ball_xy") = py::none(), py::arg("spin_dps") = 0.0,
          py::arg("light") = py::none(), py::arg("seed") = 1,
          "One frame from robot_pose (x m, y m, theta rad) with the ball at ball_xy (m; None: no "
          "ball), spinning in place at spin_dps (degrees/s, motion blur over a control step), "
          "global light level light (None: the config's sensors.light_level), temporal noise "
          "from seed (as `evoball render --seed`). Returns uint8 grey levels, shape (pixels,).")
      .def(
          "render_batch",
          [](PyCamera& cam,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& poses,
             const py::object& balls, double spin_dps, std::optional<double> light,
             const py::object& seeds) {
            if (poses.ndim() != 2 || poses.shape(1) != 3)
              throw InputError("", 0, "poses", "must have shape (m, 3): x m, y m, theta rad");
            const py::ssize_t count = poses.shape(0);
            CheckFinite(poses.data(), static_cast<int>(3 * count), "poses");
            std::vector<double> ball_values;
            if (!balls.is_none()) {
              const auto b =
                  py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(balls);
              if (!b || b.ndim() != 2 || b.shape(0) != count || b.shape(1) != 2)
                throw InputError("", 0, "balls", "must be None or have shape (m, 2): x m, y m");
              ball_values.assign(b.data(), b.data() + 2 * count);
              CheckFinite(ball_values.data(), static_cast<int>(2 * count), "balls");
            }
            std::vector<std::uint64_t> seed_values(static_cast<std::size_t>(count));
            if (seeds.is_none() || py::isinstance<py::int_>(seeds)) {
              const std::uint64_t base = seeds.is_none() ? 1 : seeds.cast<std::uint64_t>();
              for (py::ssize_t i = 0; i < count; ++i)
                seed_values[static_cast<std::size_t>(i)] = base + static_cast<std::uint64_t>(i);
            } else {
              seed_values = seeds.cast<std::vector<std::uint64_t>>();
              if (static_cast<py::ssize_t>(seed_values.size()) != count)
                throw InputError("", 0, "seeds", "needs one seed per pose");
            }
            if (!std::isfinite(spin_dps)) throw InputError("", 0, "spin_dps", "must be finite");
            const double l = LightArgument(cam, light);
            const int pixels = cam.setup.camera.output_pixels;
            py::array_t<std::uint8_t> out({count, static_cast<py::ssize_t>(pixels)});
            std::uint8_t* dst = out.mutable_data();
            const double* p = poses.data();
            // chunks without the GIL; Ctrl-C is noticed between them
            for (py::ssize_t begin = 0; begin < count; begin += kFramesPerChunk) {
              const py::ssize_t end = std::min(count, begin + kFramesPerChunk);
              {
                py::gil_scoped_release release;
                std::lock_guard<std::mutex> lock(cam.mutex);
                for (py::ssize_t i = begin; i < end; ++i) {
                  const Pose2 pose{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
                  const Vec2 ball = ball_values.empty()
                                        ? Vec2(0.0, 0.0)
                                        : Vec2(ball_values[2 * i], ball_values[2 * i + 1]);
                  RenderOne(cam, pose, ball_values.empty() ? nullptr : &ball, spin_dps, l,
                            seed_values[static_cast<std::size_t>(i)]);
                  std::copy(cam.frame.pixels.begin(), cam.frame.pixels.end(), dst + i * pixels);
                }
              }
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
            return out;
          },
          py::arg("poses"), py::arg("balls") = py::none(), py::arg("spin_dps") = 0.0,
          py::arg("light") = py::none(), py::arg("seeds") = py::none(),
          "Frames for many poses at once, without the GIL: poses (m, 3) (x m, y m, theta rad), "
          "balls (m, 2) m or None, seeds: m ints, or an int base B (frame i gets B + i), or None "
          "(B = 1). Row i equals render(poses[i], balls[i], spin_dps, light, seed=seeds[i]). "
          "Returns uint8 (m, pixels).")
      .def_property_readonly(
          "pixels", [](const PyCamera& c) { return c.setup.camera.output_pixels; },
          "Output pixels per frame (64, 32 or 16).")
      .def_property_readonly(
          "fov_deg", [](const PyCamera& c) { return c.setup.world.robot.camera_fov_deg; },
          "Horizontal field of view, degrees.")
      .def_property_readonly(
          "gl", [](const PyCamera& c) { return std::string(c.camera->name()); },
          "The GL implementation rendering it: osmesa or egl.");
}

}  // namespace evoball::python
