-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (64 lights)
-- texture: ./courtyard.exr; N = 64; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [690.6336,-720.5676,61.70626] (color 255 180.621 99.49111) 0.1353488 1000 "7.245" "0.4252108 0.3011843 0.1659007"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [-921.0252,389.0764,-18.22337] (color 255 145.9561 61.35764) 0.1454203 1000 "7.245" "0.4568513 0.2614911 0.1099267"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [634.1417,-750.5345,185.9093] (color 255 191.1461 119.9667) 0.1142536 1000 "6.6202" "0.3589384 0.2690576 0.1688653"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [864.1926,-502.3781,28.06003] (color 255 192.1456 157.8593) 0.1107374 1000 "7.245" "0.3478917 0.2621407 0.2153644"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [897.0567,-406.9831,172.2036] (color 255 183.1317 93.13816) 0.1139198 1000 "7.245" "0.3578896 0.2570232 0.1307183"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [762.4479,-621.3912,180.4056] (color 255 195.7458 123.4938) 0.101144 1000 "6.7254" "0.3177533 0.2439171 0.1538846"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [-453.4334,-558.399,694.686] (color 96.63365 141.8313 255) 0.145253 1000 "7.245" "0.1729272 0.2538089 0.4563257"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [-78.12412,-954.9855,286.1807] (color 133.032 151.2846 255) 0.1295745 1000 "7.245" "0.2123661 0.2415038 0.4070703"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [-492.1366,-700.8229,516.3804] (color 84.38253 141.48 255) 0.1382565 1000 "7.245" "0.1437302 0.2409852 0.4343457"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [-380.5544,-827.6957,412.4295] (color 86.31888 144.7326 255) 0.1351032 1000 "7.245" "0.143675 0.2409028 0.4244392"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [800.9114,-598.551,16.6627] (color 255 177.7587 86.74106) 0.09911011 1000 "7.245" "0.3113636 0.2170493 0.1059137"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [-238.9118,-926.6898,290.1157] (color 119.719 153.5606 255) 0.1205178 1000 "7.245" "0.1777557 0.228003 0.3786177"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [430.7696,872.0778,-232.2022] (color 255 132.0776 95.10434) 0.116657 1000 "7.245" "0.3664888 0.1898234 0.136685"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [686.5493,-675.0583,270.0856] (color 255 196.1845 136.0924) 0.0861719 1000 "7.245" "0.270717 0.2082764 0.1444805"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [-293.8332,951.4622,91.55183] (color 255 126.6681 50.83055) 0.1149385 1000 "7.245" "0.3610899 0.1793669 0.07197804"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [-313.6394,-733.7978,602.6368] (color 88.62191 139.661 255) 0.1242407 1000 "7.245" "0.1356484 0.2137711 0.3903137"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [-588.9008,-593.0421,549.0874] (color 109.4633 153.1466 255) 0.1123896 1000 "7.245" "0.1515668 0.2120523 0.3530822"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [-909.2452,321.5587,-264.3354] (color 255 152.5616 70.79425) 0.09900577 1000 "7.245" "0.3110358 0.1860867 0.08635117"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [615.9189,-787.8017,3.53126] (color 255 168.7819 90.56937) 0.08856234 1000 "7.245" "0.2782268 0.1841555 0.09881892"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-548.8211,-755.0017,358.8424] (color 83.00633 147.287 255) 0.1132466 1000 "7.245" "0.11581 0.2054939 0.3557746"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [559.9515,-783.6848,-268.8725] (color 255 161.6253 105.4433) 0.08988209 1000 "7.245" "0.2823729 0.1789749 0.116762"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-303.1432,938.4384,-165.6432] (color 255 124.3183 53.15172) 0.1072567 1000 "7.245" "0.3369568 0.164274 0.07023463"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [49.45301,-980.216,191.6534] (color 181.3857 182.4437 255) 0.08392823 1000 "7.245" "0.1875516 0.1886456 0.2636683"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-176.1784,-860.5511,477.9257] (color 97.27658 138.6032 255) 0.1114885 1000 "7.245" "0.1336128 0.1903763 0.3502514"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [-620.383,-412.9942,666.7538] (color 118.725 154.6513 255) 0.09709734 1000 "7.245" "0.1420232 0.1849995 0.3050403"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-689.7684,714.6827,115.966] (color 255 163.2437 107.2978) 0.08295187 1000 "7.245" "0.260601 0.1668292 0.1096546"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [827.2833,-544.3365,-138.9251] (color 255 173.7575 91.7746) 0.07912729 1000 "7.245" "0.2485857 0.1693868 0.0894661"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [-496.3915,854.0451,155.5716] (color 255 234.0251 244.6588) 0.05980623 1000 "7.245" "0.1878868 0.1724322 0.1802672"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [-412.9501,910.1201,-33.96409] (color 255 125.7445 61.45615) 0.09576948 1000 "7.245" "0.3008687 0.1483631 0.07251072"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [-138.7004,928.2445,-345.1438] (color 255 131.4562 81.31644) 0.0873096 1000 "7.245" "0.2742912 0.1414011 0.08746818"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [44.4674,-854.6744,517.2565] (color 85.92077 127.2685 255) 0.09937326 1000 "7.245" "0.1051907 0.1558117 0.3121903"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-77.71652,-738.0179,670.2908] (color 86.86746 127.5374 255) 0.09746607 1000 "7.245" "0.1043086 0.1531443 0.3061987"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [914.8604,-363.2272,-176.3419] (color 255 173.4981 79.44688) 0.06700611 1000 "7.2167" "0.2105059 0.143225 0.06558446"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [515.3756,-850.5655,104.5293] (color 255 163.4396 97.7465) 0.0679985 1000 "7.245" "0.2136236 0.1369199 0.08188613"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-71.15795,997.2278,-21.75482] (color 255 100.4952 8.411277) 0.0950437 1000 "7.245" "0.2985886 0.1176734 0.009849077"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [803.2396,-539.5159,252.4455] (color 255 209.2119 168.068) 0.05262239 1000 "7.245" "0.1653181 0.1356334 0.1089595"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [955.4943,-277.5499,99.98379] (color 255 207.215 113.1024) 0.05342981 1000 "7.245" "0.1678547 0.1364001 0.07445012"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [723.1243,-602.0442,-338.5764] (color 255 150.3353 95.9934) 0.06634437 1000 "7.245" "0.208427 0.1228781 0.07846122"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [362.4732,-883.703,-296.1117] (color 255 182.4283 119.8997) 0.05613112 1000 "7.245" "0.1763411 0.1261553 0.0829147"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [-251.5949,-610.9608,750.6177] (color 101.2267 137.0799 255) 0.07586171 1000 "7.245" "0.09460791 0.1281168 0.2383266"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [835.5276,-410.48,-365.2394] (color 255 155.4155 78.23216) 0.06097719 1000 "7.245" "0.1915655 0.116754 0.05877093"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [855.7129,-455.6599,245.2132] (color 255 212.3486 129.2022) 0.04402388 1000 "7.245" "0.1383051 0.1151722 0.0700758"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [956.3546,-203.4547,-209.7427] (color 255 159.1105 65.92066) 0.05190466 1000 "7.245" "0.1630633 0.1017455 0.0421539"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [274.6768,-782.0561,559.4112] (color 78.36431 130.1832 255) 0.06697816 1000 "7.245" "0.06466381 0.1074232 0.2104181"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [866.4274,-209.3625,-453.289] (color 255 147.2024 84.591) 0.04095155 1000 "7.245" "0.1286531 0.07426688 0.04267803"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-191.3806,-978.0872,81.96831] (color 255 151.5288 80.55394) 0.03866217 1000 "7.245" "0.1214608 0.07217572 0.03836921"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [545.3929,-684.691,483.4716] (color 139.8756 158.3446 255) 0.03993723 1000 "7.245" "0.06882234 0.07790959 0.1254665"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [-615.0288,-785.6413,-67.13674] (color 218.7026 212.6002 255) 0.0274644 1000 "7.245" "0.07400033 0.07193554 0.08628196"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [-35.73589,961.528,272.3726] (color 255 125.1403 53.16666) 0.03939559 1000 "7.245" "0.1237649 0.06073711 0.02580456"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [409.6208,-838.2541,359.9179] (color 120.7597 163.9334 255) 0.03582253 1000 "7.245" "0.0532952 0.07234918 0.1125398"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [157.4366,-673.8483,721.9018] (color 81.23581 113.6795 255) 0.04587355 1000 "7.245" "0.04591129 0.06424722 0.144116"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [993.1829,93.7845,69.22546] (color 255 162.5802 68.98816) 0.02922532 1000 "7.245" "0.09181406 0.05853783 0.02483954"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [905.3765,139.3034,-401.1085] (color 255 147.2112 92.12898) 0.03043452 1000 "7.245" "0.09561286 0.05519718 0.03454398"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [-812.2196,-527.791,248.4671] (color 255 158.166 77.69416) 0.0265798 1000 "7.245" "0.08350291 0.05179342 0.02544192"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [844.4651,475.2411,247.0316] (color 255 111.0258 33.33465) 0.03309662 1000 "7.245" "0.1039761 0.0452707 0.01359218"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [895.0776,98.83111,434.82] (color 255 154.1434 53.00856) 0.02378671 1000 "7.245" "0.07472815 0.04517198 0.01553424"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [94.95731,-614.3282,-783.316] (color 229.0491 214.4021 255) 0.01538445 1000 "7.245" "0.04341304 0.04063692 0.04833168"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [-516.3024,604.5965,606.5434] (color 255 171.6956 183.9437) 0.01704448 1000 "7.245" "0.0535468 0.03605393 0.03862588"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [-376.9889,-785.0543,-491.4968] (color 255 116.2202 55.59423) 0.02262391 1000 "7.245" "0.07107512 0.03239357 0.01549556"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [678.9797,-274.0417,681.093] (color 255 173.334 137.6311) 0.01594828 1000 "7.245" "0.05010299 0.03405708 0.02704208"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [529.2384,-234.1599,-815.5219] (color 255 161.9199 99.41267) 0.01692507 1000 "7.245" "0.05317167 0.03376295 0.02072917"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-444.2734,-272.2063,-853.5367] (color 255 120.9412 46.38424) 0.01739298 1000 "7.245" "0.05464166 0.0259154 0.009939265"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [20.31945,-95.59944,995.2125] (color 255 130.3656 17.9059) 0.01626597 1000 "7.245" "0.05110104 0.02612477 0.003588276"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [-653.901,-130.874,745.1748] (color 255 128.4814 17.97049) 0.01463835 1000 "7.245" "0.04598772 0.02317084 0.003240869"
    )
)
