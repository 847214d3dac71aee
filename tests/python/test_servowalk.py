"""The Python package against independent oracles: the same algorithms and control loop run
from C++ (model_reference, controller_reference), finite differences, and the command line's
own runs and campaigns."""

import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import servowalk as sw

SOURCE = os.environ["SERVOWALK_SOURCE_DIR"]
BINARY = os.environ["SERVOWALK_BINARY"]
ROBOT = os.path.join(SOURCE, "robots", "hrp4like", "module.yaml")
STAND = os.path.join(SOURCE, "scenarios", "stand.yaml")
REACH_AND_GAZE = os.path.join(SOURCE, "scenarios", "reach_and_gaze.yaml")
# Figures of a run that depend on the machine's speed, not on what the run did.
WALL_CLOCK = {"wall_time_s", "realtime_factor", "tick_us"}


@pytest.fixture(scope="module")
def robot():
    return sw.RobotModule(ROBOT)


def random_state(robot, seed):
    """A configuration off the half-sitting (every joint moved, the base turned) and a velocity."""
    rng = np.random.default_rng(seed)
    model = robot.model
    q = sw.half_sitting_on_floor(robot)
    q = sw.integrate(model, q, rng.uniform(-0.3, 0.3, model.nv))
    return q, rng.uniform(-1.0, 1.0, model.nv), rng.uniform(-2.0, 2.0, model.nv)


