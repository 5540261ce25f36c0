// Checks a plugin descriptor before the host calls into it. Internal to plugin_host.
#pragma once

#include <string>

#include "sdk/affmap_plugin.h"

namespace affmap::plugin_host_detail {

/// "features" or "classifier" for a known kind, "" otherwise.
std::string KindName(const affmap_plugin_descriptor& descriptor);
/// The descriptor's kind as its raw 32-bit value: a plugin may have written any number there,
/// and loading such a value as the enum would be undefined behaviour.
uint32_t RawKind(const affmap_plugin_descriptor& descriptor);

/// "major.minor" of the ABI the descriptor declares.
std::string AbiText(const affmap_plugin_descriptor& descriptor);

/// True when this host supports the descriptor's ABI: the same major, a minor not newer.
bool AbiSupported(const affmap_plugin_descriptor& descriptor);

/// "" when this host can use the descriptor, else why not: another ABI major or a newer minor,
/// an unknown kind, an empty name or version, a missing create/destroy, or the kind's vtable
/// missing or with a null function. Reads only the ABI numbers before accepting the major.
std::string CheckDescriptor(const affmap_plugin_descriptor& descriptor);

}  // namespace affmap::plugin_host_detail
