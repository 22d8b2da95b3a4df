"""The obstacle pipeline, camera model and readers against `veer hull` on the same input, closed forms and bad
arrays."""
import numpy as np
import pytest

import veer

CROP = [-2.0, -2.0, -0.5, 2.0, 2.0, 2.5]  # PipelineParams' default crop box
SENSOR_POSE = [0.1, -0.2, 0.3, 0.0, 0.0, 0.258819, 0.9659258]  # 30 degrees about z


def pose7(values):
    return veer.Pose(values[:3], values[3:])


def assert_same_obstacles(obstacle_set, expected):
    assert obstacle_set.status == expected["status"]
    counts = obstacle_set.counts
    assert counts["points_in"] == expected["points_in"]
    assert counts["invalid"] == expected["invalid_points"]
    assert counts["cropped"] == expected["cropped"]
    assert counts["obstacle_points"] == expected["obstacle_points"]
    assert counts["voxels"] == expected["voxels"]
    assert len(obstacle_set) == len(expected["clusters"])
    for obstacle, cluster in zip(obstacle_set.obstacles, expected["clusters"]):
        assert obstacle.voxel_count == cluster["voxels"]
        assert obstacle.voxels_after_deletion == cluster["voxels_after_deletion"]
        assert obstacle.vertices.shape == (cluster["hull_vertices"], 3)
        assert obstacle.triangles.shape == (cluster["hull_faces"], 3)
        assert obstacle.hull.volume == pytest.approx(cluster["volume_m3"], rel=1e-12)
        np.testing.assert_allclose(obstacle.centroid, cluster["centroid_m"], atol=1e-12)
        # Conservative hull: every voxel cube inside, so the bounding box is within the hull's.
        assert np.all(obstacle.vertices.min(axis=0) >= obstacle.aabb_min - 1e-9)
        assert np.all(obstacle.vertices.max(axis=0) <= obstacle.aabb_max + 1e-9)


@pytest.mark.parametrize("cloud", ["table_scene_mug_stereo_textured.pcd", "five_people.pcd", "bunny.pcd"])
def test_cloud_hulls_match_the_cli(cloud, shared_data, cli):
    path = shared_data / "clouds" / cloud
    expected = cli("hull", path, "--json", "--crop", ",".join(map(str, CROP)),
                   "--camera-pose", ",".join(map(str, SENSOR_POSE)))
    pipeline = veer.ObstaclePipeline(veer.PipelineParams())
    result = pipeline.process_cloud(veer.read_point_cloud(path), pose7(SENSOR_POSE))
    assert_same_obstacles(result, expected)
    assert set(result.timings) == {"filter_s", "voxelize_s", "cluster_s", "inner_deletion_s", "hull_s", "total_s"}
    assert result.timings["total_s"] > 0


def test_numpy_cloud_is_the_same_cloud(shared_data):
    cloud = veer.read_pcd(shared_data / "clouds" / "milk_cartoon_all_small_clorox.pcd")
    points = cloud.points
    assert points.dtype == np.float32 and points.shape == (len(cloud), 3)
    assert points.flags.writeable is False
    pipeline = veer.ObstaclePipeline()
    from_reader = pipeline.process_cloud(cloud)
    from_array = pipeline.process_cloud(np.array(points))
    from_doubles = pipeline.process_cloud(np.array(points, dtype=np.float64))
    for other in (from_array, from_doubles):
        assert other.counts == from_reader.counts
        for a, b in zip(other.obstacles, from_reader.obstacles):
            np.testing.assert_array_equal(a.vertices, b.vertices)


def open_cell_params():
    """Pipeline settings for a synthetic cell without floor or empty-cell frame: its open rays would count as an
    unseen workspace, so the blind-frame check is off."""
    params = veer.PipelineParams()
    params.max_blind_fraction = 1.0
    return params


def synthetic_depth():
    """A Kinect V2 frame (millimetres) of two boxes in front of an empty background."""
    depth = np.zeros((424, 512), dtype=np.uint16)
    depth[100:200, 150:260] = 1500
    depth[250:330, 300:420] = 2200
    return depth


def test_depth_png_matches_the_cli(tmp_path, cli):
    depth = synthetic_depth()
    path = tmp_path / "frame.png"
    veer.write_depth_png(path, veer.DepthImage(depth))
    image = veer.read_depth_png(path)
    np.testing.assert_array_equal(image.pixels, depth)
    assert (image.width, image.height, image.metres_per_unit) == (512, 424, 0.001)
    expected = cli("hull", path, "--json", "--crop", ",".join(map(str, CROP)))
    pipeline = veer.ObstaclePipeline()
    camera = veer.CameraModel.kinect_v2()
    assert_same_obstacles(pipeline.process(image, camera, veer.Pose()), expected)
    assert_same_obstacles(pipeline.process(depth, camera, veer.Pose()), expected)


