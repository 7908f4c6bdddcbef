#include "routegraph/importers/registry/option_text.hpp"

#include <cmath>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::importers {

double parse_number(const std::string& text, const std::string& what) {
  try {  // one reading of numbers: the model's (shared with `set` and the editor's API)
    return model::parse_finite(text, what);
  } catch (const model::ValueError& e) {
    throw UsageError(e.what());
  }
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(text.substr(start, comma - start));
  fields.push_back(text.substr(start));
  return fields;
}

std::vector<double> parse_latlon(const std::string& text, const std::string& what, const std::string& form,
                                 std::size_t extra) {
  const auto fields = split_commas(text);
  if (fields.size() < 2 || fields.size() > 2 + extra) throw UsageError(what + ": '" + text + "' is not " + form);
  std::vector<double> values{parse_number(fields[0], what + " latitude"), parse_number(fields[1], what + " longitude")};
  for (std::size_t i = 2; i < fields.size(); ++i) values.push_back(parse_number(fields[i], what));
  if (!geo::is_valid_latlon(values[0], values[1]))
    throw UsageError(what + ": latitude must be in [-90, 90] and longitude in [-180, 180], not '" + text + "'");
  return values;
}

model::Vec2 parse_xy(const std::string& text, const std::string& what) {
  const auto fields = split_commas(text);
  if (fields.size() != 2) throw UsageError(what + ": '" + text + "' is not X,Y");
  return {parse_number(fields[0], what), parse_number(fields[1], what)};
}

}  // namespace routegraph::importers
