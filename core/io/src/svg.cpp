// SVG picture of a route graph, to scale, north up.
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/node_lookup.hpp"
#include "routegraph/model/topology.hpp"
#include "text.hpp"

namespace routegraph::io {
namespace {

using model::Vec2;

constexpr double kAutoSizePixels = 1200.0;  // longer side when pixels_per_metre is 0
constexpr const char* kCorridorFill = "#dbe4ee";
constexpr const char* kCentreLine = "#4a6a8a";
constexpr const char* kNodeColour = "#c0392b";
constexpr const char* kTextColour = "#222222";

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// The corridor's polyline if it can be drawn: nodes present (or own geometry), all finite.
std::optional<std::vector<Vec2>> drawable_polyline(const model::NodeLookup& nodes, const model::Corridor& corridor) {
  try {
    auto polyline = model::corridor_polyline(nodes, corridor);
    if (polyline.size() < 2 || !std::all_of(polyline.begin(), polyline.end(), finite)) return std::nullopt;
    return polyline;
  } catch (const ContractError&) {
    return std::nullopt;  // dangling reference: validation reports it, the picture leaves it out
  }
}

/// World (metres, y north) to picture (pixels, y down) mapping.
class Canvas {
 public:
  /// The extent is that of `extent` (the whole graph: every level panel the same frame).
  Canvas(const model::Graph& extent, const SvgOptions& options) {
    const model::Graph& graph = extent;
    double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
    double max_x = -min_x, max_y = -min_x;
    auto extend = [&](const Vec2& p) {
      min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    };
    for (const auto& node : graph.nodes)
      if (finite(node.position)) extend(node.position);
    const model::NodeLookup nodes(graph);
    for (const auto& corridor : graph.corridors)
      if (auto polyline = drawable_polyline(nodes, corridor))
        for (const auto& p : *polyline) extend(p);
    if (min_x > max_x) min_x = max_x = min_y = max_y = 0.0;  // nothing drawable
    const double world_width = std::max(max_x - min_x + 2.0 * options.margin_m, 1.0);
    const double world_height = std::max(max_y - min_y + 2.0 * options.margin_m, 1.0);
    scale_ = options.pixels_per_metre > 0.0 ? options.pixels_per_metre
                                            : kAutoSizePixels / std::max(world_width, world_height);
    left_ = min_x - options.margin_m - (world_width - (max_x - min_x + 2.0 * options.margin_m)) / 2.0;
    top_ = max_y + options.margin_m + (world_height - (max_y - min_y + 2.0 * options.margin_m)) / 2.0;
    width_px_ = world_width * scale_;
    // A band above the drawing for the overlays' legend, so that it covers nothing.
    const auto titled = std::count_if(options.overlays.begin(), options.overlays.end(),
                                      [](const SvgOverlay& o) { return !o.title.empty(); });
    band_px_ = titled > 0 ? 8.0 + 16.0 * static_cast<double>(titled) : 0.0;
    height_px_ = world_height * scale_ + band_px_;
  }

  Vec2 to_pixels(const Vec2& world) const {
    return {(world.x() - left_) * scale_, (top_ - world.y()) * scale_ + band_px_};
  }
  double scale() const { return scale_; }
  double width_px() const { return width_px_; }
  double height_px() const { return height_px_; }

