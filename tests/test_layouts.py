"""Angular, mirrored-ball and vertical-cross domes: the same environment gives the same rig."""

import math

import numpy as np
import pytest
from pxr import Usd, UsdLux

from usdlightcut import BadInputError, convert
from usdlightcut.evaluation import irradiance_error, lights_irradiance, sphere_normals
from usdlightcut.core.projection import layouts, uv_to_direction
from usdlightcut.core.projection.resample import detect_layout, source_energy, to_latlong

from conftest import make_dome_stage, write_rgb_exr

SPOT = np.array([0.45, 0.62, -0.64]) / np.linalg.norm([0.45, 0.62, -0.64])
GRADIENT = np.array([0.3, 0.8, 0.5]) / np.linalg.norm([0.3, 0.8, 0.5])


def environment(d):
    """1 + 0.5·(d·k), plus a 4° disc of radiance 60."""
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    value = 1.0 + 0.5 * (d @ GRADIENT) + 59.0 * ((d @ SPOT) >= math.cos(math.radians(4.0)))
    return np.repeat(value[..., None], 3, axis=-1)


def render(layout, size, supersample=4):
    """The environment in ``layout``: each texel the mean over a supersample grid (zero off the map)."""
    offsets = (np.arange(supersample) + 0.5) / supersample
    if layout == "latlong":
        h, w = size, 2 * size
        v = ((np.arange(h)[:, None] + offsets).reshape(-1)) / h
        u = ((np.arange(w)[:, None] + offsets).reshape(-1)) / w
        d = uv_to_direction(u[None, :], v[:, None])
        values = environment(d)
        return values.reshape(h, supersample, w, supersample, 3).mean(axis=(1, 3)).astype(np.float32)
    if layout in ("angular", "mirroredBall"):
        h = w = size
        py = ((np.arange(h)[:, None] + offsets).reshape(-1))
        px = ((np.arange(w)[:, None] + offsets).reshape(-1))
        y, x = np.meshgrid(1 - py / h * 2, px / w * 2 - 1, indexing="ij")
        inside = x * x + y * y <= 1
        direction = layouts.angular_direction if layout == "angular" else layouts.ball_direction
        values = environment(direction(x, y)) * inside[..., None]
        return values.reshape(h, supersample, w, supersample, 3).mean(axis=(1, 3)).astype(np.float32)
    face = size // 2
    h, w = 4 * face, 3 * face
    rgb = np.zeros((h, w, 3), np.float32)
    local = ((np.arange(face)[:, None] + offsets).reshape(-1)) / face * 2 - 1
    t, s = np.meshgrid(-local, local, indexing="ij")
    for name, (column, row) in layouts.CROSS_FACES.items():
        values = environment(layouts.cross_face_direction(name, s, t))
        block = values.reshape(face, supersample, face, supersample, 3).mean(axis=(1, 3))
        rgb[row * face:(row + 1) * face, column * face:(column + 1) * face] = block
    return rgb


FORMATS = ["latlong", "angular", "mirroredBall", "cubeMapVerticalCross"]


def dome_for(tmp_path, layout, rgb, name=None):
    name = name or layout
    write_rgb_exr(tmp_path / f"{name}.exr", rgb)
    path = make_dome_stage(tmp_path, f"./{name}.exr", name=f"{name}.usda")
    stage = Usd.Stage.Open(path)
    UsdLux.DomeLight(stage.GetPrimAtPath("/World/Sky")).CreateTextureFormatAttr(layout)
    stage.Save()
    return path


