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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [684.5343,-728.9596,-5.53561] (color 255 183.884 104.6998) 0.1002752 1000 "4.4791" "0.3150238 0.2271681 0.1293448"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [641.9731,-734.972,218.3728] (color 255 190.1884 118.3174) 0.09248392 1000 "4.603" "0.2905468 0.2167005 0.1348108"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [697.8027,-706.4225,118.4849] (color 255 187.779 112.3059) 0.09229507 1000 "5.2724" "0.2899535 0.2135183 0.1276999"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [-875.2887,414.7721,-248.6639] (color 255 150.7446 67.09522) 0.107298 1000 "7.245" "0.3370867 0.1992706 0.08869376"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [920.4766,-351.2466,171.3145] (color 255 189.4064 100.2384) 0.09073025 1000 "4.4954" "0.2850375 0.2117174 0.1120459"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [613.1803,-785.2523,85.95825] (color 255 185.9318 110.8581) 0.08735041 1000 "4.8729" "0.2744194 0.2000914 0.1193004"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [-91.78019,-968.2511,232.5212] (color 128.1113 157.5417 255) 0.09314244 1000 "7.245" "0.1470093 0.1807811 0.2926156"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [-247.3567,-936.7434,247.6418] (color 196.5226 199.3782 255) 0.07183309 1000 "7.245" "0.1739189 0.176446 0.2256703"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [-417.1874,-869.7998,263.4445] (color 137.6054 165.1021 255) 0.08269955 1000 "7.245" "0.1402001 0.1682153 0.2598083"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [743.1865,-635.7873,208.4423] (color 255 198.4788 132.1289) 0.066235 1000 "5.8079" "0.2080834 0.1619614 0.107819"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [-592.2961,-604.0618,533.1929] (color 119.0124 157.3771 255) 0.08577277 1000 "7.245" "0.1257626 0.1663032 0.2694631"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [-550.4418,-712.7438,434.7529] (color 108.2692 152.5752 255) 0.08589513 1000 "6.6927" "0.1145732 0.161459 0.2698475"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [-482.9331,-605.9946,632.0967] (color 90.0228 142.3848 255) 0.0849119 1000 "6.9897" "0.09417395 0.1489505 0.2667586"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [840.9104,-540.6768,-23.20091] (color 255 178.35 91.27108) 0.06206403 1000 "7.2167" "0.1949799 0.1363712 0.06978835"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [432.998,-864.958,-253.6934] (color 255 170.7821 121.5813) 0.06262305 1000 "7.245" "0.1967361 0.1317608 0.09380171"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [-306.3033,-874.9783,374.9549] (color 115.7428 149.3635 255) 0.07541064 1000 "7.245" "0.1075316 0.1387671 0.2369095"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [793.6382,-608.3682,-5.148052] (color 255 176.8274 94.95154) 0.05945981 1000 "7.245" "0.1867985 0.1295337 0.0695561"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [-547.0633,815.2352,190.0353] (color 255 171.3723 114.6588) 0.05973343 1000 "7.245" "0.1876581 0.1261153 0.08437898"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [889.7959,-455.0595,-34.41141] (color 255 176.4015 84.29305) 0.05919421 1000 "6.4011" "0.1859641 0.1286445 0.06147248"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-290.1792,943.2241,161.6304] (color 255 151.3705 82.16314) 0.06434488 1000 "7.245" "0.2021454 0.1199955 0.06513293"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [-453.0637,-706.8674,543.205] (color 87.53969 139.2791 255) 0.07909657 1000 "7.245" "0.08530456 0.135723 0.2484892"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [924.795,-378.8409,35.12669] (color 255 194.9165 114.6092) 0.05318239 1000 "7.245" "0.1670774 0.1277104 0.0750926"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [-430.2481,-797.7452,422.4798] (color 105.3401 148.8046 255) 0.07197805 1000 "7.245" "0.09341217 0.1319551 0.2261257"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [934.9193,-321.3845,-150.4587] (color 255 167.6063 71.74614) 0.05902287 1000 "5.2255" "0.1854258 0.1218766 0.05217092"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [888.7159,-448.9291,92.98769] (color 255 198.2334 172.1843) 0.05073347 1000 "7.245" "0.1593839 0.1239028 0.1076212"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-332.9485,-631.6402,700.1256] (color 84.13669 136.2397 255) 0.07873468 1000 "7.245" "0.08161336 0.1321538 0.2473523"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-810.2101,582.3677,-66.38842] (color 255 142.7369 71.52513) 0.06495352 1000 "7.245" "0.2040575 0.1142217 0.05723624"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [-582.7252,-484.7492,652.2649] (color 105.6325 150.0445 255) 0.07041502 1000 "7.245" "0.09163738 0.1301653 0.2212153"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [4.247922,-943.5791,331.12] (color 100.0633 137.5387 255) 0.07318559 1000 "7.245" "0.0902215 0.124011 0.2299193"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [-153.2386,937.3143,-312.9853] (color 255 135.576 86.0651) 0.06408291 1000 "7.245" "0.2013224 0.1070371 0.06794836"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [-517.9555,-795.2521,315.113] (color 142.0448 170.3612 255) 0.05788122 1000 "7.245" "0.1012914 0.1214837 0.1818392"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-145.4921,-913.4421,380.0731] (color 112.2463 142.6635 255) 0.06796435 1000 "7.245" "0.09398596 0.1194548 0.2135163"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [-79.73846,975.8498,-203.3692] (color 255 117.6031 50.35192) 0.06758489 1000 "7.245" "0.2123242 0.09792148 0.04192521"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [2.841698,-858.8406,512.2351] (color 84.18142 128.6564 255) 0.0742037 1000 "7.245" "0.07695758 0.117616 0.2331178"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-119.1375,-747.0761,653.9752] (color 79.03039 124.971 255) 0.07508284 1000 "7.245" "0.07310457 0.1156005 0.2358797"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [957.5484,-284.3755,47.23974] (color 255 189.1852 105.2761) 0.04661244 1000 "6.2525" "0.1464373 0.1086422 0.06045628"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [-439.1899,-506.7484,741.8344] (color 91.93971 139.7543 255) 0.06597507 1000 "7.245" "0.07472962 0.1135938 0.2072668"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [480.1319,-863.6302,153.6759] (color 255 170.1687 122.1682) 0.04895667 1000 "7.245" "0.1538019 0.1026363 0.07368508"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [-646.4543,-367.4277,668.6507] (color 119.8585 158.7069 255) 0.05659986 1000 "7.245" "0.08357841 0.1106677 0.1778137"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [-184.9319,-835.8604,516.8536] (color 87.72275 132.1949 255) 0.06742224 1000 "7.245" "0.07286602 0.1098063 0.2118132"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [-307.1265,931.1544,-196.5322] (color 255 138.6642 80.10981) 0.05460355 1000 "7.245" "0.1715421 0.09328133 0.053891"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [689.3761,-659.0011,300.7958] (color 255 200.5153 145.6227) 0.04174854 1000 "6.7254" "0.1311569 0.1031332 0.07489973"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [-303.9163,-737.4463,603.1648] (color 78.28546 131.409 255) 0.0664285 1000 "7.245" "0.06406859 0.1075448 0.2086913"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [790.5733,-581.9041,190.7396] (color 255 203.9661 159.8665) 0.03966762 1000 "7.245" "0.1246195 0.09967903 0.07812735"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [-309.325,950.9555,1.265593] (color 255 129.4539 65.00781) 0.05476038 1000 "7.245" "0.1720348 0.08733559 0.04385729"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-121.4094,991.2464,-51.86792] (color 255 137.1104 61.38867) 0.05222466 1000 "7.245" "0.1640686 0.08821766 0.03949785"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [-342.8368,935.4115,-86.41881] (color 255 137.5186 74.09844) 0.05174691 1000 "7.245" "0.1625677 0.08767092 0.04723925"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [838.6339,-502.3608,210.5392] (color 255 205.5323 126.9673) 0.03874309 1000 "7.245" "0.121715 0.0981034 0.06060323"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [182.4653,-842.7855,506.3783] (color 73.02313 121.087 255) 0.06581299 1000 "7.245" "0.05920819 0.09817905 0.2067576"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [-424.2995,903.3219,63.08348] (color 255 130.7807 72.58032) 0.05136471 1000 "7.245" "0.161367 0.08275958 0.04592969"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [24.18752,996.722,-77.20262] (color 255 94.59041 14.39075) 0.06393305 1000 "7.245" "0.2008516 0.07450447 0.01133492"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [-584.2932,809.6379,55.56952] (color 255 126.0278 70.46535) 0.05183011 1000 "7.245" "0.1628291 0.08047452 0.04499535"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [78.93425,-728.2212,680.7813] (color 84.68231 125.0804 255) 0.06117216 1000 "7.245" "0.0638199 0.0942655 0.192178"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [872.0694,-364.3444,-326.7233] (color 255 143.8778 75.45555) 0.04670268 1000 "7.245" "0.1467208 0.0827838 0.04341529"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [-917.0203,268.6704,-294.7709] (color 255 155.0475 58.01135) 0.04459327 1000 "7.245" "0.1400939 0.08518122 0.03187074"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [686.5741,-705.9109,-174.0857] (color 255 170.5183 106.6226) 0.04055258 1000 "6.8658" "0.1273997 0.08519208 0.05326935"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [944.286,-185.9966,-271.5311] (color 255 157.0218 68.47648) 0.04235842 1000 "7.245" "0.1330729 0.08194253 0.03573476"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [864.5303,-469.4208,-179.5313] (color 255 148.1655 70.97627) 0.04183929 1000 "7.245" "0.131442 0.07637323 0.03658534"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [-573.0653,776.3942,262.3131] (color 255 215.2585 194.6408) 0.03092347 1000 "7.245" "0.09714896 0.0820084 0.07415355"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [697.603,-635.9402,-330.0456] (color 255 142.8572 91.76871) 0.03902871 1000 "7.245" "0.1226123 0.06869036 0.04412536"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [-169.8022,-623.0366,763.5395] (color 94.04709 134.1645 255) 0.04716442 1000 "7.245" "0.0546474 0.07795819 0.1481714"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [332.5183,796.2992,-505.3109] (color 255 159.5513 163.0195) 0.03447223 1000 "7.245" "0.1082977 0.06776094 0.06923388"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [322.2439,-730.6639,601.9047] (color 102.8829 140.4034 255) 0.0420693 1000 "7.245" "0.05332342 0.07277001 0.1321646"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [777.1584,-613.7881,-138.8847] (color 255 174.5368 104.9686) 0.03147654 1000 "7.245" "0.09888647 0.06768364 0.04070579"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_064" [556.5059,-695.8744,453.9383] (color 124.5164 147.5196 255) 0.03901562 1000 "7.245" "0.05985147 0.07090846 0.1225712"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_065" [763.2632,-482.0665,-430.1641] (color 255 138.2888 79.28159) 0.03689383 1000 "7.245" "0.1159054 0.06285653 0.03603595"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_066" [460.6979,-886.7185,38.57177] (color 255 168.0606 108.399) 0.03118676 1000 "7.245" "0.09797611 0.06457225 0.04164907"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_067" [-71.26763,987.6323,139.6545] (color 255 113.8501 45.55325) 0.04045741 1000 "7.245" "0.1271007 0.05674674 0.02270528"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_068" [801.3237,-536.8389,-263.9778] (color 255 156.7091 88.47954) 0.03228862 1000 "7.245" "0.1014377 0.06233812 0.03519672"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_069" [782.3109,-555.6041,281.5914] (color 255 216.4672 157.8801) 0.02459168 1000 "7.0995" "0.07725705 0.06558282 0.04783274"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_070" [400.5963,-830.7811,386.4265] (color 135.5727 172.2804 255) 0.03090983 1000 "7.245" "0.0516272 0.06560578 0.09710608"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_071" [-483.0975,-872.0317,78.59656] (color 255 190.2136 168.5114) 0.02404877 1000 "7.245" "0.07555143 0.05635651 0.04992659"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_072" [842.6255,-231.1211,-486.3798] (color 255 150.8331 79.21343) 0.02695855 1000 "7.245" "0.08469278 0.05009598 0.02630904"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_073" [-888.5934,-393.4595,-235.7782] (color 255 137.9118 33.30211) 0.02856592 1000 "7.245" "0.08974249 0.04853547 0.01172005"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_074" [868.6453,-493.335,45.56223] (color 255 196.0181 110.6724) 0.02159315 1000 "7.245" "0.06783689 0.0521461 0.02944184"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_075" [910.0865,-411.9875,44.82126] (color 255 176.3483 89.12365) 0.02209404 1000 "7.245" "0.06941046 0.04800164 0.02425927"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_076" [672.5936,725.4389,146.138] (color 255 99.56447 19.03794) 0.03223623 1000 "7.245" "0.1012731 0.03954196 0.007560908"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_077" [-529.284,733.7628,425.9702] (color 227.0548 218.234 255) 0.01800442 1000 "7.245" "0.05036391 0.04840734 0.05656255"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_078" [-739.7429,-647.2025,184.1447] (color 255 200.5896 196.4675) 0.0183522 1000 "7.0972" "0.05765514 0.04535302 0.04442101"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_079" [995.2991,76.7909,-59.0157] (color 255 143.5504 83.8862) 0.02253955 1000 "7.245" "0.07081007 0.03986203 0.02329407"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_080" [888.4351,56.66135,-455.4917] (color 255 160.3451 95.60381) 0.02077051 1000 "7.245" "0.06525247 0.04103103 0.02446425"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_081" [974.5204,21.45226,223.2709] (color 255 164.3251 106.2943) 0.02010054 1000 "7.245" "0.0631477 0.04069315 0.02632252"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_082" [227.6094,-898.9084,-374.3763] (color 255 212.5771 190.6069) 0.01632475 1000 "7.245" "0.05128572 0.04275361 0.03833495"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_083" [-865.2525,-365.1608,343.505] (color 255 138.6165 29.62965) 0.02268181 1000 "7.245" "0.071257 0.03873489 0.008279688"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_084" [511.2496,-859.429,-2.392577] (color 255 181.51 129.6582) 0.01540988 1000 "7.245" "0.04841158 0.03445956 0.02461552"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_085" [-456.4373,481.9426,747.928] (color 255 143.4799 41.57438) 0.0175438 1000 "7.245" "0.05511546 0.03101161 0.008985848"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_086" [830.8611,100.5114,547.3274] (color 255 170.21 114.3069) 0.01428618 1000 "7.245" "0.04488135 0.02995785 0.02011861"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_087" [60.10048,-615.05,-786.1943] (color 255 187.2677 216.8767) 0.01263933 1000 "7.245" "0.03970763 0.02916061 0.03377121"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_088" [609.7464,-79.77807,-788.5714] (color 255 140.0218 84.84153) 0.01598674 1000 "7.245" "0.05022381 0.02757815 0.01671006"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_089" [705.1676,-310.6502,637.3658] (color 255 179.0797 97.22168) 0.01233767 1000 "7.245" "0.03875994 0.02722007 0.01477767"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_090" [304.8373,934.7975,182.2852] (color 255 69.1495 0.119289) 0.02251741 1000 "7.245" "0.07074054 0.01918303 3.309119e-05"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_091" [-135.91,-874.3824,-465.8152] (color 255 200.743 149.2249) 0.0104846 1000 "7.245" "0.03293834 0.02592996 0.01927537"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_092" [-508.152,-635.7728,-581.0116] (color 255 166.0301 139.2796) 0.01122496 1000 "7.245" "0.03526426 0.02296051 0.01926115"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_093" [-389.7098,-246.4382,-887.3525] (color 255 112.2571 42.0671) 0.0142526 1000 "7.245" "0.04477587 0.01971141 0.007386631"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_094" [-110.8599,43.54449,992.8816] (color 255 149.553 29.51638) 0.01141802 1000 "7.245" "0.03587077 0.02103757 0.004152058"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_095" [295.0151,-316.8978,901.4111] (color 255 129.712 101.6759) 0.01173871 1000 "7.245" "0.03687826 0.01875903 0.01470444"
    )
)
