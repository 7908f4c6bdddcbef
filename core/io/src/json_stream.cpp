#include "json_stream.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace routegraph::io::detail {
namespace {

using Json = nlohmann::json;

/// nlohmann SAX handler building small trees the way nlohmann's own DOM parser does (a stack
/// of the open containers), except that the elements of the streamed top-level array are
/// built one at a time and handed out when complete.
class ArrayStreamer {
 public:
  ArrayStreamer(const std::string& array_key, const std::function<void(Json&, std::size_t)>& on_element,
                JsonStreamResult& result)
      : array_key_(array_key), on_element_(on_element), result_(result) {}

  bool null() { return value(nullptr); }
  bool boolean(bool v) { return value(v); }
  bool number_integer(Json::number_integer_t v) { return value(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(v); }
  bool number_float(Json::number_float_t v, const std::string& /*text*/) { return value(v); }
  bool string(std::string& v) { return value(std::move(v)); }
  bool binary(Json::binary_t& v) { return value(std::move(v)); }

  bool start_object(std::size_t /*size*/) {
    stack_.push_back(place(Json::value_t::object));
    return true;
  }
  bool key(std::string& name) {
    if (stack_.size() == 1 && stack_.back() == &result_.rest && name == array_key_) {
      // A top-level member named like the streamed array: decided by its value (start_array).
      array_key_pending_ = true;
      member_ = nullptr;
      return true;
    }
    member_ = &(*stack_.back())[name];
    return true;
  }
  bool end_object() { return close(); }

  bool start_array(std::size_t /*size*/) {
    if (array_key_pending_) {
      array_key_pending_ = false;
      result_.rest.erase(array_key_);  // an earlier non-array member of that name loses
      result_.array_streamed = true;
      streaming_ = true;
      next_index_ = 0;
      return true;
    }
    stack_.push_back(place(Json::value_t::array));
    return true;
  }
  bool end_array() {
    if (streaming_ && stack_.size() == 1) {  // the streamed array itself ends
      streaming_ = false;
      return true;
    }
    return close();
  }

  bool parse_error(std::size_t position, const std::string& /*last_token*/, const nlohmann::detail::exception& error) {
    result_.syntax_error = JsonSyntaxError{position, error.what()};
    return false;
  }

 private:
  template <typename Value>
  bool value(Value&& v) {
    Json* slot = place(std::forward<Value>(v));
    if (slot == &element_) hand_out();  // a scalar element of the streamed array
    return true;
  }

  /// Where a new value goes: the document itself, the next element of the open array, the
  /// member just named, or (in the streamed array) the element being built.
  template <typename Value>
  Json* place(Value&& v) {
    if (array_key_pending_) {  // the member named like the array is no array: keep it in `rest`
      array_key_pending_ = false;
      result_.array_streamed = false;
      member_ = &result_.rest[array_key_];
    }
    if (stack_.empty()) {
      result_.rest = Json(std::forward<Value>(v));
      return &result_.rest;
    }
    if (streaming_ && stack_.size() == 1) {
      element_ = Json(std::forward<Value>(v));
      return &element_;
    }
    Json& parent = *stack_.back();
    if (parent.is_array()) {
      parent.emplace_back(std::forward<Value>(v));
      return &parent.back();
    }
    *member_ = Json(std::forward<Value>(v));
    return member_;
  }

  bool close() {
    const Json* closed = stack_.back();
    stack_.pop_back();
    if (closed == &element_) hand_out();
    return true;
  }

  void hand_out() {
    on_element_(element_, next_index_++);
    element_ = Json();
  }

  const std::string& array_key_;
  const std::function<void(Json&, std::size_t)>& on_element_;
  JsonStreamResult& result_;
  std::vector<Json*> stack_;
  Json* member_ = nullptr;
  Json element_;
  bool array_key_pending_ = false;
  bool streaming_ = false;
  std::size_t next_index_ = 0;
};

/// A one-pass JSON parser for the common case, feeding the same SAX events as nlohmann's parser
/// (start/end of containers, keys, values of the same types: integers as number_integer or
/// number_unsigned when they fit in 64 bits, otherwise doubles; strings decoded the same way).
/// It scans the text with pointers instead of nlohmann's character-by-character lexer. It
/// reports no errors: it returns false at the first thing it does not accept (any syntax error,
/// a byte-order mark, a number out of the double range), and the caller re-reads the document
/// with nlohmann's parser, which produces the error message (docs/performance.md).
template <typename Handler>
class FastJsonParser {
 public:
  FastJsonParser(std::string_view text, Handler& handler) : p_(text.data()), end_(text.data() + text.size()), handler_(handler) {}

