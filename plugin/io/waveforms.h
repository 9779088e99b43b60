// Machine input waveforms over one cycle: read from CSV or OpenSim .sto/.mot,
// checked, converted to SI and interpolated by periodic cubic splines.
//
// CSV: '#' comment lines, then a header row of column names, then numbers.
// Column names carry their unit: time_s, and e.g. flexion_deg, ap_mm,
// ie_deg, axial_N. .sto/.mot: OpenSim storage (header up to "endheader",
// then tab- or space-separated labels and rows); its "inDegrees=yes|no" is
// read and sets the unit of the angle channels a study does not give one. A
// UTF-8 byte order mark before the header is ignored. Messages name rows by
// their line in the file (path:line).
//
// Each channel's value in SI is toSi(unit) x (scale x cell + offset): a
// column stored negative takes scale = -1. Time is in seconds, milliseconds
// or percent of the cycle. A row at t_0 + period, if present, must repeat
// the first row (it closes the cycle) and is dropped; a measured cycle that
// does not close can be closed explicitly, by blending the jump linearly
// over the cycle's last stated fraction (reported). A phase shift starts the
// run's cycle part-way into the file's.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "numerics/periodic_spline.h"

namespace kneewear {

/// A table of numbers read from a waveform file.
struct WaveformTable {
    std::string source;                 ///< file path, for messages
    std::vector<std::string> columns;   ///< column names
    std::vector<std::vector<double>> data;  ///< one vector per column
    std::vector<int> lines;             ///< each data row's line number in the file (1-based)
    std::optional<bool> inDegrees;      ///< an OpenSim header's inDegrees, if it has one

    /// "path:line" of data row `row` (0-based), for messages.
    std::string locateRow(size_t row) const { return source + ":" + std::to_string(lines.at(row)); }
    /// Column `name`'s values, or null when the table has none.
    const std::vector<double>* findColumn(const std::string& name) const;
    /// Column `name`'s values. Throws InputError naming the file and the column.
    const std::vector<double>& getColumn(const std::string& name) const;
};

/// Reads CSV, .sto or .mot. Throws InputError naming the file, line and
/// column for unreadable files, missing or non-numeric cells, NaN/Inf.
WaveformTable readWaveformTable(const std::string& path);

/// The factor from a waveform unit to SI: "deg", "rad", "mm", "m", "N",
/// "N m", "s", "ms". Throws std::invalid_argument for any other, listing them.
double getWaveformUnitToSi(const std::string& unit);
/// What a unit measures: "angle", "length", "force", "torque" or "time".
std::string getWaveformQuantity(const std::string& unit);

/// One channel to take from a table.
struct WaveformChannel {
    std::string name;        ///< the caller's name, e.g. "flexion"
    std::string column;      ///< column in the file, e.g. "flexion_deg"
    std::string unit;        ///< the column's unit (getWaveformUnitToSi), e.g. "deg"
    double scale = 1;        ///< multiplies each cell (-1 flips a sign), dimensionless
    double offset = 0;       ///< added after the scale, in `unit`
    /// Anatomical and so side-dependent (internal rotation, varus, medial
    /// positive): readStudyWaveforms turns it into the machine's axes by the
    /// study's side (getAnatomicalSign).
    bool sided = false;
};

enum class WaveformTimeUnit { Second, Millisecond, PercentOfCycle };

/// How a table's time column maps onto the run's cycle.
struct WaveformTiming {
    std::string timeColumn = "time_s";
    double period = 1;                                 ///< cycle duration (s)
    WaveformTimeUnit timeUnit = WaveformTimeUnit::Second;
    /// Fraction of the cycle (0 <= f < 1): the run's t = 0 is the file's
    /// cycle at f x period.
    double phaseShift = 0;
    /// Fraction of the cycle (0 <= f <= 0.5) over whose end a closing row
    /// that differs from the first is blended into it; 0: it must match.
    double closingSpan = 0;
};

/// Periodic splines of the requested channels over one cycle.
class Waveforms {
public:
    /// Checks time strictly increases from >= 0 with no step over a tenth of
    /// the period, that the cycle fits in the period, and that every channel
    /// exists. Throws InputError naming the file, column and value. Each
    /// closing blend is reported in `notes` (column, jump, span).
    Waveforms(const WaveformTable& table, const WaveformTiming& timing, const std::vector<WaveformChannel>& channels,
              std::vector<std::string>* notes = nullptr);

    /// No channels yet, of `period` (s), from `source` (for messages); add() fills it.
    Waveforms(double period, std::string source) : m_period(period), m_source(std::move(source)) {}

    /// Adds `other`'s channels (another file's, of the same period).
    /// Throws std::invalid_argument for a channel both have or another period.
    void merge(const Waveforms& other);

    /// Adds channel `name` (SI), described in messages as `column` (e.g. a
    /// channel converted from others). Throws std::invalid_argument for a
    /// channel it has or another period.
    void add(const std::string& name, const std::string& column, PeriodicSpline spline);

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
