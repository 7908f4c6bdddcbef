// OpenStreetMap XML reader (osm.hpp; rules in importers/osm/README.md).
#include "routegraph/importers/osm/osm.hpp"

#include <tinyxml2.h>
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <fstream>
#include <system_error>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/importers/polylines/wgs84_lines.hpp"
#include "routegraph/io/xml_error.hpp"
#include "xml_stream.hpp"

namespace routegraph::importers {
namespace {

using Tags = std::vector<std::pair<std::string, std::string>>;

/// A node's position in OSM's own fixed point (1e-7 degree, about 1 cm): 16 bytes per node.
struct NodePosition {
  std::int64_t id;
  std::int32_t lat_e7, lon_e7;
};

/// A way that passed the filter, waiting for its nodes (they may follow it in the file).
struct PendingWay {
  std::int64_t id = 0;
  int file_line = 0;  // of the <way> in the file, for errors
  std::vector<std::int64_t> refs;
  SourceLine line;  // attributes only; points filled once all nodes are known
  bool reverse = false;
};

/// Closed ways with these keys are areas (outlines), not paths around them.
constexpr const char* kAreaKeys[] = {"building", "building:part", "landuse", "leisure", "natural",
                                     "amenity", "area:highway", "place", "parking"};
/// indoor=* values that are areas (Simple Indoor Tagging: rooms, areas and corridors are
/// mapped as outlines; the walkable centre line is highway=corridor).
constexpr const char* kIndoorAreaValues[] = {"room", "area", "corridor", "level", "yes"};

const std::string* find_tag(const Tags& tags, std::string_view key) {
  for (const auto& [k, v] : tags)
    if (k == key) return &v;
  return nullptr;
}

bool is_area(const Tags& tags) {
  if (const std::string* area = find_tag(tags, "area")) {
    if (*area == "yes") return true;
    if (*area == "no") return false;
  }
  for (const char* key : kAreaKeys)
    if (find_tag(tags, key)) return true;
  if (const std::string* indoor = find_tag(tags, "indoor"))
    for (const char* value : kIndoorAreaValues)
      if (*indoor == value) return true;
  return false;
}

/// The way's vertical layer: its layer tag (an integer), else +1 for a bridge, -1 for a tunnel
/// (values other than "no"), else 0. Ways on different layers cross without meeting.
int layer_of(const Tags& tags) {
  if (const std::string* layer = find_tag(tags, "layer")) {
    int value = 0;
    const auto [end, error] = std::from_chars(layer->data(), layer->data() + layer->size(), value);
    if (error == std::errc() && end == layer->data() + layer->size()) return value;
  }
  const auto tagged = [&](const char* key) {
    const std::string* value = find_tag(tags, key);
    return value && *value != "no";
  };
  if (tagged("bridge")) return 1;
  if (tagged("tunnel")) return -1;
  return 0;
}

class OsmReader {
 public:
  OsmReader(std::string source, const OsmOptions& options) : source_(std::move(source)), options_(options) {}

  OsmLines read(detail::XmlChildStream::Reader reader, std::size_t total_bytes) {
    detail::XmlChildStream stream(std::move(reader), source_, "osm");
    if (options_.progress) stream.on_chunk = [&](std::size_t done) { options_.progress(done, total_bytes); };
    detail::XmlChild child;
    while (stream.next(child)) {
      if (child.name == "node") {
        read_node(parse(child), child.line);
      } else if (child.name == "way") {
        read_way(parse(child), child.line);
      } else if (child.name == "relation") {
        if (!deleted(parse(child))) ++result_.report.relations_skipped;
      }  // <bounds>, <changeset>, <note>, <meta>: nothing to use
    }
    if (options_.progress) options_.progress(stream.bytes_read(), total_bytes);
    return finish();
  }

 private:
  const tinyxml2::XMLElement& parse(const detail::XmlChild& child) {
    document_.Parse(child.text.data(), child.text.size());
    if (document_.Error()) {
      const int line = child.line + std::max(0, document_.ErrorLineNum() - 1);
      throw InputError(source_, line, "<" + std::string(child.name) + ">",
                       "malformed XML: " + io::xml_error_text(document_.ErrorID()));
    }
    return *document_.RootElement();
  }

  static bool deleted(const tinyxml2::XMLElement& element) {
    const char* action = element.Attribute("action");  // JOSM files keep deleted objects
    return action && std::strcmp(action, "delete") == 0;
  }

