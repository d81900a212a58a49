"""Offscreen RGB, depth, class labels and instance ids from one MuJoCo model.

One `Renderer` owns a GL context, an ``MjvScene`` and an ``MjrContext`` and reuses them (and
its read-back buffers) for every frame. A frame costs at most two ``mjr_render`` calls for one
``mjv_updateScene``: a shaded pass for RGB and a flat segmentation pass (``mjRND_SEGMENT`` +
``mjRND_IDCOLOR``) for labels and instances. Depth is read back with the segmentation pass when
there is one (RGB-only + depth frames read it with the shaded pass), so a depth + labels frame is
a single render.

Camera conventions (`mjmultion.camera`, the one definition): pinhole from the horizontal FOV,
``f = (W / 2) / tan(hfov / 2)``, principal point at the image centre, square pixels; depth is
metric distance along the optical axis. Defaults follow SemExp / the SAM paper: 79 deg HFOV,
camera 0.88 m above the floor, depth valid in 0.5-5.0 m, frames 160 x 120 (640 x 480 supported).

Labels and instances come from geom names only (`catalog.parse_object_name`): a geom named
``obj/<class>/<instance>/<part>`` carries that class; everything else (``struct/...``, the robot,
background) is 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import mujoco
import numpy as np

from mjmultion import catalog
from mjmultion.camera import DEFAULT_CAMERA, CameraSpec, intrinsics, vertical_fov_deg  # noqa: F401
from mjmultion.sim import gl

# The robot camera's settings (`mjmultion.camera`: SemExp's, which the SAM paper uses).
DEFAULT_HFOV_DEG = DEFAULT_CAMERA.hfov_deg
DEFAULT_CAMERA_HEIGHT = DEFAULT_CAMERA.camera_height
DEFAULT_DEPTH_RANGE = DEFAULT_CAMERA.depth_range
DEFAULT_SIZE = (DEFAULT_CAMERA.width, DEFAULT_CAMERA.height)

NEAR_CLIP = 0.02  # m: small, so nothing a robot's camera can touch is clipped
FAR_CLIP = 30.0  # m: generous, so RGB shows the far walls of any apartment
MAX_SIZE = 8192  # pixels per side; larger is a mistake (and beyond most GL renderbuffers)

PASSES = ("rgb", "depth", "labels", "instances")
DEFAULT_PASSES = ("rgb", "depth", "labels")
DRAWN_GEOM_GROUPS = (0, 1, 2)  # group 3 holds collision geoms, never drawn
HIDDEN_GROUP = 5  # a geom outside the view is moved here while the scene is built (never drawn)
ALWAYS_DRAWN_RADIUS = 3.0  # m: geoms with a larger bounding sphere (walls, floors) are never culled

_FLAG = mujoco.mjtRndFlag
_OBJ_GEOM = int(mujoco.mjtObj.mjOBJ_GEOM)
# What goes into the scene: model geometry, not decorations (sites, frames, contacts, labels).
_CATMASK = int(mujoco.mjtCatBit.mjCAT_STATIC) | int(mujoco.mjtCatBit.mjCAT_DYNAMIC)


@dataclass(frozen=True)
class CameraPose:
    """A free camera in the world frame.

    Metres; ``yaw`` in radians counter-clockwise from +x; ``pitch`` in radians, positive looks
    up. Roll is always zero (the image's up is the world's up).
    """

    x: float
    y: float
    z: float = DEFAULT_CAMERA_HEIGHT
    yaw: float = 0.0
    pitch: float = 0.0

    def forward(self) -> np.ndarray:
        """Unit vector of the optical axis in the world frame."""
        cp = math.cos(self.pitch)
        return np.array([cp * math.cos(self.yaw), cp * math.sin(self.yaw), math.sin(self.pitch)])


@dataclass
class Frame:
    """One rendered frame; a pass that was not requested is None.

    ``rgb``: (H, W, 3) uint8. ``depth``: (H, W) float32 metres along the optical axis, 0.0
    where there is no valid reading (nearer than ``depth_range[0]``, farther than
    ``depth_range[1]``, or nothing at all). ``labels``: (H, W) uint8 catalogue class id, 0 =
    nothing. ``instances``: (H, W) int32 instance id, 0 = none (see `Renderer.instance_table`).
    Row 0 is the top of the image. Every array is freshly allocated: frames never share memory.
    """

    rgb: np.ndarray | None = None
    depth: np.ndarray | None = None
    labels: np.ndarray | None = None
    instances: np.ndarray | None = None


def _check_size(width, height) -> tuple[int, int]:
    for name, value in (("width", width), ("height", height)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise ValueError(f"image {name} must be an integer, got {value!r}")
        if not 1 <= value <= MAX_SIZE:
            raise ValueError(f"image {name} must be between 1 and {MAX_SIZE} pixels, got {value}")
    return int(width), int(height)


class Renderer:
    """Offscreen RGB / depth / labels / instances of a model; a context manager.

    Construction adjusts the model's visual settings, which every later user of the model sees:
    ``vis.global_.offwidth/offheight`` are raised to the image size if smaller,
    ``vis.global_.fovy`` is set to the vertical FOV that ``hfov_deg`` and the aspect ratio imply
    (so a free camera of any MuJoCo renderer on this model matches), and ``vis.map.znear/zfar``
    are set for clip planes at `NEAR_CLIP` and `FAR_CLIP` metres. A named model camera supplies
    only its pose: the projection (FOV, clip planes) is always this renderer's, so `intrinsics`
    holds for every frame whatever the camera's own ``fovy``.

    Depth is metres along the optical axis, and 0.0 means "no reading": nearer than
    ``depth_range[0]``, farther than ``depth_range[1]`` (SemExp's 0.5-5.0 m), or nothing there.

    Collision geoms (group 3) and decorations (sites, frames, contacts) are not drawn; shadows,
    reflections, skybox, fog and haze are off (they cost several times the frame on a CPU GL).
    ``antialias=False`` (the default) renders without multisampling, about twice as fast at
    640 x 480 on llvmpipe; ``antialias=True`` uses the model's ``vis.quality.offsamples`` (4 if
    that is 0) for RGB only: depth and labels always sample pixel centres.
    """

    def __init__(self, model: mujoco.MjModel, width: int = DEFAULT_SIZE[0], height: int = DEFAULT_SIZE[1],
                 hfov_deg: float = DEFAULT_HFOV_DEG,
                 depth_range: tuple[float, float] = DEFAULT_DEPTH_RANGE, *, antialias: bool = False):
        self._gl_context = None
        self._mjr_context = None
        width, height = _check_size(width, height)
        if not 0.0 < float(hfov_deg) < 180.0:
            raise ValueError(f"hfov_deg must be in (0, 180), got {hfov_deg!r}")
        lo, hi = (float(v) for v in depth_range)
        if not 0.0 < lo < hi:
            raise ValueError(f"depth_range must be (near, far) with 0 < near < far, got {depth_range!r}")
        self._model = model
        self._width, self._height = width, height
        self._hfov = float(hfov_deg)
        self._depth_range = (lo, hi)
        self._near = min(NEAR_CLIP, lo / 2.0)
        self._far = max(FAR_CLIP, 2.0 * hi)

        vis = model.vis
        vis.global_.offwidth = max(int(vis.global_.offwidth), width)
        vis.global_.offheight = max(int(vis.global_.offheight), height)
        self._fovy = vertical_fov_deg(width, height, self._hfov)
        vis.global_.fovy = self._fovy
        extent = float(model.stat.extent)
        if not extent > 0.0:
            raise ValueError(f"model.stat.extent must be positive to place the clip planes, got {extent}")
        vis.map.znear = self._near / extent
        vis.map.zfar = self._far / extent
        # The frustum mjr_render builds from the scene camera (set after each mjv_updateScene).
        self._frustum_top = self._near * math.tan(math.radians(self._fovy) / 2.0)
        self._frustum_width = self._near * math.tan(math.radians(self._hfov) / 2.0)

        self._build_tables()
        # Frustum culling (llvmpipe's cost grows with the geoms drawn, most of an apartment is out of view).
        groups = model.geom_group
        drawn = np.isin(groups, DRAWN_GEOM_GROUPS)
        self._cull_ids = np.flatnonzero(drawn & (model.geom_rbound < ALWAYS_DRAWN_RADIUS)
                                        & (model.geom_rbound > 0))
        self._cull_rbound = model.geom_rbound[self._cull_ids].copy()
        self._cull_groups = groups[self._cull_ids].copy()
        self.cull = True

        self._option = mujoco.MjvOption()
        self._option.geomgroup[:] = [1 if g in DRAWN_GEOM_GROUPS else 0 for g in range(mujoco.mjNGROUP)]
        self._option.sitegroup[:] = 0
        self._scene = mujoco.MjvScene(model, maxgeom=int(model.ngeom) + 1000)
        for flag in (_FLAG.mjRND_SHADOW, _FLAG.mjRND_REFLECTION, _FLAG.mjRND_SKYBOX, _FLAG.mjRND_FOG,
                     _FLAG.mjRND_HAZE, _FLAG.mjRND_SEGMENT, _FLAG.mjRND_IDCOLOR):
            self._scene.flags[flag] = 0
        self._free_camera = mujoco.MjvCamera()
        self._free_camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self._fixed_camera = mujoco.MjvCamera()
        self._fixed_camera.type = mujoco.mjtCamera.mjCAMERA_FIXED

        self._antialias = bool(antialias)
        self._gl_context = gl.create_context(width, height)
        # The MjrContext reads offsamples once, at creation; the model keeps its own value.
        quality = model.vis.quality
        samples = int(quality.offsamples)
        quality.offsamples = (samples or 4) if self._antialias else 0
        try:
            self._mjr_context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_50)
        except mujoco.FatalError as err:  # e.g. a GLFW "context" without a display
            self.close()
            raise gl.backend_error(err) from err
        finally:
            quality.offsamples = samples
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._mjr_context)
        self._mjr_context.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR  # 1 at znear, 0 at zfar
        self._rect = mujoco.MjrRect(0, 0, width, height)
        # Read-back buffers (bottom-up rows, as OpenGL gives them), reused across frames.
        self._rgb_buf = np.empty((height, width, 3), dtype=np.uint8)
        # One spare byte so that every pixel can be read as an (unaligned) little-endian uint32.
        seg_raw = np.zeros(height * width * 3 + 1, dtype=np.uint8)
        self._seg_buf = seg_raw[:-1].reshape(height, width, 3)
        self._seg_u32 = np.ndarray((height, width), dtype="<u4", buffer=seg_raw, strides=(3 * width, 3))
        self._z_buf = np.empty((height, width), dtype=np.float32)

    # ---- tables from names -------------------------------------------------------------
    def _build_tables(self) -> None:
        """geom id -> class id / instance id, from geom names, once."""
        model = self._model
        geom_class = np.zeros(model.ngeom, dtype=np.uint8)
        geom_instance = np.zeros(model.ngeom, dtype=np.int32)
        ids: dict[tuple[int, int], int] = {}
        table: dict[int, tuple[str, int]] = {}
        for gid in range(model.ngeom):
            parsed = catalog.parse_object_name(mujoco.mj_id2name(model, _OBJ_GEOM, gid) or "")
            if parsed is None:
                continue
            cid, inst = parsed
            if parsed not in ids:
                ids[parsed] = len(ids) + 1
                table[ids[parsed]] = (catalog.class_name(cid), inst)
            geom_class[gid] = cid
            geom_instance[gid] = ids[parsed]
        self._geom_class = geom_class
        self._geom_instance = geom_instance
        self._instance_class = np.zeros(len(ids) + 1, dtype=np.uint8)
        for iid, (name, _) in table.items():
            self._instance_class[iid] = catalog.class_id(name)
        self._instance_table = table

    # ---- properties ----------------------------------------------------------------------
    @property
    def model(self) -> mujoco.MjModel:
        return self._model

    @property
    def scene(self) -> mujoco.MjvScene:
        """The MjvScene of the last frame (e.g. ``scene.ngeom``, the number of geoms drawn)."""
        return self._scene

    @property
    def width(self) -> int:
        return self._width

    @property
    def height(self) -> int:
        return self._height

    @property
    def hfov_deg(self) -> float:
        return self._hfov

    @property
    def depth_range(self) -> tuple[float, float]:
        return self._depth_range

    @property
    def intrinsics(self) -> tuple[float, float, float, float]:
        """(fx, fy, cx, cy): f = (W/2)/tan(hfov/2), principal point at the image centre."""
        return intrinsics(self._width, self._height, self._hfov)

    @property
    def instance_table(self) -> dict[int, tuple[str, int]]:
        """instance id -> (class name, instance number), ids 1.. in order of first geom."""
        return dict(self._instance_table)

    # ---- rendering -------------------------------------------------------------------------
    def render(self, data: mujoco.MjData, camera: str | CameraPose,
               passes=DEFAULT_PASSES) -> Frame:
        """Render one frame from a named model camera or a free `CameraPose`.

        ``passes``: any of "rgb", "depth", "labels", "instances"; outputs not asked for are None.
        Depth is in metres along the optical axis, 0.0 outside ``depth_range`` (no reading).
        ``data`` must be forward-computed (``mj_forward``, or ``mj_kinematics`` + ``mj_camlight``)
        so that bodies and named cameras are where they should be.
        """
        if self._mjr_context is None:
            raise RuntimeError("render() called after close()")
        want = {passes} if isinstance(passes, str) else set(passes)
        if not want <= set(PASSES):
            raise ValueError(f"unknown render passes {sorted(want - set(PASSES))}; known: {PASSES}")
        cam = self._camera(camera)
        self._gl_context.make_current()
        scene = self._scene
        out = self._cull(data, camera) if self.cull else None
        try:
            mujoco.mjv_updateScene(self._model, data, self._option, None, cam, _CATMASK, scene)
        finally:
            if out is not None:  # give the culled geoms their groups back
                self._model.geom_group[self._cull_ids[out]] = self._cull_groups[out]
        self._fix_frustum()

        seg = "labels" in want or "instances" in want
        # Depth from the segmentation pass when there is one: it samples pixel centres like the
        # labels do (an antialiased shaded pass resolves depth from one sub-sample).
        depth = "depth" in want
        depth_in_seg = depth and (seg or "rgb" not in want or self._antialias)
        frame = Frame()
        context, rect = self._mjr_context, self._rect
        if "rgb" in want:
            mujoco.mjr_render(rect, scene, context)
            mujoco.mjr_readPixels(self._rgb_buf, self._z_buf if depth and not depth_in_seg else None,
                                  rect, context)
            frame.rgb = self._rgb_buf[::-1].copy()  # OpenGL rows are bottom-up
        if seg or depth_in_seg:
            flags = scene.flags
            flags[_FLAG.mjRND_SEGMENT] = 1
            flags[_FLAG.mjRND_IDCOLOR] = 1
            try:
                mujoco.mjr_render(rect, scene, context)
            finally:
                flags[_FLAG.mjRND_SEGMENT] = 0
                flags[_FLAG.mjRND_IDCOLOR] = 0
            mujoco.mjr_readPixels(self._seg_buf if seg else None, self._z_buf if depth_in_seg else None,
                                  rect, context)
            if seg:
                self._segment(frame, want)
        if depth:
            frame.depth = self._linear_depth()
        return frame

    def _camera(self, camera) -> mujoco.MjvCamera:
        if isinstance(camera, CameraPose):
            if not -math.pi / 2 < camera.pitch < math.pi / 2:
                raise ValueError(f"camera pitch must be within (-pi/2, pi/2), got {camera.pitch}")
            cam = self._free_camera
            cam.lookat[:] = (camera.x, camera.y, camera.z)  # distance 0: the eye is at lookat
            cam.distance = 0.0
            cam.azimuth = math.degrees(camera.yaw)
            cam.elevation = math.degrees(camera.pitch)
            return cam
        if isinstance(camera, str):
            camid = mujoco.mj_name2id(self._model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
            if camid < 0:
                names = [self._model.camera(i).name for i in range(self._model.ncam)]
                raise ValueError(f"no camera named {camera!r} in the model; its cameras: {names}")
            self._fixed_camera.fixedcamid = camid
            return self._fixed_camera
        raise TypeError(f"camera must be a camera name (str) or a CameraPose, got {type(camera).__name__}")

    def _eye(self, data: mujoco.MjData, camera) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Eye position and the right, up and forward unit vectors of the camera, in the world."""
        if isinstance(camera, CameraPose):
            cy, sy = math.cos(camera.yaw), math.sin(camera.yaw)
            cp, sp = math.cos(camera.pitch), math.sin(camera.pitch)
            fwd = np.array([cp * cy, cp * sy, sp])
            right = np.array([sy, -cy, 0.0])
            return np.array([camera.x, camera.y, camera.z]), right, np.cross(right, fwd), fwd
        camid = self._fixed_camera.fixedcamid
        mat = data.cam_xmat[camid].reshape(3, 3)  # columns: camera x (right), y (up), z (backwards)
        return data.cam_xpos[camid].copy(), mat[:, 0], mat[:, 1], -mat[:, 2]

    def _cull(self, data: mujoco.MjData, camera) -> np.ndarray:
        """Move the geoms whose bounding sphere lies outside the view frustum to HIDDEN_GROUP.

        Returns which of the cullable geoms (`_cull_ids`) were moved; the caller restores their groups.
        Only the side planes cull: RGB shows far walls, whatever the depth range.
        """
        eye, right, up, fwd = self._eye(data, camera)
        v = data.geom_xpos[self._cull_ids] - eye
        x, y, d = np.abs(v @ right), np.abs(v @ up), v @ fwd
        r = self._cull_rbound
        a, b = math.radians(self._hfov) / 2, math.radians(self._fovy) / 2
        out = (d < -r) | (d * math.sin(a) - x * math.cos(a) < -r) | (d * math.sin(b) - y * math.cos(b) < -r)
        self._model.geom_group[self._cull_ids[out]] = HIDDEN_GROUP
        return out

    def _fix_frustum(self) -> None:
        """This renderer's projection on the scene cameras, whatever camera mjv_updateScene used."""
        for glcam in self._scene.camera:
            glcam.frustum_near = self._near
            glcam.frustum_far = self._far
            glcam.frustum_top = self._frustum_top
            glcam.frustum_bottom = -self._frustum_top
            glcam.frustum_center = 0.0
            glcam.frustum_width = self._frustum_width
            glcam.orthographic = 0

    def _segment(self, frame: Frame, want: set) -> None:
        """Segmentation colours -> scene geom -> model geom -> class / instance, vectorised."""
        scene = self._scene
        n = scene.ngeom
        geoms = scene.geoms[:n]
        # A pixel's colour is its scene geom's segid + 1 (0 = background); objid is the model geom.
        pairs = np.array([(g.segid, g.objid if g.objtype == _OBJ_GEOM else -1) for g in geoms],
                         dtype=np.intp).reshape(n, 2)
        pairs = pairs[(pairs[:, 0] >= 0) & (pairs[:, 1] >= 0)]
        top = int(pairs[:, 0].max()) + 1 if len(pairs) else 0  # the largest colour in use
        if top < 256:  # every colour is then (segid + 1, 0, 0): the red byte is the key
            key = self._seg_buf[::-1, :, 0]
            size = 256
        else:
            key = self._seg_u32[::-1] & np.uint32(0xFFFFFF)
            size = top + 2  # the last entry (0) catches anything out of range, via mode="clip"
        inst_lut = np.zeros(size, dtype=np.int32)
        inst_lut[pairs[:, 0] + 1] = self._geom_instance[pairs[:, 1]]
        if "instances" in want:
            frame.instances = inst_lut.take(key, mode="clip")
        if "labels" in want:
            frame.labels = self._instance_class[inst_lut].take(key, mode="clip")

    def _linear_depth(self) -> np.ndarray:
        """Reversed-Z depth buffer (1 at near, 0 at far) -> metres along the optical axis.

        Inverse of the perspective depth mapping, d = n f / (z (f - n) + n), i.e. mujoco's
        n / (1 - z' (1 - n / f)) with z' = 1 - z (MuJoCo >= 3.3 reads reversed Z). Readings
        outside ``depth_range`` become 0.
        """
        near, far = self._near, self._far
        depth = self._z_buf[::-1] * np.float32(far - near)
        depth += np.float32(near)
        np.divide(np.float32(near * far), depth, out=depth)
        lo, hi = self._depth_range
        # Thresholding in place is several times faster than boolean masks here.
        cv2.threshold(depth, hi, 0.0, cv2.THRESH_TOZERO_INV, dst=depth)  # > hi -> 0
        cv2.threshold(depth, float(np.nextafter(np.float32(lo), np.float32(0))), 0.0, cv2.THRESH_TOZERO,
                      dst=depth)  # < lo -> 0
        return depth

    # ---- lifetime --------------------------------------------------------------------------
    def close(self) -> None:
        """Free the MjrContext and the GL context (idempotent)."""
        if self._mjr_context is not None:
            if self._gl_context is not None:
                self._gl_context.make_current()
            self._mjr_context.free()
            self._mjr_context = None
        if self._gl_context is not None:
            self._gl_context.free()
            self._gl_context = None

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown: GL may already be gone
            pass
