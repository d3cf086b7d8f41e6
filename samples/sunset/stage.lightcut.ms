-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (96 lights)
-- texture: ./sunset.exr; N = 96; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [985.0284,159.0266,66.55505] (color 255 44.28876 4.111594) 0.222607 1000 "0.9" "0.6993405 0.1214624 0.01127608"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [-987.697,42.3919,-150.5246] (color 255 219.3075 226.1731) 0.04734551 1000 "7.245" "0.1487403 0.1279211 0.1319257"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [950.2718,197.8835,240.4697] (color 255 186.631 115.4794) 0.04406889 1000 "7.245" "0.1384465 0.1013271 0.06269696"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [892.74,362.3802,267.761] (color 255 207.5164 148.2751) 0.035672 1000 "7.245" "0.1120669 0.0911989 0.06516362"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [947.0225,-289.1544,139.7786] (color 255 172.4469 121.5045) 0.04081691 1000 "7.245" "0.1282301 0.08671724 0.06110016"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [684.7901,679.0229,264.5571] (color 255 212.8098 214.6693) 0.03394597 1000 "7.245" "0.1066444 0.08899992 0.0897776"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [866.0895,263.7943,424.6192] (color 221.9741 241.8303 255) 0.0314564 1000 "7.245" "0.08602425 0.09371938 0.09882318"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [942.3994,-141.9838,302.8596] (color 255 175.5025 114.8139) 0.0370294 1000 "7.245" "0.1163313 0.08006446 0.05237825"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [831.1338,519.7501,197.6778] (color 255 219.998 175.3624) 0.03083209 1000 "7.245" "0.09686187 0.08356636 0.06661149"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [787.5103,491.5354,371.7802] (color 255 236.199 232.798) 0.02864997 1000 "7.245" "0.09000652 0.08337039 0.08216995"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [-899.2579,-220.0964,378.0116] (color 104.6761 169.2329 255) 0.04134906 1000 "7.245" "0.05332406 0.0862105 0.1299019"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [852.4087,-504.7817,136.3629] (color 255 182.1205 156.8429) 0.03372827 1000 "7.245" "0.1059605 0.07567676 0.06517314"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [938.3083,329.117,106.1109] (color 255 84.99408 41.43602) 0.05594592 1000 "7.245" "0.1757593 0.05858236 0.02855988"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [954.4716,63.73344,291.4139] (color 255 195.8072 125.2436) 0.03244886 1000 "7.245" "0.1019411 0.07827763 0.05006848"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [891.1856,-316.8111,324.683] (color 255 229.4362 237.0542) 0.0268919 1000 "7.245" "0.08448338 0.07601391 0.07853782"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [901.5761,61.72021,428.1953] (color 236.4219 250.9446 255) 0.02545747 1000 "7.245" "0.07415027 0.0787051 0.07997701"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [-894.7472,299.5223,331.2309] (color 118.549 164.6072 255) 0.0390415 1000 "7.245" "0.05702089 0.07917445 0.1226525"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [873.0344,-136.7193,468.1012] (color 255 238.8682 245.9746) 0.02519819 1000 "7.245" "0.07916244 0.07415446 0.07636058"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [510.6376,778.4896,364.9702] (color 210.7977 203.4589 255) 0.02908287 1000 "7.245" "0.07552884 0.07289937 0.09136653"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [433.5549,881.0335,189.2357] (color 255 192.4471 176.9207) 0.02941624 1000 "7.245" "0.09241384 0.06974422 0.06411733"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [603.5632,792.8516,84.24818] (color 255 172.376 139.8183) 0.03152711 1000 "7.245" "0.09904535 0.06695311 0.05430728"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [633.4211,611.3595,474.3599] (color 221.3221 207.1487 255) 0.02746727 1000 "7.245" "0.0748945 0.07009829 0.08629097"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [806.918,-481.4064,342.2445] (color 254.3046 231.3853 255) 0.02460669 1000 "7.245" "0.07709341 0.07014533 0.07730421"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-731.0979,137.409,-668.2924] (color 249.4991 214.1049 255) 0.02605765 1000 "7.245" "0.08009655 0.068734 0.08186252"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [786.0538,-323.5921,526.695] (color 169.5227 184.5415 255) 0.03130256 1000 "7.245" "0.06537587 0.07116781 0.09833989"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [262.6884,875.5955,405.373] (color 141.6825 175.292 255) 0.03337845 1000 "7.245" "0.05826288 0.07208381 0.1048615"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-868.5691,56.55333,492.3307] (color 84.86431 139.2885 255) 0.0417747 1000 "7.245" "0.04367652 0.07168665 0.1312391"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [733.5598,411.0384,541.2369] (color 211.4614 209.434 255) 0.02635703 1000 "7.245" "0.06866531 0.06800696 0.08280306"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [222.446,964.4119,142.9246] (color 243.7835 232.4749 255) 0.02355612 1000 "7.245" "0.07074858 0.06746671 0.07400373"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [-756.1288,-453.0164,472.2768] (color 76.27193 138.4198 255) 0.04138468 1000 "7.245" "0.03888786 0.07057449 0.1300138"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [694.4938,-651.2168,305.9329] (color 229.7845 220.8277 255) 0.02413709 1000 "7.245" "0.06833062 0.06566715 0.07582891"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [761.8241,643.1201,77.59175] (color 255 182.1246 140.3112) 0.02787919 1000 "7.245" "0.08758506 0.06255449 0.04819282"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [-290.9229,926.5929,-238.3054] (color 165.3652 205.4144 255) 0.02624787 1000 "7.245" "0.05347463 0.06642548 0.08246012"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [22.89749,954.5245,297.2518] (color 109.1871 162.5813 255) 0.03327204 1000 "7.245" "0.04475696 0.06664382 0.1045272"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-500.5353,802.2214,325.4309] (color 103.4583 165.171 255) 0.03308268 1000 "7.245" "0.0421673 0.06731999 0.1039323"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [-743.1241,353.3336,568.2622] (color 88.2097 141.1852 255) 0.03773032 1000 "7.245" "0.04100309 0.06562806 0.1185333"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [-249.9603,925.1505,285.6859] (color 115.8885 172.9925 255) 0.03112372 1000 "7.245" "0.04443669 0.06633281 0.09777804"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [668.6848,-521.1277,530.3646] (color 166.8379 184.8063 255) 0.02777765 1000 "7.245" "0.05709524 0.06324439 0.08726606"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [517.6444,-819.5095,245.8626] (color 167.0507 191.3425 255) 0.02690596 1000 "7.245" "0.05537406 0.06342634 0.08452756"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [400.3671,712.1701,576.6453] (color 126.3017 157.8618 255) 0.03194558 1000 "7.245" "0.0497084 0.06212948 0.10036"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [-561.718,623.3459,543.9786] (color 76.797 140.3689 255) 0.03668471 1000 "7.245" "0.03470874 0.06344033 0.1152484"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [284.2331,-815.628,503.947] (color 94.57305 152.2658 255) 0.0335737 1000 "7.245" "0.03911798 0.06298126 0.1054749"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [-520.8134,-644.5634,559.7244] (color 166.736 169.0986 255) 0.02816082 1000 "7.245" "0.05784747 0.05866716 0.08846984"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [-95.10186,994.101,52.14186] (color 171.4248 207.9159 255) 0.02389756 1000 "7.245" "0.05047041 0.06121403 0.0750764"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [-683.5285,110.3204,721.5388] (color 78.90809 128.7437 255) 0.03820241 1000 "7.245" "0.03713828 0.06059356 0.1200164"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [772.5824,212.2103,598.4005] (color 162.8049 184.1579 255) 0.02629014 1000 "7.245" "0.05273148 0.05964761 0.08259292"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [883.3229,467.0119,40.50479] (color 255 232.1192 165.5749) 0.02073722 1000 "7.245" "0.06514789 0.05930226 0.0423014"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [972.5144,184.8048,-141.6436] (color 255 177.7311 130.2256) 0.0250744 1000 "7.245" "0.07877356 0.05490395 0.04022877"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [589.9498,-372.2999,716.4859] (color 126.9081 158.1466 255) 0.03014796 1000 "7.245" "0.04713646 0.05873911 0.09471261"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [813.1454,38.22471,580.8042] (color 158.9263 184.2419 255) 0.02577528 1000 "7.245" "0.05046716 0.05850617 0.08097544"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [701.3491,-706.0566,97.946] (color 255 213.2659 223.7258) 0.02107735 1000 "7.245" "0.06621646 0.05537928 0.05809543"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [59.97837,-843.3423,-534.0191] (color 255 213.8103 240.8818) 0.02091184 1000 "7.245" "0.06569647 0.05508463 0.06205915"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [537.2016,524.792,660.3088] (color 152.1326 168.4308 255) 0.02735384 1000 "7.245" "0.05126847 0.05676094 0.08593463"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [-181.8323,-671.4973,718.3511] (color 66.38168 128.3082 255) 0.03708106 1000 "7.245" "0.03032565 0.058616 0.1164936"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [771.8406,178.9302,-610.1197] (color 192.4425 213.0661 255) 0.02176905 1000 "7.245" "0.05161193 0.05714308 0.0683895"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [-496.5809,423.334,757.757] (color 74.38783 131.4609 255) 0.03575349 1000 "7.245" "0.03276649 0.05790614 0.1123229"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [410.3035,-585.0753,699.527] (color 98.56739 145.7919 255) 0.03171896 1000 "7.245" "0.03851784 0.05697208 0.09964806"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [748.7634,-550.384,-369.3654] (color 238.247 229.3581 255) 0.01953316 1000 "7.245" "0.05733364 0.05519455 0.06136522"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [852.8673,-502.9859,-140.0808] (color 255 207.5005 213.7789) 0.02086754 1000 "7.245" "0.06555731 0.05334577 0.05495989"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [-419.3776,905.4239,65.80298] (color 161.5816 197.3545 255) 0.02331742 1000 "7.245" "0.04641755 0.05669403 0.07325384"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [642.4222,80.24783,762.1378] (color 118.4823 149.5523 255) 0.0299539 1000 "7.245" "0.04372368 0.05518946 0.09410296"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-248.9772,618.6468,745.1755] (color 60.93521 127.4428 255) 0.03674404 1000 "7.245" "0.02758449 0.0576915 0.1154348"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [520.1801,-704.1636,483.287] (color 124.2931 163.1519 255) 0.0278537 1000 "7.245" "0.04265201 0.05598666 0.08750497"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [614.2348,313.2675,724.2783] (color 154.6168 170.1496 255) 0.02589744 1000 "7.245" "0.04933136 0.05428721 0.0813592"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_064" [-279.6469,-833.4783,476.5622] (color 129.9933 161.075 255) 0.02771123 1000 "7.245" "0.04437993 0.05499127 0.0870574"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_065" [135.2797,754.7549,641.9069] (color 73.05462 136.5423 255) 0.03391324 1000 "7.245" "0.03052295 0.05704876 0.1065416"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_066" [-316.6215,786.9685,529.5577] (color 71.29425 138.6753 255) 0.03357924 1000 "7.245" "0.02949409 0.0573693 0.1054923"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_067" [-134.2384,649.3354,-748.561] (color 183.3563 204.8136 255) 0.02177953 1000 "7.245" "0.04919873 0.05495622 0.0684224"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_068" [-608.0697,-393.0304,689.7669] (color 70.01606 125.5333 255) 0.03567958 1000 "7.245" "0.03077706 0.05518088 0.1120907"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_069" [52.03955,-945.1245,322.5393] (color 236.8143 225.4842 255) 0.01905689 1000 "7.245" "0.05559936 0.05293927 0.059869"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_070" [-555.3835,-148.1951,818.2832] (color 75.79584 126.1414 255) 0.03487282 1000 "7.245" "0.03256432 0.05419441 0.1095562"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_071" [2.873588,-835.1724,549.9807] (color 80.77704 144.9757 255) 0.0309249 1000 "7.245" "0.03077556 0.05523485 0.09715345"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_072" [-2.047196,-403.1838,915.1167] (color 83.31839 135.3974 255) 0.03237173 1000 "7.245" "0.03322895 0.05399902 0.1016988"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_073" [964.5895,-251.7917,-78.53694] (color 255 190.3055 153.4193) 0.02133579 1000 "7.245" "0.06702835 0.050023 0.04032724"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_074" [959.3203,-33.37201,-280.3407] (color 255 237.9672 198.5477) 0.01786811 1000 "7.245" "0.05613433 0.05238482 0.04370723"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_075" [432.5664,897.2138,-88.84619] (color 255 193.6811 185.3483) 0.02062589 1000 "7.245" "0.06479814 0.04921638 0.04709892"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_076" [510.5855,-157.8868,845.2066] (color 102.5243 143.2165 255) 0.02978737 1000 "7.245" "0.03762431 0.05255753 0.09357977"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_077" [896.3637,403.0818,-184.5458] (color 255 239.4412 185.4904) 0.01761001 1000 "7.245" "0.05532347 0.05194791 0.04024302"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_078" [128.6645,251.001,959.3977] (color 78.47385 135.4089 255) 0.03122341 1000 "7.245" "0.03018665 0.05208795 0.09809124"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_079" [304.9899,-373.721,875.9645] (color 92.95199 140.8561 255) 0.02959317 1000 "7.245" "0.03388909 0.0513543 0.0929697"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_080" [-189.6415,306.4049,932.8194] (color 65.62065 128.1483 255) 0.03291865 1000 "7.245" "0.02661291 0.05197145 0.103417"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_081" [996.8162,-34.54949,-71.85964] (color 255 253.7883 173.6814) 0.01636318 1000 "7.245" "0.05140645 0.05116218 0.03501312"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_082" [-421.5386,-106.6734,-900.5143] (color 255 222.7369 249.4461) 0.01726452 1000 "7.245" "0.05423808 0.04737576 0.05305678"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_083" [-298.0898,-343.6295,890.5399] (color 79.02702 131.2801 255) 0.03080514 1000 "7.245" "0.02999221 0.04982322 0.09677719"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_084" [-22.74417,-552.0763,-833.4833] (color 231.8926 220.5462 255) 0.01753305 1000 "7.245" "0.05009033 0.04763943 0.05508169"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_085" [-180.4835,-975.8453,123.0921] (color 255 151.2729 121.3858) 0.02300804 1000 "7.245" "0.07228188 0.04287958 0.03440783"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_086" [290.283,557.9538,777.4467] (color 72.95876 128.6199 255) 0.03011117 1000 "7.245" "0.02706542 0.04771397 0.09459702"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_087" [666.0266,-721.2373,-190.3295] (color 251.2783 224.2023 255) 0.01611276 1000 "7.245" "0.04988095 0.04450613 0.05061973"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_088" [393.4047,351.5665,849.4903] (color 95.0728 137.8417 255) 0.02714403 1000 "7.245" "0.03179364 0.04609612 0.08527547"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_089" [-34.28414,-56.36295,997.8215] (color 91.8664 144.5999 255) 0.02585052 1000 "7.245" "0.0292574 0.04605185 0.08121181"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_090" [236.5745,-98.21197,966.6369] (color 97.84121 146.3859 255) 0.02526969 1000 "7.245" "0.03046011 0.04557312 0.07938708"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_091" [755.9592,633.2427,-165.9199] (color 255 180.8825 144.3498) 0.01768542 1000 "7.245" "0.0555604 0.03941139 0.03145149"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_092" [-306.9535,-49.83279,950.419] (color 83.87883 136.2439 255) 0.02565118 1000 "7.245" "0.02650754 0.04305606 0.08058557"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_093" [452.0049,-172.146,-875.247] (color 255 232.5984 221.788) 0.01426944 1000 "7.245" "0.04482877 0.04089059 0.03899013"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_094" [385.979,536.1082,-750.7384] (color 162.906 208.045 255) 0.01515024 1000 "7.245" "0.03040648 0.03883169 0.04759587"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_095" [571.9173,772.0526,-277.21] (color 255 244.368 228.5582) 0.01171864 1000 "7.245" "0.0368152 0.03528022 0.0329977"
    )
)
