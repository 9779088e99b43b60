#include "mesh/ply_header.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "common/input_error.h"

namespace kneewear {
namespace {

// Bytes of each PLY scalar type in binary files.
const std::map<std::string, int>& getTypeSizes() {
    static const std::map<std::string, int> sizes = {
        {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},   {"ushort", 2},
        {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
        {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
    return sizes;
}

struct Element {
    long long count = 0;
    long long minBytes = 0;   // binary: bytes per element at least (lists empty)
    long long minValues = 0;  // ascii: numbers per element at least
};

}  // namespace

void checkPlyHeader(const std::string& path) {
    // assimp reads a file as PLY by its extension or by a magic "ply" in any case.
    const auto lower = [](std::string t) {
        for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return t;
    };
    std::ifstream in(path, std::ios::binary);
    std::string line;
    const bool hasLine = static_cast<bool>(std::getline(in, line));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const bool magic = hasLine && lower(line.substr(0, 3)) == "ply";
    if (!magic && lower(std::filesystem::path(path).extension().string()) != ".ply") return;
    auto fail = [&](int lineNumber, const std::string& what) {
        throw InputError(path, "PLY header line " + std::to_string(lineNumber) + ": " + what,
                         "Export the mesh again (PLY, STL or OBJ); see the PLY format's header grammar");
    };
    if (!magic || line != "ply") fail(1, "the file does not start with the line 'ply'");
    const std::map<std::string, int>& sizes = getTypeSizes();
    std::string format;
    std::vector<Element> elements;
    int lineNumber = 1;
    bool ended = false;
    while (!ended && std::getline(in, line)) {
        ++lineNumber;
        if (lineNumber > 10000 || in.tellg() > (1 << 20)) fail(lineNumber, "no end_header in the first MiB");
        if (!line.empty() && line.back() == '\r') line.pop_back();
        // Header lines are printable ASCII: a control byte such as a vertical
        // tab would end a word for this parser but not a line for assimp's,
        // which then hangs reading the body.
        for (const char c : line)
            if (c != '\t' && (c < 0x20 || c > 0x7e))
                fail(lineNumber, "byte " + std::to_string(static_cast<unsigned char>(c)) +
                                     " is not printable ASCII (header lines end with a newline)");
        std::istringstream words(line);
        std::string keyword, extra;
        words >> keyword;
        if (keyword == "comment" || keyword == "obj_info") continue;
        if (keyword == "end_header") {
            if (words >> extra) fail(lineNumber, "'" + line + "' is not 'end_header'");
            ended = true;
        } else if (keyword == "format") {
            std::string version, extra;
            words >> format >> version;
            if ((format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") ||
                version != "1.0" || (words >> extra))
                fail(lineNumber, "'" + line + "' is not 'format ascii|binary_little_endian|binary_big_endian 1.0'");
        } else if (keyword == "element") {
            std::string name, extra;
            long long count = -1;
            if (!(words >> name >> count) || count < 0 || count > (1LL << 31) || (words >> extra))
                fail(lineNumber, "'" + line + "' is not 'element NAME COUNT' with a count in [0, 2^31]");
            elements.push_back({count, 0, 0});
        } else if (keyword == "property") {
            if (elements.empty()) fail(lineNumber, "a property before any element");
            std::string type, name, extra;
            words >> type;
            if (type == "list") {
                std::string countType, itemType;
                words >> countType >> itemType >> name;
                if (!sizes.count(countType) || !sizes.count(itemType) || name.empty() || (words >> extra))
                    fail(lineNumber, "'" + line + "' is not 'property list COUNT_TYPE ITEM_TYPE NAME' with PLY types");
                elements.back().minBytes += sizes.at(countType);
            } else {
                words >> name;
                if (!sizes.count(type) || name.empty() || (words >> extra))
                    fail(lineNumber, "'" + line + "': unknown property type or missing name (types: char, uchar, "
                                     "short, ushort, int, uint, float, double, int8 ... float64)");
                elements.back().minBytes += sizes.at(type);
            }
            ++elements.back().minValues;
        } else {
            fail(lineNumber, "unknown header line '" + line + "'");
        }
    }
    if (!ended) fail(lineNumber, "the header has no end_header line");
    if (format.empty()) fail(lineNumber, "the header has no format line");
    std::error_code ec;
    const long long body = static_cast<long long>(std::filesystem::file_size(path, ec)) - in.tellg();
    long long needed = 0;  // an ASCII number takes at least two bytes with its separator
    for (const Element& e : elements) needed += e.count * (format == "ascii" ? 2 * e.minValues : e.minBytes);
    if (needed > body)
        fail(lineNumber, "the element counts need at least " + std::to_string(needed) + " bytes of data; the file has " +
                             std::to_string(body));
}

}  // namespace kneewear
