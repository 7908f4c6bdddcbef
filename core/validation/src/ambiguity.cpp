#include "routegraph/validation/ambiguity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::validation {
namespace {

using model::JunctionIndex;
using PairKey = std::uint64_t;  // (lower junction << 32) | higher junction

PairKey pair_key(JunctionIndex a, JunctionIndex b) {
  if (a > b) std::swap(a, b);
  return (static_cast<PairKey>(a) << 32) | b;
}
JunctionIndex first_of(PairKey key) { return static_cast<JunctionIndex>(key >> 32); }
JunctionIndex second_of(PairKey key) { return static_cast<JunctionIndex>(key & 0xffffffffu); }

bool signatures_match(const model::Junction& a, const model::Junction& b, const AmbiguityOptions& options) {
  return model::angle_difference_deg(a.angle_deg, b.angle_deg) <= options.angle_tolerance_deg &&
         std::fabs(a.out_length - b.out_length) <= options.length_tolerance_ratio * std::max(a.out_length, b.out_length);
}

// Junctions sorted into cells of (angle, log length) at least as large as the tolerances,
// so that matching signatures lie in the same or neighbouring cells.
class SignatureCells {
 public:
  SignatureCells(const model::Topology& topology, std::size_t junctions, const AmbiguityOptions& options) {
    const double tolerance = options.angle_tolerance_deg;
    angle_cells_ = tolerance > 0.0 ? static_cast<std::int64_t>(std::clamp(std::floor(360.0 / tolerance), 1.0, 3.6e6))
                                   : 3600000;
    const double ratio = options.length_tolerance_ratio;
    single_length_cell_ = ratio >= 1.0;  // every positive length matches every other
    log_cell_ = ratio > 0.0 && ratio < 1.0 ? std::max(-std::log1p(-ratio), 1e-12) : 1e-12;
    entries_.reserve(junctions);
    for (JunctionIndex j = 0; j < junctions; ++j) entries_.push_back({cell_of(topology.junction(j)), j});
    sort_entries();
    range_of_.resize(junctions);
    for (std::size_t i = 0; i < entries_.size();) {
      std::size_t end = i;
      while (end < entries_.size() && entries_[end].cell == entries_[i].cell) ++end;
      for (std::size_t k = i; k < end; ++k) range_of_[entries_[k].junction] = static_cast<std::uint32_t>(ranges_.size());
      ranges_.push_back({entries_[i].cell, i, end, 0});
      i = end;
    }
    // The neighbouring cells depend on the cell only: found once per cell, not per junction.
    neighbour_offsets_.reserve(ranges_.size() + 1);
    neighbour_offsets_.push_back(0);
    for (const Range& range : ranges_) {
      find_neighbour_ranges(range.cell);
      neighbour_offsets_.push_back(static_cast<std::uint32_t>(neighbours_.size()));
    }
  }

  /// Calls f(range) for the junction's own cell and each neighbouring one (each once).
  template <typename F>
  void for_each_neighbour_cell(JunctionIndex j, F&& f) const {
    const std::uint32_t r = range_of_[j];
    for (std::uint32_t k = neighbour_offsets_[r]; k < neighbour_offsets_[r + 1]; ++k) f(ranges_[neighbours_[k]]);
  }
  JunctionIndex member(std::size_t position) const { return entries_[position].junction; }
  /// Calls f(range) for every non-empty cell, in cell order.
  template <typename F>
  void for_each_cell(F&& f) const {
    for (const Range& r : ranges_) f(r);
  }
  /// Counts, per cell, the junctions flagged in `flags` (crowded ones).
  void count_flagged(const std::vector<bool>& flags) {
    for (Range& r : ranges_) {
      r.flagged = 0;
      for (std::size_t i = r.begin; i < r.end; ++i) r.flagged += flags[entries_[i].junction];
    }
  }

