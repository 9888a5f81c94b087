"""The training record's step time (m2occ.model.training.train.median_step_s): what a step costs, pauses left out."""

from m2occ.model.training.train import median_step_s


def _csv(path, seconds):
    path.write_text("step,lr,loss,occ,mmr,seconds\n" + "".join(f"{i + 1},1e-4,1,1,0,{s}\n" for i, s in enumerate(seconds)))
    return path


def test_a_paused_run_keeps_its_step_time_and_its_wall_time_does_not(tmp_path):
    # six steps of 2 s, then the run sat stopped (SIGSTOP) for 1,000 s, then two more steps of 2 s
    seconds = [2, 4, 6, 8, 10, 12, 1012, 1014, 1016]
    assert median_step_s(_csv(tmp_path / "losses.csv", seconds)) == 2.0
    assert seconds[-1] / len(seconds) > 100  # what the wall time would say a step costs


def test_fewer_than_two_rows_have_no_step_time(tmp_path):
    assert median_step_s(_csv(tmp_path / "a.csv", [])) is None
    assert median_step_s(_csv(tmp_path / "b.csv", [3.5])) is None
