#include "json_stream.hpp"

#include "json_scan.hpp"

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
                const ElementReader& read_element, JsonStreamResult& result)
      : array_key_(array_key), on_element_(on_element), read_element_(read_element), result_(result) {}

  /// True when the next value is an element of the streamed array (for FastJsonParser).
  bool at_streamed_element() const noexcept { return streaming_ && stack_.size() == 1 && read_element_; }

  /// Offers the element at `scan` to the typed reader: true when it read it whole; otherwise
  /// the scanner is put back and the element is parsed into a tree as usual.
  bool read_typed(JsonScanner& scan) {
    const char* start = scan.p;
    if (read_element_(scan, next_index_)) {
      ++next_index_;
      return true;
    }
    scan.p = start;
    return false;
  }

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
  const ElementReader& read_element_;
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
/// It scans the text with pointers (json_scan.hpp) instead of nlohmann's character-by-character
/// lexer. It reports no errors: it returns false at the first thing it does not accept (any
/// syntax error, a byte-order mark, a number out of the double range), and the caller re-reads
/// the document with nlohmann's parser, which produces the error message (docs/performance.md).
/// Elements of the streamed array are first offered to the handler's typed reader
/// (ArrayStreamer::read_typed): what it reads produces no events.
template <typename Handler>
class FastJsonParser {
 public:
  FastJsonParser(std::string_view text, Handler& handler) : scan_(text.data(), text.data() + text.size()), handler_(handler) {}

  bool parse() {
    std::vector<bool> in_object;  // the open containers, innermost last (iterative: any depth)
    for (;;) {
      // A value.
      scan_.blanks();
      if (scan_.p == scan_.end) return false;
      const char c = *scan_.p;
      if (handler_.at_streamed_element() && handler_.read_typed(scan_)) {
        // read whole by the typed reader
      } else if (c == '{') {
        ++scan_.p;
        handler_.start_object(static_cast<std::size_t>(-1));
        if (scan_.peek() == '}') {
          ++scan_.p;
          handler_.end_object();
        } else {
          in_object.push_back(true);
          if (!member_key()) return false;
          continue;
        }
      } else if (c == '[') {
        ++scan_.p;
        handler_.start_array(static_cast<std::size_t>(-1));
        if (scan_.peek() == ']') {
          ++scan_.p;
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
          scan_.blanks();
          return scan_.p == scan_.end;
        }
        scan_.blanks();
        if (scan_.p == scan_.end) return false;
        const char next = *scan_.p++;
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
  /// `"key"` `:`, handed to the handler.
  bool member_key() {
    if (scan_.peek() != '"' || !scan_.string()) return false;
    handler_.key(scan_.buffer);
    return scan_.take(':');
  }

  bool scalar() {
    const char c = *scan_.p;
    if (c == '"') {
      if (!scan_.string()) return false;
      handler_.string(scan_.buffer);
      return true;
    }
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    if (scan_.literal("true")) return handler_.boolean(true), true;
    if (scan_.literal("false")) return handler_.boolean(false), true;
    if (scan_.literal("null")) return handler_.null(), true;
    return false;
  }

  bool number() {
    JsonNumber number;
    if (!scan_.number(number)) return false;
    switch (number.kind) {
      case JsonNumber::Kind::signed_integer: handler_.number_integer(number.signed_value); break;
      case JsonNumber::Kind::unsigned_integer: handler_.number_unsigned(number.unsigned_value); break;
      case JsonNumber::Kind::floating:
        number_text_.assign(number.begin, number.end);
        handler_.number_float(number.floating_value, number_text_);
        break;
    }
    return true;
  }

  JsonScanner scan_;
  Handler& handler_;
  std::string number_text_;
};

}  // namespace

JsonStreamResult stream_json_array(std::string_view text, const std::string& array_key,
                                   const std::function<void(Json& element, std::size_t index)>& on_element,
                                   const ElementReader& read_element) {
  {
    JsonStreamResult result;
    ArrayStreamer streamer(array_key, on_element, read_element, result);
    if (FastJsonParser<ArrayStreamer>(text, streamer).parse()) return result;
  }
  // Not accepted by the fast parser (a syntax error, or one of the rare inputs it leaves
  // alone): nlohmann reads it again from the start, handing out the elements again from index 0.
  JsonStreamResult result;
  const ElementReader no_typed_reader;  // nlohmann's events only
  ArrayStreamer streamer(array_key, on_element, no_typed_reader, result);
  Json::sax_parse(text.begin(), text.end(), &streamer);
  return result;
}

}  // namespace routegraph::io::detail
