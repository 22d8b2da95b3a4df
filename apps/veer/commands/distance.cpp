// veer distance A.json B.json: signed distance between two shapes given as JSON files.
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "veer/geometry/distance.hpp"
#include "veer/io/shape_file.hpp"

namespace veer::cli {
namespace {

using nlohmann::json;

json to_json(const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); }

}  // namespace

void register_distance(CLI::App& app, Context& /*context*/) {
  auto* cmd = app.add_subcommand("distance", "Signed distance between two shapes (JSON shape files)");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("shapes", *files, "Two shape files: A.json B.json")->required()->expected(2);
  cmd->callback([files] {
    const geometry::PlacedShape a = io::read_shape_file((*files)[0]);
    const geometry::PlacedShape b = io::read_shape_file((*files)[1]);
    geometry::DistanceCache cache;
    const geometry::DistanceResult r = geometry::distance(a, b, geometry::DistanceOptions{}, cache);
    json out;
    out["distance"] = r.distance;
    out["status"] = geometry::to_string(r.status);
    out["point_a"] = to_json(r.p_WA);
    out["point_b"] = to_json(r.p_WB);
    out["iterations"] = r.iterations + r.penetration_iterations;
    std::cout << out.dump() << '\n';
  });
}

}  // namespace veer::cli
