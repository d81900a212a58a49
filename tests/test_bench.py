"""`mjmultion bench` runs its groups and writes one flat JSON dict; the figures themselves are timings,
not asserted (docs/speed.md holds them). The slow groups (learning, distributed) are left to the command."""

from __future__ import annotations

import json

import pytest

from mjmultion.commands import bench


def test_bench_writes_the_chosen_groups_flat_with_their_seconds(tmp_path):
    out = tmp_path / "bench.json"
    assert bench.main(["--quick", "--groups", "robot,env", "--no-large", "--out", str(out)]) == 0
    metrics = json.loads(out.read_text())
    assert metrics["quick"] is True and metrics["scene"] == "scenes/test/Alderbrook.xml"
    assert metrics["robot_forward_action_ms"] > 0 and metrics["env_step_ms"] > 0
    assert {k for k in metrics if k.startswith("bench_s_")} == {"bench_s_robot", "bench_s_env"}
    assert not any(k.startswith(("render_", "mapper_", "sac_")) or k.endswith("_large") for k in metrics)
    assert all(isinstance(v, (str, int, float, bool)) or v is None for v in metrics.values())


def test_bench_refuses_an_unknown_group(capsys):
    with pytest.raises(SystemExit) as err:
        bench.main(["--groups", "env,nope"])
    assert err.value.code == 2 and "unknown nope" in capsys.readouterr().err


def test_bench_times_the_segmenter_and_predicted_semantics(tmp_path, capsys):
    from mjmultion.mapping.segmenter import save_segmenter
    from mjmultion.mapping.segnet import SegNet

    seg = save_segmenter(tmp_path / "seg.pt", SegNet(), 0.5)  # untrained weights: the speed is the same
    out = tmp_path / "bench.json"
    assert bench.main(["--quick", "--groups", "segmenter,agent", "--semantics", "predicted", "--segmenter", str(seg),
                       "--out", str(out)]) == 0
    metrics = json.loads(out.read_text())
    assert metrics["semantics"] == "predicted" and metrics["segmenter_ms"] > 0 and metrics["segmenter_threads"] == 2
    assert metrics["agent_step_mean_ms_predicted"] > 0 and "agent_step_mean_ms" not in metrics
    with pytest.raises(SystemExit) as err:
        bench.main(["--quick", "--groups", "agent", "--semantics", "predicted", "--segmenter", str(tmp_path / "no.pt")])
    assert err.value.code == 2 and "no.pt does not exist" in capsys.readouterr().err
