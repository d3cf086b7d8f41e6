-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (96 lights)
-- texture: ./courtyard.exr; N = 96; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [678.8004,-734.3225,0.648778] (color 255 184.0199 103.5016) 0.1210084 1000 "4.4791" "0.380159 0.2743404 0.1543022"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [885.4182,-407.4477,223.6538] (color 255 184.6317 98.78348) 0.1182929 1000 "4.4954" "0.3716282 0.2690759 0.1439636"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [658.2207,-716.0635,232.376] (color 255 193.7539 124.3021) 0.09540031 1000 "4.603" "0.2997089 0.2277247 0.1460959"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [653.028,-747.0215,124.5521] (color 255 187.4991 113.3293) 0.09363649 1000 "5.2724" "0.2941677 0.2162987 0.1307365"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [875.402,-482.3783,-31.3465] (color 255 176.7145 85.91032) 0.09238002 1000 "6.4011" "0.2902204 0.2011221 0.09777619"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [25.95087,942.0417,-334.4906] (color 255 133.1664 80.68483) 0.1109697 1000 "7.245" "0.3486217 0.1820577 0.1103078"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [-220.1367,-928.0437,300.4577] (color 112.7386 147.801 255) 0.1148813 1000 "7.245" "0.1595627 0.2091878 0.3609102"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [-504.1343,-719.4472,477.7492] (color 97.00871 147.8444 255) 0.1137603 1000 "6.6927" "0.13596 0.2072074 0.3573885"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [-916.1913,393.8748,-73.86509] (color 255 147.7214 56.41809) 0.09465295 1000 "7.245" "0.297361 0.1722611 0.06579036"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [737.4307,-662.6894,130.5326] (color 255 194.2057 126.345) 0.07588358 1000 "5.8079" "0.2383953 0.1815597 0.1181178"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [747.3022,-616.0357,249.0772] (color 255 198.4899 132.8012) 0.07329795 1000 "6.7254" "0.2302723 0.1792421 0.1199233"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [-499.4854,-802.7639,325.7062] (color 114.2252 155.2055 255) 0.09191335 1000 "7.245" "0.1293451 0.17575 0.2887543"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [-515.7398,-559.2754,649.0173] (color 93.65204 143.4914 255) 0.09904435 1000 "6.9897" "0.1142764 0.1750916 0.311157"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [-595.5119,-597.4252,537.0742] (color 115.2851 155.8829 255) 0.08932367 1000 "7.245" "0.1268673 0.1715437 0.2806186"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [122.9203,-961.9775,243.9056] (color 216.8307 210.0435 255) 0.06370829 1000 "7.245" "0.170187 0.1648598 0.2001455"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [-390.0943,-883.0027,261.0225] (color 129.1173 159.837 255) 0.08488593 1000 "7.245" "0.1350299 0.1671563 0.266677"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [570.3386,-817.9255,75.57617] (color 255 183.8964 108.6667) 0.06909511 1000 "4.8729" "0.2170687 0.1565418 0.09250255"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [-623.5079,-400.7027,671.3235] (color 114.8621 152.7584 255) 0.08760919 1000 "7.245" "0.1239755 0.1648787 0.2752324"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-367.9193,-835.6971,407.7323] (color 102.846 150.1761 255) 0.08455323 1000 "7.245" "0.1071339 0.1564374 0.2656318"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [940.3411,-339.6394,-20.09375] (color 255 173.5328 78.50751) 0.0643486 1000 "5.2255" "0.2021571 0.1375721 0.06223863"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [-64.08458,-979.1676,192.6759] (color 234.587 211.94 255) 0.05281888 1000 "7.245" "0.1526521 0.1379151 0.1659354"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [942.2021,-308.7348,130.1461] (color 255 189.0527 109.6202) 0.05743931 1000 "6.2525" "0.1804509 0.1337833 0.07757281"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [48.83184,-996.2602,71.28162] (color 182.9239 170.1035 255) 0.06193305 1000 "7.245" "0.1395734 0.1297912 0.1945684"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-359.5502,-755.7925,547.2672] (color 80.47231 135.4691 255) 0.08251506 1000 "7.245" "0.08180681 0.1377156 0.2592287"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [804.3093,-593.7887,22.39539] (color 255 176.4936 94.64639) 0.05803311 1000 "7.245" "0.1823164 0.126187 0.06766898"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-360.9107,-634.4167,683.5634] (color 83.86073 135.6208 255) 0.08045314 1000 "7.245" "0.08312111 0.1344246 0.252751"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-211.088,-862.7463,459.4678] (color 82.768 129.5762 255) 0.08309925 1000 "7.245" "0.08473627 0.1326576 0.261064"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [-583.7924,802.2409,124.8835] (color 255 175.7392 124.9293) 0.05472533 1000 "7.245" "0.1719247 0.1184859 0.08422913"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [-331.0851,943.5274,11.78003] (color 255 129.0771 49.65508) 0.06432667 1000 "7.245" "0.2020882 0.1022939 0.03935178"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [919.6431,-298.9961,254.6722] (color 255 197.414 124.8487) 0.04679531 1000 "7.245" "0.1470118 0.1138125 0.07197736"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [-216.2303,-752.1874,622.4617] (color 75.48214 129.1604 255) 0.07446494 1000 "7.245" "0.06924776 0.1184926 0.2339385"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-290.9482,945.6104,145.4996] (color 255 142.1063 60.76997) 0.05857134 1000 "7.245" "0.1840073 0.1025435 0.04385144"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [-419.9976,899.6586,-119.2329] (color 255 133.3852 66.55327) 0.05966989 1000 "7.245" "0.1874585 0.09805568 0.0489254"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [911.9638,-360.5673,-195.7377] (color 255 154.1533 74.44212) 0.0542098 1000 "7.245" "0.1703051 0.1029533 0.04971716"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-451.6314,843.1181,291.8577] (color 255 248.6732 248.1278) 0.03655907 1000 "7.245" "0.1148537 0.1120041 0.1117584"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [554.9849,-792.293,-253.5027] (color 255 166.5576 115.6818) 0.05024003 1000 "7.245" "0.1578337 0.1030918 0.07160193"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [-296.7048,949.0918,-105.7871] (color 255 130.1869 49.4522) 0.06012409 1000 "7.245" "0.1888854 0.09643292 0.03663058"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [-69.00562,-836.323,543.8769] (color 68.1424 120.8244 255) 0.07542919 1000 "7.245" "0.06332375 0.1122803 0.2369678"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [-457.0333,889.4302,5.875856] (color 255 124.7299 61.28599) 0.06070481 1000 "7.245" "0.1907098 0.09328321 0.04583468"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [745.5624,-648.1777,-154.9271] (color 255 168.4512 94.19228) 0.04592632 1000 "6.8658" "0.1442818 0.09531159 0.05329505"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [-454.6567,874.8231,167.2476] (color 255 136.1447 81.96404) 0.0517358 1000 "7.245" "0.1625328 0.08677637 0.05224254"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [91.78269,-874.8947,475.5368] (color 71.53869 121.001 255) 0.06772339 1000 "7.245" "0.05968833 0.1009572 0.2127593"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [870.2922,-488.1177,65.82262] (color 255 183.4316 99.03338) 0.03993299 1000 "7.2167" "0.1254532 0.09024345 0.04872177"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [-42.52743,-713.2141,699.655] (color 76.12421 123.8125 255) 0.06178869 1000 "7.245" "0.05794841 0.09425044 0.1941149"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [-811.7009,563.8202,-152.4742] (color 255 151.2076 82.37936) 0.04411368 1000 "7.245" "0.1385872 0.08217821 0.04477147"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-425.0411,-498.7427,755.3779] (color 100.865 141.8654 255) 0.05182617 1000 "7.245" "0.06440199 0.09058058 0.1628167"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [-760.0021,561.0447,328.0635] (color 255 221.9468 231.7113) 0.03125867 1000 "7.245" "0.09820201 0.08547305 0.0892334"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [-210.9909,-627.2792,749.669] (color 93.87993 134.7154 255) 0.05314285 1000 "7.245" "0.06146491 0.08820063 0.1669532"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [127.3663,-756.5788,641.3784] (color 65.2887 117.4404 255) 0.05908643 1000 "7.245" "0.04752647 0.08548995 0.1856255"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [223.4761,960.7459,-164.395] (color 255 86.52196 7.402446) 0.05839538 1000 "7.245" "0.1834545 0.06224644 0.005325529"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [822.2297,-511.6946,249.2126] (color 255 200.9479 134.7915) 0.03225969 1000 "7.245" "0.1013468 0.07986443 0.05357133"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [956.6619,-212.8321,-198.7475] (color 255 162.9775 74.61517) 0.03788668 1000 "7.245" "0.1190245 0.07607182 0.03482758"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [-104.7148,992.6488,60.68922] (color 255 85.83609 0) 0.05765442 1000 "7.245" "0.1811267 0.06096944 0"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [844.9475,-500.4024,-188.8414] (color 255 159.5302 82.8572) 0.03815281 1000 "7.245" "0.1198606 0.07498587 0.03894634"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [-286.4353,921.3458,-262.8246] (color 255 123.4812 65.98788) 0.04337198 1000 "7.245" "0.1362571 0.06598114 0.03526008"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [-532.0423,701.916,-473.5451] (color 255 167.6392 152.2848) 0.03448522 1000 "7.245" "0.1083385 0.07122263 0.0646992"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [262.2367,-850.521,455.9012] (color 82.33988 135.3176 255) 0.04794867 1000 "7.245" "0.04864033 0.07993566 0.1506352"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [837.6042,-425.7333,-342.3016] (color 255 138.5355 66.33213) 0.03882645 1000 "7.245" "0.1219769 0.06626718 0.03172936"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [903.068,-239.3106,-356.6493] (color 255 155.5823 86.31679) 0.03509316 1000 "7.245" "0.1102484 0.06726548 0.03731877"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [264.8331,-916.7014,-299.2022] (color 255 166.1879 77.44406) 0.03369574 1000 "7.245" "0.1058583 0.06898966 0.03214939"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [481.3172,-834.8108,267.2541] (color 255 178.0114 147.7772) 0.03098906 1000 "7.245" "0.09735501 0.06796198 0.05641902"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-505.8496,-858.2366,86.86839] (color 255 192.4039 164.0003) 0.02770077 1000 "7.245" "0.08702452 0.06566218 0.05596882"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [-611.9891,-694.0254,379.2072] (color 141.4901 176.8778 255) 0.03217772 1000 "7.0972" "0.05609074 0.07011945 0.1010893"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [446.104,664.527,-599.4957] (color 255 204.2818 234.7812) 0.02578443 1000 "7.245" "0.08100417 0.06489286 0.0745814"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_064" [649.3682,-688.4773,-322.986] (color 255 149.8261 98.7285) 0.0332411 1000 "7.245" "0.10443 0.0613582 0.04043221"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_065" [800.433,-598.1928,-38.37181] (color 255 177.4098 104.4812) 0.0289324 1000 "7.245" "0.09089383 0.06323709 0.03724196"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_066" [315.2686,-730.801,605.4219] (color 57.75523 112.4492 255) 0.04537953 1000 "7.245" "0.03228949 0.06286751 0.142564"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_067" [821.2158,-570.5529,8.605657] (color 255 185.0395 134.3514) 0.0248979 1000 "7.245" "0.07821906 0.05675928 0.04121113"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_068" [-863.1417,-436.2973,-254.2266] (color 255 121.8959 24.08284) 0.0311641 1000 "7.245" "0.09790492 0.04680081 0.009246389"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_069" [-608.7159,-764.5487,-211.9677] (color 255 154.5605 83.28575) 0.02543419 1000 "7.245" "0.07990387 0.04843131 0.02609747"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_070" [798.0375,-555.2427,234.183] (color 255 210.8187 164.418) 0.01971278 1000 "7.0995" "0.06192954 0.05119962 0.03993071"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_071" [-783.4456,361.9778,505.1585] (color 255 124.3766 27.84044) 0.02828237 1000 "7.245" "0.08885169 0.04333752 0.009700665"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_072" [103.3519,950.1166,294.2735] (color 255 90.58798 16.37725) 0.03355696 1000 "7.245" "0.1054223 0.03745098 0.006770699"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_073" [882.3851,-47.38297,-468.1361] (color 255 165.551 90.27247) 0.02169657 1000 "7.245" "0.0681618 0.04425198 0.02412994"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_074" [772.1788,617.6333,-149.2279] (color 255 115.0253 44.505) 0.02724862 1000 "7.245" "0.08560407 0.03861424 0.01494042"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_075" [-929.5922,-241.2565,278.6642] (color 255 153.1697 47.1826) 0.02275372 1000 "7.245" "0.07148293 0.04293732 0.01322647"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_076" [999.9775,-4.522419,4.957262] (color 255 161.3037 101.1097) 0.01993631 1000 "7.245" "0.06263176 0.03961856 0.02483402"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_077" [970.2052,85.93417,226.5331] (color 255 157.2086 105.8107) 0.01978032 1000 "7.245" "0.06214171 0.03831064 0.02578534"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_078" [315.5021,-597.2174,-737.421] (color 255 202.3624 192.3821) 0.01578945 1000 "7.245" "0.04960402 0.03936466 0.03742324"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_079" [656.8629,-730.3792,-187.2894] (color 255 155.737 111.4053) 0.01900213 1000 "7.245" "0.05969694 0.03645891 0.02608062"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_080" [863.2559,-494.4384,101.5869] (color 255 202.8455 196.3131) 0.01510401 1000 "7.245" "0.04745065 0.03774569 0.03653013"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_081" [-221.7965,-697.339,-681.5604] (color 255 172.0317 147.4108) 0.01609124 1000 "7.245" "0.05055213 0.0341042 0.02922325"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_082" [609.7322,-120.9607,-783.3231] (color 255 132.0512 36.21324) 0.01909245 1000 "7.245" "0.05998071 0.03106089 0.008518023"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_083" [601.801,-622.5812,-500.2282] (color 255 153.381 118.3105) 0.0161341 1000 "7.245" "0.05068676 0.03048778 0.02351678"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_084" [640.2782,-684.2879,348.9898] (color 56.54324 116.0152 255) 0.0232863 1000 "7.245" "0.01622149 0.0332832 0.07315607"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_085" [-873.7,171.0942,-455.3846] (color 255 138.992 0) 0.01635416 1000 "7.245" "0.05137812 0.0280045 0"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_086" [898.3137,-428.4021,97.48885] (color 255 185.9306 115.6895) 0.01269725 1000 "7.245" "0.03988958 0.02908507 0.01809728"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_087" [-792.731,-300.4529,530.3825] (color 255 212.6984 224.061) 0.01054938 1000 "7.245" "0.03314185 0.02764398 0.02912077"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_088" [816.9849,142.8354,558.6893] (color 255 147.0402 137.4095) 0.01292702 1000 "7.245" "0.04061144 0.0234177 0.02188392"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_089" [-394.4522,-227.7371,-890.249] (color 255 122.2917 22.02598) 0.01506218 1000 "7.245" "0.04731922 0.02269312 0.004087262"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_090" [-157.9103,153.9877,975.3728] (color 255 157.802 119.3798) 0.01112431 1000 "7.245" "0.03494806 0.02162695 0.01636115"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_091" [782.4868,-432.8176,447.642] (color 245.6323 234.7609 255) 0.008132012 1000 "7.245" "0.02460896 0.02351979 0.02554747"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_092" [148.5614,-335.6542,930.1966] (color 255 134.6233 75.23364) 0.01130466 1000 "7.245" "0.03551465 0.01874942 0.01047803"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_093" [805.892,-583.618,-99.63987] (color 255 128.5543 74.43215) 0.01133572 1000 "7.245" "0.03561222 0.01795335 0.01039488"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_094" [585.097,-311.6121,748.7052] (color 255 150.6921 83.05108) 0.01006468 1000 "7.245" "0.03161911 0.0186853 0.01029804"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_095" [527.505,-846.4313,-72.75008] (color 255 157.2949 103.8772) 0.006948947 1000 "7.245" "0.02183076 0.01346614 0.008893012"
    )
)
