// Words for tinyxml2's error codes (routegraph/io/xml_error.hpp).
#include "routegraph/io/xml_error.hpp"

#include <tinyxml2.h>

namespace routegraph::io {

std::string xml_error_text(int xml_error_code) {
  switch (static_cast<tinyxml2::XMLError>(xml_error_code)) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "no XML element found (empty or not XML)";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: return "closing tag does not match the open element";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: return "malformed or unclosed element (truncated file?)";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: return "malformed attribute (missing quote, or truncated file?)";
    case tinyxml2::XML_ERROR_PARSING_TEXT: return "malformed text (truncated file?)";
    case tinyxml2::XML_ERROR_PARSING_CDATA: return "malformed CDATA section";
    case tinyxml2::XML_ERROR_PARSING_COMMENT: return "malformed comment";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: return "malformed XML declaration";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: return "malformed <!...> section";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements nested deeper than " + std::to_string(xml_max_depth()) + " levels";
    case tinyxml2::XML_ERROR_PARSING: return "malformed XML (not well-formed, or truncated file?)";
    default: return "malformed XML";
  }
}

int xml_max_depth() { return TINYXML2_MAX_ELEMENT_DEPTH; }

}  // namespace routegraph::io
