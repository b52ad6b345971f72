"""A user's own demonstrations from Python, end to end: riemlab.read_demonstrations (the CSV of
docs/data-format.md), riemlab.fit (K by BIC, as `riemlab fit`), GMM.save / GMM.load and
riemlab.load_model (the model file of docs/model-format.md), frames files, and Model.reproduce.
Every file is read and written by the engine, so the checks and messages are the program's; the
`riemlab` program of the same build reads what Python writes and the other way round, and the
numbers agree bit for bit (but for one gap of the engine's model reader, which renormalises the
priors: test_priors_round_trip_bit_for_bit)."""
import json
import subprocess

import numpy as np
import pytest
import riemlab as rl

from conftest import SOURCE, assert_identical

REACH = SOURCE / "assets/demos/reach.csv"
REACH_FRAMES = SOURCE / "assets/demos/reach_frames.json"
HEADER = "# manifold: R1xR3xS3\ndemo,t,x,y,z,qw,qx,qy,qz\n"


def run(program, *args):
    return subprocess.run([str(program), *map(str, args)], check=True, capture_output=True, text=True).stdout


def model_numbers(content):
    """The mixture(s) of a model file's content: what a reader takes the model from."""
    keys = ("format", "version", "manifold", "priors", "means", "covariances", "frames")
    return {k: content[k] for k in keys if k in content}


def assert_same_gmm(a, b, what):
    assert a.manifold == b.manifold, what
    assert_identical(a.priors, b.priors, f"{what}: priors")
    assert_identical(a.means, b.means, f"{what}: means")
    assert_identical(a.covariances, b.covariances, f"{what}: covariances")


@pytest.fixture(scope="module")
def reach():
    return rl.read_demonstrations(REACH)


# ---- Reading demonstrations --------------------------------------------------------------------

def test_reach_is_read_as_the_program_reads_it(reach, program, tmp_path):
    assert reach.manifold == rl.manifold("R1xR3xS3")
    assert reach.columns == ["t", "x", "y", "z", "qw", "qx", "qy", "qz"]
    assert len(reach) == 8 and reach.labels[0] == "d1" and reach.samples == 800
    assert reach["d1"].shape == (100, 8) and reach.all_points().shape == (800, 8)
    assert_identical(reach[0], reach["d1"], "reach[0]")
    printed = run(program, "fit", REACH, "--components", "2", "--quiet", "-o", tmp_path / "m.json")
    assert (f"8 demonstrations, 800 samples on R1xR3xS3 ({reach.sign_flips} quaternion sign "
            f"flips made continuous, {reach.normalised} sphere points normalised)") in printed
    assert reach.sign_flips > 0  # the file writes some quaternions as -q


def test_quaternions_are_made_continuous_and_normalised(tmp_path):
    path = tmp_path / "flip.csv"
    path.write_text(HEADER + "a,0,0,0,0,1,0,0,0\na,1,0,0,0,-1,0,0,0\na,2,0,0,0,1.0004,0,0,0\n")
    d = rl.read_demonstrations(path)
    assert d.sign_flips == 1 and d.normalised == 1
    assert_identical(d["a"][:, 4], [1.0, 1.0, 1.0], "qw")
    assert "1 sign flips, 1 normalised" in repr(d)


def test_a_set_built_in_python_round_trips_through_the_csv(reach, tmp_path):
    built = rl.Demonstrations(reach.manifold, dict(reach.items()), columns=reach.columns)
    rl.write_demonstrations(tmp_path / "copy.csv", built, comments=["a copy"])
    back = rl.read_demonstrations(tmp_path / "copy.csv")
    assert back.labels == reach.labels and back.sign_flips == 0
    for label in reach:
        assert_identical(back[label], reach[label], label)


def test_the_program_fits_a_csv_written_by_python(reach, tmp_path, program):
    part = reach.select(["d2", "d5", "d7"])
    rl.write_demonstrations(tmp_path / "part.csv", part)
    run(program, "fit", tmp_path / "part.csv", "--components", "2", "--quiet", "-o", tmp_path / "cli.json")
    cli = json.loads((tmp_path / "cli.json").read_text())
    assert model_numbers(rl.fit(part, 2).to_json()) == model_numbers(cli)
    assert cli["data"]["samples"] == 300


def test_a_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(OSError, match=r"cannot read .*nowhere\.csv"):
        rl.read_demonstrations(tmp_path / "nowhere.csv")
    with pytest.raises(OSError, match=r"cannot read .*nowhere\.json"):
        rl.GMM.load(tmp_path / "nowhere.json")


