#pragma once
// Fast path of the native XML reader (not installed; native_fast.cpp).
#include <optional>
#include <string>
#include <string_view>

#include "routegraph/model/graph.hpp"

namespace routegraph::io::detail {

/// The graph in `text` when it is written in the strict subset of XML this one-pass reader
/// knows and is a valid native document; std::nullopt otherwise (never an error: the caller
/// then runs the full reader, which accepts or reports the document exactly). When it returns
/// a graph, it is the one the full reader returns.
std::optional<model::Graph> parse_native_fast(std::string_view text);

/// The full reader alone (tinyxml2; native_xml.cpp), without the fast path: parse_native()'s
/// behaviour before the fast path existed. For the tests that compare the two.
model::Graph parse_native_full(std::string_view text, const std::string& source);

}  // namespace routegraph::io::detail
