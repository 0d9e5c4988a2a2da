// The bullet backend: the floor, the four walls, the Khepera and the tennis ball as Bullet rigid
// bodies. Bullet computes the contacts and the ball's motion; the robot's motion comes from the
// measured odometry (a force-limited velocity servo pulls the body onto the arc sampled from the
// odometry table) and its IR readings from the measured IR tables. Model, parameters and
// determinism: docs/bullet.md.

#include "sim/bullet/bullet_backend.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/fast_normal.h"
#include "core/rng.h"
#include "world/ir_model.h"
#include "world/odometry_model.h"
#include "world/turn_limit.h"

namespace evoball::sim {
namespace {

constexpr double kGravity = 9.81;             // m/s^2
constexpr double kWallThickness = 0.05;       // m, walls are boxes outside the pitch
constexpr double kFloorThickness = 0.05;      // m, the floor is a box below z = 0
constexpr double kShapeMargin = 0.0005;       // collision margin of boxes and cylinder, m
constexpr double kRobotLift = 0.002;          // the robot body floats this far above the floor, m
constexpr double kOnFloorTolerance = 0.0005;  // ball centre within r + this is on the floor, m
// The ball starts this far into the floor so that its first contact is processed at once (a
// contact with a positive distance is not, with contact processing threshold 0), m.
constexpr double kBallStartSink = 1e-6;
constexpr int kMaxProxies = 16;  // broadphase handles (7 bodies: floor, 4 walls, robot, ball)
// The robot's contact processing threshold: robot-wall contacts up to this far ahead are
// solved speculatively, m.
constexpr double kRobotSpeculativeDistance = 0.001;

// What a collision object is (its user index).
enum BodyKind : int { kFloor = 1, kWall = 2, kGoalWall = 3, kRobot = 4, kBall = 5 };

// Collision groups (above Bullet's predefined filter bits).
constexpr int kGroupStatic = 1 << 6;
constexpr int kGroupRobot = 1 << 7;
constexpr int kGroupBall = 1 << 8;
constexpr int kGroupFloor = 1 << 9;

bool Finite(const btVector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

double Yaw(const btTransform& t) { return std::atan2(t.getBasis()[1][0], t.getBasis()[0][0]); }

// The motion along a constant-curvature arc of length s (m) turning by w (rad), robot frame.
Pose2 ArcLocal(double s, double w) { return world::ArcFromLengthAndTurn(s, w); }

// Arc length of a motion produced by the arc model (inverse of ArcLocal), m.
double ArcLength(const Pose2& motion) {
  const double w = motion.theta;
  if (std::abs(w) < 1e-4) return motion.x / (1.0 - w * w / 6.0 + w * w * w * w / 120.0);
  const double s = std::sin(w);
  if (std::abs(s) < 1e-9) return 0.0;
  return motion.x * w / s;
}

}  // namespace

struct BulletBackend::Impl {
  BulletParams params;
  std::shared_ptr<const world::RobotModel> model;
  int substeps_per_step = 48;
  double dt = 0.2 / 48;

  // Shapes persist for the backend's life; the world keeps its arrays warm across trials.
  std::unique_ptr<btBoxShape> floor_shape, wall_x_shape, wall_y_shape;
  std::unique_ptr<btConvexInternalShape> robot_shape;
  std::unique_ptr<btSphereShape> ball_shape;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btSimpleBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;
  // Bodies in the order they were added (removed in reverse so that broadphase handles, and so
  // pair order, come back identical on the next Reset).
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  btRigidBody* robot = nullptr;
  btRigidBody* ball = nullptr;

  std::unique_ptr<world::VirtualSensorModel> sensors;
  Rng motion_rng, ir_rng, sensor_rng;
  world::Observation obs;
  std::vector<world::Substep> subs;
  std::vector<Vec2> sub_ball_v;
  int num_subs = 0;
  BulletStats stats;

  // The servo's reference for the current step: the sampled arc from the step's start pose.
  Pose2 step_start;
  double arc_length_m = 0.0;  // along the arc over the whole step
  double arc_turn_rad = 0.0;  // heading change over the whole step
  double t_in_step = 0.0;     // time of the current substep's start, s
  double step_s = 0.2;
  bool ball_on_floor = true;

