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

// PLY: the vertex element of ascii or binary_little_endian files.

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool ply_type(std::string_view name, PlyType& type) {
  static constexpr std::pair<std::string_view, PlyType> kNames[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [n, t] : kNames) {
    if (n == name) {
      type = t;
      return true;
    }
  }
  return false;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

double ply_load(const unsigned char* p, PlyType t) {
  auto get = [p]<typename T>(T value) {
    std::memcpy(&value, p, sizeof(T));
    return static_cast<double>(value);
  };
  switch (t) {
    case PlyType::kInt8:
      return get(std::int8_t{});
    case PlyType::kUint8:
      return get(std::uint8_t{});
    case PlyType::kInt16:
      return get(std::int16_t{});
    case PlyType::kUint16:
      return get(std::uint16_t{});
    case PlyType::kInt32:
      return get(std::int32_t{});
    case PlyType::kUint32:
      return get(std::uint32_t{});
    case PlyType::kFloat32:
      return get(float{});
    case PlyType::kFloat64:
      return get(double{});
  }
  return 0.0;
}

struct PlyProperty {
  std::string name;
  PlyType type{PlyType::kFloat32};
  bool list{false};
  PlyType count_type{PlyType::kUint8};
};

struct PlyElement {
  std::string name;
  long long count{0};
  std::vector<PlyProperty> properties;
};

PointCloud read_ply_text(const std::string& where, std::string_view text) {
  auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  std::size_t pos = 0;
  std::string_view line;
  if (!next_line(text, pos, line) || line != "ply") fail("not a PLY file (first line is not 'ply')");
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  int line_number = 1;
  while (next_line(text, pos, line)) {
    ++line_number;
    const auto tokens = split(line);
    if (tokens.empty()) continue;
    const std::string at = "header line " + std::to_string(line_number);
    if (tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") {
      ended = true;
      break;
    }
    if (tokens[0] == "format") {
      if (tokens.size() != 3) fail(at + ": expected 'format <type> 1.0'");
      format = std::string(tokens[1]);
    } else if (tokens[0] == "element") {
      long long count = 0;
      if (tokens.size() != 3 || !parse_number(tokens[2], count) || count < 0)
        fail(at + ": expected 'element <name> <count>'");
      elements.push_back({std::string(tokens[1]), count, {}});
    } else if (tokens[0] == "property") {
      if (elements.empty()) fail(at + ": property before any element");
      PlyProperty p;
      if (tokens.size() == 5 && tokens[1] == "list") {
        p.list = true;
        if (!ply_type(tokens[2], p.count_type) || !ply_type(tokens[3], p.type)) fail(at + ": unknown list type");
        p.name = std::string(tokens[4]);
      } else if (tokens.size() == 3) {
        if (!ply_type(tokens[1], p.type)) fail(at + ": unknown property type '" + std::string(tokens[1]) + "'");
        p.name = std::string(tokens[2]);
      } else {
        fail(at + ": malformed property");
      }
      elements.back().properties.push_back(p);
    } else {
      fail(at + ": unknown header keyword '" + std::string(tokens[0]) + "'");
    }
  }
  if (!ended) fail("no end_header (truncated header)");
  if (format == "binary_big_endian")
    fail("format binary_big_endian is not supported (use ascii or binary_little_endian)");
  if (format != "ascii" && format != "binary_little_endian") fail("unknown format '" + format + "'");
  const bool ascii = format == "ascii";

  auto vertex_it =
      std::find_if(elements.begin(), elements.end(), [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex_it == elements.end()) fail("no 'vertex' element");
  int xyz[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < vertex_it->properties.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (vertex_it->properties[i].name == std::string_view("xyz").substr(k, 1)) {
        if (vertex_it->properties[i].list) fail(std::string("vertex property '") + "xyz"[k] + "' is a list");
        xyz[k] = static_cast<int>(i);
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (xyz[k] < 0) fail(std::string("vertex element has no property '") + "xyz"[k] + "'");
  }
  if (vertex_it->count == 0) fail("the cloud has no vertices");

  PointCloud cloud;
  cloud.points.resize(static_cast<std::size_t>(vertex_it->count));
  cloud.width = static_cast<int>(vertex_it->count);
  cloud.height = 1;
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  std::vector<std::string_view> tokens;
  for (auto e = elements.begin(); e != std::next(vertex_it); ++e) {
    const bool is_vertex = e == vertex_it;
    for (long long n = 0; n < e->count; ++n) {
      const std::string at = "element '" + e->name + "' " + std::to_string(n);
      if (ascii) {
        do {
          if (!next_line(text, pos, line)) fail("truncated: " + at + " missing");
          tokens = split(line);
        } while (tokens.empty());
        if (!is_vertex) continue;  // a whole line per instance, lists included
        if (tokens.size() != e->properties.size()) {
          fail(at + ": " + std::to_string(tokens.size()) + " values, expected " + std::to_string(e->properties.size()));
        }
        for (int k = 0; k < 3; ++k) {
          double v = 0.0;
          if (!parse_number(tokens[xyz[k]], v)) fail(at + ": '" + std::string(tokens[xyz[k]]) + "' is not a number");
          cloud.points[n][k] = static_cast<float>(v);
        }
        continue;
      }
      for (std::size_t i = 0; i < e->properties.size(); ++i) {
        const PlyProperty& p = e->properties[i];
        if (p.list) {
          const std::size_t cs = ply_size(p.count_type);
          if (pos + cs > text.size()) fail("truncated: " + at + " missing");
          const double count = ply_load(bytes + pos, p.count_type);
          pos += cs;
          if (!(count >= 0.0)) fail(at + ": negative list length");
          const std::size_t skip = static_cast<std::size_t>(count) * ply_size(p.type);
          if (pos + skip > text.size()) fail("truncated: " + at + " missing");
          pos += skip;
          continue;
        }
        const std::size_t s = ply_size(p.type);
        if (pos + s > text.size()) fail("truncated: " + at + " missing");
        if (is_vertex) {
          for (int k = 0; k < 3; ++k) {
            if (xyz[k] == static_cast<int>(i)) cloud.points[n][k] = static_cast<float>(ply_load(bytes + pos, p.type));
          }
        }
        pos += s;
      }
    }
  }
  return cloud;
}

}  // namespace

PointCloud read_ply(const std::filesystem::path& path) {
  const std::string where = path.string();
  const std::string text = read_file(path);
  if (text.empty()) throw InputError(where + ": empty file");
  return read_ply_text(where, text);
}

}  // namespace veer::io
