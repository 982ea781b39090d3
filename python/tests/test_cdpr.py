"""The Python module against the command line: the same bits as `cdpr point --json`, bad
input raising ValueError with the command line's message, a plan run."""
import json
import os
import subprocess

import numpy as np
import pytest

import cdpr

CDPR = os.environ.get("CDPR", "cdpr")
SOURCE = os.environ.get("CDPR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def cdpr_point(*args):
    out = subprocess.run([CDPR, "point", "--json", *args], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def random_points(n, seed):
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-2.3, 2.3, n), rng.uniform(-2.3, 2.3, n), rng.uniform(0.2, 4.5, n)])


@pytest.mark.parametrize("joint", ["sr", "dr"])
def test_evaluate_gives_the_bits_of_cdpr_point(joint):
    robot = cdpr.Robot.preset("cdpr4")
    robot.pulley.joint = joint
    robot.pulley.lever_arm = 0.12
    robot.pulley.radius = 0.05
    points = random_points(12, 7)
    r = cdpr.evaluate(robot, points, threads=2)
    assert r["p"].shape == (12, 3) and r["tensions"].shape == (12, 3) and r["set"].shape == (12, 3)
    for i, p in enumerate(points):
        ref = cdpr_point("--at", ",".join(repr(float(v)) for v in p), "--joint", joint, "--h", "0.12", "--rp", "0.05")
        assert bool(r["feasible"][i]) == ref["feasible"]
        if not ref["feasible"]:
            continue
        assert r["p"][i].tolist() == ref["p"]  # bitwise: the shortest repr round-trips
        assert r["error"][i] == ref["error"]
        assert r["tensions"][i].tolist() == ref["tensions"]
        assert r["set"][i].tolist() == ref["set"]
        assert r["status"][i] == "converged"


def test_rows_along_a_line_warm_start_and_cold_starts_gives_cdpr_points_bits():
    robot = cdpr.Robot.preset("cdpr4")
    line = np.column_stack([np.linspace(-1.0, 1.0, 21), np.full(21, 0.3), np.full(21, 2.0)])  # 10 cm apart
    warm = cdpr.evaluate(robot, line, threads=1)
    cold = cdpr.evaluate(robot, line, threads=1, cold_starts=True)
    assert warm["status"].tolist() == cold["status"].tolist()
    assert np.abs(warm["p"] - cold["p"]).max() <= 1e-9
    assert warm["iterations"].sum() < cold["iterations"].sum()
    ref = cdpr_point("--at", ",".join(repr(float(v)) for v in line[10]))
    assert cold["p"][10].tolist() == ref["p"]


def test_all_cables_gives_every_tension_as_cdpr_point():
    robot = cdpr.Robot.preset("cdpr4")
    points = random_points(6, 3)
    r = cdpr.evaluate(robot, points, cables="all", threads=1)
    assert r["tensions"].shape == (6, 4) and r["slack"].shape == (6, 4)
    for i, p in enumerate(points):
        ref = cdpr_point("--at", ",".join(repr(float(v)) for v in p), "--cables", "all")
        assert bool(r["feasible"][i]) == ref["feasible"]
        assert r["p"][i].tolist() == ref["p"]
        assert r["tensions"][i].tolist() == ref["tensions"]
        assert [k + 1 for k in np.flatnonzero(r["slack"][i])] == (ref["slack"] if ref["feasible"] else [])


def test_threads_do_not_change_a_bit():
    robot = cdpr.Robot.preset("cdpr3")
    points = random_points(3000, 11)
    a = cdpr.evaluate(robot, points, threads=1)
    b = cdpr.evaluate(robot, points, threads=2)
    for key in ("p", "error", "tensions", "set", "residual"):
        assert np.array_equal(a[key], b[key], equal_nan=True), key


def test_robot_edits_in_place_and_round_trips():
    robot = cdpr.Robot.preset("cdpr4")
    robot.pulley.joint = "dr"
    robot.cable.young_modulus = 80e9
    assert robot.pulley.joint == "dr" and robot.cable.young_modulus == 80e9
    again = cdpr.Robot.from_json(robot.to_json())
    assert again.pulley.joint == "dr" and np.array_equal(again.pulleys, robot.pulleys)
    assert robot.pulleys.shape == (4, 3) and robot.cable_count == 4


