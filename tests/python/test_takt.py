"""The Python module against the `takt` command on the same inputs: equal numbers, numpy arrays of
the right shape and dtype, takt's errors as Python exceptions."""
import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import takt

TAKT = str(Path(os.environ["TAKT"]).resolve())
EXAMPLES = Path(os.environ["EXAMPLES"]).resolve()
PROFILES = ["cubic_linear", "quintic_cubic_linear", "cubic_rotational", "scurve_cubic_linear",
            "time_optimal_linear", "trapezoid_linear", "zvd_cubic_linear"]


def command(*args):
    return subprocess.run([TAKT, *map(str, args)], check=True, capture_output=True, text=True).stdout


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in row] for row in rows[1:]])


@pytest.mark.parametrize("name", PROFILES)
def test_metrics_are_the_commands(name):
    spec = EXAMPLES / f"{name}.toml"
    assert takt.Profile.from_file(str(spec)).metrics() == json.loads(command("evaluate", spec))


@pytest.mark.parametrize("name", PROFILES)
def test_samples_are_the_commands_rows(name, tmp_path):
    spec = EXAMPLES / f"{name}.toml"
    profile = takt.Profile.from_file(str(spec))
    array = profile.sample(2000.0)
    command("sample", spec, "--rate", 2000, "--out", tmp_path / "m.csv")
    header, rows = read_csv(tmp_path / "m.csv")
    assert header == ["t", "position", "velocity", "acceleration", "jerk"]
    assert array.dtype == np.float64 and array.shape == rows.shape and array.shape[1] == 5
    np.testing.assert_array_equal(array, rows)  # the CSV's numbers round-trip: equal, not close
    assert array[-1, 0] == profile.duration and array[-1, 1] == profile.distance
    # at(t) is random access (sample() runs warm-started in time order): equal within the stated
    # precision (docs/valid-ranges.md), relative to each column's scale.
    scale = np.max(np.abs(array[:, 1:]), axis=0)
    for row in array[:: max(1, len(array) // 50)]:
        assert np.all(np.abs(np.array(profile.at(row[0])) - row[1:]) <= 1e-11 * scale)


def test_keyword_profiles_equal_their_spec_files():
    table9 = takt.bezier(distance=680.0, velocity=748.9721,
                         accel={"degree": 5, "time": 0.4554, "ratios": [0.16, 0.24, 0.44]},
                         decel={"degree": 3, "time": 0.7890, "ratios": [0.3972]})
    pairs = [
        (table9, "quintic_cubic_linear"),
        (takt.scurve(distance=680.0, velocity=647.8219, accel={"time": 1.0469, "jerk_fraction": 0.6667}),
         "scurve_cubic_linear"),
        (takt.time_optimal(distance=680.0, velocity=800.0, acceleration=1709.0, deceleration=1689.0,
                           jerk=20000.0), "time_optimal_linear"),
        (takt.trapezoid(distance=680.0, velocity=800.0, acceleration=1709.0, deceleration=1689.0),
         "trapezoid_linear"),
        (takt.bezier(distance=680.0, velocity=647.8219, accel={"degree": 3, "time": 1.0469, "ratios": [0.4032]},
                     shaper={"kind": "zvd", "frequency": 12.1, "damping": 0.02}), "zvd_cubic_linear"),
    ]
    for profile, name in pairs:
        spec = takt.Profile.from_file(str(EXAMPLES / f"{name}.toml"))
        assert profile.kind == spec.kind
        np.testing.assert_array_equal(profile.sample(1000.0), spec.sample(1000.0))
    # Independent figure: T = x1 + S/x2 for a symmetric Bezier profile.
    cubic = takt.bezier(distance=680.0, velocity=647.8219, accel={"degree": 3, "time": 1.0469, "ratios": [0.4032]})
    assert math.isclose(cubic.duration, 1.0469 + 680.0 / 647.8219, rel_tol=1e-15)


def test_design_is_the_commands(tmp_path):
    text = (EXAMPLES / "design_cubic_linear.toml").read_text().replace("generations = 250", "generations = 40")
    spec = tmp_path / "design.toml"
    spec.write_text(text)
    design = takt.design(str(spec))
    subprocess.run([TAKT, "design", spec, "--out", tmp_path / "out"], check=True, capture_output=True)
    header, rows = read_csv(tmp_path / "out" / "pareto.csv")
    assert design.columns == header
    assert design.front.dtype == np.float64 and design.front.shape == rows.shape
    np.testing.assert_array_equal(design.front, rows)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    metrics = design.knee.metrics()
    assert metrics == {key: summary["knee"][key] for key in metrics}  # the summary adds settling_time
    predicted = takt.move_and_settle(design.knee)
    assert predicted["settling_time"] == summary["knee"]["settling_time"]
    assert predicted["move_and_settle"] == pytest.approx(predicted["travel_time"] + predicted["settling_time"])
    assert design.knee_index == summary["knee_index"] and design.hypervolume == summary["hypervolume"]
    assert design.knee.to_spec().startswith("kind = \"bezier\"")


def test_a_shaped_design_and_a_general_shaper_are_the_commands(tmp_path):
    text = (EXAMPLES / "design_shaped.toml").read_text()
    text = text.replace("generations = 150", "generations = 10").replace("population = 100", "population = 24")
    text = text.replace('robot = "robot_3s_window.toml"', f'robot = "{EXAMPLES / "robot_3s_window.toml"}"')
    spec = tmp_path / "shaped.toml"
    spec.write_text(text)
    design = takt.design(str(spec))
    subprocess.run([TAKT, "design", spec, "--out", tmp_path / "out"], check=True, capture_output=True)
    best = takt.Profile.from_file(str(tmp_path / "out" / "best.toml"))
    np.testing.assert_array_equal(design.best.sample(1000.0), best.sample(1000.0))
    # A general shaper by keyword: the same profile as its spec file, peaks of the shaped profile.
    period = 1.0 / 12.1
    keyword = takt.trapezoid(distance=680.0, velocity=800.0, acceleration=1709.0,
                             shaper={"kind": "impulses", "times": [0.0, period / 6, period / 3],
                                     "amplitudes": [1.0, -1.0, 1.0]})
    (tmp_path / "um.toml").write_text(
        'kind = "trapezoid"\ndistance = 680.0\n[limits]\nvelocity = 800.0\nacceleration = 1709.0\n'
        f'[shaper]\nkind = "impulses"\ntimes = [0.0, {period / 6!r}, {period / 3!r}]\namplitudes = [1.0, -1.0, 1.0]\n')
    np.testing.assert_array_equal(keyword.sample(1000.0), takt.Profile.from_file(str(tmp_path / "um.toml")).sample(1000.0))
    assert keyword.metrics()["shaper"]["amplitudes"] == [1.0, -1.0, 1.0]


def test_simulate_and_ilc_are_the_commands(tmp_path):
    spec = EXAMPLES / "cubic_linear.toml"
    profile = takt.Profile.from_file(str(spec))
    assert takt.simulate(profile) == json.loads(command("simulate", spec))
    robot = EXAMPLES / "robot.toml"
    result = takt.simulate(profile, str(robot), timeseries=True)
    assert result["settling_time"] == json.loads(command("simulate", spec, "--robot", robot))["settling_time"]
    series = result["timeseries"]
    assert series.dtype == np.float64 and series.ndim == 2 and series.shape[1] == 6
    learned = takt.ilc(profile, iterations=2)
    command("ilc", spec, "--iterations", 2, "--out", tmp_path / "ilc")
    reference = json.loads((tmp_path / "ilc" / "ilc.json").read_text())
    assert [i["rms_error"] for i in learned["iterations"]] == [i["rms_error"] for i in reference["iterations"]]
    assert learned["input"].dtype == np.float64 and learned["input"].ndim == 1


def test_slip_limits_follow_eq6_and_eq12_13():
    g = 9806.65
    assert takt.slip_limits(friction_coefficient=0.21)["acceleration"] == pytest.approx(0.21 * g / 1.2, rel=1e-15)
    tilted = takt.slip_limits(friction_coefficient=0.21, tilt_accel_deg=0.03711, tilt_decel_deg=0.07433,
                              wafer_mass=0.128)
    t1, t2, mu = math.radians(0.03711), math.radians(0.07433), 0.21
    assert tilted["acceleration"] == pytest.approx(
        g * (math.sin(t1) + mu * math.cos(t1)) / (math.cos(t1) - mu * math.sin(t1)) / 1.2, rel=1e-12)
    assert tilted["deceleration"] == pytest.approx(
        g * (mu * math.cos(t2) - math.sin(t2)) / (math.cos(t2) + mu * math.sin(t2)) / 1.2, rel=1e-12)


def test_errors_are_python_exceptions_with_takts_message(tmp_path):
    with pytest.raises(takt.InputError, match=r"distance must be a finite number in \[1e-06, 1e\+06\]"):
        takt.bezier(distance=-1.0, velocity=1.0, accel={"degree": 3, "time": 0.5, "ratios": [0.4]})
    assert issubclass(takt.InputError, ValueError)
    with pytest.raises(takt.InputError, match="unknown key 'accel.colour'"):
        takt.bezier(distance=1.0, velocity=1.0, accel={"degree": 3, "time": 0.5, "ratios": [0.4], "colour": 1})
    with pytest.raises(takt.InputError, match="accel.degree must be an odd integer"):
        takt.bezier(distance=1.0, velocity=1.0, accel={"degree": 4, "time": 0.5, "ratios": [0.4, 0.5]})
    bad = tmp_path / "bad.toml"
    bad.write_text("kind = \"bezier\"\ndistance = 1.0\n")
    with pytest.raises(takt.InputError, match="bad.toml"):
        takt.Profile.from_file(str(bad))
    with pytest.raises(takt.InputError, match="cannot open"):
        takt.simulate(takt.Profile.from_file(str(EXAMPLES / "cubic_linear.toml")), str(tmp_path / "none.toml"))
    with pytest.raises(TypeError):
        takt.bezier(680.0, 700.0, {"degree": 3, "time": 1.0, "ratios": [0.4]})  # keywords only


@pytest.mark.parametrize("script", ["design_and_plot.py", "compare_profiles.py"])
def test_the_example_scripts_run(script, tmp_path):
    out = tmp_path / "figure.png"
    env = dict(os.environ, MPLCONFIGDIR=str(tmp_path), PYTHONPATH=str(Path(takt.__file__).parent.parent))
    subprocess.run([sys.executable, str(EXAMPLES / "python" / script), str(out)], check=True, capture_output=True,
                   env=env, cwd=tmp_path)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


MOVE_COLUMNS = ["t", "r", "theta", "z", "r_velocity", "theta_velocity", "z_velocity", "r_acceleration",
                "theta_acceleration", "z_acceleration", "wafer_x", "wafer_y", "wafer_acceleration", "slip_margin"]


def test_a_move_is_the_commands(tmp_path):
    spec = EXAMPLES / "move.toml"
    move = takt.move(str(spec))
    assert move.metrics() == json.loads(command("evaluate", spec))
    command("sample", spec, "--rate", 1000, "--out", tmp_path / "m.csv")
    header, rows = read_csv(tmp_path / "m.csv")
    array = move.sample(1000.0)
    assert header == MOVE_COLUMNS
    assert array.dtype == np.float64 and array.shape == rows.shape
    np.testing.assert_array_equal(array, rows)
    state = move.at(0.5)
    assert list(state) == MOVE_COLUMNS[1:]
    assert state["r"] == array[500, 1] and state["wafer_acceleration"] == array[500, 12]
    assert move.duration == array[-1, 0] and move.target == {"r": 350.0, "theta": 1.5707963267948966, "z": 8.0}


def test_a_move_from_a_dict_equals_its_file():
    as_dict = {
        "kind": "move", "sync": "phase",
        "start": {"r": 660.0, "theta": 0.0}, "target": {"r": 350.0, "theta": 1.0},
        "wafer": {"friction_coefficient": 0.3},
        "axis": {"r": {"kind": "time-optimal", "limits": {"velocity": 800, "acceleration": 3000, "jerk": 30000}},
                 "theta": {"kind": "time-optimal", "limits": {"velocity": 3, "acceleration": 8, "jerk": 80}}},
    }
    move = takt.move(as_dict)
    assert move.sync == "phase"
    metrics = move.metrics()
    assert metrics["friction_coefficient"] == 0.3
    assert metrics["axes"]["z"]["distance"] == 0.0
    with pytest.raises(takt.InputError, match="axis.r.speed"):
        takt.move({**as_dict, "axis": {**as_dict["axis"], "r": {**as_dict["axis"]["r"], "speed": 1}}})
    with pytest.raises(takt.InputError, match="start.r"):
        takt.move({**as_dict, "start": {"r": -1.0}})


def test_a_move_design_is_the_commands(tmp_path):
    spec = tmp_path / "d.toml"
    spec.write_text((EXAMPLES / "move_design.toml").read_text() + "generations = 40\n")
    command("design", spec, "--out", tmp_path / "out")
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    design = takt.design(str(spec))
    for key in ["travel_time", "sequential_time", "synchronized_time", "saving_percent", "min_slip_margin",
                "evaluations", "seed"]:
        assert design[key] == summary[key], key
    assert design["best"].duration == summary["travel_time"]
    assert design["best_spec"] == "".join((tmp_path / "out" / "best.toml").read_text().splitlines(True)[1:])


QUICK = ["--population", "12", "--generations", "15", "--threads", "2"]


def test_a_transfer_is_the_commands(tmp_path):
    command("transfer", EXAMPLES / "cell.toml", "--from", "foup", "--to", "aligner", "--out", tmp_path / "t", *QUICK)
    summary = json.loads((tmp_path / "t" / "summary.json").read_text())
    result = takt.transfer(str(EXAMPLES / "cell.toml"), "foup", "aligner", population=12, generations=15, threads=1)
    for key in ["transfer_time", "sequential_time", "saving_percent", "travel_time", "settling_time",
                "min_slip_margin", "peak_wafer_acceleration", "keep_out_ok", "retract_radius"]:
        assert result[key] == summary[key], key
    with open(tmp_path / "t" / "trajectory.csv") as f:
        header = f.readline().strip().split(",")
        rows = np.loadtxt(f, delimiter=",")
    assert header == MOVE_COLUMNS
    assert result["trajectory"].shape == rows.shape
    np.testing.assert_array_equal(result["trajectory"], rows)
    assert result["path_spec"] == "".join((tmp_path / "t" / "transfer.toml").read_text().splitlines(True)[1:])


def test_a_cycle_from_a_dict_counts_wafers_per_hour():
    import tomllib
    cell = tomllib.loads((EXAMPLES / "cell.toml").read_text())
    cycle = takt.cycle(cell, ["foup", "aligner", "foup"], population=12, generations=10)
    assert cycle["wafers_per_hour"] == pytest.approx(3600.0 / cycle["cycle_time"], rel=1e-12)
    assert sum(leg["transfer_time"] for leg in cycle["legs"]) == pytest.approx(cycle["robot_cycle_time"], rel=1e-12)
    assert cycle["trajectory"].shape[1] == 14
    assert cycle["trajectory"][-1, 0] == pytest.approx(cycle["robot_cycle_time"], rel=1e-12)
    with pytest.raises(takt.InputError, match="station\\[0\\].clearance"):
        takt.cycle({**cell, "station": [{**cell["station"][0], "clearance": 900.0}] + cell["station"][1:]},
                   ["foup", "aligner", "foup"])
    with pytest.raises(takt.InputError, match="--route"):
        takt.cycle(cell, ["foup", "attic"])
    # The gantt's robot rows are the legs (waits between), filling the period.
    robot = [g for g in cycle["gantt"] if g["resource"] == "robot"]
    assert sum(g["end"] - g["start"] for g in robot) == pytest.approx(cycle["period_time"], rel=1e-12)
    assert [g["activity"] for g in robot if g["activity"] != "wait"] == [leg["kind"] for leg in cycle["legs"]]
    assert takt.cycle(cell, ["foup", "aligner", "foup"], population=12, generations=10,
                      sequence="auto")["sequence"] == "backward"
    with pytest.raises(takt.InputError, match="sequence"):
        takt.cycle(cell, ["foup", "aligner", "foup"], sequence="swap")


def test_a_swap_from_a_dict_has_both_blades_columns(tmp_path):
    import tomllib
    cell = tomllib.loads((EXAMPLES / "cluster.toml").read_text())
    swap = takt.swap(cell, "pm1", population=8, generations=4)
    assert swap["keep_out_ok"] and swap["swap_time"] <= swap["sequential_time"]
    assert swap["trajectory"].shape[1] == 17
    assert swap["trajectory"][-1, 0] == pytest.approx(swap["swap_time"], rel=1e-12)
    assert swap["trajectory"][-1, 2] == pytest.approx(cell["station"][2]["clearance"], rel=1e-12)  # r_B
    assert "[[axis.r_A.segment]]" in swap["path_spec"]
    with pytest.raises(takt.InputError, match="two blades"):
        takt.swap(tomllib.loads((EXAMPLES / "cell.toml").read_text()), "chamber")
    # The swap sequence's cycle: both blades' columns, the robot swapping and carrying by turns.
    cell["robot"]["rate"] = 1000.0
    cycle = takt.cycle(cell, ["foup", "aligner", "etch", "cool", "foup"], sequence="swap", population=8,
                       generations=4)
    assert cycle["sequence"] == "swap" and cycle["blades"] == 2
    assert cycle["trajectory"].shape[1] == 17
    assert [leg["kind"] for leg in cycle["legs"]] == ["swap", "carry"] * 8
    robot = [g["activity"] for g in cycle["gantt"] if g["resource"] == "robot" and g["activity"] != "wait"]
    assert set(robot) == {"swap", "carry"}
    # Its lot: picks alone fill the tool, places alone drain it, every wafer back in order.
    lot = takt.lot(cell, ["foup", "aligner", "etch", "cool", "foup"], wafers=3, sequence="swap", population=8,
                   generations=4)
    assert lot["sequence"] == "swap" and [w["wafer"] for w in lot["wafers"]] == [1, 2, 3]
    assert lot["legs"][0]["half"] == "pick" and lot["legs"][-1]["half"] == "place"
    assert lot["makespan"] == pytest.approx(lot["wafers"][-1]["end"], rel=1e-12)


def test_a_lot_brings_every_wafer_back_in_order():
    import tomllib
    cell = tomllib.loads((EXAMPLES / "cell.toml").read_text())
    lot = takt.lot(cell, ["foup", "aligner", "foup"], wafers=4, population=8, generations=4)
    assert [w["wafer"] for w in lot["wafers"]] == [1, 2, 3, 4]
    assert lot["makespan"] == pytest.approx(lot["wafers"][-1]["end"], rel=1e-12)
    assert lot["wafers_per_hour"] == pytest.approx(3600.0 * 4 / lot["makespan"], rel=1e-12)
    assert all(a["start"] < b["start"] and a["end"] < b["end"] for a, b in zip(lot["wafers"], lot["wafers"][1:]))
    aligner = [g for g in lot["gantt"] if g["resource"] == "aligner" and g["activity"] == "process"]
    assert [g["wafer"] for g in aligner] == [1, 2, 3, 4]
    with pytest.raises(takt.InputError, match="--wafers"):
        takt.lot(cell, ["foup", "aligner", "foup"], wafers=0)


def test_the_kinematics_of_a_frog_leg_cell_are_its_linkage_and_the_commands_columns(tmp_path):
    import tomllib
    frog = EXAMPLES / "cell_frogleg.toml"
    k = takt.kinematics(str(frog))
    assert k.kind == "frog-leg"
    assert k.reach == pytest.approx(100.0 + 640.0 * math.cos(0.1), rel=1e-14)
    # Equal links and no pin offset: r = c + 2L·cos β, β half the motors' difference, θ their mean.
    q1, q2 = k.inverse(500.0, 0.7)
    assert (q1 + q2) / 2 == pytest.approx(0.7, abs=1e-14)
    assert 100.0 + 640.0 * math.cos((q1 - q2) / 2) == pytest.approx(500.0, rel=1e-14)
    assert k.forward(q1, q2) == pytest.approx((500.0, 0.7), rel=1e-14)
    assert np.array(k.jacobian(q1, q2)).shape == (2, 2)
    cell = tomllib.loads(frog.read_text())
    assert takt.kinematics(cell).reach == k.reach
    assert takt.kinematics(str(EXAMPLES / "cell.toml")).kind == "polar"
    with pytest.raises(takt.InputError, match="beyond the arm's reach"):
        k.inverse(800.0, 0.0)
    # A transfer on the frog-leg keeps its motors; the references bound it.
    t = takt.transfer(str(frog), "foup", "aligner", population=8, generations=4)
    assert t["motor_limit_ratio"] <= 1 + 1e-6
    assert t["transfer_time"] <= t["scaled_polar_time"]
    assert t["path_lower_bound"] <= t["travel_time"] * (1 + 1e-3)
    motors = k.motor_states(t["trajectory"])
    assert np.abs(motors[:, 3:5]).max() <= 2.0 * (1 + 1e-6)  # the file's motor limits
    assert np.abs(motors[:, 5:7]).max() <= 12.0 * (1 + 1e-6)
    # A move's trajectory on the frog-leg: the motor states are `takt sample --cell`'s columns.
    command("sample", EXAMPLES / "move.toml", "--rate", "10000", "--out", tmp_path / "move.csv")
    command("sample", EXAMPLES / "move.toml", "--cell", frog, "--rate", "10000", "--out", tmp_path / "motors.csv")
    trajectory = np.loadtxt(tmp_path / "move.csv", delimiter=",", skiprows=1)
    columns = np.loadtxt(tmp_path / "motors.csv", delimiter=",", skiprows=1)
    states = k.motor_states(trajectory)
    assert states.shape == (len(columns), 7)
    np.testing.assert_allclose(states, columns[:, [0, 14, 15, 16, 17, 18, 19]], rtol=1e-12, atol=1e-12)


def test_motion_from_any_state_is_the_commands(tmp_path):
    peer = Path(os.environ["DATA"]).resolve() / "time_optimal" / "peer_durations.csv"
    cases = np.loadtxt(peer, delimiter=",", skiprows=1)[:50, :11]
    np.savetxt(tmp_path / "cases.csv", cases, delimiter=",", fmt="%.17g",
               header="p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max", comments="")
    command("solve", tmp_path / "cases.csv", "--out", tmp_path / "out.csv")
    with open(tmp_path / "out.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    batch = takt.solve(cases, threads=2)
    assert batch["ok"].all() and batch["message"] == [""] * len(cases)
    np.testing.assert_array_equal(batch["duration"], [float(r["duration"]) for r in rows])
    limits = dict(zip(("v_max", "v_min", "a_max", "a_min", "j_max"), cases[0, 6:]))
    one = takt.time_optimal_from(tuple(cases[0, :3]), {"position": cases[0, 3], "velocity": cases[0, 4],
                                                        "acceleration": cases[0, 5]}, limits)
    assert one.duration == batch["duration"][0]
    assert one.phases == [tuple(map(float, pair.split(":"))) for pair in rows[0]["phases"].split(";")]
    end = one.at(one.duration)
    assert abs(end[0] - cases[0, 3]) <= 1e-8 * max(1, abs(cases[0, 3]))
    bad = cases[:2].copy()
    bad[1, 7] = 0.5  # v_min of the wrong sign
    out = takt.solve(bad)
    assert list(out["ok"]) == [True, False] and "limits.v_min" in out["message"][1]
    assert math.isnan(out["duration"][1])
    with pytest.raises(ValueError, match="limits.speed"):
        takt.time_optimal_from((0, 0, 0), (1, 0, 0), {"speed": 1})


def test_a_least_duration_is_the_commands(tmp_path):
    peer = Path(os.environ["DATA"]).resolve() / "time_optimal" / "peer_min_durations.csv"
    cases = np.loadtxt(peer, delimiter=",", skiprows=1)[:40, :12]
    np.savetxt(tmp_path / "cases.csv", cases, delimiter=",", fmt="%.17g",
               header="p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max,min_duration", comments="")
    command("solve", tmp_path / "cases.csv", "--out", tmp_path / "out.csv")
    with open(tmp_path / "out.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    batch = takt.solve(cases)
    assert batch["ok"].all()
    np.testing.assert_array_equal(batch["duration"], [float(r["duration"]) for r in rows])
    assert (batch["duration"] >= cases[:, 11] * (1 - 1e-12)).all()
    limits = dict(zip(("v_max", "v_min", "a_max", "a_min", "j_max"), cases[0, 6:11]))
    one = takt.time_optimal_from(tuple(cases[0, :3]), tuple(cases[0, 3:6]), limits, min_duration=cases[0, 11])
    assert one.duration == batch["duration"][0]
    fastest = takt.time_optimal_from(tuple(cases[0, :3]), tuple(cases[0, 3:6]), limits)
    assert fastest.duration <= one.duration
    with pytest.raises(ValueError, match="min_duration"):
        takt.time_optimal_from((0, 0, 0), (1, 0, 0), limits, min_duration=-1.0)


def test_a_move_replans_and_stops_as_the_commands(tmp_path):
    spec = EXAMPLES / "move.toml"
    move = takt.move(str(spec))
    out = move.stop(0.3)
    assert {k: v for k, v in out.items() if k != "trajectory"} == \
        {k: v for k, v in takt.stop(str(spec), at=0.3).items() if k != "trajectory"}
    # A move slow enough to keep the wafer, replanned mid-move to another target.
    axis = lambda d, v, a, j: {"kind": "time-optimal", "limits": {"velocity": v, "acceleration": a, "jerk": j}}
    slow = takt.move({"kind": "move", "sync": "time", "start": {"r": 500.0, "theta": 0.0, "z": 0.0},
                      "target": {"r": 300.0, "theta": 1.2, "z": 6.0},
                      "wafer": {"friction_coefficient": 0.21, "safety_factor": 1.2},
                      "axis": {"r": axis(200, 600.0, 1200.0, 2e4), "theta": axis(1.2, 1.5, 1.5, 20.0),
                               "z": axis(6, 50.0, 300.0, 6000.0)}})
    t = 0.4 * slow.duration
    fresh = slow.replan(t, {"r": 420.0, "theta": 0.6, "z": 2.0})
    before, after = slow.at(t), fresh.at(0.0)
    for key in ("r", "theta", "z", "r_velocity", "theta_velocity", "z_velocity"):
        assert abs(after[key] - before[key]) <= 1e-9 * max(1.0, abs(before[key])), key
    end = fresh.at(fresh.duration)
    assert (end["r"], end["theta"], end["z"]) == pytest.approx((420.0, 0.6, 2.0), abs=1e-9)
    assert fresh.metrics()["min_slip_margin"] >= 1.2 * (1 - 1e-9)
    assert fresh.limits["r"]["velocity"] <= 600.0
    with pytest.raises(ValueError, match="t must"):
        slow.replan(-1.0, {"r": 420.0})
    with pytest.raises(ValueError, match="limits.q"):
        slow.replan(t, {"r": 420.0}, limits={"q": {}})


def test_a_path_replans_and_stops_as_the_commands(tmp_path):
    cell = EXAMPLES / "cell.toml"
    command("transfer", cell, "--from", "aligner", "--to", "chamber", "--out", tmp_path / "leg",
            "--population", 8, "--generations", 4)
    path = takt.path(str(tmp_path / "leg" / "transfer.toml"))
    out = path.stop(1.0, cell=str(cell))
    assert {k: v for k, v in out.items() if k != "trajectory"} == \
        {k: v for k, v in takt.stop(str(tmp_path / "leg" / "transfer.toml"), at=1.0, cell=str(cell)).items()
         if k != "trajectory"}
    fresh = path.replan(1.0, {"r": 300.0}, cell=str(cell))
    assert fresh.at(0.0)["r"] == pytest.approx(path.at(1.0)["r"], abs=1e-9)
    assert fresh.at(fresh.duration)["r"] == pytest.approx(300.0, abs=1e-9)
    # Without limits given, each axis' segment running at t lends its own.
    own = path.replan(1.0, {"r": 300.0})
    assert own.at(0.0)["r"] == pytest.approx(path.at(1.0)["r"], abs=1e-9)
    assert own.at(own.duration)["r"] == pytest.approx(300.0, abs=1e-9)
    # A Bezier segment has none: the error names them.
    bezier = tmp_path / "bezier_path.toml"
    bezier.write_text('kind = "path"\n[start]\nr = 100.0\n[[axis.r.segment]]\ntarget = 400.0\n'
                      'kind = "bezier"\nvelocity = 500.0\n[axis.r.segment.accel]\ndegree = 3\n'
                      'time = 0.3\nratios = [0.5]\n')
    with pytest.raises(ValueError, match="limits"):
        takt.path(str(bezier)).replan(0.2, {"r": 300.0})


def test_a_stop_is_the_commands(tmp_path):
    spec = EXAMPLES / "move.toml"
    command("stop", spec, "--at", 0.3, "--out", tmp_path / "s")
    summary = json.load(open(tmp_path / "s" / "summary.json"))
    out = takt.stop(str(spec), at=0.3)
    rows = out.pop("trajectory")
    assert out == summary
    header, written = read_csv(tmp_path / "s" / "trajectory.csv")
    assert header == MOVE_COLUMNS
    np.testing.assert_array_equal(rows, written)
    sweep = takt.stop(str(spec), every=0.1)
    assert sweep["stops"] == len(sweep.pop("rows")) == 10
    with pytest.raises(ValueError, match="at= and every="):
        takt.stop(str(spec))