  Impl(const BulletParams& p, std::shared_ptr<const world::RobotModel> m)
      : params(p), model(std::move(m)) {}

  ~Impl() {
    RemoveBodies();
    DestroyWorld();
  }

  const world::WorldParams& wp() const { return model->params; }

  void BuildShapes() {
    const auto& pitch = wp().pitch;
    const double t = kWallThickness, h = pitch.wall_height_m;
    floor_shape = std::make_unique<btBoxShape>(btVector3(
        0.5 * pitch.length_m + 2 * t, 0.5 * pitch.width_m + 2 * t, 0.5 * kFloorThickness));
    wall_x_shape =
        std::make_unique<btBoxShape>(btVector3(0.5 * t, 0.5 * pitch.width_m + t, 0.5 * h));
    wall_y_shape =
        std::make_unique<btBoxShape>(btVector3(0.5 * pitch.length_m + t, 0.5 * t, 0.5 * h));
    const auto& r = wp().robot;
    if (params.robot_shape == RobotShape::kCylinder)
      robot_shape =
          std::make_unique<btCylinderShapeZ>(btVector3(r.radius_m, r.radius_m, 0.5 * r.height_m));
    else
      robot_shape = std::make_unique<btSphereShape>(r.radius_m);
    ball_shape = std::make_unique<btSphereShape>(wp().ball.radius_m);
    floor_shape->setMargin(kShapeMargin);
    wall_x_shape->setMargin(kShapeMargin);
    wall_y_shape->setMargin(kShapeMargin);
    if (params.robot_shape == RobotShape::kCylinder) robot_shape->setMargin(kShapeMargin);
  }

  void BuildWorld() {
    if (!config) {
      btDefaultCollisionConstructionInfo info;
      info.m_defaultMaxPersistentManifoldPoolSize = 64;
      info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
      config = std::make_unique<btDefaultCollisionConfiguration>(info);
    }
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    broadphase = std::make_unique<btSimpleBroadphase>(kMaxProxies);
    solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    dynamics = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                         solver.get(), config.get());
    dynamics->setGravity(btVector3(0, 0, -kGravity));
    dynamics->setForceUpdateAllAabbs(false);
    btContactSolverInfo& si = dynamics->getSolverInfo();
    si.m_numIterations = params.solver_iterations;
    si.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    si.m_splitImpulse = 1;
    si.m_splitImpulsePenetrationThreshold = params.split_impulse_threshold_m;
    si.m_restitutionVelocityThreshold = params.restitution_threshold_mps;
    dynamics->setInternalTickCallback(&Impl::PreTick, this, true);
  }

  void DestroyWorld() {
    dynamics.reset();
    solver.reset();
    broadphase.reset();
    dispatcher.reset();
  }

  void RemoveBodies() {
    for (auto it = bodies.rbegin(); it != bodies.rend(); ++it)
      if (dynamics) dynamics->removeRigidBody(it->get());
    bodies.clear();
    robot = ball = nullptr;
  }

  btRigidBody* AddStatic(btCollisionShape* shape, const btVector3& centre, int kind, int group,
                         int mask, double friction, double restitution) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(centre);
    info.m_friction = friction;
    info.m_restitution = restitution;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(kind);
    dynamics->addRigidBody(body.get(), group, mask);
    bodies.push_back(std::move(body));
    return bodies.back().get();
  }