def test_bad_input_raises_value_error_with_the_message():
    robot = cdpr.Robot.preset("cdpr4")
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        cdpr.evaluate(robot, np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"points\[1\] = .* is not finite"):
        cdpr.evaluate(robot, np.array([[0.0, 0.0, 1.0], [np.nan, 0.0, 1.0]]))
    with pytest.raises(ValueError, match="best3"):
        cdpr.evaluate(robot, np.zeros((1, 3)), cables="three")
    with pytest.raises(ValueError):
        robot.pulley.joint = "ball"
    robot.pulley.lever_arm = 0.01  # below r_p: refused before any work
    with pytest.raises(ValueError, match="lever"):
        cdpr.evaluate(robot, np.zeros((1, 3)))
    with pytest.raises(ValueError, match="threads"):
        cdpr.evaluate(cdpr.Robot.preset("cdpr4"), np.zeros((1, 3)), threads=-1)
    with pytest.raises(ValueError):
        cdpr.Robot.from_json("{\"name\": 3}")


def test_outside_the_frame_is_a_status():
    r = cdpr.evaluate(cdpr.Robot.preset("cdpr4"), np.array([[9.0, 0.0, 1.0]]))
    assert r["status"][0] == "outside_frame" and not r["feasible"][0]


def test_run_plan_gives_the_summary_of_cdpr_run(tmp_path):
    plan = os.path.join(SOURCE, "plans", "mass_fraction.toml")
    result = cdpr.run_plan(plan, out=str(tmp_path / "mf"), threads=2)
    assert set(result["effects"]) == {"index", "rw_max"}
    assert "J:r_p" in result["effects"]["index"]
    subprocess.run([CDPR, "run", plan, "--out", str(tmp_path / "cli"), "--quiet"], check=True, capture_output=True)
    with open(tmp_path / "cli" / "summary.json") as f:
        assert json.load(f) == result
    with open(tmp_path / "mf" / "summary.json") as f:
        assert json.load(f) == result
    with pytest.raises(ValueError, match="samples applies to"):
        cdpr.run_plan(plan, samples=10)


def test_run_plan_overrides_as_cdpr_run_does(tmp_path):
    plan = os.path.join(SOURCE, "plans", "mass_fraction.toml")
    result = cdpr.run_plan(plan, threads=2, points=27, index_rule="grid", rw_spacing=0.5)
    subprocess.run([CDPR, "run", plan, "--out", str(tmp_path / "cli"), "--quiet", "--points", "27",
                    "--index-rule", "grid", "--rw-spacing", "0.5"], check=True, capture_output=True)
    with open(tmp_path / "cli" / "summary.json") as f:
        assert json.load(f) == result
    assert result["runs"][0]["index_solves"] == 27  # the grid rule at N = 27, not the plan's fast rule
    assert result != cdpr.run_plan(plan, threads=2, points=27, rw_spacing=0.5)
    with pytest.raises(ValueError, match='"gaus" is not one of grid, surrogate, fast'):
        cdpr.run_plan(plan, index_rule="gaus")
    with pytest.raises(ValueError, match="rw_spacing = -1 m must be >= 0"):
        cdpr.run_plan(plan, rw_spacing=-1.0)
    assert "index_rule" in cdpr.run_plan.__doc__ and "rw_spacing" in cdpr.run_plan.__doc__


def test_docstrings_on_everything_public():
    for name in ("evaluate", "run_plan", "Robot", "Pulley", "Cable"):
        assert getattr(cdpr, name).__doc__
    assert cdpr.__doc__


def test_reprs_name_the_robot_and_its_pulley():
    robot = cdpr.Robot.preset("cdpr4")
    assert "cdpr4" in repr(robot) and "4 cables" in repr(robot)
    assert repr(robot.pulley).startswith("Pulley(joint='sr'")
    assert "young_modulus" in repr(robot.cable)


