#include "veer/io/point_cloud_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cloud_text.hpp"
#include "veer/error.hpp"
#include "veer/io/lzf.hpp"

namespace veer::io {
namespace {

using detail::next_line;
using detail::parse_number;
using detail::read_file;
using detail::split;
using perception::PointCloud;

// PCD: header, then ascii, binary or binary_compressed (LZF) data.

struct PcdField {
  std::string name;
  int size{0};
  char type{'?'};
  int count{1};
  std::size_t offset{0};  // bytes from the start of a point record
};

struct PcdHeader {
  std::vector<PcdField> fields;
  long long width{-1};
  long long height{-1};
  long long points{-1};
  std::string data;
  std::size_t data_start{0};
  std::size_t point_size{0};
  int xyz[3]{-1, -1, -1};
};

PcdHeader parse_pcd_header(const std::string& where, std::string_view text) {
  PcdHeader h;
  auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  std::vector<int> sizes;
  std::vector<int> counts;
  std::vector<std::string_view> types;
  std::size_t pos = 0;
  std::string_view line;
  int line_number = 0;
  while (next_line(text, pos, line)) {
    ++line_number;
    const auto tokens = split(line);
    if (tokens.empty() || tokens[0].front() == '#') continue;
    const std::string_view key = tokens[0];
    const std::string at = "header line " + std::to_string(line_number) + " (" + std::string(key) + ")";
    auto integer = [&](std::size_t i) {
      long long v = 0;
      if (i >= tokens.size() || !parse_number(tokens[i], v) || v < 0) fail(at + ": expected a non-negative integer");
      return v;
    };
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      for (std::size_t i = 1; i < tokens.size(); ++i) h.fields.push_back({std::string(tokens[i])});
    } else if (key == "SIZE") {
      for (std::size_t i = 1; i < tokens.size(); ++i) sizes.push_back(static_cast<int>(integer(i)));
    } else if (key == "TYPE") {
      types.assign(tokens.begin() + 1, tokens.end());
    } else if (key == "COUNT") {
      for (std::size_t i = 1; i < tokens.size(); ++i) counts.push_back(static_cast<int>(integer(i)));
    } else if (key == "WIDTH") {
      h.width = integer(1);
    } else if (key == "HEIGHT") {
      h.height = integer(1);
    } else if (key == "POINTS") {
      h.points = integer(1);
    } else if (key == "VIEWPOINT") {
      double v = 0.0;
      if (tokens.size() != 8) fail(at + ": expected 7 numbers (tx ty tz qw qx qy qz)");
      for (std::size_t i = 1; i < 8; ++i) {
        if (!parse_number(tokens[i], v) || !std::isfinite(v))
          fail(at + ": '" + std::string(tokens[i]) + "' is not a finite number");
      }
    } else if (key == "DATA") {
      if (tokens.size() != 2) fail(at + ": expected ascii, binary or binary_compressed");
      h.data = std::string(tokens[1]);
      h.data_start = pos;
      break;
    } else {
      fail(at + ": unknown header field");
    }
  }
  if (h.data.empty()) fail("no DATA line in the header (not a PCD file, or truncated)");
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed") {
    fail("DATA '" + h.data + "' is not ascii, binary or binary_compressed");
  }
  if (h.fields.empty()) fail("no FIELDS in the header");
  if (sizes.size() != h.fields.size())
    fail("SIZE has " + std::to_string(sizes.size()) + " entries for " + std::to_string(h.fields.size()) + " FIELDS");
  if (types.size() != h.fields.size())
    fail("TYPE has " + std::to_string(types.size()) + " entries for " + std::to_string(h.fields.size()) + " FIELDS");
  if (counts.empty()) counts.assign(h.fields.size(), 1);
  if (counts.size() != h.fields.size())
    fail("COUNT has " + std::to_string(counts.size()) + " entries for " + std::to_string(h.fields.size()) + " FIELDS");
  if (h.width < 0) fail("no WIDTH in the header");
  if (h.height < 0) h.height = 1;
  if (h.points < 0) h.points = h.width * h.height;
  if (h.points != h.width * h.height) {
    fail("POINTS " + std::to_string(h.points) + " differs from WIDTH x HEIGHT = " + std::to_string(h.width * h.height));
  }
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    PcdField& f = h.fields[i];
    f.size = sizes[i];
    f.count = counts[i];
    if (types[i].size() != 1 || std::string_view("FIU").find(types[i][0]) == std::string_view::npos) {
      fail("field '" + f.name + "': TYPE '" + std::string(types[i]) + "' is not F, I or U");
    }
    f.type = types[i][0];
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)
      fail("field '" + f.name + "': SIZE " + std::to_string(f.size) + " is not 1, 2, 4 or 8");
    if (f.count < 1) fail("field '" + f.name + "': COUNT must be at least 1");
    f.offset = h.point_size;
    h.point_size += static_cast<std::size_t>(f.size) * f.count;
    for (int k = 0; k < 3; ++k) {
      if (f.name == std::string_view("xyz").substr(k, 1)) h.xyz[k] = static_cast<int>(i);
    }
  }
  for (int k = 0; k < 3; ++k) {
    const char axis = "xyz"[k];
    if (h.xyz[k] < 0) fail(std::string("no field '") + axis + "'");
    const PcdField& f = h.fields[h.xyz[k]];
    if (f.type != 'F' || (f.size != 4 && f.size != 8) || f.count != 1) {
      fail(std::string("field '") + axis + "' must be TYPE F, SIZE 4 or 8, COUNT 1");
    }
  }
  if (h.points == 0) fail("the cloud has no points");
  return h;
}

