// Python bindings of the perception layer and its readers: the camera model, depth images and point clouds (numpy
// views of their storage), the obstacle pipeline with its obstacle sets, and the PCD / PLY / depth PNG readers.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "veer/error.hpp"
#include "veer/io/depth_png.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "veer/perception/camera_model.hpp"
#include "veer/perception/obstacle_pipeline.hpp"

namespace veer::python {

namespace {

using perception::CameraModel;
using perception::DepthImage;
using perception::DepthImageView;
using perception::Obstacle;
using perception::ObstaclePipeline;
using perception::ObstacleSet;
using perception::PipelineParams;
using perception::PointCloud;

std::string dims(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// A depth frame from a DepthImage or an (H, W) numpy array, as the view the pipeline reads, in place and without a
// copy (the caller's `depth` keeps the pixels alive for the call): uint16 values of `metres_per_unit` (0 = no
// return) or float32 metres (NaN, Inf or <= 0 = no return), which the pipeline rounds to `metres_per_unit` as it
// reads them. Each row must be contiguous and aligned; rows may be apart (a slice of a wider array).
DepthImageView depth_frame(const py::handle& depth, double metres_per_unit, const std::string& what) {
  if (py::isinstance<DepthImage>(depth)) return depth.cast<const DepthImage&>();
  if (!py::isinstance<py::array>(depth)) throw InputError(what + ": need a numpy array or a veer.DepthImage");
  const auto array = py::reinterpret_borrow<py::array>(depth);
  if (array.ndim() != 2) throw InputError(what + ": shape " + dims(array) + ", need (height, width)");
  const bool is_uint16 = array.dtype().equal(py::dtype::of<std::uint16_t>());
  if (!is_uint16 && !array.dtype().equal(py::dtype::of<float>())) {
    throw InputError(what + ": dtype " + array.dtype().attr("name").cast<std::string>() +
                     ", need uint16 (depth units) or float32 (metres)");
  }
  if (!std::isfinite(metres_per_unit) || !(metres_per_unit > 0.0)) {
    throw InputError(what + ": metres_per_unit " + std::to_string(metres_per_unit) + ", need a finite value > 0");
  }
  const int height = static_cast<int>(array.shape(0));
  const int width = static_cast<int>(array.shape(1));
  const auto item = static_cast<py::ssize_t>(is_uint16 ? sizeof(std::uint16_t) : sizeof(float));
  const auto flags = py::detail::array_proxy(array.ptr())->flags;
  // A row's values side by side, rows in order and at whole values apart (a single row or column: any stride).
  const bool rows_contiguous = width <= 1 || array.strides(1) == item;
  const bool rows_ordered = height <= 1 || (array.strides(0) >= width * item && array.strides(0) % item == 0);
  const std::string frame = what + ": a " + array.dtype().attr("name").cast<std::string>() + " frame is read in place";
  if (!rows_contiguous || !rows_ordered) {
    throw InputError(frame + ": its rows must be C-contiguous and in order (byte strides (k * " + std::to_string(item) +
                     " with k >= width, " + std::to_string(item) + "), this array has (" +
                     std::to_string(array.strides(0)) + ", " + std::to_string(array.strides(1)) +
                     ")); numpy.ascontiguousarray makes a copy that is");
  }
  if ((flags & py::detail::npy_api::NPY_ARRAY_ALIGNED_) == 0) {
    throw InputError(frame + " and must be aligned to its dtype; numpy.ascontiguousarray makes a copy that is");
  }
  const std::size_t stride =
      height <= 1 ? static_cast<std::size_t>(width) : static_cast<std::size_t>(array.strides(0) / item);
  const std::size_t count =
      height > 0 && width > 0 ? (static_cast<std::size_t>(height) - 1) * stride + static_cast<std::size_t>(width) : 0;
  if (is_uint16) {
    return {width, height, {static_cast<const std::uint16_t*>(array.data()), count}, metres_per_unit, stride};
  }
  return DepthImageView::of_metres(width, height, {static_cast<const float*>(array.data()), count}, stride,
                                   metres_per_unit);
}

// Where a view's pixels are, for last_frame_address.
std::uintptr_t address_of(const DepthImageView& image) {
  return image.is_metres() ? reinterpret_cast<std::uintptr_t>(image.metres.data())
                           : reinterpret_cast<std::uintptr_t>(image.pixels.data());
}

void require_camera_size(DepthImageView image, const CameraModel& camera, const std::string& what) {
  if (image.width != camera.width || image.height != camera.height) {
    throw InputError(what + ": " + std::to_string(image.height) + " x " + std::to_string(image.width) +
                     " pixels (rows x columns), the camera has " + std::to_string(camera.height) + " x " +
                     std::to_string(camera.width));
  }
}

// An (N, 3) float32 or float64 array as a point cloud (sensor frame; NaN rows are invalid returns, as from a file).
PointCloud cloud_of(const py::handle& object, const std::string& what) {
  if (py::isinstance<PointCloud>(object)) return object.cast<const PointCloud&>();
  if (!py::isinstance<py::array>(object)) throw InputError(what + ": need an (N, 3) numpy array or a veer.PointCloud");
  const auto array = py::reinterpret_borrow<py::array>(object);
  if (array.ndim() != 2 || array.shape(1) != 3) throw InputError(what + ": shape " + dims(array) + ", need (N, 3)");
  PointCloud cloud;
  cloud.points.resize(static_cast<std::size_t>(array.shape(0)));
  if (array.dtype().equal(py::dtype::of<float>())) {
    const auto a = py::array_t<float, py::array::c_style>::ensure(array);
    std::memcpy(static_cast<void*>(cloud.points.data()), a.data(), cloud.points.size() * sizeof(Eigen::Vector3f));
  } else if (array.dtype().equal(py::dtype::of<double>())) {
    const auto a = py::array_t<double, py::array::c_style>::ensure(array);
    for (std::size_t i = 0; i < cloud.points.size(); ++i)
      cloud.points[i] = Eigen::Vector3d(a.data() + 3 * i).cast<float>();
  } else {
    throw InputError(what + ": dtype " + array.dtype().attr("name").cast<std::string>() + ", need float32 or float64");
  }
  cloud.width = static_cast<int>(cloud.points.size());
  cloud.height = 1;
  return cloud;
}

std::vector<geometry::PlacedShape> shapes_of(const py::handle& shapes, const std::string& what) {
  std::vector<geometry::PlacedShape> out;
  for (const py::handle item : shapes) {
    if (!py::isinstance<geometry::PlacedShape>(item))
      throw InputError(what + ": every item must be a veer.PlacedShape");
    out.push_back(item.cast<const geometry::PlacedShape&>());
  }
  return out;
}

perception::InnerDeletion inner_deletion_of(const std::string& name) {
  for (auto m :
       {perception::InnerDeletion::kPaper, perception::InnerDeletion::kFast, perception::InnerDeletion::kNone}) {
    if (name == perception::inner_deletion_name(m)) return m;
  }
  throw InputError("PipelineParams.inner_deletion: '" + name + "', need paper, fast or none");
}

py::dict timings_of(const perception::StageTimings& t) {
  py::dict d;
  d["filter_s"] = t.filter_s;
  d["voxelize_s"] = t.voxelize_s;
  d["cluster_s"] = t.cluster_s;
  d["inner_deletion_s"] = t.inner_deletion_s;
  d["hull_s"] = t.hull_s;
  d["total_s"] = t.total_s;
  return d;
}

py::dict counts_of(const perception::FrameCounts& c) {
  py::dict d;
  d["points_in"] = c.points_in;
  d["invalid"] = c.invalid;
  d["out_of_range"] = c.out_of_range;
  d["valid"] = c.valid;
  d["cropped"] = c.cropped;
  d["static_removed"] = c.static_removed;
  d["self_removed"] = c.self_removed;
  d["obstacle_points"] = c.obstacle_points;
  d["voxels"] = c.voxels;
  d["clusters"] = c.clusters;
  d["noise_clusters"] = c.noise_clusters;
  d["noise_voxels"] = c.noise_voxels;
  d["voxels_after_deletion"] = c.voxels_after_deletion;
  d["hull_vertices"] = c.hull_vertices;
  return d;
}

// The pipeline with the address of the pixels it read last (tests show there by that a frame is read in place).
struct PipelineHandle {
  explicit PipelineHandle(const PipelineParams& params) : pipeline(params) {}
  ObstaclePipeline pipeline;
  std::uintptr_t last_pixels{0};  // where the last depth frame's pixels were read
};

}  // namespace

void bind_perception(py::module_& m) {
  py::class_<CameraModel>(m, "CameraModel",
                          "Pinhole depth camera in its optical frame (z forward, x right, y down); pixels (u, v) = "
                          "(column, row), depth in metres along z.")
      .def(py::init<>())
      .def_readwrite("width", &CameraModel::width, "Pixels.")
      .def_readwrite("height", &CameraModel::height, "Pixels.")
      .def_readwrite("fx", &CameraModel::fx, "Focal length, pixels.")
      .def_readwrite("fy", &CameraModel::fy, "Focal length, pixels.")
      .def_readwrite("cx", &CameraModel::cx, "Principal point, pixels.")
      .def_readwrite("cy", &CameraModel::cy, "Principal point, pixels.")
      .def_readwrite("min_depth", &CameraModel::min_depth, "Metres; nearer returns are invalid.")
      .def_readwrite("max_depth", &CameraModel::max_depth, "Metres; farther returns are invalid.")
      .def_static("kinect_v2", &CameraModel::kinect_v2, "Kinect V2 depth camera: 512 x 424, 0.5 - 4.5 m.")
      .def_static("from_field_of_view", &CameraModel::from_field_of_view, py::arg("width"), py::arg("height"),
                  py::arg("horizontal_fov"), py::arg("vertical_fov"), py::arg("min_depth"), py::arg("max_depth"),
                  "A centred camera of the given full fields of view (radians).")
      .def(
          "back_project",
          [](const CameraModel& c, double u, double v, double z) { return array_of(c.back_project(u, v, z)); },
          py::arg("u"), py::arg("v"), py::arg("z"), "Point (optical frame) seen at pixel (u, v) with depth z.")
      .def(
          "project",
          [](const CameraModel& c, const py::handle& p) {
            const Eigen::Vector3d p_C = vector3(p, "project: point");
            if (!(p_C.z() > 0.0)) throw InputError("project: point: z must be > 0");
            const Eigen::Vector2d uv = c.project(p_C);
            return py::make_tuple(uv.x(), uv.y());
          },
          py::arg("point"), "Pixel coordinates (u, v) of a point in the optical frame (z > 0).")
      .def(
          "validate", [](const CameraModel& c) { c.validate("CameraModel"); },
          "Raises ValueError naming the field when the model is unusable.");

  m.def(
      "look_at",
      [](const py::handle& position, const py::handle& target, const py::handle& up) {
        return perception::look_at(vector3(position, "look_at: position"), vector3(target, "look_at: target"),
                                   vector3(up, "look_at: up"));
      },
      py::arg("position"), py::arg("target"), py::arg("up") = std::array<double, 3>{0.0, 0.0, 1.0},
      "Pose of a camera at `position` looking at `target`, image up as close to `up` as possible.");

  py::class_<PipelineParams>(m, "PipelineParams", "Settings of the obstacle pipeline (defaults as in C++).")
      .def(py::init<>())
      .def_readwrite("resolution_m", &PipelineParams::resolution_m, "Voxel edge, metres.")
      .def_property(
          "crop_min", [](const PipelineParams& p) { return array_of(p.crop_W.min()); },
          [](PipelineParams& p, const py::handle& v) { p.crop_W.min() = vector3(v, "PipelineParams.crop_min"); },
          "Workspace crop box corner (world, metres).")
      .def_property(
          "crop_max", [](const PipelineParams& p) { return array_of(p.crop_W.max()); },
          [](PipelineParams& p, const py::handle& v) { p.crop_W.max() = vector3(v, "PipelineParams.crop_max"); },
          "Opposite crop box corner (world, metres).")
      .def_readwrite("min_cluster_voxels", &PipelineParams::min_cluster_voxels, "Smaller clusters are noise.")
      .def_property(
          "inner_deletion", [](const PipelineParams& p) { return perception::inner_deletion_name(p.inner_deletion); },
          [](PipelineParams& p, const std::string& name) { p.inner_deletion = inner_deletion_of(name); },
          "Inner-voxel deletion before the hull: \"paper\", \"fast\" or \"none\".")
      .def_property(
          "hull_method",
          [](const PipelineParams& p) { return p.hull_method == perception::HullMethod::kExact ? "exact" : "qhull"; },
          [](PipelineParams& p, const std::string& name) {
            if (name != "exact" && name != "qhull") {
              throw InputError("PipelineParams.hull_method: '" + name + "', need exact or qhull");
            }
            p.hull_method = name == "exact" ? perception::HullMethod::kExact : perception::HullMethod::kQhull;
          },
          "Hull of each cluster: \"exact\" (veer's integer QuickHull) or \"qhull\".")
      .def_readwrite("self_padding_m", &PipelineParams::self_padding_m, "Robot link shapes grown by this, metres.")
      .def_readwrite("static_padding_m", &PipelineParams::static_padding_m, "Static shapes grown by this, metres.")
      .def_readwrite("static_dilation_voxels", &PipelineParams::static_dilation_voxels, "Growth of learned voxels.")
      .def_readwrite("cloud_min_range_m", &PipelineParams::cloud_min_range_m, "Clouds: nearer returns invalid.")
      .def_readwrite("cloud_max_range_m", &PipelineParams::cloud_max_range_m, "Clouds: farther returns invalid.")
      .def_readwrite("max_blind_fraction", &PipelineParams::max_blind_fraction,
                     "Above this fraction of unseen workspace pixels a frame is blind (1 = never).")
      .def(
          "validate", [](const PipelineParams& p) { p.validate(); }, "Raises ValueError naming an unusable field.");

  py::class_<DepthImage>(m, "DepthImage", "A depth image: (height, width) uint16 values of metres_per_unit, 0 = none.")
      .def(py::init([](const py::handle& pixels, double metres_per_unit) {
             DepthImage image;
             if (!py::isinstance<py::array>(pixels) ||
                 !py::reinterpret_borrow<py::array>(pixels).dtype().equal(py::dtype::of<std::uint16_t>())) {
               throw InputError("DepthImage: pixels: need a (height, width) uint16 numpy array");
             }
             const auto contiguous = py::array_t<std::uint16_t, py::array::c_style>::ensure(pixels);
             const DepthImageView view = depth_frame(contiguous, metres_per_unit, "DepthImage: pixels");
             image.width = view.width;
             image.height = view.height;
             image.metres_per_unit = view.metres_per_unit;
             image.pixels.assign(view.pixels.begin(), view.pixels.end());
             return image;
           }),
           py::arg("pixels"), py::arg("metres_per_unit") = 0.001, "An image of a copy of `pixels`.")
      .def_readonly("width", &DepthImage::width, "Pixels.")
      .def_readonly("height", &DepthImage::height, "Pixels.")
      .def_readonly("metres_per_unit", &DepthImage::metres_per_unit, "Metres per pixel value.")
      .def_property_readonly(
          "pixels",
          [](py::object self) {
            const auto& image = self.cast<const DepthImage&>();
            return view_of(image.pixels.data(), image.height, image.width, self);
          },
          "(height, width) uint16, a read-only view of the image's storage.");

  py::class_<PointCloud>(m, "PointCloud", "Points in the sensor frame (metres); NaN rows are invalid returns.")
      .def(py::init([](const py::handle& points) { return cloud_of(points, "PointCloud: points"); }), py::arg("points"),
           "An unorganised cloud of a copy of (N, 3) float32 or float64 points.")
      .def_readonly("width", &PointCloud::width, "Points per row.")
      .def_readonly("height", &PointCloud::height, "Rows (1 for an unorganised cloud).")
      .def_property_readonly("organised", &PointCloud::organised, "True for an image-shaped cloud.")
      .def_property_readonly(
          "points",
          [](py::object self) {
            const auto& cloud = self.cast<const PointCloud&>();
            return view_of(cloud.points.data()->data(), static_cast<py::ssize_t>(cloud.points.size()), 3, self);
          },
          "(N, 3) float32, a read-only view of the cloud's storage.")
      .def("__len__", [](const PointCloud& c) { return c.points.size(); });

  py::class_<Obstacle>(m, "Obstacle", "One perceived obstacle: a cluster of voxels and its conservative hull.")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const auto& o = self.cast<const Obstacle&>();
            return view_of(o.hull_W.vertices().data()->data(), o.hull_W.vertex_count(), 3, self);
          },
          "Hull vertices (world), (V, 3) float64, a read-only view.")
      .def_property_readonly(
          "triangles",
          [](py::object self) {
            const auto& o = self.cast<const Obstacle&>();
            return view_of(o.hull_W.triangles().data()->data(), static_cast<py::ssize_t>(o.hull_W.triangles().size()),
                           3, self);
          },
          "Hull triangles, (T, 3) int32 vertex indices.")
      .def_property_readonly(
          "hull", [](const Obstacle& o) { return ShapeHandle{o.hull_W}; },
          "The hull as a veer.Shape (world coordinates; place it at the identity pose).")
      .def_property_readonly(
          "centroid", [](const Obstacle& o) { return array_of(o.centroid_W); }, "Mean voxel centre (world).")
      .def_property_readonly(
          "aabb_min", [](const Obstacle& o) { return array_of(o.aabb_W.min()); }, "Bounding box corner (world).")
      .def_property_readonly(
          "aabb_max", [](const Obstacle& o) { return array_of(o.aabb_W.max()); }, "Opposite corner (world).")
      .def_readonly("voxel_count", &Obstacle::voxel_count, "Occupied voxels of the cluster.")
      .def_readonly("voxels_after_deletion", &Obstacle::voxels_after_deletion, "Voxels given to the hull.");

