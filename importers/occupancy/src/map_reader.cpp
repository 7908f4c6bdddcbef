// ROS map_server maps: the small YAML (flat "key: value" lines, one flow list) and PGM images.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "routegraph/error.hpp"
#include "routegraph/importers/occupancy/occupancy.hpp"
#include "routegraph/text.hpp"

namespace routegraph::importers {
namespace {

struct YamlValue {
  std::string text;
  int line = 0;
};

std::string trim(std::string_view s) { return std::string(text::trim(s)); }

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    return s.substr(1, s.size() - 2);
  return s;
}

// Drops a "# comment" that is not inside quotes.
std::string strip_comment(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

std::map<std::string, YamlValue> parse_flat_yaml(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path, "is a directory, not a map YAML file");
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the map YAML file");
  std::map<std::string, YamlValue> values;
  std::string raw;
  for (int line_number = 1; std::getline(in, raw); ++line_number) {
    const std::string line = trim(strip_comment(raw));
    if (line.empty() || line == "---" || line == "...") continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos || colon == 0)
      throw InputError(path, line_number, "", "expected 'key: value', got '" + line + "'");
    const std::string key = unquote(trim(line.substr(0, colon)));
    const std::string value = unquote(trim(line.substr(colon + 1)));
    if (values.count(key)) throw InputError(path, line_number, key, "key '" + key + "' given twice");
    values[key] = {value, line_number};
  }
  return values;
}

const YamlValue& require_key(const std::map<std::string, YamlValue>& values, const std::string& path,
                             const std::string& key) {
  const auto it = values.find(key);
  if (it == values.end() || it->second.text.empty())
    throw InputError(path, std::nullopt, key, "missing key '" + key + "'");
  return it->second;
}

double parse_number(const YamlValue& value, const std::string& path, const std::string& key) {
  std::string_view token = text::trim(value.text);
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars takes no '+'
  double number = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), number);
  if (token.empty() || error != std::errc() || end != token.data() + token.size() || !std::isfinite(number))
    throw InputError(path, value.line, key, key + " is not a number: '" + value.text + "'");
  return number;
}

std::array<double, 3> parse_origin(const YamlValue& value, const std::string& path) {
  std::string text = value.text;
  if (text.size() < 2 || text.front() != '[' || text.back() != ']')
    throw InputError(path, value.line, "origin", "origin must be a list [x, y, yaw], got '" + text + "'");
  text = text.substr(1, text.size() - 2);
  std::array<double, 3> xyz{};
  std::stringstream items(text);
  std::string item;
  std::size_t count = 0;
  while (std::getline(items, item, ',')) {
    if (count == 3) break;
    xyz[count++] = parse_number({trim(item), value.line}, path, "origin");
  }
  if (count != 3 || std::getline(items, item))
    throw InputError(path, value.line, "origin", "origin must have three numbers [x, y, yaw]");
  return xyz;
}

// --- PGM ------------------------------------------------------------------------------------

// The largest map read (width x height cells; docs/robustness.md): 10,000 x 10,000 cells, a
// 500 m square at 5 cm. The pipeline keeps several values per cell.
constexpr std::size_t kMaxMapCells = 100'000'000;

struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<std::uint16_t> values;  // row-major, top row first (as stored)
};

// Reads the next header integer, skipping whitespace and "#" comments.
std::optional<long> header_integer(const std::string& data, std::size_t& pos) {
  while (pos < data.size()) {
    const char c = data[pos];
    if (c == '#') {
      while (pos < data.size() && data[pos] != '\n') ++pos;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++pos;
    } else {
      break;
    }
  }
  const std::size_t start = pos;
  long value = 0;
  while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos])) && value < 1'000'000'000L)
    value = value * 10 + (data[pos++] - '0');
  if (pos == start) return std::nullopt;
  return value;
}

