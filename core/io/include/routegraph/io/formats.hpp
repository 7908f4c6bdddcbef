#pragma once
// Reading and writing route graphs. Every reader throws routegraph::InputError with the file
// name and the line (XML, JSON) or element/feature id and what is wrong; readers never
// return a half-read graph. Writers produce the whole text in memory; write_graph() stores it
// atomically (temporary file in the target directory, then rename), so an existing file is
// either replaced whole or left untouched.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::io {

enum class Format { native, geojson, svg, dot };

/// Format from a file name: .rgx / .xml -> native, .geojson / .json -> geojson, .svg, .dot / .gv.
/// Throws ContractError naming the path for any other extension.
Format format_from_path(const std::filesystem::path& path);
/// Human name of a format ("native XML", "graph GeoJSON", "SVG", "GraphViz DOT"), for messages.
std::string_view format_name(Format format) noexcept;

// --- native XML (docs/format.md). Version 1. -------------------------------------------------
/// Parses native XML text; `source` names it in errors.
model::Graph parse_native(std::string_view text, const std::string& source);
/// Serialises deterministically: write(read(write(g))) == write(g), byte for byte. Numbers are
/// written with the shortest representation that reads back to the same double.
std::string write_native(const model::Graph& graph);

// --- graph GeoJSON (RFC 7946, WGS84 lon/lat) ---------------------------------------------------
/// Parses graph GeoJSON; converts lon/lat to the local ENU frame of the top-level "origin"
/// member, or of the first node when it is absent (the graph then records that origin).
model::Graph parse_geojson(std::string_view text, const std::string& source);
/// Throws ContractError if the graph has no origin (GeoJSON needs geo-referencing).
std::string write_geojson(const model::Graph& graph);

// --- pictures ----------------------------------------------------------------------------------
/// A polyline drawn over the graph (a driven path, a localization estimate). Metres, local frame.
struct SvgOverlay {
  std::string id;                    ///< SVG group id (letters, digits, '-')
  std::string title;                 ///< tooltip / legend text
  std::vector<model::Vec2> points;   ///< a gap (NaN point) breaks the line
  std::string stroke = "#d62728";    ///< SVG colour
  double stroke_px = 2.0;            ///< line width in pixels
};

struct SvgOptions {
  double pixels_per_metre = 0.0;  ///< 0: chosen so that the longer side is about 1200 px
  double margin_m = 5.0;          ///< empty border around the graph, metres
  bool node_labels = true;        ///< draw node ids (names, if set, in a tooltip)
  bool junction_angles = false;   ///< write each junction's turn angle near its node
  double default_width_m = 1.0;   ///< drawing width for corridors without a width
  std::vector<SvgOverlay> overlays; ///< drawn last, in order, with a legend
  /// Draw only this level: its nodes (and nodes without a level), the corridors between them,
  /// a mark where a vertical link leaves. ContractError if no node is on it.
  std::optional<std::string> level;
  /// A graph whose nodes name 2 or more levels is drawn as one panel per level, side by side
  /// in one frame and scale (groups `level-L`, their inner ids prefixed `level-L-`); false:
  /// every level in one plane, as for a one-level graph.
  bool level_panels = true;
};
/// SVG picture to scale: corridors as strokes of their width, one-way ones with an arrow, nodes
/// as dots. y is flipped so that north is up. Graphs with levels: see SvgOptions::level.
std::string write_svg(const model::Graph& graph, const SvgOptions& options = {});
/// GraphViz DOT: a digraph with one edge per directed corridor, labelled with its length, and
/// node positions as pos="x,y!" attributes (points = metres) for neato -n.
std::string write_dot(const model::Graph& graph);

// --- files -----------------------------------------------------------------------------------
/// Reads a whole file. Throws InputError if it cannot be opened or read.
std::string read_file(const std::filesystem::path& path);
/// Writes `content` to a temporary file beside `path`, flushes it and renames it over `path`.
/// On any failure the temporary file is removed, `path` is untouched, and Error is thrown.
/// Once `path` is replaced, stale temporaries of it (`.NAME.tmp-PID-...` left by a killed run
/// whose PID is no longer alive) are removed.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// The outputs of one run, replaced all together or not at all. stage() writes each content to
/// a temporary file beside its target at once (so a missing folder, a target that is a
/// directory or a full disk fail before any output is touched); commit() renames them all over
/// their targets and removes stale temporaries of those targets (as write_file_atomic does).
/// Destroying the set without commit() removes every temporary: the targets stay untouched.
/// Staging the same target twice keeps the later content. Throws Error like write_file_atomic.
class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  void stage(const std::filesystem::path& path, std::string_view content);
  /// Renames every staged temporary over its target, in staging order. If a rename fails
  /// (rare once staged: same folder), the remaining temporaries are removed and Error thrown.
  void commit();
  /// Removes every staged temporary (what the destructor does); the set is empty afterwards.
  void discard() noexcept;
  std::size_t size() const noexcept { return staged_.size(); }
  bool empty() const noexcept { return staged_.empty(); }

 private:
  struct Staged {
    std::filesystem::path target;
    std::filesystem::path temporary;
  };
  std::vector<Staged> staged_;
};

/// Removes the temporaries `.NAME.tmp-PID-...` of `target` in its folder whose PID is no
/// longer alive (a run killed mid-write). Returns how many were removed; never throws.
std::size_t remove_stale_temporaries(const std::filesystem::path& target) noexcept;

/// Parses text in a readable format (native or geojson); `source` names it in errors (e.g.
/// "<stdin>"). Throws ContractError for svg/dot (write-only formats), InputError for bad text.
model::Graph parse_graph(std::string_view text, Format format, const std::string& source);
/// Reads a graph in the format given by the extension (native or geojson). Throws InputError
/// if the file is missing, unreadable or malformed; ContractError for other extensions.
model::Graph read_graph(const std::filesystem::path& path);
/// Serialises a graph in the format given by the extension (native, geojson, svg, dot).
std::string serialise_graph(const model::Graph& graph, Format format);
/// serialise_graph + write_file_atomic.
void write_graph(const model::Graph& graph, const std::filesystem::path& path);

}  // namespace routegraph::io