  py::class_<ObstacleSet>(m, "ObstacleSet", "The obstacles of one frame, with its status, counts and stage times.")
      .def_property_readonly(
          "status", [](const ObstacleSet& s) { return perception::frame_status_name(s.status); },
          "\"ok\", \"hull_fallback\", \"no_valid_points\" or \"bad_input\".")
      .def_readonly("timestamp_s", &ObstacleSet::timestamp_s, "Time of the frame, seconds.")
      .def_readonly("resolution_m", &ObstacleSet::resolution_m, "Voxel edge, metres.")
      .def_readonly("hull_margin_m", &ObstacleSet::hull_margin_m, "Growth the hulls need to cover the voxels.")
      .def_property_readonly(
          "obstacles",
          [](py::object self) {
            const auto& set = self.cast<const ObstacleSet&>();
            py::list out;
            for (const Obstacle& o : set.obstacles) {
              out.append(py::cast(&o, py::return_value_policy::reference_internal, self));
            }
            return out;
          },
          "The obstacles (views into this set).")
      .def_property_readonly(
          "counts", [](const ObstacleSet& s) { return counts_of(s.counts); }, "Points and voxels per stage.")
      .def_property_readonly(
          "timings", [](const ObstacleSet& s) { return timings_of(s.timings); }, "Seconds per stage.")
      .def("__len__", [](const ObstacleSet& s) { return s.obstacles.size(); });

