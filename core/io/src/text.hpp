#pragma once
// Text helpers shared by the writers and readers of this module (not installed).
#include <optional>
#include <string>
#include <string_view>

namespace routegraph::io::detail {

/// Shortest decimal text that reads back (from_chars) to exactly `value`; locale independent.
/// NaN and infinities come out as "nan", "-nan", "inf", "-inf".
std::string format_shortest(double value);

/// Fixed-point text with `decimals` digits after the point, locale independent, "-0.00" folded
/// to "0.00". For pictures, where pixels need no more.
std::string format_fixed(double value, int decimals);

/// Like format_fixed, without trailing zeros (and without a trailing point): 43, 2.4, -0.125.
std::string format_trimmed(double value, int decimals);

/// Reads a whole string as a double: optional surrounding ASCII blanks, optional sign, decimal
/// or exponent notation, and the tokens nan / inf / infinity. nullopt for anything else
/// (empty, trailing text, hexadecimal, out of the double range).
std::optional<double> parse_number(std::string_view text);

/// Escapes text for XML attribute values and character data: & < > " ' and control
/// characters become character references, so any string survives a round trip.
std::string xml_escape(std::string_view text);

/// Line (1-based) and column (1-based, in bytes) of byte `offset` in `text`.
struct TextPosition {
  int line = 1;
  int column = 1;
};
TextPosition position_of(std::string_view text, std::size_t offset);

/// Line of the first NUL byte, if any: such text is binary, not XML or JSON.
std::optional<int> first_nul_line(std::string_view text);

/// True when `text` holds nothing but blanks.
bool is_blank(std::string_view text);

}  // namespace routegraph::io::detail