  struct Cell {
    std::int64_t angle = 0, length = 0;
    auto operator<=>(const Cell&) const = default;
  };
  struct Range {
    Cell cell;
    std::size_t begin = 0, end = 0;  // positions in the sorted entries
    std::size_t flagged = 0;
  };

 private:
  static constexpr std::int64_t kSpecial = std::numeric_limits<std::int64_t>::min();
  struct Entry {
    Cell cell;
    JunctionIndex junction = 0;
    auto operator<=>(const Entry&) const = default;
  };

  /// Sorts entries_ (built in junction order) by cell, then junction. When the occupied cells
  /// span few keys (the usual case: a few dozen angle cells times a hundred length cells), a
  /// counting sort by cell, which keeps the junction order within a cell, in linear time;
  /// otherwise a comparison sort. Same order either way.
  void sort_entries() {
    std::int64_t low = std::numeric_limits<std::int64_t>::max(), high = std::numeric_limits<std::int64_t>::min();
    for (const Entry& e : entries_)
      if (e.cell.length != kSpecial) low = std::min(low, e.cell.length), high = std::max(high, e.cell.length);
    const bool any_length = low <= high;
    // Keys: 0 for kSpecial, else 1 + the value's offset (angle from 0, length from `low`).
    const double lengths = any_length ? static_cast<double>(high) - static_cast<double>(low) + 2.0 : 1.0;
    const double keys = (static_cast<double>(angle_cells_) + 1.0) * lengths;
    if (!(keys <= 4.0 * static_cast<double>(entries_.size()) + 1024.0) || keys >= 4294967295.0) {  // keys fit 32 bits
      std::sort(entries_.begin(), entries_.end());
      return;
    }
    const std::size_t length_keys = static_cast<std::size_t>(lengths);
    const auto key = [&](const Cell& c) {
      const std::size_t a = c.angle == kSpecial ? 0 : static_cast<std::size_t>(c.angle) + 1;
      const std::size_t l = c.length == kSpecial ? 0 : static_cast<std::size_t>(c.length - low) + 1;
      return a * length_keys + l;
    };
    // Keys per junction (entries_ is in junction order), the junctions in key order (stable:
    // junction order within a key), then entries_ rewritten front to back from the keys (no
    // second array of entries, no random swaps of them: both cost at a million junctions).
    std::vector<std::uint32_t> key_of(entries_.size());
    std::vector<std::uint32_t> start(static_cast<std::size_t>(keys) + 1, 0);
    for (std::size_t j = 0; j < entries_.size(); ++j) ++start[(key_of[j] = static_cast<std::uint32_t>(key(entries_[j].cell))) + 1];
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<JunctionIndex> order(entries_.size());
    for (std::size_t j = 0; j < entries_.size(); ++j) order[start[key_of[j]]++] = static_cast<JunctionIndex>(j);
    for (std::size_t p = 0; p < entries_.size(); ++p) {
      const std::uint32_t k = key_of[order[p]];
      const std::size_t a = k / length_keys, l = k % length_keys;
      entries_[p] = {Cell{a == 0 ? kSpecial : static_cast<std::int64_t>(a) - 1, l == 0 ? kSpecial : low + static_cast<std::int64_t>(l) - 1},
                     order[p]};
    }
  }

  /// Appends to neighbours_ the ranges of `cell` and of each neighbouring cell (each once).
  void find_neighbour_ranges(const Cell& cell) {
    std::array<Cell, 9> cells;
    std::size_t used = 0;
    if (cell.angle == kSpecial || cell.length == kSpecial) {
      cells[used++] = cell;  // not finite / not positive: only exact partners can match
    } else {
      for (std::int64_t da = -1; da <= 1; ++da)
        for (std::int64_t dl = -1; dl <= 1; ++dl) {
          const Cell c{((cell.angle + da) % angle_cells_ + angle_cells_) % angle_cells_,
                       single_length_cell_ ? cell.length : cell.length + dl};
          if (std::find(cells.begin(), cells.begin() + used, c) == cells.begin() + used) cells[used++] = c;
        }
    }
    for (std::size_t i = 0; i < used; ++i) {
      auto it = std::lower_bound(ranges_.begin(), ranges_.end(), cells[i],
                                 [](const Range& r, const Cell& k) { return r.cell < k; });
      if (it != ranges_.end() && it->cell == cells[i]) neighbours_.push_back(static_cast<std::uint32_t>(it - ranges_.begin()));
    }
  }