def test_a_nan_names_the_file_row_and_column(tmp_path):
    path = tmp_path / "nan.csv"
    path.write_text(HEADER + "a,0,1,2,3,1,0,0,0\na,1,1,nan,3,1,0,0,0\n")
    with pytest.raises(rl.DataError) as error:
        rl.read_demonstrations(path)
    assert isinstance(error.value, ValueError)
    assert str(error.value) == f"{path}:4: column 4 (y): 'nan' is not a finite number"


def test_a_quaternion_off_unit_norm_names_the_norm(tmp_path):
    path = tmp_path / "norm.csv"
    path.write_text(HEADER + "a,0,1,2,3,1.5,0,0,0\n")
    with pytest.raises(ValueError, match=r"norm\.csv:3: 'qw'\.\.'qz' .*has norm 1\.5, which must be 1 within 0\.001"):
        rl.read_demonstrations(path)


def test_a_manifold_that_disagrees_with_the_file_is_refused(tmp_path):
    with pytest.raises(ValueError, match=r"reach\.csv:1: the file says '# manifold: R1xR3xS3' but R1xS2 was asked for"):
        rl.read_demonstrations(REACH, manifold="R1xS2")
    with pytest.raises(ValueError, match=r"unknown factor 'Q3'"):
        rl.read_demonstrations(REACH, manifold="R1xQ3")


def test_a_set_built_in_python_is_checked_by_the_reader():
    M = rl.manifold("R1xS2")
    with pytest.raises(rl.DataError) as error:
        rl.Demonstrations(M, {"a": [[0, 1, 0, 0]], "b": [[0, 0, 0, 1], [1, 0, 2, 0]]})
    assert str(error.value) == ("demonstrations['b'] row 1: 'x_1'..'z_1' (columns 3-5): the point of "
                                "S2 (factor 1) has norm 2, which must be 1 within 0.001")
    with pytest.raises(ValueError, match="is given twice"):
        rl.Demonstrations(M, [("a", [[0, 1, 0, 0]]), ("a", [[0, 1, 0, 0]])])


# ---- The model file ----------------------------------------------------------------------------

def assert_loaded(back, gmm, what):
    """A loaded GMM: the means, covariances and EM report as saved, bit for bit; the priors as the
    engine's Gmm constructor renormalises the saved ones (p / sum p: at most an ulp or two off)."""
    assert back.manifold == gmm.manifold, what
    assert_identical(back.means, gmm.means, f"{what}: means")
    assert_identical(back.covariances, gmm.covariances, f"{what}: covariances")
    assert_identical(back.priors, rl.GMM(gmm.manifold, gmm.priors, gmm.components).priors, f"{what}: priors")
    assert np.abs(back.priors - gmm.priors).max() <= 4 * np.finfo(float).eps, what


@pytest.mark.parametrize("options", [dict(k=3, init="time"), dict(k=3, init="kmeans++", seed=7)])
def test_gmm_save_load_keeps_the_model(reach, tmp_path, options):
    gmm = rl.GMM.fit(reach.manifold, reach.all_points(), **options)
    gmm.save(tmp_path / "a.json", data=reach)
    back = rl.GMM.load(tmp_path / "a.json")
    assert_loaded(back, gmm, "loaded")
    assert_identical(back.report.average_log_likelihood, gmm.report.average_log_likelihood, "EM")
    content = json.loads((tmp_path / "a.json").read_text())
    assert content["format"] == "riemlab-gmm" and content["version"] == 1
    assert content["data"]["samples"] == 800 and content["data"]["sign_flips"] == reach.sign_flips
    assert content["means"] == gmm.means.tolist()  # the numbers written read back as they were


def test_priors_round_trip_bit_for_bit(reach, tmp_path):
    model = rl.fit(reach, 3, init="kmeans++", seed=7, regularization=rl.Regularization.min_eigenvalue(1e-3))
    model.save(tmp_path / "a.json")
    assert_identical(rl.GMM.load(tmp_path / "a.json").priors, model.gmm.priors, "priors")


def test_a_model_loaded_and_saved_is_the_same_text(tmp_path, program):
    run(program, "fit", REACH, "--components", "2:3", "--quiet", "-o", tmp_path / "cli.json")
    rl.load_model(tmp_path / "cli.json").save(tmp_path / "again.json")
    assert (tmp_path / "again.json").read_bytes() == (tmp_path / "cli.json").read_bytes()


def write_model(path, **changes):
    content = {"format": "riemlab-gmm", "version": 1, "manifold": "R1", "priors": [1],
               "means": [[0.5]], "covariances": [[[2.0]]]}
    content.update(changes)
    path.write_text(json.dumps(content, indent=1))
    return path


