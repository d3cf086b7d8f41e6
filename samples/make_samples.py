"""
Make the samples: synthetic environment maps, one stage per sample, and
(with ``--golden``) each sample's expected rig layer.

    python samples/make_samples.py            # textures + stages
    python samples/make_samples.py --golden   # … and the golden rigs (.usda, .ms, .json)

The three real HDRIs (courtyard, studio, sunset; CC0, see LICENSE.txt) are
copied from ``--hdri DIR`` when they are missing. The synthetic maps are
computed here, deterministically:

-   ``sun_sky``: a blue sky over a grey ground and a sun disc 2° in radius
    whose radiance is 1e5 times the ground's — on a Z-up stage, the dome
    turned by ``orientToStageUpAxis``.
-   ``softbox_studio``: three rectangular softboxes of different colours on
    a dark studio, the dome under a rotated parent transform.

Three scenes (#5) reuse those maps and differ in what the dome's light does:

-   ``turntable``: a matte clay bust on a turntable, a camera (studio HDRI):
    diffuse and shadows only.
-   ``product_shot``: a glossy bottle (MaterialX standard_surface, roughness
    0.3) with a chrome cap and a matte sweep (softbox map): hybrid mode.
-   ``interior``: a room lit through a window, a table and a stool, a rough
    varnished floor (roughness 0.75), a camera inside (courtyard HDRI).
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys

import numpy as np
import OpenEXR
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

HERE = os.path.dirname(os.path.abspath(__file__))

SUPERSAMPLE = 8  # sub-texels per side for anti-aliased shapes


def texel_grid(height: int, width: int, supersample: int = SUPERSAMPLE) -> np.ndarray:
    """Directions of sub-texel centres, shape (H, W, s*s, 3), latlong convention."""
    offsets = (np.arange(supersample) + 0.5) / supersample
    v = (np.arange(height)[:, None] + offsets[None, :]).reshape(-1) / height
    u = (np.arange(width)[:, None] + offsets[None, :]).reshape(-1) / width
    theta = np.pi * v[:, None]
    phi = 2 * np.pi * u[None, :]
    d = np.stack(
        np.broadcast_arrays(np.sin(phi) * np.sin(theta), np.cos(theta), -np.cos(phi) * np.sin(theta)),
        -1,
    )
    d = d.reshape(height, supersample, width, supersample, 3).transpose(0, 2, 1, 3, 4)
    return d.reshape(height, width, supersample * supersample, 3)


def sun_sky(height: int = 256, width: int = 512) -> np.ndarray:
    d = texel_grid(height, width)
    up = d[..., 1]
    sky = np.array([0.35, 0.55, 1.0])
    ground = np.array([0.2, 0.2, 0.2])
    rgb = np.where(up[..., None] >= 0, sky, ground).mean(axis=2)
    sun_dir = np.array([0.5, 0.6, 0.3])
    sun_dir /= np.linalg.norm(sun_dir)
    inside = (d @ sun_dir) >= np.cos(np.radians(2.0))
    sun = np.array([1.0, 0.92, 0.8]) * 2.0e4
    rgb = rgb + inside.mean(axis=2)[..., None] * (sun - sky)
    return rgb.astype(np.float32)


def softbox_studio(height: int = 256, width: int = 512) -> np.ndarray:
    d = texel_grid(height, width)
    rgb = np.full(d.shape[:3] + (3,), 0.02)
    # Floor bounce: a little light from below.
    rgb = rgb + np.where(d[..., 1:2] < 0, 0.05, 0.0)
    boxes = [  # (centre azimuth°, elevation°, half width°, half height°, RGB radiance)
        (30.0, 35.0, 18.0, 12.0, (60.0, 52.0, 40.0)),  # warm key
        (-60.0, 20.0, 25.0, 15.0, (12.0, 14.0, 18.0)),  # cool fill
        (170.0, 45.0, 8.0, 25.0, (40.0, 40.0, 40.0)),  # rim strip
    ]
    azimuth = np.degrees(np.arctan2(d[..., 0], d[..., 2]))
    elevation = np.degrees(np.arcsin(np.clip(d[..., 1], -1, 1)))
    for az, el, hw, hh, colour in boxes:
        daz = (azimuth - az + 180.0) % 360.0 - 180.0
        inside = (np.abs(daz) <= hw) & (np.abs(elevation - el) <= hh)
        rgb = rgb + inside[..., None] * np.array(colour)
    return rgb.mean(axis=2).astype(np.float32)


def write_exr(path: str, rgb: np.ndarray) -> None:
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    OpenEXR.File(header, {"RGB": np.ascontiguousarray(rgb)}).write(path)


def _scene_geometry(stage: Usd.Stage, z_up: bool) -> None:
    """A unit sphere resting on a ground plane: the canonical test scene."""
    sphere = UsdGeom.Sphere.Define(stage, "/World/Geo/Sphere")
    sphere.CreateRadiusAttr(1.0)
    sphere.AddTranslateOp().Set(Gf.Vec3d(0, 0, 1) if z_up else Gf.Vec3d(0, 1, 0))
    ground = UsdGeom.Mesh.Define(stage, "/World/Geo/Ground")
    s = 10.0
    points = [(-s, -s, 0), (s, -s, 0), (s, s, 0), (-s, s, 0)] if z_up else [(-s, 0, s), (s, 0, s), (s, 0, -s), (-s, 0, -s)]
    ground.CreatePointsAttr([Gf.Vec3f(*p) for p in points])
    ground.CreateFaceVertexCountsAttr([4])
    ground.CreateFaceVertexIndicesAttr([0, 1, 2, 3])
    ground.CreateExtentAttr([Gf.Vec3f(-s, -s, 0) if z_up else Gf.Vec3f(-s, 0, -s), Gf.Vec3f(s, s, 0) if z_up else Gf.Vec3f(s, 0, s)])


def make_stage(name: str, texture: str, *, z_up=False, dome_type="DomeLight", setup=None) -> str:
    folder = os.path.join(HERE, name)
    path = os.path.join(folder, "stage.usda")
    layer = Sdf.Layer.CreateNew(path) if not os.path.exists(path) else Sdf.Layer.FindOrOpen(path)
    layer.Clear()
    stage = Usd.Stage.Open(layer)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z if z_up else UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    world = UsdGeom.Xform.Define(stage, "/World")
    stage.SetDefaultPrim(world.GetPrim())
    _scene_geometry(stage, z_up)
    env = UsdGeom.Xform.Define(stage, "/World/Env")
    cls = UsdLux.DomeLight_1 if dome_type == "DomeLight_1" else UsdLux.DomeLight
    dome = cls.Define(stage, "/World/Env/Sky")
    dome.CreateTextureFileAttr(Sdf.AssetPath(texture))
    dome.CreateTextureFormatAttr("latlong")
    if setup:
        setup(stage, env, dome)
    layer.Save()
    return path


def _courtyard(stage, env, dome):
    pass  # the plain case: identity transform, default emission


def _studio(stage, env, dome):
    dome.CreateIntensityAttr(2.0)
    dome.CreateExposureAttr(-0.5)
    dome.CreateColorAttr(Gf.Vec3f(1.0, 0.95, 0.9))


def _sunset(stage, env, dome):
    dome.CreatePoleAxisAttr("Y")
    UsdGeom.Xformable(dome).AddRotateYOp().Set(135.0)


def _sun_sky(stage, env, dome):
    UsdLux.DomeLight(dome.GetPrim()).OrientToStageUpAxis()


def _softbox(stage, env, dome):
    env.AddRotateYOp().Set(30.0)
    env.AddTranslateOp().Set(Gf.Vec3d(0.0, 2.0, 0.0))
    dome.CreateIntensityAttr(1.5)


def _preview_material(stage, path, *, colour, roughness, metallic=0.0):
    from pxr import UsdShade

    material = UsdShade.Material.Define(stage, path)
    shader = UsdShade.Shader.Define(stage, path + "/Surface")
    shader.CreateIdAttr("UsdPreviewSurface")
    shader.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).Set(Gf.Vec3f(*colour))
    shader.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(roughness)
    shader.CreateInput("metallic", Sdf.ValueTypeNames.Float).Set(metallic)
    material.CreateSurfaceOutput().ConnectToSource(shader.ConnectableAPI(), "surface")
    return material


def _standard_surface(stage, path, *, colour, roughness):
    from pxr import UsdShade

    material = UsdShade.Material.Define(stage, path)
    shader = UsdShade.Shader.Define(stage, path + "/Surface")
    shader.CreateIdAttr("ND_standard_surface_surfaceshader")
    shader.CreateInput("base_color", Sdf.ValueTypeNames.Color3f).Set(Gf.Vec3f(*colour))
    shader.CreateInput("specular_roughness", Sdf.ValueTypeNames.Float).Set(roughness)
    material.CreateSurfaceOutput("mtlx").ConnectToSource(shader.ConnectableAPI(), "surface")
    return material


def _bind(prim, material):
    from pxr import UsdShade

    UsdShade.MaterialBindingAPI.Apply(prim.GetPrim()).Bind(material)


def _box(stage, path, low, high):
    """An axis-aligned box from corner ``low`` to ``high``: a unit Cube scaled and moved."""
    cube = UsdGeom.Cube.Define(stage, path)
    cube.CreateSizeAttr(1.0)
    centre = [(a + b) / 2 for a, b in zip(low, high)]
    cube.AddTranslateOp().Set(Gf.Vec3d(*centre))
    cube.AddScaleOp().Set(Gf.Vec3f(*[b - a for a, b in zip(low, high)]))
    return cube


def _upright_cylinder(stage, path, *, radius, height, y):
    """A Y-axis Cylinder centred at height ``y``."""
    cylinder = UsdGeom.Cylinder.Define(stage, path)
    cylinder.CreateRadiusAttr(radius)
    cylinder.CreateHeightAttr(height)
    cylinder.CreateAxisAttr("Y")
    cylinder.AddTranslateOp().Set(Gf.Vec3d(0, y, 0))
    return cylinder


def _camera(stage, position, target):
    camera = UsdGeom.Camera.Define(stage, "/World/Camera")
    camera.CreateFocalLengthAttr(35.0)
    look = Gf.Matrix4d().SetLookAt(Gf.Vec3d(*position), Gf.Vec3d(*target), Gf.Vec3d(0, 1, 0)).GetInverse()
    camera.AddTransformOp().Set(look)
    return camera


def _scene_stage(name: str, texture: str, build) -> str:
    """A Y-up stage with a plain dome of ``texture`` and the scene ``build`` makes."""
    path = os.path.join(HERE, name, "stage.usda")
    layer = Sdf.Layer.CreateNew(path) if not os.path.exists(path) else Sdf.Layer.FindOrOpen(path)
    layer.Clear()
    stage = Usd.Stage.Open(layer)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    world = UsdGeom.Xform.Define(stage, "/World")
    stage.SetDefaultPrim(world.GetPrim())
    build(stage)
    UsdGeom.Xform.Define(stage, "/World/Env")
    dome = UsdLux.DomeLight.Define(stage, "/World/Env/Sky")
    dome.CreateTextureFileAttr(Sdf.AssetPath(texture))
    dome.CreateTextureFormatAttr("latlong")
    layer.Save()
    return path


def _turntable(stage):
    clay = _preview_material(stage, "/World/Looks/Clay", colour=(0.55, 0.5, 0.45), roughness=0.95)
    grey = _preview_material(stage, "/World/Looks/Turntable", colour=(0.18, 0.18, 0.18), roughness=1.0)
    base = _upright_cylinder(stage, "/World/Geo/Turntable", radius=1.2, height=0.1, y=0.05)
    _upright_cylinder(stage, "/World/Geo/Bust/Neck", radius=0.25, height=0.6, y=0.4)
    head = UsdGeom.Sphere.Define(stage, "/World/Geo/Bust/Head")
    head.CreateRadiusAttr(0.5)
    head.AddTranslateOp().Set(Gf.Vec3d(0, 1.1, 0))
    # Bound on the bust's parent: its children inherit the clay.
    _bind(UsdGeom.Xform.Define(stage, "/World/Geo/Bust"), clay)
    _bind(base, grey)
    _camera(stage, (0.0, 1.2, 5.0), (0.0, 0.8, 0.0))


def _product_shot(stage):
    sweep = _preview_material(stage, "/World/Looks/Sweep", colour=(0.8, 0.8, 0.8), roughness=1.0)
    ceramic = _standard_surface(stage, "/World/Looks/Ceramic", colour=(0.1, 0.3, 0.6), roughness=0.3)
    chrome = _preview_material(stage, "/World/Looks/Chrome", colour=(0.9, 0.9, 0.9), roughness=0.05, metallic=1.0)
    floor = UsdGeom.Mesh.Define(stage, "/World/Geo/Sweep")
    s = 4.0
    floor.CreatePointsAttr([Gf.Vec3f(-s, 0, s), Gf.Vec3f(s, 0, s), Gf.Vec3f(s, 0, -s), Gf.Vec3f(-s, 0, -s)])
    floor.CreateFaceVertexCountsAttr([4])
    floor.CreateFaceVertexIndicesAttr([0, 1, 2, 3])
    floor.CreateExtentAttr([Gf.Vec3f(-s, 0, -s), Gf.Vec3f(s, 0, s)])
    bottle = _upright_cylinder(stage, "/World/Geo/Bottle/Body", radius=0.35, height=1.2, y=0.6)
    cap = _upright_cylinder(stage, "/World/Geo/Bottle/Cap", radius=0.15, height=0.25, y=1.325)
    _bind(floor, sweep)
    _bind(bottle, ceramic)
    _bind(cap, chrome)
    _camera(stage, (0.0, 1.0, 4.0), (0.0, 0.7, 0.0))


def _interior(stage):
    plaster = _preview_material(stage, "/World/Looks/Plaster", colour=(0.75, 0.72, 0.68), roughness=1.0)
    wood = _preview_material(stage, "/World/Looks/Varnish", colour=(0.35, 0.22, 0.12), roughness=0.75)
    room = "/World/Room"
    # A 6 x 3 x 6 room, walls 0.2 thick; the window, 2 wide and 1.2 high, in the wall at x = +3.
    parts = {
        "Floor": ((-3.2, -0.2, -3.2), (3.2, 0.0, 3.2)),
        "Ceiling": ((-3.2, 3.0, -3.2), (3.2, 3.2, 3.2)),
        "WallBack": ((-3.2, 0.0, -3.2), (3.2, 3.0, -3.0)),
        "WallLeft": ((-3.2, 0.0, -3.0), (-3.0, 3.0, 3.0)),
        "WallFront": ((-3.2, 0.0, 3.0), (3.2, 3.0, 3.2)),
        "WallRightBelow": ((3.0, 0.0, -3.0), (3.2, 0.9, 3.0)),
        "WallRightAbove": ((3.0, 2.1, -3.0), (3.2, 3.0, 3.0)),
        "WallRightNear": ((3.0, 0.9, 1.0), (3.2, 2.1, 3.0)),
        "WallRightFar": ((3.0, 0.9, -3.0), (3.2, 2.1, -1.0)),
        "TableTop": ((0.2, 0.72, -0.8), (1.8, 0.8, 0.8)),
        "TableLeg0": ((0.25, 0.0, -0.75), (0.35, 0.72, -0.65)),
        "TableLeg1": ((1.65, 0.0, -0.75), (1.75, 0.72, -0.65)),
        "TableLeg2": ((0.25, 0.0, 0.65), (0.35, 0.72, 0.75)),
        "TableLeg3": ((1.65, 0.0, 0.65), (1.75, 0.72, 0.75)),
        "Stool": ((-0.6, 0.0, -0.2), (-0.2, 0.45, 0.2)),
    }
    for name, (low, high) in parts.items():
        box = _box(stage, f"{room}/{name}", low, high)
        _bind(box, wood if name == "Floor" else plaster)
    _camera(stage, (-2.5, 1.6, 2.5), (1.0, 0.9, -0.5))


SCENES = {
    # name: (texture, relative to the scene's folder; builder)
    "turntable": ("../studio/studio.exr", _turntable),
    "product_shot": ("../softbox_studio/softbox_studio.exr", _product_shot),
    "interior": ("../courtyard/courtyard.exr", _interior),
}


SAMPLES = {
    # name: (texture file, kwargs)
    "courtyard": ("courtyard.exr", {"setup": _courtyard}),
    "studio": ("studio.exr", {"setup": _studio}),
    "sunset": ("sunset.exr", {"dome_type": "DomeLight_1", "setup": _sunset}),
    "sun_sky": ("sun_sky.exr", {"z_up": True, "setup": _sun_sky}),
    "softbox_studio": ("softbox_studio.exr", {"setup": _softbox}),
}

SYNTHETIC = {"sun_sky.exr": sun_sky, "softbox_studio.exr": softbox_studio}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--hdri", default=os.path.join(HERE, "..", "..", "shared", "hdri"),
                        help="folder with courtyard.exr, studio.exr, sunset.exr")
    parser.add_argument("--golden", action="store_true", help="also write the golden rig layers")
    args = parser.parse_args(argv)
    for name, (texture, options) in SAMPLES.items():
        folder = os.path.join(HERE, name)
        os.makedirs(folder, exist_ok=True)
        target = os.path.join(folder, texture)
        if texture in SYNTHETIC:
            write_exr(target, SYNTHETIC[texture]())
        elif not os.path.exists(target):
            shutil.copyfile(os.path.join(args.hdri, texture), target)
        stage_path = make_stage(name, "./" + texture, **options)
        print(f"wrote {os.path.relpath(stage_path)}")
        if args.golden:
            from usdlightcut import convert

            base = os.path.join(folder, "stage.lightcut")
            picture = os.path.join(folder, "preview.png") if name == "courtyard" else None  # the README's figure
            result = convert(stage_path, force=True, maxscript=base + ".ms", json_path=base + ".json", preview=picture)
            print(f"wrote {os.path.relpath(result.output_path)} (+ .ms, .json; {len(result.lights)} lights)")
    for name, (texture, build) in SCENES.items():
        os.makedirs(os.path.join(HERE, name), exist_ok=True)
        stage_path = _scene_stage(name, texture, build)
        print(f"wrote {os.path.relpath(stage_path)}")
        if args.golden:
            from usdlightcut import convert

            base = os.path.join(HERE, name, "stage.lightcut")
            result = convert(stage_path, force=True, maxscript=base + ".ms", json_path=base + ".json")
            print(f"wrote {os.path.relpath(result.output_path)} (+ .ms, .json; {len(result.lights)} lights, "
                  f"{result.plan.dome_mode})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
