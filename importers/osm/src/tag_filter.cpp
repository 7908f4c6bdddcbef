// The way filter of the OSM reader (OsmTagFilter in osm.hpp).
#include <algorithm>

#include "routegraph/error.hpp"
#include "routegraph/importers/osm.hpp"
#include "routegraph/text.hpp"

namespace routegraph::importers {
namespace {

using text::trim;

[[noreturn]] void bad_filter(std::string_view text, const std::string& why) {
  throw InputError("tag filter", std::nullopt, "\"" + std::string(text) + "\"",
                   why + " (syntax: key=value|value,key=value,key)");
}

}  // namespace

OsmTagFilter OsmTagFilter::pedestrian() {
  return OsmTagFilter{{{"highway",
                        {"footway", "path", "pedestrian", "steps", "corridor", "living_street", "service",
                         "residential"}},
                       {"indoor", {"corridor"}}}};
}

OsmTagFilter OsmTagFilter::parse(std::string_view text) {
  if (trim(text).empty()) bad_filter(text, "empty filter");
  OsmTagFilter filter;
  for (const std::string_view clause : text::split_trimmed(text, ',')) {
    const std::size_t equals = clause.find('=');
    OsmTagRule rule;
    rule.key = std::string(trim(clause.substr(0, equals)));
    if (rule.key.empty()) bad_filter(text, "a rule without a key");
    if (equals != std::string_view::npos) {
      const std::string_view values = trim(clause.substr(equals + 1));
      if (values != "*")
        for (const std::string_view value : text::split_trimmed(values, '|')) {
          if (value.empty()) bad_filter(text, "an empty value for key '" + rule.key + "'");
          rule.values.emplace_back(value);
        }
    }
    filter.rules.push_back(std::move(rule));
  }
  return filter;
}

std::string OsmTagFilter::to_string() const {
  std::string out;
  for (const auto& rule : rules) {
    if (!out.empty()) out += ',';
    out += rule.key;
    for (std::size_t i = 0; i < rule.values.size(); ++i) out += (i == 0 ? "=" : "|") + rule.values[i];
  }
  return out;
}

bool OsmTagFilter::matches(const std::vector<std::pair<std::string, std::string>>& tags) const {
  return std::any_of(rules.begin(), rules.end(), [&](const OsmTagRule& rule) {
    return std::any_of(tags.begin(), tags.end(), [&](const auto& tag) {
      return tag.first == rule.key &&
             (rule.values.empty() ||
              std::find(rule.values.begin(), rule.values.end(), tag.second) != rule.values.end());
    });
  });
}

}  // namespace routegraph::importers
