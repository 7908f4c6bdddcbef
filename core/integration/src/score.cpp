// Grown graph against the truth: wrong and missed closures, returns closed, corridor lengths.
#include "routegraph/integration/score.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>

#include "routegraph/error.hpp"
#include "routegraph/text.hpp"

namespace routegraph::integration {
namespace {

constexpr const char* kHeader = "t,node,corridor_from,corridor_to,offset";

double parse_double(std::string_view text, const std::filesystem::path& path, int line, const char* what) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(value))
    throw InputError(path.string(), line, {}, std::string(what) + " '" + std::string(text) + "' is not a number");
  return value;
}

struct Visit {
  int place;
  std::size_t row;    // middle row of the run at the place
  model::Vec2 truth;  // true position there
  double travel;      // metres of true travel at that row
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double rank = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::size_t components(const model::Graph& graph, const std::map<std::string, int>& index) {
  std::vector<int> parent(graph.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& c : graph.corridors) {
    const auto a = index.find(c.from), b = index.find(c.to);
    if (a != index.end() && b != index.end()) parent[find(a->second)] = find(b->second);
  }
  std::size_t n = 0;
  for (int i = 0; i < static_cast<int>(parent.size()); ++i) n += find(i) == i;
  return n;
}

}  // namespace

std::vector<TraceRow> read_trace(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot read the trace");
  std::string line;
  if (!std::getline(in, line) || text::trim(line) != kHeader)
    throw InputError(path.string(), 1, {}, std::string("trace header must be '") + kHeader + "'");
  std::vector<TraceRow> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (text::trim(line).empty()) continue;
    const auto fields = text::split_trimmed(line, ',');
    if (fields.size() != 5)
      throw InputError(path.string(), number, {}, "expected 5 fields, found " + std::to_string(fields.size()));
    TraceRow row;
    row.t = parse_double(fields[0], path, number, "time");
    row.node = fields[1];
    row.from = fields[2];
    row.to = fields[3];
    row.offset = parse_double(fields[4], path, number, "offset");
    rows.push_back(std::move(row));
  }
  return rows;
}

IntegrationScore score(const model::Graph& graph, const std::vector<TraceRow>& trace,
                       const std::vector<model::Vec2>& truth, const ScoreOptions& options) {
  if (trace.size() != truth.size()) throw ContractError("score: one true position per trace row needed");
  IntegrationScore s;
  std::map<std::string, int> index;
  for (const auto& node : graph.nodes) index.emplace(node.id, static_cast<int>(index.size()));
  s.places = graph.nodes.size();
  for (const auto& node : graph.nodes) s.per_place.push_back({node.id, node.position, 0, model::Vec2(NAN, NAN), 0.0});
  s.corridors = graph.corridors.size();
  s.components = components(graph, index);
  s.cycle_rank = static_cast<long>(s.corridors) - static_cast<long>(s.places) + static_cast<long>(s.components);

  // True travel and the visits: maximal runs of rows at one place, scored at their middle.
  std::vector<double> travel(trace.size(), 0.0);
  for (std::size_t i = 1; i < trace.size(); ++i) {
    const double step = (truth[i] - truth[i - 1]).norm();
    travel[i] = travel[i - 1] + (std::isfinite(step) ? step : 0.0);
  }
  std::vector<Visit> visits;
  for (std::size_t i = 0; i < trace.size();) {
    if (trace[i].node.empty()) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < trace.size() && trace[j].node == trace[i].node) ++j;
    const auto it = index.find(trace[i].node);
    if (it == index.end()) throw InputError("trace", "node '" + trace[i].node + "' is not in the graph");
    std::size_t mid = (i + j - 1) / 2;
    if (truth[mid].allFinite()) visits.push_back({it->second, mid, truth[mid], travel[mid]});
    i = j;
  }

  // Per place: spread of its visits (wrong closure) and mean true position (missed closures).
  std::vector<std::vector<model::Vec2>> at(s.places);
  for (const auto& v : visits) at[v.place].push_back(v.truth);
  std::vector<model::Vec2> mean(s.places, model::Vec2(NAN, NAN));
  for (std::size_t p = 0; p < s.places; ++p) {
    if (at[p].empty()) continue;
    ++s.visited_places;
    model::Vec2 sum(0, 0);
    double spread = 0.0;
    for (const auto& a : at[p]) {
      sum += a;
      for (const auto& b : at[p]) spread = std::max(spread, (a - b).norm());
    }
    mean[p] = sum / static_cast<double>(at[p].size());
    if (spread > options.wrong_closure_m) ++s.wrong_closures;
    s.per_place[p].visits = at[p].size();
    s.per_place[p].truth = mean[p];
    s.per_place[p].spread_m = spread;
  }
  for (std::size_t p = 0; p < s.places; ++p)
    for (std::size_t q = p + 1; q < s.places; ++q)
      if (mean[p].allFinite() && mean[q].allFinite() && (mean[p] - mean[q]).norm() <= options.missed_closure_m)
        ++s.missed_closures;

  // Returns to real places: a visit near an earlier one, after some travel; closed if at the
  // same grown place as one of those earlier visits.
  for (std::size_t k = 0; k < visits.size(); ++k) {
    bool real = false, closed = false;
    for (std::size_t e = 0; e < k; ++e) {
      if (visits[k].travel - visits[e].travel < options.return_travel_m) continue;
      if ((visits[k].truth - visits[e].truth).norm() > options.missed_closure_m) continue;
      real = true;
      closed = closed || visits[e].place == visits[k].place;
    }
    s.real_returns += real;
    s.closed_returns += closed;
  }

  // Corridor lengths against the true path between consecutive visits of its two ends.
  std::map<std::pair<std::string, std::string>, double> length;
  for (const auto& c : graph.corridors) {
    const double l = model::corridor_length(graph, c);
    length[{c.from, c.to}] = l;
    length[{c.to, c.from}] = l;
  }
  std::vector<double> errors, ratios;
  for (std::size_t k = 1; k < visits.size(); ++k) {
    const auto& a = graph.nodes[visits[k - 1].place].id;
    const auto& b = graph.nodes[visits[k].place].id;
    const auto it = length.find({a, b});
    const double path = visits[k].travel - visits[k - 1].travel;
    if (a == b || it == length.end() || path <= 0) continue;
    errors.push_back(std::fabs(it->second - path));
    ratios.push_back(errors.back() / path);
  }
  s.traversals = errors.size();
  if (!errors.empty()) {
    s.length_error_median_m = percentile(errors, 0.5);
    s.length_error_p95_m = percentile(errors, 0.95);
    s.length_error_median_ratio = percentile(ratios, 0.5);
  }
  return s;
}

}  // namespace routegraph::integration
