#include "sweep/sweep_runner.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/input_error.h"
#include "common/subprocess.h"

namespace kneewear {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json readJsonFile(const fs::path& path) {
    std::ifstream in(path);
    try {
        return json::parse(in);
    } catch (const json::exception& e) {
        throw std::runtime_error(path.string() + ": not valid JSON (" + e.what() + ")");
    }
}

// Written whole or not at all: a reader never sees half a marker.
void writeFileAtomically(const fs::path& path, const std::string& text) {
    const fs::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << text;
        if (!out) throw std::runtime_error(tmp.string() + ": cannot be written");
    }
    fs::rename(tmp, path);
}

std::string getHostName() {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    return host;
}

std::string describeDesign(SweepSpec::Design d) {
    switch (d) {
        case SweepSpec::Design::List: return "list";
        case SweepSpec::Design::Grid: return "grid";
        case SweepSpec::Design::MonteCarlo: return "monte-carlo";
        case SweepSpec::Design::LatinHypercube: return "latin-hypercube";
    }
    return "";
}

json describeSweep(const SweepSpec& spec, const std::vector<SweepVariant>& variants) {
    json j;
    j["sweep"] = spec.source;
    j["study"] = spec.study;
    j["design"] = describeDesign(spec.design);
    j["time_limit_s"] = spec.timeLimit;
    j["figures"] = spec.figures;
    j["slurm"] = {{"partition", spec.slurm.partition},
                  {"account", spec.slurm.account},
                  {"time_per_task_min", spec.slurm.timePerTaskMinutes},
                  {"throttle", spec.slurm.throttle},
                  {"variants_per_task", spec.slurm.variantsPerTask},
                  {"cpus_per_task", spec.slurm.cpusPerTask}};
    json vars = json::array();
    for (const SweepVariable& v : spec.variables) vars.push_back({{"name", v.name}, {"random", v.random}});
    j["variables"] = vars;
    json list = json::array();
    for (const SweepVariant& v : variants)
        list.push_back({{"name", v.name}, {"values", v.values}, {"overrides", v.overrides}});
    j["variants"] = list;
    return j;
}

// The last line of a log that reports an error (kneewear's "error:" lines).
std::string findErrorLine(const fs::path& log) {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
        if (line.find("error") != std::string::npos) last = line;
    return last.substr(0, 500);
}

std::string describeState(VariantState s) {
    switch (s) {
        case VariantState::Pending: return "pending";
        case VariantState::Unfinished: return "unfinished";
        case VariantState::Complete: return "complete";
        case VariantState::Failed: return "failed";
    }
    return "";
}

std::string quoteCsv(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q += "\"\"";
        else q += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return q + "\"";
}

std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", x);
    return buffer;
}

std::vector<std::string> readSubmissionTask(const fs::path& file, int task) {
    const json j = readJsonFile(file);
    const json& tasks = j.at("tasks");
    if (task < 0 || task >= static_cast<int>(tasks.size()))
        throw std::runtime_error(file.string() + ": task " + std::to_string(task) + " is not in 0.." +
                                 std::to_string(static_cast<int>(tasks.size()) - 1));
    return tasks[task].get<std::vector<std::string>>();
}

// SIGINT or SIGTERM to the sweep: forwarded to every running variant's
// process group (runProcess's stop), no variant started after it.
std::atomic<int> g_stopSignal{0};

void onStopSignal(int signal) { g_stopSignal = signal; }

// Installs onStopSignal for SIGINT and SIGTERM while it lives.
class StopOnSignals {
public:
    StopOnSignals() {
        g_stopSignal = 0;
        struct sigaction action {};
        action.sa_handler = onStopSignal;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &m_int);
        sigaction(SIGTERM, &action, &m_term);
    }
    ~StopOnSignals() {
        sigaction(SIGINT, &m_int, nullptr);
        sigaction(SIGTERM, &m_term, nullptr);
    }
    StopOnSignals(const StopOnSignals&) = delete;
    StopOnSignals& operator=(const StopOnSignals&) = delete;

private:
    struct sigaction m_int {}, m_term {};
};

}  // namespace

