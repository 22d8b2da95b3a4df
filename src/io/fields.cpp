#include "fields.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "veer/error.hpp"
#include "veer/io/quaternion.hpp"

namespace veer::io {

std::optional<Eigen::Quaterniond> unit_quaternion_xyzw(const Eigen::Vector4d& xyzw) {
  const double norm = xyzw.norm();
  if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance)) return std::nullopt;
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized();
}

namespace detail {

std::string read_file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": read error");
  return text.str();
}

YAML::Node load_document(const std::string& text, const std::string& where, Syntax syntax) {
  const char* name = syntax == Syntax::kJson ? "JSON" : "YAML";
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(where + ": not valid " + name + " (" + name + " syntax error at line " +
                     std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg +
                     ")");
  } catch (const YAML::Exception& e) {
    throw InputError(where + ": not valid " + name + " (" + e.msg + ")");
  }
}

void Fields::fail(const std::string& field, const std::string& problem) const {
  throw InputError(where_ + ": " + field + ": " + problem);
}

std::string Fields::join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string Fields::item(const std::string& field, std::size_t index) {
  return field + "[" + std::to_string(index) + "]";
}

std::string Fields::text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void Fields::only_keys(const YAML::Node& node, const std::string& field, const std::set<std::string>& allowed) const {
  if (!node.IsMap()) fail(field.empty() ? "top level" : field, "must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (!allowed.contains(key)) fail(join(field, key), "unknown field");
  }
}

YAML::Node Fields::required(const YAML::Node& map, const std::string& key, const std::string& parent) const {
  const YAML::Node n = map[key];
  if (!n || n.IsNull()) fail(join(parent, key), "missing");
  return n;
}

double Fields::number(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(field, "must be a number");
  // A quoted JSON value is a string ("0.1" is not 0.1); YAML scalars are typed by their text.
  if (syntax_ == Syntax::kJson && node.Tag() == "!")
    fail(field, "must be a number, got the string '" + node.Scalar() + "'");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(field, "must be a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(field, "must be finite, got '" + node.Scalar() + "'");
  return v;
}

double Fields::positive(const YAML::Node& node, const std::string& field) const {
  const double v = number(node, field);
  if (!(v > 0.0)) fail(field, "must be positive, got " + text(v));
  return v;
}

double Fields::non_negative(const YAML::Node& node, const std::string& field) const {
  const double v = number(node, field);
  if (v < 0.0) fail(field, "must be >= 0, got " + text(v));
  return v;
}

std::int64_t Fields::integer(const YAML::Node& node, const std::string& field, std::int64_t lo, std::int64_t hi,
                             const std::string& requirement) const {
  if (!node.IsScalar()) fail(field, "must be an integer");
  const std::string& s = node.Scalar();
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) fail(field, "must be an integer, got '" + s + "'");
  if (v < lo || v > hi) fail(field, "must be " + requirement + ", got '" + s + "'");
  return v;
}

bool Fields::boolean(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(field, "must be true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(field, "must be true or false, got '" + node.Scalar() + "'");
  }
}

std::string Fields::string(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(field, "must be a string");
  return node.Scalar();
}

Eigen::VectorXd Fields::vector(const YAML::Node& node, const std::string& field, int size) const {
  if (!node.IsSequence()) fail(field, "must be a list of " + std::to_string(size) + " numbers");
  if (static_cast<int>(node.size()) != size) {
    fail(field, std::to_string(node.size()) + " values, need " + std::to_string(size));
  }
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = number(node[i], item(field, static_cast<std::size_t>(i)));
  return v;
}

Eigen::Quaterniond Fields::rotation(const YAML::Node& node, const std::string& field) const {
  const Eigen::Vector4d v = vector(node, field, 4);
  const auto q = unit_quaternion_xyzw(v);
  if (!q) fail(field, "must be a unit quaternion [x, y, z, w], has norm " + text(v.norm()));
  return *q;
}

Eigen::Isometry3d Fields::pose(const YAML::Node& node, const std::string& field) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (!node) return X;
  only_keys(node, field, {"position", "rotation"});
  if (node["position"]) X.translation() = vector3(node["position"], field + ".position");
  if (node["rotation"]) X.linear() = rotation(node["rotation"], field + ".rotation").toRotationMatrix();
  return X;
}

}  // namespace detail
}  // namespace veer::io
