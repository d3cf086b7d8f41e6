-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (24 lights)
-- texture: ./softbox_studio.exr; N = 24; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [-351.2713,-914.1034,202.5423] (color 163.3952 193.9163 255) 0.9814305 1000 "7.245" "1.975643 2.344679 3.083255"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [-287.2439,768.9972,571.0816] (color 255 252.7908 249.3069) 0.7425625 1000 "7.245" "2.332829 2.312619 2.280746"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [602.587,-531.0554,595.7089] (color 255 221.292 170.893) 0.8222088 1000 "7.245" "2.583045 2.241597 1.731075"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [-307.9835,858.7835,409.435] (color 250.7811 252.343 255) 0.726062 1000 "7.245" "2.243253 2.257224 2.280991"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [-605.8771,-636.1251,477.7634] (color 174.0521 201.0521 255) 0.8769504 1000 "7.245" "1.880459 2.172168 2.755021"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [-259.4564,-843.8413,469.696] (color 166.4798 196.0172 255) 0.8953901 1000 "7.245" "1.836468 2.162301 2.812951"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [-250.5882,654.5256,713.3034] (color 252.1771 253.3931 255) 0.6761946 1000 "7.245" "2.100811 2.110941 2.124328"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [634.6697,-370.1881,678.3474] (color 255 220.7164 169.0192) 0.7502395 1000 "7.245" "2.356947 2.040066 1.562232"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [-700.4899,-687.4173,191.7587] (color 175.6671 202.0935 255) 0.8211615 1000 "7.245" "1.777168 2.044517 2.579755"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [705.713,-215.1005,675.0562] (color 255 221.1461 170.2214) 0.6772488 1000 "7.245" "2.12764 1.845175 1.420274"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [726.0202,-521.1313,448.6833] (color 255 220.6006 169.1584) 0.6785552 1000 "7.245" "2.131744 1.844173 1.414127"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [721.6872,-408.5848,558.7719] (color 255 220.083 167.3905) 0.6734161 1000 "7.245" "2.115599 1.825911 1.38875"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [-182.9961,524.222,831.6873] (color 255 254.9762 254.8671) 0.5744694 1000 "7.245" "1.804749 1.80458 1.803808"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [785.4063,-266.8566,558.502] (color 255 220.85 169.4324) 0.644228 1000 "7.245" "2.023902 1.752858 1.344763"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [820.022,-366.9626,439.2065] (color 255 220.5021 168.5685) 0.5835594 1000 "7.245" "1.833306 1.585285 1.211912"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [626.1945,-626.3238,464.3264] (color 255 225.1842 182.1813) 0.5047004 1000 "7.245" "1.585563 1.400171 1.132784"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [864.0769,-217.1859,454.094] (color 255 222.594 174.1084) 0.4366168 1000 "7.245" "1.371672 1.197356 0.9365473"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [500.3169,-492.5761,712.0757] (color 255 223.5121 176.457) 0.3989989 1000 "7.245" "1.253492 1.098708 0.8674018"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-158.1652,357.7694,920.3178] (color 255 254.1402 253.1341) 0.3326908 1000 "7.245" "1.045179 1.041655 1.037531"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-0.400032,-837.8478,-545.9037] (color 247.897 250.1799 255) 0.1405608 1000 "7.245" "0.4292844 0.4332376 0.4415847"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [-55.54219,971.574,-230.1283] (color 255 253.1624 250.0391) 0.1302282 1000 "7.245" "0.4091241 0.4061759 0.4011648"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-559.22,698.6592,446.2604] (color 247.6873 250.028 255) 0.1088774 1000 "7.245" "0.3322393 0.335379 0.3420483"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [429.1944,187.9951,883.4308] (color 250.8172 252.7421 255) 0.02629729 1000 "7.245" "0.08126019 0.08188383 0.08261536"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [965.4928,-3.479265,-260.4066] (color 236.8678 243.8953 255) 0.02461183 1000 "7.245" "0.07182234 0.07395321 0.07732034"
    )
)
