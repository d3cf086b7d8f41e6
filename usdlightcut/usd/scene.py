"""
Scene analysis: which effects of the dome's light the scene actually uses
=========================================================================

-   :func:`analyse_scene`: the surfaces the dome lights, how they reflect,
    whether they can shadow each other, whether a camera sees the dome.
-   :class:`SceneEffects`: the result, as a short list of effects:
    ``diffuse``, ``glossy`` (at which roughnesses), ``near-mirror``,
    ``shadows``, ``background``.

What is read, and the rules (USD, no rendering):

-   **Surfaces**: every visible gprim of purpose ``default`` or ``render``
    that the dome's light-link collection includes (``collection:lightLink``,
    ``ComputeMembershipQuery().IsPathIncluded``).
-   **Materials**: ``UsdShade.MaterialBindingAPI.ComputeBoundMaterial``
    with purpose ``full`` (it falls back to all-purpose bindings and
    resolves inherited and collection bindings as UsdShade defines them);
    then the surface shader of the universal render context, or of
    ``mtlx``. ``UsdPreviewSurface``: roughness, metallic,
    useSpecularWorkflow/specularColor, opacity; MaterialX
    ``ND_standard_surface_surfaceshader`` (specular_roughness, metalness,
    specular) and ``ND_open_pbr_surface_surfaceshader``
    (specular_roughness, base_metalness, specular_weight). An unauthored
    input takes the shader's documented default; an input driven by a
    texture takes the default too and is marked ``textured``. Unbound
    geometry is diffuse grey (no specular lobe).
-   **Reflection classes**: a specular lobe of roughness below
    :data:`usdlightcut.core.effects.NEAR_MIRROR` is near-mirror (distant lights cannot make it);
    below :data:`usdlightcut.core.effects.ROUGH` glossy, at that roughness (rounded to 0.05); at
    :data:`ROUGH` or above it is as broad as the cosine lobe and counts as
    diffuse. A surface has a diffuse lobe unless it is fully metallic.
-   **Shadows**: none only when the dome lights a single convex gprim
    (sphere, cube, cylinder, cone, capsule) or a single flat mesh (an
    extent of zero thickness); anything else can occlude.
-   **Background**: a camera sees the dome when the stage has a camera (the
    RenderSettings' camera if any) and the dome is visible.

This module reads USD and knows nothing of the cut.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pxr import Usd, UsdGeom, UsdLux, UsdShade

from usdlightcut.core.effects import rounded_roughness, surface_kind

__all__ = ["SurfaceLook", "SceneEffects", "analyse_scene"]

_CONVEX = ("Sphere", "Cube", "Cylinder", "Cone", "Capsule")

#: Shader id → (roughness, metalness, specular weight, opacity) input names and defaults.
_SHADERS = {
    "UsdPreviewSurface": (("roughness", 0.5), ("metallic", 0.0), (None, 1.0), ("opacity", 1.0)),
    "ND_standard_surface_surfaceshader": (
        ("specular_roughness", 0.2), ("metalness", 0.0), ("specular", 1.0), ("opacity", 1.0)),
    "ND_open_pbr_surface_surfaceshader": (
        ("specular_roughness", 0.3), ("base_metalness", 0.0), ("specular_weight", 1.0), ("geometry_opacity", 1.0)),
}


@dataclass(frozen=True)
class SurfaceLook:
    """How one lit gprim reflects light."""

    path: str
    material: str | None  #: the bound material's path, None when unbound
    shader: str | None  #: the surface shader's id
    roughness: float
    metallic: float
    specular: float  #: weight of the specular lobe (0: none)
    opacity: float
    textured: tuple[str, ...] = ()  #: inputs driven by a texture (read as their defaults)

    @property
    def kind(self) -> str:
        """``"diffuse"``, ``"glossy"`` or ``"near-mirror"``: what its specular lobe needs."""
        return surface_kind(self.roughness, self.specular)


@dataclass
class SceneEffects:
    """The effects of the dome's light that the scene uses."""

    surfaces: list[SurfaceLook] = field(default_factory=list)
    shadows: bool = False
    background: bool = False
    cameras: list[str] = field(default_factory=list)

    @property
    def diffuse(self) -> bool:
        """A diffuse lobe, or a specular one rough enough to count as diffuse (a rough metal)."""
        return not self.surfaces or any(look.metallic < 1.0 or look.kind == "diffuse" for look in self.surfaces)

    @property
    def glossy_roughness(self) -> tuple[float, ...]:
        """Distinct roughnesses (to 0.05) of the glossy surfaces, ascending."""
        return tuple(sorted({rounded_roughness(look.roughness) for look in self.surfaces if look.kind == "glossy"}))

    @property
    def near_mirror(self) -> bool:
        return any(look.kind == "near-mirror" for look in self.surfaces)

    def effects(self) -> list[str]:
        """
        The effects as names: ``diffuse``, ``glossy`` (with the roughnesses,
        e.g. ``glossy 0.3,0.5``), ``near-mirror``, ``shadows``, ``background``.
        """
        names = ["diffuse"] if self.diffuse else []
        if self.glossy_roughness:
            names.append("glossy " + ",".join(f"{r:g}" for r in self.glossy_roughness))
        if self.near_mirror:
            names.append("near-mirror")
        if self.shadows:
            names.append("shadows")
        if self.background:
            names.append("background")
        return names