 private:
  double scale_ = 1.0, left_ = 0.0, top_ = 0.0, width_px_ = 0.0, height_px_ = 0.0, band_px_ = 0.0;
};

std::string px(double value) { return detail::format_trimmed(value, 2); }

std::string points_attribute(const Canvas& canvas, const std::vector<Vec2>& polyline) {
  std::string text;
  for (const auto& p : polyline) {
    const Vec2 q = canvas.to_pixels(p);
    if (!text.empty()) text += ' ';
    text += px(q.x()) + "," + px(q.y());
  }
  return text;
}

/// A filled triangle at the middle of the polyline (pixels), pointing along it.
std::string arrowhead(const std::vector<Vec2>& pixels, double size) {
  double total = 0.0;
  for (std::size_t i = 1; i < pixels.size(); ++i) total += (pixels[i] - pixels[i - 1]).norm();
  double remaining = total / 2.0;
  for (std::size_t i = 1; i < pixels.size(); ++i) {
    const Vec2 segment = pixels[i] - pixels[i - 1];
    const double length = segment.norm();
    if (length <= 0.0 || (remaining > length && i + 1 < pixels.size())) {
      remaining -= length;
      continue;
    }
    const Vec2 direction = segment / length;
    const Vec2 normal(-direction.y(), direction.x());
    const Vec2 tip = pixels[i - 1] + direction * std::min(remaining + size / 2.0, length);
    const Vec2 back = tip - direction * size;
    const Vec2 a = back + normal * (size / 2.0), b = back - normal * (size / 2.0);
    return "M" + px(tip.x()) + "," + px(tip.y()) + " L" + px(a.x()) + "," + px(a.y()) + " L" + px(b.x()) + "," +
           px(b.y()) + " Z";
  }
  return {};
}

/// Largest 1, 2 or 5 times a power of ten that is at most `limit` metres.
double nice_length(double limit) {
  const double power = std::pow(10.0, std::floor(std::log10(limit)));
  for (double step : {5.0, 2.0, 1.0})
    if (step * power <= limit) return step * power;
  return power;
}

void write_corridors(std::string& out, const model::Graph& graph, const Canvas& canvas, const SvgOptions& options) {
  std::string fills, centres, arrows;
  const model::NodeLookup nodes(graph);
  for (const auto& corridor : graph.corridors) {
    auto polyline = drawable_polyline(nodes, corridor);
    if (!polyline) continue;
    const double width =
        corridor.width && std::isfinite(*corridor.width) && *corridor.width > 0.0 ? *corridor.width : options.default_width_m;
    const std::string points = points_attribute(canvas, *polyline);
    fills += "    <polyline points=\"" + points + "\" stroke-width=\"" + px(width * canvas.scale()) + "\"><title>" +
             detail::xml_escape(corridor.id + (corridor.name ? " (" + *corridor.name + ")" : std::string())) +
             "</title></polyline>\n";
    centres += "    <polyline points=\"" + points + "\"/>\n";
    if (corridor.oneway) {
      std::vector<Vec2> pixels;
      for (const auto& p : *polyline) pixels.push_back(canvas.to_pixels(p));
      const std::string path = arrowhead(pixels, 10.0);
      if (!path.empty()) arrows += "    <path d=\"" + path + "\"/>\n";
    }
  }
  out += "  <g id=\"corridors\" fill=\"none\" stroke=\"" + std::string(kCorridorFill) +
         "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n" + fills + "  </g>\n";
  out += "  <g id=\"centre-lines\" fill=\"none\" stroke=\"" + std::string(kCentreLine) + "\" stroke-width=\"1\">\n" +
         centres + "  </g>\n";
  out += "  <g id=\"oneway-arrows\" fill=\"" + std::string(kCentreLine) + "\">\n" + arrows + "  </g>\n";
}

void write_nodes(std::string& out, const model::Graph& graph, const Canvas& canvas, const SvgOptions& options) {
  std::string dots, labels;
  for (const auto& node : graph.nodes) {
    if (!finite(node.position)) continue;
    const Vec2 p = canvas.to_pixels(node.position);
    dots += "    <circle cx=\"" + px(p.x()) + "\" cy=\"" + px(p.y()) + "\" r=\"3\"><title>" +
            detail::xml_escape(node.name ? node.id + ": " + *node.name : node.id) + "</title></circle>\n";
    if (options.node_labels)
      labels += "    <text x=\"" + px(p.x() + 5.0) + "\" y=\"" + px(p.y() - 5.0) + "\">" + detail::xml_escape(node.id) +
                "</text>\n";
  }
  out += "  <g id=\"nodes\" fill=\"" + std::string(kNodeColour) + "\">\n" + dots + "  </g>\n";
  if (options.node_labels)
    out += "  <g id=\"node-labels\" font-family=\"sans-serif\" font-size=\"11\" fill=\"" + std::string(kTextColour) +
           "\">\n" + labels + "  </g>\n";
}

/// Each junction's turn angle, placed beside its incoming corridor on the side it turns to, so
/// that the several junctions of one node do not cover each other.
void write_junction_angles(std::string& out, const model::Graph& graph, const Canvas& canvas) {
  const model::Topology topology(graph);
  std::string labels;
  for (model::JunctionIndex j = 0; j < topology.junction_count(); ++j) {
    const model::Junction& junction = topology.junction(j);
    const Vec2 node = topology.node_position(junction.node);
    const double heading = topology.corridor(junction.in).end_heading;
    if (!finite(node) || !std::isfinite(heading) || !std::isfinite(junction.angle_deg)) continue;
    // Pixels have y down: flip the world direction.
    const Vec2 back(-std::cos(heading), std::sin(heading));
    const Vec2 left(-std::sin(heading), -std::cos(heading));
    const Vec2 p = canvas.to_pixels(node) + back * 24.0 + left * (12.0 * junction.angle_deg / 90.0);
    labels += "    <text x=\"" + px(p.x()) + "\" y=\"" + px(p.y()) + "\">" +
              detail::format_fixed(junction.angle_deg, 0) + "\u00b0<title>" +
              detail::xml_escape(topology.junction_label(j)) + "</title></text>\n";
  }
  out += "  <g id=\"junction-angles\" font-family=\"sans-serif\" font-size=\"9\" fill=\"#1a5276\" "
         "text-anchor=\"middle\">\n" + labels + "  </g>\n";
}

void write_scale_bar(std::string& out, const Canvas& canvas) {
  const double metres = nice_length(canvas.width_px() / 5.0 / canvas.scale());
  const double length = metres * canvas.scale();
  const double x = 10.0, y = canvas.height_px() - 10.0;
  out += "  <g id=\"scale-bar\" stroke=\"" + std::string(kTextColour) + "\" stroke-width=\"2\">\n";
  out += "    <line x1=\"" + px(x) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + length) + "\" y2=\"" + px(y) + "\"/>\n";
  out += "    <text x=\"" + px(x) + "\" y=\"" + px(y - 4.0) + "\" stroke=\"none\" fill=\"" + kTextColour +
         "\" font-family=\"sans-serif\" font-size=\"11\">" + detail::format_trimmed(metres, 3) + " m</text>\n";
  out += "  </g>\n";
}

void write_overlays(std::string& out, const Canvas& canvas, const SvgOptions& options) {
  double legend_y = 18.0;
  for (const SvgOverlay& overlay : options.overlays) {
    out += "  <g id=\"" + detail::xml_escape(overlay.id) + "\" fill=\"none\" stroke=\"" +
           detail::xml_escape(overlay.stroke) + "\" stroke-width=\"" + px(overlay.stroke_px) +
           "\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
    if (!overlay.title.empty()) out += "    <title>" + detail::xml_escape(overlay.title) + "</title>\n";
    std::vector<Vec2> run;
    const auto flush = [&] {
      if (run.size() >= 2) out += "    <polyline points=\"" + points_attribute(canvas, run) + "\"/>\n";
      run.clear();
    };
    for (const Vec2& p : overlay.points) {
      if (finite(p)) run.push_back(p);
      else flush();
    }
    flush();
    out += "  </g>\n";
    if (!overlay.title.empty()) {  // legend, top left
      out += "  <g font-family=\"sans-serif\" font-size=\"12\">\n    <line x1=\"10\" y1=\"" + px(legend_y - 4) +
             "\" x2=\"34\" y2=\"" + px(legend_y - 4) + "\" stroke=\"" + detail::xml_escape(overlay.stroke) +
             "\" stroke-width=\"" + px(overlay.stroke_px) + "\"/>\n    <text x=\"40\" y=\"" + px(legend_y) + "\">" +
             detail::xml_escape(overlay.title) + "</text>\n  </g>\n";
      legend_y += 16.0;
    }
  }
}

// The picture's content (no <svg> element) on a canvas.
void write_body(std::string& out, const model::Graph& graph, const Canvas& canvas, const SvgOptions& options) {
  write_corridors(out, graph, canvas, options);
  write_nodes(out, graph, canvas, options);
  if (options.junction_angles) write_junction_angles(out, graph, canvas);
  write_overlays(out, canvas, options);
  write_scale_bar(out, canvas);
}

// Levels named by nodes: declared levels first (in order), then the others as first seen.
std::vector<std::string> levels_in_use(const model::Graph& graph) {
  std::vector<std::string> used, out;
  for (const auto& node : graph.nodes)
    if (node.level && std::find(used.begin(), used.end(), *node.level) == used.end()) used.push_back(*node.level);
  for (const auto& level : graph.levels)
    if (std::find(used.begin(), used.end(), level.id) != used.end()) out.push_back(level.id);
  for (const auto& id : used)
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  return out;
}

// The nodes of one level (and those without a level), the corridors between them; plus, per
// node, the vertical links leaving it ("lift L1 to 1").
model::Graph level_graph(const model::Graph& graph, const std::string& level,
                         std::vector<std::pair<Vec2, std::string>>& vertical_marks) {
  model::Graph out;
  out.name = graph.name;
  std::unordered_map<std::string, const model::Node*> nodes;
  for (const auto& node : graph.nodes) nodes.emplace(node.id, &node);
  auto on_level = [&](const model::Node& n) { return !n.level || *n.level == level; };
  for (const auto& node : graph.nodes)
    if (on_level(node)) out.nodes.push_back(node);
  for (const auto& corridor : graph.corridors) {
    const auto a = nodes.find(corridor.from), b = nodes.find(corridor.to);
    if (a == nodes.end() || b == nodes.end()) continue;
    const bool in_a = on_level(*a->second), in_b = on_level(*b->second);
    if (in_a && in_b && !corridor.vertical) {
      out.corridors.push_back(corridor);
    } else if (in_a != in_b || (corridor.vertical && (in_a || in_b))) {
      const model::Node& here = in_a ? *a->second : *b->second;
      const model::Node& there = in_a ? *b->second : *a->second;
      std::string what = corridor.vertical ? std::string(model::to_string(corridor.vertical->kind)) +
                                                 (corridor.vertical->shaft.empty() ? "" : " " + corridor.vertical->shaft)
                                           : "corridor " + corridor.id;
      vertical_marks.emplace_back(here.position, what + " to " + there.level.value_or("?"));
    }
  }
  return out;
}

std::string level_title(const model::Graph& graph, const std::string& level) {
  std::string title = "level " + level;
  if (const model::Level* declared = graph.find_level(level)) {
    if (declared->name) title += " " + *declared->name;
    if (declared->elevation) title += " (" + detail::format_trimmed(*declared->elevation, 2) + " m)";
  }
  return title;
}

void write_vertical_marks(std::string& out, const Canvas& canvas, const std::vector<std::pair<Vec2, std::string>>& marks) {
  out += "  <g id=\"vertical-links\" font-family=\"sans-serif\" font-size=\"10\" fill=\"#6c3483\">\n";
  for (const auto& [position, text] : marks) {
    if (!finite(position)) continue;
    const Vec2 p = canvas.to_pixels(position);
    out += "    <rect x=\"" + px(p.x() - 5.0) + "\" y=\"" + px(p.y() - 5.0) +
           "\" width=\"10\" height=\"10\" fill=\"none\" stroke=\"#6c3483\" stroke-width=\"1.5\"/>\n";
    out += "    <text x=\"" + px(p.x() + 7.0) + "\" y=\"" + px(p.y() + 12.0) + "\">" + detail::xml_escape(text) + "</text>\n";
  }
  out += "  </g>\n";
}

// Group ids of one panel get the panel's prefix, so that the document's ids stay unique.
std::string prefixed_ids(const std::string& body, const std::string& prefix) {
  std::string out;
  const std::string key = " id=\"";
  std::size_t at = 0;
  for (std::size_t found; (found = body.find(key, at)) != std::string::npos; at = found + key.size())
    out += body.substr(at, found + key.size() - at) + prefix;
  return out + body.substr(at);
}

}  // namespace

