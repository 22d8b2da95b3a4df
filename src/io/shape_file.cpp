#include "veer/io/shape_file.hpp"

#include "readers.hpp"

namespace veer::io {

geometry::PlacedShape read_shape_file(const std::filesystem::path& path) {
  const detail::Syntax syntax = path.extension() == ".json" ? detail::Syntax::kJson : detail::Syntax::kYaml;
  const detail::Fields f(path.string(), syntax);
  const YAML::Node root = detail::load_document(detail::read_file_text(path), f.where(), syntax);
  if (!root.IsMap()) f.fail("top level", "must be a map {type, ...}");
  return detail::placed_shape(f, root, "");
}

}  // namespace veer::io
