#pragma once
// One wording for XML parse failures, shared by every XML reader (native graphs, OSM, SVG,
// IndoorGML), so that no bare parser code (XML_ERROR_PARSING, ...) reaches a user.
#include <string>

namespace routegraph::io {

/// The XML parser's error code (tinyxml2::XMLError, passed as int so that this header needs no
/// tinyxml2) as a short phrase for an InputError message, e.g. "malformed attribute (missing
/// quote, or truncated file?)". Every code has words; an unknown code gives "malformed XML".
/// Never throws (beyond std::bad_alloc).
std::string xml_error_text(int xml_error_code);

/// The deepest element nesting the XML readers accept (the parser's limit).
int xml_max_depth();

}  // namespace routegraph::io
