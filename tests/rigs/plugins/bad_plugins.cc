// Rig plug-ins that must be refused (tests/rigs/registry_test.cc), built as
// modules with one of these defined:
//   KNEEWEAR_TEST_OTHER_VERSION  reports a kneewear version that is not this one
//   KNEEWEAR_TEST_REGISTERS_NOTHING  has the entry points but adds no rig
extern "C" __attribute__((visibility("default"))) const char* kneewear_rig_plugin_version() {
#ifdef KNEEWEAR_TEST_OTHER_VERSION
    return "0.0.1-other";
#else
    return KNEEWEAR_TEST_THIS_VERSION;
#endif
}
extern "C" __attribute__((visibility("default"))) void kneewear_rig_plugin_register() {}
