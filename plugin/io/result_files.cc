#include "io/result_files.h"

#include <fstream>
#include <iomanip>

#include "common/input_error.h"

namespace kneewear {
namespace {

std::ofstream openForWriting(const std::string& path) {
    std::ofstream out(path);
    if (!out) throw InputError(path, "cannot be written", "Check that the output folder exists and is writable");
    out << std::setprecision(9);
    return out;
}

void finish(std::ofstream& out, const std::string& path) {
    out.flush();
    if (!out) throw InputError(path, "write failed (disk full?)", "Free space; the checkpoint keeps the run's state");
}

}  // namespace

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream out = openForWriting(path);
    out << text;
    finish(out, path);
}

void writeVtp(const std::string& path, const SurfaceMesh& mesh, const std::vector<NamedColumn>& cellData) {
    std::ofstream out = openForWriting(path);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << mesh.vertices.size() << "\" NumberOfPolys=\""
        << mesh.getNumElements() << "\">\n<Points>\n<DataArray type=\"Float64\" Name=\"position_mm\" "
        << "NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const SimTK::Vec3& v : mesh.vertices) out << v[0] * 1e3 << ' ' << v[1] * 1e3 << ' ' << v[2] * 1e3 << '\n';
    out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& t : mesh.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    for (int e = 1; e <= mesh.getNumElements(); ++e) out << 3 * e << '\n';
    out << "</DataArray>\n</Polys>\n<CellData>\n";
    for (const auto& [name, values] : cellData) {
        out << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
        for (double v : values) out << v << '\n';
        out << "</DataArray>\n";
    }
    out << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    finish(out, path);
}

void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& series) {
    std::ofstream out = openForWriting(path);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, file] : series)
        out << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
    finish(out, path);
}

void writeStoAndCsv(const std::string& base, const std::string& name, const std::vector<NamedColumn>& columns) {
    const size_t rows = columns.empty() ? 0 : columns[0].second.size();
    std::ofstream sto = openForWriting(base + ".sto");
    std::ofstream csv = openForWriting(base + ".csv");
    sto << name << "\nversion=1\nnRows=" << rows << "\nnColumns=" << columns.size()
        << "\ninDegrees=yes\nendheader\n";
    for (size_t c = 0; c < columns.size(); ++c) {
        sto << (c ? "\t" : "") << columns[c].first;
        csv << (c ? "," : "") << columns[c].first;
    }
    sto << '\n';
    csv << '\n';
    for (size_t r = 0; r < rows; ++r) {
        for (size_t c = 0; c < columns.size(); ++c) {
            sto << (c ? "\t" : "") << columns[c].second[r];
            csv << (c ? "," : "") << columns[c].second[r];
        }
        sto << '\n';
        csv << '\n';
    }
    finish(sto, base + ".sto");
    finish(csv, base + ".csv");
}

}  // namespace kneewear
