// The pin-on-disc rig as a plug-in for the `kneewear` command:
//   kneewear rigs --plugin ./libpin_on_disc.so
//   kneewear run pin_on_disc.toml --plugin ./libpin_on_disc.so
#include "pin_on_disc.h"
#include "registry.h"

KNEEWEAR_RIG_PLUGIN(pin_on_disc::registerPinOnDisc)