  [[noreturn]] void fail(int line, const std::string& element, const std::string& message) const {
    throw InputError(source_, line, element, message);
  }

  template <typename Number>
  Number number(const tinyxml2::XMLElement& element, const char* attribute, int line, const std::string& what) const {
    const char* text = element.Attribute(attribute);
    if (!text) fail(line, what, std::string("missing attribute '") + attribute + "'");
    Number value{};
    const char* end = text + std::strlen(text);
    const auto [stop, error] = std::from_chars(text, end, value);
    if (error != std::errc() || stop != end)
      fail(line, what, std::string("attribute ") + attribute + "=\"" + text + "\" is not a number");
    return value;
  }

  static std::string label(const char* kind, const tinyxml2::XMLElement& element) {
    const char* id = element.Attribute("id");
    return std::string(kind) + (id ? std::string(" ") + id : std::string(" without id"));
  }

  void read_node(const tinyxml2::XMLElement& element, int line) {
    if (deleted(element) || element.BoolAttribute("visible", true) == false) return;
    const std::string what = label("node", element);
    const auto id = number<std::int64_t>(element, "id", line, what);
    const double lat = number<double>(element, "lat", line, what);
    const double lon = number<double>(element, "lon", line, what);
    if (!(std::isfinite(lat) && lat >= -90.0 && lat <= 90.0))
      fail(line, what, "lat " + std::string(element.Attribute("lat")) + " out of range [-90, 90]");
    if (!(std::isfinite(lon) && lon >= -180.0 && lon <= 180.0))
      fail(line, what, "lon " + std::string(element.Attribute("lon")) + " out of range [-180, 180]");
    if (!nodes_.empty() && id <= nodes_.back().id) nodes_sorted_ = false;
    nodes_.push_back({id, static_cast<std::int32_t>(std::lround(lat * 1e7)),
                      static_cast<std::int32_t>(std::lround(lon * 1e7))});
    ++result_.report.nodes_read;
  }

  void read_way(const tinyxml2::XMLElement& element, int line) {
    if (deleted(element) || element.BoolAttribute("visible", true) == false) return;
    const std::string what = label("way", element);
    const auto id = number<std::int64_t>(element, "id", line, what);
    ++result_.report.ways_read;
    std::vector<std::int64_t> refs;
    Tags tags;
    for (const auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
      const int child_line = line + child->GetLineNum() - 1;
      if (std::strcmp(child->Name(), "nd") == 0) {
        refs.push_back(number<std::int64_t>(*child, "ref", child_line, what + " <nd>"));
      } else if (std::strcmp(child->Name(), "tag") == 0) {
        const char* k = child->Attribute("k");
        const char* v = child->Attribute("v");
        if (!k || !v) fail(child_line, what, "<tag> needs attributes k and v");
        tags.emplace_back(k, v);
      }
    }
    auto& dropped = result_.report.ways_dropped;
    if (!options_.filter.matches(tags)) {
      ++dropped[osm_drop::filtered_by_tags];
      return;
    }
    if (std::none_of(refs.begin(), refs.end(), [&](std::int64_t ref) { return ref != refs.front(); })) {
      // Degenerate but harmless (real extracts have them: the Pickle campus one): dropped, counted.
      ++dropped[osm_drop::fewer_than_two_nodes];  // also no <nd> at all
      return;
    }
    if (refs.front() == refs.back() && is_area(tags)) {
      ++dropped[osm_drop::closed_area];
      return;
    }
    PendingWay way;
    way.id = id;
    way.file_line = line;
    way.refs = std::move(refs);
    way.line.id = "osm:way/" + std::to_string(id);
    if (const std::string* width = find_tag(tags, "width")) {
      way.line.width = parse_width_m(*width);
      if (!way.line.width) ++result_.report.widths_ignored;
    }
    if (const std::string* oneway = find_tag(tags, "oneway")) {
      const Oneway direction = parse_oneway(*oneway);
      way.line.oneway = direction != Oneway::none;
      way.reverse = direction == Oneway::reverse;
    }
    if (const std::string* level = find_tag(tags, "level")) way.line.level = *level;
    way.line.layer = layer_of(tags);
    if (const std::string* name = find_tag(tags, "name")) way.line.name = *name;
    ways_.push_back(std::move(way));
  }

