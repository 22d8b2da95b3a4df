"""veer.distance and veer.distance_many against closed forms and against `veer distance` on the same shape files."""
import json

import numpy as np
import pytest

import veer

SEED = 20261221


def rotation_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def test_spheres_closed_form():
    a = veer.Sphere(0.25).at(veer.Pose())
    b = veer.Sphere(0.5).at(veer.Pose([2.0, 0.0, 0.0]))
    r = veer.distance(a, b)
    assert r.status == "separated"
    assert r.distance == pytest.approx(1.25, abs=1e-9)
    np.testing.assert_allclose(r.p_a, [0.25, 0, 0], atol=1e-9)
    np.testing.assert_allclose(r.p_b, [1.5, 0, 0], atol=1e-9)
    np.testing.assert_allclose(r.normal, [1, 0, 0], atol=1e-9)
    assert r.lower_bound <= r.distance <= r.upper_bound
    assert r.iterations >= 1


def test_penetrating_boxes_closed_form():
    a = veer.Box([0.2, 0.2, 0.2]).at(veer.Pose())
    b = veer.Box([0.2, 0.2, 0.2]).at(veer.Pose([0.15, 0, 0]))
    r = veer.distance(a, b)
    assert r.status == "penetrating"
    assert r.distance == pytest.approx(-0.05, abs=1e-9)


def test_margin_shifts_the_distance():
    a = veer.Capsule(0.05, 0.4).at(veer.Pose([0, 0, 1.0]))
    b = veer.Sphere(0.25).at(veer.Pose(), margin=0.1)
    # capsule segment ends at z = 0.8; ball radius 0.25 + margin 0.1 + capsule radius 0.05
    assert veer.distance(a, b).distance == pytest.approx(0.8 - 0.25 - 0.1 - 0.05, abs=1e-9)


SHAPE_FILES = {
    "sphere_a": {"type": "sphere", "radius": 0.25},
    "cube": {"type": "convex", "points": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1],
                                          [0, 1, 1], [1, 1, 1], [0.5, 0.5, 0.5]]},
    "arm_lying": {"type": "cylinder", "radius": 0.1, "length": 0.5,
                  "pose": {"position": [0.5, 0.5, 1.5], "rotation": [0.7071068, 0, 0, 0.7071068]}},
    "capsule": {"type": "capsule", "radius": 0.05, "length": 0.4, "pose": {"position": [0.3, 0.1, 1.0],
                                                                           "rotation": [0, 0.6, 0, 0.8]}},
    "box": {"type": "box", "size": [0.3, 0.2, 0.1], "pose": {"position": [0.4, 0.4, -0.3]}, "margin": 0.02},
}


def placed(spec):
    kind = spec["type"]
    shape = {"sphere": lambda: veer.Sphere(spec["radius"]),
             "capsule": lambda: veer.Capsule(spec["radius"], spec["length"]),
             "cylinder": lambda: veer.Cylinder(spec["radius"], spec["length"]),
             "box": lambda: veer.Box(spec["size"]),
             "convex": lambda: veer.Convex(np.array(spec["points"], dtype=float))}[kind]()
    pose = spec.get("pose", {})
    return shape.at(veer.Pose(pose.get("position", [0, 0, 0]), pose.get("rotation", [0, 0, 0, 1])),
                    spec.get("margin", 0.0))


@pytest.mark.parametrize("pair", [("cube", "arm_lying"), ("capsule", "sphere_a"), ("box", "cube"),
                                  ("arm_lying", "capsule"), ("cube", "capsule")])
def test_same_answer_as_the_cli(pair, tmp_path, cli):
    files = []
    for name in pair:
        path = tmp_path / f"{name}.json"
        path.write_text(json.dumps(SHAPE_FILES[name]))
        files.append(path)
    expected = cli("distance", *files)
    r = veer.distance(placed(SHAPE_FILES[pair[0]]), placed(SHAPE_FILES[pair[1]]))
    assert r.status == expected["status"]
    assert r.distance == pytest.approx(expected["distance"], abs=1e-12)
    np.testing.assert_allclose(r.p_a, expected["point_a"], atol=1e-12)
    np.testing.assert_allclose(r.p_b, expected["point_b"], atol=1e-12)
    assert r.iterations + r.penetration_iterations == expected["iterations"]  # the tool prints their sum


def random_poses(rng, n, spread):
    poses = np.tile(np.eye(4), (n, 1, 1))
    for i in range(n):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        poses[i] = veer.Pose(rng.uniform(-spread, spread, 3), q).matrix
    return poses


