// The streaming integrator: generalizes the drive, branches the map hypotheses at every
// confirmed corner, keeps the best few, and turns the best one into a graph and a trace.
#include "routegraph/integration/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <unordered_set>

#include "hypothesis.hpp"
#include "routegraph/error.hpp"

namespace routegraph::integration {

using detail::Hypothesis;

struct Integrator::State {
  corners::RouteGeneralizer generalizer;
  std::vector<Hypothesis> hypotheses;  // best first, best log weight 0
  std::vector<std::pair<double, double>> samples;  // t, odometer
  std::deque<std::pair<double, double>> widths;   // odometer, left + right (metres)
  std::size_t processed = 0;                       // corners integrated
  bool have_previous = false;
  corners::Corner previous;
  std::set<std::size_t> ever_closed;               // corners once closed in the best hypothesis
  std::unordered_set<std::string> seed_ids;        // node and corridor ids of the seed
  bool finished = false;
  std::size_t integrated = 0;                      // corners integrated, incl. the last on finish()

  void integrate(const corners::Corner& corner, const IntegratorOptions& o);
  explicit State(const corners::GeneralizerOptions& g) : generalizer(g) {}
};

namespace {

void check_options(const IntegratorOptions& o) {
  const bool ok = o.new_place_factor > 0 && o.new_place_factor <= 1 && o.new_corridor_factor > 0 &&
                  o.new_corridor_factor <= 1 && o.min_radius_m > 0 && o.drift_per_m >= 0 && o.position_slope > 0 &&
                  o.lateral_m > 0 && o.crowding_radius_m > 0 && o.closure_radius_m > 0 && o.max_hypotheses >= 1 &&
                  o.uturn_deg > 90 && o.uturn_deg <= 180 &&
                  o.at_place_m >= 0 && o.sequence_segments <= 7 && o.min_sequence_segments >= 1 &&
                  o.sequence_min_fit > 0 && o.sequence_min_fit <= 1 && o.sequence_margin >= 1 && o.sequence_gate > 0;
  if (!ok) throw ContractError("integrator options out of range");
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

Hypothesis seed_hypothesis(const model::Graph& seed, std::unordered_set<std::string>& ids) {
  if (seed.origin)
    throw InputError(seed.name.empty() ? "seed graph" : seed.name,
                     "seed graph is geo-referenced; integration needs a seed in the drive's odometry frame");
  Hypothesis h;
  constexpr double kSeedWeight = 10.0;  // a seed place counts as ten visits when averaging
  std::vector<std::string> node_ids;
  for (const model::Node& node : seed.nodes) {
    h.places.push_back({node.position, kSeedWeight, node.id});
    node_ids.push_back(node.id);
    ids.insert(node.id);
  }
  auto index = [&](const std::string& id, const std::string& corridor) {
    const auto it = std::find(node_ids.begin(), node_ids.end(), id);
    if (it == node_ids.end())
      throw InputError(seed.name.empty() ? "seed graph" : seed.name,
                       "corridor '" + corridor + "' references missing node '" + id + "'");
    return static_cast<int>(it - node_ids.begin());
  };
  for (const model::Corridor& corridor : seed.corridors) {
    const int a = index(corridor.from, corridor.id), b = index(corridor.to, corridor.id);
    ids.insert(corridor.id);
    if (a == b || h.find_edge(a, b) >= 0) continue;
    const double width = corridor.width.value_or(0.0);
    h.edges.push_back({std::min(a, b), std::max(a, b), model::corridor_length(seed, corridor), kSeedWeight, width,
                       width > 0 ? kSeedWeight : 0.0, corridor.id});
  }
  return h;
}

/// Ids of the places of `h`: seed ids kept, the others p1, p2, ... skipping seed ids.
std::vector<std::string> place_ids(const Hypothesis& h, const std::unordered_set<std::string>& seed) {
  std::vector<std::string> ids;
  std::size_t next = 1;
  for (const auto& place : h.places) {
    if (!place.id.empty()) {
      ids.push_back(place.id);
      continue;
    }
    std::string id;
    do id = "p" + std::to_string(next++);
    while (seed.contains(id));
    ids.push_back(id);
  }
  return ids;
}

}  // namespace

Integrator::Integrator(const IntegratorOptions& options, const model::Graph* seed)
    : options_(options), state_(std::make_unique<State>(options.localizer.generalizer)) {
  check_options(options_);
  state_->hypotheses.push_back(seed ? seed_hypothesis(*seed, state_->seed_ids) : Hypothesis{});
}

Integrator::~Integrator() = default;

void Integrator::add(const drives::Sample& sample) {
  State& s = *state_;
  if (s.finished) throw ContractError("Integrator::add after finish()");
  s.generalizer.add(sample);
  const double odometer = s.generalizer.odometer();
  s.samples.emplace_back(sample.t, odometer);
  if (sample.left && sample.right) {
    const double w = *sample.left + *sample.right;
    if (w > 0 && w < options_.localizer.generalizer.max_corridor_width_m) s.widths.emplace_back(odometer, w);
  }
  while (s.processed < s.generalizer.corners().size())
    s.integrate(s.generalizer.corners()[s.processed++], options_);
}

void Integrator::finish() {
  State& s = *state_;
  if (s.finished) return;
  s.finished = true;
  const auto current = s.generalizer.current();
  if (current && (!s.have_previous || current->odometer_m > s.previous.odometer_m)) s.integrate(*current, options_);
}

void Integrator::State::integrate(const corners::Corner& corner, const IntegratorOptions& o) {
  State& s = *this;
  detail::CornerEvent event;
  event.index = s.integrated++;
  event.odom = {corner.x, corner.y};
  event.first = corner.first || !s.have_previous;
  event.angle_deg = event.first ? 0.0 : corner.angle_deg;
  event.odometer = corner.odometer_m;
  event.prev_odom = s.have_previous ? model::Vec2(s.previous.x, s.previous.y) : event.odom;
  event.length = (event.odom - event.prev_odom).norm();
  std::vector<double> widths;
  while (!s.widths.empty() && s.widths.front().first <= corner.odometer_m) {
    widths.push_back(s.widths.front().second);
    s.widths.pop_front();
  }
  event.width = median(std::move(widths));
  s.previous = corner;
  s.have_previous = true;

  std::vector<Hypothesis> next;
  for (const Hypothesis& h : s.hypotheses) {
    auto branches = detail::branch(h, event, o);
    for (auto& b : branches) next.push_back(std::move(b));
  }
  std::stable_sort(next.begin(), next.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  if (next.size() > o.max_hypotheses) next.resize(o.max_hypotheses);
  const double best = next.front().log_weight;
  for (auto& h : next) h.log_weight -= best;
  s.hypotheses = std::move(next);
  for (std::size_t c : s.hypotheses.front().closures) s.ever_closed.insert(c);
}

model::Graph Integrator::graph() const {
  const Hypothesis& h = state_->hypotheses.front();
  const auto ids = place_ids(h, state_->seed_ids);
  model::Graph g;
  g.name = "integrated";
  for (std::size_t i = 0; i < h.places.size(); ++i) g.nodes.push_back({ids[i], std::nullopt, h.places[i].pos, std::nullopt});
  std::size_t next = 1;
  for (const auto& e : h.edges) {
    model::Corridor c;
    c.id = e.id;
    while (c.id.empty()) {
      const std::string id = "c" + std::to_string(next++);
      if (!state_->seed_ids.contains(id)) c.id = id;
    }
    c.from = ids[e.a];
    c.to = ids[e.b];
    if (e.width > 0) c.width = e.width;
    c.measured_length = std::max(e.length, 0.1);
    g.corridors.push_back(std::move(c));
  }
  return g;
}

std::optional<std::string> Integrator::current_place() const {
  const Hypothesis& h = state_->hypotheses.front();
  if (h.last < 0) return std::nullopt;
  return place_ids(h, state_->seed_ids)[h.last];
}

std::vector<HypothesisSummary> Integrator::hypotheses() const {
  double total = 0.0;
  for (const auto& h : state_->hypotheses) total += std::exp(h.log_weight);
  std::vector<HypothesisSummary> out;
  for (const auto& h : state_->hypotheses)
    out.push_back({std::exp(h.log_weight) / total, h.places.size(), h.edges.size(), h.closures.size()});
  return out;
}

std::vector<TraceRow> Integrator::trace() const {
  const Hypothesis& h = state_->hypotheses.front();
  const auto ids = place_ids(h, state_->seed_ids);
  auto visits = h.visits;
  std::stable_sort(visits.begin(), visits.end(), [](const auto& a, const auto& b) { return a.odometer < b.odometer; });
  std::vector<TraceRow> rows;
  rows.reserve(state_->samples.size());
  std::size_t k = 0;  // first visit after the sample
  for (const auto& [t, odometer] : state_->samples) {
    while (k < visits.size() && visits[k].odometer <= odometer) ++k;
    TraceRow row;
    row.t = t;
    if (visits.empty()) {
      rows.push_back(row);
      continue;
    }
    const auto* before = k > 0 ? &visits[k - 1] : nullptr;
    const auto* after = k < visits.size() ? &visits[k] : nullptr;
    if (before && odometer - before->odometer <= options_.at_place_m) row.node = ids[before->place];
    else if (after && after->odometer - odometer <= options_.at_place_m) row.node = ids[after->place];
    const auto* from = before ? before : after;
    row.from = ids[from->place];
    if (before && after && after->place != before->place) {
      row.to = ids[after->place];
      const int e = h.find_edge(before->place, after->place);
      const double length = e >= 0 ? h.edges[e].length : after->odometer - before->odometer;
      row.offset = std::clamp(odometer - before->odometer, 0.0, length);
    } else {
      row.offset = before ? std::max(0.0, odometer - before->odometer) : 0.0;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::size_t Integrator::closures_made() const { return state_->ever_closed.size(); }

std::size_t Integrator::closures_undone() const {
  const auto& now = state_->hypotheses.front().closures;
  std::size_t undone = 0;
  for (std::size_t c : state_->ever_closed)
    if (std::find(now.begin(), now.end(), c) == now.end()) ++undone;
  return undone;
}

std::size_t Integrator::corners() const { return state_->integrated; }

}  // namespace routegraph::integration
