"""The map prior: its inputs and targets on real homes, its pairs, a tiny training, its files and refusals.

Pairs: one short frontier-explorer episode on a train home (training pairs) and one on a fresh
procedural apartment of the validation range, made as `mjmultion prior-data` makes them (kept small).
"""

from __future__ import annotations

import json
import re
import zipfile
from dataclasses import replace

import numpy as np
import pytest
import torch

from mjmultion import catalog
from mjmultion.mapping.semantic_map import NUM_CHANNELS, SemanticMap
from mjmultion.prior import data
from mjmultion.prior.features import AREA_NORM, FACTOR, INPUTS, OUTPUTS, POTENTIAL_RANGE, prior_input
from mjmultion.prior.net import PriorError, PriorNet, PriorNetConfig, load_prior, save_prior
from mjmultion.prior.targets import TruthOnGrid, area_potential, frontier, loss_masks
from mjmultion.prior.train import Pairs, PriorTrainConfig, PriorTrainer, evaluate
from mjmultion.scene.scene import load_scene
from mjmultion.task.geodesics import scene_geodesics

TRAIN_HOME = "Ashford"  # a train-split home
TINY = PriorNetConfig(base=4, levels=2)


def _unpack(a: np.ndarray, s: int) -> np.ndarray:
    return np.unpackbits(a, axis=-1, count=s).astype(bool)


@pytest.fixture(scope="module")
def pair_dirs(tmp_path_factory):
    root = tmp_path_factory.mktemp("priordata")
    common = {"episodes": 1, "max_steps": 60, "cuts": 3}
    train = data.PriorDataConfig(purpose="train", procedural=0, **common)
    val = data.PriorDataConfig(purpose="validation", procedural=1, shipped=False, **common)
    dirs = {}
    for name, cfg, refs in (("train", train, [TRAIN_HOME]), ("val", val, data.homes(val))):
        out = root / name
        data.write_config(out, cfg, refs)
        for i, ref in enumerate(refs):
            data.write_shard(out, ref, data.home_pairs(ref, cfg, data.home_rng(cfg, i)))
        dirs[name] = out
    return dirs


