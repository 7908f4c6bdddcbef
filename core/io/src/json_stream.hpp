#pragma once
// Streaming JSON reading for documents made of one big array (not installed): GeoJSON's
// "features". Built on nlohmann's SAX interface: a fast one-pass parser feeds the SAX handler
// for documents it accepts, nlohmann's parser for every other one, so the accepted syntax and
// the error messages are nlohmann's.
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace routegraph::io::detail {

/// A JSON syntax error: nlohmann's message and the byte offset it reports (1-based: the byte
/// after the last one read, as `nlohmann::json::parse_error::byte`).
struct JsonSyntaxError {
  std::size_t byte = 0;
  std::string message;
};

/// What stream_json_array() saw at the top level.
struct JsonStreamResult {
  /// The document without its streamed array: every other top-level member (a small tree), or
  /// the whole document when its top level is not an object.
  nlohmann::json rest;
  /// True when the top level is an object whose member `array_key` is an array (those elements
  /// went to `on_element`, the member is not in `rest`). With a repeated key the last one counts,
  /// as in a JSON tree: an array restarts the element numbering at 0.
  bool array_streamed = false;
  /// Set when the text is not valid JSON (then the other fields are incomplete).
  std::optional<JsonSyntaxError> syntax_error;
};

class JsonScanner;  // json_scan.hpp

/// Reads one element of the streamed array straight from the text, without a tree: called with
/// the scanner at the element's first character and the element's index; returns true when it
/// read the whole element (the scanner then stands just after it), false to leave it to the
/// tree and `on_element` (the scanner is put back). It must only accept elements that are valid
/// JSON, and must then do what `on_element` would do with the element's tree.
using ElementReader = std::function<bool(JsonScanner& scan, std::size_t index)>;

/// Parses `text` strictly (one value, nothing but blanks after it). Each element of the
/// top-level member `array_key` is built alone as a tree and handed to `on_element(element,
/// index)` (index 0, 1, ... in file order; the callee may move from it); it is freed before the
/// next one, so memory holds one element at a time. Everything else lands in the result's
/// `rest`. Index 0 always means the array starts afresh: discard what earlier calls delivered.
/// (That happens for a repeated key, and when the fast one-pass parser gives up on a document,
/// on a syntax error for instance, and nlohmann's parser reads it again from the start.)
/// Exceptions from `on_element` propagate. Syntax errors do not throw: they are returned.
/// `read_element`, if set, is offered every element first (by the one-pass parser only: when
/// nlohmann's parser reads the document again, every element goes to `on_element`).
JsonStreamResult stream_json_array(std::string_view text, const std::string& array_key,
                                   const std::function<void(nlohmann::json& element, std::size_t index)>& on_element,
                                   const ElementReader& read_element = {});

}  // namespace routegraph::io::detail
