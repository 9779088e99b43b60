// What a rig reads from a study besides its [station] and [implant]
// (machine/knee_study.h): its waveforms, the side's sign, and the checks of
// the waveforms against the rig and the frames. Shared by every rig so each
// reports bad input alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/study.h"
#include "io/waveforms.h"

namespace kneewear {

/// +1 for a right knee, -1 for a left: the factor from the machine's +z
/// rotation, +x rotation and +y translation of the tibia to internal
/// rotation, varus and medial translation (ground y points to the patient's
/// left, so a right knee's medial side is +y).
double getAnatomicalSign(const Study& study);

/// The rig's waveforms: `inputs` are the channels it reads, each with its
/// default column and unit; [waveforms.columns] may rename any of them and
/// give its unit (of the same quantity), scale and offset; an OpenSim file's
/// inDegrees sets the unit of angle channels the study leaves unset; a
/// `sided` channel is then multiplied by getAnatomicalSign(study). The
/// study's timing applies (waveforms.h); closing blends are appended to
/// `warnings`. Throws InputError for a column key the rig does not read (listing
/// the ones it does), for every Waveforms check and for too few frames per
/// cycle (checkFrameSampling, whose warnings are appended to `warnings`).
Waveforms readStudyWaveforms(const Study& study, std::vector<WaveformChannel> inputs,
                             std::vector<std::string>* warnings = nullptr);

/// The study's waveforms.femur_in_insert channels rx, ry, rz (rad) and tx,
/// ty, tz (m) as its columns map them (default columns rx_deg, ..., tz_mm;
/// units, scales, offsets and files as in readStudyWaveforms; no side turns
/// them: they are in the implant's frames), with the study's timing and
/// checkFrameSampling. Throws InputError as readStudyWaveforms does, and
/// std::logic_error when the study has no femur_in_insert.
Waveforms readFemurInInsertWaveforms(const Study& study, std::vector<std::string>* warnings = nullptr);

/// Throws InputError when channel `name` (a compressive force, N) is <= 0
/// anywhere in the cycle, spline overshoot of a too-coarse table included:
/// the contact cannot pull.
void checkCompressive(const Waveforms& waveforms, const std::string& name);

/// Warns (into `warnings`) of each knee channel (flexion, ap, ml, si, ie,
/// vv, axial, the forces and torques, by the rig's names) whose cycle spans
/// beyond what a knee simulator plausibly runs (flexion -30 to 150 deg, IE
/// and VV +-45 deg, AP, ML and SI +-50 mm, axial 0 to 10 kN, other forces
/// +-10 kN, torques +-100 N m), and of a flexion spanning under 1 deg: a
/// mixed-up unit or scale. Each warning names the study fields to check:
/// `fields`, or by default the channel's waveforms.columns entry.
/// readStudyWaveforms calls it.
void checkPlausibleRanges(const Study& study, const Waveforms& waveforms, std::vector<std::string>* warnings,
                          const std::string& fields = "");

/// The inverse analysis sees the waveforms only at its n frames
/// t_i = i T / n. Rule, for every channel against the cycle sampled at 2000
/// points: the frames' mean within 10 % of the channel's range of the
/// cycle's mean, and the frames' total variation (sum of |changes| around
/// the cycle: the motion or load the frames see) at least 70 % of the
/// cycle's; otherwise the study is refused (InputError naming
/// run.frames_per_cycle and the column). Within 2 % and at least 95 % are
/// expected; between the two a warning is appended. One frame of a gait
/// cycle samples only the swing load; 6 frames see 73 % of the default
/// axial load's variation.
void checkFrameSampling(const Study& study, const Waveforms& waveforms, std::vector<std::string>* warnings);

}  // namespace kneewear