# A value each flagged registry entry takes on CDPR4, as tests/app/parameter_paths_test.cpp.
FLAG_SAMPLES = {"pulley.joint": "dr", "pulley.lever_arm": 0.125, "pulley.radius": 0.05, "cable.young_modulus": 9e10,
                "platform_mass": 250.0, "winches.z": 0.5, "model.tension_check": "desired", "model.solver": "paper",
                "model.strict": True, "model.exact_dr": True, "model.rigid": True, "model.cables": "all",
                "model.min_tension": 20.0, "cable.linear_mass": 0.0625, "model.cable": "catenary",
                "cable.law_e2": 1.5e12, "cable.law_e3": 1e13, "model.controller": "pretensioned"}


# Flags whose sample needs another option beside it: the pretensioned controller plans every
# cable, so the point mass takes the every-cable model.
COMPANIONS = {"model.controller": ("model.cables", "all")}


def flag_arguments(entry, value):
    companion = ["--cables", COMPANIONS[entry["name"]][1]] if entry["name"] in COMPANIONS else []
    if isinstance(value, bool):
        return [entry["flag"] if value else "--no-" + entry["flag"][2:]] + companion
    return [entry["flag"], repr(value) if isinstance(value, float) else value] + companion


def test_every_flag_and_its_python_setter_give_the_same_model():
    flagged = [e for e in cdpr.parameters() if e["flag"]]
    assert sorted(e["name"] for e in flagged) == sorted(FLAG_SAMPLES)
    for entry in flagged:
        value = FLAG_SAMPLES[entry["name"]]
        robot, options = cdpr.Robot.preset("cdpr4"), cdpr.Options()
        (options if entry["option"] else robot).set(entry["name"], value)
        if entry["name"] in COMPANIONS:
            options.set(*COMPANIONS[entry["name"]])
        ref = cdpr_point("--robot", "cdpr4", "--at", "0.5,-0.3,1.0", *flag_arguments(entry, value))
        assert json.loads(cdpr.model_json(robot, options)) == ref["model"], entry["name"]


def test_property_setters_go_through_the_registry():
    robot = cdpr.Robot.preset("cdpr4")
    robot.pulley.joint = "none"
    assert (robot.pulley.lever_arm, robot.pulley.radius) == (0.0, 0.0)  # as --joint none
    robot.pulley.joint = "sr"
    assert (robot.pulley.lever_arm, robot.pulley.radius) == (0.1, 0.0665)  # Table 1, as --joint sr on such a design
    robot.set("cable.young_modulus[2]", 80e9)
    assert robot.cable_young_modulus == [102.2e9, 80e9, 102.2e9, 102.2e9]
    robot.cable.young_modulus = 90e9  # every cable, as --E
    assert robot.cable_young_modulus == []
    with pytest.raises(ValueError, match="did you mean \"platform_mass\""):
        robot.set("platform_mas", 200.0)
    with pytest.raises(ValueError, match="is a model option"):
        robot.set("model.strict", True)


def test_evaluate_takes_options_and_keywords_alike():
    robot, points = cdpr.Robot.preset("cdpr4"), random_points(5, 11)
    options = cdpr.Options()
    options.set("model.cables", "all")
    by_options = cdpr.evaluate(robot, points, options=options, threads=1)
    by_keyword = cdpr.evaluate(robot, points, cables="all", threads=1)
    assert np.array_equal(by_options["p"], by_keyword["p"]) and by_options["tensions"].shape == (5, 4)