  void AddBodies(const world::TrialStart& start) {
    const auto& pitch = wp().pitch;
    const double L = pitch.length_m, W = pitch.width_m, t = kWallThickness;
    const double h = pitch.wall_height_m;
    const int static_mask = kGroupRobot | kGroupBall;
    // Friction and restitution combine as products in Bullet; the ball carries 1 so that each
    // pair with the ball gets exactly the configured value (docs/bullet.md).
    AddStatic(floor_shape.get(), btVector3(0.5 * L, 0.5 * W, -0.5 * kFloorThickness), kFloor,
              kGroupFloor, kGroupBall, params.ball_floor_friction, 0.0);
    AddStatic(wall_x_shape.get(), btVector3(-0.5 * t, 0.5 * W, 0.5 * h), kWall, kGroupStatic,
              static_mask, params.ball_wall_friction, params.ball_wall_restitution);
    AddStatic(wall_x_shape.get(), btVector3(L + 0.5 * t, 0.5 * W, 0.5 * h), kGoalWall, kGroupStatic,
              static_mask, params.ball_wall_friction, params.ball_wall_restitution);
    AddStatic(wall_y_shape.get(), btVector3(0.5 * L, -0.5 * t, 0.5 * h), kWall, kGroupStatic,
              static_mask, params.ball_wall_friction, params.ball_wall_restitution);
    AddStatic(wall_y_shape.get(), btVector3(0.5 * L, W + 0.5 * t, 0.5 * h), kWall, kGroupStatic,
              static_mask, params.ball_wall_friction, params.ball_wall_restitution);

    const auto& rp = wp().robot;
    {
      // A solid cylinder's inertia whatever the collision shape (only z turns).
      const double r2 = rp.radius_m * rp.radius_m, h2 = rp.height_m * rp.height_m;
      const btVector3 inertia(rp.mass_kg * (3 * r2 + h2) / 12, rp.mass_kg * (3 * r2 + h2) / 12,
                              0.5 * rp.mass_kg * r2);
      btRigidBody::btRigidBodyConstructionInfo info(rp.mass_kg, nullptr, robot_shape.get(),
                                                    inertia);
      info.m_startWorldTransform.setIdentity();
      info.m_startWorldTransform.setOrigin(btVector3(start.robot.x, start.robot.y,
                                                     params.robot_shape == RobotShape::kCylinder
                                                         ? kRobotLift + 0.5 * rp.height_m
                                                         : wp().ball.radius_m));
      info.m_startWorldTransform.setRotation(btQuaternion(btVector3(0, 0, 1), start.robot.theta));
      // Products with the ball's 1 give the configured ball-robot values; robot-wall contacts
      // (physics mode) get ball_robot * ball_wall.
      info.m_friction = params.ball_robot_friction;
      info.m_restitution = params.ball_robot_restitution;
      auto body = std::make_unique<btRigidBody>(info);
      body->setUserIndex(kRobot);
      body->setLinearFactor(btVector3(1, 1, 0));
      body->setAngularFactor(btVector3(0, 0, 1));
      body->setActivationState(DISABLE_DEACTIVATION);
      // Speculative robot-wall contacts (up to 1 mm ahead) stop the robot exactly at a wall;
      // pairs with the ball take the ball's 0 (the smaller wins), which keeps its rebounds.
      body->setContactProcessingThreshold(kRobotSpeculativeDistance);
      dynamics->addRigidBody(body.get(), kGroupRobot, kGroupStatic | kGroupBall);
      robot = body.get();
      bodies.push_back(std::move(body));
    }
    if (start.has_ball) {
      const auto& bp = wp().ball;
      const double I = params.ball_inertia_factor * bp.mass_kg * bp.radius_m * bp.radius_m;
      btRigidBody::btRigidBodyConstructionInfo info(bp.mass_kg, nullptr, ball_shape.get(),
                                                    btVector3(I, I, I));
      info.m_startWorldTransform.setIdentity();
      info.m_startWorldTransform.setOrigin(
          btVector3(start.ball.x(), start.ball.y(), bp.radius_m - kBallStartSink));
      info.m_friction = 1.0;
      info.m_restitution = 1.0;
      auto body = std::make_unique<btRigidBody>(info);
      body->setUserIndex(kBall);
      body->setActivationState(DISABLE_DEACTIVATION);
      body->setContactProcessingThreshold(0.0);
      dynamics->addRigidBody(body.get(), kGroupBall, kGroupStatic | kGroupRobot | kGroupFloor);
      ball = body.get();
      bodies.push_back(std::move(body));
    }
  }

  // The servo's reference pose at time t (s) into the step.
  Pose2 Reference(double t) const {
    const double f = t / step_s;
    return step_start.Compose(ArcLocal(f * arc_length_m, f * arc_turn_rad));
  }

  static void PreTick(btDynamicsWorld* world, btScalar time_step) {
    static_cast<Impl*>(world->getWorldUserInfo())->ApplyForces(time_step);
  }

