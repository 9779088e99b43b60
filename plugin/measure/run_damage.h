// The damage a finished (or stopped) knee run left, read from its folder's
// checkpoint, refused unless the study given is the one the run used.
#pragma once

#include <string>

#include "damage/damage_field.h"
#include "io/study.h"
#include "machine/knee_implant.h"

namespace kneewear {

/// The damage state in `runDir`/checkpoint.json of a run of `study` (whose
/// implant is `implant`, loadKneeImplant), or with `simulation` > 0 the
/// damage after that simulation (its .vtp's wear and creep depths, 9 digits,
/// and evolution.csv's cycles). Throws InputError naming the checkpoint for
/// another study's run (the fingerprints differ), the .vtp of a simulation
/// the run does not have, or as readCheckpoint does.
DamageState readRunDamage(const std::string& runDir, const Study& study, const KneeImplant& implant, int simulation = 0);

}  // namespace kneewear
