#include "driver/checkpoint.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "common/fnv1a.h"
#include "common/input_error.h"

namespace kneewear {
namespace {

using nlohmann::json;

constexpr int kVersion = 5;

// Read values may exceed the physical bounds by round-off of the sums that
// made them (a worn-through run stops just past its thickness).
constexpr double kBoundSlack = 1.01;

json toJson(const std::vector<DamageMeasures>& measures) {
    json a = json::array();
    for (const DamageMeasures& m : measures)
        a.push_back({{"wear_volume_m3", m.wearVolume},
                     {"damage_volume_m3", m.damageVolume},
                     {"wear_depth_m", m.wearDepth},
                     {"damage_depth_m", m.damageDepth},
                     {"wear_area_m2", m.wearArea},
                     {"damage_area_m2", m.damageArea}});
    return a;
}

// Reads fields of the checkpoint, each failure naming the file and the
// field's JSON path.
class Reader {
public:
    // maxDepth, maxArea 0: unbounded (a shape without the layer's geometry).
    Reader(std::string path, double maxDepth = 0, double maxArea = 0)
        : m_path(std::move(path)),
          m_maxDepth(maxDepth > 0 ? maxDepth * kBoundSlack : std::numeric_limits<double>::max()),
          m_maxArea(maxArea > 0 ? maxArea * kBoundSlack : std::numeric_limits<double>::max()) {}

    [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
        const std::string name = field.size() > 1 && field[0] == '.' ? field.substr(1) : field;  // top level
        throw InputError(m_path, "field '" + name + "' " + problem,
                         "The checkpoint is damaged or not this run's; delete it and run without --resume");
    }
    const json& at(const json& object, const std::string& key, const std::string& field) const {
        if (!object.is_object()) fail(field, "is not an object");
        const auto it = object.find(key);
        if (it == object.end()) fail(field + "." + key, "is missing");
        return *it;
    }
    double number(const json& object, const std::string& key, const std::string& field, double min,
                  double max) const {
        const json& v = at(object, key, field);
        if (!v.is_number()) fail(field + "." + key, "must be a number, not " + std::string(v.type_name()));
        const double x = v.get<double>();
        if (!(x >= min && x <= max)) {
            std::ostringstream range;
            range << "= " << v.dump() << " is outside [" << min << ", " << max << "]";
            fail(field + "." + key, range.str());
        }
        return x;
    }
    long long integer(const json& object, const std::string& key, const std::string& field, long long min,
                      long long max) const {
        const json& v = at(object, key, field);
        if (!v.is_number_integer())
            fail(field + "." + key, "must be an integer, not " + (v.is_number() ? v.dump() : v.type_name()));
        const long long x = v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(max)
                                ? max + 1
                                : v.get<long long>();
        if (x < min || x > max)
            fail(field + "." + key, "= " + v.dump() + " is outside [" + std::to_string(min) + ", " +
                                        std::to_string(max) + "]");
        return x;
    }
    // An array of exactly `size` finite numbers >= min (checked before copying).
    std::vector<double> numbers(const json& object, const std::string& key, const std::string& field, size_t size,
                                double min) const {
        const json& a = at(object, key, field);
        if (!a.is_array()) fail(field + "." + key, "must be an array");
        if (a.size() != size)
            fail(field + "." + key, "has " + std::to_string(a.size()) + " entries; expected " + std::to_string(size));
        std::vector<double> out;
        out.reserve(size);
        for (size_t i = 0; i < size; ++i) {
            if (!a[i].is_number() || !std::isfinite(a[i].get<double>()) || a[i].get<double>() < min)
                fail(field + "." + key + "[" + std::to_string(i) + "]",
                     "= " + a[i].dump() + " is not a finite number >= " + std::to_string(min));
            out.push_back(a[i].get<double>());
        }
        return out;
    }
    std::vector<DamageMeasures> measures(const json& object, const std::string& field, int count) const {
        const json& a = at(object, "measures", field);
        if (!a.is_array() || static_cast<int>(a.size()) != count)
            fail(field + ".measures", "must hold " + std::to_string(count) + " regions' measures (regions, then total)");
        // Physical bounds: depths within the layer, areas within it, volumes within both.
        std::vector<DamageMeasures> out;
        const double depth = m_maxDepth, area = m_maxArea;
        const double volume = std::min(m_maxDepth * m_maxArea, std::numeric_limits<double>::max());
        for (size_t i = 0; i < a.size(); ++i) {
            const std::string f = field + ".measures[" + std::to_string(i) + "]";
            out.push_back({number(a[i], "wear_volume_m3", f, 0, volume), number(a[i], "damage_volume_m3", f, -volume, volume),
                           number(a[i], "wear_depth_m", f, 0, depth), number(a[i], "damage_depth_m", f, -depth, depth),
                           number(a[i], "wear_area_m2", f, 0, area), number(a[i], "damage_area_m2", f, 0, area)});
        }
        return out;
    }

private:
    std::string m_path;
    double m_maxDepth, m_maxArea;  // m, m^2: the layer's thickest element and its area, with kBoundSlack
};

}  // namespace

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
    json steps = json::array(), probes = json::array();
    for (const StepRecord& s : c.steps)
        steps.push_back({{"simulation", s.simulation},
                         {"start_cycles", s.startCycles},
                         {"cycles", s.cycles},
                         {"measures", toJson(s.measures)}});
    for (const ProbeRecord& p : c.probes)
        probes.push_back({{"cycles", p.cycles}, {"measures", toJson(p.measures)}});
    json j = {{"format", "kneewear-checkpoint"},
              {"version", kVersion},
              {"run_id", c.runId},
              {"kneewear_version", c.kneewearVersion},
              {"contact_evaluations", c.contactEvaluations},
              {"fingerprint", c.fingerprint},
              {"elements", c.state.getNumElements()},
              {"wall_seconds", c.wallSeconds},
              {"state",
               {{"cycles", c.state.cycles},
                {"simulations", c.state.simulations},
                {"wear_depth_m", c.state.wearDepth},
                {"creep_depth_m", c.state.creepDepth},
                {"pressure_cycle_sum_Pa_cycles", c.state.pressureCycleSum}}},
              {"steps", steps},
              {"probes", probes},
              {"resume_changes", json::parse(c.resumeChanges)},
              {"last_cycle",
               {{"frames", c.lastCycle.numFrames},
                {"unknowns", c.lastCycle.numUnknowns},
                {"q_m_or_rad", c.lastCycle.q}}}};
    j["checksum"] = calcFnv1aHex(j.dump());

    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << j.dump() << '\n';
        out.close();  // the last buffered bytes are written here: check after
        if (!out)
            throw InputError(tmp, "cannot write the checkpoint (disk full or folder not writable?)",
                             "Free space or choose another output folder; the previous checkpoint is kept");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
        throw InputError(path, "cannot replace the checkpoint: " + ec.message(),
                         "Check the output folder's permissions");
}

