// IndoorNetwork -> SourceLines: the CRS (local, UTM or geographic) to local metres, levels
// from the States' heights, reverse twins merged, curves joined to their States.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <regex>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/importers/indoorgml.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;
using Vec3 = Eigen::Vector3d;

constexpr double same_point_m = 1e-3;  // curve end "at" its State

enum class Crs { local, utm, geographic };

struct CrsChoice {
  Crs kind = Crs::local;
  int zone = 0;
  bool north = true;
};

CrsChoice choose_crs(const IndoorNetwork& network, const IndoorGmlOptions& options) {
  if (options.utm_zone) return {Crs::utm, *options.utm_zone, options.utm_north};
  if (!network.srs_name) return {};
  static const std::regex epsg(R"(EPSG\D*(\d{4,5}))", std::regex::icase);
  std::smatch match;
  if (!std::regex_search(*network.srs_name, match, epsg)) return {};
  const int code = std::stoi(match[1]);
  if (code == 4326 || code == 4979) return {Crs::geographic, 0, true};
  if (code >= 32601 && code <= 32660) return {Crs::utm, code - 32600, true};
  if (code >= 32701 && code <= 32760) return {Crs::utm, code - 32700, false};
  if (code >= 25828 && code <= 25838) return {Crs::utm, code - 25800, true};
  return {};
}

/// Heights of the levels (cluster means, ascending) and each state's level index.
struct Levels {
  std::vector<double> heights;
  std::map<std::string, int> of_state;
};

Levels find_levels(const IndoorNetwork& network, double tolerance) {
  Levels levels;
  if (!network.three_d) return levels;
  std::vector<std::pair<double, std::string>> z;
  for (const IndoorState& s : network.states)
    if (s.position) z.emplace_back(s.position->z(), s.id);
  std::sort(z.begin(), z.end());
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (k > 0 && z[k].first - z[k - 1].first >= tolerance) {
      levels.heights.push_back(sum / count);
      sum = 0.0;
      count = 0;
    }
    sum += z[k].first;
    ++count;
    levels.of_state[z[k].second] = static_cast<int>(levels.heights.size());
  }
  if (count > 0) levels.heights.push_back(sum / count);
  return levels;
}

bool runs_back_along(const IndoorTransition& a, const IndoorTransition& b) {
  if (a.from != b.to || a.to != b.from || a.curve.size() != b.curve.size()) return false;
  for (std::size_t k = 0; k < a.curve.size(); ++k)
    if ((a.curve[k] - b.curve[b.curve.size() - 1 - k]).norm() > same_point_m) return false;
  return true;
}

}  // namespace

