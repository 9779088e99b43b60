// Result files for users' tools: VTK PolyData (.vtp) and ParaView series
// (.pvd) for ParaView, OpenSim storage (.sto) and CSV tables.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mesh/surface_mesh.h"

namespace kneewear {

/// A named per-element (cell) or per-row column of numbers; name carries the unit.
using NamedColumn = std::pair<std::string, std::vector<double>>;

/// ASCII VTK XML PolyData: the mesh (points in mm) with per-triangle arrays.
/// Throws InputError naming the path if it cannot be written.
void writeVtp(const std::string& path, const SurfaceMesh& mesh, const std::vector<NamedColumn>& cellData);

/// "simulation_NNN" (at least three digits): the stem of simulation N's files in a run's folder.
std::string formatSimulationName(int simulation);

/// The `count` values of array `name` of a .vtp writeVtp wrote. Throws
/// InputError naming the file for a missing array or another count.
std::vector<double> readVtpCellArray(const std::string& path, const std::string& name, size_t count);

/// Writes `text` to `path`; InputError naming the path if it cannot be
/// opened or the write fails (a full disk).
void writeTextFile(const std::string& path, const std::string& text);

/// ParaView collection: (time value, file name relative to the .pvd) pairs.
void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& series);

/// OpenSim storage (.sto, tab-separated, "inDegrees=yes" stated, then each
/// of `headerFields` as a "key=value" line) and a CSV with the same columns;
/// the first column is time.
void writeStoAndCsv(const std::string& pathWithoutExtension, const std::string& name,
                    const std::vector<NamedColumn>& columns,
                    const std::vector<std::pair<std::string, std::string>>& headerFields = {});

}  // namespace kneewear