  const NodePosition* find_node(std::int64_t id) const {
    const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), id,
                                     [](const NodePosition& node, std::int64_t key) { return node.id < key; });
    return it != nodes_.end() && it->id == id ? &*it : nullptr;
  }

  /// Each way's runs of consecutive nodes present in the file become lines, in degrees.
  void resolve_ways() {
    if (!nodes_sorted_) {  // files from the API and osmium are sorted; others are sorted here
      std::stable_sort(nodes_.begin(), nodes_.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
      nodes_.erase(std::unique(nodes_.begin(), nodes_.end(), [](const auto& a, const auto& b) { return a.id == b.id; }),
                   nodes_.end());  // a repeated id: the first one counts
    }
    for (auto& way : ways_) {
      std::size_t lines_before = result_.lines.size();
      std::vector<model::Vec2> run;
      const auto close_run = [&] {
        if (run.size() >= 2) {
          SourceLine line = way.line;
          line.points = std::move(run);
          if (way.reverse) std::reverse(line.points.begin(), line.points.end());
          result_.lines.push_back(std::move(line));
        }
        run.clear();
      };
      for (const std::int64_t ref : way.refs) {
        if (const NodePosition* node = find_node(ref)) {
          run.emplace_back(node->lon_e7 * 1e-7, node->lat_e7 * 1e-7);
        } else {
          if (!options_.skip_bad_ways)
            fail(way.file_line, "way " + std::to_string(way.id),
                 "refers to node " + std::to_string(ref) +
                     ", which is not in the file (an extract cut at its border? --skip-bad-lines drops the missing part)");
          ++result_.report.missing_node_refs;
          close_run();
        }
      }
      close_run();
      if (result_.lines.size() == lines_before) {
        ++result_.report.ways_dropped[osm_drop::missing_nodes];
      } else {
        ++result_.report.ways_kept;
      }
      way = PendingWay{};  // free the refs early
    }
    result_.report.lines = result_.lines.size();
  }

  OsmLines finish() {
    resolve_ways();
    result_.origin = choose_origin(result_.lines, options_.origin);
    if (result_.origin) place_in_local_frame(result_.lines, *result_.origin);
    return std::move(result_);
  }

  std::string source_;
  const OsmOptions& options_;
  tinyxml2::XMLDocument document_;
  std::vector<NodePosition> nodes_;
  bool nodes_sorted_ = true;
  std::vector<PendingWay> ways_;
  OsmLines result_;
};

}  // namespace

OsmLines read_osm_lines(const std::filesystem::path& path, const OsmOptions& options) {
  const std::string source = path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(source, "cannot open file");
  const auto size = std::filesystem::file_size(path, error);
  const std::size_t total = error ? 0 : static_cast<std::size_t>(size);
  // gzread passes plain files through, so .osm and .osm.gz (any name) share one path.
  gzFile file = gzopen(source.c_str(), "rb");
  if (file == nullptr) throw InputError(source, "cannot open file");
  const std::unique_ptr<gzFile_s, int (*)(gzFile)> closer(file, gzclose);
  gzbuffer(file, 1 << 17);
  auto reader = [file, &source](char* buffer, std::size_t bytes) -> std::size_t {
    const int n = gzread(file, buffer, static_cast<unsigned>(std::min<std::size_t>(bytes, 1u << 30)));
    if (n < 0) {
      int code = Z_OK;
      const char* message = gzerror(file, &code);
      throw InputError(source, std::string("corrupt or truncated gzip data: ") + (message ? message : "read error"));
    }
    return static_cast<std::size_t>(n);
  };
  // Progress in bytes of the file as stored (compressed or not).
  OsmOptions with_progress = options;
  if (options.progress)
    with_progress.progress = [&options, file, total](std::size_t, std::size_t) {
      options.progress(std::min<std::size_t>(static_cast<std::size_t>(gzoffset(file)), total), total);
    };
  return OsmReader(source, with_progress).read(reader, total);
}

OsmLines parse_osm(std::string_view text, const std::string& source, const OsmOptions& options) {
  std::size_t offset = 0;
  auto reader = [&](char* buffer, std::size_t bytes) -> std::size_t {
    const std::size_t n = std::min(bytes, text.size() - offset);
    std::memcpy(buffer, text.data() + offset, n);
    offset += n;
    return n;
  };
  return OsmReader(source, options).read(reader, text.size());
}

}  // namespace routegraph::importers