  /// fmod(fmod(x, 360) + 360, 360), bit for bit, without fmod where it is a no-op or a
  /// subtraction (fmod is exact: for 0 <= x < 360 it is x, for 360 <= x < 720 it is x - 360,
  /// which is exact too). Angles of junctions are in (-180, 180]: the fast paths.
  static double wrap_360(double x) {
    const double inner = x >= 0.0 && x < 360.0 ? x : std::fmod(x, 360.0);
    const double shifted = inner + 360.0;
    return shifted >= 360.0 && shifted < 720.0 ? shifted - 360.0 : std::fmod(shifted, 360.0);
  }

  Cell cell_of(const model::Junction& junction) const {
    Cell cell;
    if (!std::isfinite(junction.angle_deg)) {
      cell.angle = kSpecial;
    } else {
      const double shifted = wrap_360(junction.angle_deg + 180.0);  // [0, 360)
      const double width = 360.0 / static_cast<double>(angle_cells_);
      cell.angle = std::min(static_cast<std::int64_t>(shifted / width), angle_cells_ - 1);
    }
    const double length = junction.out_length;
    if (!(length > 0.0) || !std::isfinite(length)) cell.length = kSpecial;
    else if (!single_length_cell_) cell.length = static_cast<std::int64_t>(std::floor(std::log(length) / log_cell_));
    return cell;
  }

  std::int64_t angle_cells_ = 1;
  bool single_length_cell_ = false;
  double log_cell_ = 1.0;
  std::vector<Entry> entries_;
  std::vector<Range> ranges_;
  std::vector<std::uint32_t> range_of_;          // per junction: its cell's range
  std::vector<std::uint32_t> neighbour_offsets_;  // per range: its neighbours in neighbours_
  std::vector<std::uint32_t> neighbours_;         // ranges of neighbouring cells, per range
};

}  // namespace