  bool parse() {
    std::vector<bool> in_object;  // the open containers, innermost last (iterative: any depth)
    for (;;) {
      // A value.
      blanks();
      if (p_ == end_) return false;
      const char c = *p_;
      if (c == '{') {
        ++p_;
        handler_.start_object(static_cast<std::size_t>(-1));
        blanks();
        if (p_ != end_ && *p_ == '}') {
          ++p_;
          handler_.end_object();
        } else {
          in_object.push_back(true);
          if (!member_key()) return false;
          continue;
        }
      } else if (c == '[') {
        ++p_;
        handler_.start_array(static_cast<std::size_t>(-1));
        blanks();
        if (p_ != end_ && *p_ == ']') {
          ++p_;
          handler_.end_array();
        } else {
          in_object.push_back(false);
          continue;
        }
      } else if (!scalar()) {
        return false;
      }
      // After a value: a separator, or the end of containers.
      for (;;) {
        if (in_object.empty()) {
          blanks();
          return p_ == end_;
        }
        blanks();
        if (p_ == end_) return false;
        const char next = *p_++;
        if (next == ',') {
          if (in_object.back() && !member_key()) return false;
          break;  // the next value
        }
        if (next == (in_object.back() ? '}' : ']')) {
          in_object.back() ? handler_.end_object() : handler_.end_array();
          in_object.pop_back();
          continue;
        }
        return false;
      }
    }
  }

 private:
  void blanks() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
  }

  /// `"key"` `:`, handed to the handler.
  bool member_key() {
    blanks();
    if (p_ == end_ || *p_ != '"' || !string()) return false;
    handler_.key(buffer_);
    blanks();
    if (p_ == end_ || *p_ != ':') return false;
    ++p_;
    return true;
  }

  bool scalar() {
    const char c = *p_;
    if (c == '"') {
      if (!string()) return false;
      handler_.string(buffer_);
      return true;
    }
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    if (literal("true")) return handler_.boolean(true), true;
    if (literal("false")) return handler_.boolean(false), true;
    if (literal("null")) return handler_.null(), true;
    return false;
  }

  bool literal(std::string_view word) {
    if (static_cast<std::size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) return false;
    p_ += word.size();
    return true;
  }

  /// RFC 8259 number; integers as nlohmann gives them (int64 if negative, uint64 otherwise,
  /// a double when out of their range), the rest as the nearest double.
  bool number() {
    const char* start = p_;
    bool integer = true;
    if (*p_ == '-') ++p_;
    if (p_ == end_) return false;
    if (*p_ == '0') {
      ++p_;
    } else if (*p_ >= '1' && *p_ <= '9') {
      while (p_ != end_ && *p_ >= '0' && *p_ <= '9') ++p_;
    } else {
      return false;
    }
    if (p_ != end_ && *p_ == '.') {
      integer = false;
      ++p_;
      if (!digits()) return false;
    }
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      integer = false;
      ++p_;
      if (p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (!digits()) return false;
    }
    if (integer) {
      if (*start == '-') {
        std::int64_t value = 0;
        if (std::from_chars(start, p_, value).ec == std::errc()) return handler_.number_integer(value), true;
      } else {
        std::uint64_t value = 0;
        if (std::from_chars(start, p_, value).ec == std::errc()) return handler_.number_unsigned(value), true;
      }
    }
    double value = 0.0;
    const auto result = std::from_chars(start, p_, value);
    if (result.ec != std::errc() || result.ptr != p_ || !std::isfinite(value)) return false;  // nlohmann: overflow error
    number_text_.assign(start, p_);
    handler_.number_float(value, number_text_);
    return true;
  }