class TestMappings:
    @pytest.mark.parametrize("forward, inverse", [
        (layouts.angular_direction, layouts.angular_coordinates),
        (layouts.ball_direction, layouts.ball_coordinates),
    ])
    def test_disc_round_trip(self, forward, inverse):
        d = np.random.default_rng(0).normal(size=(2000, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        x, y = inverse(d)
        assert np.all(x * x + y * y <= 1 + 1e-12)
        np.testing.assert_allclose(forward(x, y), d, atol=1e-9)

    def test_cross_round_trip_and_seams(self):
        d = np.random.default_rng(1).normal(size=(3000, 3))
        face, s, t = layouts.cross_coordinates(d)
        names = list(layouts.CROSS_FACES)
        back = np.array([layouts.cross_face_direction(names[f], a, b) for f, a, b in zip(face, s, t, strict=True)])
        back /= np.linalg.norm(back, axis=1, keepdims=True)
        np.testing.assert_allclose(back, d / np.linalg.norm(d, axis=1, keepdims=True), atol=1e-12)
        assert np.all(np.abs(s) <= 1) and np.all(np.abs(t) <= 1)

    def test_discs_follow_debevecs_formulas(self):
        # Written here from Debevec's angmap.cal (u = ½ + Dx·r, v = ½ + Dy·r,
        # r = acos(Dz)/(2π·sqrt(Dx² + Dy²)), v up) and the orthographic mirror
        # ball seen from +Z — not from the package.
        d = np.random.default_rng(5).normal(size=(500, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        r = np.arccos(d[:, 2]) / (2 * np.pi * np.hypot(d[:, 0], d[:, 1]))
        u, v = 0.5 + d[:, 0] * r, 0.5 + d[:, 1] * r  # in [0, 1]
        np.testing.assert_allclose(layouts.angular_direction(2 * u - 1, 2 * v - 1), d, atol=1e-9)
        normal = d + np.array([0.0, 0.0, 1.0])
        normal /= np.linalg.norm(normal, axis=1, keepdims=True)
        np.testing.assert_allclose(layouts.ball_direction(normal[:, 0], normal[:, 1]), d, atol=1e-9)

    @pytest.mark.parametrize("direction, handedness", [(layouts.angular_direction, +1),
                                                       (layouts.ball_direction, +1)])
    def test_discs_are_mirror_views(self, direction, handedness):
        # (∂d/∂x × ∂d/∂y)·d > 0: seen from inside the sphere as a photograph of a ball is.
        x, y, h = 0.3, 0.2, 1e-6
        dx = (direction(x + h, y) - direction(x - h, y)) / (2 * h)
        dy = (direction(x, y + h) - direction(x, y - h)) / (2 * h)
        assert np.sign(np.cross(dx, dy) @ direction(x, y)) == handedness

    def test_centres_and_up_agree_with_latlong(self):
        np.testing.assert_allclose(uv_to_direction(0.5, 0.5), [0, 0, 1], atol=1e-12)
        for direction in (layouts.angular_direction, layouts.ball_direction):
            np.testing.assert_allclose(direction(0.0, 0.0), [0, 0, 1], atol=1e-12)
            assert direction(0.0, 0.3)[1] > 0
        np.testing.assert_allclose(layouts.cross_face_direction("+Z", 0.0, 0.0), [0, 0, 1], atol=1e-12)
        assert layouts.cross_face_direction("+Z", 0.0, 0.5)[1] > 0

    def test_every_cross_edge_is_shared(self):
        # The 12 cube edges: each point of a face's border is on exactly one other face's border.
        names = list(layouts.CROSS_FACES)
        edge = np.linspace(-1, 1, 9)
        border = []
        for name in names:
            for s_, t_ in ((edge, -np.ones(9)), (edge, np.ones(9)), (-np.ones(9), edge), (np.ones(9), edge)):
                p = layouts.cross_face_direction(name, s_, t_)
                border.append(p / np.linalg.norm(p, axis=1, keepdims=True))
        points = np.concatenate(border)
        for p in points:
            matches = np.sum(np.all(np.abs(points - p) < 1e-9, axis=1))
            assert matches >= 2  # itself and its neighbour's copy

    @pytest.mark.parametrize("layout, shape", [("angular", (48, 48)), ("mirroredBall", (48, 48)),
                                               ("cubeMapVerticalCross", (64, 48))])
    def test_the_jacobians_cover_the_sphere(self, layout, shape):
        # The disc's rim cuts texels: its quadrature error is O(1/(size·supersample)); measured 1.6e-6,
        # 5.2e-4 (the ball's rim is where its Jacobian is steepest) and 6.0e-5.
        assert source_energy(np.ones(shape + (3,)), layout)[0] == pytest.approx(4 * math.pi, rel=6e-4)

    @pytest.mark.parametrize("layout, shape", [("angular", (40, 40)), ("cubeMapVerticalCross", (80, 60))])
    def test_resampling_preserves_energy_exactly(self, layout, shape):
        rgb = np.random.default_rng(2).gamma(0.5, size=shape + (3,)).astype(np.float32)
        latlong = to_latlong(rgb, layout)
        from usdlightcut.core.projection import row_solid_angles

        h, w = latlong.shape[:2]
        energy = (latlong.astype(float) * row_solid_angles(h, w)[:, None, None]).sum(axis=(0, 1))
        np.testing.assert_allclose(energy, source_energy(rgb, layout), rtol=1e-8)  # float32 texels: measured 1.3e-9


@pytest.fixture(scope="module")
def rigs(tmp_path_factory):
    """The same environment in every layout, converted at N = 256."""
    folder = tmp_path_factory.mktemp("layouts")
    return {layout: convert(dome_for(folder, layout, render(layout, 128)), n=256).lights for layout in FORMATS}


class TestSameEnvironmentSameRig:

    # Measured: −0.040 %, −0.018 %, −0.276 % and +0.016 % (the 4° disc's rim in each map's texels).
    ENERGY = {"latlong": 5e-4, "angular": 2.5e-4, "mirroredBall": 3e-3, "cubeMapVerticalCross": 2e-4}

    def test_total_energy_agrees(self, rigs):
        exact = 4 * math.pi * 1.0 + 59.0 * 2 * math.pi * (1 - math.cos(math.radians(4.0)))
        assert set(rigs) == set(self.ENERGY)
        for layout, lights in rigs.items():
            total = sum(light.illuminance[0] for light in lights)
            assert total == pytest.approx(exact, rel=self.ENERGY[layout]), layout

    # Measured relRMS against the latlong rig: 0.043 %, 0.42 % and 0.088 %.
    IRRADIANCE = {"angular": 5e-4, "mirroredBall": 4.7e-3, "cubeMapVerticalCross": 1e-3}

    def test_irradiance_agrees_with_the_latlong_rig(self, rigs):
        normals = sphere_normals(500)
        reference = lights_irradiance(rigs["latlong"], normals)
        for layout in FORMATS[1:]:
            error = irradiance_error(reference, lights_irradiance(rigs[layout], normals))
            assert error["relRMS"] < self.IRRADIANCE[layout], (layout, error)

    @pytest.mark.parametrize("layout, size", [("latlong", 64), ("angular", 64), ("mirroredBall", 64),
                                              ("cubeMapVerticalCross", 64)])
    def test_a_bright_texel_lands_where_it_is(self, tmp_path, layout, size):
        rgb = np.zeros_like(render(layout, size, supersample=1))
        h, w = rgb.shape[:2]
        # The source texel whose centre looks closest to SPOT.
        offsets = np.stack(np.meshgrid((np.arange(h) + 0.5), (np.arange(w) + 0.5), indexing="ij"), -1)
        if layout == "latlong":
            d = uv_to_direction(offsets[..., 1] / w, offsets[..., 0] / h)
            texel = np.radians(180.0 / h)
        elif layout in ("angular", "mirroredBall"):
            x, y = offsets[..., 1] / w * 2 - 1, 1 - offsets[..., 0] / h * 2
            f = layouts.angular_direction if layout == "angular" else layouts.ball_direction
            d = np.where((x * x + y * y <= 1)[..., None], f(x, y), 0.0)
            texel = math.pi * 2 / w * (math.pi if layout == "angular" else 2.0)
        else:
            face = w // 3
            d = np.zeros((h, w, 3))
            for name, (column, row) in layouts.CROSS_FACES.items():
                j, i = np.mgrid[row * face:(row + 1) * face, column * face:(column + 1) * face]
                s = (i - column * face + 0.5) / face * 2 - 1
                t = 1 - (j - row * face + 0.5) / face * 2
                d[j, i] = layouts.cross_face_direction(name, s, t)
            d = d / np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-300)
            texel = 2.0 / face
        j, i = np.unravel_index(np.argmax(d @ SPOT), (h, w))
        rgb[j, i] = 100.0
        target = d[j, i] / np.linalg.norm(d[j, i])
        # Its sub-texels may land in neighbouring latlong texels: take the
        # lights' energy centroid.
        lights = convert(dome_for(tmp_path, layout, rgb), n=8).lights
        centroid = sum(light.illuminance[0] * light.direction for light in lights)
        angle = math.acos(min(1.0, float(centroid @ target / np.linalg.norm(centroid))))
        # Measured, in texels: 0.0009, 0.0039, 0.024 and 0.067 (the cross's faces are the coarsest).
        share = {"latlong": 0.001, "angular": 0.005, "mirroredBall": 0.03, "cubeMapVerticalCross": 0.08}[layout]
        assert angle <= share * texel, (layout, math.degrees(angle), math.degrees(texel))


class TestAutomatic:
    def test_detection(self):
        assert detect_layout(100, 100, "latlong") == ("latlong", "EXR envmap header")
        assert detect_layout(64, 64)[0] == "angular"
        assert detect_layout(40, 30)[0] == "cubeMapVerticalCross"
        assert detect_layout(30, 70) == ("latlong", "default")

    def test_reported_and_used(self, tmp_path):
        rgb = render("angular", 64)
        write_rgb_exr(tmp_path / "probe.exr", rgb)
        path = make_dome_stage(tmp_path, "./probe.exr")  # format left automatic
        result = convert(path, n=16)
        assert (result.layout, result.layout_reason) == ("angular", "aspect ratio 1:1")
        assert result.report()["layout"] == "angular"

    def test_a_misshapen_map_is_bad_input(self, tmp_path):
        path = dome_for(tmp_path, "angular", np.ones((20, 30, 3), np.float32))
        with pytest.raises(BadInputError, match="square"):
            convert(path)