AmbiguityResult analyse_ambiguity(const model::Topology& topology, const AmbiguityOptions& options) {
  if (options.max_corners < 1)
    throw ContractError("analyse_ambiguity: max_corners must be >= 1, got " + std::to_string(options.max_corners));
  const std::size_t count = topology.junction_count();
  const auto junction = [&](JunctionIndex j) -> const model::Junction& { return topology.junction(j); };
  SignatureCells cells(topology, count, options);

  // Crowded junctions: too many candidates to track their pairs one by one.
  std::vector<bool> crowded(count, false);
  for (JunctionIndex j = 0; j < count; ++j) {
    std::size_t candidates = 0;
    cells.for_each_neighbour_cell(j, [&](const auto& range) { candidates += range.end - range.begin; });
    crowded[j] = candidates - 1 > options.max_candidates;
  }
  cells.count_flagged(crowded);

  // R_1: matching signature pairs with at least one uncrowded member.
  std::vector<PairKey> related;
  for (JunctionIndex a = 0; a < count; ++a) {
    if (crowded[a]) continue;
    cells.for_each_neighbour_cell(a, [&](const auto& range) {
      for (std::size_t i = range.begin; i < range.end; ++i) {
        const JunctionIndex b = cells.member(i);
        if (b != a && signatures_match(junction(a), junction(b), options)) related.push_back(pair_key(a, b));
      }
    });
  }
  std::sort(related.begin(), related.end());
  related.erase(std::unique(related.begin(), related.end()), related.end());

  // Predecessors: ordinary junctions whose outgoing corridor is this one's incoming corridor.
  const auto for_each_predecessor = [&](JunctionIndex j, auto&& f) {
    for (JunctionIndex p : topology.junctions_into(junction(j).in))
      if (p < count && f(p)) return true;  // p >= count: a turn-junction
    return false;
  };
  const auto has_predecessor = [&](JunctionIndex j) { return for_each_predecessor(j, [](JunctionIndex) { return true; }); };

  AmbiguityResult result;
  result.junctions = count;
  result.corners_needed.assign(count, 0);
  result.unique_after.assign(static_cast<std::size_t>(options.max_corners), 0);
  std::vector<std::size_t> partners(count);
  for (int k = 1; k <= options.max_corners; ++k) {
    if (k > 1) {
      // R_k(a, b): R_{k-1}(a, b) and some predecessor pair was related after k-1 corners
      // (a junction without predecessors keeps its status). R_k is a subset of R_{k-1}.
      const std::vector<PairKey> previous = std::move(related);
      const auto was_related = [&](JunctionIndex p, JunctionIndex q) {
        if (p == q) return true;
        if (crowded[p] && crowded[q]) return signatures_match(junction(p), junction(q), options);  // upper bound
        return std::binary_search(previous.begin(), previous.end(), pair_key(p, q));
      };
      related.clear();
      for (PairKey key : previous) {
        const JunctionIndex a = first_of(key), b = second_of(key);
        const bool keep = !has_predecessor(a) || !has_predecessor(b) ||
                          for_each_predecessor(a, [&](JunctionIndex p) {
                            return for_each_predecessor(b, [&](JunctionIndex q) { return was_related(p, q); });
                          });
        if (keep) related.push_back(key);
      }
    }
    std::fill(partners.begin(), partners.end(), 0);
    for (PairKey key : related) {
      ++partners[first_of(key)];
      ++partners[second_of(key)];
    }
    std::size_t unique = 0;
    for (JunctionIndex j = 0; j < count; ++j) {
      if (crowded[j] || partners[j] > 0) continue;
      ++unique;
      if (result.corners_needed[j] == 0) result.corners_needed[j] = k;
    }
    result.unique_after[static_cast<std::size_t>(k - 1)] = unique;
  }

  result.confusable_with = partners;
  for (JunctionIndex j = 0; j < count; ++j) {
    if (!crowded[j]) continue;
    ++result.crowded;
    std::size_t crowded_neighbours = 0;  // their pairs with j are not stored: count them all
    cells.for_each_neighbour_cell(j, [&](const auto& range) { crowded_neighbours += range.flagged; });
    result.confusable_with[j] += crowded_neighbours - 1;
  }

  // Groups: the not-unique junctions of one signature cell (cells hold junctions sorted by index).
  cells.for_each_cell([&](const auto& range) {
    AmbiguityGroup group;
    for (std::size_t i = range.begin; i < range.end; ++i) {
      const JunctionIndex j = cells.member(i);
      if (result.corners_needed[j] != 0) continue;
      const model::Junction& jn = junction(j);
      if (group.members.empty()) {
        group.min_angle_deg = group.max_angle_deg = jn.angle_deg;
        group.min_length = group.max_length = jn.out_length;
      } else {
        group.min_angle_deg = std::min(group.min_angle_deg, jn.angle_deg);
        group.max_angle_deg = std::max(group.max_angle_deg, jn.angle_deg);
        group.min_length = std::min(group.min_length, jn.out_length);
        group.max_length = std::max(group.max_length, jn.out_length);
      }
      group.members.push_back(j);
    }
    if (!group.members.empty()) result.groups.push_back(std::move(group));
  });
  std::sort(result.groups.begin(), result.groups.end(),
            [](const AmbiguityGroup& a, const AmbiguityGroup& b) { return a.members.front() < b.members.front(); });
  return result;
}

}  // namespace routegraph::validation