def test_a_small_hand_written_model_loads(tmp_path):
    gmm = rl.GMM.load(write_model(tmp_path / "m.json"))
    assert gmm.manifold == rl.R(1) and len(gmm) == 1 and gmm.report is None


@pytest.mark.parametrize("changes, message", [
    ({"version": 2}, r"m\.json:3: version: 2 is a model version this riemlab does not read \(it reads version 1\)"),
    ({"format": "riemlab-scene"}, r"m\.json:2: format: 'riemlab-scene' is not a riemlab model"),
    ({"manifold": "R1xQ3"}, r"manifold: manifold name 'R1xQ3': unknown factor 'Q3'"),
    ({"manifold": "R2"}, r"means\[0\]: expected a point of 2 numbers"),
])
def test_a_file_that_is_not_a_model_names_the_member(tmp_path, changes, message):
    path = write_model(tmp_path / "m.json", **changes)
    with pytest.raises(rl.JsonError, match=message) as error:
        rl.GMM.load(path)
    assert isinstance(error.value, ValueError)


def test_malformed_json_is_a_parse_error(tmp_path):
    (tmp_path / "m.json").write_text('{"format": "riemlab-gmm",')
    with pytest.raises(rl.ParseError, match=r"m\.json:1"):
        rl.load_model(tmp_path / "m.json")


def test_gmm_load_sends_a_task_parameterized_model_to_load_model(tmp_path, program):
    run(program, "fit", REACH, "--components", "2", "--frames", REACH_FRAMES, "--quiet",
        "-o", tmp_path / "tp.json")
    with pytest.raises(rl.JsonError, match="load it with riemlab.load_model"):
        rl.GMM.load(tmp_path / "tp.json")
    model = rl.load_model(tmp_path / "tp.json")
    assert model.task_parameterized and len(model.gmms) == 2


# ---- Python and the program read each other's files ---------------------------------------------

def reproduced(path):
    """The program's steps, and its inputs (the times of --at START:STOP:COUNT) as an array."""
    steps = json.loads(path.read_text())["steps"]
    return steps, np.array([s["input"] for s in steps], dtype=float).reshape(len(steps))


def test_a_gmm_saved_from_python_is_reproduced_by_the_program(reach, tmp_path, program):
    gmm = rl.GMM.fit(reach.manifold, reach.all_points(), 4, init="kmeans++", seed=3)
    gmm.save(tmp_path / "py.json")
    run(program, "reproduce", tmp_path / "py.json", "--at", "0:1:11", "-o", tmp_path / "out.json")
    steps, times = reproduced(tmp_path / "out.json")
    mine = rl.load_model(tmp_path / "py.json").reproduce(times)
    assert_identical(mine.means, [s["mean"] for s in steps], "means")
    assert_identical(mine.covariances, [s["covariance"] for s in steps], "covariances")


def test_gmr_equals_the_program_s_reproduction(reach, tmp_path, program):
    rl.fit(reach, (2, 5)).gmm.save(tmp_path / "m.json")
    run(program, "reproduce", tmp_path / "m.json", "--at", "0:1:9", "-o", tmp_path / "out.json")
    steps, times = reproduced(tmp_path / "out.json")
    out = rl.Gmr(rl.GMM.load(tmp_path / "m.json"), inputs=0).predict(times)
    assert_identical(out.means, [s["mean"] for s in steps], "means")
    assert_identical(out.covariances, [s["covariance"] for s in steps], "covariances")
    assert list(out.iterations) == [s["iterations"] for s in steps]


def test_a_model_fitted_by_the_program_loads_in_python(tmp_path, program):
    run(program, "fit", REACH, "--components", "3", "--quiet", "-o", tmp_path / "cli.json")
    run(program, "reproduce", tmp_path / "cli.json", "--at", "0:1:7", "-o", tmp_path / "out.json")
    gmm = rl.GMM.load(tmp_path / "cli.json")
    assert len(gmm) == 3 and gmm.report.converged
    steps, times = reproduced(tmp_path / "out.json")
    out = rl.Model(gmm).reproduce(times)
    assert_identical(out.means, [s["mean"] for s in steps], "means")


# ---- Fitting as `riemlab fit` fits -------------------------------------------------------------

