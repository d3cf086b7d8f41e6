-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (64 lights)
-- texture: ./sunset.exr; N = 64; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [982.3367,168.8204,80.71091] (color 255 110.3515 49.9458) 0.1490476 1000 "7.245" "0.4682469 0.2026343 0.09171359"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [914.4752,315.3398,253.5665] (color 255 160.904 111.4037) 0.06991989 1000 "7.245" "0.2196598 0.1386044 0.09596434"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [939.0721,-167.3655,300.2205] (color 255 172.7541 124.4805) 0.06395412 1000 "7.245" "0.2009178 0.1361151 0.09807982"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [959.3074,95.4647,265.7362] (color 255 125.5869 71.31458) 0.07825184 1000 "7.245" "0.2458354 0.1210734 0.06875156"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [-993.5168,55.67103,-99.12154] (color 255 151.7826 144.4535) 0.06534138 1000 "7.245" "0.205276 0.1221856 0.1162857"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [834.0116,515.4198,196.8936] (color 255 214.8076 173.1579) 0.04578232 1000 "7.245" "0.1438294 0.1211594 0.09766743"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [850.917,256.9744,458.1533] (color 224.4431 229.8427 255) 0.04178374 1000 "7.245" "0.1155376 0.1183171 0.1312675"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [850.4748,-378.4369,365.3465] (color 188.1289 216.0244 255) 0.04470662 1000 "7.245" "0.1036185 0.1189829 0.14045"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [703.3181,685.5701,187.9821] (color 255 195.1219 169.7566) 0.04577748 1000 "7.245" "0.1438142 0.1100443 0.09573884"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [770.8282,481.328,417.3096] (color 223.6861 231.7996 255) 0.04028275 1000 "7.245" "0.1110115 0.1150381 0.126552"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [891.4326,30.4953,452.1261] (color 224.0037 230.7168 255) 0.04004087 1000 "7.245" "0.1105015 0.1138131 0.1257921"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [181.1092,962.7422,200.8158] (color 195.7555 207.7361 255) 0.04425201 1000 "7.245" "0.1067226 0.1132542 0.1390218"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [811.3001,-172.6828,558.5452] (color 191.1816 214.9236 255) 0.04290575 1000 "7.245" "0.1010581 0.1136081 0.1347924"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [-546.5252,797.4746,255.6256] (color 143.7275 186.5246 255) 0.04957591 1000 "7.245" "0.08778501 0.1139244 0.1557473"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [-666.9215,-473.3225,575.4837] (color 82.38476 134.5643 255) 0.06733056 1000 "7.245" "0.06833903 0.1116225 0.2115252"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [940.9268,-323.8697,98.81891] (color 255 170.5279 119.0976) 0.0475534 1000 "7.245" "0.1493934 0.0999049 0.06977408"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [643.1099,408.9439,647.4369] (color 150.2563 171.5104 255) 0.0505182 1000 "7.245" "0.09351691 0.1067451 0.1587076"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [420.3319,840.4547,341.9897] (color 202.9803 203.1145 255) 0.04225618 1000 "7.245" "0.1056705 0.1057403 0.1327517"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-894.2826,-320.8571,311.9445] (color 79.72774 169.7257 255) 0.05528779 1000 "7.245" "0.05430605 0.1156076 0.1736917"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-823.5664,513.8603,240.179] (color 136.1316 185.8595 255) 0.04803602 1000 "7.245" "0.08056301 0.109992 0.1509096"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [828.4186,-535.443,164.3882] (color 255 196.5735 171.5108) 0.04171308 1000 "7.245" "0.1310455 0.1010199 0.08814009"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [618.5533,661.5865,423.9046] (color 243.4565 229.7816 255) 0.03651256 1000 "7.245" "0.1095149 0.1033635 0.1147076"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [-836.9513,207.9357,506.2364] (color 44.08761 126.5365 255) 0.0717742 1000 "7.245" "0.03898474 0.1118907 0.2254853"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [679.2559,-605.2146,415.1226] (color 168.2979 187.5098 255) 0.04483264 1000 "7.245" "0.09295713 0.1035685 0.1408459"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [739.4786,111.7108,663.8464] (color 136.7855 169.4254 255) 0.04990762 1000 "7.245" "0.08410399 0.104173 0.1567894"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [535.5421,836.9393,112.8153] (color 255 181.7444 167.7696) 0.04131767 1000 "7.245" "0.1298033 0.09251381 0.08540018"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-653.3305,533.5173,537.1392] (color 106.967 151.4297 255) 0.05386169 1000 "7.245" "0.07098059 0.1004849 0.1692115"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [89.90811,-905.69,414.2971] (color 121.1801 165.6535 255) 0.04832542 1000 "7.245" "0.07214674 0.09862478 0.1518188"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [923.2899,382.8868,30.55369] (color 255 71.21523 26.82133) 0.07287507 1000 "7.245" "0.2289438 0.06393836 0.0240807"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [221.8788,-963.5909,-149.2059] (color 255 219.6587 243.3521) 0.03383093 1000 "7.245" "0.106283 0.09155285 0.1014282"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [661.67,-738.4705,129.8231] (color 255 197.2827 195.9995) 0.03637696 1000 "7.245" "0.1142816 0.08841484 0.08783978"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [674.0332,-416.5443,610.0575] (color 153.9867 178.8011 255) 0.04173071 1000 "7.245" "0.07916786 0.09192545 0.1311009"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [427.9226,653.8247,624.0156] (color 129.0778 159.7903 255) 0.04510359 1000 "7.245" "0.07172534 0.08879149 0.1416971"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [-349.244,779.4469,520.0877] (color 97.12973 147.3521 255) 0.04988524 1000 "7.245" "0.05969442 0.09056034 0.1567191"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-365.9804,913.0473,-180.0083] (color 123.0122 193.5051 255) 0.03885084 1000 "7.245" "0.05887869 0.09261952 0.1220535"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [599.0168,-139.1725,788.5492] (color 116.559 147.7509 255) 0.04730317 1000 "7.245" "0.06792752 0.08610534 0.1486073"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [422.1751,-460.7134,780.712] (color 115.9073 145.7703 255) 0.04743046 1000 "7.245" "0.0677295 0.0851797 0.1490072"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [166.0003,820.5814,546.8913] (color 96.37286 147.037 255) 0.04831116 1000 "7.245" "0.05736036 0.08751524 0.151774"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [-678.5999,-96.77764,728.1046] (color 57.80544 117.7132 255) 0.0604586 1000 "7.245" "0.04305627 0.08767843 0.1899363"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [456.824,-777.8253,431.6244] (color 135.9875 157.3097 255) 0.04339484 1000 "7.245" "0.07270207 0.08410141 0.1363289"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [-86.73063,908.7723,408.1798] (color 72.97646 147.7512 255) 0.04873095 1000 "7.245" "0.04381245 0.08870452 0.1530928"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [-351.9356,-788.8371,503.8624] (color 158.006 168.072 255) 0.03919229 1000 "7.245" "0.07629286 0.08115321 0.1231262"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [948.7749,-239.5179,-206.0517] (color 255 207.5029 179.7866) 0.03014625 1000 "7.245" "0.09470725 0.07706679 0.06677291"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [381.2698,513.5384,-768.7078] (color 160.216 196.7607 255) 0.03355734 1000 "7.245" "0.06623741 0.08134591 0.1054235"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [-85.53498,-724.2724,684.188] (color 62.27434 125.4498 255) 0.05326069 1000 "7.245" "0.04086255 0.08231642 0.1673234"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [303.283,-91.04399,948.5412] (color 112.3847 147.2128 255) 0.04351965 1000 "7.245" "0.06025627 0.07892974 0.136721"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [-405.6735,-180.1473,896.0893] (color 78.44124 128.4669 255) 0.05024639 1000 "7.245" "0.0485578 0.07952535 0.1578537"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [-499.66,-200.4266,-842.7153] (color 249.5561 228.5283 255) 0.02709049 1000 "7.245" "0.08329036 0.07627224 0.08510728"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [46.34341,-451.4498,891.0922] (color 83.00505 132.958 255) 0.0484659 1000 "7.245" "0.04956217 0.07938902 0.1522601"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [792.2607,607.2666,-59.58454] (color 255 219.1661 175.3568) 0.02809926 1000 "7.245" "0.08827642 0.07587136 0.06070538"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [6.511621,-651.7638,-758.3941] (color 241.2585 219.6766 255) 0.0268353 1000 "7.245" "0.0797625 0.07262728 0.08430557"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [987.92,127.4989,-88.07964] (color 255 40.77391 0.0735675) 0.07279107 1000 "7.245" "0.2286799 0.03656539 6.597091e-05"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [589.943,-247.176,-768.6816] (color 255 223.0724 231.0941) 0.0262831 1000 "7.245" "0.0825708 0.0722324 0.07482989"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [301.0096,472.2385,828.483] (color 74.39339 126.1387 255) 0.04850288 1000 "7.245" "0.04445407 0.07537469 0.1523763"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [953.6528,1.45316,-300.9056] (color 255 244.668 241.7798) 0.02444623 1000 "7.245" "0.0768001 0.07368833 0.0728185"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [395.9167,913.3691,-94.90383] (color 255 178.114 151.3135) 0.0310746 1000 "7.245" "0.09762373 0.06818883 0.05792858"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [-328.6253,548.3829,768.9483] (color 54.73246 119.8775 255) 0.05113935 1000 "7.245" "0.0344834 0.07552708 0.160659"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [-63.61095,-990.8923,118.6847] (color 255 220.9504 216.2874) 0.02566197 1000 "7.245" "0.08061945 0.0698545 0.06838027"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [844.9837,150.3346,-513.2272] (color 195.5217 229.7731 255) 0.02592306 1000 "7.245" "0.06244404 0.07338294 0.0814397"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [-277.2208,706.5051,-651.1522] (color 170.8275 212.8803 255) 0.0276882 1000 "7.245" "0.05827232 0.07261728 0.08698506"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [89.94622,256.1692,962.4381] (color 77.74876 135.2088 255) 0.04299141 1000 "7.245" "0.04117985 0.07161371 0.1350615"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-284.1625,230.7552,930.5932] (color 64.459 128.4082 255) 0.04558344 1000 "7.245" "0.03619931 0.07211233 0.1432046"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [-72.21029,-126.2106,989.3718] (color 113.3124 159.6993 255) 0.03226491 1000 "7.245" "0.04504199 0.06348093 0.1013632"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [646.7267,708.208,-283.1713] (color 255 214.9358 155.4594) 0.01957756 1000 "7.245" "0.06150472 0.05184145 0.03749604"
    )
)