float load_float(const unsigned char* p, int size) {
  if (size == 4) {
    float v = 0.0F;
    std::memcpy(&v, p, 4);
    return v;
  }
  double v = 0.0;
  std::memcpy(&v, p, 8);
  return static_cast<float>(v);
}

void read_pcd_ascii(const std::string& where, const PcdHeader& h, std::string_view text, PointCloud& cloud) {
  // Index of x, y, z among the values of one line.
  int value_index[3] = {0, 0, 0};
  int values_per_line = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (h.xyz[k] == static_cast<int>(i)) value_index[k] = values_per_line;
    }
    values_per_line += h.fields[i].count;
  }
  std::size_t pos = h.data_start;
  std::string_view line;
  std::size_t n = 0;
  std::vector<std::string_view> tokens;
  while (n < cloud.points.size() && next_line(text, pos, line)) {
    tokens = split(line);
    if (tokens.empty()) continue;
    if (static_cast<int>(tokens.size()) != values_per_line) {
      throw InputError(where + ": point " + std::to_string(n) + " has " + std::to_string(tokens.size()) +
                       " values, expected " + std::to_string(values_per_line));
    }
    for (int k = 0; k < 3; ++k) {
      float v = 0.0F;
      if (!parse_number(tokens[value_index[k]], v)) {
        throw InputError(where + ": point " + std::to_string(n) + ": '" + std::string(tokens[value_index[k]]) +
                         "' is not a number");
      }
      cloud.points[n][k] = v;
    }
    ++n;
  }
  if (n < cloud.points.size()) {
    throw InputError(where + ": truncated: " + std::to_string(n) + " of " + std::to_string(cloud.points.size()) +
                     " points present");
  }
}

void read_pcd_binary(const std::string& where, const PcdHeader& h, std::string_view text, PointCloud& cloud) {
  const std::size_t need = cloud.points.size() * h.point_size;
  const std::size_t have = text.size() - h.data_start;
  if (have < need) {
    throw InputError(where + ": truncated: " + std::to_string(have) + " bytes of binary data, need " +
                     std::to_string(need));
  }
  const auto* data = reinterpret_cast<const unsigned char*>(text.data() + h.data_start);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const PcdField& f = h.fields[h.xyz[k]];
      cloud.points[i][k] = load_float(data + i * h.point_size + f.offset, f.size);
    }
  }
}

void read_pcd_compressed(const std::string& where, const PcdHeader& h, std::string_view text, PointCloud& cloud) {
  const std::size_t have = text.size() - h.data_start;
  if (have < 8) throw InputError(where + ": truncated: no compressed block header");
  const auto* data = reinterpret_cast<const unsigned char*>(text.data() + h.data_start);
  std::uint32_t compressed_size = 0;
  std::uint32_t uncompressed_size = 0;
  std::memcpy(&compressed_size, data, 4);
  std::memcpy(&uncompressed_size, data + 4, 4);
  const std::size_t need = cloud.points.size() * h.point_size;
  if (uncompressed_size != need) {
    throw InputError(where + ": compressed block declares " + std::to_string(uncompressed_size) +
                     " bytes uncompressed, the header implies " + std::to_string(need));
  }
  if (have - 8 < compressed_size) {
    throw InputError(where + ": truncated: compressed block of " + std::to_string(compressed_size) + " bytes, " +
                     std::to_string(have - 8) + " present");
  }
  std::vector<std::uint8_t> raw(need);
  std::size_t produced = 0;
  try {
    produced = lzf_decompress({data + 8, compressed_size}, raw);
  } catch (const InputError& e) {
    throw InputError(where + ": corrupt compressed data: " + e.what());
  }
  if (produced != need) {
    throw InputError(where + ": corrupt compressed data: " + std::to_string(produced) + " bytes decompressed, " +
                     std::to_string(need) + " declared");
  }
  // binary_compressed stores the fields one after the other (all x, then all y, ...).
  const std::size_t n = cloud.points.size();
  for (int k = 0; k < 3; ++k) {
    const PcdField& f = h.fields[h.xyz[k]];
    const unsigned char* base = raw.data() + n * f.offset;
    for (std::size_t i = 0; i < n; ++i) cloud.points[i][k] = load_float(base + i * f.size, f.size);
  }
}

}  // namespace

PointCloud read_pcd(const std::filesystem::path& path) {
  const std::string where = path.string();
  const std::string text = read_file(path);
  if (text.empty()) throw InputError(where + ": empty file");
  const PcdHeader h = parse_pcd_header(where, text);
  PointCloud cloud;
  cloud.points.resize(static_cast<std::size_t>(h.points));
  cloud.width = static_cast<int>(h.width);
  cloud.height = static_cast<int>(h.height);
  if (h.data == "ascii") {
    read_pcd_ascii(where, h, text, cloud);
  } else if (h.data == "binary") {
    read_pcd_binary(where, h, text, cloud);
  } else {
    read_pcd_compressed(where, h, text, cloud);
  }
  return cloud;
}

}  // namespace veer::io
