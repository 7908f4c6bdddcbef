// Grid stages: free cells, speckle removal, clearance (exact Euclidean distance transform),
// erosion and marching-squares tracing of the free space.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "internal.hpp"
#include "routegraph/error.hpp"
#include "routegraph/model/disjoint_sets.hpp"

namespace routegraph::importers::occupancy_detail {
namespace {

// Labels the connected components of cells equal to `value` (4- or 8-connected); returns the
// label per cell (-1 for other cells) and fills sizes and whether a component touches the
// border.
std::vector<int> label_components(const FreeGrid& grid, std::uint8_t value, bool eight_connected,
                                  std::vector<std::size_t>& sizes, std::vector<bool>& touches_border) {
  const int w = grid.width, h = grid.height;
  std::vector<int> label(grid.free.size(), -1);
  sizes.clear();
  touches_border.clear();
  const auto open = [&](int c, int r) {
    const std::size_t cell = static_cast<std::size_t>(r) * w + c;
    return grid.free[cell] == value && label[cell] < 0;
  };
  // Scanline fill: the stack holds one seed per run of cells still to fill, not one per cell
  // (a per-cell stack took up to 4 bytes per cell of the largest component).
  std::vector<std::array<int, 2>> seeds;  // column, row
  for (std::size_t start = 0; start < grid.free.size(); ++start) {
    if (grid.free[start] != value || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    touches_border.push_back(false);
    seeds.push_back({static_cast<int>(start % w), static_cast<int>(start / w)});
    while (!seeds.empty()) {
      const auto [seed_c, r] = seeds.back();
      seeds.pop_back();
      if (!open(seed_c, r)) continue;
      int left = seed_c, right = seed_c;
      while (left > 0 && open(left - 1, r)) --left;
      while (right < w - 1 && open(right + 1, r)) ++right;
      const std::size_t row = static_cast<std::size_t>(r) * w;
      for (int c = left; c <= right; ++c) label[row + c] = id;
      sizes[id] += static_cast<std::size_t>(right - left + 1);
      if (r == 0 || r == h - 1 || left == 0 || right == w - 1) touches_border[id] = true;
      // Seeds in the rows below and above: one per run of open cells beside this run (one
      // column further on each side when diagonal neighbours count).
      const int from = eight_connected ? std::max(0, left - 1) : left;
      const int to = eight_connected ? std::min(w - 1, right + 1) : right;
      for (const int nr : {r - 1, r + 1}) {
        if (nr < 0 || nr >= h) continue;
        for (int c = from; c <= to; ++c)
          if (open(c, nr) && (c == from || !open(c - 1, nr))) seeds.push_back({c, nr});
      }
    }
  }
  return label;
}

// The 4-connected free component of each of `cells` (free cells), numbered like
// label_components(grid, 1, false, ...) numbers them (by their first cell in index order), from
// the runs of free cells in each row and union-find over runs that touch: memory per run, not
// per cell.
std::vector<int> free_components_of(const FreeGrid& grid, const std::vector<std::int64_t>& cells) {
  struct Run { int first, last; };  // columns, inclusive
  std::vector<Run> runs;
  std::vector<std::size_t> row_start(static_cast<std::size_t>(grid.height) + 1, 0);
  for (int r = 0; r < grid.height; ++r) {
    row_start[r] = runs.size();
    for (int c = 0; c < grid.width;) {
      if (!grid.is_free(c, r)) { ++c; continue; }
      const int first = c;
      while (c < grid.width && grid.is_free(c, r)) ++c;
      runs.push_back({first, c - 1});
    }
  }
  row_start[grid.height] = runs.size();
  model::DisjointSets sets(runs.size());
  for (int r = 1; r < grid.height; ++r) {  // runs of rows r - 1 and r that share a column
    std::size_t a = row_start[r - 1], b = row_start[r];
    while (a < row_start[r] && b < row_start[r + 1]) {
      if (runs[a].last >= runs[b].first && runs[b].last >= runs[a].first) sets.unite_lowest(a, b);
      if (runs[a].last < runs[b].last) ++a;
      else ++b;
    }
  }
  std::vector<int> id_of_root(runs.size(), -1);
  int next_id = 0;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (sets.find(i) == i) id_of_root[i] = next_id++;  // a component's lowest run comes first
  std::vector<int> result;
  result.reserve(cells.size());
  for (const std::int64_t cell : cells) {
    const int r = static_cast<int>(cell / grid.width), c = static_cast<int>(cell % grid.width);
    const auto begin = runs.begin() + static_cast<std::ptrdiff_t>(row_start[r]);
    const auto end = runs.begin() + static_cast<std::ptrdiff_t>(row_start[r + 1]);
    const auto run = std::partition_point(begin, end, [&](const Run& x) { return x.last < c; });
    if (run == end || run->first > c) throw ContractError("free_components_of: cell is not free");
    result.push_back(id_of_root[sets.find(static_cast<std::size_t>(run - runs.begin()))]);
  }
  return result;
}

// Felzenszwalb-Huttenlocher 1-D squared distance transform of f (n samples) into d.
void distance_1d(const std::vector<float>& f, int n, std::vector<float>& d, std::vector<int>& v,
                 std::vector<float>& z) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == inf) continue;
    if (f[v[k]] == inf) {  // nothing finite yet
      v[k] = q;
      continue;
    }
    float s;
    while (true) {
      s = ((f[q] + float(q) * q) - (f[v[k]] + float(v[k]) * v[k])) / (2.0f * (q - v[k]));
      if (s <= z[k] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    if (s <= z[k]) {  // k == 0: q dominates everything
      v[0] = q;
      z[1] = inf;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const float dq = float(q - v[k]);
    d[q] = f[v[k]] == inf ? inf : dq * dq + f[v[k]];
  }
}

}  // namespace

bool FreeGrid::is_free_at(const model::Vec2& grid_m) const {
  const double c = std::floor(grid_m.x() / resolution_m), r = std::floor(grid_m.y() / resolution_m);
  if (!(c >= 0 && r >= 0 && c < width && r < height)) return false;
  return is_free(static_cast<int>(c), static_cast<int>(r));
}

double clearance_at(const FreeGrid& grid, const std::vector<float>& clearance, const model::Vec2& grid_m) {
  if (!grid.is_free_at(grid_m)) return 0.0;
  const int c = static_cast<int>(std::floor(grid_m.x() / grid.resolution_m));
  const int r = static_cast<int>(std::floor(grid_m.y() / grid.resolution_m));
  return clearance[static_cast<std::size_t>(r) * grid.width + c];
}

FreeGrid free_grid(const OccupancyMap& map) {
  FreeGrid grid{map.width, map.height, map.resolution_m, std::vector<std::uint8_t>(map.cells.size())};
  for (std::size_t i = 0; i < map.cells.size(); ++i) grid.free[i] = map.cells[i] == Cell::free ? 1 : 0;
  return grid;
}

std::pair<std::size_t, std::size_t> remove_speckle(FreeGrid& grid, std::size_t min_free_cells,
                                                   std::size_t min_obstacle_cells) {
  std::vector<std::size_t> sizes;
  std::vector<bool> border;
  std::size_t filled = 0, dropped = 0;
  if (min_obstacle_cells > 0) {
    const auto label = label_components(grid, 0, /*eight_connected=*/true, sizes, border);
    for (std::size_t i = 0; i < label.size(); ++i)
      if (label[i] >= 0 && !border[label[i]] && sizes[label[i]] < min_obstacle_cells) grid.free[i] = 1;
    for (std::size_t id = 0; id < sizes.size(); ++id) filled += (!border[id] && sizes[id] < min_obstacle_cells);
  }
  if (min_free_cells > 0) {
    const auto label = label_components(grid, 1, /*eight_connected=*/false, sizes, border);
    for (std::size_t i = 0; i < label.size(); ++i)
      if (label[i] >= 0 && sizes[label[i]] < min_free_cells) grid.free[i] = 0;
    for (std::size_t size : sizes) dropped += size < min_free_cells;
  }
  return {filled, dropped};
}

std::vector<float> clearance_field(const FreeGrid& grid) {
  // Padded by one wall cell on every side: outside the map is wall.
  const int w = grid.width + 2, h = grid.height + 2;
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::vector<float> squared(static_cast<std::size_t>(w) * h, 0.0f);
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c)
      if (grid.is_free(c, r)) squared[static_cast<std::size_t>(r + 1) * w + c + 1] = inf;
  const int n = std::max(w, h);
  std::vector<float> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int c = 0; c < w; ++c) {  // columns
    for (int r = 0; r < h; ++r) f[r] = squared[static_cast<std::size_t>(r) * w + c];
    distance_1d(f, h, d, v, z);
    for (int r = 0; r < h; ++r) squared[static_cast<std::size_t>(r) * w + c] = d[r];
  }
  for (int r = 0; r < h; ++r) {  // rows
    for (int c = 0; c < w; ++c) f[c] = squared[static_cast<std::size_t>(r) * w + c];
    distance_1d(f, w, d, v, z);
    for (int c = 0; c < w; ++c) squared[static_cast<std::size_t>(r) * w + c] = d[c];
  }
  // Written over the padded field, front to back (cell (c, r) moves from index (r + 1) * w + c + 1
  // down to r * width + c, never onto a value still to be read): no second array of the map's size.
  const float cell = static_cast<float>(grid.resolution_m);
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c)
      squared[static_cast<std::size_t>(r) * grid.width + c] =
          grid.is_free(c, r) ? (std::sqrt(squared[static_cast<std::size_t>(r + 1) * w + c + 1]) - 0.5f) * cell : 0.0f;
  squared.resize(grid.free.size());
  return squared;
}