std::string write_svg(const model::Graph& graph, const SvgOptions& options) {
  if (!std::isfinite(options.pixels_per_metre) || options.pixels_per_metre < 0.0)
    throw ContractError("SvgOptions::pixels_per_metre must be finite and >= 0 (0: automatic)");
  if (!std::isfinite(options.margin_m) || options.margin_m < 0.0)
    throw ContractError("SvgOptions::margin_m must be finite and >= 0");
  if (!std::isfinite(options.default_width_m) || options.default_width_m <= 0.0)
    throw ContractError("SvgOptions::default_width_m must be finite and > 0");
  const std::vector<std::string> levels = levels_in_use(graph);
  if (options.level && std::find(levels.begin(), levels.end(), *options.level) == levels.end())
    throw ContractError("no node is on level '" + *options.level + "'" +
                        (levels.empty() ? std::string(" (the graph has no levels)") : ""));
  std::vector<std::string> panels;
  if (options.level) panels = {*options.level};
  else if (levels.size() >= 2 && options.level_panels) panels = levels;
  const Canvas canvas(graph, options);
  constexpr double kGap = 20.0, kTitle = 24.0;
  const double panel_count = panels.empty() ? 1.0 : static_cast<double>(panels.size());
  const double title_px = panels.empty() ? 0.0 : kTitle;
  const std::string width = px(canvas.width_px() * panel_count + kGap * (panel_count - 1.0));
  const std::string height = px(canvas.height_px() + title_px);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + width + "\" height=\"" + height + "\" viewBox=\"0 0 " +
         width + " " + height + "\">\n";
  out += "  <title>" + detail::xml_escape(graph.name.empty() ? "route graph" : graph.name) + "</title>\n";
  out += "  <desc>" + std::to_string(graph.nodes.size()) + " nodes, " + std::to_string(graph.corridors.size()) +
         " corridors; " + detail::format_trimmed(canvas.scale(), 4) + " px per metre, north up" +
         (panels.empty() ? std::string() : "; " + std::to_string(panels.size()) + " level panel(s)") + "</desc>\n";
  out += "  <rect x=\"0\" y=\"0\" width=\"" + width + "\" height=\"" + height + "\" fill=\"white\"/>\n";
  if (panels.empty()) {
    write_body(out, graph, canvas, options);
  } else {
    // One panel per level, side by side, each in the whole graph's frame and scale.
    for (std::size_t k = 0; k < panels.size(); ++k) {
      std::vector<std::pair<Vec2, std::string>> marks;
      const model::Graph level = level_graph(graph, panels[k], marks);
      std::string body;
      write_body(body, level, canvas, options);
      write_vertical_marks(body, canvas, marks);
      const std::string id = "level-" + panels[k];
      out += "  <g id=\"" + detail::xml_escape(id) + "\" transform=\"translate(" +
             px(static_cast<double>(k) * (canvas.width_px() + kGap)) + "," + px(title_px) + ")\">\n";
      out += "  <text x=\"10\" y=\"-8\" font-family=\"sans-serif\" font-size=\"14\" font-weight=\"bold\" fill=\"" +
             std::string(kTextColour) + "\">" + detail::xml_escape(level_title(graph, panels[k])) + "</text>\n";
      out += prefixed_ids(body, detail::xml_escape(id) + "-");
      out += "  </g>\n";
    }
  }
  out += "</svg>\n";
  return out;
}

}  // namespace routegraph::io
