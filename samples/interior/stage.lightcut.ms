-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (48 lights)
-- texture: ../courtyard/courtyard.exr; N = 48; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [-478.8049,-779.259,404.3529] (color 100.695 149.7691 255) 0.2867651 1000 "16.8723" "0.355749 0.5291249 0.9008992"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [718.3382,-668.0782,194.0662] (color 255 195.7892 117.5754) 0.2027925 1000 "11.546" "0.6370913 0.4891591 0.29375"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [-557.2892,-589.587,584.6502] (color 97.73046 145.7572 255) 0.2498436 1000 "16.3418" "0.3008208 0.4486502 0.7849069"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [925.7314,-370.3694,76.47075] (color 255 181.9492 96.97859) 0.1778794 1000 "10.3801" "0.5588246 0.398736 0.2125255"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [708.0981,-705.6788,-24.78925] (color 255 178.2823 101.6298) 0.1758259 1000 "12.2205" "0.5523733 0.3861898 0.2201475"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [846.9718,-529.6197,46.27835] (color 255 186.6755 123.7516) 0.1544999 1000 "10.6626" "0.4853759 0.3553245 0.2355532"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [-372.1313,-617.8775,692.6367] (color 90.68297 138.0962 255) 0.2127687 1000 "17.6448" "0.2377077 0.3619922 0.6684326"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [628.1862,-768.7631,119.9387] (color 255 185.6122 112.9724) 0.1439314 1000 "10.1277" "0.4521739 0.3291333 0.2003261"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [-444.901,890.1796,-98.20044] (color 255 131.8215 63.48113) 0.1742963 1000 "16.3323" "0.5475679 0.2830635 0.1363146"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [-234.7967,-887.8309,395.7611] (color 84.60874 135.9922 255) 0.1816712 1000 "15.8889" "0.18937 0.3043755 0.570737"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [-281.8598,958.0828,51.30679] (color 255 132.0086 56.53615) 0.1514499 1000 "14.2957" "0.475794 0.2463095 0.1054885"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [907.1641,-353.0732,228.8945] (color 255 180.6151 94.71677) 0.1184303 1000 "8.1991" "0.3720597 0.2635278 0.1381972"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [-191.3881,-760.8812,620.0245] (color 87.38276 131.2662 255) 0.1681673 1000 "18.0235" "0.181041 0.2719594 0.528313"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [-495.5947,839.8017,221.6281] (color 255 191.0502 165.2624) 0.1062121 1000 "13.6449" "0.3336752 0.2499949 0.2162508"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [837.7688,-492.2398,236.312] (color 255 190.5571 110.28) 0.1060205 1000 "8.6987" "0.3330732 0.2488998 0.1440443"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [66.36859,-918.9415,388.7695] (color 79.58683 132.1082 255) 0.161229 1000 "17.1094" "0.1580862 0.2624113 0.5065157"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [850.0597,-520.6997,-79.18525] (color 255 160.6502 79.333) 0.1184044 1000 "10.7389" "0.3719785 0.2343467 0.1157262"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [62.63911,-766.928,638.6688] (color 85.9237 122.6723 255) 0.1483409 1000 "20.207" "0.1570304 0.2241905 0.4660268"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [934.9816,-327.4042,-136.4405] (color 255 161.8445 82.84351) 0.1005983 1000 "13.0669" "0.3160389 0.2005849 0.1026736"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [562.5691,-822.4016,-84.68554] (color 255 167.9057 103.2875) 0.08211746 1000 "11.6943" "0.2579796 0.1698676 0.1044944"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [106.6142,963.9829,-243.6602] (color 255 115.5092 57.23118) 0.1020635 1000 "15.5772" "0.3206419 0.1452434 0.07196357"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-431.2284,-876.5248,213.8841] (color 246.294 225.1964 255) 0.06127774 1000 "11.6295" "0.1859372 0.1700098 0.1925097"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [-217.4403,-943.7186,249.2287] (color 113.0969 153.4988 255) 0.09259431 1000 "11.532" "0.1290163 0.1751052 0.2908936"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-50.43175,970.2717,-236.7054] (color 255 116.3934 59.54502) 0.09388101 1000 "13.702" "0.2949359 0.1346219 0.06887046"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [637.4878,-698.8936,-324.2792] (color 255 153.1133 100.2042) 0.07457017 1000 "17.3722" "0.2342691 0.1406655 0.09205787"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-624.589,-368.2178,688.6975] (color 187.5207 187.237 255) 0.06570368 1000 "11.5055" "0.151792 0.1515623 0.2064142"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-917.7418,67.95041,391.3218] (color 255 151.8162 64.6593) 0.07089204 1000 "31.8748" "0.2227139 0.1325944 0.05647267"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [351.9698,-777.2071,521.5998] (color 136.3289 163.4802 255) 0.07175115 1000 "18.9847" "0.1205109 0.1445119 0.2254129"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [811.2231,-471.0459,-346.4576] (color 255 147.7112 80.26956) 0.06930682 1000 "15.2918" "0.2177338 0.1261244 0.06853882"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [72.24735,-988.9603,129.3752] (color 185.0776 191.2994 255) 0.05487669 1000 "12.1534" "0.1251271 0.1293335 0.1724002"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [-923.3602,263.6298,-279.1153] (color 255 147.704 60.76046) 0.06381394 1000 "33.4894" "0.2004774 0.1161228 0.04776902"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-289.2882,933.6548,-211.1895] (color 255 151.405 69.1001) 0.06340163 1000 "10.0032" "0.1991821 0.1182634 0.05397454"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [324.1447,-901.8233,-285.7356] (color 255 168.9041 113.8652) 0.05499195 1000 "15.2841" "0.1727623 0.1144324 0.07714357"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [602.7165,-691.5664,398.0812] (color 123.0171 149.1069 255) 0.06419206 1000 "15.7373" "0.09728733 0.1179204 0.2016653"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [894.582,-288.422,-341.3735] (color 255 162.4074 97.5925) 0.04925966 1000 "15.5085" "0.1547538 0.09856142 0.0592267"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [-704.0508,673.4598,-225.3094] (color 255 156.3632 96.20515) 0.04806027 1000 "16.3327" "0.1509858 0.09258286 0.05696319"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [-972.0799,-180.3679,-150.0934] (color 255 156.3425 75.31152) 0.04542817 1000 "29.6699" "0.1427168 0.08750081 0.04214988"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [-743.1127,613.2712,267.7348] (color 255 160.3582 94.97585) 0.04367886 1000 "16.0561" "0.1372212 0.08629237 0.05110864"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [-630.3143,-775.087,-44.09131] (color 255 134.531 60.96191) 0.04308378 1000 "28.2282" "0.1353517 0.07140788 0.03235804"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [503.2889,-369.0415,-781.3505] (color 255 195.4872 171.8542) 0.02877732 1000 "37.5957" "0.09040661 0.06930721 0.06092845"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [712.8673,636.294,294.873] (color 255 118.8082 49.41109) 0.04017255 1000 "47.7067" "0.1262058 0.05880111 0.02445476"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [-9.834252,-975.4883,-219.8315] (color 255 137.8893 77.5594) 0.03672952 1000 "14.1711" "0.1153892 0.06239582 0.03509614"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [13.13898,999.2216,-37.19693] (color 255 80.09583 8.595463) 0.04930171 1000 "11.2938" "0.1548859 0.04864987 0.005220844"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [83.30927,664.7241,742.4294] (color 255 139.2004 94.77794) 0.03208401 1000 "41.8223" "0.1007949 0.05502234 0.03746328"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [822.1712,480.5728,-305.0972] (color 255 144.7688 69.12453) 0.02283298 1000 "10.4974" "0.07173192 0.04072369 0.01944484"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-670.1613,9.308532,-742.1572] (color 255 156.091 92.90565) 0.02109191 1000 "31.4892" "0.0662622 0.04056053 0.0241417"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [375.9698,800.4645,-466.8011] (color 255 176.8761 188.2333) 0.01565802 1000 "17.2481" "0.04919112 0.03412051 0.0363114"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [-63.00571,202.0479,-977.3469] (color 255 146.3278 94.85969) 0.01808886 1000 "27.533" "0.05682782 0.03260977 0.02113988"
    )
)
