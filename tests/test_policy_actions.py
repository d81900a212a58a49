"""The shipped policies act exactly as the code that shipped them did: on the fixed views of
tests/data/policy_actions.npz (a short real rollout of each policy, and seeded random views; made
by tests/data/make_policy_actions.py before the learner was trimmed) the deterministic and the
sampled actions, the views built from a real map and the decoded goal cells are identical."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest
import torch

from mjmultion import catalog
from mjmultion.agents.base import GoalRequest, MapSnapshot
from mjmultion.agents.learned import PolicyError, default_policy_path, load_policy, policy_sha
from mjmultion.agents.view import GoalDecoder, policy_view
from mjmultion.geometry import GridSpec

DATA = Path(__file__).with_name("data") / "policy_actions.npz"
POLICIES = ("sam", "psm", "msemexp")


@pytest.fixture(scope="module")
def fixture():
    with np.load(DATA) as z:
        return {k: z[k] for k in z.files}


def _unpack(bits, shape) -> np.ndarray:
    shape = tuple(int(v) for v in shape)
    return np.unpackbits(bits, count=int(np.prod(shape))).reshape(shape)


pytestmark = pytest.mark.usefixtures("one_torch_thread")  # tests/conftest.py


@pytest.mark.parametrize("name", POLICIES)
def test_the_shipped_policy_acts_on_fixed_views_exactly_as_before(fixture, name):
    policy = load_policy(default_policy_path(name), agent=name)
    views = _unpack(fixture[f"{name}/views"], fixture[f"{name}/views_shape"])
    targets = fixture[f"{name}/targets"]
    det = np.stack([policy.act(v, t) for v, t in zip(views, targets)])
    np.testing.assert_array_equal(det, fixture[f"{name}/actions"])
    sampled = []
    for v, t in zip(views, targets):
        policy.generator.manual_seed(0)
        sampled.append(policy.act(v, t, sample=True))
    np.testing.assert_array_equal(np.stack(sampled), fixture[f"{name}/sampled"])
    assert not np.array_equal(det, np.stack(sampled))  # the samples are not the means: both are checked


@pytest.mark.parametrize("name", POLICIES)
def test_the_shipped_policy_sees_a_real_map_and_decodes_its_goals_as_before(fixture, name):
    policy = load_policy(default_policy_path(name), agent=name)
    channels = _unpack(fixture[f"{name}/map"], fixture[f"{name}/map_shape"])
    x0, y0, rows, cols, res = fixture[f"{name}/grid"]
    grid = GridSpec(float(x0), float(y0), int(rows), int(cols), float(res))
    n = int(fixture[f"{name}/decisions"])
    views = _unpack(fixture[f"{name}/views"], fixture[f"{name}/views_shape"])
    poses, cells, actions = fixture[f"{name}/poses"], fixture[f"{name}/cells"], fixture[f"{name}/actions"]
    decoder = GoalDecoder(policy.view)
    # the last decision's view, rebuilt from its map and pose
    np.testing.assert_array_equal(policy_view(MapSnapshot(channels, grid), poses[n - 1], policy.view), views[n - 1])
    for i in range(n):  # every decision's action decoded to the same goal cell (point goals: the grid and pose)
        request = GoalRequest(MapSnapshot(channels, grid), poses[i], ("bed",), (), catalog.multi_hot(["bed"]),
                              0, 0, 0.0)
        assert np.array_equal(decoder.view(request), policy_view(request.map, poses[i], policy.view))
        goal = decoder.decode(actions[i], request)
        assert goal.sum() == 1 and tuple(np.argwhere(goal)[0]) == tuple(cells[i])


@pytest.mark.parametrize("name", POLICIES)
def test_the_shipped_policy_files_are_unchanged_and_load_without_a_warning(name):
    path = default_policy_path(name)
    record = json.loads(path.with_suffix(".json").read_text())
    assert path.stat().st_size == record["bytes"] and policy_sha(path) == record["sha256"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # their retired keys all hold what this version does
        load_policy(path, agent=name)


def _rewritten(tmp_path, section: str, **keys) -> Path:
    payload = torch.load(default_policy_path("sam"), map_location="cpu", weights_only=True)
    payload[section] = {**payload[section], **keys}
    path = tmp_path / "old.pt"
    torch.save(payload, path)
    return path


def test_an_old_policy_file_with_other_training_options_loads_with_one_warning_naming_them(tmp_path):
    path = _rewritten(tmp_path, "sac", bc_weight=4.0, anchor_weight=0.0, mystery=1)
    with pytest.warns(UserWarning) as caught:
        policy = load_policy(path, agent="sam")
    assert len(caught) == 1
    text = str(caught[0].message)
    assert "sac.bc_weight=4.0" in text and "sac.mystery=1" in text and "anchor_weight" not in text
    view = np.zeros((policy.view.channels, policy.view.size, policy.view.size), np.uint8)
    reference = load_policy(default_policy_path("sam"), agent="sam")
    targets = np.ones(16, np.float32)
    np.testing.assert_array_equal(policy.act(view, targets), reference.act(view, targets))


@pytest.mark.parametrize("keys", [{"goal": "blob"}, {"reach": 0.33}])
def test_an_old_policy_file_that_would_act_otherwise_is_refused(tmp_path, keys):
    with pytest.raises(PolicyError, match=f"view.{next(iter(keys))}"):
        load_policy(_rewritten(tmp_path, "view", **keys), agent="sam")
