// Python bindings of the robot layer: built-in Baxter arms and URDF chains, forward kinematics and link shapes.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "veer/error.hpp"
#include "veer/io/builtin_robot.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/robot/robot_model.hpp"
#include "veer/robot/urdf.hpp"

namespace veer::python {

namespace {

using robot::KinematicsStatus;
using robot::LinkPoses;
using robot::LinkShape;
using robot::RobotModel;

robot::BaxterCollision collision_of(const std::string& name) {
  if (name == "detailed") return robot::BaxterCollision::kDetailed;
  if (name == "coarse") return robot::BaxterCollision::kCoarse;
  throw InputError("collision: '" + name + "', need detailed or coarse");
}

double padding_of(double padding) {
  if (!std::isfinite(padding) || padding < 0.0) {
    throw InputError("padding: " + std::to_string(padding) + ", need a finite value >= 0");
  }
  return padding;
}

// Link poses at q, or veer::InputError naming q's problem (the kinematics' own status).
LinkPoses link_poses(const RobotModel& model, const py::handle& q_object) {
  const std::vector<double> q = vector_of(q_object, "q");
  LinkPoses poses(model.chain);
  const KinematicsStatus status = robot::forward_kinematics(model.chain, q, poses);
  if (status == KinematicsStatus::kWrongSize) {
    throw InputError("q: " + std::to_string(q.size()) + " values, the chain " + model.chain.name() + " has " +
                     std::to_string(model.chain.dof()) + " joints");
  }
  if (status != KinematicsStatus::kOk) throw InputError("q: not finite");
  return poses;
}

py::array_t<double> stack(const std::vector<Eigen::Isometry3d>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(d + 16 * i) = poses[i].matrix();
  }
  return out;
}

py::array_t<double> array_of_span(std::span<const double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<LinkShape>(m, "LinkShape", "A convex shape rigidly attached to a link, with its safety padding.")
      .def_readonly("link", &LinkShape::link, "Index of the link in the chain.")
      .def_property_readonly(
          "shape", [](const LinkShape& s) { return ShapeHandle{s.shape}; }, "The shape (link frame offset in pose).")
      .def_readonly("pose", &LinkShape::X_LS, "Pose of the shape's frame in the link frame.")
      .def_readonly("padding", &LinkShape::padding, "Safety margin around the shape, metres.")
      .def_property_readonly(
          "source", [](const LinkShape& s) { return robot::shape_source_name(s.source); },
          "\"urdf\", \"joint_segment\", \"built_in\" or \"override\".");

  py::class_<RobotModel>(m, "RobotModel", "A serial arm: its kinematic chain and its link collision model.")
      .def_property_readonly(
          "name", [](const RobotModel& r) { return r.chain.name(); }, "Name of the chain.")
      .def_property_readonly(
          "dof", [](const RobotModel& r) { return r.chain.dof(); }, "Number of coordinates of q.")
      .def_property_readonly(
          "link_names",
          [](const RobotModel& r) {
            return std::vector<std::string>(r.chain.link_names().begin(), r.chain.link_names().end());
          },
          "Link names, base first (fk() returns one pose per link).")
      .def_property_readonly(
          "joint_names", [](const RobotModel& r) { return r.chain.dof_names(); }, "Moving joints, in the order of q.")
      .def_property_readonly(
          "lower_limits", [](const RobotModel& r) { return array_of_span(r.chain.lower_limits()); }, "rad or m.")
      .def_property_readonly(
          "upper_limits", [](const RobotModel& r) { return array_of_span(r.chain.upper_limits()); }, "rad or m.")
      .def_property_readonly(
          "velocity_limits", [](const RobotModel& r) { return array_of_span(r.chain.velocity_limits()); },
          "rad/s or m/s.")
      .def_property_readonly(
          "shapes", [](const RobotModel& r) { return r.collision.shapes; }, "The link shapes (copies).")
      .def(
          "within_limits",
          [](const RobotModel& r, const py::handle& q) { return r.chain.within_limits(vector_of(q, "q")); },
          py::arg("q"), "True when q has dof finite values within the joint limits.")
      .def(
          "fk", [](const RobotModel& r, const py::handle& q) { return stack(link_poses(r, q).X_WL); }, py::arg("q"),
          "Forward kinematics: (link_count, 4, 4) poses of every link in the world (= base) frame. Raises "
          "ValueError for a q of the wrong size or with NaN/Inf.")
      .def(
          "shape_poses",
          [](const RobotModel& r, const py::handle& q) {
            const LinkPoses poses = link_poses(r, q);
            std::vector<Eigen::Isometry3d> X_WS(r.collision.shapes.size());
            (void)robot::shape_poses(r.collision, poses, X_WS);
            return stack(X_WS);
          },
          py::arg("q"), "(shape_count, 4, 4) world poses of the link shapes at q.")
      .def(
          "link_shapes",
          [](const RobotModel& r, const py::handle& q, bool padded) {
            std::vector<geometry::PlacedShape> placed = robot::placed_shapes(r.collision, link_poses(r, q));
            if (padded) {
              for (std::size_t i = 0; i < placed.size(); ++i) placed[i].margin = r.collision.shapes[i].padding;
            }
            return placed;
          },
          py::arg("q"), py::arg("padded") = false,
          "The link shapes placed in the world at q (PlacedShapes); padded=True grows each by its padding.");

  m.def(
      "baxter",
      [](const std::string& arm, const std::string& collision, double padding) {
        if (arm != "left" && arm != "right") throw InputError("baxter: arm '" + arm + "', need left or right");
        return robot::baxter_arm(arm == "left" ? robot::BaxterArm::kLeft : robot::BaxterArm::kRight,
                                 collision_of(collision), padding_of(padding));
      },
      py::arg("arm") = "left", py::arg("collision") = "detailed", py::arg("padding") = 0.0,
      "Baxter's left or right 7-joint arm (built in), with the detailed or coarse collision model.");
  m.def(
      "builtin_robot",
      [](const std::string& name, const std::string& collision, double padding) {
        auto model = io::builtin_robot(name, collision_of(collision), padding_of(padding));
        if (!model)
          throw InputError("builtin_robot: unknown robot '" + name + "' (known: " + io::builtin_robot_names() + ")");
        return *model;
      },
      py::arg("name"), py::arg("collision") = "detailed", py::arg("padding") = 0.0,
      "A built-in robot by the name scenario files use (\"baxter_left\", \"baxter_right\").");
  m.def(
      "load_urdf",
      [](const std::filesystem::path& path, const std::string& base, const std::string& tip, double segment_radius,
         double padding) {
        return robot::load_urdf(path, base, tip, robot::UrdfOptions{segment_radius, padding_of(padding)});
      },
      py::arg("path"), py::arg("base"), py::arg("tip"), py::arg("segment_radius") = 0.05, py::arg("padding") = 0.0,
      "The serial chain from link `base` to link `tip` of a URDF file, with its collision model; raises "
      "ValueError naming the file and element on bad input.");
}

}  // namespace veer::python
