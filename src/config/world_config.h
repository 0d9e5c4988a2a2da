#pragma once
/// @file Parsing of the `world:` config section (pitch, robot and ball geometry) into
/// world::WorldParams. Keys carry their unit (`length_m`, `camera_fov_deg`); absent keys keep the
/// defaults of world/params.h (restated with their sources in assets/world.yaml); values out of
/// range and unknown keys are InputError naming file, line and key. Reference: docs/world.md.

#include <string>

#include "config/archive.h"
#include "config/config_reader.h"
#include "world/params.h"

namespace evoball::config {

/// The fields of `world.pitch` (config/archive.h).
template <class Archive>
void Serialize(Archive* a, world::PitchParams* p) {
  a->Field("length_m", &p->length_m, Check::Positive());
  a->Field("width_m", &p->width_m, Check::Positive());
  a->Field("wall_height_m", &p->wall_height_m, Check::Positive());
  a->Field("goal_width_m", &p->goal_width_m, Check::Positive());
  a->Require(p->goal_width_m <= p->width_m, "goal_width_m", "must not exceed width_m");
  a->Field("goal_height_m", &p->goal_height_m, Check::Positive());
  a->Field("goal_stripe_m", &p->goal_stripe_m, Check::Positive());
  a->Require(p->goal_stripe_m <= p->goal_width_m, "goal_stripe_m", "must not exceed goal_width_m");
  a->Field("centre_spot_from_goal_m", &p->centre_spot_from_goal_m, Check::Positive());
  a->Require(p->centre_spot_from_goal_m < p->length_m, "centre_spot_from_goal_m",
             "must be less than length_m");
}

/// The fields of `world.robot`.
template <class Archive>
void Serialize(Archive* a, world::RobotParams* p) {
  a->Field("radius_m", &p->radius_m, Check::Positive());
  a->Field("height_m", &p->height_m, Check::Positive());
  a->Field("mass_kg", &p->mass_kg, Check::Positive());
  a->Field("wheel_base_m", &p->wheel_base_m, Check::Positive());
  a->Require(p->wheel_base_m <= 2.0 * p->radius_m, "wheel_base_m",
             "must not exceed the body diameter (2 radius_m)");
  a->Field("control_step_s", &p->control_step_s, Check::Positive());
  a->Field("speed_unit_mps", &p->speed_unit_mps, Check::Positive());
  a->Field("speed_levels", &p->speed_levels, Check::InRange(-20, 20).With("(speed units)"));
  a->Field("max_turn_dps", &p->max_turn_dps,
           Check::InRange(0.0, 3600.0).With("(degrees/s; 0 = no limit)"));
  a->Field("ir_angle_deg", &p->ir_angle_deg, Check::InRange(-180.0, 180.0).With("(degrees)"));
  a->Field("camera_height_m", &p->camera_height_m, Check::Positive());
  a->Field("camera_forward_m", &p->camera_forward_m);
  a->Require(p->camera_forward_m >= 0.0 && p->camera_forward_m < p->radius_m, "camera_forward_m",
             "must be in [0, radius_m)");
  a->Field("camera_fov_deg", &p->camera_fov_deg, Check::Open(0.0, 180.0).With("(degrees)"));
  a->Field("camera_pixels", &p->camera_pixels, Check::InRange(1, 4096));
  a->Field("camera_vertical_spread_deg", &p->camera_vertical_spread_deg,
           Check::Open(0.0, 90.0).With("(degrees)"));
  a->Field("camera_min_ball_fraction", &p->camera_min_ball_fraction, Check::InRange(0.0, 1.0));
}

/// The fields of `world.ball`.
template <class Archive>
void Serialize(Archive* a, world::BallParams* p) {
  a->Field("radius_m", &p->radius_m, Check::Positive());
  a->Field("mass_kg", &p->mass_kg, Check::Positive());
}

/// Reads a `world:` mapping with the optional children `pitch`, `robot` and `ball` over the
/// defaults, checks ranges and rejects unknown keys (in the section and its children).
world::WorldParams ReadWorldParams(ConfigReader& section);

/// Reads the `world:` section of a YAML file (such as assets/world.yaml); a missing section
/// gives the defaults. Other top-level keys are left to their own readers.
world::WorldParams LoadWorldParams(const std::string& path);

}  // namespace evoball::config
