// The one way kneewear includes Simbody.
//
// Debian's Simbody 3.7 is compiled without NDEBUG, and the layout of its
// StateImpl differs with and without it: a translation unit that sees
// Simbody's headers with NDEBUG defined builds a different State than the
// library and crashes in realizeTopology(). Refuse to compile instead.
#pragma once

#ifdef NDEBUG
#error "kneewear: NDEBUG is defined, but Debian's Simbody 3.7 is built without it and its State layout depends on it. Remove -DNDEBUG (CMake Release/RelWithDebInfo add it; link kneewear::kneewear, which adds -UNDEBUG)."
#endif

// GCC 12 warns (falsely) of array bounds wherever Simbody's strided
// diagonal view is inlined (Mat33(scalar), Rotation()): it sizes the view of
// 3 elements at stride 4 as 12. The warnings are located in these headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <Simbody.h>
#pragma GCC diagnostic pop
