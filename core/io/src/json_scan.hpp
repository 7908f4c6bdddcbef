#pragma once
// Scanning JSON text (not installed): blanks, strings and numbers, decoded exactly as nlohmann
// decodes them. Shared by the one-pass JSON parser (json_stream.cpp) and the typed GeoJSON
// feature reader (geojson_typed.cpp). It reports no errors: a false return means "not accepted
// here", and the caller steps aside to a reader that reports it (docs/performance.md).
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

namespace routegraph::io::detail {

/// A JSON number as nlohmann's parser delivers it: an integer that fits in 64 bits (int64 when
/// negative, uint64 otherwise), else the nearest double.
struct JsonNumber {
  enum class Kind { signed_integer, unsigned_integer, floating };
  Kind kind = Kind::floating;
  std::int64_t signed_value = 0;
  std::uint64_t unsigned_value = 0;
  double floating_value = 0.0;
  const char* begin = nullptr;  ///< its text
  const char* end = nullptr;

  /// What nlohmann's `get<double>()` gives for it (a cast of the integer, e.g. -0 is +0.0).
  double as_double() const noexcept {
    switch (kind) {
      case Kind::signed_integer: return static_cast<double>(signed_value);
      case Kind::unsigned_integer: return static_cast<double>(unsigned_value);
      case Kind::floating: break;
    }
    return floating_value;
  }
};

/// Bytes that stand for themselves in a JSON string: printable ASCII but the quote and the
/// backslash (a table: the scanner's inner loop).
struct JsonPlainBytes {
  bool byte[256];
  constexpr JsonPlainBytes() : byte() {
    for (int c = 0; c < 256; ++c) byte[c] = c >= 0x20 && c < 0x80 && c != '"' && c != '\\';
  }
};
inline constexpr JsonPlainBytes kJsonPlainByte{};

/// A position in a JSON text and the tokens at it. `p` is public so that a caller may save it
/// and go back.
class JsonScanner {
 public:
  JsonScanner(const char* begin, const char* end) : p(begin), end(end) {}

  const char* p;
  const char* end;
  /// The last string read by string(), decoded (UTF-8).
  std::string buffer;

