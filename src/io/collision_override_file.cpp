#include "veer/io/collision_override_file.hpp"

#include "readers.hpp"

namespace veer::io {

robot::CollisionModel apply_collision_override_text(const robot::KinematicChain& chain,
                                                    const robot::CollisionModel& model, std::string_view yaml,
                                                    const std::string& where) {
  const YAML::Node root = detail::load_document(std::string(yaml), where);
  if (root.IsNull()) return model;
  robot::CollisionModel out = model;
  const detail::Fields f(where);
  f.only_keys(root, "", {"padding", "links"});
  if (root["padding"]) {
    const double padding = f.non_negative(root["padding"], "padding");
    for (auto& s : out.shapes) s.padding = padding;
  }
  if (const YAML::Node links = root["links"]) {
    if (!links.IsMap()) f.fail("links", "must be a map of link names");
    for (const auto& kv : links) {
      const std::string name = kv.first.Scalar();
      const std::string field = "links." + name;
      const int link = chain.link_index(name);
      if (link < 0) f.fail(field, "no link '" + name + "' in chain '" + chain.name() + "'");
      if (chain.dofs_moving_link(link) == 0)
        f.fail(field, "link is fixed to the base (static scene), it carries no shapes");
      const YAML::Node entry = kv.second;
      f.only_keys(entry, field, {"padding", "shapes"});
      double padding = root["padding"] ? f.non_negative(root["padding"], "padding") : 0.0;
      for (const auto& s : out.shapes) {
        if (s.link == link) {
          padding = s.padding;
          break;
        }
      }
      if (entry["padding"]) padding = f.non_negative(entry["padding"], field + ".padding");
      const YAML::Node shapes = entry["shapes"];
      if (!shapes) {
        for (auto& s : out.shapes) {
          if (s.link == link) s.padding = padding;
        }
        continue;
      }
      if (!shapes.IsSequence()) f.fail(field + ".shapes", "must be a list");
      // The new shapes take the place of the old ones, keeping the model in link order.
      std::vector<robot::LinkShape> added;
      for (std::size_t i = 0; i < shapes.size(); ++i) {
        added.push_back(detail::link_shape(f, shapes[i], detail::Fields::item(field + ".shapes", i), link, padding));
      }
      std::vector<robot::LinkShape> merged;
      bool placed = false;
      for (auto& s : out.shapes) {
        if (!placed && s.link >= link) {
          for (auto& a : added) merged.push_back(std::move(a));
          placed = true;
        }
        if (s.link != link) merged.push_back(std::move(s));
      }
      if (!placed) {
        for (auto& a : added) merged.push_back(std::move(a));
      }
      out.shapes = std::move(merged);
    }
  }
  out.validate(chain, where);
  return out;
}

robot::CollisionModel apply_collision_override(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                                               const std::filesystem::path& path) {
  return apply_collision_override_text(chain, model, detail::read_file_text(path), path.string());
}

}  // namespace veer::io
