// The way filter of the OSM reader (OsmTagFilter in osm.hpp).
#include <algorithm>

#include "routegraph/error.hpp"
#include "routegraph/importers/osm/osm.hpp"
#include "routegraph/text.hpp"

namespace routegraph::importers {
namespace {

using text::trim;

[[noreturn]] void bad_filter(std::string_view text, const std::string& why) {
  throw InputError("tag filter", std::nullopt, "\"" + std::string(text) + "\"",
                   why + " (syntax: key=value|value,key=value,key,key!~value|value)");
}

std::vector<std::string> split_values(std::string_view text, std::string_view values, const std::string& key) {
  std::vector<std::string> out;
  for (const std::string_view value : text::split_trimmed(values, '|')) {
    if (value.empty()) bad_filter(text, "an empty value for key '" + key + "'");
    out.emplace_back(value);
  }
  return out;
}

std::vector<std::string> words(const char* alternatives) {
  std::vector<std::string> out;
  for (const std::string_view value : text::split_trimmed(alternatives, '|')) out.emplace_back(value);
  return out;
}

// OSMnx's network_type filters (osmnx/_overpass.py _get_osm_filter; Debian's 1.2.3 has them in
// osmnx/downloader.py without "no" and "razed" among the highway values). Every preset is
// ["highway"]["area"!~"yes"]["access"!~"private"] (settings.default_access) and these.
struct Preset {
  const char* name;
  const char* highway_excluded;
  std::vector<std::pair<const char*, const char*>> other;  // key, excluded values
};

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list{
      {"walk", "abandoned|bus_guideway|construction|cycleway|motor|no|planned|platform|proposed|raceway|razed",
       {{"foot", "no"}, {"service", "private"}}},
      {"bike",
       "abandoned|bus_guideway|construction|corridor|elevator|escalator|footway|motor|no|planned|platform|proposed|"
       "raceway|razed|steps",
       {{"bicycle", "no"}, {"service", "private"}}},
      {"drive",
       "abandoned|bridleway|bus_guideway|construction|corridor|cycleway|elevator|escalator|footway|no|path|pedestrian|"
       "planned|platform|proposed|raceway|razed|service|steps|track",
       {{"motor_vehicle", "no"}, {"motorcar", "no"}, {"service", "alley|driveway|emergency_access|parking|parking_aisle|private"}}},
      {"all", "abandoned|construction|no|planned|platform|proposed|raceway|razed", {{"service", "private"}}}};
  return list;
}

}  // namespace

OsmTagFilter OsmTagFilter::network(std::string_view name) {
  for (const Preset& preset : presets()) {
    if (name != preset.name) continue;
    OsmTagFilter filter;
    filter.rules = {{"highway", {}}};
    filter.exclusions = {{"area", {"yes"}}, {"access", {"private"}}, {"highway", words(preset.highway_excluded)}};
    for (const auto& [key, values] : preset.other) filter.exclusions.push_back({key, words(values)});
    return filter;
  }
  throw ContractError("unknown OSM network '" + std::string(name) + "' (known: walk, bike, drive, all)");
}

const std::vector<std::string>& OsmTagFilter::network_names() {
  static const std::vector<std::string> names{"walk", "bike", "drive", "all"};
  return names;
}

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
    const std::size_t exclusion = clause.find("!~");
    const std::size_t equals = exclusion == std::string_view::npos ? clause.find('=') : exclusion;
    OsmTagRule rule;
    rule.key = std::string(trim(clause.substr(0, equals)));
    if (rule.key.empty()) bad_filter(text, "a rule without a key");
    if (exclusion != std::string_view::npos) {
      const std::string_view values = trim(clause.substr(exclusion + 2));
      if (!values.empty()) rule.values = split_values(text, values, rule.key);  // empty: the key excludes
      filter.exclusions.push_back(std::move(rule));
      continue;
    }
    if (equals != std::string_view::npos) {
      const std::string_view values = trim(clause.substr(equals + 1));
      if (values != "*") rule.values = split_values(text, values, rule.key);
    }
    filter.rules.push_back(std::move(rule));
  }
  if (filter.rules.empty()) bad_filter(text, "only exclusions: say which ways to keep (e.g. highway)");
  return filter;
}

std::string OsmTagFilter::to_string() const {
  std::string out;
  for (const auto& rule : rules) {
    if (!out.empty()) out += ',';
    out += rule.key;
    for (std::size_t i = 0; i < rule.values.size(); ++i) out += (i == 0 ? "=" : "|") + rule.values[i];
  }
  for (const auto& rule : exclusions) {
    out += ',' + rule.key + "!~";
    for (std::size_t i = 0; i < rule.values.size(); ++i) out += (i == 0 ? "" : "|") + rule.values[i];
  }
  return out;
}

bool OsmTagFilter::matches(const std::vector<std::pair<std::string, std::string>>& tags) const {
  const bool kept = std::any_of(rules.begin(), rules.end(), [&](const OsmTagRule& rule) {
    return std::any_of(tags.begin(), tags.end(), [&](const auto& tag) {
      return tag.first == rule.key &&
             (rule.values.empty() ||
              std::find(rule.values.begin(), rule.values.end(), tag.second) != rule.values.end());
    });
  });
  if (!kept) return false;
  return std::none_of(exclusions.begin(), exclusions.end(), [&](const OsmTagRule& rule) {
    return std::any_of(tags.begin(), tags.end(), [&](const auto& tag) {
      return tag.first == rule.key &&
             (rule.values.empty() || std::any_of(rule.values.begin(), rule.values.end(), [&](const std::string& value) {
                return tag.second.find(value) != std::string::npos;
              }));
    });
  });
}

}  // namespace routegraph::importers
