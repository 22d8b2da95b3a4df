#pragma once

// Typed reads of the fields of veer's input files (scenarios, controller settings, collision overrides, shape
// files, check-path scenes). Private to the io layer: every file format is read through these, so every problem
// is reported the same way: a veer::InputError "FILE: field.path: problem".

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

namespace veer::io::detail {

/// How a document is written. JSON is read as YAML (a JSON text is a YAML document); in JSON a quoted value is
/// a string, never a number.
enum class Syntax { kYaml, kJson };

/// The whole text of a file; throws veer::InputError "PATH: cannot open file (reason)".
std::string read_file_text(const std::filesystem::path& path);

/// Parses `text`; a syntax error throws veer::InputError "WHERE: not valid YAML (YAML syntax error at line L,
/// column C: ...)" (JSON for Syntax::kJson).
YAML::Node load_document(const std::string& text, const std::string& where, Syntax syntax = Syntax::kYaml);

/// Reads fields of one document; every problem is a veer::InputError "<where>: <field>: <problem>", where
/// `where` names the document (a file, or a file and a block) and `field` the dotted path in it.
class Fields {
 public:
  explicit Fields(std::string where, Syntax syntax = Syntax::kYaml) : where_(std::move(where)), syntax_(syntax) {}

  [[nodiscard]] const std::string& where() const { return where_; }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const;

  /// `parent.key`, or `key` at the top level.
  static std::string join(const std::string& parent, const std::string& key);
  /// `field[index]`.
  static std::string item(const std::string& field, std::size_t index);
  /// A number as messages print it.
  static std::string text(double x);

  /// `node` (at `field`, "" for the top level) must be a map whose keys are all in `allowed`.
  void only_keys(const YAML::Node& node, const std::string& field, const std::set<std::string>& allowed) const;

  /// The value of `key` in `map` (at `parent`); missing or null: an error.
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& parent = "") const;

  /// A finite number.
  double number(const YAML::Node& node, const std::string& field) const;
  /// A finite number > 0.
  double positive(const YAML::Node& node, const std::string& field) const;
  /// A finite number >= 0.
  double non_negative(const YAML::Node& node, const std::string& field) const;
  /// An integer in [lo, hi]; outside it the message says the value "must be <requirement>".
  std::int64_t integer(const YAML::Node& node, const std::string& field, std::int64_t lo, std::int64_t hi,
                       const std::string& requirement) const;
  /// true or false.
  bool boolean(const YAML::Node& node, const std::string& field) const;
  /// A scalar, as written.
  std::string string(const YAML::Node& node, const std::string& field) const;
  /// A list of exactly `size` finite numbers.
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& field, int size) const;
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& field) const { return vector(node, field, 3); }

  /// A unit quaternion [x, y, z, w] (norm within kQuaternionNormTolerance of 1, see docs/conventions.md),
  /// normalised.
  Eigen::Quaterniond rotation(const YAML::Node& node, const std::string& field) const;
  /// `{position: [x, y, z], rotation: [qx, qy, qz, qw]}`, both optional; an absent node is the identity.
  Eigen::Isometry3d pose(const YAML::Node& node, const std::string& field) const;

 private:
  std::string where_;
  Syntax syntax_;
};

}  // namespace veer::io::detail