namespace {

// The checkpoint's JSON after the checks every reader makes: a regular file,
// JSON, the format, a version this kneewear reads, the checksum.
json readVerifiedJson(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw InputError(path, "no checkpoint to resume from",
                         "Run without --resume to start a new run, or point --out at the folder of the interrupted run");
    if (!fs::is_regular_file(path, ec))
        throw InputError(path, "is not a regular file (a directory?), so it cannot be a checkpoint",
                         "Remove it, or point --out at the folder of the interrupted run");
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot be opened", "Check its permissions");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) {
        throw InputError(path, std::string("is not a valid checkpoint (") + e.what() + ")",
                         "The file is damaged; delete it and run without --resume");
    }
    if (!j.is_object() || j.value("format", json()) != "kneewear-checkpoint")
        throw InputError(path, "is not a kneewear checkpoint (field 'format')", "Run without --resume to start anew");
    const json version = j.value("version", json());
    if (version != kVersion && version != 4 && version != 3 && version != 2)
        throw InputError(path, "field 'version' = " + version.dump() + "; this kneewear reads versions 2 to " +
                                   std::to_string(kVersion),
                         "Run without --resume to start anew");
    const json& stored = Reader(path).at(j, "checksum", "");
    json body = j;
    body.erase("checksum");
    if (!stored.is_string() || calcFnv1aHex(body.dump()) != stored.get<std::string>())
        throw InputError(path, "checksum mismatch: the checkpoint is corrupt",
                         "Delete it and run without --resume; results are not trustworthy from it");
    return j;
}

}  // namespace

CheckpointIdentity readCheckpointIdentity(const std::string& path) {
    const json j = readVerifiedJson(path);
    const Reader r(path);
    CheckpointIdentity id;
    if (j.at("version") >= 5) {
        id.runId = j.value("run_id", "");
        id.kneewearVersion = j.value("kneewear_version", "");
    }
    const json& fingerprint = r.at(j, "fingerprint", "");
    if (!fingerprint.is_string()) r.fail("fingerprint", "must be a string");
    id.fingerprint = fingerprint.get<std::string>();
    const json& s = r.at(j, "state", "");
    id.cycles = r.number(s, "cycles", "state", 0, 1e15);
    id.simulations = static_cast<int>(r.integer(s, "simulations", "state", 0, std::numeric_limits<int>::max()));
    return id;
}

std::string makeRunId() {
    std::random_device entropy;
    std::ostringstream id;
    id << std::hex << std::setfill('0');
    for (int i = 0; i < 2; ++i) id << std::setw(8) << static_cast<std::uint32_t>(entropy());
    return id.str();
}

