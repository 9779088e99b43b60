// A check of PLY headers before assimp reads the file. Debian's assimp 5.2
// loops forever on some malformed ASCII headers (an unknown property type,
// found by fuzzing, tests/fuzz) and allocates what any element count asks
// for; this turns both into an InputError naming the line.
//
// Accepted: "ply", one "format ascii|binary_little_endian|binary_big_endian
// 1.0", "comment"/"obj_info" lines, "element NAME COUNT", "property TYPE
// NAME" and "property list COUNT_TYPE ITEM_TYPE NAME" with the PLY types
// (char uchar short ushort int uint float double and their int8..float64
// names), then "end_header". The counts must fit the file's size.
#pragma once

#include <string>

namespace kneewear {

/// For a file assimp would read as PLY (extension .ply, or a first line
/// starting "ply" in any case), throws InputError unless it starts with the
/// line "ply" and a valid header (as above); returns silently for others.
void checkPlyHeader(const std::string& path);

}  // namespace kneewear
