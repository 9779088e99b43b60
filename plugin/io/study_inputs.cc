#include "io/study_inputs.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "common/message_text.h"

namespace kneewear {

double getAnatomicalSign(const Study& study) { return study.side == "right" ? 1.0 : -1.0; }

namespace {

// The channels `inputs` as `columns` (the study's table at `field`, e.g.
// "waveforms.columns") map them: each from its file, unit, scale and offset;
// sided channels turned to the machine's axes. Empty when `inputs` is.
// `reader` and the keys it reads besides the channels (`knownBesides`) name
// it in the message for an unknown key.
std::optional<Waveforms> readColumnGroup(const Study& study, std::vector<WaveformChannel> inputs,
                                         const std::map<std::string, Study::Column>& columns, const std::string& field,
                                         const std::string& reader, const std::string& knownBesides,
                                         std::vector<std::string>* warnings) {
    // Each channel's file: waveforms.file, unless its column names another.
    std::map<std::string, std::string> fileOf;
    for (const WaveformChannel& c : inputs) fileOf[c.name] = study.waveformsFile;
    for (const auto& [key, given] : columns)
        if (!given.file.empty() && fileOf.count(key)) fileOf[key] = given.file;
    std::map<std::string, WaveformTable> tables;
    for (const auto& [name, file] : fileOf)
        if (!tables.count(file)) {
            checkStudyInputFile(study, file == study.waveformsFile ? "waveforms.file" : field + "." + name + ".file", file);
            tables.emplace(file, readWaveformTable(file));
        }
    // A .sto's inDegrees sets its angle channels' units, unless the study gives them.
    for (WaveformChannel& c : inputs)
        if (const WaveformTable& t = tables.at(fileOf[c.name]); t.inDegrees && getWaveformQuantity(c.unit) == "angle")
            c.unit = *t.inDegrees ? "deg" : "rad";
    for (const auto& entry : columns) {
        const std::string& key = entry.first;  // C++17 lambdas cannot capture structured bindings
        const Study::Column& given = entry.second;
        auto it = std::find_if(inputs.begin(), inputs.end(), [&](const WaveformChannel& c) { return c.name == key; });
        if (it == inputs.end()) {
            std::string known = knownBesides;
            for (const WaveformChannel& c : inputs) known += (known.empty() ? "" : ", ") + c.name;
            throw InputError(study.source, "unknown field '" + field + "." + key + "' for " + reader, "It reads: " + known);
        }
        if (!given.unit.empty() && getWaveformQuantity(given.unit) != getWaveformQuantity(it->unit))
            throw InputError(study.source,
                             "field '" + field + "." + key + ".unit' = \"" + given.unit + "\" is a " +
                                 getWaveformQuantity(given.unit) + " unit; " + reader + " reads '" + key + "' in " +
                                 getWaveformQuantity(it->unit) + " units (default " + it->unit + ")",
                             "Give a unit of " + getWaveformQuantity(it->unit));
        it->column = given.column;
        if (!given.unit.empty()) it->unit = given.unit;
        it->scale = given.scale;
        it->offset = given.offset;
    }
    for (WaveformChannel& c : inputs)
        if (c.sided) c.scale *= getAnatomicalSign(study), c.offset *= getAnatomicalSign(study);
    std::optional<Waveforms> waveforms;
    for (const auto& [file, table] : tables) {
        std::vector<WaveformChannel> channels;
        for (const WaveformChannel& c : inputs)
            if (fileOf[c.name] == file) channels.push_back(c);
        const Waveforms part(table, study.timing, channels, warnings);
        if (waveforms) waveforms->merge(part);
        else waveforms = part;
    }
    return waveforms;
}

}  // namespace

Waveforms readStudyWaveforms(const Study& study, std::vector<WaveformChannel> inputs,
                             std::vector<std::string>* warnings) {
    std::optional<Waveforms> waveforms =
        readColumnGroup(study, std::move(inputs), study.columns, "waveforms.columns", "rig '" + study.rig + "'",
                        "time", warnings);
    if (!waveforms) {  // a rig that reads no channel still has its file's timing checked
        checkStudyInputFile(study, "waveforms.file", study.waveformsFile);
        waveforms = Waveforms(readWaveformTable(study.waveformsFile), study.timing, {}, warnings);
    }
    checkFrameSampling(study, *waveforms, warnings);
    checkPlausibleRanges(study, *waveforms, warnings);
    return *waveforms;
}

Waveforms readFemurInInsertWaveforms(const Study& study, std::vector<std::string>* warnings) {
    if (!study.femurInInsert) throw std::logic_error("readFemurInInsertWaveforms: the study has no waveforms.femur_in_insert");
    std::vector<WaveformChannel> inputs;
    for (const char* name : {"rx", "ry", "rz"}) inputs.push_back({name, std::string(name) + "_deg", "deg"});
    for (const char* name : {"tx", "ty", "tz"}) inputs.push_back({name, std::string(name) + "_mm", "mm"});
    const Waveforms waveforms = *readColumnGroup(study, std::move(inputs), study.femurInInsert->columns,
                                                 "waveforms.femur_in_insert.columns", "waveforms.femur_in_insert", "",
                                                 warnings);
    checkFrameSampling(study, waveforms, warnings);
    return waveforms;
}

void checkCompressive(const Waveforms& waveforms, const std::string& name) {
    const PeriodicSpline& w = waveforms.get(name);
    for (int i = 0; i < 2000; ++i) {
        const double t = waveforms.getPeriod() * i / 2000, f = w.calcValue(t);
        if (f <= 0)
            throw InputError(waveforms.getSource(),
                             "column '" + waveforms.getColumn(name) + "' interpolates to " + std::to_string(f) + " N at t = " +
                                 std::to_string(t) + " s; the axial force must stay compressive (> 0)",
                             "Sample steep changes more densely (1 % steps) or raise the minimum force");
    }
}

namespace {

// A periodic waveform sampled at n equally spaced times of one cycle: mean,
// total variation (sum of |changes| around the closed cycle) and range.
struct SampledWaveform {
    double mean = 0, variation = 0, lo = SimTK::Infinity, hi = -SimTK::Infinity;
};

SampledWaveform sampleWaveform(const PeriodicSpline& w, double period, int n) {
    SampledWaveform out;
    double v = w.calcValue(0);
    for (int i = 0; i < n; ++i) {
        const double next = w.calcValue(period * (i + 1) / n);
        out.mean += v / n;
        out.variation += std::abs(next - v);
        out.lo = std::min(out.lo, v);
        out.hi = std::max(out.hi, v);
        v = next;
    }
    return out;
}

}  // namespace

// What a knee simulator's channels plausibly span, in SI: beyond it a unit
// or a scale was mixed up (a .sto whose inDegrees lies, N given as kN).
struct PlausibleRange {
    const char* name;
    double lo, hi;  // SI (rad, m, N, N m)
    const char* unit;
    double toUnit;  // SI -> the unit the message names
};
constexpr double kDeg = 3.14159265358979323846 / 180;  // SimTK::Pi is not constexpr
constexpr PlausibleRange kPlausibleRanges[] = {
    {"flexion", -30 * kDeg, 150 * kDeg, "deg", 1 / kDeg},   {"ie", -45 * kDeg, 45 * kDeg, "deg", 1 / kDeg},
    {"vv", -45 * kDeg, 45 * kDeg, "deg", 1 / kDeg},         {"ap", -0.05, 0.05, "mm", 1e3},
    {"ml", -0.05, 0.05, "mm", 1e3},                         {"si", -0.05, 0.05, "mm", 1e3},
    {"axial", 0, 1e4, "N", 1},                              {"ap_force", -1e4, 1e4, "N", 1},
    {"ml_force", -1e4, 1e4, "N", 1},                        {"ie_torque", -100, 100, "N m", 1},
    {"vv_torque", -100, 100, "N m", 1},
};

void checkPlausibleRanges(const Study& study, const Waveforms& waveforms, std::vector<std::string>* warnings,
                          const std::string& fields) {
    if (!warnings) return;
    const std::string where = study.source.empty() ? "(study)" : study.source;
    for (const std::string& name : waveforms.getNames())
        for (const PlausibleRange& r : kPlausibleRanges) {
            if (name != r.name) continue;
            const SampledWaveform w = sampleWaveform(waveforms.get(name), waveforms.getPeriod(), 2000);
            const std::string field = fields.empty() ? "waveforms.columns." + name : fields;
            std::ostringstream msg;
            msg << where << ": column '" << waveforms.getColumn(name) << "' of " << waveforms.getSource() << " (the rig's '"
                << name << "') spans " << formatForMessage(w.lo * r.toUnit) << " to " << formatForMessage(w.hi * r.toUnit)
                << ' ' << r.unit;
            if (w.lo < r.lo || w.hi > r.hi)
                warnings->push_back(msg.str() + ", beyond the plausible " + formatForMessage(r.lo * r.toUnit) + " to " +
                                    formatForMessage(r.hi * r.toUnit) + ' ' + r.unit +
                                    " of a knee simulator: check its unit and scale (" + field + ")");
            else if (name == "flexion" && w.hi - w.lo < kDeg)
                warnings->push_back(msg.str() + ", less than 1 deg over a cycle: radians read as degrees? (" +
                                    (fields.empty() ? field + ".unit" : fields) + ")");
        }
}

void checkFrameSampling(const Study& study, const Waveforms& waveforms, std::vector<std::string>* warnings) {
    const int n = study.framesPerCycle, fine = 2000;
    const double period = waveforms.getPeriod();
    const std::string where = study.source.empty() ? "(study)" : study.source;
    for (const std::string& name : waveforms.getNames()) {
        const PeriodicSpline& w = waveforms.get(name);
        const SampledWaveform cycle = sampleWaveform(w, period, fine), frames = sampleWaveform(w, period, n);
        const double mean = cycle.mean;
        const double range = cycle.hi - cycle.lo;
        if (!(range > 1e-9 * std::max(std::abs(mean), 1e-300))) continue;  // constant: nothing to miss
        const double meanOff = std::abs(frames.mean - mean) / range, seen = frames.variation / cycle.variation;
        if (meanOff <= 0.02 && seen >= 0.95) continue;
        std::ostringstream msg;
        msg << "field 'run.frames_per_cycle' = " << n << " samples column '" << waveforms.getColumn(name) << "' of "
            << waveforms.getSource() << " to a mean " << std::setprecision(3) << 100 * meanOff
            << " % of its range off the cycle's and " << 100 * seen
            << " % of its variation (rule: required within 10 % and at least 70 %; expected within 2 % and at "
               "least 95 %)";
        if (meanOff > 0.1 || seen < 0.7) throw InputError(where, msg.str(), "Use more frames per cycle (the default is 50)");
        if (warnings) warnings->push_back(where + ": " + msg.str());
    }
}

}  // namespace kneewear
