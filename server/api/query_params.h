// Strict parsing of query parameters: unknown names, repeats, and values that are not wholly a
// number in range are refused, with a message naming the parameter.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>

#include <httplib.h>

#include "core/status.h"

namespace affmap::api {

/// Ok when every parameter is one of `allowed` and none repeats; else kInvalidArgument.
Status CheckParams(const httplib::Request& req, std::initializer_list<const char*> allowed);
/// An integer parameter in [min, max], or the fallback when absent.
Result<int64_t> IntParam(const httplib::Request& req, const char* name, int64_t fallback,
                         int64_t min, int64_t max);
/// A finite number parameter in [min, max], or nothing when absent.
Result<std::optional<double>> NumberParam(const httplib::Request& req, const char* name,
                                          double min, double max);
/// A parameter's text, or nothing.
std::optional<std::string> TextParam(const httplib::Request& req, const char* name);
/// A list of `count` finite numbers separated by commas ("1,2,3").
Result<std::optional<std::vector<double>>> NumberListParam(const httplib::Request& req,
                                                           const char* name, size_t count);
/// An id from a path match (a positive integer); kNotFound naming the kind otherwise.
Result<int64_t> PathId(const std::string& text, const char* kind);
/// Parses a whole string as a finite double.
std::optional<double> ParseNumber(const std::string& text);

}  // namespace affmap::api
