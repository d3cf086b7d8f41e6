-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (4 lights)
-- texture: ./sun_sky.exr; N = 4; method irradiance-fit
-- axes: USD Z-up -> 3ds Max Z-up (unchanged); lights 1000 units from the origin, aimed at it
-- multiplier = illuminance / pi x 1 (Scanline standard lights); running again replaces the rig
(
    fn usdlightcutLight rigLayer lightName p c m beam angle illuminance = (
        local t = Targetobject name:(lightName + ".Target") pos:[0,0,0]
        local l = TargetDirectionallight name:lightName pos:p target:t rgb:c multiplier:m overShoot:true \
            hotspot:beam falloff:(beam * 1.02)
        -- The light's own shadows (the node's castShadows is only its render flag).
        l.baseObject.castShadows = true
        l.shadowGenerator = raytraceShadow()
        setUserProp l "usdlightcut_angle" angle
        setUserProp l "usdlightcut_illuminance" illuminance
        rigLayer.addNode l
        rigLayer.addNode t
        l
    )
    undo "usdlightcut rig" on (
        local rigLayer = LayerManager.getLayerFromName "usdlightcut /World/Env/Sky"
        if rigLayer == undefined then rigLayer = LayerManager.newLayerFromName "usdlightcut /World/Env/Sky"
        else (
            local old
            rigLayer.nodes &old
            -- Deleting a target light deletes its target: skip nodes already gone.
            for n in old where isValidNode n do delete n
        )
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [597.629,-358.5042,717.1571] (color 255 236.5402 210.1236) 24.61828 1000 "4.8918" "77.34061 71.74183 63.72977"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [-260.9526,857.0777,444.209] (color 102.7568 149.6009 255) 0.7172938 1000 "7.245" "0.9080657 1.322029 2.253445"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [-798.4013,-592.1061,109.388] (color 121.6923 162.6961 255) 0.5843765 1000 "7.245" "0.8761241 1.171331 1.835873"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [519.8879,90.41377,-849.4362] (color 224.9973 234.2042 255) 0.2740454 1000 "7.245" "0.7596429 0.7907273 0.8609389"
    )
)
