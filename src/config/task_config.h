#pragma once
/// @file Reads the task part of a robot-experiment config (docs/experiments.md): `trials:`
/// (starts, repeats, steps T, combination) and `fitness:` (tau_m, sectors, ...). Errors name
/// file, line and key. The experiment is built from them in app/backend_setup.h.

#include <memory>
#include <optional>
#include <string>

#include "config/archive.h"
#include "config/config_reader.h"
#include "tasks/experiment.h"
#include "tasks/hierarchy.h"
#include "tasks/robot_experiment.h"
#include "tasks/trial.h"
#include "world/model.h"
#include "world/params.h"

namespace evoball::config {

/// The fields of `fitness:` (config/archive.h); the task and T are set by the caller.
template <class Archive>
void Serialize(Archive* a, tasks::FitnessParams* p) {
  a->Field("tau_m", &p->tau_m, Check::Positive());
  a->Field("alpha", &p->alpha);
  a->Field("beta", &p->beta);
  a->Field("gamma", &p->gamma);
  a->Field("wall_bonus", &p->wall_bonus);
  a->Field("sectors", &p->sectors, Check::InRange(1, 64));
  a->Field("limit_threshold", &p->limit_threshold,
           Check::InRange(0.0, 1.0).With("(IR readings are normalised)"));
  a->Field("visit_max_distance_m", &p->visit_max_distance_m);
  a->Field("goal_scale_m", &p->goal_scale_m, Check::Positive());
}

/// The scalar fields of `trials:` (the starts are read by ReadTrialSpec).
template <class Archive>
void Serialize(Archive* a, tasks::TrialSpec* spec) {
  a->Field("repeats", &spec->repeats, Check::InRange(1, 10000));
  a->Enum("combination", &spec->combination,
          {{"mean", tasks::Combination::kMean},
           {"min", tasks::Combination::kMin},
           {"median", tasks::Combination::kMedian},
           {"mean_of_min", tasks::Combination::kMeanOfMin}});
  a->Field("select_candidates", &spec->select_candidates,
           Check::InRange(0, 100000).With("(0: no re-evaluation)"));
  a->Field("select_repeats", &spec->select_repeats, Check::InRange(1, 10000));
  a->Field("subset_starts", &spec->subset_starts,
           Check::InRange(0, 100000).With("(starts per generation in evolution; 0: every start)"));
}

/// Reads a `trials:` section over defaults; starts are checked against the pitch (inside it,
/// clear of the walls and of the ball). Calls section.Finish().
tasks::TrialSpec ReadTrialSpec(ConfigReader& section, const world::WorldParams& world, int* steps);

/// Reads a `fitness:` section over defaults (task fixed by the caller). Calls section.Finish().
tasks::FitnessParams ReadFitnessParams(ConfigReader& section, const tasks::FitnessParams& defaults);

}  // namespace evoball::config