def test_calibrate_gives_the_summary_of_cdpr_calibrate_fit(tmp_path):
    poses = tmp_path / "poses.csv"
    with open(poses, "w") as f:
        f.write("x_des,y_des,z_des\n")
        for x in (-1.0, 0.0, 1.0):
            for y in (-1.0, 1.0):
                for z in (1.0, 2.5):
                    f.write(f"{x},{y},{z}\n")
    truth = cdpr.Robot.preset("cdpr4")
    truth.set("cables[2].length_offset", 0.004)
    truth.set("pulleys[3].z", 5.003)
    true_file = tmp_path / "true.json"
    true_file.write_text(truth.to_json())
    measured = tmp_path / "m.csv"
    subprocess.run([CDPR, "calibrate", "simulate", "--robot", str(true_file), "--nominal", "cdpr4", "--poses", str(poses),
                    "--out", str(measured)], check=True, capture_output=True)
    identify = ["cables[*].length_offset", "pulleys[3].z"]
    result = cdpr.calibrate(cdpr.Robot.preset("cdpr4"), str(measured), identify, out=str(tmp_path / "py"))
    subprocess.run([CDPR, "calibrate", "fit", "--measurements", str(measured), "--identify", ",".join(identify),
                    "--out", str(tmp_path / "cli")], check=True, capture_output=True)
    with open(tmp_path / "cli" / "summary.json") as f:
        cli = json.load(f)
    for key in ("parameters", "correlation", "residual_rms_before", "residual_rms_after", "identifiability", "outliers"):
        assert result[key] == cli[key]
    named = {p["name"]: p for p in result["parameters"]}
    assert abs(named["cables[2].length_offset"]["estimate"] - 0.004) < 3 * named["cables[2].length_offset"]["sigma"]
    assert abs(named["pulleys[3].z"]["estimate"] - 5.003) < 3 * named["pulleys[3].z"]["sigma"]
    assert (tmp_path / "py" / "calibrated_robot.json").exists()
    with pytest.raises(ValueError, match='unknown parameter "pulleys\\[1\\].w"'):
        cdpr.calibrate(cdpr.Robot.preset("cdpr4"), str(measured), ["pulleys[*].w"])
    with pytest.raises(ValueError, match="huber:DELTA"):
        cdpr.calibrate(cdpr.Robot.preset("cdpr4"), str(measured), identify, loss="huber")
    assert "identify" in cdpr.calibrate.__doc__


def test_calibrate_fits_a_rigid_platforms_orientation_as_the_command_line(tmp_path):
    poses = tmp_path / "poses.csv"
    poses.write_text("x_des,y_des,z_des\n-3,-3,2\n-1,-2,3\n-4,-1,2.5\n-2,-4,3.5\n0,-1,2\n-5,-2,3\n")
    measured = tmp_path / "m.csv"
    subprocess.run([CDPR, "calibrate", "simulate", "--robot", "cogiro", "--poses", str(poses), "--out", str(measured),
                    "--noise-rotation", "3e-4"], check=True, capture_output=True)
    identify = ["cables[1].length_offset", "cables[5].length_offset"]
    # The file's sigma_rot (3e-4 rad) wins over sigma_rotation, which only fills rows without it.
    result = cdpr.calibrate(cdpr.Robot.preset("cogiro"), str(measured), identify, sigma_rotation=1.0)
    subprocess.run([CDPR, "calibrate", "fit", "--robot", "cogiro", "--measurements", str(measured), "--identify",
                    ",".join(identify), "--out", str(tmp_path / "cli")], check=True, capture_output=True)
    with open(tmp_path / "cli" / "summary.json") as f:
        cli = json.load(f)
    for key in ("parameters", "rotation_rms_before", "rotation_rms_after", "oriented_measurements"):
        assert result[key] == cli[key]
    assert result["oriented_measurements"] == 6
    with pytest.raises(ValueError, match="sigma-rotation"):
        cdpr.calibrate(cdpr.Robot.preset("cogiro"), str(measured), identify, sigma_rotation=-1.0)
    # Without a sigma_rot column, sigma_rotation weighs the orientation; positions_only drops it.
    lines = measured.read_text().splitlines()
    unweighted = tmp_path / "unweighted.csv"
    unweighted.write_text("\n".join(",".join(line.split(",")[:-1]) for line in lines) + "\n")
    assert lines[0].endswith(",sigma_rot")
    loose = cdpr.calibrate(cdpr.Robot.preset("cogiro"), str(unweighted), identify, sigma_rotation=3e-4)
    assert loose["parameters"] == result["parameters"]
    tight = cdpr.calibrate(cdpr.Robot.preset("cogiro"), str(unweighted), identify, sigma_rotation=1e-5)
    assert tight["parameters"][0]["sigma"] < loose["parameters"][0]["sigma"]
    positions = cdpr.calibrate(cdpr.Robot.preset("cogiro"), str(measured), identify, positions_only=True)
    assert positions["oriented_measurements"] == 0