std::size_t erode(FreeGrid& grid, const std::vector<float>& clearance, double radius_m) {
  std::size_t eroded = 0;
  if (radius_m <= 0.0) return 0;
  for (std::size_t i = 0; i < grid.free.size(); ++i)
    if (grid.free[i] && clearance[i] < radius_m) {
      grid.free[i] = 0;
      ++eroded;
    }
  return eroded;
}

std::vector<TracedRing> trace_rings(const FreeGrid& grid) {
  // Lattice of cell centres padded by one wall cell: block (c, r) has corners at cells
  // (c, r), (c+1, r), (c+1, r+1), (c, r+1) for c in [-1, width-1], r in [-1, height-1].
  // Crossing points are midpoints of lattice edges, in half-cell units (integers).
  const int pw = grid.width + 1;  // lattice edges per row (horizontal: between c and c+1)
  auto horizontal = [&](int c, int r) { return 2 * (static_cast<std::int64_t>(r + 1) * (pw + 1) + (c + 1)); };
  auto vertical = [&](int c, int r) { return horizontal(c, r) + 1; };
  // Only crossings on the boundary of free space have a successor: kept as a sorted list of
  // links (a few per boundary cell), not as arrays over every lattice edge (which took about 26
  // bytes per map cell and were the import's peak memory).
  struct Link {
    std::int64_t from, to;
    std::int64_t free_cell;  // a free cell beside the crossing's segment
  };
  std::vector<Link> links;

  for (int r = -1; r < grid.height; ++r)
    for (int c = -1; c < grid.width; ++c) {
      const bool bl = grid.is_free(c, r), br = grid.is_free(c + 1, r), tr = grid.is_free(c + 1, r + 1),
                 tl = grid.is_free(c, r + 1);
      const int count = bl + br + tr + tl;
      if (count == 0 || count == 4) continue;
      // Edge crossings of this block: bottom, right, top, left.
      const std::int64_t bottom = horizontal(c, r), right = vertical(c + 1, r), top = horizontal(c, r + 1),
                         left = vertical(c, r);
      // The cases below list each segment clockwise around free space; link() reverses it so
      // that free space is on the left (outer boundaries counter-clockwise).
      auto link = [&](std::int64_t to, std::int64_t from, int free_c, int free_r) {
        links.push_back({from, to, static_cast<std::int64_t>(free_r) * grid.width + free_c});
      };
      if (count == 2 && bl == tr) {  // saddle: cut off each free corner separately
        if (bl) {
          link(left, bottom, c, r);
          link(right, top, c + 1, r + 1);
        } else {
          link(bottom, right, c + 1, r);
          link(top, left, c, r + 1);
        }
        continue;
      }
      if (count == 1) {
        if (bl) link(left, bottom, c, r);
        if (br) link(bottom, right, c + 1, r);
        if (tr) link(right, top, c + 1, r + 1);
        if (tl) link(top, left, c, r + 1);
      } else if (count == 3) {
        if (!bl) link(bottom, left, c + 1, r);
        if (!br) link(right, bottom, c + 1, r + 1);
        if (!tr) link(top, right, c, r + 1);
        if (!tl) link(left, top, c, r);
      } else if (bl && br) {
        link(left, right, c, r);
      } else if (tr && tl) {
        link(right, left, c, r + 1);
      } else if (bl && tl) {
        link(top, bottom, c, r);
      } else {  // br && tr
        link(bottom, top, c + 1, r);
      }
    }

  // Every crossing has one successor (it is the "from" of exactly one block's segment).
  std::sort(links.begin(), links.end(), [](const Link& a, const Link& b) { return a.from < b.from; });
  const auto successor = [&](std::int64_t id) {
    const auto it = std::lower_bound(links.begin(), links.end(), id,
                                     [](const Link& l, std::int64_t v) { return l.from < v; });
    return it != links.end() && it->from == id ? static_cast<std::size_t>(it - links.begin()) : links.size();
  };

  // Half-cell integer coordinates of a crossing.
  auto point_of = [&](std::int64_t id) -> std::array<std::int64_t, 2> {
    const std::int64_t base = id / 2;
    const std::int64_t c = base % (pw + 1) - 1, r = base / (pw + 1) - 1;
    if (id % 2 == 0) return {2 * (c + 1), 2 * r + 1};  // between cells (c, r) and (c+1, r)
    return {2 * c + 1, 2 * (r + 1)};                    // between cells (c, r) and (c, r+1)
  };

  std::vector<TracedRing> rings;
  std::vector<std::int64_t> ring_cell;  // per ring: a free cell beside its first crossing
  std::vector<std::uint8_t> visited(links.size(), 0);
  const double half = grid.resolution_m / 2.0;
  std::vector<std::array<std::int64_t, 2>> loop;
  for (std::size_t start = 0; start < links.size(); ++start) {
    if (visited[start]) continue;
    loop.clear();
    for (std::size_t i = start; i < links.size() && !visited[i]; i = successor(links[i].to)) {
      visited[i] = 1;
      loop.push_back(point_of(links[i].from));
    }
    // Drop vertices on straight runs (exact: integer cross product).
    TracedRing ring;
    const std::size_t n = loop.size();
    double twice_area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = loop[(i + n - 1) % n];
      const auto& b = loop[i];
      const auto& d = loop[(i + 1) % n];
      twice_area += static_cast<double>(b[0]) * d[1] - static_cast<double>(d[0]) * b[1];
      if ((b[0] - a[0]) * (d[1] - b[1]) - (b[1] - a[1]) * (d[0] - b[0]) != 0)
        ring.points.emplace_back(b[0] * half, b[1] * half);
    }
    ring.outer = twice_area > 0.0;
    ring_cell.push_back(links[start].free_cell);
    rings.push_back(std::move(ring));
  }
  const std::vector<int> component = free_components_of(grid, ring_cell);
  for (std::size_t i = 0; i < rings.size(); ++i) rings[i].component = component[i];
  return rings;
}

}  // namespace routegraph::importers::occupancy_detail
