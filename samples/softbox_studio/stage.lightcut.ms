-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (64 lights)
-- texture: ./softbox_studio.exr; N = 64; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [626.1255,-352.0687,695.7115] (color 255 221.0496 170.0416) 0.3830048 1000 "5.6765" "1.203245 1.043047 0.8023598"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [750.474,-421.2883,509.22] (color 255 220.4242 168.3976) 0.3711019 1000 "5.4573" "1.165851 1.007772 0.7699081"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [710.5392,-528.1724,464.9387] (color 255 220.6689 169.0296) 0.3638467 1000 "5.739" "1.143058 0.9891662 0.7576887"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [539.3907,-536.591,648.9435] (color 255 221.956 172.7105) 0.3526507 1000 "5.739" "1.107885 0.964321 0.7503664"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [672.2316,-212.9104,709.0655] (color 255 221.9558 172.589) 0.3340163 1000 "5.3702" "1.049343 0.9133637 0.7102158"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [753.7834,-213.816,621.3641] (color 255 221.4696 171.3599) 0.3338399 1000 "5.9239" "1.048789 0.9108817 0.7047858"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [699.8723,-379.8035,604.9198] (color 255 220.3574 168.2237) 0.3267671 1000 "5.8504" "1.026569 0.8871065 0.6772284"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [579.6819,-452.1878,677.8607] (color 255 221.2219 170.5547) 0.311463 1000 "6.2543" "0.9784898 0.8488758 0.6544549"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [646.9331,-510.9203,566.0724] (color 255 220.5599 168.7879) 0.3093352 1000 "6.0802" "0.9718051 0.8405537 0.6432507"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [-165.5181,-901.6057,399.6386] (color 160.4143 191.9761 255) 0.3571507 1000 "7.245" "0.7058367 0.8447113 1.122022"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [813.0004,-226.3748,536.4558] (color 255 221.5998 171.6723) 0.2975012 1000 "6.1098" "0.9346275 0.8122087 0.6292142"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [-535.9707,-678.9485,501.7613] (color 170.5844 198.718 255) 0.3392216 1000 "7.245" "0.7129061 0.8304818 1.065696"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [875.3512,-225.1498,427.8644] (color 255 222.6851 174.4031) 0.2799196 1000 "6.2793" "0.8793935 0.7679524 0.6014467"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [777.5804,-311.8409,546.0073] (color 255 220.6202 168.9772) 0.2798936 1000 "6.4216" "0.8793116 0.7607604 0.5826809"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [785.7541,-452.588,421.6095] (color 255 220.6861 169.0079) 0.2757787 1000 "6.0802" "0.8663843 0.7497997 0.5742189"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [-665.4158,-683.2704,300.605] (color 169.823 198.2092 255) 0.3128731 1000 "7.245" "0.6545974 0.7640144 0.9829197"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [833.7928,-309.9467,456.8618] (color 255 221.2757 170.6546) 0.2704088 1000 "6.4216" "0.8495142 0.7371641 0.5685236"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [-296.045,-927.816,226.9688] (color 172.2 199.7742 255) 0.2978858 1000 "7.245" "0.6319644 0.7331603 0.9358358"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-340.8586,768.0389,542.1546] (color 253.7097 254.1425 255) 0.2314073 1000 "7.0362" "0.7233088 0.7245426 0.7269874"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-203.2018,470.4955,858.6868] (color 255 254.4755 253.6176) 0.2290174 1000 "6.4713" "0.7194793 0.7179994 0.7155788"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [-318.82,-787.4187,527.5657] (color 161.8515 192.9365 255) 0.297693 1000 "7.245" "0.5936016 0.7076082 0.9352302"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-229.1441,771.3212,593.7648] (color 251.986 253.1687 255) 0.2244082 1000 "6.5144" "0.6966661 0.6999361 0.7049991"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [-382.6124,809.3144,445.6657] (color 254.7949 254.8373 255) 0.2214963 1000 "6.9787" "0.6952916 0.6954073 0.6958513"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-505.6498,-785.3353,357.1649] (color 170.5447 198.6758 255) 0.2732847 1000 "7.245" "0.5741999 0.6689135 0.8585492"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [-246.4127,660.166,709.5503] (color 254.0463 254.4125 255) 0.2093529 1000 "6.7855" "0.6552417 0.6561862 0.6577015"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-330.3472,697.4406,635.9618] (color 254.5124 254.6219 255) 0.206928 1000 "6.5593" "0.6488404 0.6491197 0.6500835"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-172.0112,544.7677,820.756] (color 254.5058 254.711 255) 0.2065172 1000 "7.245" "0.6475354 0.6480574 0.6487928"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [-194.0209,610.5042,767.8806] (color 253.9427 254.3717 255) 0.2067472 1000 "6.7506" "0.6468223 0.6479152 0.6495155"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [-700.9235,-571.9388,426.1364] (color 172.2434 199.8177 255) 0.2649617 1000 "7.245" "0.5622577 0.6522691 0.8324016"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [-353.8904,-853.3892,382.7382] (color 167.9842 196.9719 255) 0.2684543 1000 "7.245" "0.5555822 0.6514547 0.8433739"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [-249.0743,823.3983,509.8796] (color 251.5263 252.9129 255) 0.2034141 1000 "7.245" "0.6303388 0.6338137 0.6390442"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-247.8732,854.2955,456.8786] (color 255 251.1446 245.1984) 0.200399 1000 "7.245" "0.6295719 0.6200532 0.6053728"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [-141.3728,-975.608,167.9365] (color 172.3153 199.9041 255) 0.2518748 1000 "7.245" "0.5347099 0.6203204 0.7912879"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [-244.5411,893.2104,377.326] (color 254.8127 255 254.6576) 0.191655 1000 "7.245" "0.6016598 0.602102 0.6012935"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-509.2488,-833.9172,212.7154] (color 172.1954 199.7717 255) 0.2450882 1000 "7.245" "0.5199405 0.6032066 0.7699673"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [-370.9626,851.854,369.7722] (color 255 254.5362 253.5464) 0.1842347 1000 "7.1855" "0.5787904 0.5777378 0.5754911"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [-787.0289,-592.6506,171.3209] (color 173.4865 200.7056 255) 0.2329707 1000 "7.245" "0.4979397 0.5760636 0.731899"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [-647.2494,-750.8404,131.5557] (color 172.0962 199.7438 255) 0.233186 1000 "7.245" "0.4944058 0.573833 0.7325755"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [-139.2602,349.454,926.5466] (color 255 254.7202 254.1958) 0.1688093 1000 "6.9162" "0.5303301 0.5297482 0.5286575"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [615.2495,-649.6632,446.5487] (color 255 223.5962 177.0897) 0.1880245 1000 "7.245" "0.5906963 0.5179509 0.4102206"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [824.7365,-357.7377,437.9879] (color 255 221.0043 169.8401) 0.187896 1000 "6.7352" "0.5902928 0.5115971 0.3931583"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [-118.1187,427.4256,896.3009] (color 253.9949 254.3776 255) 0.1617449 1000 "7.245" "0.5061337 0.5068962 0.5081365"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [-231.5742,718.2149,656.156] (color 251.9487 253.1405 255) 0.1593692 1000 "7.245" "0.4946821 0.4970221 0.5006731"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [657.7379,-593.2323,464.1727] (color 255 221.2983 170.7322) 0.1783702 1000 "7.0484" "0.5603664 0.4863064 0.3751867"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [-295.1232,573.7446,764.0154] (color 255 254.1829 252.9778) 0.1534675 1000 "7.245" "0.4821324 0.4805874 0.478309"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [600.447,-586.7421,543.3204] (color 255 222.0494 172.9962) 0.1685783 1000 "7.245" "0.5296045 0.46117 0.3592924"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [-409.439,-906.3981,103.9336] (color 179.1212 204.3869 255) 0.1736209 1000 "7.245" "0.3831409 0.4371844 0.5454461"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [600.2983,-589.8594,540.0998] (color 255 222.3145 173.7238) 0.1447627 1000 "7.245" "0.4547854 0.3964917 0.3098316"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [491.7775,-464.4297,736.5188] (color 255 225.8036 183.0166) 0.1364811 1000 "7.245" "0.4287681 0.3796761 0.307732"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [687.6344,-608.0118,396.8381] (color 255 222.3699 173.41) 0.1309958 1000 "7.245" "0.4115356 0.3588751 0.2798604"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [705.5226,-284.3602,649.1358] (color 255 220.6905 169.1461) 0.1252506 1000 "7.245" "0.3934863 0.3405439 0.2610066"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [634.6803,-460.0866,620.8875] (color 255 219.6843 166.3234) 0.1087779 1000 "7.1567" "0.3417359 0.294408 0.2228968"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [78.86302,826.6552,-557.1552] (color 246.7419 249.449 255) 0.08306373 1000 "7.245" "0.2525015 0.2552718 0.2609524"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [705.7481,-284.2858,648.9231] (color 255 220.5767 168.8287) 0.08831635 1000 "7.245" "0.277454 0.2399996 0.183695"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [-647.9531,-498.072,576.2648] (color 184.3772 207.8807 255) 0.09346874 1000 "7.245" "0.2123163 0.2393813 0.2936407"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [677.3389,-435.1297,593.1898] (color 255 218.184 162.2) 0.08070327 1000 "7.245" "0.2535368 0.216932 0.1612693"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [739.2756,-303.3676,601.1985] (color 255 219.231 165.2673) 0.06846731 1000 "7.245" "0.2150964 0.1849248 0.1394055"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [649.4409,-471.8048,596.3445] (color 255 218.2514 162.4057) 0.06626674 1000 "7.245" "0.2081831 0.1781814 0.1325888"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [18.47571,-749.6938,-661.5269] (color 249.1902 251.1081 255) 0.05082097 1000 "7.245" "0.1560212 0.157222 0.1596588"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [-181.7163,691.5183,699.1292] (color 255 249.8597 242.1243) 0.04958918 1000 "7.245" "0.155789 0.1526486 0.1479227"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [-694.4118,-325.6839,-641.6559] (color 255 246.5264 230.2486) 0.03121368 1000 "7.245" "0.09806068 0.09480212 0.08854247"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-152.4745,-211.6461,965.3794] (color 236.4291 243.1124 255) 0.02036616 1000 "7.245" "0.05932255 0.06099946 0.06398218"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [878.579,-119.8498,-462.3148] (color 255 240.6673 213.1791) 0.02004749 1000 "7.245" "0.06298104 0.05944109 0.05265192"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [878.6341,-467.8642,-95.42121] (color 198.4649 218.9904 255) 0.0157422 1000 "7.245" "0.03849096 0.04247174 0.04945558"
    )
)
