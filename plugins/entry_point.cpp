// The exported entry point of a plugin built as a loadable module. AFFMAP_PLUGIN_DESCRIPTOR names
// the plugin's descriptor function, which its static library also exposes to direct linkers.
#include "sdk/affmap_plugin.h"

extern "C" const affmap_plugin_descriptor* AFFMAP_PLUGIN_DESCRIPTOR(void);

extern "C" __attribute__((visibility("default"))) const affmap_plugin_descriptor* affmap_plugin_v1(
    void) {
  return AFFMAP_PLUGIN_DESCRIPTOR();
}
