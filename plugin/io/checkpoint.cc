#include "io/checkpoint.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/input_error.h"

namespace kneewear {
namespace {

using nlohmann::json;

std::string calcChecksum(const std::string& text) {
    std::uint64_t h = 14695981039346656037ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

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

std::vector<DamageMeasures> measuresFromJson(const json& a) {
    std::vector<DamageMeasures> out;
    for (const json& m : a)
        out.push_back({m.at("wear_volume_m3").get<double>(), m.at("damage_volume_m3").get<double>(),
                       m.at("wear_depth_m").get<double>(), m.at("damage_depth_m").get<double>(),
                       m.at("wear_area_m2").get<double>(), m.at("damage_area_m2").get<double>()});
    return out;
}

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
              {"version", 1},
              {"fingerprint", c.fingerprint},
              {"elements", c.state.getNumElements()},
              {"state",
               {{"cycles", c.state.cycles},
                {"simulations", c.state.simulations},
                {"wear_depth_m", c.state.wearDepth},
                {"creep_depth_m", c.state.creepDepth},
                {"pressure_cycle_sum_Pa_cycles", c.state.pressureCycleSum}}},
              {"steps", steps},
              {"probes", probes}};
    j["checksum"] = calcChecksum(j.dump());

    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << j.dump() << '\n';
        out.flush();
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

Checkpoint readCheckpoint(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw InputError(path, "no checkpoint to resume from",
                         "Run without --resume to start a new run, or point --out at the folder of the interrupted run");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) {
        throw InputError(path, std::string("is not a valid checkpoint (") + e.what() + ")",
                         "The file is damaged; delete it and run without --resume");
    }
    try {
        if (j.value("format", "") != "kneewear-checkpoint" || j.value("version", 0) != 1)
            throw InputError(path, "is not a kneewear checkpoint of version 1",
                             "Run without --resume to start anew");
        const std::string stored = j.at("checksum").get<std::string>();
        json body = j;
        body.erase("checksum");
        if (calcChecksum(body.dump()) != stored)
            throw InputError(path, "checksum mismatch: the checkpoint is corrupt",
                             "Delete it and run without --resume; results are not trustworthy from it");
        Checkpoint c;
        c.fingerprint = j.at("fingerprint").get<std::string>();
        const int n = j.at("elements").get<int>();
        const json& s = j.at("state");
        c.state = DamageState(n);
        c.state.cycles = s.at("cycles").get<double>();
        c.state.simulations = s.at("simulations").get<int>();
        c.state.wearDepth = s.at("wear_depth_m").get<std::vector<double>>();
        c.state.creepDepth = s.at("creep_depth_m").get<std::vector<double>>();
        c.state.pressureCycleSum = s.at("pressure_cycle_sum_Pa_cycles").get<std::vector<double>>();
        if (static_cast<int>(c.state.wearDepth.size()) != n ||
            static_cast<int>(c.state.creepDepth.size()) != n ||
            static_cast<int>(c.state.pressureCycleSum.size()) != n)
            throw InputError(path, "state arrays do not have " + std::to_string(n) + " elements",
                             "The file is damaged; delete it and run without --resume");
        for (const json& st : j.at("steps"))
            c.steps.push_back({st.at("simulation").get<int>(), st.at("start_cycles").get<double>(),
                               st.at("cycles").get<double>(), measuresFromJson(st.at("measures"))});
        for (const json& p : j.at("probes"))
            c.probes.push_back({p.at("cycles").get<double>(), measuresFromJson(p.at("measures"))});
        return c;
    } catch (const json::exception& e) {
        throw InputError(path, std::string("is missing a field or has a wrong type (") + e.what() + ")",
                         "The file is damaged; delete it and run without --resume");
    }
}

}  // namespace kneewear