SweepFolder::SweepFolder(const std::string& dir, const SweepSpec& spec)
    : m_dir(fs::absolute(dir).lexically_normal().string()), m_spec(spec), m_variants(makeSweepVariants(spec)) {
    const fs::path file = fs::path(m_dir) / "sweep.json";
    if (fs::exists(file)) {
        const json old = readJsonFile(file);
        const json now = describeSweep(m_spec, m_variants);
        if (old.value("study", "") != now["study"])
            throw InputError(m_dir, "holds a sweep of study " + old.value("study", "?") + ", not " + m_spec.study,
                             "Give another --out folder");
        if (old["variants"] != now["variants"]) {
            std::string first = "the number of variants";
            for (size_t i = 0; i < std::min(old["variants"].size(), now["variants"].size()); ++i)
                if (old["variants"][i] != now["variants"][i]) {
                    first = "variant " + now["variants"][i]["name"].get<std::string>();
                    break;
                }
            throw InputError(m_dir, "holds a different design (" + first + " differs from " + spec.source + "'s)",
                             "Give another --out folder, or the sweep file that made this one");
        }
    }
    fs::create_directories(fs::path(m_dir) / "status");
    fs::create_directories(fs::path(m_dir) / "logs");
    fs::create_directories(fs::path(m_dir) / "variants");
    writeFileAtomically(file, describeSweep(m_spec, m_variants).dump(2) + "\n");
}

SweepFolder::SweepFolder(const std::string& dir) : m_dir(fs::absolute(dir).lexically_normal().string()) {
    const fs::path file = fs::path(m_dir) / "sweep.json";
    if (!fs::exists(file)) throw InputError(dir, "is not a sweep folder (no sweep.json)", "Give the --out folder of kneewear sweep");
    const json j = readJsonFile(file);
    try {
        m_spec.source = j.at("sweep");
        m_spec.study = j.at("study");
        m_spec.timeLimit = j.at("time_limit_s");
        m_spec.figures = j.at("figures");
        const std::string design = j.at("design");
        for (SweepSpec::Design d : {SweepSpec::Design::List, SweepSpec::Design::Grid, SweepSpec::Design::MonteCarlo,
                                    SweepSpec::Design::LatinHypercube})
            if (describeDesign(d) == design) m_spec.design = d;
        const json& s = j.at("slurm");
        m_spec.slurm = {s.at("partition"), s.at("account"), s.at("time_per_task_min"), s.at("throttle"),
                        s.at("variants_per_task"), s.at("cpus_per_task")};
        for (const json& v : j.at("variables")) {
            SweepVariable var;
            var.name = v.at("name");
            var.random = v.at("random");
            m_spec.variables.push_back(var);
        }
        for (const json& v : j.at("variants")) m_variants.push_back({v.at("name"), v.at("values"), v.at("overrides")});
    } catch (const json::exception& e) {
        throw InputError(file.string(), std::string("is not a kneewear sweep.json (") + e.what() + ")",
                         "It is written by kneewear sweep; do not edit it");
    }
}

VariantStatus SweepFolder::findStatus(const SweepVariant& v) const {
    const fs::path status = fs::path(m_dir) / "status";
    VariantStatus s;
    if (fs::exists(status / (v.name + ".json"))) {
        const json j = readJsonFile(status / (v.name + ".json"));
        s.state = j.value("status", "") == "complete" ? VariantState::Complete : VariantState::Failed;
        s.message = j.value("message", "");
        s.wallSeconds = j.value("wall_s", 0.0);
    } else if (fs::exists(status / (v.name + ".started"))) {
        s.state = VariantState::Unfinished;
    }
    return s;
}

std::vector<SweepVariant> SweepFolder::findVariantsToRun(bool retryFailed) const {
    std::vector<SweepVariant> out;
    for (const SweepVariant& v : m_variants) {
        const VariantState s = findStatus(v).state;
        if (s != VariantState::Complete && (s != VariantState::Failed || retryFailed)) out.push_back(v);
    }
    return out;
}