@pytest.mark.parametrize("python_options, program_options", [
    ({"k": (2, 4)}, ["--components", "2:4"]),
    ({"k": 3, "init": "kmeans++", "seed": 7, "regularization": rl.Regularization.min_eigenvalue(1e-3)},
     ["--components", "3", "--init", "kmeans++", "--seed", "7", "--regularization", "min-eigenvalue:0.001"]),
])
def test_fit_equals_the_program_bit_for_bit(reach, tmp_path, program, python_options, program_options):
    run(program, "fit", REACH, *program_options, "--quiet", "-o", tmp_path / "cli.json")
    cli = json.loads((tmp_path / "cli.json").read_text())
    model = rl.fit(reach, **python_options)
    mine = model.to_json()
    assert model_numbers(mine) == model_numbers(cli)
    assert mine["em"] == cli["em"] and mine["fit"] == cli["fit"]
    assert mine["data"]["samples"] == cli["data"]["samples"] == 800
    assert mine["data"]["sign_flips"] == cli["data"]["sign_flips"]
    model.save(tmp_path / "py.json")  # the two files load as the same model, bit for bit
    assert_same_gmm(rl.GMM.load(tmp_path / "py.json"), rl.GMM.load(tmp_path / "cli.json"), "the files")


def test_a_selection_fits_as_the_program_s_hold_out(reach, tmp_path, program):
    run(program, "fit", REACH, "--components", "3", "--hold-out", "d8", "--quiet", "-o", tmp_path / "cli.json")
    cli = json.loads((tmp_path / "cli.json").read_text())
    kept = reach.select([label for label in reach if label != "d8"])
    assert len(kept) == 7 and kept.sign_flips == reach.sign_flips
    mine = rl.fit(kept, 3).to_json()
    assert model_numbers(mine) == model_numbers(cli)
    assert mine["data"]["samples"] == cli["data"]["samples"] == 700
    with pytest.raises(KeyError, match="no demonstration 'd9'"):
        reach.select(["d9"])


def test_fit_keeps_the_lowest_bic(reach):
    model = rl.fit(reach, (2, 4))
    scores = {entry["components"]: entry["bic"] for entry in model.info["fit"]["bic"]}
    assert sorted(scores) == [2, 3, 4]
    assert len(model.gmm) == min(scores, key=scores.get) == model.info["fit"]["components"]


def test_fit_reports_progress(reach):
    seen = []
    rl.fit(reach, 2, progress=lambda k, step, likelihood: seen.append((k, step, likelihood)))
    assert seen and all(k == 2 for k, _, _ in seen)
    assert [step for _, step, _ in seen] == sorted(step for _, step, _ in seen)


def test_fit_refuses_bad_options(reach):
    with pytest.raises(ValueError, match="KMAX 2 is below KMIN 4"):
        rl.fit(reach, (4, 2))
    with pytest.raises(ValueError, match="init: expected 'time' or 'kmeans\\+\\+', got 'random'"):
        rl.fit(reach, 2, init="random")
    with pytest.raises(TypeError, match="expected a riemlab.Demonstrations"):
        rl.fit(reach.all_points(), 2)


def test_a_task_parameterized_fit_equals_the_program(reach, tmp_path, program):
    run(program, "fit", REACH, "--components", "2:3", "--frames", REACH_FRAMES, "--quiet",
        "-o", tmp_path / "cli.json")
    cli = json.loads((tmp_path / "cli.json").read_text())
    frames = rl.read_demonstration_frames(REACH_FRAMES, reach)
    assert len(frames) == 8 and len(frames[0]) == 2
    for given in (REACH_FRAMES, frames):
        model = rl.fit(reach, (2, 3), frames=given)
        mine = model.to_json()
        assert model_numbers(mine) == model_numbers(cli)
        assert mine["frame_em"] == cli["frame_em"]


def test_a_task_parameterized_model_reproduces_as_the_program(reach, tmp_path, program):
    model = rl.fit(reach, 2, frames=REACH_FRAMES)
    model.save(tmp_path / "tp.json")
    situation = rl.read_demonstration_frames(REACH_FRAMES, reach)[-1]
    rl.write_frames(tmp_path / "new.json", situation)
    assert len(rl.read_frames(tmp_path / "new.json", reach.manifold)) == 2
    run(program, "reproduce", tmp_path / "tp.json", "--at", "0:1:5", "--frames", tmp_path / "new.json",
        "-o", tmp_path / "out.json")
    steps, times = reproduced(tmp_path / "out.json")
    for given in (tmp_path / "new.json", situation):
        out = rl.load_model(tmp_path / "tp.json").reproduce(times, given)
        assert_identical(out.means, [s["mean"] for s in steps], "means")
    with pytest.raises(rl.DataError, match="give the new situation's frames"):
        model.reproduce(np.linspace(0, 1, 5))


def test_a_frames_file_on_another_manifold_is_refused(reach, tmp_path):
    content = json.loads(REACH_FRAMES.read_text())
    content["manifold"] = "R1xS2"
    (tmp_path / "frames.json").write_text(json.dumps(content))
    with pytest.raises(rl.JsonError, match="manifold"):
        rl.read_demonstration_frames(tmp_path / "frames.json", reach)