def test_the_installed_package_is_what_the_system_python_imports(tmp_path):
    env = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    found = subprocess.run(
        [sys.executable, "-c", "import servowalk; print(servowalk.__file__)"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=False)
    assert found.returncode == 0, found.stderr
    assert found.stdout.strip().startswith(os.environ["SERVOWALK_PYTHON_INSTALL_DIR"])


@pytest.mark.parametrize("seed", [1, 2])
def test_the_model_algorithms_return_what_cpp_computes(robot, tmp_path, seed):
    model = robot.model
    q, v, a = random_state(robot, seed)
    frame = model.frame_names[robot.right_hand]
    request = tmp_path / "request.json"
    request.write_text(json.dumps({"module": ROBOT, "q": q.tolist(), "v": v.tolist(),
                                   "a": a.tolist(), "frame": frame}))
    expected = json.loads(subprocess.run([os.environ["SERVOWALK_MODEL_REFERENCE"], str(request)],
                                         capture_output=True, text=True, check=True).stdout)
    data = sw.Data(model)
    sw.forward_kinematics(model, data, q, v)
    got = {
        "placement": sw.frame_placement(model, data, frame),
        "velocity": sw.frame_velocity(model, data, frame),
        "jacobian_local_world_aligned": sw.frame_jacobian(model, data, frame),
        "jacobian_local": sw.frame_jacobian(model, data, model.frame(frame), "local"),
        "M": sw.crba(model, data),
        "nle": sw.nonlinear_effects(model, data),
        "com": sw.center_of_mass(model, data),
        "J_com": data.J_com,
        "rnea": sw.rnea(model, data, q, v, a),
    }
    for name, value in got.items():
        reference = np.array(expected[name]).reshape(np.shape(value))
        np.testing.assert_allclose(value, reference, rtol=0, atol=1e-9, err_msg=name)
    assert np.allclose(data.M, data.M.T)


def rotation_log(R):
    """The rotation vector of R (small angles)."""
    return 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


def test_the_jacobians_are_the_derivatives_of_the_placement_and_com(robot):
    model = robot.model
    q, _, _ = random_state(robot, 3)
    data = sw.Data(model)
    frame = robot.right_hand
    sw.forward_kinematics(model, data, q)
    J = sw.frame_jacobian(model, data, frame)
    sw.center_of_mass(model, data)
    J_com = data.J_com.copy()
    eps = 1e-6
    for i in range(model.nv):
        step = np.zeros(model.nv)
        step[i] = eps
        placements, coms = [], []
        for sign in (1.0, -1.0):
            sw.forward_kinematics(model, data, sw.integrate(model, q, sign * step))
            placements.append(sw.frame_placement(model, data, frame))
            coms.append(sw.center_of_mass(model, data))
        dp = (placements[0][:3, 3] - placements[1][:3, 3]) / (2 * eps)
        dw = rotation_log(placements[0][:3, :3] @ placements[1][:3, :3].T) / (2 * eps)
        np.testing.assert_allclose(J[:3, i], dp, atol=1e-6, err_msg=f"linear, column {i}")
        np.testing.assert_allclose(J[3:, i], dw, atol=1e-6, err_msg=f"angular, column {i}")
        np.testing.assert_allclose(J_com[:, i], (coms[0] - coms[1]) / (2 * eps), atol=1e-6,
                                   err_msg=f"CoM, column {i}")


def test_bad_input_raises_errors_that_say_what_is_wrong(robot, tmp_path):
    model = robot.model
    data = sw.Data(model)
    with pytest.raises(ValueError, match="size"):
        sw.forward_kinematics(model, data, np.zeros(3))
    sw.forward_kinematics(model, data, sw.half_sitting_on_floor(robot))
    with pytest.raises(KeyError, match="no_such_frame"):
        sw.frame_placement(model, data, "no_such_frame")
    with pytest.raises(ValueError, match="reference"):
        sw.frame_jacobian(model, data, robot.torso, "world")
    with pytest.raises(sw.LoadError, match="missing.yaml"):
        sw.RobotModule(str(tmp_path / "missing.yaml"))
    with pytest.raises(sw.LoadError, match="durration"):
        sw.run_scenario(STAND, {"durration": 1.0}, out_dir=str(tmp_path / "bad"))
    bad = subprocess.run([sys.executable, "-m", "servowalk", "run", STAND, "--out",
                          str(tmp_path / "cli"), "--set", "durration=1"],
                         capture_output=True, text=True, check=False)
    assert bad.returncode == 2
    assert bad.stderr.count("\n") == 1 and "durration" in bad.stderr


def without_wall_clock(summary):
    return {key: value for key, value in summary.items() if key not in WALL_CLOCK}


def test_a_run_from_python_is_the_command_lines_run(tmp_path):
    overrides = {"duration": 1.0, "mode": "torque"}
    run = sw.run_scenario(STAND, overrides, out_dir=str(tmp_path / "python"))
    cli = tmp_path / "cli"
    code = subprocess.run([BINARY, "run", STAND, "--out", str(cli), "--set", "duration=1.0",
                           "--set", "mode=torque"], capture_output=True, check=False).returncode
    assert run.success and code == 0
    with open(cli / "summary.json", encoding="utf-8") as file:
        summary = json.load(file)
    assert list(run.summary) == list(summary)
    assert without_wall_clock(run.summary) == without_wall_clock(summary)
    assert run.summary["sim_time_s"] == pytest.approx(1.0)
    log = sw.read_log(str(cli / "log.csv"))
    assert list(run.log) == list(log)
    assert len(run.log["time"]) == run.summary["control_ticks"]
    for name, column in log.items():
        if name not in WALL_CLOCK:
            np.testing.assert_array_equal(run.log[name], column, err_msg=name)


# reach_and_gaze.yaml's target: its tagged face looks back at the robot (rpy 90, 0, -90 deg).
TARGET_POSITION = np.array([0.45, -0.08, 1.15])
R_WORLD_TARGET = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def test_a_run_without_a_log_returns_no_log_not_an_earlier_runs(tmp_path):
    out = str(tmp_path / "run")
    assert sw.run_scenario(STAND, {"duration": 0.2}, out_dir=out).log
    again = sw.run_scenario(STAND, {"duration": 0.2, "outputs.log": False}, out_dir=out)
    assert again.success and again.log == {}


def camera_sees(robot, data, camera, q, p_world_target, t):
    """What the made-up 33 Hz camera of controller_reference reports."""
    model = robot.model
    sw.forward_kinematics(model, data, q)
    X = sw.frame_placement(model, data, robot.camera)
    R, p = X[:3, :3], X[:3, 3]
    X_camera_target = np.eye(4)
    X_camera_target[:3, :3] = R.T @ R_WORLD_TARGET
    X_camera_target[:3, 3] = R.T @ (p_world_target - p)
    depth = X_camera_target[2, 3]
    normalised = X_camera_target[:2, 3] / depth
    pixel = camera.to_pixel(normalised)
    return sw.TargetObservation(visible=bool(depth > 0.05 and camera.in_image(pixel)), stamp=t,
                                pixel=pixel, normalised=normalised, depth=depth,
                                X_camera_target=X_camera_target)


def test_the_controller_stepped_from_python_commands_what_it_does_from_cpp(robot):
    seconds = 5.0
    overrides = ["perception.backend=ground_truth"]
    controller = sw.Controller(robot, scenario=REACH_AND_GAZE, overrides=overrides)
    model = robot.model
    data = sw.Data(model)
    camera = sw.PinholeCamera(robot)
    q = sw.half_sitting_on_floor(robot)
    v = np.zeros(model.nv)
    controller.reset(q, v, 0.0)
    dt = controller.dt
    seen = sw.TargetObservation()
    for k in range(int(round(seconds / dt))):
        t = k * dt
        if k % 6 == 0:
            s = min(t / 2.0, 1.0)
            target = TARGET_POSITION + np.array([0.0, 0.1 * s * s * (3.0 - 2.0 * s), 0.0])
            seen = camera_sees(robot, data, camera, q, target, t)
        command = controller.tick(q, v, t, seen)
        assert not command.fallback and np.all(np.isfinite(command.tau))
        v = v + dt * controller.acceleration
        q = sw.integrate(model, q, dt * v)
    reference = json.loads(subprocess.run(
        [os.environ["SERVOWALK_CONTROLLER_REFERENCE"], REACH_AND_GAZE, str(seconds)] + overrides,
        capture_output=True, text=True, check=True).stdout)
    np.testing.assert_allclose(command.q_desired, reference["q_desired"], atol=1e-9)
    np.testing.assert_allclose(command.tau, reference["tau"], atol=1e-6)
    np.testing.assert_allclose(q, reference["q"], atol=1e-9)
    # And it did its job: the gaze holds the target, now still, at the image centre.
    assert np.linalg.norm(controller.gaze_error) * camera.fx < 1.0
    assert controller.qp_failures == 0


def read_rows(path):
    with open(path, encoding="utf-8", newline="") as file:
        return list(csv.DictReader(file))


def test_a_campaign_from_python_is_the_command_lines_campaign(tmp_path):
    runs = [{"duration": 0.5}, {"duration": 0.7, "mode": "torque"}, ["duration=0.3"]]
    result = sw.run_campaign(STAND, runs, common={"outputs.log": False},
                             out_dir=str(tmp_path / "python"), jobs=2)
    assert result.runs == 3 and result.successes == 3
    np.testing.assert_array_equal(result.table["index"], [0, 1, 2])
    np.testing.assert_allclose(result.table["sim_time_s"], [0.5, 0.7, 0.3])
    assert list(result.table["overrides"]) == ["duration=0.5", "duration=0.7;mode=torque",
                                               "duration=0.3"]
    cli = tmp_path / "cli"
    subprocess.run([BINARY, "campaign", str(tmp_path / "python" / "campaign.yaml"), "--out",
                    str(cli), "--jobs", "2"], capture_output=True, check=True)
    python_rows = read_rows(tmp_path / "python" / "table-0-of-1.csv")
    cli_rows = read_rows(cli / "table-0-of-1.csv")
    assert len(python_rows) == len(cli_rows) == 3
    for ours, theirs in zip(python_rows, cli_rows):
        assert {k: v for k, v in ours.items() if k not in WALL_CLOCK} == \
            {k: v for k, v in theirs.items() if k not in WALL_CLOCK}
