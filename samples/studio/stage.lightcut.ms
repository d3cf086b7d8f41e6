-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (64 lights)
-- texture: ./studio.exr; N = 64; method irradiance-fit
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [846.4078,531.8751,26.50743] (color 217.1195 237.0064 255) 0.1064697 1000 "1.4298" "0.2847965 0.3108823 0.3344845"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [-909.8353,-77.96866,407.579] (color 178.8869 255 219.974) 0.1020307 1000 "7.245" "0.2248635 0.3205388 0.2765106"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [608.5029,-627.6387,485.5862] (color 227.9096 243.8315 255) 0.09772206 1000 "1.5285" "0.2743879 0.2935567 0.3070029"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [606.3398,-648.1652,460.6884] (color 217.7186 232.7697 255) 0.1018136 1000 "1.5419" "0.2730934 0.2919726 0.319857"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [841.9063,539.1607,22.35161] (color 227.1276 241.5926 255) 0.09431003 1000 "1.543" "0.2638989 0.2807057 0.2962837"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [-935.96,-338.3553,97.44049] (color 223.9074 244.3472 255) 0.09275337 1000 "1.4225" "0.2558631 0.2792202 0.2913933"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [836.7578,547.5255,7.226067] (color 197.0858 219.8066 255) 0.1010482 1000 "7.245" "0.2453544 0.2736397 0.3174524"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [-924.8156,-376.4141,55.03171] (color 221.0275 242.5273 255) 0.09070759 1000 "1.4315" "0.2470016 0.2710279 0.2849663"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [631.2185,-633.6059,447.333] (color 230.4667 242.255 255) 0.08979118 1000 "1.3313" "0.254948 0.2679885 0.2820873"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [-923.9548,-364.5305,115.8668] (color 225.421 246.7751 255) 0.08815535 1000 "1.424" "0.2448233 0.2680154 0.2769482"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [616.397,-633.6427,467.4951] (color 217.9458 233.1361 255) 0.08939214 1000 "3.3645" "0.2400256 0.2567548 0.2808337"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [-935.2533,11.59396,353.7892] (color 181.7291 255 216.785) 0.08699603 1000 "7.245" "0.1947751 0.2733061 0.2323477"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [-927.8643,-361.5572,91.3466] (color 216.6717 238.1327 255) 0.08713638 1000 "4.4988" "0.2326009 0.2556396 0.273747"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [-926.2169,-360.592,109.9804] (color 220.8637 238.5141 255) 0.085652 1000 "2.1131" "0.233062 0.2516872 0.2690837"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [-926.8897,-369.0418,68.43707] (color 220.2339 242.3872 255) 0.08420236 1000 "1.4295" "0.2284642 0.2514454 0.2645295"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [824.3887,563.0281,58.16091] (color 221.9967 237.2098 255) 0.08495605 1000 "1.2145" "0.2323541 0.2482771 0.2668973"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [606.1621,-649.0629,459.6572] (color 230.1551 244.4498 255) 0.08250809 1000 "1.3245" "0.233952 0.2484825 0.2592068"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [827.8976,560.2678,26.18299] (color 212.6118 231.0369 255) 0.08690382 1000 "1.5365" "0.2276334 0.2473602 0.2730164"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-941.4589,-332.1038,57.98433] (color 211.4002 234.4968 255) 0.08423024 1000 "1.6314" "0.2193729 0.2433406 0.2646171"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-923.8577,-376.5204,68.69741] (color 219.3509 241.2344 255) 0.0813411 1000 "1.4284" "0.219816 0.2417458 0.2555406"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [-923.4454,-377.6484,68.04633] (color 215.6681 238.0419 255) 0.08150703 1000 "1.8097" "0.2165662 0.2390331 0.2560619"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-842.4822,-529.2794,-100.4346] (color 181.7782 216.1057 255) 0.08964052 1000 "7.245" "0.2007502 0.2386604 0.281614"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [822.7318,566.8383,42.50676] (color 216.6549 232.4504 255) 0.08208811 1000 "1.2121" "0.2191081 0.2350824 0.2578874"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-927.8246,-360.5508,95.62751] (color 207.0806 227.792 255) 0.08389694 1000 "4.0145" "0.2140401 0.2354475 0.26357"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [-916.9733,117.4771,381.2599] (color 180.8077 255 217.6478) 0.07953628 1000 "7.245" "0.1771708 0.2498706 0.2132698"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-928.1839,-363.175,81.10855] (color 199.9547 224.6696 255) 0.0844797 1000 "5.2623" "0.2081103 0.2338334 0.2654008"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [612.2259,-633.918,472.5753] (color 202.9139 214.7698 255) 0.08516266 1000 "2.1708" "0.2128976 0.2253369 0.2675464"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [837.0138,547.1385,6.878642] (color 206.1766 227.8576 255) 0.0805622 1000 "7.245" "0.2046353 0.2261541 0.2530936"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [834.8967,549.9652,22.03981] (color 190.7046 214.5809 255) 0.08493307 1000 "3.7205" "0.1995481 0.2245316 0.2668251"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [836.5381,547.3051,25.71195] (color 218.797 237.3698 255) 0.07534494 1000 "1.2829" "0.2030978 0.220338 0.2367031"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [842.443,538.2396,24.24824] (color 211.5152 232.8919 255) 0.07663142 1000 "1.2138" "0.1996909 0.2198726 0.2407447"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-922.2018,-379.9224,72.13126] (color 215.0238 235.6595 255) 0.07544871 1000 "1.4275" "0.1998702 0.2190516 0.2370291"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [819.3355,572.5848,28.91279] (color 214.8909 233.7892 255) 0.07528544 1000 "1.2813" "0.1993145 0.2168429 0.2365162"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [-913.1929,76.6548,400.2533] (color 181.6518 255 218.7506) 0.07299657 1000 "5.7904" "0.1633623 0.2293255 0.1967258"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [837.1064,546.9991,6.696431] (color 223.1571 238.5843 255) 0.07205199 1000 "7.245" "0.1980917 0.2117861 0.226358"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [835.0884,549.2099,31.55534] (color 213.7671 229.6269 255) 0.07147738 1000 "3.1885" "0.1882431 0.2022092 0.2245528"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [-923.4848,-3.353583,383.6202] (color 175.4793 255 218.8174) 0.06901764 1000 "5.6523" "0.1492092 0.2168253 0.1860594"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [568.0506,-667.4422,481.497] (color 214.6817 226.4976 255) 0.07083525 1000 "7.245" "0.1873503 0.1976618 0.2225355"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [621.4867,-624.6349,472.8484] (color 218.3148 234.3576 255) 0.06690683 1000 "7.245" "0.1799548 0.1931787 0.210194"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [-956.7882,-271.7209,103.5569] (color 224.4583 243.3728 255) 0.06464438 1000 "1.2136" "0.1787624 0.1938262 0.2030863"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [613.0836,-636.2226,468.3475] (color 215.7257 231.2918 255) 0.06718611 1000 "2.2949" "0.1785628 0.1914474 0.2110714"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [834.3665,550.9235,17.77057] (color 187.9433 207.7906 255) 0.07404407 1000 "4.0269" "0.1714458 0.1895509 0.2326163"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [-921.9249,-366.9876,123.9939] (color 216.6679 237.4038 255) 0.06422548 1000 "1.2127" "0.1714399 0.1878472 0.2017703"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [-934.0613,-341.4016,104.7588] (color 217.9242 238.6772 255) 0.06387111 1000 "1.2773" "0.1714824 0.1878127 0.200657"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [835.6284,548.4463,30.52759] (color 217.9441 236.217 255) 0.0639997 1000 "3.2461" "0.1718434 0.186251 0.201061"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [901.0656,411.6663,-136.4245] (color 188.0096 224.6793 255) 0.06789696 1000 "7.245" "0.1572679 0.1879416 0.2133046"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [814.4156,580.2182,-8.603155] (color 221.3154 238.0887 255) 0.06261754 1000 "1.0293" "0.1707329 0.1836726 0.1967188"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [884.9616,455.0993,-98.62846] (color 206.018 233.9679 255) 0.06348064 1000 "7.245" "0.1611225 0.1829815 0.1994303"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [612.4029,-637.4161,467.6147] (color 227.3597 241.0903 255) 0.06056746 1000 "2.2647" "0.1696533 0.179899 0.1902783"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [-927.951,-364.3198,78.59992] (color 208.3792 229.9388 255) 0.06365647 1000 "5.6127" "0.1634205 0.1803285 0.1999827"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [-927.8592,-365.2108,75.48695] (color 201.2051 223.8429 255) 0.06392691 1000 "5.8635" "0.1584646 0.1762936 0.2008323"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [819.0265,573.2798,23.36203] (color 214.5613 232.5597 255) 0.06095698 1000 "1.0324" "0.1611331 0.1746496 0.191502"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [-889.9713,-455.6164,-19.09676] (color 218.0786 241.4527 255) 0.05696114 1000 "1.2785" "0.1530388 0.1694418 0.1789487"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [-927.5198,-369.1629,58.53058] (color 198.2057 219.5491 255) 0.06041604 1000 "7.245" "0.1475293 0.1634157 0.1898026"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [-964.5976,-262.7494,-22.67553] (color 190.2723 226.3027 255) 0.05501172 1000 "7.245" "0.1289557 0.1533751 0.1728244"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [-927.1452,-370.1337,58.33323] (color 193.0041 218.183 255) 0.05570471 1000 "7.245" "0.132455 0.1497348 0.1750015"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [767.7822,639.8459,33.28264] (color 167.6689 198.6847 255) 0.06104744 1000 "5.0322" "0.1261042 0.1494313 0.1917862"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [-314.0633,185.261,-931.1512] (color 203.3136 255 231.7877) 0.03769247 1000 "7.245" "0.09441278 0.1184144 0.1076353"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [339.3365,-229.9239,-912.1325] (color 221.4444 251.7786 255) 0.03238173 1000 "7.245" "0.08834345 0.100445 0.1017302"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [209.1662,418.4492,-883.8268] (color 200.4208 238.1 255) 0.03066112 1000 "7.245" "0.07570779 0.08994087 0.09632475"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [-170.0553,-443.5934,-879.9466] (color 200.4664 255 237.0154) 0.02795978 1000 "7.245" "0.0690534 0.08783824 0.08164319"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-791.1685,169.1048,-587.755] (color 197.1283 255 195.6292) 0.01986743 1000 "7.245" "0.04825034 0.06241536 0.04788341"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [608.903,254.8549,751.1898] (color 217.2922 230.1129 255) 0.01768035 1000 "7.245" "0.04733089 0.05012351 0.05554446"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [-833.8543,534.3909,138.2508] (color 183.4972 213.2158 255) 0.01197727 1000 "7.245" "0.02707678 0.03146204 0.03762771"
    )
)
