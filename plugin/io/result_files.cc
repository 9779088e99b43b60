#include "io/result_files.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iterator>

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
    out.close();  // flushes: a full disk shows here
    if (!out) throw InputError(path, "write failed (disk full?)", "Free space; the checkpoint keeps the run's state");
}

}  // namespace

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream out = openForWriting(path);
    out << text;
    finish(out, path);
}

// Appends x as printf's %.9g would write it (the streams' setprecision(9)),
// without the stream's locale machinery: the .vtp of every simulation is the
// largest output, and formatting dominated writing it.
void appendNumber(std::string& text, double x, char end) {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 9);
    text.append(buf, r.ptr);
    text.push_back(end);
}

void writeVtp(const std::string& path, const SurfaceMesh& mesh, const std::vector<NamedColumn>& cellData) {
    std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                       "<PolyData>\n<Piece NumberOfPoints=\"" + std::to_string(mesh.vertices.size()) +
                       "\" NumberOfPolys=\"" + std::to_string(mesh.getNumElements()) +
                       "\">\n<Points>\n<DataArray type=\"Float64\" Name=\"position_mm\" NumberOfComponents=\"3\" "
                       "format=\"ascii\">\n";
    // At most 17 characters a number (%.9g with sign and exponent): one
    // allocation, not a doubling series of them.
    text.reserve(text.size() + 1024 + 17 * (3 * mesh.vertices.size() + (4 + cellData.size()) * mesh.triangles.size()));
    for (const SimTK::Vec3& v : mesh.vertices) {
        appendNumber(text, v[0] * 1e3, ' ');
        appendNumber(text, v[1] * 1e3, ' ');
        appendNumber(text, v[2] * 1e3, '\n');
    }
    text += "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& t : mesh.triangles)
        text += std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + '\n';
    text += "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    for (int e = 1; e <= mesh.getNumElements(); ++e) text += std::to_string(3 * e) + '\n';
    text += "</DataArray>\n</Polys>\n<CellData>\n";
    for (const auto& [name, values] : cellData) {
        text += "<DataArray type=\"Float64\" Name=\"" + name + "\" format=\"ascii\">\n";
        for (double v : values) appendNumber(text, v, '\n');
        text += "</DataArray>\n";
    }
    text += "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    writeTextFile(path, text);
}

void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& series) {
    std::ofstream out = openForWriting(path);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, file] : series)
        out << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
    finish(out, path);
}

void writeStoAndCsv(const std::string& base, const std::string& name, const std::vector<NamedColumn>& columns,
                    const std::vector<std::pair<std::string, std::string>>& headerFields) {
    const size_t rows = columns.empty() ? 0 : columns[0].second.size();
    std::ofstream sto = openForWriting(base + ".sto");
    std::ofstream csv = openForWriting(base + ".csv");
    sto << name << "\nversion=1\nnRows=" << rows << "\nnColumns=" << columns.size() << "\ninDegrees=yes\n";
    for (const auto& [key, value] : headerFields) sto << key << '=' << value << '\n';
    sto << "endheader\n";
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

std::string formatSimulationName(int simulation) {
    char name[32];
    std::snprintf(name, sizeof name, "simulation_%03d", simulation);
    return name;
}

std::vector<double> readVtpCellArray(const std::string& path, const std::string& name, size_t count) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot be opened for reading", "Give a .vtp kneewear wrote");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t tag = text.find("Name=\"" + name + "\"");
    const size_t start = tag == std::string::npos ? tag : text.find('>', tag);
    const size_t end = start == std::string::npos ? start : text.find("</DataArray>", start);
    if (end == std::string::npos) throw InputError(path, "has no array '" + name + "'", "Give a .vtp kneewear wrote");
    std::vector<double> values;
    const char* p = text.data() + start + 1;
    const char* const stop = text.data() + end;
    while (true) {
        while (p < stop && std::isspace(static_cast<unsigned char>(*p))) ++p;
        if (p >= stop) break;
        double x = 0;
        const std::from_chars_result r = std::from_chars(p, stop, x);
        if (r.ec != std::errc()) throw InputError(path, "array '" + name + "' holds a value that is not a number", "Rewrite it");
        values.push_back(x);
        p = r.ptr;
    }
    if (values.size() != count)
        throw InputError(path, "array '" + name + "' has " + std::to_string(values.size()) + " values, not " +
                                   std::to_string(count),
                         "Give the .vtp of this insert");
    return values;
}

}  // namespace kneewear