Checkpoint readCheckpoint(const std::string& path, const CheckpointShape& shape) {
    const json j = readVerifiedJson(path);
    const json version = j.at("version");
    const double maxThickness =
        shape.thickness.empty() ? 0 : *std::max_element(shape.thickness.begin(), shape.thickness.end());
    const Reader r(path, maxThickness, shape.layerArea);
    Checkpoint c;
    const json& fingerprint = r.at(j, "fingerprint", "");
    if (!fingerprint.is_string()) r.fail("fingerprint", "must be a string");
    c.fingerprint = fingerprint.get<std::string>();
    const long long n = r.integer(j, "elements", "", 0, std::numeric_limits<int>::max());
    if (n != shape.elements)
        r.fail("elements", "= " + std::to_string(n) + ", but this run's layer has " + std::to_string(shape.elements) +
                               " elements");
    c.wallSeconds = r.number(j, "wall_seconds", "", 0, 1e12);
    const json& s = r.at(j, "state", "");
    const double total = shape.totalCycles;
    c.state.cycles = r.number(s, "cycles", "state", 0, total);
    c.state.simulations = static_cast<int>(r.integer(s, "simulations", "state", 0, std::numeric_limits<int>::max()));
    const double lowest = -std::numeric_limits<double>::max();
    c.state.wearDepth = r.numbers(s, "wear_depth_m", "state", n, 0);
    c.state.creepDepth = r.numbers(s, "creep_depth_m", "state", n, lowest);
    // Each element's wear and creep within its own thickness.
    if (shape.thickness.size() == static_cast<size_t>(n))
        for (long long e = 0; e < n; ++e) {
            const double h = shape.thickness[e] * kBoundSlack;
            for (const auto& [name, depth] : {std::pair<const char*, double>{"wear_depth_m", c.state.wearDepth[e]},
                                              {"creep_depth_m", c.state.creepDepth[e]}})
                if (!(std::abs(depth) <= h)) {
                    std::ostringstream what;
                    what << "= " << depth << " m is deeper than element " << e << "'s layer (" << shape.thickness[e]
                         << " m thick)";
                    r.fail(std::string("state.") + name + "[" + std::to_string(e) + "]", what.str());
                }
        }
    c.state.pressureCycleSum = r.numbers(s, "pressure_cycle_sum_Pa_cycles", "state", n, 0);

    const json& steps = r.at(j, "steps", "");
    if (!steps.is_array() || steps.size() != static_cast<size_t>(c.state.simulations))
        r.fail("steps", "must hold one record per committed simulation (state.simulations = " +
                            std::to_string(c.state.simulations) + "), not " +
                            (steps.is_array() ? std::to_string(steps.size()) : std::string("a ") + steps.type_name()));
    // Steps follow each other without gaps up to the state's cycle count;
    // the tolerance is round-off of summing doubles.
    const double slack = 1e-9 * std::max(total, 1.0);
    double end = 0;
    for (size_t i = 0; i < steps.size(); ++i) {
        const std::string f = "steps[" + std::to_string(i) + "]";
        StepRecord st;
        st.simulation = static_cast<int>(r.integer(steps[i], "simulation", f, i + 1, i + 1));
        st.startCycles = r.number(steps[i], "start_cycles", f, end - slack, end + slack);
        st.cycles = r.number(steps[i], "cycles", f, 0, total);
        st.measures = r.measures(steps[i], f, shape.measuresPerRecord);
        end = st.startCycles + st.cycles;
        c.steps.push_back(std::move(st));
    }
    if (std::abs(end - c.state.cycles) > slack)
        r.fail("state.cycles", "= " + std::to_string(c.state.cycles) + " does not match the steps, which end at " +
                                   std::to_string(end));
    const json& probes = r.at(j, "probes", "");
    if (!probes.is_array()) r.fail("probes", "must be an array");
    for (size_t i = 0; i < probes.size(); ++i) {
        const std::string f = "probes[" + std::to_string(i) + "]";
        c.probes.push_back({r.number(probes[i], "cycles", f, 0, c.state.cycles),
                            r.measures(probes[i], f, shape.measuresPerRecord)});
    }
    if (version != 2) {
        const json& changes = r.at(j, "resume_changes", "");
        if (!changes.is_array()) r.fail("resume_changes", "must be an array");
        for (size_t i = 0; i < changes.size(); ++i) {
            const std::string f = "resume_changes[" + std::to_string(i) + "]";
            r.integer(changes[i], "from_simulation", f, 1, c.state.simulations + 1);
            if (!r.at(changes[i], "changed", f).is_object()) r.fail(f + ".changed", "must be an object");
        }
        c.resumeChanges = changes.dump();
    }
    if (version >= 5) {
        const json& id = r.at(j, "run_id", "");
        const json& written = r.at(j, "kneewear_version", "");
        if (!id.is_string() || id.get<std::string>().size() > 64) r.fail("run_id", "must be a string of at most 64 characters");
        if (!written.is_string() || written.get<std::string>().size() > 64)
            r.fail("kneewear_version", "must be a string of at most 64 characters");
        c.runId = id.get<std::string>();
        c.kneewearVersion = written.get<std::string>();
        c.contactEvaluations = r.integer(j, "contact_evaluations", "", 0, std::numeric_limits<long long>::max() / 2);
    }
    if (version >= 4) {
        const json& last = r.at(j, "last_cycle", "");
        const int frames = static_cast<int>(r.integer(last, "frames", "last_cycle", 0, 1 << 20));
        const int unknowns = static_cast<int>(r.integer(last, "unknowns", "last_cycle", 0, 1 << 10));
        const size_t size = frames > 0 ? static_cast<size_t>(frames + 1) * unknowns : 0;
        c.lastCycle = {frames, unknowns, r.numbers(last, "q_m_or_rad", "last_cycle", size, lowest)};
    }
    return c;
}