VariantStatus SweepFolder::runVariant(const SweepVariant& v, const VariantLaunch& launch, int threads) const {
    const fs::path dir(m_dir), out = dir / "variants" / v.name, log = dir / "logs" / (v.name + ".log");
    const fs::path marker = dir / "status" / (v.name + ".json");
    fs::remove(marker);
    writeFileAtomically(dir / "status" / (v.name + ".started"),
                        json({{"host", getHostName()}, {"time", std::time(nullptr)}}).dump() + "\n");
    std::vector<std::string> argv = {launch.kneewear, "run", m_spec.study};
    for (const std::string& o : v.overrides) argv.insert(argv.end(), {"--set", o});
    argv.insert(argv.end(), {"--out", out.string(), "--threads", std::to_string(threads)});
    if (!m_spec.figures) argv.push_back("--no-figures");
    if (launch.allowPlugins) argv.push_back("--allow-plugins");
    for (const std::string& plugin : launch.plugins) argv.insert(argv.end(), {"--plugin", plugin});
    // An unfinished or failed earlier attempt continues from its checkpoint.
    argv.push_back(fs::exists(out / "checkpoint.json") ? "--resume" : "--overwrite");
    const auto start = std::chrono::steady_clock::now();
    const ProcessResult r = runProcess(argv, {log.string(), m_spec.timeLimit, &g_stopSignal});
    VariantStatus s;
    s.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Stopped, not failed: no marker, so a rerun resumes it from its checkpoint. The
    // signal may have reached the variant first (Slurm signals every process of a
    // cancelled task), so the sweep's own stop counts, forwarded or not.
    if (const int stop = r.forwardedSignal != 0 ? r.forwardedSignal : g_stopSignal.load(); stop != 0) {
        s.state = VariantState::Unfinished;
        s.message = std::string("interrupted (") + strsignal(stop) + ")";
        return s;
    }
    s.state = r.succeeded() ? VariantState::Complete : VariantState::Failed;
    if (!r.succeeded()) {
        const std::string line = r.timedOutAfter > 0 ? "" : findErrorLine(log);
        s.message = line.empty() ? r.describeEnd() : line;
    }
    writeFileAtomically(marker, json({{"variant", v.name},
                                      {"status", describeState(s.state)},
                                      {"message", s.message},
                                      {"end", r.describeEnd()},
                                      {"wall_s", s.wallSeconds},
                                      {"threads", threads},
                                      {"host", getHostName()}})
                                        .dump(2) +
                                    "\n");
    return s;
}

