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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [626.1258,-352.0736,695.7087] (color 255 221.1501 170.3552) 0.3827444 1000 "5.6765" "1.202427 1.042811 0.8032928"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [750.4697,-421.2747,509.2375] (color 255 220.7277 169.2212) 0.3704357 1000 "5.4573" "1.163758 1.007348 0.7722841"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [710.5516,-528.1453,464.9504] (color 255 220.8304 169.4939) 0.3633444 1000 "5.739" "1.14148 0.9885239 0.7587215"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [539.3972,-536.5854,648.9428] (color 255 221.5517 171.5548) 0.3532002 1000 "5.739" "1.109611 0.9640632 0.7465059"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [672.2339,-212.906,709.0646] (color 255 221.6147 171.6422) 0.3343492 1000 "5.3702" "1.050389 0.9128687 0.7070237"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [753.7873,-213.8132,621.3602] (color 255 221.4099 171.1252) 0.3339462 1000 "5.9239" "1.049123 0.9109264 0.7040449"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [699.9168,-379.7431,604.9063] (color 255 220.7496 169.2809) 0.3260225 1000 "5.8504" "1.02423 0.8866603 0.6799317"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [579.6693,-452.1911,677.8692] (color 255 221.2616 170.6852) 0.3112054 1000 "6.2543" "0.9776806 0.8483262 0.6544141"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [646.8727,-511.048,566.0262] (color 255 220.8198 169.4889) 0.3088012 1000 "6.0802" "0.9701275 0.8400916 0.6448072"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [-165.5172,-901.606,399.6383] (color 164.0045 194.349 255) 0.3525661 1000 "7.245" "0.7123707 0.8441752 1.107619"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [813.0014,-226.3774,536.4532] (color 255 221.4925 171.342) 0.2976106 1000 "6.1098" "0.9349713 0.8121142 0.6282349"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [-535.9717,-678.9471,501.7621] (color 169.6449 198.0845 255) 0.3406524 1000 "7.245" "0.7119704 0.8313266 1.070191"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [875.3519,-225.1526,427.8614] (color 255 222.0322 172.7489) 0.2808053 1000 "6.2793" "0.882176 0.7681236 0.597627"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [777.5779,-311.8422,546.0102] (color 255 220.9461 169.8325) 0.2794928 1000 "6.4216" "0.8780524 0.7607932 0.5847914"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [785.7541,-452.5803,421.6179] (color 255 220.8971 169.6447) 0.2754804 1000 "6.0802" "0.8654473 0.7497051 0.5757591"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [-665.4162,-683.2702,300.6046] (color 171.4376 199.2804 255) 0.3112759 1000 "7.245" "0.6574478 0.7642224 0.9779021"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [833.7931,-309.9484,456.86] (color 255 221.3035 170.7792) 0.2703188 1000 "6.4216" "0.8492316 0.7370115 0.5687495"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [-296.0444,-927.8149,226.9739] (color 169.9076 198.2748 255) 0.3001948 1000 "7.245" "0.6283849 0.7332976 0.9430897"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-340.8579,768.037,542.1579] (color 253.2815 253.9117 255) 0.2316229 1000 "7.0362" "0.7227608 0.7245593 0.7276648"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-203.2015,470.4974,858.6858] (color 254.8698 254.8916 255) 0.2286622 1000 "6.4713" "0.717997 0.7180582 0.7183636"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [-318.8212,-787.4168,527.5678] (color 164.3114 194.5463 255) 0.2951575 1000 "7.245" "0.5974909 0.7074351 0.9272647"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-229.1431,771.324,593.7615] (color 254.079 254.5072 255) 0.2229955 1000 "6.5144" "0.6980306 0.6992069 0.7005609"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [-382.6037,809.3146,445.6729] (color 253.1741 253.8538 255) 0.2224031 1000 "6.9787" "0.6936972 0.6955595 0.6987"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-505.6504,-785.3362,357.162] (color 169.795 198.1692 255) 0.2741333 1000 "7.245" "0.5734512 0.6692797 0.8612152"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [-246.4105,660.1681,709.5491] (color 254.2181 254.4987 255) 0.2090304 1000 "6.7855" "0.6546749 0.6553976 0.6566885"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-330.3447,697.4403,635.9634] (color 253.3215 253.886 255) 0.2076046 1000 "6.5593" "0.6479162 0.64936 0.6522091"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-172.0118,544.7689,820.755] (color 254.8214 254.8862 255) 0.2063923 1000 "7.245" "0.6479464 0.6481113 0.6484006"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [-194.022,610.5046,767.8799] (color 254.672 254.8001 255) 0.2062053 1000 "6.7506" "0.6469799 0.6473053 0.6478132"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [-700.9209,-571.9414,426.1371] (color 172.3596 199.8967 255) 0.2647583 1000 "7.245" "0.562205 0.6520259 0.8317627"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [-353.8909,-853.3879,382.7406] (color 166.8502 196.212 255) 0.2693655 1000 "7.245" "0.553705 0.6511444 0.8462367"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [-249.0701,823.4023,509.8753] (color 253.8099 254.3851 255) 0.2022568 1000 "7.245" "0.6324432 0.6338763 0.6354086"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-247.8733,854.2988,456.8725] (color 255 250.4582 243.2874) 0.2009543 1000 "7.245" "0.6313165 0.6200721 0.6023189"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [-141.3738,-975.6084,167.9337] (color 169.7732 198.2399 255) 0.2539738 1000 "7.245" "0.5312118 0.6202828 0.7978822"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [-244.5455,893.2115,377.3204] (color 254.8887 255 254.617) 0.1917176 1000 "7.245" "0.6020358 0.6022987 0.601394"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-509.2489,-833.9181,212.7112] (color 172.1089 199.7279 255) 0.2448279 1000 "7.245" "0.5191274 0.6024338 0.7691494"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [-370.9782,851.8461,369.7748] (color 253.5876 254.1813 255) 0.1845697 1000 "7.1855" "0.5766311 0.5779811 0.5798427"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [-787.0299,-592.6484,171.3238] (color 174.5401 201.3819 255) 0.2322357 1000 "7.245" "0.4993833 0.5761814 0.7295901"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [-647.2499,-750.8404,131.5534] (color 174.3026 201.2149 255) 0.2312035 1000 "7.245" "0.4964869 0.5731447 0.7263471"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [-139.264,349.4549,926.5456] (color 254.0799 254.455 255) 0.1689916 1000 "6.9162" "0.5289872 0.5297681 0.5309027"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [615.2484,-649.6694,446.5412] (color 255 222.4966 174.1091) 0.1890282 1000 "7.245" "0.5938495 0.5181549 0.4054691"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [824.73,-357.7442,437.9948] (color 255 221.1916 170.4358) 0.187753 1000 "6.7352" "0.5898436 0.511641 0.3942371"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [-118.1175,427.4251,896.3013] (color 254.3101 254.5922 255) 0.1617082 1000 "7.245" "0.5066467 0.5072088 0.5080212"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [-231.5742,718.2184,656.1522] (color 253.8413 254.3288 255) 0.1584884 1000 "7.245" "0.4956435 0.4965954 0.4979059"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [657.7781,-593.2333,464.1144] (color 255 221.1334 170.3255) 0.1785156 1000 "7.0484" "0.5608233 0.4863403 0.3745982"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [-295.1261,573.745,764.014] (color 253.9334 254.2176 255) 0.1538725 1000 "7.245" "0.4813827 0.4819215 0.4834046"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [600.4411,-586.7709,543.2959] (color 255 221.6299 171.7839) 0.1688945 1000 "7.245" "0.5305976 0.461162 0.3574435"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [-409.4339,-906.4,103.9371] (color 175.7303 202.1821 255) 0.1759672 1000 "7.245" "0.3809677 0.4383128 0.5528173"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [600.2932,-589.8572,540.1079] (color 255 221.7815 172.1903) 0.1451077 1000 "7.245" "0.4558694 0.396484 0.3078286"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [491.7826,-464.4358,736.5116] (color 255 223.8994 177.8262) 0.1376522 1000 "7.245" "0.4324472 0.3797046 0.3015704"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [687.6513,-607.9913,396.8403] (color 255 221.8141 172.0834) 0.1314019 1000 "7.245" "0.4128113 0.3590877 0.2785802"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [705.5047,-284.3536,649.158] (color 255 221.2496 170.6139) 0.1251426 1000 "7.245" "0.3931471 0.3411123 0.2630446"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [634.8822,-460.0918,620.6772] (color 255 220.6371 168.9189) 0.1084848 1000 "7.1567" "0.3408152 0.2948882 0.2257653"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [78.86353,826.6549,-557.1555] (color 243.0853 247.0586 255) 0.08389761 1000 "7.245" "0.2512569 0.2553637 0.2635721"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [705.7393,-284.2888,648.9313] (color 255 221.3705 170.9121) 0.08820275 1000 "7.245" "0.2770971 0.2405534 0.1857226"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [-647.9584,-498.0521,576.2759] (color 176.3729 202.6266 255) 0.09588904 1000 "7.245" "0.2083583 0.2393731 0.3012443"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [677.0742,-435.6522,593.1085] (color 255 219.8762 166.7806) 0.08035915 1000 "7.245" "0.2524557 0.2176823 0.1651165"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [739.2337,-303.3498,601.259] (color 255 220.7372 169.2049) 0.06820881 1000 "7.245" "0.2142843 0.1854922 0.142188"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [649.5066,-471.0939,596.8347] (color 255 219.9564 167.0236) 0.06594544 1000 "7.245" "0.2071737 0.1787026 0.1356976"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [18.47799,-749.6829,-661.5392] (color 246.5239 249.5341 255) 0.05123083 1000 "7.245" "0.1555966 0.1574965 0.1609464"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [-181.7212,691.5145,699.1316] (color 255 246.3111 232.735) 0.05027609 1000 "7.245" "0.157947 0.1525651 0.1441561"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [-694.4174,-325.7018,-641.6408] (color 255 243.3142 221.9413) 0.03153935 1000 "7.245" "0.09908378 0.09454308 0.08623838"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-152.412,-211.6289,965.3931] (color 237.3329 243.6207 255) 0.0202488 1000 "7.245" "0.05920618 0.06077476 0.06361349"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [878.5603,-119.8837,-462.3415] (color 255 235.861 198.6953) 0.02042633 1000 "7.245" "0.0641712 0.05935484 0.05000201"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [878.6577,-467.8228,-95.40686] (color 199.278 219.3311 255) 0.01562758 1000 "7.245" "0.03836726 0.0422281 0.04909549"
    )
)