  // Every substep: the force/torque-limited servo drives the robot onto the sampled arc, and
  // the floor's rolling and spin resistance act on the ball.
  void ApplyForces(double h) {
    const btTransform& tr = robot->getWorldTransform();
    const double x = tr.getOrigin().x(), y = tr.getOrigin().y(), th = Yaw(tr);
    const double v_ff = arc_length_m / step_s, w_ff = arc_turn_rad / step_s;
    const Pose2 ref = Reference(t_in_step + h);
    const double th_mid = step_start.theta + w_ff * (t_in_step + 0.5 * h);
    const double vfx = v_ff * std::cos(th_mid), vfy = v_ff * std::sin(th_mid);
    const double tau = std::max(params.servo_tau_s, h);
    const double vdx = vfx + (ref.x - (x + vfx * h)) / tau;
    const double vdy = vfy + (ref.y - (y + vfy * h)) / tau;
    const double wd = w_ff + (WrapAngle(ref.theta - th) - w_ff * h) / tau;
    const btVector3& v = robot->getLinearVelocity();
    const double m = wp().robot.mass_kg;
    double fx = m * (vdx - v.x()) / h, fy = m * (vdy - v.y()) / h;
    const double f = std::hypot(fx, fy);
    if (f > params.servo_max_force_n) {
      fx *= params.servo_max_force_n / f;
      fy *= params.servo_max_force_n / f;
    }
    const double izz = 1.0 / robot->getInvInertiaDiagLocal().z();
    double tz = izz * (wd - robot->getAngularVelocity().z()) / h;
    tz = std::clamp(tz, -params.servo_max_torque_nm, params.servo_max_torque_nm);
    robot->applyCentralForce(btVector3(fx, fy, 0));
    robot->applyTorque(btVector3(0, 0, tz));

    if (ball != nullptr && ball_on_floor) {
      const auto& bp = wp().ball;
      const double n = bp.mass_kg * kGravity;
      const double I = params.ball_inertia_factor * bp.mass_kg * bp.radius_m * bp.radius_m;
      const btVector3& w = ball->getAngularVelocity();
      const double wh = std::hypot(w.x(), w.y());
      btVector3 torque(0, 0, 0);
      if (wh > 0.0) {
        const double t_roll =
            std::min(params.ball_rolling_resistance * bp.radius_m * n, I * wh / h);
        torque.setX(-t_roll * w.x() / wh);
        torque.setY(-t_roll * w.y() / wh);
      }
      if (w.z() != 0.0) {
        const double t_spin = std::min(params.ball_spin_resistance_m * n, I * std::abs(w.z()) / h);
        torque.setZ(w.z() > 0 ? -t_spin : t_spin);
      }
      ball->applyTorque(torque);
    }
  }

