"""One source of truth: the camera (`mjmultion.camera`) and the actions (`mjmultion.actions`)."""

from __future__ import annotations

import gymnasium
import mujoco
import numpy as np
import pytest
from scipy import ndimage

import mjmultion
from mjmultion.actions import Action
from mjmultion.camera import DEFAULT_CAMERA, CameraSpec
from mjmultion.mapping import MapConfig, SemanticMap
from mjmultion.planning import fmm
from mjmultion.robot import model as robot_model
from mjmultion.scene.scene import load_scene
from mjmultion.sim.render import CameraPose, Renderer
from mjmultion.task.geodesics import scene_geodesics


def test_the_mapper_is_built_from_the_camera_that_made_the_frames():
    """Frames of a camera unlike the default land on the apartment's obstacles only with its spec."""
    scene = load_scene("Alderbrook")
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    geo = scene_geodesics(scene)
    near_obstacles = ndimage.binary_dilation(geo.obstacles, iterations=2)
    cam = CameraSpec(hfov_deg=60.0, camera_height=1.2)
    assert MapConfig(camera=cam).obstacle_band == (0.25, 1.2 + 0.01)
    cells = np.argwhere(geo.navigable)
    rng = np.random.default_rng(0)
    hits = {"matched": [], "default": []}
    with Renderer(model, cam.width, cam.height, cam.hfov_deg, cam.depth_range) as renderer:
        for pick in rng.choice(len(cells), 3, replace=False):
            x, y = (float(v) for v in geo.grid.to_world(*cells[pick]))
            pose = [x, y, float(rng.uniform(-np.pi, np.pi))]
            frame = renderer.render(data, CameraPose(x, y, cam.camera_height, pose[2]))
            for which, config in (("matched", MapConfig(camera=cam)), ("default", MapConfig())):
                smap = SemanticMap(config)
                smap.reset(pose)
                smap.update(frame.rgb, frame.depth, frame.labels, pose)
                wx, wy = smap.grid.to_world(*np.nonzero(smap.obstacles()))
                rows, cols = geo.grid.to_cell(wx, wy)
                hits[which].append(float(near_obstacles[rows, cols].mean()))
    assert min(hits["matched"]) >= 0.98, hits
    assert np.mean(hits["default"]) < 0.9, hits  # the same frames through the default camera's intrinsics


def test_the_task_publishes_its_camera():
    env = mjmultion.load("Alderbrook", k=2, episode=0, width=80, height=60, max_steps=2)
    ts = env.reset()
    assert env.camera == CameraSpec(DEFAULT_CAMERA.hfov_deg, DEFAULT_CAMERA.camera_height,
                                    DEFAULT_CAMERA.depth_range, 80, 60)
    assert ts.observation["rgb"].shape == (env.camera.height, env.camera.width, 3)
    robot = env.task.robot
    assert MapConfig(camera=env.camera).camera_height == pytest.approx(robot.model.cam_pos[robot.camera_id][2])
    env.close()
    genv = gymnasium.make("MjMultiON-v0", scene="Alderbrook", k=2, episode=0, max_steps=2)
    assert genv.observation_space["depth"].high.max() == genv.unwrapped.camera.depth_range[1]
    assert genv.action_space.n == len(Action)
    genv.close()


def test_the_robot_model_must_agree_with_the_camera_spec(monkeypatch):
    monkeypatch.setattr(robot_model, "DEFAULT_CAMERA", CameraSpec(camera_height=1.0))
    robot_model._robot_spec.cache_clear()
    try:
        with pytest.raises(ValueError, match="camera at z = 0.88 m.*1.0 m above the floor: change both"):
            robot_model._robot_spec()
    finally:
        monkeypatch.undo()
        robot_model._robot_spec.cache_clear()


def test_the_planner_speaks_the_task_actions():
    assert [fmm.STOP, fmm.FORWARD, fmm.LEFT, fmm.RIGHT] == list(Action)
    assert all(isinstance(a, Action) for a in (fmm.STOP, fmm.FORWARD, fmm.LEFT, fmm.RIGHT))