namespace {

// A flattened fingerprint's key ("/study/run/frames_per_cycle") as a study field, or "".
std::string getStudyField(const std::string& pointer) {
    const std::string prefix = "/study/";
    if (pointer.rfind(prefix, 0) != 0) return "";
    std::string name = pointer.substr(prefix.size());
    for (char& ch : name)
        if (ch == '/') ch = '.';
    return name;
}

// Differences a resume may have: the resumable fields and the --set echo.
bool isResumable(const std::string& pointer) {
    const std::string field = getStudyField(pointer);
    const std::vector<std::string>& ok = getResumableFields();
    return field.rfind("overrides", 0) == 0 || std::find(ok.begin(), ok.end(), field) != ok.end();
}

}  // namespace

const std::vector<std::string>& getResumableFields() {
    static const std::vector<std::string> fields = {"run.cycles_Mc",        "run.frames_per_cycle",
                                                    "run.equilibrium_jacobian", "evolution.method",
                                                    "evolution.threshold_percent", "evolution.interval_Mc"};
    return fields;
}

std::string findResumableChanges(const std::string& checkpoint, const std::string& current) {
    const json a = json::parse(checkpoint, nullptr, false), b = json::parse(current, nullptr, false);
    json changed = json::object();
    if (!a.is_object() || !b.is_object()) return changed.dump();
    const json fa = a.flatten(), fb = b.flatten();
    for (const std::string& field : getResumableFields()) {
        std::string pointer = "/study/" + field;
        std::replace(pointer.begin(), pointer.end(), '.', '/');
        const json was = fa.contains(pointer) ? fa[pointer] : json(), now = fb.contains(pointer) ? fb[pointer] : json();
        if (was != now) changed[field] = {{"was", was}, {"now", now}};
    }
    return changed.dump();
}

std::string appendResumeChange(const std::string& changes, int fromSimulation, const std::string& changed) {
    json a = json::parse(changes);
    a.push_back({{"from_simulation", fromSimulation}, {"changed", json::parse(changed)}});
    return a.dump();
}

std::string describeFingerprintDifference(const std::string& checkpoint, const std::string& current) {
    const json a = json::parse(checkpoint, nullptr, false), b = json::parse(current, nullptr, false);
    const auto shorten = [](const std::string& t) { return t.size() > 80 ? t.substr(0, 77) + "..." : t; };
    if (!a.is_object() || !b.is_object())
        return "its fingerprint is '" + shorten(checkpoint) + "', this run's '" + shorten(current) + "'";
    const json fa = a.flatten(), fb = b.flatten();
    std::vector<std::string> fields;
    for (const auto& [key, value] : fa.items())
        if ((!fb.contains(key) || fb[key] != value) && !isResumable(key)) fields.push_back(key);
    for (const auto& [key, value] : fb.items())
        if (!fa.contains(key) && !isResumable(key)) fields.push_back(key);
    if (fields.empty()) return "";
    std::ostringstream msg;
    for (size_t i = 0; i < fields.size() && i < 3; ++i) {
        std::string name = fields[i].substr(1);  // a JSON pointer: "/inputs/implant.insert"
        for (char& ch : name)
            if (ch == '/') ch = '.';
        const auto show = [&](const json& flat) {
            return flat.contains(fields[i]) ? shorten(flat[fields[i]].dump()) : std::string("(absent)");
        };
        msg << (i ? "; " : "") << "'" << name << "' was " << show(fa) << ", is now " << show(fb);
    }
    if (fields.size() > 3) msg << "; and " << fields.size() - 3 << " more";
    return msg.str();
}

}  // namespace kneewear