  // Contact events and penetration after a substep.
  void ScanContacts(world::Contacts* c) {
    const int n = dispatcher->getNumManifolds();
    const auto& pitch = wp().pitch;
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* mf = dispatcher->getManifoldByIndexInternal(i);
      const int k = mf->getNumContacts();
      if (k == 0) continue;
      double min_d = std::numeric_limits<double>::infinity();
      int min_j = 0;
      for (int j = 0; j < k; ++j) {
        const double d = mf->getContactPoint(j).getDistance();
        if (d < min_d) {
          min_d = d;
          min_j = j;
        }
      }
      if (-min_d > stats.max_penetration_m) stats.max_penetration_m = -min_d;
      if (min_d > params.contact_distance_m) continue;
      int a = mf->getBody0()->getUserIndex(), b = mf->getBody1()->getUserIndex();
      if (a > b) std::swap(a, b);
      if (b == kRobot && (a == kWall || a == kGoalWall)) c->robot_wall = true;
      if (a == kRobot && b == kBall) c->robot_ball = true;
      if (b == kBall && (a == kWall || a == kGoalWall)) {
        c->ball_wall = true;
        if (a == kGoalWall) {
          const btVector3 p = mf->getContactPoint(min_j).getPositionWorldOnA();
          const btVector3 q = mf->getContactPoint(min_j).getPositionWorldOnB();
          const double py = 0.5 * (p.y() + q.y());
          if (std::abs(py - 0.5 * pitch.width_m) <= 0.5 * pitch.goal_width_m)
            c->ball_in_goal = true;
        }
      }
    }
  }

  // Checks the bodies after a substep; false (and the fault recorded) when the state is bad.
  bool CheckState() {
    const auto& pitch = wp().pitch;
    auto inside = [&](const btVector3& p) {
      return p.x() >= 0.0 && p.x() <= pitch.length_m && p.y() >= 0.0 && p.y() <= pitch.width_m;
    };
    const btTransform& rt = robot->getWorldTransform();
    if (!Finite(rt.getOrigin()) || !Finite(robot->getLinearVelocity()) ||
        !Finite(robot->getAngularVelocity()) || !std::isfinite(Yaw(rt))) {
      stats.fault = NumericFault::kNotFinite;
      return false;
    }
    if (!inside(rt.getOrigin())) {
      stats.fault = NumericFault::kOutsidePitch;
      return false;
    }
    if (ball != nullptr) {
      const btVector3& bp = ball->getWorldTransform().getOrigin();
      if (!Finite(bp) || !Finite(ball->getLinearVelocity()) ||
          !Finite(ball->getAngularVelocity())) {
        stats.fault = NumericFault::kNotFinite;
        return false;
      }
      if (!inside(bp)) {
        stats.fault = NumericFault::kOutsidePitch;
        return false;
      }
      const double r = wp().ball.radius_m;
      if (bp.z() < 0.5 * r || bp.z() > pitch.wall_height_m + r) {
        stats.fault = NumericFault::kBelowFloor;
        return false;
      }
      stats.min_ball_z_m = std::min(stats.min_ball_z_m, bp.z());
      stats.max_ball_z_m = std::max(stats.max_ball_z_m, bp.z());
    }
    return true;
  }

  // The pose moved back inside the walls (touching), heading unchanged.
  Pose2 TouchingPose(Pose2 p) const {
    const double r = wp().robot.radius_m;
    p.x = std::clamp(p.x, r, wp().pitch.length_m - r);
    p.y = std::clamp(p.y, r, wp().pitch.width_m - r);
    return p;
  }

  Pose2 RobotPose() const {
    const btTransform& t = robot->getWorldTransform();
    return {t.getOrigin().x(), t.getOrigin().y(), Yaw(t)};
  }
  Vec2 BallPos() const {
    if (ball == nullptr) return obs.ball;
    const btVector3& p = ball->getWorldTransform().getOrigin();
    return {p.x(), p.y()};
  }
  Vec2 BallVel() const {
    if (ball == nullptr) return {0.0, 0.0};
    const btVector3& v = ball->getLinearVelocity();
    return {v.x(), v.y()};
  }

  /// One step's motion of the wheels: from the odometry table (scaled by the wheel gains) or
  /// from the perturbed actuator model; draws from the trial's motion stream.
  Pose2 SampleWheelMotion(const world::MotorCommand& command) noexcept {
    const world::RobotParams& robot = wp().robot;
    if (params.wheels == WheelSource::kPerturbed) {
      const world::WheelErrors errors{params.wheel_left_gain,       params.wheel_right_gain,
                                      params.wheel_left_offset_mps, params.wheel_right_offset_mps,
                                      params.wheel_dead_band_mps,   params.wheel_slip_sd};
      return world::PerturbedMotion(errors, robot, command, motion_rng);
    }
    const world::WheelStats& e =
        model->odometry->entries[std::clamp(command.left, 0, world::kNumSpeedLevels - 1)]
                                [std::clamp(command.right, 0, world::kNumSpeedLevels - 1)];
    const double dl = e.left_mean_m + e.left_sd_m * FastNormal(motion_rng);
    const double dr = e.right_mean_m + e.right_sd_m * FastNormal(motion_rng);
    return world::ArcMotion(params.wheel_left_gain * dl, params.wheel_right_gain * dr,
                            robot.wheel_base_m);
  }

  void Sense() {
    const Vec2 b = obs.ball;
    world::ComputeIr(*model->ir, wp(), obs.robot, obs.has_ball ? &b : nullptr, &ir_rng, &obs.ir,
                     params.ir_gain, params.ir_noise_scale);
    if (sensors) {
      world::SenseContext ctx;
      ctx.world = &wp();
      ctx.robot = obs.robot;
      ctx.ball = obs.ball;
      ctx.has_ball = obs.has_ball;
      ctx.substeps = std::span<const world::Substep>(subs.data(), num_subs);
      obs.sensors = sensors->Sense(ctx, sensor_rng);
    }
  }

  void ValidateStart(const world::TrialStart& s) const {
    const auto& pitch = wp().pitch;
    const double rr = wp().robot.radius_m, br = wp().ball.radius_m;
    auto fits = [&](double x, double y, double r) {
      return std::isfinite(x) && std::isfinite(y) && x >= r && x <= pitch.length_m - r && y >= r &&
             y <= pitch.width_m - r;
    };
    if (!fits(s.robot.x, s.robot.y, rr) || !std::isfinite(s.robot.theta))
      throw InputError("bullet: the robot start (" + std::to_string(s.robot.x) + ", " +
                       std::to_string(s.robot.y) + ") is outside the pitch or overlaps a wall");
    if (s.has_ball) {
      if (!fits(s.ball.x(), s.ball.y(), br))
        throw InputError("bullet: the ball start (" + std::to_string(s.ball.x()) + ", " +
                         std::to_string(s.ball.y()) + ") is outside the pitch or overlaps a wall");
      if ((s.ball - s.robot.Position()).norm() < rr + br)
        throw InputError("bullet: the robot and ball starts overlap");
    }
  }
};

