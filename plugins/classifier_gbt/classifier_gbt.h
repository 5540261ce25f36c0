// The classifier_gbt plugin's descriptor, for hosts that link its static library directly.
#pragma once

#include "sdk/affmap_plugin.h"

/// The descriptor of the gradient-boosted trees classifier (static storage, never NULL).
extern "C" const affmap_plugin_descriptor* classifier_gbt_descriptor(void);
