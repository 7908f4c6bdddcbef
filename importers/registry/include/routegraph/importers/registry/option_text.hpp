#pragma once
// Option values given as text (command lines, configuration): numbers, X,Y and LAT,LON.
// Every function throws routegraph::UsageError (routegraph/error.hpp) naming `what` for text it cannot read.
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"
#include "routegraph/error.hpp"

namespace routegraph::importers {

/// The whole text as a finite double ("+" allowed in front, no blanks, no locale).
double parse_number(const std::string& text, const std::string& what);
/// "X,Y" -> point (units the caller's).
model::Vec2 parse_xy(const std::string& text, const std::string& what);
/// "LAT,LON" in degrees, range-checked ([-90, 90], [-180, 180]), then up to `extra` more
/// numbers (what they mean is the caller's: an altitude, a yaw); `form` names the syntax in
/// errors ("LAT,LON[,ALT]"). Returns lat, lon and the extras given.
std::vector<double> parse_latlon(const std::string& text, const std::string& what, const std::string& form,
                                 std::size_t extra);
/// Splits at commas, keeping empty fields ("a,,b" -> three).
std::vector<std::string> split_commas(const std::string& text);

}  // namespace routegraph::importers
