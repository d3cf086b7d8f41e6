"""Scene analysis: materials, light links, occluders and cameras, as UsdShade and UsdLux define them."""

from __future__ import annotations

import pytest
from pxr import Sdf, Usd, UsdGeom, UsdLux, UsdShade

from usdlightcut.usd.scene import analyse_scene

DOME = "/World/Sky"


def stage_with(*gprims):
    """An in-memory stage: a dome and the given (path, type) gprims."""
    stage = Usd.Stage.CreateInMemory()
    UsdGeom.Xform.Define(stage, "/World")
    UsdLux.DomeLight.Define(stage, DOME)
    for path, type_name in gprims:
        stage.DefinePrim(path, type_name)
    return stage


def preview_material(stage, path, **inputs):
    material = UsdShade.Material.Define(stage, path)
    shader = UsdShade.Shader.Define(stage, path + "/Surface")
    shader.CreateIdAttr("UsdPreviewSurface")
    for name, value in inputs.items():
        kind = Sdf.ValueTypeNames.Int if name == "useSpecularWorkflow" else (
            Sdf.ValueTypeNames.Color3f if name == "specularColor" else Sdf.ValueTypeNames.Float)
        shader.CreateInput(name, kind).Set(value)
    material.CreateSurfaceOutput().ConnectToSource(shader.ConnectableAPI(), "surface")
    return material


def bind(stage, prim_path, material, purpose=UsdShade.Tokens.allPurpose):
    prim = stage.GetPrimAtPath(prim_path)
    UsdShade.MaterialBindingAPI.Apply(prim).Bind(material, materialPurpose=purpose)


def test_one_rough_sphere_is_diffuse_only():
    stage = stage_with(("/World/Ball", "Sphere"))
    bind(stage, "/World/Ball", preview_material(stage, "/World/Looks/Clay", roughness=1.0))
    effects = analyse_scene(stage, DOME)
    assert effects.effects() == ["diffuse"]


def test_unbound_geometry_is_diffuse_grey_and_a_flat_ground_casts_no_shadow_alone():
    stage = stage_with(("/World/Ground", "Mesh"))
    UsdGeom.Mesh(stage.GetPrimAtPath("/World/Ground")).CreateExtentAttr([(-1, 0, -1), (1, 0, 1)])
    effects = analyse_scene(stage, DOME)
    assert effects.effects() == ["diffuse"] and effects.surfaces[0].material is None


def test_chrome_is_near_mirror_and_two_objects_shadow_each_other():
    stage = stage_with(("/World/Ball", "Sphere"), ("/World/Box", "Cube"))
    bind(stage, "/World/Ball", preview_material(stage, "/World/Looks/Chrome", roughness=0.02, metallic=1.0))
    bind(stage, "/World/Box", preview_material(stage, "/World/Looks/Plastic", roughness=0.4))
    effects = analyse_scene(stage, DOME)
    assert effects.effects() == ["diffuse", "glossy 0.4", "near-mirror", "shadows"]
    chrome = next(look for look in effects.surfaces if look.path == "/World/Ball")
    assert chrome.kind == "near-mirror" and chrome.metallic == 1.0


def test_an_inherited_binding_reaches_the_child():
    stage = stage_with(("/World/Group/Ball", "Sphere"))
    bind(stage, "/World/Group", preview_material(stage, "/World/Looks/Gloss", roughness=0.3))
    (look,) = analyse_scene(stage, DOME).surfaces
    assert look.material == "/World/Looks/Gloss" and look.kind == "glossy"


def test_the_full_purpose_binding_wins_over_all_purpose():
    stage = stage_with(("/World/Ball", "Sphere"))
    bind(stage, "/World/Ball", preview_material(stage, "/World/Looks/Clay", roughness=1.0))
    bind(stage, "/World/Ball", preview_material(stage, "/World/Looks/Chrome", roughness=0.0, metallic=1.0),
         purpose=UsdShade.Tokens.full)
    (look,) = analyse_scene(stage, DOME).surfaces
    assert look.material == "/World/Looks/Chrome"
    # A preview-only binding is not what a final render uses.
    stage = stage_with(("/World/Ball", "Sphere"))
    bind(stage, "/World/Ball", preview_material(stage, "/World/Looks/Chrome", roughness=0.0),
         purpose=UsdShade.Tokens.preview)
    (look,) = analyse_scene(stage, DOME).surfaces
    assert look.material is None


def test_a_collection_binding_is_resolved():
    stage = stage_with(("/World/A", "Sphere"), ("/World/B", "Sphere"))
    material = preview_material(stage, "/World/Looks/Gloss", roughness=0.5)
    world = stage.GetPrimAtPath("/World")
    collection = Usd.CollectionAPI.Apply(world, "shiny")
    collection.CreateIncludesRel().AddTarget("/World/B")
    UsdShade.MaterialBindingAPI.Apply(world).Bind(collection, material, bindingName="shiny")
    looks = {look.path: look for look in analyse_scene(stage, DOME).surfaces}
    assert looks["/World/B"].material == "/World/Looks/Gloss" and looks["/World/A"].material is None