BulletBackend::BulletBackend(const BulletParams& params,
                             std::shared_ptr<const world::RobotModel> model)
    : impl_(std::make_unique<Impl>(params, std::move(model))) {
  Impl& m = *impl_;
  if (!m.model) throw InputError("bullet: no robot model");
  if (!m.model->ir || !m.model->odometry)
    throw InputError("bullet: the robot model has no IR or odometry table");
  // the ranges are checked where the parameters are read (config/bullet_config.h); these two
  // would make the step loop meaningless.
  EVOBALL_CHECK(params.substep_hz > 0.0 && params.solver_iterations >= 1,
                "bullet parameters are range-checked when read (config::ReadBulletParams)");
  const auto& w = m.wp();
  if (!(w.robot.mass_kg > 0.0) || !(w.ball.mass_kg > 0.0))
    throw InputError("bullet: robot and ball masses must be positive");
  if (!(w.robot.radius_m > 0.0) || !(w.robot.height_m > 0.0) || !(w.ball.radius_m > 0.0))
    throw InputError("bullet: robot and ball dimensions must be positive");
  if (!(w.robot.control_step_s > 0.0)) throw InputError("bullet: control_step_s must be positive");
  m.step_s = w.robot.control_step_s;
  m.substeps_per_step = std::max(1, static_cast<int>(std::lround(m.step_s * params.substep_hz)));
  m.dt = m.step_s / m.substeps_per_step;
  m.subs.resize(m.substeps_per_step + 1);
  m.sub_ball_v.resize(m.substeps_per_step + 1);
  m.BuildShapes();
  m.BuildWorld();
  if (m.model->sensors) m.sensors = m.model->sensors();
}

BulletBackend::~BulletBackend() = default;

void BulletBackend::Reset(const world::TrialStart& start, std::uint64_t trial_seed) {
  Impl& m = *impl_;
  m.ValidateStart(start);
  m.RemoveBodies();
  if (m.params.rebuild_world_on_reset) {
    m.DestroyWorld();
    m.BuildWorld();
  } else {
    m.solver->reset();
  }
  m.AddBodies(start);
  m.motion_rng = world::TrialRng(trial_seed, world::TrialStream::kMotion);
  m.ir_rng = world::TrialRng(trial_seed, world::TrialStream::kIr);
  m.sensor_rng = world::TrialRng(trial_seed, world::TrialStream::kSensor);
  m.stats = BulletStats{};
  m.stats.min_ball_z_m = m.stats.max_ball_z_m = start.has_ball ? m.wp().ball.radius_m : 0.0;
  m.ball_on_floor = true;
  m.obs = world::Observation{};
  m.obs.robot = start.robot;
  m.obs.ball = start.has_ball ? start.ball : Vec2{0.0, 0.0};
  m.obs.has_ball = start.has_ball;
  m.subs[0] = {0.0, m.obs.robot, m.obs.ball};
  m.sub_ball_v[0] = {0.0, 0.0};
  m.num_subs = 1;
  m.Sense();
}