  void blanks() noexcept {
    while (p != end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
  }

  /// After blanks: true and past it when the next character is `c`.
  bool take(char c) noexcept {
    blanks();
    if (p == end || *p != c) return false;
    ++p;
    return true;
  }

  /// After blanks, the next character (0 at the end).
  char peek() noexcept {
    blanks();
    return p == end ? '\0' : *p;
  }

  bool literal(std::string_view word) noexcept {
    if (static_cast<std::size_t>(end - p) < word.size() || std::string_view(p, word.size()) != word) return false;
    p += word.size();
    return true;
  }

  /// RFC 8259 number at `p`; false for bad syntax and for a number beyond the double range
  /// (nlohmann refuses it too).
  bool number(JsonNumber& out) noexcept {
    const char* start = p;
    bool integer = true;
    if (p != end && *p == '-') ++p;
    if (p == end) return false;
    if (*p == '0') {
      ++p;
    } else if (*p >= '1' && *p <= '9') {
      while (p != end && *p >= '0' && *p <= '9') ++p;
    } else {
      return false;
    }
    if (p != end && *p == '.') {
      integer = false;
      ++p;
      if (!digits()) return false;
    }
    if (p != end && (*p == 'e' || *p == 'E')) {
      integer = false;
      ++p;
      if (p != end && (*p == '+' || *p == '-')) ++p;
      if (!digits()) return false;
    }
    out.begin = start;
    out.end = p;
    if (integer) {
      if (*start == '-') {
        if (std::from_chars(start, p, out.signed_value).ec == std::errc()) return out.kind = JsonNumber::Kind::signed_integer, true;
      } else {
        if (std::from_chars(start, p, out.unsigned_value).ec == std::errc()) return out.kind = JsonNumber::Kind::unsigned_integer, true;
      }
    }
    const auto result = std::from_chars(start, p, out.floating_value);
    if (result.ec != std::errc() || result.ptr != p || !std::isfinite(out.floating_value)) return false;
    out.kind = JsonNumber::Kind::floating;
    return true;
  }

  /// At the opening quote; decodes into `buffer` (escapes, \u with surrogate pairs to UTF-8) and
  /// checks UTF-8 as nlohmann does. False for anything nlohmann refuses.
  bool string() {
    ++p;
    buffer.clear();
    return string_rest();
  }

  /// string() without a copy when it can: `out` is the string's text itself when it is plain
  /// ASCII without escapes (the usual case), else `buffer` decoded as by string().
  bool string_view(std::string_view& out) {
    const char* run = ++p;
    ascii_run();
    if (p != end && *p == '"') {
      out = std::string_view(run, static_cast<std::size_t>(p - run));
      ++p;
      return true;
    }
    buffer.assign(run, p);
    if (!string_rest()) return false;
    out = buffer;
    return true;
  }

 private:
  void ascii_run() noexcept {
    while (p != end && kJsonPlainByte.byte[static_cast<unsigned char>(*p)]) ++p;
  }

  /// The rest of a string after the opening quote, appended to `buffer`.
  bool string_rest() {
    for (;;) {
      const char* run = p;
      ascii_run();
      buffer.append(run, p);
      if (p == end) return false;
      const unsigned char c = static_cast<unsigned char>(*p);
      if (c == '"') {
        ++p;
        return true;
      }
      if (c == '\\') {
        if (!escape()) return false;
      } else if (c < 0x20) {
        return false;
      } else if (!utf8_sequence()) {
        return false;
      }
    }
  }

  bool digits() noexcept {
    const char* start = p;
    while (p != end && *p >= '0' && *p <= '9') ++p;
    return p != start;
  }

  bool escape() {
    ++p;
    if (p == end) return false;
    const char c = *p++;
    switch (c) {
      case '"': buffer += '"'; return true;
      case '\\': buffer += '\\'; return true;
      case '/': buffer += '/'; return true;
      case 'b': buffer += '\b'; return true;
      case 'f': buffer += '\f'; return true;
      case 'n': buffer += '\n'; return true;
      case 'r': buffer += '\r'; return true;
      case 't': buffer += '\t'; return true;
      case 'u': break;
      default: return false;
    }
    int code = hex4();
    if (code < 0) return false;
    if (code >= 0xDC00 && code <= 0xDFFF) return false;  // a low surrogate alone
    if (code >= 0xD800 && code <= 0xDBFF) {             // needs its low surrogate
      if (end - p < 2 || p[0] != '\\' || p[1] != 'u') return false;
      p += 2;
      const int low = hex4();
      if (low < 0xDC00 || low > 0xDFFF) return false;
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(code);
    return true;
  }

  int hex4() noexcept {
    if (end - p < 4) return -1;
    int value = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = *p++;
      int digit;
      if (h >= '0' && h <= '9') digit = h - '0';
      else if (h >= 'a' && h <= 'f') digit = h - 'a' + 10;
      else if (h >= 'A' && h <= 'F') digit = h - 'A' + 10;
      else return -1;
      value = value * 16 + digit;
    }
    return value;
  }

  void append_utf8(int code) {
    if (code < 0x80) {
      buffer += static_cast<char>(code);
    } else if (code < 0x800) {
      buffer += static_cast<char>(0xC0 | (code >> 6));
      buffer += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      buffer += static_cast<char>(0xE0 | (code >> 12));
      buffer += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      buffer += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      buffer += static_cast<char>(0xF0 | (code >> 18));
      buffer += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      buffer += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      buffer += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  /// One multi-byte UTF-8 character, well-formed as RFC 3629 (the ranges nlohmann's lexer checks).
  bool utf8_sequence() {
    const auto byte = [&](std::ptrdiff_t i) { return static_cast<unsigned char>(p[i]); };
    const unsigned char c = byte(0);
    std::ptrdiff_t length;
    unsigned char low = 0x80, high = 0xBF;  // range of the second byte
    if (c >= 0xC2 && c <= 0xDF) length = 2;
    else if (c == 0xE0) length = 3, low = 0xA0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) length = 3;
    else if (c == 0xED) length = 3, high = 0x9F;
    else if (c == 0xF0) length = 4, low = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) length = 4;
    else if (c == 0xF4) length = 4, high = 0x8F;
    else return false;
    if (end - p < length) return false;
    if (byte(1) < low || byte(1) > high) return false;
    for (std::ptrdiff_t i = 2; i < length; ++i)
      if (byte(i) < 0x80 || byte(i) > 0xBF) return false;
    buffer.append(p, p + length);
    p += length;
    return true;
  }
};

}  // namespace routegraph::io::detail