  bool digits() {
    const char* start = p_;
    while (p_ != end_ && *p_ >= '0' && *p_ <= '9') ++p_;
    return p_ != start;
  }

  /// At the opening quote; decodes into buffer_ (escapes, \u with surrogate pairs to UTF-8) and
  /// checks UTF-8 as nlohmann does. False for anything nlohmann refuses.
  bool string() {
    ++p_;
    buffer_.clear();
    for (;;) {
      const char* run = p_;
      while (p_ != end_ && static_cast<unsigned char>(*p_) >= 0x20 && static_cast<unsigned char>(*p_) < 0x80 &&
             *p_ != '"' && *p_ != '\\')
        ++p_;
      buffer_.append(run, p_);
      if (p_ == end_) return false;
      const unsigned char c = static_cast<unsigned char>(*p_);
      if (c == '"') {
        ++p_;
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

  bool escape() {
    ++p_;
    if (p_ == end_) return false;
    const char c = *p_++;
    switch (c) {
      case '"': buffer_ += '"'; return true;
      case '\\': buffer_ += '\\'; return true;
      case '/': buffer_ += '/'; return true;
      case 'b': buffer_ += '\b'; return true;
      case 'f': buffer_ += '\f'; return true;
      case 'n': buffer_ += '\n'; return true;
      case 'r': buffer_ += '\r'; return true;
      case 't': buffer_ += '\t'; return true;
      case 'u': break;
      default: return false;
    }
    int code = hex4();
    if (code < 0) return false;
    if (code >= 0xDC00 && code <= 0xDFFF) return false;  // a low surrogate alone
    if (code >= 0xD800 && code <= 0xDBFF) {             // needs its low surrogate
      if (end_ - p_ < 2 || p_[0] != '\\' || p_[1] != 'u') return false;
      p_ += 2;
      const int low = hex4();
      if (low < 0xDC00 || low > 0xDFFF) return false;
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(code);
    return true;
  }

  int hex4() {
    if (end_ - p_ < 4) return -1;
    int value = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = *p_++;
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
      buffer_ += static_cast<char>(code);
    } else if (code < 0x800) {
      buffer_ += static_cast<char>(0xC0 | (code >> 6));
      buffer_ += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      buffer_ += static_cast<char>(0xE0 | (code >> 12));
      buffer_ += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      buffer_ += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      buffer_ += static_cast<char>(0xF0 | (code >> 18));
      buffer_ += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      buffer_ += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      buffer_ += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  /// One multi-byte UTF-8 character, well-formed as RFC 3629 (the ranges nlohmann's lexer checks).
  bool utf8_sequence() {
    const auto byte = [&](std::ptrdiff_t i) { return static_cast<unsigned char>(p_[i]); };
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
    if (end_ - p_ < length) return false;
    if (byte(1) < low || byte(1) > high) return false;
    for (std::ptrdiff_t i = 2; i < length; ++i)
      if (byte(i) < 0x80 || byte(i) > 0xBF) return false;
    buffer_.append(p_, p_ + length);
    p_ += length;
    return true;
  }

  const char* p_;
  const char* end_;
  Handler& handler_;
  std::string buffer_;
  std::string number_text_;
};

}  // namespace

JsonStreamResult stream_json_array(std::string_view text, const std::string& array_key,
                                   const std::function<void(Json& element, std::size_t index)>& on_element) {
  {
    JsonStreamResult result;
    ArrayStreamer streamer(array_key, on_element, result);
    if (FastJsonParser<ArrayStreamer>(text, streamer).parse()) return result;
  }
  // Not accepted by the fast parser (a syntax error, or one of the rare inputs it leaves
  // alone): nlohmann reads it again from the start, handing out the elements again from index 0.
  JsonStreamResult result;
  ArrayStreamer streamer(array_key, on_element, result);
  Json::sax_parse(text.begin(), text.end(), &streamer);
  return result;
}

}  // namespace routegraph::io::detail