  py::class_<PipelineHandle>(m, "ObstaclePipeline",
                             "Depth frames or point clouds to obstacle hulls: crop, static and self removal, voxels, "
                             "clusters, inner-voxel deletion, hulls. One per thread.")
      .def(py::init<const PipelineParams&>(), py::arg("params") = PipelineParams{},
           "Raises ValueError naming the field when `params` are invalid.")
      .def_property_readonly(
          "params", [](const PipelineHandle& p) { return p.pipeline.params(); }, "The settings (a copy).")
      .def(
          "add_static_shapes",
          [](PipelineHandle& p, const py::handle& shapes) {
            const auto s = shapes_of(shapes, "add_static_shapes");
            p.pipeline.add_static_shapes(s);
          },
          py::arg("shapes"), "Known static shapes (world PlacedShapes) whose points are removed.")
      .def(
          "learn_static",
          [](PipelineHandle& p, const py::handle& depth, const CameraModel& camera, const py::handle& pose,
             double metres_per_unit) {
            const DepthImageView image = depth_frame(depth, metres_per_unit, "learn_static: depth");
            require_camera_size(image, camera, "learn_static: depth");
            const Eigen::Isometry3d X_WC = pose_from(pose, "learn_static: camera_pose");
            py::gil_scoped_release release;
            p.pipeline.learn_static(image, camera, X_WC);
          },
          py::arg("depth"), py::arg("camera"), py::arg("camera_pose"), py::arg("metres_per_unit") = 0.001,
          "Learns the static scene from a depth frame of the empty cell (uint16 or float32, read as by process()).")
      .def_property_readonly(
          "last_frame_address", [](const PipelineHandle& p) { return p.last_pixels; },
          "Address of the pixels the last process() read: the numpy array's own data for a uint16 or float32 frame "
          "(read in place, no copy), a DepthImage's storage; 0 before the first frame.")
      .def_property_readonly(
          "static_voxel_count", [](const PipelineHandle& p) { return p.pipeline.static_voxel_count(); },
          "Learned background voxels.")
      .def(
          "process",
          [](PipelineHandle& p, const py::handle& depth, const CameraModel& camera, const py::handle& pose,
             const py::handle& robot, double timestamp, double metres_per_unit) {
            const DepthImageView image = depth_frame(depth, metres_per_unit, "process: depth");
            require_camera_size(image, camera, "process: depth");
            p.last_pixels = address_of(image);
            const Eigen::Isometry3d X_WC = pose_from(pose, "process: camera_pose");
            const auto robot_W = shapes_of(robot, "process: robot");
            auto out = std::make_unique<ObstacleSet>();
            {
              py::gil_scoped_release release;
              (void)p.pipeline.process(image, camera, X_WC, robot_W, timestamp, *out);
            }
            return out;
          },
          py::arg("depth"), py::arg("camera"), py::arg("camera_pose"), py::arg("robot") = py::list(),
          py::arg("timestamp") = 0.0, py::arg("metres_per_unit") = 0.001,
          "Obstacles of one depth frame: `depth` is a veer.DepthImage or an (height, width) numpy array, uint16 "
          "in units of metres_per_unit (0 = no return) or float32 metres (NaN, Inf or <= 0 = no return; each "
          "depth rounded to metres_per_unit as it is read, so the obstacles are those of the uint16 frame of the "
          "rounded values). Either array is read in place, without a copy: its rows must be C-contiguous and "
          "aligned (rows may be apart, as in a slice of a wider array), and it must not change during the call. "
          "`robot`: the arm's link shapes (world) whose points are removed. Raises ValueError for a wrong dtype, "
          "shape or memory layout, a bad metres_per_unit or an image that does not match the camera; otherwise the "
          "outcome is the set's status. Releases the GIL.")
      .def(
          "process_cloud",
          [](PipelineHandle& p, const py::handle& cloud, const py::handle& pose, const py::handle& robot,
             double timestamp) {
            const PointCloud c = cloud_of(cloud, "process_cloud: cloud");
            const Eigen::Isometry3d X_WS = pose_from(pose, "process_cloud: sensor_pose");
            const auto robot_W = shapes_of(robot, "process_cloud: robot");
            auto out = std::make_unique<ObstacleSet>();
            {
              py::gil_scoped_release release;
              (void)p.pipeline.process(c, X_WS, robot_W, timestamp, *out);
            }
            return out;
          },
          py::arg("cloud"), py::arg("sensor_pose") = Eigen::Isometry3d::Identity(), py::arg("robot") = py::list(),
          py::arg("timestamp") = 0.0,
          "Obstacles of a point cloud (veer.PointCloud or (N, 3) float32/float64, sensor frame at sensor_pose). "
          "Releases the GIL.")
      .def(
          "obstacle_points",
          [](py::object self) {
            const auto& p = self.cast<const PipelineHandle&>();
            const auto pts = p.pipeline.obstacle_points();
            return view_of(pts.data()->data(), static_cast<py::ssize_t>(pts.size()), 3, self);
          },
          "The obstacle points (world, float32) of the last frame, a read-only view valid until the next frame.");

  m.def(
      "read_pcd", [](const std::filesystem::path& path) { return io::read_pcd(path); }, py::arg("path"),
      "Reads a PCD file (ascii, binary or binary_compressed); raises ValueError naming the file and the problem.");
  m.def(
      "read_ply", [](const std::filesystem::path& path) { return io::read_ply(path); }, py::arg("path"),
      "Reads the vertices of a PLY file (ascii or binary little endian).");
  m.def(
      "read_point_cloud", [](const std::filesystem::path& path) { return io::read_point_cloud(path); }, py::arg("path"),
      "Reads a .pcd or .ply point cloud by its extension.");
  m.def(
      "read_depth_png", [](const std::filesystem::path& path) { return io::read_depth_png(path); }, py::arg("path"),
      "Reads a 16-bit greyscale PNG of millimetres (0 = no return) as a DepthImage.");
  m.def(
      "write_depth_png",
      [](const std::filesystem::path& path, const DepthImage& image) { io::write_depth_png(path, image); },
      py::arg("path"), py::arg("image"), "Writes a DepthImage as a 16-bit greyscale PNG.");
}

}  // namespace veer::python