void BulletBackend::Step(const world::MotorCommand& command) noexcept {
  Impl& m = *impl_;
  if (m.obs.termination != world::Termination::kNone || m.robot == nullptr) return;
  const world::MotorCommand limited = world::LimitTurnRate(command, m.wp().robot);
  const Pose2 motion = m.SampleWheelMotion(limited);
  m.step_start = m.obs.robot;
  m.arc_length_m = ArcLength(motion);
  m.arc_turn_rad = motion.theta;
  m.obs.command = limited;
  m.obs.contacts = world::Contacts{};
  m.subs[0] = {0.0, m.obs.robot, m.obs.ball};
  m.sub_ball_v[0] = m.obs.ball_velocity;
  m.num_subs = 1;
  for (int k = 0; k < m.substeps_per_step; ++k) {
    m.t_in_step = k * m.dt;
    m.dynamics->stepSimulation(m.dt, 0, m.dt);
    ++m.stats.substeps;
    if (!m.CheckState()) {
      m.obs.termination = world::Termination::kNumericError;
      break;
    }
    m.ScanContacts(&m.obs.contacts);
    m.obs.robot = m.RobotPose();
    m.obs.ball = m.BallPos();
    m.obs.ball_velocity = m.BallVel();
    if (m.ball != nullptr)
      m.ball_on_floor =
          m.ball->getWorldTransform().getOrigin().z() <= m.wp().ball.radius_m + kOnFloorTolerance;
    m.subs[m.num_subs] = {(k + 1) * m.dt, m.obs.robot, m.obs.ball};
    m.sub_ball_v[m.num_subs] = m.obs.ball_velocity;
    ++m.num_subs;
    if (m.obs.contacts.robot_wall && m.params.mode == BulletMode::kThesis) {
      // The trial ends at this substep; as in lut, the robot is reported touching the wall
      // (the substep may have carried it up to one substep's travel into it).
      m.obs.robot = m.TouchingPose(m.obs.robot);
      m.subs[m.num_subs - 1].robot = m.obs.robot;
      m.obs.termination = world::Termination::kRobotWall;
      break;
    }
    if (m.obs.contacts.ball_in_goal && m.params.end_on_ball_in_goal) {
      m.obs.termination = world::Termination::kBallInGoal;
      break;
    }
  }
  ++m.obs.step;
  if (m.obs.termination != world::Termination::kNumericError) m.Sense();
}

const world::Observation& BulletBackend::observation() const noexcept { return impl_->obs; }

std::span<const world::Substep> BulletBackend::substeps() const noexcept {
  return {impl_->subs.data(), static_cast<std::size_t>(impl_->num_subs)};
}

void BulletBackend::SetBallVelocity(const Vec2& velocity_mps, bool rolling) noexcept {
  Impl& m = *impl_;
  if (m.ball == nullptr) return;
  m.ball->setLinearVelocity(btVector3(velocity_mps.x(), velocity_mps.y(), 0));
  const double r = m.wp().ball.radius_m;
  // rolling without slip: v + omega x (0, 0, -r) = 0  ->  omega = (-v_y, v_x, 0) / r
  if (rolling)
    m.ball->setAngularVelocity(btVector3(-velocity_mps.y() / r, velocity_mps.x() / r, 0));
  else
    m.ball->setAngularVelocity(btVector3(0, 0, 0));
  m.obs.ball_velocity = velocity_mps;
}

std::span<const Vec2> BulletBackend::substep_ball_velocities() const noexcept {
  return {impl_->sub_ball_v.data(), static_cast<std::size_t>(impl_->num_subs)};
}

const BulletStats& BulletBackend::stats() const noexcept { return impl_->stats; }
int BulletBackend::substeps_per_step() const noexcept { return impl_->substeps_per_step; }
double BulletBackend::substep_s() const noexcept { return impl_->dt; }

std::unique_ptr<world::Backend> MakeBulletBackend(const BulletParams& params,
                                                  std::shared_ptr<const world::RobotModel> model) {
  return std::make_unique<BulletBackend>(params, std::move(model));
}

}  // namespace evoball::sim