IndoorGmlLines indoorgml_lines(const IndoorNetwork& network, const std::string& source, const IndoorGmlOptions& options) {
  if (!(options.level_z_tolerance_m > 0) || !std::isfinite(options.level_z_tolerance_m))
    throw ContractError("IndoorGmlOptions::level_z_tolerance_m must be > 0 and finite");
  if (options.utm_zone && (*options.utm_zone < 1 || *options.utm_zone > 60))
    throw ContractError("IndoorGmlOptions::utm_zone must be 1..60");
  IndoorGmlLines out;
  out.states = network.states.size();
  out.transitions = network.transitions.size();
  std::map<std::string, const IndoorState*> state_by_id;
  for (const IndoorState& s : network.states) state_by_id[s.id] = &s;

  // Offset point / frame origin from the states' bounding box.
  Eigen::Vector2d low(INFINITY, INFINITY), high(-INFINITY, -INFINITY);
  for (const IndoorState& s : network.states)
    if (s.position) {
      low = low.cwiseMin(s.position->head<2>());
      high = high.cwiseMax(s.position->head<2>());
    }
  if (!std::isfinite(low.x())) low = high = Vec2(0, 0);
  out.offset = options.offset.value_or(Vec2(std::floor(low.x()), std::floor(low.y())));

  const CrsChoice crs = choose_crs(network, options);
  std::function<Vec2(const Vec3&)> to_local;
  std::optional<geo::LocalFrame> frame;
  auto invalid = [&](const std::string& what) { return InputError(source, what + " (srsName " + network.srs_name.value_or("none") + ")"); };
  if (crs.kind == Crs::local) {
    to_local = [&](const Vec3& p) { return Vec2(p.x() - out.offset.x(), p.y() - out.offset.y()); };
  } else if (crs.kind == Crs::utm) {
    try {
      const geo::GeoPoint o = geo::from_utm({crs.zone, crs.north, out.offset.x(), out.offset.y()});
      out.origin = model::GeoOrigin{o.lat, o.lon, 0.0};
      frame.emplace(*out.origin);
    } catch (const ContractError& e) {
      throw invalid(std::string("coordinates are not UTM zone ") + std::to_string(crs.zone) + ": " + e.what());
    }
    to_local = [&, crs](const Vec3& p) {
      const geo::GeoPoint g = geo::from_utm({crs.zone, crs.north, p.x(), p.y()});
      return frame->to_local_xy(g.lat, g.lon);
    };
  } else {
    const Vec2 centre = (low + high) / 2;
    if (!geo::is_valid_latlon(centre.x(), centre.y())) throw invalid("latitude/longitude out of range");
    out.origin = model::GeoOrigin{centre.x(), centre.y(), 0.0};
    out.offset = Vec2(0, 0);
    frame.emplace(*out.origin);
    to_local = [&](const Vec3& p) { return frame->to_local_xy(p.x(), p.y()); };  // EPSG order: lat, lon
  }

  const Levels levels = find_levels(network, options.level_z_tolerance_m);
  out.level_heights = levels.heights;
  auto level_of = [&](const std::string& state) -> std::optional<std::string> {
    const auto it = levels.of_state.find(state);
    if (it == levels.of_state.end()) return std::nullopt;
    return std::to_string(options.lowest_level + it->second);
  };

  // Reverse twins: the second of a pair joins the first's line.
  struct Pending {
    const IndoorTransition* transition;
    std::vector<std::string> ids;
  };
  std::vector<Pending> pending;
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> by_ends;
  for (const IndoorTransition& t : network.transitions) {
    bool merged = false;
    if (options.merge_reverse_pairs)
      for (std::size_t k : by_ends[{t.to, t.from}])
        if (pending[k].ids.size() == 1 && runs_back_along(*pending[k].transition, t)) {
          pending[k].ids.push_back(t.id);
          ++out.merged_reverse;
          merged = true;
          break;
        }
    if (merged) continue;
    by_ends[{t.from, t.to}].push_back(pending.size());
    pending.push_back({&t, {t.id}});
  }

  for (const Pending& p : pending) {
    const IndoorTransition& t = *p.transition;
    const IndoorState& from = *state_by_id.at(t.from);
    const IndoorState& to = *state_by_id.at(t.to);
    SourceLine line;
    line.id = "indoorgml:" + p.ids[0] + (p.ids.size() > 1 ? "+" + p.ids[1] : "") + ":" + t.from + "-" + t.to;
    const auto from_level = level_of(t.from), to_level = level_of(t.to);
    if (from_level && from_level == to_level) line.level = from_level;
    if (options.only_level && line.level != options.only_level) continue;
    if (from.name && to.name) line.name = *from.name + " - " + *to.name;
    for (const Vec3& q : t.curve) line.points.push_back(to_local(q));
    if (line.points.empty() && !(from.position && to.position))
      throw InputError(source, t.line, "Transition " + t.id, "no curve, and its States have no positions");
    const std::optional<Vec2> a = from.position ? std::optional<Vec2>(to_local(*from.position)) : std::nullopt;
    const std::optional<Vec2> b = to.position ? std::optional<Vec2>(to_local(*to.position)) : std::nullopt;
    // A curve drawn from the second State to the first is turned round.
    if (a && b && line.points.size() >= 2 &&
        (line.points.front() - *b).norm() + (line.points.back() - *a).norm() <
            (line.points.front() - *a).norm() + (line.points.back() - *b).norm())
      std::reverse(line.points.begin(), line.points.end());
    if (a && (line.points.empty() || (line.points.front() - *a).norm() > same_point_m))
      line.points.insert(line.points.begin(), *a);
    if (b && (line.points.back() - *b).norm() > same_point_m) line.points.push_back(*b);
    out.lines.push_back(std::move(line));
  }
  if (out.lines.empty())
    throw InputError(source, options.only_level ? "no transition on level " + *options.only_level
                                                : std::string("no transitions in the navigation network"));
  return out;
}

IndoorGmlLines read_indoorgml_lines(const std::filesystem::path& path, const IndoorGmlOptions& options) {
  return indoorgml_lines(read_indoorgml_network(path), path.string(), options);
}

}  // namespace routegraph::importers