def test_catenary_cables_from_python_are_the_command_lines():
    robot = cdpr.Robot.preset("cdpr4")
    robot.cable.linear_mass = 0.0625
    points = np.array([[0.3, 0.2, 2.5], [1.0, -0.5, 1.5]])  # off the centre, where four sets tie
    sag = cdpr.evaluate(robot, points, cable_model="catenary")
    straight = cdpr.evaluate(robot, points)
    for k, p in enumerate(points):
        ref = cdpr_point("--robot", "cdpr4", "--at", ",".join(repr(float(x)) for x in p), "--linear-mass", "0.0625",
                         "--cable-model", "catenary")
        assert sag["p"][k].tolist() == ref["p"]
        assert sag["error"][k] == ref["error"]
        assert abs(sag["error"][k] - straight["error"][k]) > 1e-7  # the weight moves the platform
    robot.cable.linear_mass = 0.0
    weightless = cdpr.evaluate(robot, points, cable_model="catenary")
    assert np.abs(weightless["p"] - straight["p"]).max() < 1e-9
    robot.cable.linear_mass = -1.0
    with pytest.raises(ValueError, match="linear_mass"):
        cdpr.evaluate(robot, points, cable_model="catenary")


def test_run_plan_returns_the_expectations(tmp_path):
    # y = M - 1e-9 E at M in {100, 300}, E in {1e11, 2e11}: effects M = 200, E = -100.
    plan = tmp_path / "analytic.toml"
    plan.write_text('''name = "analytic"
robot = "cdpr4"
[design]
type = "full"
[[factor]]
name = "M"
parameter = "platform_mass"
levels = [100, 300]
[[factor]]
name = "E"
parameter = "cable.young_modulus"
levels = [1e11, 2e11]
[[response]]
name = "y"
kind = "expression"
expression = "M - 1e-9 * E"
[[expect]]
largest = "M"
tolerance = 0
[[expect]]
effect = "E"
sign = "+"
tolerance = 0
''')
    result = cdpr.run_plan(str(plan))
    assert [e["holds"] for e in result["expectations"]] == [True, False]
    assert result["expectations"][1]["value"] == pytest.approx(-100.0)
    assert result["expectations_hold"] is False
    with pytest.raises(ValueError, match="tolerance: missing"):
        plan.write_text(plan.read_text().replace("tolerance = 0\n", "", 1))
        cdpr.run_plan(str(plan))


def test_a_caspr_robot_under_the_pretensioned_controller_as_the_command_line(tmp_path):
    bodies = os.path.join(SOURCE, "examples", "caspr", "IPAnema_2_bodies.xml")
    cables = os.path.join(SOURCE, "examples", "caspr", "IPAnema_2_cables.xml")
    robot = cdpr.Robot.from_caspr(bodies, cables, joint="none")
    path = tmp_path / "ipanema2.json"
    subprocess.run([CDPR, "import", "caspr", bodies, cables, "--joint", "none", "--out", str(path)], check=True,
                   capture_output=True)
    assert robot.to_json() == cdpr.Robot.from_file(str(path)).to_json()
    assert robot.axes.shape == (8, 3)
    options = cdpr.Options()
    options.set("model.min_tension", 20.0)
    p = np.array([[0.5, -0.5, 3.0]])
    result = cdpr.evaluate(robot, p, options=options, controller="pretensioned")
    ref = cdpr_point("--robot", str(path), "--at", "0.5,-0.5,3.0", "--controller", "pretensioned", "--min-tension", "20")
    assert result["error"][0] == ref["error"]
    assert result["error"][0] < 1e-9  # no pulleys: the standard model is the true one
    with pytest.raises(ValueError, match="no cable_set"):
        cdpr.Robot.from_caspr(bodies, cables, cable_set="nope")
