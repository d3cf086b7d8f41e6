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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [690.6347,-720.5666,61.70587] (color 255 177.9371 96.24174) 0.136925 1000 "7.245" "0.4301625 0.3001641 0.1623513"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [-921.027,389.072,-18.22608] (color 255 148.8537 66.06132) 0.1432998 1000 "7.245" "0.4501896 0.2627937 0.1166279"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [634.1414,-750.5348,185.9089] (color 255 188.0691 121.8903) 0.1154678 1000 "6.6202" "0.3627529 0.2675396 0.1733963"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [864.194,-502.3758,28.05818] (color 255 194.6091 153.0834) 0.1099936 1000 "7.245" "0.3455551 0.2637183 0.2074461"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [897.0568,-406.9829,172.2034] (color 255 188.3675 94.24124) 0.1117036 1000 "7.245" "0.3509272 0.2592285 0.1296934"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [762.4464,-621.3934,180.4043] (color 255 193.0451 121.3787) 0.1021821 1000 "6.7254" "0.3210145 0.2430207 0.1528013"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [-453.432,-558.3992,694.6868] (color 102.2191 143.1395 255) 0.1430909 1000 "7.245" "0.1801995 0.252337 0.4495332"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [-78.12487,-954.9854,286.1807] (color 149.1737 156.5474 255) 0.1238153 1000 "7.245" "0.2275498 0.2387976 0.3889773"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [-492.1357,-700.8226,516.3817] (color 88.24576 142.176 255) 0.1369473 1000 "7.245" "0.1488871 0.2398774 0.4302326"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [-380.5542,-827.6955,412.4302] (color 70.53425 139.3882 255) 0.1423968 1000 "7.245" "0.1237399 0.244532 0.4473527"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [800.9118,-598.5504,16.66364] (color 255 176.8809 79.45234) 0.09974654 1000 "7.245" "0.313363 0.2173644 0.09763696"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [-238.9124,-926.6901,290.1143] (color 115.7519 152.6819 255) 0.1216477 1000 "7.245" "0.1734769 0.2288238 0.3821675"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [430.77,872.0774,-232.2028] (color 255 140.5874 110.0851) 0.111456 1000 "7.245" "0.3501493 0.1930453 0.1511617"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [686.5491,-675.0581,270.0868] (color 255 192.3806 142.4171) 0.08713794 1000 "7.245" "0.2737519 0.2065277 0.15289"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [-293.8325,951.4622,91.55401] (color 255 133.503 55.62381) 0.1109559 1000 "7.245" "0.3485783 0.1824951 0.07603628"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [-313.6374,-733.7982,602.6373] (color 95.37959 140.2163 255) 0.1226148 1000 "7.245" "0.1440815 0.2118123 0.3852059"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [-588.9012,-593.0411,549.088] (color 120.787 156.4542 255) 0.1089426 1000 "7.245" "0.1621167 0.2099882 0.3422534"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [-909.2445,321.5604,-264.3358] (color 255 151.2534 72.26006) 0.09949489 1000 "7.245" "0.3125724 0.1854024 0.08857451"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [615.9214,-787.7997,3.533877] (color 255 165.215 85.9669) 0.08996631 1000 "7.245" "0.2826375 0.1831213 0.09528417"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-548.8211,-755.0011,358.8435] (color 68.01153 144.0474 255) 0.1178486 1000 "7.245" "0.09874534 0.2091411 0.3702322"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [559.9519,-783.6842,-268.8735] (color 255 167.5397 117.5428) 0.08739045 1000 "7.245" "0.2745452 0.1803812 0.1265522"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-303.1438,938.4384,-165.642] (color 255 128.5352 51.91346) 0.1050255 1000 "7.245" "0.3299474 0.1663132 0.06717142"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [49.45103,-980.2162,191.653] (color 197.7817 190.9293 255) 0.07982626 1000 "7.245" "0.1945099 0.1877708 0.2507816"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [-176.1784,-860.5516,477.9249] (color 95.31048 136.5132 255) 0.1130453 1000 "7.245" "0.1327403 0.1901239 0.3551423"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [-620.3816,-412.9933,666.7557] (color 116.1303 153.4835 255) 0.09798527 1000 "7.245" "0.1401897 0.1852815 0.3078298"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-689.7676,714.6835,115.9661] (color 255 153.9921 96.2101) 0.08653117 1000 "7.245" "0.2718457 0.1641651 0.1025659"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [827.2824,-544.3378,-138.9251] (color 255 169.801 82.58999) 0.08065094 1000 "7.245" "0.2533724 0.1687172 0.08206283"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [-496.3937,854.0438,155.5713] (color 255 227.3219 234.0882) 0.06119301 1000 "7.245" "0.1922435 0.171377 0.1764781"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [-412.9482,910.1211,-33.96129] (color 255 124.3375 53.5183) 0.0968144 1000 "7.245" "0.3041514 0.1483036 0.06383396"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [-138.7005,928.2453,-345.1419] (color 255 131.8328 85.46228) 0.08691868 1000 "7.245" "0.2730631 0.1411712 0.09151605"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [44.46694,-854.6753,517.2552] (color 65.46523 120.6325 255) 0.1069714 1000 "7.245" "0.08627561 0.1589796 0.3360605"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-77.71193,-738.0196,670.2894] (color 94.69624 129.9148 255) 0.09498354 1000 "7.245" "0.110813 0.1520255 0.2983996"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [914.86,-363.2286,-176.3412] (color 255 175.3574 86.7473) 0.06637586 1000 "7.2167" "0.2085259 0.1433982 0.07093748"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [515.3734,-850.567,104.5278] (color 255 166.6385 102.7312) 0.06700124 1000 "7.245" "0.2104906 0.1375523 0.08479979"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-71.15881,997.2277,-21.75568] (color 255 89.13994 0) 0.1026795 1000 "7.245" "0.3225772 0.1127628 0"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [803.2387,-539.5195,252.4407] (color 255 204.7201 161.9005) 0.05350996 1000 "7.245" "0.1681065 0.1349599 0.1067315"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [955.4952,-277.5453,99.98755] (color 255 221.39 127.443) 0.0507506 1000 "7.245" "0.1594377 0.1384232 0.07968324"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [723.1245,-602.0441,-338.5762] (color 255 145.2984 88.99049) 0.06802056 1000 "7.245" "0.2136929 0.1217617 0.07457503"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [362.4754,-883.7022,-296.1115] (color 255 213.9839 170.9569) 0.04941086 1000 "7.245" "0.1552288 0.1302606 0.1040684"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [-251.5927,-610.962,750.6174] (color 120.5229 143.8501 255) 0.07124052 1000 "7.245" "0.1057807 0.1262545 0.2238087"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [835.5281,-410.4787,-365.2397] (color 255 151.1368 76.17095) 0.06212769 1000 "7.245" "0.1951799 0.1156818 0.05830213"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [855.7116,-455.6609,245.2156] (color 255 215.7963 124.3529) 0.04357729 1000 "7.245" "0.1369021 0.1158548 0.06676145"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [956.3551,-203.4536,-209.7416] (color 255 168.4862 94.3039) 0.04935185 1000 "7.245" "0.1550434 0.1024419 0.05733804"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [274.6692,-782.0558,559.4154] (color 61.66956 127.0035 255) 0.07019449 1000 "7.245" "0.05333147 0.1098319 0.2205225"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [866.4283,-209.3634,-453.2869] (color 255 153.5303 91.37877) 0.03971944 1000 "7.245" "0.1247823 0.07512888 0.04471549"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-191.3817,-978.0874,81.96409] (color 255 129.7825 55.96845) 0.04304002 1000 "7.245" "0.1352142 0.0688174 0.02967738"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [545.3907,-684.6923,483.4724] (color 151.8197 153.998 255) 0.04009883 1000 "7.245" "0.07500144 0.07607757 0.1259742"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [-615.0303,-785.6399,-67.13845] (color 255 227.587 236.124) 0.02547209 1000 "7.245" "0.08002293 0.0714203 0.07409934"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [-35.73661,961.5278,272.3731] (color 255 132.4558 82.16962) 0.03742879 1000 "7.245" "0.117586 0.06107824 0.03789018"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [409.6183,-838.2536,359.9218] (color 64.93598 150.236 255) 0.04137449 1000 "7.245" "0.03309998 0.07658017 0.1299818"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [157.4376,-673.8392,721.91] (color 128.2402 134.2613 255) 0.03790304 1000 "7.245" "0.0598836 0.06269523 0.1190759"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [993.1825,93.78821,69.22696] (color 255 152.2471 86.14963) 0.03029009 1000 "7.245" "0.09515911 0.05681449 0.03214872"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [905.3786,139.303,-401.1037] (color 255 133.0454 53.12073) 0.03301405 1000 "7.245" "0.1037167 0.05411385 0.02160591"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [-812.219,-527.7917,248.4677] (color 255 133.9485 34.70762) 0.03017566 1000 "7.245" "0.09479962 0.04979712 0.01290301"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [844.4657,475.2385,247.0343] (color 255 104.1715 4.207679) 0.03487457 1000 "7.245" "0.1095617 0.04475766 0.001807844"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [895.077,98.82505,434.8228] (color 255 163.0865 81.57751) 0.02263007 1000 "7.245" "0.07109446 0.04546881 0.02274395"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [94.96086,-614.3329,-783.3119] (color 255 153.3601 105.3433) 0.01977239 1000 "7.245" "0.06211681 0.03735779 0.02566113"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [-516.3075,604.5932,606.5424] (color 255 151.8972 118.425) 0.01893232 1000 "7.245" "0.05947765 0.03542937 0.02762212"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [-376.9891,-785.0532,-491.4984] (color 255 136.605 98.8483) 0.02010061 1000 "7.245" "0.06314793 0.03382872 0.02447869"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [529.235,-234.16,-815.524] (color 255 140.0399 59.89182) 0.0189047 1000 "7.245" "0.05939086 0.03261605 0.01394912"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [678.9763,-274.0436,681.0956] (color 255 123.9537 22.9092) 0.02075712 1000 "7.245" "0.06521043 0.03169832 0.005858504"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-444.2681,-272.203,-853.5405] (color 255 162.7958 141.5142) 0.01388064 1000 "7.245" "0.04360731 0.02783956 0.02420021"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [20.30402,-95.59369,995.2133] (color 255 186.128 146.282) 0.01220565 1000 "7.245" "0.03834518 0.02798867 0.0219969"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [-653.9261,-130.8588,745.1554] (color 205.8564 246.498 255) 0.009056757 1000 "7.245" "0.02296925 0.027504 0.02845264"
    )
)
