#pragma once

// Typed reads of YAML fields for veer's settings files (robot collision overrides, controller settings,
// scenarios). Private to the libraries: included by .cpp files that already use yaml-cpp, never installed.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>

#include "veer/error.hpp"

namespace veer::detail {

/// Reads fields of one YAML document; every problem is a veer::InputError "<where>: <field>: <problem>",
/// where `where` names the document (a file, or a file and a block) and `field` the dotted path in it.
class YamlFields {
 public:
  explicit YamlFields(std::string where) : where_(std::move(where)) {}

  [[nodiscard]] const std::string& where() const { return where_; }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(where_ + ": " + field + ": " + problem);
  }

  /// `parent.key`, or `key` at the top level.
  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

  static std::string text(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  /// `node` (at `field`, "" for the top level) must be a map whose keys are all in `allowed`.
  void only_keys(const YAML::Node& node, const std::string& field, const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(field.empty() ? "top level" : field, "must be a map");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (!allowed.contains(key)) fail(join(field, key), "unknown field");
    }
  }

  /// The value of `key` in `map` (at `parent`); missing or null: an error.
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& parent = "") const {
    const YAML::Node n = map[key];
    if (!n || n.IsNull()) fail(join(parent, key), "missing");
    return n;
  }

  /// A finite number.
  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be a number");
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "must be a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(field, "must be finite, got '" + node.Scalar() + "'");
    return v;
  }

  /// A finite number > 0.
  double positive(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (!(v > 0.0)) fail(field, "must be positive, got " + text(v));
    return v;
  }

  /// A finite number >= 0.
  double non_negative(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (v < 0.0) fail(field, "must be >= 0, got " + text(v));
    return v;
  }

  /// A signed 64-bit integer.
  std::int64_t integer(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be an integer");
    try {
      return node.as<std::int64_t>();
    } catch (const YAML::Exception&) {
      fail(field, "must be an integer, got '" + node.Scalar() + "'");
    }
  }

  /// true or false.
  bool boolean(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, "must be true or false, got '" + node.Scalar() + "'");
    }
  }

  /// A scalar, as written.
  std::string string(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be a string");
    return node.Scalar();
  }

  /// A list of exactly `size` finite numbers.
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& field, int size) const {
    if (!node.IsSequence()) fail(field, "must be a list of " + std::to_string(size) + " numbers");
    if (static_cast<int>(node.size()) != size) {
      fail(field, std::to_string(node.size()) + " values, need " + std::to_string(size));
    }
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v[i] = number(node[i], field + "[" + std::to_string(i) + "]");
    return v;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& field) const { return vector(node, field, 3); }

 private:
  std::string where_;
};

}  // namespace veer::detail
