// Grid stages: free cells, speckle removal, clearance (exact Euclidean distance transform),
// erosion and marching-squares tracing of the free space.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "internal.hpp"

namespace routegraph::importers::occupancy_detail {
namespace {

// Labels the connected components of cells equal to `value` (4- or 8-connected); returns the
// label per cell (-1 for other cells) and fills sizes and whether a component touches the
// border.
std::vector<int> label_components(const FreeGrid& grid, std::uint8_t value, bool eight_connected,
                                  std::vector<std::size_t>& sizes, std::vector<bool>& touches_border) {
  const int w = grid.width, h = grid.height;
  std::vector<int> label(grid.free.size(), -1);
  std::vector<std::size_t> stack;
  sizes.clear();
  touches_border.clear();
  for (std::size_t start = 0; start < grid.free.size(); ++start) {
    if (grid.free[start] != value || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    touches_border.push_back(false);
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t cell = stack.back();
      stack.pop_back();
      ++sizes[id];
      const int c = static_cast<int>(cell % w), r = static_cast<int>(cell / w);
      if (c == 0 || r == 0 || c == w - 1 || r == h - 1) touches_border[id] = true;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          if ((dr == 0 && dc == 0) || (!eight_connected && dr != 0 && dc != 0)) continue;
          const int nc = c + dc, nr = r + dr;
          if (nc < 0 || nr < 0 || nc >= w || nr >= h) continue;
          const std::size_t next = static_cast<std::size_t>(nr) * w + nc;
          if (grid.free[next] == value && label[next] < 0) {
            label[next] = id;
            stack.push_back(next);
          }
        }
    }
  }
  return label;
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
  std::vector<float> clearance(grid.free.size(), 0.0f);
  const float cell = static_cast<float>(grid.resolution_m);
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c)
      if (grid.is_free(c, r))
        clearance[static_cast<std::size_t>(r) * grid.width + c] =
            (std::sqrt(squared[static_cast<std::size_t>(r + 1) * w + c + 1]) - 0.5f) * cell;
  return clearance;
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
  const std::int64_t crossings = 2 * static_cast<std::int64_t>(grid.height + 2) * (pw + 1) + 2;
  std::vector<std::int64_t> next(crossings, -1);
  std::vector<int> free_cell_of(crossings, -1);  // a free cell beside the crossing's segment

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
        next[from] = to;
        free_cell_of[from] = free_r * grid.width + free_c;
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

  const auto component = [&] {
    std::vector<std::size_t> s;
    std::vector<bool> b;
    return label_components(grid, 1, false, s, b);
  }();

  // Half-cell integer coordinates of a crossing.
  auto point_of = [&](std::int64_t id) -> std::array<std::int64_t, 2> {
    const std::int64_t base = id / 2;
    const std::int64_t c = base % (pw + 1) - 1, r = base / (pw + 1) - 1;
    if (id % 2 == 0) return {2 * (c + 1), 2 * r + 1};  // between cells (c, r) and (c+1, r)
    return {2 * c + 1, 2 * (r + 1)};                    // between cells (c, r) and (c, r+1)
  };

  std::vector<TracedRing> rings;
  std::vector<std::uint8_t> visited(crossings, 0);
  const double half = grid.resolution_m / 2.0;
  std::vector<std::array<std::int64_t, 2>> loop;
  for (std::int64_t start = 0; start < crossings; ++start) {
    if (next[start] < 0 || visited[start]) continue;
    loop.clear();
    for (std::int64_t id = start; !visited[id]; id = next[id]) {
      visited[id] = 1;
      loop.push_back(point_of(id));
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
    ring.component = component[free_cell_of[start]];
    rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace routegraph::importers::occupancy_detail
