#pragma once
// Internal: what indoorgml_lines and indoorgml_graph share (not installed): the frame (file
// CRS -> local metres), the levels of the States, reverse pairs, a State's position and the
// curve of a Transition in local metres.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/geo/local_frame.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"

namespace routegraph::importers::detail {

using model::Vec2;
using Vec3 = Eigen::Vector3d;

constexpr double kSamePoint = 1e-3;  // metres: a curve end "at" its State

/// Throws ContractError for options out of range.
void check_options(const IndoorGmlOptions& options);

/// File CRS -> local metres (see indoorgml.hpp "Coordinates").
class Frame {
 public:
  /// Throws InputError(source) for coordinates that do not fit the CRS.
  Frame(const IndoorNetwork& network, const std::string& source, const IndoorGmlOptions& options);
  Vec2 to_local(const Vec3& p) const;
  const Vec2& offset() const { return offset_; }
  const std::optional<model::GeoOrigin>& origin() const { return origin_; }

 private:
  enum class Crs { local, utm, geographic } kind_ = Crs::local;
  int zone_ = 0;
  bool north_ = true;
  Vec2 offset_{0.0, 0.0};
  std::optional<model::GeoOrigin> origin_;
  std::optional<geo::LocalFrame> frame_;
};

/// The level of every State (see indoorgml.hpp "Levels").
struct LevelAssignment {
  std::vector<model::Level> levels;              ///< lowest first; levels without elevation last
  std::map<std::string, std::string> of_state;   ///< State id -> level id (absent: no level)
  std::vector<double> heights() const;           ///< elevations of the levels that have one
};
LevelAssignment assign_levels(const IndoorNetwork& network, const IndoorGmlOptions& options);

/// Transitions after merging reverse pairs: each entry the kept Transition and the ids merged
/// (its own first). `by_name`: also `X` / `X-REVERSE` and any two with the same States
/// reversed (the graph's rule); otherwise only a twin with the same curve reversed.
struct Passage {
  const IndoorTransition* transition = nullptr;
  std::vector<std::string> ids;
};
std::vector<Passage> merge_reverse_pairs(const IndoorNetwork& network, bool merge, bool by_name, std::size_t& merged);

/// The curve of `t` in local metres, from its first State to its second: turned round if
/// drawn the other way, the States' points added where it stops more than 1 mm short, the
/// ends put exactly on the States. With `z`, the heights of the points (the States' z where
/// their points were added). Throws InputError when there is neither a curve nor positions.
std::vector<Vec2> passage_points(const IndoorTransition& t, const std::map<std::string, const IndoorState*>& states,
                                 const Frame& frame, const std::string& source, std::vector<double>* z = nullptr);

/// key="value" pairs of a gml:description (`storey="F1":type="corner":`); lower-case keys.
std::map<std::string, std::string> description_pairs(const std::optional<std::string>& description);

}  // namespace routegraph::importers::detail
