// The frame, levels, reverse pairs and curves shared by indoorgml_lines and indoorgml_graph.
#include "common.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>
#include <set>

#include "routegraph/error.hpp"

namespace routegraph::importers::detail {

void check_options(const IndoorGmlOptions& options) {
  if (!(options.level_z_tolerance_m > 0) || !std::isfinite(options.level_z_tolerance_m))
    throw ContractError("IndoorGmlOptions::level_z_tolerance_m must be > 0 and finite");
  if (options.utm_zone && (*options.utm_zone < 1 || *options.utm_zone > 60))
    throw ContractError("IndoorGmlOptions::utm_zone must be 1..60");
}

Frame::Frame(const IndoorNetwork& network, const std::string& source, const IndoorGmlOptions& options) {
  // Offset point / frame origin from the states' bounding box.
  Vec2 low(INFINITY, INFINITY), high(-INFINITY, -INFINITY);
  for (const IndoorState& s : network.states)
    if (s.position) {
      low = low.cwiseMin(Vec2(s.position->head<2>()));
      high = high.cwiseMax(Vec2(s.position->head<2>()));
    }
  if (!std::isfinite(low.x())) low = high = Vec2(0, 0);
  offset_ = options.offset.value_or(Vec2(std::floor(low.x()), std::floor(low.y())));

  if (options.utm_zone) {
    kind_ = Crs::utm, zone_ = *options.utm_zone, north_ = options.utm_north;
  } else if (network.srs_name) {
    static const std::regex epsg(R"(EPSG\D*(\d{4,5}))", std::regex::icase);
    std::smatch match;
    if (std::regex_search(*network.srs_name, match, epsg)) {
      const int code = std::stoi(match[1]);
      if (code == 4326 || code == 4979) kind_ = Crs::geographic;
      if (code >= 32601 && code <= 32660) kind_ = Crs::utm, zone_ = code - 32600, north_ = true;
      if (code >= 32701 && code <= 32760) kind_ = Crs::utm, zone_ = code - 32700, north_ = false;
      if (code >= 25828 && code <= 25838) kind_ = Crs::utm, zone_ = code - 25800, north_ = true;
    }
  }
  auto invalid = [&](const std::string& what) {
    return InputError(source, what + " (srsName " + network.srs_name.value_or("none") + ")");
  };
  if (kind_ == Crs::utm) {
    try {
      const geo::GeoPoint o = geo::from_utm({zone_, north_, offset_.x(), offset_.y()});
      origin_ = model::GeoOrigin{o.lat, o.lon, 0.0};
      frame_.emplace(*origin_);
    } catch (const ContractError& e) {
      throw invalid(std::string("coordinates are not UTM zone ") + std::to_string(zone_) + ": " + e.what());
    }
  } else if (kind_ == Crs::geographic) {
    const Vec2 centre = (low + high) / 2;
    if (!geo::is_valid_latlon(centre.x(), centre.y())) throw invalid("latitude/longitude out of range");
    origin_ = model::GeoOrigin{centre.x(), centre.y(), 0.0};
    offset_ = Vec2(0, 0);
    frame_.emplace(*origin_);
  }
}

Vec2 Frame::to_local(const Vec3& p) const {
  switch (kind_) {
    case Crs::local: return Vec2(p.x() - offset_.x(), p.y() - offset_.y());
    case Crs::utm: {
      const geo::GeoPoint g = geo::from_utm({zone_, north_, p.x(), p.y()});
      return frame_->to_local_xy(g.lat, g.lon);
    }
    case Crs::geographic: return frame_->to_local_xy(p.x(), p.y());  // EPSG order: lat, lon
  }
  return Vec2(0, 0);
}

std::map<std::string, std::string> description_pairs(const std::optional<std::string>& description) {
  std::map<std::string, std::string> pairs;
  if (!description) return pairs;
  static const std::regex pair(R"re(([A-Za-z_][A-Za-z0-9_]*)\s*=\s*"([^"]*)")re");
  for (auto it = std::sregex_iterator(description->begin(), description->end(), pair); it != std::sregex_iterator(); ++it) {
    std::string key = (*it)[1];
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    pairs.emplace(key, (*it)[2]);
  }
  return pairs;
}

namespace {

std::optional<std::string> storey_of(const std::optional<std::string>& description) {
  const auto pairs = description_pairs(description);
  for (const char* key : {"storey", "floor", "level"})
    if (auto it = pairs.find(key); it != pairs.end() && !it->second.empty()) return it->second;
  return std::nullopt;
}

}  // namespace

std::vector<double> LevelAssignment::heights() const {
  std::vector<double> out;
  for (const model::Level& level : levels)
    if (level.elevation) out.push_back(*level.elevation);
  return out;
}

LevelAssignment assign_levels(const IndoorNetwork& network, const IndoorGmlOptions& options) {
  LevelAssignment out;
  std::map<std::string, const IndoorCell*> cells;
  for (const IndoorCell& cell : network.cells) cells.emplace(cell.id, &cell);
  // Explicit levels first (2.0 cell level, then storey= of the State, then of its cell).
  std::vector<std::string> first_seen;
  std::map<std::string, std::pair<double, std::size_t>> z_sum;  // level -> (sum z, count)
  std::vector<std::pair<double, std::string>> by_height;         // States left to z
  for (const IndoorState& s : network.states) {
    const IndoorCell* cell = nullptr;
    if (s.duality)
      if (auto it = cells.find(*s.duality); it != cells.end()) cell = it->second;
    std::optional<std::string> level = cell ? cell->level : std::nullopt;
    if (!level) level = storey_of(s.description);
    if (!level && cell) level = storey_of(cell->description);
    if (level) {
      out.of_state[s.id] = *level;
      if (std::find(first_seen.begin(), first_seen.end(), *level) == first_seen.end()) first_seen.push_back(*level);
      if (network.three_d && s.position) z_sum[*level].first += s.position->z(), ++z_sum[*level].second;
    } else if (network.three_d && s.position) {
      by_height.emplace_back(s.position->z(), s.id);
    }
  }
  // The rest by height: clusters of z closer than the tolerance, numbered upwards.
  std::sort(by_height.begin(), by_height.end());
  int cluster = -1;
  for (std::size_t k = 0; k < by_height.size(); ++k) {
    if (k == 0 || by_height[k].first - by_height[k - 1].first >= options.level_z_tolerance_m) ++cluster;
    const std::string id = std::to_string(options.lowest_level + cluster);
    out.of_state[by_height[k].second] = id;
    if (std::find(first_seen.begin(), first_seen.end(), id) == first_seen.end()) first_seen.push_back(id);
    z_sum[id].first += by_height[k].first, ++z_sum[id].second;
  }
  for (const std::string& id : first_seen) {
    model::Level level;
    level.id = id;
    if (auto it = z_sum.find(id); it != z_sum.end() && it->second.second > 0)
      level.elevation = it->second.first / double(it->second.second);
    out.levels.push_back(std::move(level));
  }
  std::stable_sort(out.levels.begin(), out.levels.end(), [](const model::Level& a, const model::Level& b) {
    if (a.elevation && b.elevation) return *a.elevation < *b.elevation;
    return a.elevation.has_value() && !b.elevation.has_value();
  });
  return out;
}

namespace {

bool same_curve_reversed(const IndoorTransition& a, const IndoorTransition& b) {
  if (a.curve.size() != b.curve.size()) return false;
  for (std::size_t k = 0; k < a.curve.size(); ++k)
    if ((a.curve[k] - b.curve[b.curve.size() - 1 - k]).norm() > kSamePoint) return false;
  return true;
}

bool named_twins(const std::string& a, const std::string& b) {
  static const std::string suffix = "-REVERSE";
  auto is_reverse_of = [](const std::string& r, const std::string& x) {
    return r.size() == x.size() + suffix.size() && r.compare(0, x.size(), x) == 0 && r.compare(x.size(), std::string::npos, suffix) == 0;
  };
  return is_reverse_of(a, b) || is_reverse_of(b, a);
}

}  // namespace

std::vector<Passage> merge_reverse_pairs(const IndoorNetwork& network, bool merge, bool by_name, std::size_t& merged) {
  std::vector<Passage> out;
  merged = 0;
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> by_ends;
  std::map<std::string, std::size_t> by_id;
  for (const IndoorTransition& t : network.transitions) {
    std::optional<std::size_t> twin;
    if (merge) {
      if (by_name) {  // X-REVERSE of an X seen before (with the same States, either way round)
        for (const auto& [id, k] : by_id)
          if (out[k].ids.size() == 1 && named_twins(id, t.id) &&
              std::minmax(out[k].transition->from, out[k].transition->to) == std::minmax(t.from, t.to)) {
            twin = k;
            break;
          }
      }
      if (!twin)
        for (std::size_t k : by_ends[{t.to, t.from}])
          if (out[k].ids.size() == 1 && (by_name || same_curve_reversed(*out[k].transition, t))) {
            twin = k;
            break;
          }
    }
    if (twin) {
      out[*twin].ids.push_back(t.id);
      ++merged;
      continue;
    }
    by_ends[{t.from, t.to}].push_back(out.size());
    by_id.emplace(t.id, out.size());
    out.push_back({&t, {t.id}});
  }
  return out;
}

std::vector<Vec2> passage_points(const IndoorTransition& t, const std::map<std::string, const IndoorState*>& states,
                                 const Frame& frame, const std::string& source, std::vector<double>* z) {
  const IndoorState& from = *states.at(t.from);
  const IndoorState& to = *states.at(t.to);
  std::vector<Vec2> points;
  std::vector<double> heights;
  for (const Vec3& q : t.curve) points.push_back(frame.to_local(q)), heights.push_back(q.z());
  if (points.empty() && !(from.position && to.position))
    throw InputError(source, t.line, "Transition " + t.id, "no curve, and its States have no positions");
  const std::optional<Vec2> a = from.position ? std::optional<Vec2>(frame.to_local(*from.position)) : std::nullopt;
  const std::optional<Vec2> b = to.position ? std::optional<Vec2>(frame.to_local(*to.position)) : std::nullopt;
  // A curve drawn from the second State to the first is turned round.
  if (a && b && points.size() >= 2 &&
      (points.front() - *b).norm() + (points.back() - *a).norm() < (points.front() - *a).norm() + (points.back() - *b).norm()) {
    std::reverse(points.begin(), points.end());
    std::reverse(heights.begin(), heights.end());
  }
  if (a) {
    if (points.empty() || (points.front() - *a).norm() > kSamePoint)
      points.insert(points.begin(), *a), heights.insert(heights.begin(), from.position->z());
    else
      points.front() = *a;
  }
  if (b) {
    if ((points.back() - *b).norm() > kSamePoint || points.size() == 1)
      points.push_back(*b), heights.push_back(to.position->z());
    else
      points.back() = *b;
  }
  if (z) *z = std::move(heights);
  return points;
}

}  // namespace routegraph::importers::detail