def test_distance_many_matches_distance_pair_by_pair():
    rng = np.random.default_rng(SEED)
    a = veer.Convex(rng.normal(size=(40, 3)) * 0.2)
    b = veer.Cylinder(0.1, 0.5)
    poses_a, poses_b = random_poses(rng, 200, 0.3), random_poses(rng, 200, 0.8)
    many = veer.distance_many(a, b, poses_a, poses_b, margin_b=0.01, warm_start=False)
    for i in range(200):
        r = veer.distance(a.at(veer.Pose.from_matrix(poses_a[i])), b.at(veer.Pose.from_matrix(poses_b[i]), 0.01))
        assert many["distance"][i] == r.distance, f"seed {SEED}, pair {i}"
        assert veer.DISTANCE_STATUS[many["status"][i]] == r.status
        np.testing.assert_array_equal(many["p_a"][i], r.p_a)
        np.testing.assert_array_equal(many["normal"][i], r.normal)
        assert many["iterations"][i] == r.iterations


def test_distance_many_warm_start_and_quaternion_poses_agree():
    rng = np.random.default_rng(SEED + 1)
    a, b = veer.Capsule(0.05, 0.3), veer.Box([0.2, 0.3, 0.4])
    n = 100
    # A smooth sweep of poses as (N, 7) [x, y, z, qx, qy, qz, qw] and the same as 4x4 matrices.
    angles = np.linspace(0, np.pi, n)
    seven = np.zeros((n, 7))
    seven[:, 0] = np.linspace(-0.5, 0.5, n)
    seven[:, 2] = 0.4
    seven[:, 5], seven[:, 6] = np.sin(angles / 2), np.cos(angles / 2)
    matrices = np.array([veer.Pose(s[:3], s[3:]).matrix for s in seven])
    cold = veer.distance_many(a, b, seven, np.eye(4), warm_start=False)
    warm = veer.distance_many(a, b, matrices, np.eye(4), warm_start=True)
    np.testing.assert_allclose(warm["distance"], cold["distance"], atol=1e-8, err_msg=f"seed {SEED + 1}")
    assert rng is not None


def test_cache_warm_starts_a_pair():
    cache = veer.DistanceCache()
    a = veer.Cylinder(0.1, 0.5).at(veer.Pose())
    b = veer.Sphere(0.2).at(veer.Pose([1.0, 0.2, 0.1]))
    cold = veer.distance(a, b)
    first = veer.distance(a, b, cache)
    assert cache.count >= 1
    b.pose = veer.Pose([1.001, 0.2, 0.1])
    warm = veer.distance(a, b, cache)
    assert first.distance == cold.distance
    assert warm.distance == pytest.approx(veer.distance(a, b).distance, abs=1e-9)


def test_pose_round_trips():
    m = np.eye(4)
    m[:3, :3] = rotation_z(0.3)
    m[:3, 3] = [1, 2, 3]
    pose = veer.Pose.from_matrix(m)
    np.testing.assert_allclose(pose.matrix, m, atol=1e-15)
    np.testing.assert_allclose(veer.Pose(pose.position, pose.quaternion).matrix, m, atol=1e-12)
    np.testing.assert_allclose((pose * pose.inverse()).matrix, np.eye(4), atol=1e-12)
    np.testing.assert_allclose(pose.transform([1, 0, 0]), m[:3, :3] @ [1, 0, 0] + m[:3, 3])


def test_convex_is_the_hull():
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    shape = veer.Convex(np.vstack([cube, [[0.5, 0.5, 0.5]]]))
    assert shape.type == "convex"
    assert sorted(map(tuple, shape.vertices)) == sorted(map(tuple, cube))
    assert shape.vertices.flags.writeable is False
    assert shape.triangles.shape == (12, 3)