def _input_value(shader: UsdShade.Shader, name: str | None, default: float) -> tuple[float, bool]:
    """A float input's value (a colour's largest channel), and whether a texture drives it."""
    if name is None:
        return default, False
    shader_input = shader.GetInput(name)
    if not shader_input:
        return default, False
    if shader_input.HasConnectedSource():
        return default, True
    value = shader_input.Get()
    if value is None:
        return default, False
    if hasattr(value, "__len__"):  # a colour: its largest channel
        return float(max(value)), False
    return float(value), False


def _surface_shader(material: UsdShade.Material) -> UsdShade.Shader | None:
    for context in ("", "mtlx"):  # the universal render context, then MaterialX
        source = material.ComputeSurfaceSource(context)[0]
        if source:
            return source
    return None


def _look(prim: Usd.Prim) -> SurfaceLook:
    path = str(prim.GetPath())
    material, _ = UsdShade.MaterialBindingAPI(prim).ComputeBoundMaterial(UsdShade.Tokens.full)
    if not material:
        return SurfaceLook(path, None, None, roughness=1.0, metallic=0.0, specular=0.0, opacity=1.0)
    shader = _surface_shader(material)
    shader_id = shader.GetIdAttr().Get() if shader else None
    names = _SHADERS.get(shader_id)
    if names is None:  # an unknown shader: treat it as the preview surface's defaults
        names = _SHADERS["UsdPreviewSurface"]
    values, textured = [], []
    for name, default in names:
        value, driven = _input_value(shader, name, default) if shader else (default, False)
        values.append(value)
        if driven:
            textured.append(name)
    roughness, metallic, specular, opacity = values
    if shader_id == "UsdPreviewSurface":
        workflow, _ = _input_value(shader, "useSpecularWorkflow", 0.0)
        if workflow:  # the specular colour sets the lobe's weight; black means none
            specular, driven = _input_value(shader, "specularColor", 0.0)
            if driven:
                specular = 1.0
                textured.append("specularColor")
    return SurfaceLook(path, str(material.GetPath()), shader_id, roughness=roughness, metallic=metallic,
                       specular=specular, opacity=opacity, textured=tuple(textured))


def _flat(prim: Usd.Prim) -> bool:
    extent = UsdGeom.Boundable(prim).GetExtentAttr().Get()
    if not extent:
        return False
    return any(abs(extent[1][axis] - extent[0][axis]) == 0.0 for axis in range(3))


def analyse_scene(stage: Usd.Stage, dome_path: str) -> SceneEffects:
    """
    The effects of the dome at ``dome_path`` that ``stage`` uses (see the
    module's rules).
    """
    dome = stage.GetPrimAtPath(dome_path)
    links = UsdLux.LightAPI(dome).GetLightLinkCollectionAPI().ComputeMembershipQuery()
    lit = []
    for prim in stage.Traverse():
        if not prim.IsA(UsdGeom.Gprim):
            continue
        imageable = UsdGeom.Imageable(prim)
        if imageable.ComputeVisibility() == UsdGeom.Tokens.invisible:
            continue
        if imageable.ComputePurpose() not in (UsdGeom.Tokens.default_, UsdGeom.Tokens.render):
            continue
        if not links.IsPathIncluded(prim.GetPath()):
            continue
        lit.append(prim)
    effects = SceneEffects(surfaces=[_look(prim) for prim in lit])
    only = lit[0] if len(lit) == 1 else None
    effects.shadows = len(lit) > 1 or (only is not None and only.GetTypeName() not in _CONVEX and not _flat(only))
    settings = [prim for prim in stage.Traverse() if prim.GetTypeName() == "RenderSettings"]
    cameras = []
    for prim in settings:
        cameras += [str(target) for target in prim.GetRelationship("camera").GetTargets()]
    if not settings:
        cameras = [str(prim.GetPath()) for prim in stage.Traverse() if prim.IsA(UsdGeom.Camera)]
    effects.cameras = cameras
    dome_visible = UsdGeom.Imageable(dome).ComputeVisibility() != UsdGeom.Tokens.invisible
    effects.background = bool(cameras) and dome_visible
    return effects
