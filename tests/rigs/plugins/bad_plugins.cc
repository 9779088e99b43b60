// Rig plug-ins that must be refused (tests/rigs/registry_test.cc,
// tests/cli/plugin_consent.sh), built as modules with one of these defined:
//   KNEEWEAR_TEST_OTHER_VERSION      reports a kneewear version that is not this one
//   KNEEWEAR_TEST_REGISTERS_NOTHING  has the entry points but adds no rig
//   KNEEWEAR_TEST_NULL_VERSION       its version function returns NULL
//   KNEEWEAR_TEST_THROWS_INT         its registration throws an int
//   KNEEWEAR_TEST_EXITS              a constructor calls exit(0) inside dlopen
// Every one, once loaded, creates the file $KNEEWEAR_TEST_MARKER (if set):
// the proof that its code ran.
#include <cstdio>
#include <cstdlib>

namespace {

struct MarkOnLoad {
    MarkOnLoad() {
        if (const char* marker = std::getenv("KNEEWEAR_TEST_MARKER"))
            if (std::FILE* f = std::fopen(marker, "w")) std::fclose(f);
#ifdef KNEEWEAR_TEST_EXITS
        std::exit(0);
#endif
    }
} markOnLoad;

}  // namespace

extern "C" __attribute__((visibility("default"))) const char* kneewear_rig_plugin_version() {
#if defined(KNEEWEAR_TEST_OTHER_VERSION)
    return "0.0.1-other";
#elif defined(KNEEWEAR_TEST_NULL_VERSION)
    return nullptr;
#else
    return KNEEWEAR_TEST_THIS_VERSION;
#endif
}
extern "C" __attribute__((visibility("default"))) void kneewear_rig_plugin_register() {
#ifdef KNEEWEAR_TEST_THROWS_INT
    throw 42;
#endif
}