@pytest.fixture(scope="module")
def truth():
    """A train home's truth on a navigator's map grid centred on a navigable cell."""
    geo = scene_geodesics(load_scene(TRAIN_HOME, check=False))
    r, c = np.argwhere(geo.navigable)[len(np.argwhere(geo.navigable)) // 2]
    x, y = geo.grid.to_world(r, c)
    m = SemanticMap()
    m.reset([float(x), float(y), 0.0])
    return geo, TruthOnGrid(geo, m.grid)


def test_prior_input_pools_the_map_into_its_channels():
    rng = np.random.default_rng(0)
    channels = (rng.random((NUM_CHANNELS, 40, 40)) > 0.97).astype(np.uint8)
    x = prior_input(channels)
    assert x.shape == (len(INPUTS), 10, 10) and x.dtype == np.float32 and set(np.unique(x)) <= {0.0, 1.0}
    blocks = channels.reshape(NUM_CHANNELS, 10, FACTOR, 10, FACTOR).max(axis=(2, 4)) > 0
    assert (x[INPUTS.index("past")] == blocks[3]).all() and (x[INPUTS.index("explored")] == blocks[1]).all()
    tv = 4 + catalog.class_id("tv") - 1
    assert (x[INPUTS.index("tv")] == blocks[tv]).all()
    other = [4 + c.id - 1 for c in catalog.CLASSES if c.name not in catalog.GOAL_CLASSES]
    assert (x[INPUTS.index("other")] == blocks[other].any(0)).all()
    assert (prior_input(channels.astype(np.float32)) == x).all()
    with pytest.raises(ValueError, match="multiple of 4"):
        prior_input(np.zeros((NUM_CHANNELS, 42, 42), np.uint8))
    with pytest.raises(ValueError, match=r"\(20, M, M\)"):
        prior_input(np.zeros((4, 40, 40), np.uint8))


def test_object_potential_is_one_in_the_success_region_and_falls_with_distance(truth):
    geo, t = truth
    # the truth lands on the map cell of the same world point (checked independently of TruthOnGrid)
    cells = np.argwhere(np.ones(geo.grid.shape, bool))[np.random.default_rng(0).choice(geo.grid.rows * geo.grid.cols,
                                                                                      400, replace=False)]
    x, y = geo.grid.to_world(cells[:, 0], cells[:, 1])
    mr, mc = t.grid.to_cell(x, y)
    assert (t.navigable[mr, mc] == geo.navigable[cells[:, 0], cells[:, 1]]).all()
    cls = geo.classes()[0]
    assert np.array_equal(t.on_grid(geo.class_field(cls))[mr, mc], geo.class_field(cls)[cells[:, 0], cells[:, 1]])
    pot = t.object_potentials()
    s = t.navigable.shape[0] // FACTOR
    assert pot.shape == (len(catalog.GOAL_CLASSES), s, s) and pot.min() >= 0 and pot.max() <= 1
    present = set(geo.classes())
    for j, cls in enumerate(catalog.GOAL_CLASSES):
        if cls not in present:
            assert not pot[j].any()  # absent: 'nothing here'
            continue
        region = t.on_grid(geo.class_region(cls)) & t.navigable
        blocks = region.reshape(s, FACTOR, s, FACTOR).any(axis=(1, 3))
        assert blocks.any() and (pot[j][blocks] == 1.0).all()
        # a block's value is 1 - (its nearest navigable cell's distance) / 10 m: it falls with distance
        d = np.where(t.navigable, t.on_grid(geo.class_field(cls)), np.inf).reshape(s, FACTOR, s, FACTOR).min((1, 3))
        assert np.allclose(pot[j], np.clip(1 - d / POTENTIAL_RANGE, 0, 1), atol=1e-6)
        near, far = pot[j][(d > 0.5) & (d < 2)], pot[j][(d > 4) & np.isfinite(d)]
        assert near.size and far.size and near.min() > far.max()
        assert (pot[j][d > POTENTIAL_RANGE] == 0).all()
    assert present & set(catalog.GOAL_CLASSES)


def test_area_potential_counts_the_unexplored_space_behind_each_frontier_cell():
    # 32 x 32 fine cells = 8 x 8 coarse; explored: the left half; column 5 is a wall (not navigable)
    nav = np.ones((32, 32), bool)
    nav[:, 20:24] = False
    x = np.zeros((len(INPUTS), 8, 8), np.float32)
    x[INPUTS.index("explored"), :, :4] = 1
    x[INPUTS.index("obstacles"), 0, 3] = 1  # an obstacle on the frontier column: not a frontier cell
    front = frontier(x)
    assert front[1:, 3].all() and not front[0, 3] and front.sum() == 7
    area = area_potential(x, nav, 0.05)
    behind = 8 * 16 * 0.05 ** 2  # column 4: 8 blocks of 16 navigable fine cells (columns 6-7 lie beyond the wall)
    assert np.allclose(area[front], behind / AREA_NORM) and not area[~front].any()
    om, am = loss_masks(x, nav)
    assert (am == front).all() and om[:, 4].all() and not om[:, 5].any() and om[:, 6:].all() and not om[:, :3].any()
    x[INPUTS.index("explored")] = 1  # nothing left to explore: no frontier, no area
    assert not area_potential(x, nav, 0.05).any()


def test_pairs_hold_snapshots_and_cuts_with_their_targets(pair_dirs):
    meta, shards = data.read_data(pair_dirs["train"], "train")
    assert meta["homes"] == [TRAIN_HOME] and len(shards) == 1
    with np.load(shards[0]) as d:
        s = int(d["size"])
        assert s == 170 and set(d["kind"]) == {data.SNAPSHOT, data.CUT}
        snap = d["kind"] == data.SNAPSHOT
        assert list(d["step"][snap]) == [0, 25, 50] and (d["step"][~snap] == -1).all()
        x = _unpack(d["inputs"], s)
        assert x.shape == (len(d["kind"]), len(INPUTS), s, s) and d["objects"].shape == (1, 6, s, s)
        area, am, om = d["area"], _unpack(d["area_mask"], s), _unpack(d["object_mask"], s)
        explored = x[:, INPUTS.index("explored")]
        assert not area[~am].any() and area[am].any()  # the area potential is 0 away from frontiers
        assert (am <= explored).all() and (om <= ~explored | am).all()
        later = explored[d["kind"] == data.SNAPSHOT].sum((1, 2))
        assert (np.diff(later) >= 0).all() and later[-1] > later[0]
        assert (x[d["kind"] == data.CUT].sum((2, 3)) <= explored[d["kind"] == data.SNAPSHOT][-1].sum()).all()
        assert list(d["agents"]) == ["frontier"]
    # the same options, the same pairs (one seed through everything)
    cfg = data.PriorDataConfig(purpose="train", procedural=0, episodes=1, max_steps=30, cuts=1)
    a, b = (data.home_pairs(TRAIN_HOME, cfg, data.home_rng(cfg, 0)) for _ in range(2))
    assert all(np.array_equal(a[k], b[k]) for k in a)


def test_pairs_come_only_from_training_homes(pair_dirs, tmp_path):
    from mjmultion.scene.scene import list_scenes

    test_home = list_scenes("test")[0]
    cfg = data.PriorDataConfig(purpose="train", procedural=0, episodes=1, max_steps=5, cuts=0)
    with pytest.raises(ValueError, match=f"{test_home} is not a training home"):
        data.home_pairs(test_home, cfg, np.random.default_rng(0))
    with pytest.raises(ValueError, match="procedural:7300000 is not a training home"):
        data.check_home("procedural:7300000", "train")
    with pytest.raises(ValueError, match="procedural:123456 is not a validation home"):
        data.check_home("procedural:123456", "validation")
    assert all(data.check_home(r, "train") is None for r in data.homes(data.PriorDataConfig(procedural=5)))
    with pytest.raises(ValueError, match="fresh procedural apartments only"):
        data.PriorDataConfig(purpose="validation")
    with pytest.raises(ValueError, match="agents"):
        data.PriorDataConfig(agents=("oracle",))
    # a directory listing a test home is refused, by the training too
    bad = tmp_path / "bad"
    data.write_config(bad, cfg, [TRAIN_HOME, test_home])
    (bad / f"{TRAIN_HOME}.npz").write_bytes(data.shard_path(pair_dirs["train"], TRAIN_HOME).read_bytes())
    with pytest.raises(ValueError, match=f"{test_home} is not a training home"):
        data.read_data(bad, "train")
    with pytest.raises(ValueError, match="holds train pairs, not validation pairs"):
        data.read_data(pair_dirs["train"], "validation")
    with pytest.raises(ValueError, match="other options"):
        data.write_config(pair_dirs["train"], cfg, [TRAIN_HOME])


@pytest.mark.slow  # about 15 s: a training run
def test_a_tiny_training_lowers_the_loss_and_ships_a_prior(pair_dirs, tmp_path):
    out = tmp_path / "run"
    config = PriorTrainConfig(base=4, levels=2, batch=4, epochs=25.0, validate_every=10, lr=1e-2)
    result = PriorTrainer(out, pair_dirs["train"], pair_dirs["val"], config).run(progress=False)
    pairs = Pairs(data.read_data(pair_dirs["train"], "train")[1])
    torch.manual_seed(config.seed)
    before = evaluate(PriorNet(PriorNetConfig(4, 2)), pairs)["loss"]
    prior = load_prior(out / "prior.pt")
    after = evaluate(prior.net, pairs)["loss"]
    assert after < before, (before, after)  # the kept weights: the best on the validation home
    log = np.genfromtxt(out / "log.csv", delimiter=",", names=True)
    assert len(log) == 3 and log["loss"][-1] < log["loss"][0] - 0.1, log["loss"]
    meta = json.loads((out / "prior.json").read_text())
    assert meta["updates"] == result["updates"] > 0 and meta["data"]["train_homes"] == 1
    assert set(meta["validation"]["outputs"]) == set(OUTPUTS) and meta["validation"]["pairs"] > 0
    assert set(meta["constant_baseline"]["outputs"]) == set(OUTPUTS)
    table = (out / "held_out.md").read_text()
    assert all(f"| {name} | {meta['validation']['outputs'][name]['bce']} |" in table for name in OUTPUTS)
    assert 0 <= meta["hours"] < 0.05 and meta["epochs"] == pytest.approx(25.0, abs=0.5)  # seconds: may round to 0
    assert (out / "checkpoint.pt").is_file() and (out / "checkpoint.prev.pt").is_file()
    with pytest.raises(RuntimeError, match="--resume"):
        PriorTrainer(out, pair_dirs["train"], pair_dirs["val"], config).run(progress=False)
    with pytest.raises(RuntimeError, match="another recipe"):
        PriorTrainer(out, pair_dirs["train"], pair_dirs["val"], replace(config, lr=1e-3), resume=True).run(
            progress=False)
    (out / "checkpoint.pt").write_bytes(b"cut")  # a damaged newest checkpoint: the previous one is read
    again = PriorTrainer(out, pair_dirs["train"], pair_dirs["val"], replace(config, hours=2.0), resume=True).run(
        progress=False)
    assert again["updates"] == result["updates"]
    with pytest.raises(ValueError, match="holds validation pairs, not train pairs"):
        PriorTrainer(tmp_path / "other", pair_dirs["val"], pair_dirs["val"], config)


@pytest.fixture(scope="module")
def prior_file(tmp_path_factory):
    torch.manual_seed(0)
    return save_prior(tmp_path_factory.mktemp("prior") / "prior.pt", PriorNet(TINY))


def test_prior_call_shapes(prior_file):
    prior = load_prior(prior_file)
    assert prior.factor == FACTOR and prior.path == prior_file and re.fullmatch(r"[0-9a-f]{16}", prior.sha)
    assert torch.get_num_threads() == 1
    rng = np.random.default_rng(1)
    channels = (rng.random((NUM_CHANNELS, 680, 680)) > 0.95).astype(np.uint8)
    pot = prior(channels)
    assert pot.shape == (len(OUTPUTS), 170, 170) and pot.dtype == np.float32 and 0 <= pot.min() <= pot.max() <= 1
    assert np.allclose(prior(channels.astype(np.float32)), pot)
    with pytest.raises(PriorError, match=re.escape(str(prior_file))):
        prior(np.zeros((NUM_CHANNELS, 480, 480), np.uint8))
    net = PriorNet(TINY).eval()
    with torch.inference_mode():  # padded inside the net, cropped back: any size
        assert net(torch.zeros(2, len(INPUTS), 37, 50)).shape == (2, len(OUTPUTS), 37, 50)


def test_bad_prior_files_are_refused_by_name(prior_file, tmp_path):
    def refused(path, match, **kw):
        with pytest.raises(PriorError, match=match) as err:
            load_prior(path, **kw)
        assert str(path) in str(err.value)

    refused(tmp_path / "none.pt", "does not exist")
    (tmp_path / "text.pt").write_text("not a prior")
    refused(tmp_path / "text.pt", "not a prior file")
    cut = tmp_path / "cut.pt"
    cut.write_bytes(prior_file.read_bytes()[:2000])
    refused(cut, "not a prior file|cannot be read")
    payload = torch.load(prior_file, weights_only=True)

    def variant(name, **changes):
        path = tmp_path / name
        torch.save({**payload, **changes}, path)
        return path

    refused(variant("ckpt.pt", format="checkpoint"), "not a mjmultion-prior file")
    refused(variant("v0.pt", version=0), "version 0")
    refused(variant("classes.pt", outputs=payload["outputs"][1:]), "another class set")
    refused(variant("inputs.pt", inputs=payload["inputs"][:-1]), "another class set")
    refused(variant("catalogue.pt", classes=payload["classes"][:-1]), "another class set")
    refused(variant("size.pt", map_size=480), "480 x 480 maps")
    refused(prior_file, "680 x 680 maps; the navigator's map is 480", map_size=480)
    refused(variant("damaged.pt", state_dict={}), "damaged")
    assert zipfile.is_zipfile(prior_file)
