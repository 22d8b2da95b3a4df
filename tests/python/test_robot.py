"""Robot models and forward kinematics against `veer robot-info` on the same configuration."""
import numpy as np
import pytest

import veer

SEED = 7


def quaternion_matrix(xyzw):
    return veer.Pose([0, 0, 0], xyzw).matrix[:3, :3]


def assert_same_model(model, q, expected):
    assert model.name == expected["name"] and model.dof == expected["dof"]
    assert model.link_names == [link["name"] for link in expected["links"]]
    assert model.within_limits(q) == expected["within_limits"]
    poses = model.fk(q)
    assert poses.shape == (len(expected["links"]), 4, 4)
    shape_poses, k = model.shape_poses(q), 0
    for i, link in enumerate(expected["links"]):
        np.testing.assert_allclose(poses[i, :3, 3], link["X_WL"]["xyz"], atol=1e-12)
        np.testing.assert_allclose(poses[i, :3, :3], quaternion_matrix(link["X_WL"]["quat_xyzw"]), atol=1e-12)
        for shape in link["shapes"]:
            ours = model.shapes[k]
            assert ours.link == i and ours.shape.type == shape["type"] and ours.source == shape["source"]
            assert ours.padding == shape["padding"]
            assert ours.shape.radius == shape.get("radius") and ours.shape.length == shape.get("length")
            np.testing.assert_allclose(ours.pose.position, shape["xyz"], atol=1e-12)
            np.testing.assert_allclose(shape_poses[k], poses[i] @ ours.pose.matrix, atol=1e-12)
            k += 1
    assert k == len(model.shapes)


@pytest.mark.parametrize("arm", ["left", "right"])
def test_builtin_baxter_matches_the_cli(arm, cli):
    q = np.random.default_rng(SEED).uniform(-1.0, 1.0, 7)
    expected = cli("robot-info", "--builtin", f"baxter_{arm}", "--padding", "0.02", "--q", ",".join(map(repr, q)))
    assert_same_model(veer.baxter(arm, padding=0.02), q, expected)
    assert veer.builtin_robot(f"baxter_{arm}", padding=0.02).fk(q).tolist() == veer.baxter(arm, padding=0.02).fk(q).tolist()


def test_urdf_chain_matches_the_cli_and_the_builtin_arm(shared_data, cli):
    urdf = shared_data / "robots" / "baxter.urdf"
    q = np.random.default_rng(SEED + 1).uniform(-1.0, 1.0, 7)
    expected = cli("robot-info", "--urdf", urdf, "--base", "base", "--tip", "left_hand", "--q", ",".join(map(repr, q)))
    model = veer.load_urdf(urdf, "base", "left_hand")
    assert_same_model(model, q, expected)
    # baxter.hpp: the built-in chain is identical to base -> left_hand of baxter.urdf.
    np.testing.assert_allclose(model.fk(q), veer.baxter("left").fk(q), atol=1e-9)


def test_link_shapes_are_placed_at_the_shape_poses():
    model = veer.baxter("left", collision="coarse", padding=0.03)
    q = np.full(7, 0.2)
    placed = model.link_shapes(q, padded=True)
    assert len(placed) == len(model.shapes) == 3
    for p, pose, shape in zip(placed, model.shape_poses(q), model.shapes):
        np.testing.assert_array_equal(p.pose.matrix, pose)
        assert p.margin == shape.padding == 0.03
    assert all(p.margin == 0 for p in model.link_shapes(q))


@pytest.mark.parametrize("q, message", [
    (np.zeros(6), "6 values, the chain baxter_left_arm has 7"),
    (np.array([0, 0, 0, np.nan, 0, 0, 0.0]), "element 3 is not finite"),
    (np.zeros(7, dtype=np.float32), "dtype float32, need float64"),
    (np.zeros((7, 1)), "1-D"),
])
def test_bad_configurations_are_refused(q, message):
    with pytest.raises(ValueError, match=message):
        veer.baxter().fk(q)


def test_bad_models_are_refused(repo, tmp_path):
    with pytest.raises(ValueError, match="bad_loop.urdf"):
        veer.load_urdf(repo / "data" / "robots" / "test" / "bad_loop.urdf", "base", "tip")
    with pytest.raises(ValueError, match="unknown robot 'ur5'"):
        veer.builtin_robot("ur5")
    with pytest.raises(ValueError, match="arm 'middle'"):
        veer.baxter("middle")
    with pytest.raises(ValueError, match="padding"):
        veer.baxter(padding=-1.0)
