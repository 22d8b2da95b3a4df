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


def metres_of(depth):
    """The float32 metres of a millimetre frame, NaN where it has no return."""
    return np.where(depth > 0, depth / 1000.0, np.nan).astype(np.float32)


def test_depth_is_read_in_place():
    """uint16 and float32 frames are read where numpy keeps them (the pipeline keeps the address of the pixels it
    read): no conversion buffer, also for rows apart in a wider array; a DepthImage is read in its own storage."""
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
    metres = metres_of(depth)
    from_metres = pipeline.process(metres, camera, veer.Pose())
    assert pipeline.last_frame_address == metres.ctypes.data
    wide = np.full((424, 600), 1.0, dtype=np.float32)  # padded rows: a slice reads the wide array in place
    wide[:, :512] = metres
    from_slice = pipeline.process(wide[:, :512], camera, veer.Pose())
    assert pipeline.last_frame_address == wide.ctypes.data
    wide16 = np.full((424, 520), 1000, dtype=np.uint16)
    wide16[:, :512] = depth
    from_slice16 = pipeline.process(wide16[:, :512], camera, veer.Pose())
    assert pipeline.last_frame_address == wide16.ctypes.data
    for other in (from_metres, from_slice, from_slice16):
        assert other.counts == in_place.counts and len(other) == 2
        for x, y in zip(in_place.obstacles, other.obstacles):
            np.testing.assert_array_equal(x.vertices, y.vertices)


def test_float_depth_is_read_as_rounded_millimetres():
    """A float32 frame with random depths, NaN, Inf, zero, negative, tiny and huge values gives the obstacles and
    counts of the uint16 frame of its depths rounded to millimetres (half away from zero, invalid -> 0, valid
    depths saturating at 1 and 65535), built here with numpy; also against a static scene learnt from uint16."""
    seed = 7
    rng = np.random.default_rng(seed)
    metres = np.full((424, 512), 2.4, dtype=np.float32)  # a wall at the back of the crop box
    metres[100:200, 150:260] = rng.uniform(1.49, 1.51, (100, 110))  # a box's rough face
    metres[250:330, 300:420] = 2.2
    metres[250:330, 300:310] = 2.2005  # exactly half a millimetre above (as float32): rounds by the rule
    specials = np.array([np.nan, np.inf, -np.inf, 0.0, -1.0, 1e-7, 70.0, 0.0004, 0.0006], dtype=np.float32)
    picks = rng.integers(0, 424 * 512, 5000)
    metres.flat[picks] = specials[np.arange(5000) % len(specials)]
    z = metres.astype(np.float64)
    valid = np.isfinite(z) & (z > 0)
    expected = np.where(valid, np.clip(np.floor(1000.0 * np.where(valid, z, 0) + 0.5), 1, 65535), 0)
    depth = expected.astype(np.uint16)
    camera = veer.CameraModel.kinect_v2()
    for learn in (False, True):
        pipelines = [veer.ObstaclePipeline(open_cell_params()) for _ in range(2)]
        if learn:
            background = np.full((424, 512), 2400, dtype=np.uint16)
            for p in pipelines:
                p.learn_static(background, camera, veer.Pose())
        a = pipelines[0].process(depth, camera, veer.Pose())
        b = pipelines[1].process(metres, camera, veer.Pose())
        assert a.status == b.status == "ok", f"seed {seed}"
        assert a.counts == b.counts and len(a) == len(b) >= 2, f"seed {seed}"
        assert b.counts["invalid"] == np.count_nonzero(~valid), f"seed {seed}"
        assert (b.counts["static_removed"] > 100000) == learn, f"seed {seed}"  # the learnt table in use
        for x, y in zip(a.obstacles, b.obstacles):
            np.testing.assert_array_equal(x.vertices, y.vertices)
        np.testing.assert_array_equal(pipelines[0].obstacle_points(), pipelines[1].obstacle_points())


def test_float_depth_scale_is_the_rounding_unit():
    """metres_per_unit rounds a float32 frame: at 1 cm the obstacles are those of the centimetre uint16 frame."""
    metres = metres_of(synthetic_depth())
    metres[100:200, 150:260] += np.float32(0.0031)
    centimetres = np.where(np.isfinite(metres), np.floor(100.0 * np.nan_to_num(metres.astype(np.float64)) + 0.5), 0)
    camera = veer.CameraModel.kinect_v2()
    a = veer.ObstaclePipeline(open_cell_params()).process(centimetres.astype(np.uint16), camera, veer.Pose(),
                                                          metres_per_unit=0.01)
    b = veer.ObstaclePipeline(open_cell_params()).process(metres, camera, veer.Pose(), metres_per_unit=0.01)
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
    (np.zeros((424, 512, 1), dtype=np.float32), r"shape \(424, 512, 1\), need \(height, width\)"),
    (np.zeros((424 * 512,), dtype=np.float32), r"shape \(217088,\), need \(height, width\)"),
    (np.zeros((512, 424), dtype=np.float32), "512 x 424 pixels"),
    (np.zeros((424, 512), dtype=np.float16), "dtype float16, need uint16 .* or float32"),
    (np.asfortranarray(np.zeros((424, 512), dtype=np.float32)),
     r"float32 frame .* rows must be C-contiguous .* has \(4, 1696\)"),
    (np.zeros((424, 1024), dtype=np.float32)[:, ::2], r"rows must be C-contiguous .* has \(4096, 8\)"),
    (np.zeros((424, 512), dtype=np.float32)[::-1], r"rows must be C-contiguous .* has \(-2048, 4\)"),
    (np.frombuffer(bytearray(424 * 512 * 4 + 1), dtype=np.float32, count=424 * 512, offset=1).reshape(424, 512),
     "float32 frame is read in place and must be aligned"),
    ([[0, 1]], "numpy array"),
])
def test_bad_depth_frames_are_refused(depth, message):
    with pytest.raises(ValueError, match="process: depth: .*" + message):
        veer.ObstaclePipeline().process(depth, veer.CameraModel.kinect_v2(), veer.Pose())
    with pytest.raises(ValueError, match="learn_static: depth: .*" + message):
        veer.ObstaclePipeline().learn_static(depth, veer.CameraModel.kinect_v2(), veer.Pose())


def test_nan_in_depth_is_no_return_but_nan_elsewhere_is_refused():
    """NaN depths are missing returns (counted invalid, as uint16 zeros); a NaN or non-positive depth scale and a
    NaN camera pose are bad input."""
    camera = veer.CameraModel.kinect_v2()
    all_nan = np.full((424, 512), np.nan, dtype=np.float32)
    result = veer.ObstaclePipeline(open_cell_params()).process(all_nan, camera, veer.Pose())
    assert result.status == "no_valid_points" and result.counts["invalid"] == 424 * 512
    metres = metres_of(synthetic_depth())
    for scale in (np.nan, 0.0, -0.001, np.inf):
        with pytest.raises(ValueError, match="process: depth: metres_per_unit .* need a finite value > 0"):
            veer.ObstaclePipeline().process(metres, camera, veer.Pose(), metres_per_unit=scale)
    pose = np.eye(4)
    pose[0, 3] = np.nan
    with pytest.raises(ValueError, match="process: camera_pose: .*not finite"):
        veer.ObstaclePipeline().process(metres, camera, pose)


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
