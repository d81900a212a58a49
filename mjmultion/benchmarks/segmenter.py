"""The segmenter's speed (mjmultion bench): one 160 x 120 frame, two torch threads.

``segmenter_ms``: the median over real rendered frames of a shipped test apartment (the survey of
`benchmarks.mapping`) of one call (network, softmax, ids and confidence at the frame's size), with
the shipped segmenter, a given one, or, when neither exists, an untrained net of the shipped
architecture (``segmenter_file`` says which).
"""

from __future__ import annotations

import statistics
import tempfile
import time


def bench_segmenter(quick: bool = False, path=None) -> dict:
    import torch

    from mjmultion.benchmarks.mapping import BENCH_SCENE, render_survey, survey_poses
    from mjmultion.mapping.segmenter import SHIPPED_SEGMENTER, load_segmenter, save_segmenter
    from mjmultion.mapping.segnet import SegNet
    from mjmultion.scene.scene import load_scene

    scene = load_scene(BENCH_SCENE, "test")
    frames = render_survey(scene, survey_poses(scene, spots=1 if quick else 3), passes=("rgb",))
    with tempfile.TemporaryDirectory() as tmp:
        if path is not None:
            which = str(path)
        elif SHIPPED_SEGMENTER.is_file():
            path, which = SHIPPED_SEGMENTER, "shipped"
        else:
            path, which = save_segmenter(f"{tmp}/untrained.pt", SegNet(), 0.5), "untrained (none shipped yet)"
        seg = load_segmenter(path)
        threads = torch.get_num_threads()
        torch.set_num_threads(2)  # load_segmenter sets one thread, as evaluation workers run it
        try:
            for f in frames[:3]:
                seg(f.rgb)
            times = []
            for f in frames:
                t = time.perf_counter()
                seg(f.rgb)
                times.append(time.perf_counter() - t)
        finally:
            torch.set_num_threads(threads)
    return {"segmenter_ms": round(1e3 * statistics.median(times), 3), "segmenter_threads": 2,
            "segmenter_frames": len(times), "segmenter_file": which}