@pytest.mark.parametrize("make, message", [
    (lambda: veer.Sphere(-1.0), "radius"),
    (lambda: veer.Cylinder(0.1, float("nan")), "length"),
    (lambda: veer.Box([0.1, 0.0, 0.1]), "size"),
    (lambda: veer.Convex(np.zeros((4, 2))), "(N, 3)"),
    (lambda: veer.Convex(np.zeros((4, 3), dtype=np.float32)), "dtype float32, need float64"),
    (lambda: veer.Convex(np.array([[0, 0, 0], [1, np.nan, 0.0]])), "not finite"),
    (lambda: veer.Pose([0, 0, 0], [0, 0, 0, 2.0]), "norm 2"),
    (lambda: veer.Pose([0, 0, np.inf]), "not finite"),
    (lambda: veer.Pose.from_matrix(np.diag([1.0, 2.0, 1.0, 1.0])), "orthonormal"),
    (lambda: veer.Pose.from_matrix(np.eye(3)), "need (4, 4)"),
    (lambda: veer.Sphere(1.0).at(np.eye(4), margin=-0.1), "margin"),
])
def test_bad_input_is_refused(make, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        make()


@pytest.mark.parametrize("poses, message", [
    (np.zeros((5, 4, 4), dtype=np.float32), "poses_b: dtype float32, need float64"),
    (np.zeros((5, 3, 3)), "poses_b: need an"),
    (np.tile([0, 0, 0, 0, 0, 0, 1.5], (3, 1)), r"poses_b\[0\]: quaternion"),
    (np.array([np.eye(4), np.diag([1, 1, 1, 0.0])]), r"poses_b\[1\]: last row"),
    (np.array([np.eye(4), np.eye(4), np.full((4, 4), np.nan)]), r"poses_b\[2\]: pose is not finite"),
])
def test_distance_many_refuses_bad_poses(poses, message):
    with pytest.raises(ValueError, match=message):
        veer.distance_many(veer.Sphere(0.1), veer.Sphere(0.1), np.eye(4), poses)


def test_distance_many_checks_poses_by_the_library_rule():
    """distance_many's own pass over the poses accepts and refuses the rotations Pose.from_matrix does (the
    library's geometry::validate): off unit length, a reflection, and rounding just inside the tolerance."""
    turned = veer.Pose([0.3, 0.0, 0.0], [0.0, 0.0, np.sin(0.2), np.cos(0.2)]).matrix
    cases = [np.diag([1.0, 1.0, 1.001, 1.0]), np.diag([1.0, 1.0, -1.0, 1.0]), turned + 1e-9 * np.eye(4) * [1, 1, 1, 0],
             turned + 1e-5 * np.eye(4) * [1, 1, 1, 0]]
    verdicts = []
    for m in cases:
        try:
            veer.Pose.from_matrix(m)
            library = True
        except ValueError:
            library = False
        try:
            veer.distance_many(veer.Sphere(0.1), veer.Sphere(0.1), np.eye(4), np.array([np.eye(4), m]))
            many = True
        except ValueError as e:
            assert "poses_b[1]: pose rotation is not a rotation" in str(e)
            many = False
        assert many == library, m
        verdicts.append(many)
    assert verdicts == [False, False, True, False]


def test_distance_many_writes_into_out():
    """out= reuses the arrays of an earlier call: the same objects come back holding a fresh call's answer."""
    poses = np.array([veer.Pose([x, 0.05, 0.0]).matrix for x in np.linspace(0.5, 0.1, 20)])
    a, b = veer.Cylinder(0.06, 0.35), veer.Box([0.2, 0.3, 0.4])
    fresh = veer.distance_many(a, b, np.eye(4), poses)
    out = veer.distance_many(a, b, np.eye(4), poses[::-1].copy())
    arrays = {k: id(v) for k, v in out.items()}
    again = veer.distance_many(a, b, np.eye(4), poses, out=out)
    assert {k: id(v) for k, v in again.items()} == arrays
    for key, value in fresh.items():
        np.testing.assert_array_equal(again[key], value)
    with pytest.raises(ValueError, match=r"out\['distance'\]: need a writeable C-contiguous array of shape \(19,\)"):
        veer.distance_many(a, b, np.eye(4), poses[:19], out=out)
    with pytest.raises(ValueError, match="out: need the dict of an earlier distance_many call"):
        veer.distance_many(a, b, np.eye(4), poses, out={"distance": out["distance"]})
    bad = dict(out, status=out["status"].astype(np.int64))
    with pytest.raises(ValueError, match=r"out\['status'\]: dtype int64, need uint8"):
        veer.distance_many(a, b, np.eye(4), poses, out=bad)


def test_distance_many_refuses_mismatched_counts():
    with pytest.raises(ValueError, match="poses_a has 2 poses, poses_b 3"):
        veer.distance_many(veer.Sphere(0.1), veer.Sphere(0.1), np.tile(np.eye(4), (2, 1, 1)),
                           np.tile(np.eye(4), (3, 1, 1)))