int runSweepLocally(const SweepFolder& folder, const std::vector<SweepVariant>& variants, int jobs,
                    const VariantLaunch& launch) {
    const int processors = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    jobs = std::max(1, std::min(jobs, static_cast<int>(variants.size())));
    const int threads = std::max(1, processors / jobs);
    std::atomic<size_t> next{0};
    std::atomic<int> failed{0}, done{0};
    std::mutex print;
    const StopOnSignals stopOnSignals;
    auto work = [&] {
        for (size_t i; g_stopSignal == 0 && (i = next++) < variants.size();) {
            const VariantStatus s = folder.runVariant(variants[i], launch, threads);
            failed += s.state == VariantState::Failed;
            const std::lock_guard<std::mutex> lock(print);
            std::cout << "kneewear sweep: " << variants[i].name << ' ' << describeState(s.state) << " in "
                      << formatNumber(std::round(s.wallSeconds * 10) / 10) << " s [" << ++done << '/'
                      << variants.size() << ']' << (s.message.empty() ? "" : ": " + s.message) << std::endl;
        }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
    return failed;
}

SlurmSubmission prepareSlurmSubmission(const SweepFolder& folder, const std::vector<SweepVariant>& variants,
                                       const VariantLaunch& launch, bool dryRun) {
    const fs::path slurm = fs::path(folder.getDirectory()) / "slurm";
    fs::create_directories(slurm);
    SlurmSubmission sub;
    const std::string sbatch = findOnPath("sbatch");
    if (sbatch.empty() && !dryRun)
        throw std::runtime_error("kneewear sweep --slurm: sbatch is not on PATH (load the cluster's Slurm module, or use --jobs)");
    // An earlier array of this folder still in the queue would run the same variants twice.
    std::vector<std::string> jobIds;
    for (int k = 1; fs::exists(slurm / ("submission_" + std::to_string(k) + ".json")); ++k) {
        sub.number = k;
        const std::string id = readJsonFile(slurm / ("submission_" + std::to_string(k) + ".json")).value("job_id", "");
        if (!id.empty()) jobIds.push_back(id);
    }
    ++sub.number;
    const std::string squeue = findOnPath("squeue");
    if (!squeue.empty() && !jobIds.empty()) {
        const ProcessResult q = runProcess({squeue, "--noheader", "--format=%F"});
        std::istringstream lines(q.output);
        for (std::string line; std::getline(lines, line);)
            for (const std::string& id : jobIds)
                if (line == id)
                    throw std::runtime_error("kneewear sweep --slurm: job " + id + " of " + folder.getDirectory() +
                                             " is still queued or running; wait for it or scancel it, then resubmit");
    }
    const int per = folder.getSpec().slurm.variantsPerTask;
    json tasks = json::array();
    for (size_t i = 0; i < variants.size(); i += per) {
        json task = json::array();
        for (size_t k = i; k < std::min(variants.size(), i + per); ++k) task.push_back(variants[k].name);
        tasks.push_back(task);
    }
    sub.tasks = static_cast<int>(tasks.size());
    if (sub.tasks == 0) return sub;
    // The batch script names no path and no user string: sbatch --chdir sets
    // the folder, and the link slurm/kneewear is this executable.
    writeFileAtomically(slurm / "task.sh",
                        "#!/bin/sh\n"
                        "# kneewear sweep: one Slurm array task (sbatch --chdir is the sweep folder; $1 the submission).\n"
                        "exec slurm/kneewear sweep task . --submission \"$1\" --task \"$SLURM_ARRAY_TASK_ID\"\n");
    fs::permissions(slurm / "task.sh", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                           fs::perms::others_read | fs::perms::others_exec);
    fs::remove(slurm / "kneewear");
    fs::create_symlink(fs::absolute(launch.kneewear), slurm / "kneewear");
    const std::string number = std::to_string(sub.number);
    writeFileAtomically(slurm / ("submission_" + number + ".json"),
                        json({{"number", sub.number}, {"tasks", tasks}, {"job_id", ""}, {"dry_run", dryRun},
                              {"allow_plugins", launch.allowPlugins}, {"plugins", launch.plugins}}).dump(2) + "\n");
    const SweepSpec::Slurm& o = folder.getSpec().slurm;
    std::string array = "--array=0-" + std::to_string(sub.tasks - 1);
    if (o.throttle > 0) array += "%" + std::to_string(o.throttle);
    sub.sbatch = {sbatch.empty() ? "sbatch" : sbatch,
                  "--parsable",
                  "--job-name=kneewear-sweep",
                  "--chdir=" + folder.getDirectory(),
                  array,
                  "--time=" + std::to_string(static_cast<long>(std::ceil(o.timePerTaskMinutes))),
                  "--cpus-per-task=" + std::to_string(o.cpusPerTask),
                  "--output=slurm/task_" + number + "_%a.out"};
    if (!o.partition.empty()) sub.sbatch.push_back("--partition=" + o.partition);
    if (!o.account.empty()) sub.sbatch.push_back("--account=" + o.account);
    sub.sbatch.insert(sub.sbatch.end(), {"slurm/task.sh", number});
    return sub;
}

std::string submitToSlurm(const SweepFolder& folder, const SlurmSubmission& submission) {
    const ProcessResult r = runProcess(submission.sbatch);
    if (!r.succeeded())
        throw std::runtime_error("kneewear sweep --slurm: sbatch " + r.describeEnd() + ": " + r.output);
    const std::string id = r.output.substr(0, r.output.find_first_of(";\n"));
    const fs::path file = fs::path(folder.getDirectory()) / "slurm" / ("submission_" + std::to_string(submission.number) + ".json");
    json j = readJsonFile(file);
    j["job_id"] = id;
    writeFileAtomically(file, j.dump(2) + "\n");
    return id;
}

int runSlurmTask(const SweepFolder& folder, int number, int task, const std::string& kneewear) {
    const fs::path file = fs::path(folder.getDirectory()) / "slurm" / ("submission_" + std::to_string(number) + ".json");
    const std::vector<std::string> names = readSubmissionTask(file, task);
    // The submitting command's plug-in options (its user's decision, kept in the folder it made).
    const json submission = readJsonFile(file);
    const VariantLaunch launch{kneewear, submission.value("allow_plugins", false),
                               submission.value("plugins", std::vector<std::string>{})};
    const char* cpus = std::getenv("SLURM_CPUS_PER_TASK");
    const int threads = cpus ? std::max(1, std::atoi(cpus)) : folder.getSpec().slurm.cpusPerTask;
    int failed = 0;
    const StopOnSignals stopOnSignals;
    for (const std::string& name : names)
        for (const SweepVariant& v : folder.getVariants())
            if (v.name == name && g_stopSignal == 0) {
                const VariantStatus s = folder.runVariant(v, launch, threads);
                failed += s.state == VariantState::Failed;
                std::cout << "kneewear sweep: " << name << ' ' << describeState(s.state)
                          << (s.message.empty() ? "" : ": " + s.message) << std::endl;
            }
    return failed;
}

int getSweepStopSignal() { return g_stopSignal; }

std::string describeSweepStatus(const SweepFolder& folder) {
    std::map<VariantState, int> count;
    std::ostringstream lines;
    for (const SweepVariant& v : folder.getVariants()) {
        const VariantStatus s = folder.findStatus(v);
        ++count[s.state];
        if (s.state == VariantState::Failed || s.state == VariantState::Unfinished)
            lines << "  " << v.name << ' ' << describeState(s.state) << (s.message.empty() ? "" : ": " + s.message) << '\n';
    }
    std::ostringstream out;
    out << folder.getVariants().size() << " variants: " << count[VariantState::Complete] << " complete, "
        << count[VariantState::Failed] << " failed, " << count[VariantState::Unfinished]
        << " unfinished (running, or stopped without a marker), " << count[VariantState::Pending] << " pending\n"
        << lines.str();
    return out.str();
}

std::string collectSweep(const SweepFolder& folder) {
    const fs::path dir(folder.getDirectory());
    // Each complete variant's summary measures: region.measure_unit -> value.
    std::vector<std::map<std::string, double>> measures;
    std::set<std::string> columns;
    std::vector<VariantStatus> statuses;
    std::vector<int> simulations;
    for (const SweepVariant& v : folder.getVariants()) {
        statuses.push_back(folder.findStatus(v));
        measures.emplace_back();
        simulations.push_back(-1);
        const fs::path summary = dir / "variants" / v.name / "summary.json";
        if (statuses.back().state != VariantState::Complete || !fs::exists(summary)) continue;
        const json j = readJsonFile(summary);
        simulations.back() = j.value("simulations", -1);
        for (const auto& [region, value] : j.items())
            if (value.is_object() && value.contains("wear_volume_mm3"))
                for (const auto& [key, x] : value.items())
                    if (x.is_number()) {
                        measures.back()[region + "." + key] = x.get<double>();
                        columns.insert(region + "." + key);
                    }
    }
    std::ostringstream csv;
    csv << "variant";
    for (const SweepVariable& v : folder.getSpec().variables) csv << ',' << quoteCsv(v.name);
    csv << ",status,simulations";
    for (const std::string& c : columns) csv << ',' << c;
    csv << ",message,wall_s\n";
    for (size_t i = 0; i < folder.getVariants().size(); ++i) {
        const SweepVariant& v = folder.getVariants()[i];
        csv << v.name;
        for (const std::string& x : v.values) csv << ',' << quoteCsv(x);
        csv << ',' << describeState(statuses[i].state) << ',';
        if (simulations[i] >= 0) csv << simulations[i];
        for (const std::string& c : columns) {
            csv << ',';
            const auto it = measures[i].find(c);
            if (it != measures[i].end()) csv << formatNumber(it->second);
        }
        csv << ',' << quoteCsv(statuses[i].message) << ',' << formatNumber(statuses[i].wallSeconds) << '\n';
    }
    const fs::path out = dir / "results.csv";
    writeFileAtomically(out, csv.str());
    return out.string();
}

}  // namespace kneewear
