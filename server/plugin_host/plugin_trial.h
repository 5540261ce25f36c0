// Makes and destroys one instance of a plugin to prove it works. Internal to plugin_host.
#pragma once

#include <string>
#include <vector>

#include "sdk/affmap_plugin.h"

namespace affmap::plugin_host_detail {

/// Calls create("{}") and destroy on a checked descriptor; for a feature plugin also reads the
/// feature names into feature_names_out. Returns "" on success, else "create failed: <the
/// plugin's message>" or what was wrong with the feature names. Never lets an exception out.
std::string TryInstance(const affmap_plugin_descriptor& descriptor,
                        std::vector<std::string>* feature_names_out);

}  // namespace affmap::plugin_host_detail
