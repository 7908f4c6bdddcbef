// io::xml_error_text: every parser code has words, none is a bare code name.
#include <gtest/gtest.h>

#include <string>

#include "routegraph/io/formats.hpp"
#include "routegraph/io/xml_error.hpp"
#include "routegraph/error.hpp"

namespace routegraph::io {
namespace {

TEST(XmlErrorText, EveryCodeHasWordsAndNoCodeName) {
  for (int code = 1; code < 32; ++code) {
    const std::string text = xml_error_text(code);
    EXPECT_FALSE(text.empty()) << code;
    EXPECT_EQ(text.find("XML_"), std::string::npos) << code << ": " << text;
  }
}

TEST(XmlErrorText, TooDeepNestingSaysTheLimit) {
  std::string text = "<routegraph version=\"1\">";
  for (int k = 0; k < 200; ++k) text += "<x>";
  for (int k = 0; k < 200; ++k) text += "</x>";
  text += "</routegraph>";
  try {
    parse_native(text, "deep.rgx");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(), "elements nested deeper than " + std::to_string(xml_max_depth()) + " levels");
    EXPECT_EQ(error.source(), "deep.rgx");
  }
}

}  // namespace
}  // namespace routegraph::io
