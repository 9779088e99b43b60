// Machine input waveforms over one cycle: read from CSV or OpenSim .sto/.mot,
// checked, converted to SI and interpolated by periodic cubic splines.
//
// CSV: '#' comment lines, then a header row of column names, then numbers.
// Column names carry their unit: time_s, and e.g. flexion_deg, ap_mm,
// ie_deg, axial_N. .sto/.mot: OpenSim storage (header up to "endheader",
// then tab- or space-separated labels and rows). The header is skipped,
// "inDegrees" included: each column's unit is the rig's default for it (its
// name says it, e.g. flexion_deg), not read from the file. A UTF-8 byte
// order mark before the header is ignored. A row at t_0 + period, if
// present, must repeat the first row (it closes the cycle) and is dropped.
// Messages name rows by their line in the file (path:line).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/periodic_spline.h"

namespace kneewear {

/// A table of numbers read from a waveform file.
struct WaveformTable {
    std::string source;                 ///< file path, for messages
    std::vector<std::string> columns;   ///< column names
    std::vector<std::vector<double>> data;  ///< one vector per column
    std::vector<int> lines;             ///< each data row's line number in the file (1-based)

    /// "path:line" of data row `row` (0-based), for messages.
    std::string locateRow(size_t row) const { return source + ":" + std::to_string(lines.at(row)); }
};

/// Reads CSV, .sto or .mot. Throws InputError naming the file, line and
/// column for unreadable files, missing or non-numeric cells, NaN/Inf.
WaveformTable readWaveformTable(const std::string& path);

/// One channel to take from a table: its column and the factor to SI.
struct WaveformChannel {
    std::string name;        ///< the caller's name, e.g. "flexion"
    std::string column;      ///< column in the file, e.g. "flexion_deg"
    double toSi = 1;         ///< e.g. pi/180 for degrees, 1e-3 for mm
};

/// Periodic splines of the requested channels over one cycle.
class Waveforms {
public:
    /// Checks time (column `timeColumn`, seconds) strictly increases from
    /// >= 0 with no step over a tenth of the period, that the cycle fits in
    /// `period` (s), and that every channel exists. Throws InputError naming
    /// the file, column and value.
    Waveforms(const WaveformTable& table, const std::string& timeColumn,
              const std::vector<WaveformChannel>& channels, double period);

    const PeriodicSpline& get(const std::string& name) const;
    /// The channels' names, sorted.
    std::vector<std::string> getNames() const;
    /// The file column channel `name` was read from.
    const std::string& getColumn(const std::string& name) const;
    double getPeriod() const { return m_period; }
    const std::string& getSource() const { return m_source; }

private:
    std::map<std::string, PeriodicSpline> m_splines;
    std::map<std::string, std::string> m_columns;
    double m_period;
    std::string m_source;
};

}  // namespace kneewear
