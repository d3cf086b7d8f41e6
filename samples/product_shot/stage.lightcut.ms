-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (24 lights)
-- texture: ../softbox_studio/softbox_studio.exr; N = 24; method irradiance-fit
-- axes: USD Y-up -> 3ds Max Z-up (x, y, z) -> (x, -z, y); lights 1000 units from the origin, aimed at it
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [-761.2616,-616.0011,202.5423] (color 163.3952 193.9163 255) 0.6542869 1000 "7.245" "1.317095 1.56312 2.055503"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [135.7381,809.5931,571.0816] (color 255 252.7908 249.3069) 0.4950416 1000 "7.245" "1.555219 1.541746 1.520498"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [256.328,-761.2009,595.7089] (color 255 221.292 170.893) 0.5481392 1000 "7.245" "1.72203 1.494398 1.15405"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [162.6702,897.7201,409.435] (color 250.7811 252.343 255) 0.4840414 1000 "7.245" "1.495502 1.504816 1.520661"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [-842.7675,-247.962,477.7634] (color 174.0521 201.0521 255) 0.5846334 1000 "7.245" "1.253639 1.448112 1.83668"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [-646.6165,-601.0598,469.696] (color 166.4798 196.0172 255) 0.5969265 1000 "7.245" "1.224312 1.441534 1.8753"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [110.2471,692.1299,713.3034] (color 252.1771 253.3931 255) 0.4507962 1000 "7.245" "1.40054 1.407294 1.416218"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [364.5461,-637.9271,678.3474] (color 255 220.7164 169.0192) 0.5001597 1000 "7.245" "1.571298 1.360044 1.041488"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [-950.3507,-245.0759,191.7587] (color 175.6671 202.0935 255) 0.5474411 1000 "7.245" "1.184779 1.363011 1.719837"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [503.6152,-539.139,675.0562] (color 255 221.1461 170.2214) 0.4514993 1000 "7.245" "1.418427 1.230116 0.9468495"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [368.1863,-814.3231,448.6833] (color 255 220.6006 169.1584) 0.4523702 1000 "7.245" "1.421163 1.229449 0.9427514"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [420.7071,-714.6884,558.7719] (color 255 220.083 167.3905) 0.4489439 1000 "7.245" "1.410399 1.217274 0.9258331"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [103.6317,545.4876,831.6873] (color 255 254.9762 254.8671) 0.3829796 1000 "7.245" "1.203166 1.203054 1.202539"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [546.7535,-623.8078,558.502] (color 255 220.85 169.4324) 0.4294853 1000 "7.245" "1.349268 1.168572 0.8965084"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [526.6785,-727.81,439.2065] (color 255 220.5021 168.5685) 0.3890396 1000 "7.245" "1.222204 1.056857 0.8079414"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [229.1385,-855.5095,464.3264] (color 255 225.1842 182.1813) 0.3364669 1000 "7.245" "1.057042 0.9334473 0.755189"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [639.7196,-620.127,454.094] (color 255 222.594 174.1084) 0.2910777 1000 "7.245" "0.9144477 0.7982374 0.6243648"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [186.9991,-676.7419,712.0757] (color 255 223.5121 176.457) 0.2659993 1000 "7.245" "0.8356615 0.7324723 0.5782679"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [41.90961,388.92,920.3178] (color 255 254.1402 253.1341) 0.2217939 1000 "7.245" "0.696786 0.6944367 0.6916875"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-419.2704,-725.3975,-545.9037] (color 247.897 250.1799 255) 0.09370718 1000 "7.245" "0.2861896 0.2888251 0.2943898"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [437.686,869.1789,-230.1283] (color 255 253.1624 250.0391) 0.08681883 1000 "7.245" "0.2727494 0.2707839 0.2674432"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-134.9691,884.6666,446.2604] (color 247.6873 250.028 255) 0.0725849 1000 "7.245" "0.2214928 0.223586 0.2280322"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [465.6908,-51.78863,883.4308] (color 250.8172 252.7421 255) 0.01753152 1000 "7.245" "0.05417346 0.05458922 0.05507691"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [834.4016,-485.7595,-260.4066] (color 236.8678 243.8953 255) 0.01640788 1000 "7.245" "0.04788156 0.04930214 0.05154689"
    )
)
