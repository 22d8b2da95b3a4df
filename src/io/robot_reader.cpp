#include "readers.hpp"
#include "veer/error.hpp"
#include "veer/io/builtin_robot.hpp"
#include "veer/robot/urdf.hpp"

namespace veer::io::detail {

NamedRobot read_robot(const Fields& f, const YAML::Node& node, const std::string& field,
                      const std::filesystem::path& base_dir, double padding) {
  sim::RobotSource source;
  if (node.IsScalar()) {
    source.builtin = node.Scalar();
    if (auto model = builtin_robot(source.builtin, robot::BaxterCollision::kDetailed, padding)) {
      return {source, std::move(*model)};
    }
    f.fail(field, "unknown built-in robot '" + source.builtin + "' (known: " + builtin_robot_names() +
                      ", or {urdf, base, tip})");
  }
  if (!node.IsMap()) f.fail(field, "must be a built-in name (" + builtin_robot_names() + ") or {urdf, base, tip}");
  f.only_keys(node, field, {"urdf", "base", "tip"});
  const std::filesystem::path file = f.string(f.required(node, "urdf", field), field + ".urdf");
  source.urdf = file.is_absolute() ? file : base_dir / file;
  source.base = f.string(f.required(node, "base", field), field + ".base");
  source.tip = f.string(f.required(node, "tip", field), field + ".tip");
  robot::UrdfOptions options;
  options.padding = padding;
  try {
    return {source, robot::load_urdf(source.urdf, source.base, source.tip, options)};
  } catch (const InputError& e) {
    f.fail(field, e.what());
  }
}

}  // namespace veer::io::detail