def test_the_domes_light_link_collection_decides_what_it_lights():
    stage = stage_with(("/World/Lit", "Sphere"), ("/World/Unlit", "Sphere"))
    bind(stage, "/World/Unlit", preview_material(stage, "/World/Looks/Chrome", roughness=0.0))
    links = UsdLux.LightAPI(stage.GetPrimAtPath(DOME)).GetLightLinkCollectionAPI()
    links.CreateExcludesRel().AddTarget("/World/Unlit")
    effects = analyse_scene(stage, DOME)
    assert [look.path for look in effects.surfaces] == ["/World/Lit"]
    assert effects.effects() == ["diffuse"]  # one sphere left: no shadows, no mirror


def test_a_specular_workflow_with_black_specular_has_no_lobe():
    stage = stage_with(("/World/Ball", "Sphere"))
    bind(stage, "/World/Ball", preview_material(stage, "/World/Looks/Matte", roughness=0.2,
                                                useSpecularWorkflow=1, specularColor=(0, 0, 0)))
    assert analyse_scene(stage, DOME).effects() == ["diffuse"]


def test_a_textured_roughness_reads_as_its_default_and_says_so():
    stage = stage_with(("/World/Ball", "Sphere"))
    material = preview_material(stage, "/World/Looks/Textured")
    surface = UsdShade.Shader(stage.GetPrimAtPath("/World/Looks/Textured/Surface"))
    texture = UsdShade.Shader.Define(stage, "/World/Looks/Textured/Rough")
    texture.CreateIdAttr("UsdUVTexture")
    surface.CreateInput("roughness", Sdf.ValueTypeNames.Float).ConnectToSource(
        texture.CreateOutput("r", Sdf.ValueTypeNames.Float))
    bind(stage, "/World/Ball", material)
    (look,) = analyse_scene(stage, DOME).surfaces
    assert look.roughness == 0.5 and look.textured == ("roughness",)


def test_materialx_standard_surface():
    stage = stage_with(("/World/Ball", "Sphere"))
    material = UsdShade.Material.Define(stage, "/World/Looks/Car")
    shader = UsdShade.Shader.Define(stage, "/World/Looks/Car/Paint")
    shader.CreateIdAttr("ND_standard_surface_surfaceshader")
    shader.CreateInput("specular_roughness", Sdf.ValueTypeNames.Float).Set(0.05)
    shader.CreateInput("metalness", Sdf.ValueTypeNames.Float).Set(1.0)
    material.CreateSurfaceOutput("mtlx").ConnectToSource(shader.ConnectableAPI(), "out")
    bind(stage, "/World/Ball", material)
    effects = analyse_scene(stage, DOME)
    assert effects.effects() == ["near-mirror"]  # fully metallic: no diffuse lobe


@pytest.mark.parametrize("visible", [True, False])
def test_a_camera_sees_the_dome_unless_it_is_invisible(visible):
    stage = stage_with(("/World/Ball", "Sphere"))
    UsdGeom.Camera.Define(stage, "/World/Cam")
    if not visible:
        UsdGeom.Imageable(stage.GetPrimAtPath(DOME)).MakeInvisible()
    effects = analyse_scene(stage, DOME)
    assert effects.background is visible and effects.cameras == ["/World/Cam"]
    assert ("background" in effects.effects()) is visible


def test_render_settings_name_the_camera():
    stage = stage_with(("/World/Ball", "Sphere"))
    UsdGeom.Camera.Define(stage, "/World/Cam")
    settings = stage.DefinePrim("/Render/Settings", "RenderSettings")
    settings.CreateRelationship("camera").AddTarget("/World/Cam")
    assert analyse_scene(stage, DOME).cameras == ["/World/Cam"]


def test_the_conversion_reports_the_scenes_effects(tmp_path, cli):
    import json
    import os
    import shutil

    from conftest import SAMPLES

    shutil.copytree(os.path.join(SAMPLES, "courtyard"), tmp_path / "courtyard")
    stage = str(tmp_path / "courtyard" / "stage.usda")
    # The command in this process (conftest's cli), at a fixed N: the scene is read whatever N is.
    process = cli(stage, "-n", 8, "--json", "--force")
    assert process.returncode == 0, process.stderr
    # A sphere on a ground plane, no materials, no camera.
    assert json.loads(process.stdout)["scene"] == {"effects": ["diffuse", "shadows"], "surfaces": 2, "cameras": []}
    text = cli(stage, "-n", 8, "--force")
    assert "the scene uses: diffuse, shadows (2 lit surfaces, no camera)" in text.stdout
