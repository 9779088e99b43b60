#include "io/waveforms.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <sstream>

#include "common/input_error.h"
#include "common/message_text.h"
#include "common/simbody.h"

namespace kneewear {
namespace {

// CSV fields as RFC 4180 writes them: a field in double quotes may hold
// commas, and "" inside it is one quote (a spreadsheet's "axial, N").
std::vector<std::string> splitCsvFields(const std::string& line) {
    if (line.empty()) return {};
    std::vector<std::string> out(1);
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
            out.back() += '"';
            ++i;
        } else if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    return out;
}

std::vector<std::string> splitFields(const std::string& line, bool csv) {
    std::vector<std::string> out;
    if (csv) {
        out = splitCsvFields(line);
    } else {
        std::stringstream ss(line);
        std::string f;
        while (ss >> f) out.push_back(f);
    }
    for (std::string& f : out) {
        const size_t a = f.find_first_not_of(" \t\r"), b = f.find_last_not_of(" \t\r");
        f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
    }
    return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

WaveformTable readWaveformTable(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))  // a FIFO would block forever
        throw InputError(path, "is not a regular file (a folder, a FIFO or a device)", "Name a waveform file");
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot be opened", "Check the waveform file path");
    const bool storage = endsWith(path, ".sto") || endsWith(path, ".mot");
    WaveformTable t;
    t.source = path;
    std::string line;
    int lineNo = 0;
    if (storage) {
        bool ended = false;
        while (std::getline(in, line)) {
            ++lineNo;
            if (line.find("endheader") != std::string::npos) {
                ended = true;
                break;
            }
            std::string key = line.substr(0, line.find('='));
            key.erase(key.find_last_not_of(" \t\r") + 1);
            if (key == "inDegrees" && line.find('=') != std::string::npos) {
                std::string value = line.substr(line.find('=') + 1);
                value.erase(0, value.find_first_not_of(" \t"));
                value.erase(value.find_last_not_of(" \t\r") + 1);
                if (value != "yes" && value != "no")
                    throw InputError(path + ":" + std::to_string(lineNo), "inDegrees=" + value,
                                     "Expected inDegrees=yes or inDegrees=no");
                t.inDegrees = value == "yes";
            }
        }
        if (!ended) throw InputError(path, "has no 'endheader' line", "An OpenSim .sto/.mot file needs its header");
    }
    while (std::getline(in, line)) {
        ++lineNo;
        if (lineNo == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // UTF-8 byte order mark
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const std::vector<std::string> fields = splitFields(line, !storage);
        if (t.columns.empty()) {
            for (size_t c = 0; c < fields.size(); ++c)
                for (size_t k = 0; k < c; ++k)
                    if (fields[k] == fields[c])
                        throw InputError(path + ":" + std::to_string(lineNo),
                                         "the header names column '" + fields[c] + "' twice (columns " +
                                             std::to_string(k + 1) + " and " + std::to_string(c + 1) + ")",
                                         "Give each column its own name: a study names the one it reads");
            t.columns = fields;
            t.data.assign(fields.size(), {});
            continue;
        }
        if (fields.size() != t.columns.size())
            throw InputError(path + ":" + std::to_string(lineNo),
                             "row has " + std::to_string(fields.size()) + " cells; the header has " +
                                 std::to_string(t.columns.size()),
                             "Fill every cell (gaps are not interpolated)");
        for (size_t c = 0; c < fields.size(); ++c) {
            size_t used = 0;
            double v = 0;
            try {
                v = std::stod(fields[c], &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (fields[c].empty() || used != fields[c].size())
                throw InputError(path + ":" + std::to_string(lineNo),
                                 "column '" + t.columns[c] + "' has '" + fields[c] + "', not a number",
                                 "Fill every cell with a number (gaps are not interpolated)");
            if (!std::isfinite(v))
                throw InputError(path + ":" + std::to_string(lineNo),
                                 "column '" + t.columns[c] + "' is " + fields[c],
                                 "Waveforms must be finite numbers");
            t.data[c].push_back(v);
        }
        t.lines.push_back(lineNo);
    }
    if (t.columns.empty() || t.data[0].empty())
        throw InputError(path, "has no header or no data rows", "Expected a header row and one row per sample");
    return t;
}

double getWaveformUnitToSi(const std::string& unit) {
    static const std::map<std::string, double> toSi = {{"deg", SimTK::Pi / 180}, {"rad", 1}, {"mm", 1e-3}, {"m", 1},
                                                       {"N", 1}, {"N m", 1}, {"s", 1}, {"ms", 1e-3}};
    auto it = toSi.find(unit);
    if (it == toSi.end())
        throw std::invalid_argument("unit '" + unit + "'; expected one of deg, rad, mm, m, N, N m, s, ms");
    return it->second;
}

std::string getWaveformQuantity(const std::string& unit) {
    getWaveformUnitToSi(unit);  // names an unknown unit
    if (unit == "deg" || unit == "rad") return "angle";
    if (unit == "mm" || unit == "m") return "length";
    if (unit == "N") return "force";
    if (unit == "N m") return "torque";
    return "time";
}

const std::vector<double>* WaveformTable::findColumn(const std::string& name) const {
    for (size_t c = 0; c < columns.size(); ++c)
        if (columns[c] == name) return &data[c];
    return nullptr;
}

const std::vector<double>& WaveformTable::getColumn(const std::string& name) const {
    if (const std::vector<double>* c = findColumn(name)) return *c;
    std::string have;
    for (const std::string& c : columns) have += (have.empty() ? "" : ", ") + c;
    throw InputError(source, "has no column '" + name + "' (columns: " + have + ")",
                     "Rename the column, or map it in the study's [waveforms.columns]");
}

Waveforms::Waveforms(const WaveformTable& table, const WaveformTiming& timing,
                     const std::vector<WaveformChannel>& channels, std::vector<std::string>* notes)
    : m_period(timing.period), m_source(table.source) {
    const double period = timing.period;
    auto column = [&](const std::string& name) -> const std::vector<double>& { return table.getColumn(name); };
    if (!(period > 0)) throw InputError(table.source, "cycle period " + formatForMessage(period) + " s", "Expected > 0");
    if (!(timing.phaseShift >= 0 && timing.phaseShift < 1) || !(timing.closingSpan >= 0 && timing.closingSpan <= 0.5))
        throw std::invalid_argument("Waveforms: phase shift " + formatForMessage(timing.phaseShift) + ", closing span " +
                                    formatForMessage(timing.closingSpan) + "; expected [0, 1) and [0, 0.5]");
    const double toSeconds = timing.timeUnit == WaveformTimeUnit::Millisecond      ? 1e-3
                             : timing.timeUnit == WaveformTimeUnit::PercentOfCycle ? period / 100
                                                                                    : 1.0;
    std::vector<double> t = column(timing.timeColumn);
    for (double& ti : t) ti *= toSeconds;
    for (size_t i = 0; i < t.size(); ++i) {
        if (i == 0 && t[0] < 0)
            throw InputError(table.locateRow(0), "time starts at " + formatForMessage(t[0]) + " s", "Start the cycle at t >= 0");
        if (i > 0 && !(t[i] > t[i - 1]))
            throw InputError(table.locateRow(i), "time does not increase (" + formatForMessage(t[i - 1]) +
                                                     " s on the line before, then " + formatForMessage(t[i]) + " s)",
                             "Sort the rows by time and remove duplicates");
        if (i > 0 && t[i] - t[i - 1] > 0.1 * period * (1 + 1e-9))  // exactly a tenth passes despite rounding
            throw InputError(table.locateRow(i), "gap of " + formatForMessage(t[i] - t[i - 1]) +
                                                     " s since the previous row (line " +
                                                     std::to_string(table.lines.at(i - 1)) + ")",
                             "Sample the cycle at least every tenth of its period (is the time column in "
                             "seconds? see waveforms.time_unit)");
    }
    const double end = t.front() + period;
    if (!(end - t.front() > 0.5 * period))  // found by fuzzing: t_0 = 2e57 s absorbed the period
        throw InputError(table.source, "time starts at " + formatForMessage(t.front()) + " s, where a " +
                                           formatForMessage(period) + " s cycle cannot be resolved in double precision",
                         "Start the cycle near t = 0");
    size_t rows = t.size();
    const bool closes = rows > 1 && std::abs(t.back() - end) <= 1e-9 * period;
    if (!closes && t.back() > end)
        throw InputError(table.source, "spans " + formatForMessage(t.back() - t.front()) + " s, more than the cycle's " +
                                           formatForMessage(period) + " s",
                         "Give exactly one cycle, or set the cycle period");
    if (closes) --rows;
    t.resize(rows);
    // The wrap-around gap, from the last row to the first of the next cycle.
    if (end - t.back() > 0.1 * period * (1 + 1e-9))
        throw InputError(table.source, "gap of " + formatForMessage(end - t.back()) + " s from the last row (t = " +
                                           formatForMessage(t.back()) + " s) to the cycle's end (t = " +
                                           formatForMessage(end) + " s)",
                         "Sample the whole cycle, at least every tenth of its period");
    // The phase shift moves every sample back by shift (wrapping into the
    // cycle); `first` is the sample that becomes the earliest.
    const double shift = timing.phaseShift * period;
    size_t first = 0;
    while (first < rows && t[first] - shift < t.front()) ++first;
    std::vector<double> shifted(rows);
    for (size_t k = 0; k < rows; ++k) {
        const size_t i = (first + k) % rows;
        shifted[k] = t[i] - shift + (i < first ? period : 0);
    }
    for (const WaveformChannel& ch : channels) {
        std::vector<double> y = column(ch.column);
        for (double& v : y) v = ch.scale * v + ch.offset;
        if (closes) {
            const double jump = y.front() - y.back();
            const double scale = std::max({std::abs(y.front()), std::abs(y.back()), 1.0});
            if (std::abs(jump) > 1e-6 * scale && timing.closingSpan == 0)
                throw InputError(table.source, "column '" + ch.column + "' ends the cycle at " +
                                                   std::to_string(y.back()) + " but starts at " +
                                                   std::to_string(y.front()),
                                 "A cycle must end where it starts: fix the data, or close it explicitly "
                                 "(waveforms.close_cycle_percent blends the jump over the cycle's end)");
            if (std::abs(jump) > 1e-6 * scale) {
                const double span = timing.closingSpan * period, start = end - span;
                for (size_t i = 0; i < y.size(); ++i)
                    if (i < t.size() && t[i] > start) y[i] += jump * (t[i] - start) / span;
                if (notes)
                    notes->push_back(table.source + ": column '" + ch.column + "' closed: a jump of " +
                                     std::to_string(jump) + " (" + ch.unit + ") blended linearly over the cycle's last " +
                                     std::to_string(100 * timing.closingSpan) + " %");
            }
            y.pop_back();
        } else if (notes && rows > 2) {
            // No closing row: the spline wraps from the last row to the first.
            double step = 0, lo = y.front(), hi = y.front();
            for (size_t i = 1; i < rows; ++i) {
                step = std::max(step, std::abs(y[i] - y[i - 1]));
                lo = std::min(lo, y[i]);
                hi = std::max(hi, y[i]);
            }
            const double wrap = std::abs(y.front() - y[rows - 1]);
            if (wrap > 3 * step && wrap > 0.01 * (hi - lo))
                notes->push_back(table.source + ": column '" + ch.column + "' jumps by " + std::to_string(wrap) + " (" +
                                 ch.unit + ") from its last row back to its first, over 3x its largest step between "
                                 "rows: does the cycle close? (waveforms.close_cycle_percent closes a measured one)");
        }
        const double toSi = getWaveformUnitToSi(ch.unit);
        std::vector<double> values(rows);
        for (size_t k = 0; k < rows; ++k) values[k] = toSi * y[(first + k) % rows];
        m_splines.emplace(ch.name, PeriodicSpline(shifted, values, period));
        m_columns.emplace(ch.name, ch.column);
    }
}

void Waveforms::merge(const Waveforms& other) {
    if (other.m_period != m_period)
        throw std::invalid_argument("Waveforms::merge(): " + other.m_source + " has another period than " + m_source);
    for (const auto& [name, spline] : other.m_splines) {
        if (m_splines.count(name))
            throw std::invalid_argument("Waveforms::merge(): channel '" + name + "' is in " + m_source + " and " +
                                        other.m_source);
        m_splines.emplace(name, spline);
        m_columns.emplace(name, other.m_columns.at(name));
    }
    m_source += " + " + other.m_source;
}

void Waveforms::add(const std::string& name, const std::string& column, PeriodicSpline spline) {
    if (spline.getPeriod() != m_period || m_splines.count(name))
        throw std::invalid_argument("Waveforms::add(): channel '" + name + "' " +
                                    (m_splines.count(name) ? "is already in " + m_source
                                                           : "has another period than " + m_source));
    m_splines.emplace(name, std::move(spline));
    m_columns.emplace(name, column);
}

const std::string& Waveforms::getColumn(const std::string& name) const {
    get(name);  // names a missing channel
    return m_columns.at(name);
}

std::vector<std::string> Waveforms::getNames() const {
    std::vector<std::string> names;
    for (const auto& entry : m_splines) names.push_back(entry.first);
    return names;
}

const PeriodicSpline& Waveforms::get(const std::string& name) const {
    auto it = m_splines.find(name);
    if (it == m_splines.end())
        throw std::invalid_argument("Waveforms::get(): no channel '" + name + "' in " + m_source);
    return it->second;
}

}  // namespace kneewear