Pgm read_pgm(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path, "the map image is a directory, not a PGM file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the map image (missing or unreadable)");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2'))
    throw InputError(path, 1, "header", "not a PGM image (expected magic P5 or P2)");
  const bool binary = data[1] == '5';
  std::size_t pos = 2;
  const auto width = header_integer(data, pos), height = header_integer(data, pos), maxval = header_integer(data, pos);
  if (!width || !height || !maxval)
    throw InputError(path, std::nullopt, "header", "PGM header must give width, height and maxval");
  if (*width < 1 || *height < 1 || *width > 100'000 || *height > 100'000)
    throw InputError(path, std::nullopt, "header", "PGM size out of range (1..100000 cells per side)");
  if (*maxval < 1 || *maxval > 65535)
    throw InputError(path, std::nullopt, "header", "PGM maxval must be in 1..65535");
  Pgm pgm{static_cast<int>(*width), static_cast<int>(*height), static_cast<int>(*maxval), {}};
  const std::size_t count = static_cast<std::size_t>(pgm.width) * pgm.height;
  if (count > kMaxMapCells)
    throw InputError(path, std::nullopt, "header",
                     "PGM size " + std::to_string(pgm.width) + " x " + std::to_string(pgm.height) +
                         " is above the limit of " + std::to_string(kMaxMapCells) + " cells");
  // Sizes are checked against the bytes present before anything is allocated: a binary pixel
  // takes 1 or 2 bytes, a plain (P2) one at least 2 (a digit and a separator).
  if (binary) ++pos;  // exactly one whitespace after maxval
  const std::size_t bytes = binary ? (pgm.maxval > 255 ? 2 : 1) : 2;
  const std::size_t available = data.size() > pos ? data.size() - pos : 0;
  if (available + (binary ? 0 : 1) < count * bytes)
    throw InputError(path, std::nullopt, "header",
                     "PGM header says " + std::to_string(pgm.width) + " x " + std::to_string(pgm.height) +
                         " cells (at least " + std::to_string(count * bytes) + " bytes) but the file holds only " +
                         std::to_string(available) + " bytes of pixels");
  pgm.values.resize(count);
  if (binary) {
    const auto* bytes_in = reinterpret_cast<const unsigned char*>(data.data() + pos);
    for (std::size_t i = 0; i < count; ++i)
      pgm.values[i] = bytes == 2 ? static_cast<std::uint16_t>(bytes_in[2 * i] << 8 | bytes_in[2 * i + 1]) : bytes_in[i];
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const auto value = header_integer(data, pos);
      if (!value)
        throw InputError(path, std::nullopt, "pixel data",
                         "PGM header says " + std::to_string(count) + " pixels but the file holds only " +
                             std::to_string(i));
      if (*value > 65535) throw InputError(path, std::nullopt, "pixel data", "pixel value above 65535");
      pgm.values[i] = static_cast<std::uint16_t>(*value);
    }
  }
  for (std::size_t i = 0; i < count; ++i)
    if (pgm.values[i] > pgm.maxval)
      throw InputError(path, std::nullopt, "pixel " + std::to_string(i % pgm.width) + "," + std::to_string(i / pgm.width),
                       "pixel value " + std::to_string(pgm.values[i]) + " above maxval " + std::to_string(pgm.maxval));
  return pgm;
}

}  // namespace

model::Vec2 OccupancyMap::to_map(const model::Vec2& grid_m) const {
  const double c = std::cos(origin_yaw_rad), s = std::sin(origin_yaw_rad);
  return origin + model::Vec2(c * grid_m.x() - s * grid_m.y(), s * grid_m.x() + c * grid_m.y());
}

OccupancyMap read_occupancy_map(const std::filesystem::path& yaml) {
  const std::string yaml_path = yaml.string();  // names the file in errors
  const auto values = parse_flat_yaml(yaml_path);
  OccupancyMap map;
  map.source = yaml_path;

  const std::filesystem::path image(require_key(values, yaml_path, "image").text);
  map.image = (image.is_absolute() ? image : std::filesystem::path(yaml_path).parent_path() / image).string();
  const YamlValue& resolution = require_key(values, yaml_path, "resolution");
  map.resolution_m = parse_number(resolution, yaml_path, "resolution");
  if (!(map.resolution_m > 0.0))
    throw InputError(yaml_path, resolution.line, "resolution", "resolution must be > 0, got " + resolution.text);
  const auto origin = parse_origin(require_key(values, yaml_path, "origin"), yaml_path);
  map.origin = {origin[0], origin[1]};
  map.origin_yaw_rad = origin[2];

  const YamlValue& negate_value = require_key(values, yaml_path, "negate");
  const double negate = parse_number(negate_value, yaml_path, "negate");
  if (negate != 0.0 && negate != 1.0)
    throw InputError(yaml_path, negate_value.line, "negate", "negate must be 0 or 1");
  auto threshold = [&](const char* key) {
    const YamlValue& value = require_key(values, yaml_path, key);
    const double t = parse_number(value, yaml_path, key);
    if (t < 0.0 || t > 1.0) throw InputError(yaml_path, value.line, key, std::string(key) + " must be in [0, 1]");
    return t;
  };
  const double occupied_thresh = threshold("occupied_thresh"), free_thresh = threshold("free_thresh");
  std::string mode = "trinary";
  if (const auto it = values.find("mode"); it != values.end()) {
    mode = it->second.text;
    if (mode != "trinary" && mode != "scale" && mode != "raw")
      throw InputError(yaml_path, it->second.line, "mode", "mode must be trinary, scale or raw");
  }

  const Pgm pgm = read_pgm(map.image);
  map.width = pgm.width;
  map.height = pgm.height;
  map.cells.resize(pgm.values.size());
  bool any_free = false;
  for (int row = 0; row < pgm.height; ++row)
    for (int column = 0; column < pgm.width; ++column) {
      const double value = pgm.values[static_cast<std::size_t>(pgm.height - 1 - row) * pgm.width + column];
      Cell cell;
      if (mode == "raw") {  // value is the occupancy in percent; anything else is unknown
        cell = value > 100 ? Cell::unknown
                           : (value / 100.0 > occupied_thresh ? Cell::occupied
                                                              : (value / 100.0 < free_thresh ? Cell::free : Cell::unknown));
      } else {
        const double p = negate != 0.0 ? value / pgm.maxval : (pgm.maxval - value) / pgm.maxval;
        cell = p > occupied_thresh ? Cell::occupied : (p < free_thresh ? Cell::free : Cell::unknown);
      }
      any_free = any_free || cell == Cell::free;
      map.cells[static_cast<std::size_t>(row) * pgm.width + column] = cell;
    }
  if (!any_free) throw InputError(yaml_path, "the map has no free cell (all occupied or unknown)");
  return map;
}

}  // namespace routegraph::importers