def test_uint16_depth_is_read_in_place():
    """A C-contiguous uint16 frame is read where numpy keeps it; a float32 one goes through the conversion buffer."""
    depth = synthetic_depth()
    camera = veer.CameraModel.kinect_v2()
    pipeline = veer.ObstaclePipeline(open_cell_params())
    assert pipeline.last_frame_address == 0
    in_place = pipeline.process(depth, camera, veer.Pose())
    assert pipeline.last_frame_address == depth.__array_interface__["data"][0]
    image = veer.DepthImage(depth)  # a copy
    copied = pipeline.process(image, camera, veer.Pose())
    assert pipeline.last_frame_address == image.pixels.__array_interface__["data"][0] != depth.ctypes.data
    assert in_place.counts == copied.counts and len(in_place) == len(copied) == 2
    metres = np.where(depth > 0, depth / 1000.0, np.nan).astype(np.float32)
    pipeline.process(metres, camera, veer.Pose())
    assert pipeline.last_frame_address not in (0, metres.ctypes.data, depth.ctypes.data)


def test_float_depth_is_rounded_to_millimetres():
    depth = synthetic_depth()
    metres = np.where(depth > 0, depth / 1000.0, np.nan).astype(np.float32)
    camera = veer.CameraModel.kinect_v2()
    pipeline = veer.ObstaclePipeline(open_cell_params())
    a = pipeline.process(depth, camera, veer.Pose())
    b = pipeline.process(metres, camera, veer.Pose())
    assert a.counts == b.counts and len(a) == len(b) == 2
    for x, y in zip(a.obstacles, b.obstacles):
        np.testing.assert_array_equal(x.vertices, y.vertices)


def test_camera_model_closed_form():
    camera = veer.CameraModel.kinect_v2()
    assert (camera.width, camera.height) == (512, 424)
    p = camera.back_project(100.0, 50.0, 2.0)
    np.testing.assert_allclose(p, [(100 - camera.cx) * 2 / camera.fx, (50 - camera.cy) * 2 / camera.fy, 2.0])
    assert camera.project(p) == pytest.approx((100.0, 50.0))
    pose = veer.look_at([2.0, 0.0, 1.0], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(pose.matrix[:3, 2], [-1, 0, 0], atol=1e-12)  # optical axis towards the target


def test_static_learning_removes_the_background():
    camera = veer.CameraModel.kinect_v2()
    pipeline = veer.ObstaclePipeline()
    background = synthetic_depth()
    pipeline.learn_static(background, camera, veer.Pose())
    assert pipeline.static_voxel_count > 0
    assert len(pipeline.process(background, camera, veer.Pose())) == 0


@pytest.mark.parametrize("depth, message", [
    (np.zeros((424, 512), dtype=np.int32), "dtype int32, need uint16"),
    (np.zeros((424, 512), dtype=np.float64), "dtype float64, need uint16"),
    (np.zeros((424, 511), dtype=np.uint16), "424 x 511 pixels"),
    (np.zeros((424 * 512,), dtype=np.uint16), r"need \(height, width\)"),
    (np.asfortranarray(np.zeros((424, 512), dtype=np.uint16)), "must be C-contiguous"),
    (np.zeros((424, 1024), dtype=np.uint16)[:, ::2], "must be C-contiguous"),
    ([[0, 1]], "numpy array"),
])
def test_bad_depth_frames_are_refused(depth, message):
    with pytest.raises(ValueError, match=message):
        veer.ObstaclePipeline().process(depth, veer.CameraModel.kinect_v2(), veer.Pose())


@pytest.mark.parametrize("cloud, message", [
    (np.zeros((10, 2), dtype=np.float32), r"need \(N, 3\)"),
    (np.zeros((10, 3), dtype=np.int64), "dtype int64, need float32 or float64"),
])
def test_bad_clouds_are_refused(cloud, message):
    with pytest.raises(ValueError, match=message):
        veer.ObstaclePipeline().process_cloud(cloud)


def test_bad_settings_and_files_are_refused(tmp_path):
    params = veer.PipelineParams()
    params.resolution_m = -1.0
    with pytest.raises(ValueError, match="resolution"):
        veer.ObstaclePipeline(params)
    with pytest.raises(ValueError, match="inner_deletion"):
        params.inner_deletion = "magic"
    truncated = tmp_path / "truncated.pcd"
    truncated.write_text("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                         "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n0 0 0\n1 1\n")
    with pytest.raises(ValueError, match="truncated.pcd"):
        veer.read_pcd(truncated)
    with pytest.raises(ValueError, match="missing.png"):
        veer.read_depth_png(tmp_path / "missing.png")
