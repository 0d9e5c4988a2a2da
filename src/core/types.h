#pragma once
/// @file Eigen aliases and the planar pose used by every layer (SI units: metres, radians).

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace evoball {

using Vec2 = Eigen::Vector2d;  ///< a planar point or vector, metres
using Vec3 = Eigen::Vector3d;  ///< a spatial point or vector, metres
using Mat2 = Eigen::Matrix2d;  ///< a 2x2 matrix

inline constexpr double kPi = std::numbers::pi;  ///< pi

/// Degrees to radians.
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
/// Radians to degrees.
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to (-pi, pi], radians.
inline double WrapAngle(double a) {
  if (a > -kPi && a < kPi) return a;  // what remainder gives there, without the libm call
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

/// A planar pose: position (m) and heading theta (rad, counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;      ///< position x, m
  double y = 0.0;      ///< position y, m
  double theta = 0.0;  ///< heading, rad

  /// Position as a vector, m.
  Vec2 Position() const { return {x, y}; }
  /// Unit heading vector.
  Vec2 Heading() const { return {std::cos(theta), std::sin(theta)}; }
  /// Maps a point from this pose's frame to the world frame, m.
  Vec2 ToWorld(const Vec2& local) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
  }
  /// Maps a world point into this pose's frame, m.
  Vec2 ToLocal(const Vec2& world) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double dx = world.x() - x, dy = world.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  /// Composes a motion given in this pose's frame (dx, dy m, dtheta rad).
  Pose2 Compose(const Pose2& delta) const {
    const Vec2 p = ToWorld({delta.x, delta.y});
    return {p.x(), p.y(), WrapAngle(theta + delta.theta)};
  }
};

}  // namespace evoball
