// The damage a finished (or stopped) knee run left, read from its folder's
// checkpoint, refused unless the study given is the one the run used.
#pragma once

#include <string>

#include "damage/damage_field.h"
#include "io/study.h"
#include "machine/knee_implant.h"

namespace kneewear {

/// The damage state in `runDir`/checkpoint.json of a run of `study` (whose
/// implant is `implant`, loadKneeImplant). Throws InputError naming the
/// checkpoint for another study's run (the fingerprints differ), or as
/// readCheckpoint does.
DamageState readRunDamage(const std::string& runDir, const Study& study, const KneeImplant& implant);

}  // namespace kneewear
