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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [845.3151,533.8892,20.11594] (color 217.3133 236.5485 255) 0.1061333 1000 "1.4298" "0.2841501 0.3093012 0.3334277"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [-910.99,-78.18173,404.9504] (color 178.8624 255 218.2848) 0.1034783 1000 "7.245" "0.2280226 0.3250866 0.2782803"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [607.587,-628.9232,485.0707] (color 227.6641 243.4086 255) 0.09720617 1000 "1.5285" "0.2726453 0.2915006 0.3053822"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [609.7528,-645.1639,460.3967] (color 217.7626 232.6296 255) 0.1012074 1000 "1.5419" "0.2715223 0.2900595 0.3179525"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [844.6996,534.8534,20.35644] (color 228.0007 241.602 255) 0.09379462 1000 "1.543" "0.2634655 0.2791825 0.2946645"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [-936.1207,-339.2226,92.76846] (color 223.5445 243.4379 255) 0.09254121 1000 "1.4225" "0.2548643 0.2775448 0.2907268"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [834.4475,550.9975,9.954234] (color 195.7579 218.4997 255) 0.1021046 1000 "7.245" "0.2462489 0.2748564 0.3207711"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [-924.6654,-376.2425,58.61283] (color 219.5708 241.0016 255) 0.09060506 1000 "1.4315" "0.2450963 0.2690185 0.2846442"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [625.1054,-632.1658,457.8315] (color 230.8445 241.9579 255) 0.08920444 1000 "1.3313" "0.2536972 0.2659108 0.280244"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [-923.8789,-364.5187,116.5066] (color 223.2434 243.2339 255) 0.08845131 1000 "1.424" "0.2432722 0.2650562 0.277878"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [-932.7884,5.538623,360.3819] (color 180.3288 255 211.6976) 0.08820294 1000 "7.245" "0.1959557 0.2770977 0.2300428"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [613.4004,-636.1774,467.9938] (color 217.8849 232.7966 255) 0.0889806 1000 "3.3645" "0.2388538 0.2552005 0.2795408"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [-928.3026,-361.843,85.57982] (color 215.4495 236.3727 255) 0.08753207 1000 "4.4988" "0.2323391 0.2549025 0.2749901"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [-925.099,-363.2459,110.6539] (color 218.7857 235.2145 255) 0.08600386 1000 "2.1131" "0.2318177 0.249225 0.2701891"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [-924.5536,-375.7217,63.51268] (color 218.4928 240.5283 255) 0.08421432 1000 "1.4295" "0.2266903 0.2495524 0.2645671"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [824.6114,564.0496,43.17494] (color 222.1234 235.8579 255) 0.08493039 1000 "1.2145" "0.2324166 0.2467876 0.2668167"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [608.8151,-646.8539,459.2649] (color 230.0746 244.189 255) 0.08195378 1000 "1.3245" "0.232299 0.2465498 0.2574654"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [824.1467,565.4706,32.01954] (color 212.0953 229.4191 255) 0.08701889 1000 "1.5365" "0.227381 0.2459534 0.2733779"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-936.7843,-339.5139,84.64924] (color 210.2525 232.513 255) 0.08443596 1000 "1.6314" "0.2187149 0.2418714 0.2652634"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-923.4851,-377.161,70.17742] (color 217.3996 238.9262 255) 0.08145015 1000 "1.4284" "0.2181525 0.2397537 0.2558832"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [-923.9517,-376.355,68.33842] (color 213.9617 236.0439 255) 0.08155504 1000 "1.8097" "0.2149792 0.2371664 0.2562127"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [-844.0866,-526.0152,-104.0473] (color 196.5979 237.6895 255) 0.08235804 1000 "7.245" "0.1994778 0.2411713 0.2587354"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [-911.6863,147.2887,383.5808] (color 185.7857 255 229.3709) 0.07915059 1000 "7.245" "0.1811657 0.2486589 0.2236671"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [824.7266,563.9374,42.43367] (color 217.8954 231.798 255) 0.08181054 1000 "1.2121" "0.2196175 0.23363 0.2570154"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [-927.5061,-362.5808,90.92576] (color 205.6628 225.6559 255) 0.08429231 1000 "4.0145" "0.2135765 0.2343389 0.2648121"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [-930.3807,-359.1016,73.74066] (color 199.3079 223.8227 255) 0.08481313 1000 "5.2623" "0.2082559 0.2338714 0.2664483"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [834.3842,551.0954,9.843313] (color 204.4293 226.1466 255) 0.08161816 1000 "7.245" "0.2055605 0.227398 0.256411"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [612.8889,-635.1194,470.0964] (color 203.0637 214.6489 255) 0.08455937 1000 "2.1708" "0.2115455 0.2236145 0.2656511"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [832.1292,553.8445,28.58705] (color 190.9496 213.5749 255) 0.08494949 1000 "3.7205" "0.1998431 0.2235223 0.2668767"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [836.5934,546.8401,32.82335] (color 220.6741 237.2526 255) 0.07479945 1000 "1.2829" "0.2033572 0.2186348 0.2349894"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [846.0285,532.6048,23.82811] (color 213.4058 233.3468 255) 0.07599152 1000 "1.2138" "0.1997934 0.2184624 0.2387344"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [-923.4417,-377.2466,70.28826] (color 213.2195 233.5237 255) 0.07545033 1000 "1.4275" "0.1981973 0.2170709 0.2370342"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [-919.0896,58.52933,389.6776] (color 181.4773 255 217.7878) 0.07332192 1000 "5.7904" "0.1639328 0.2303476 0.196733"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [822.3516,568.2578,28.65165] (color 214.2362 232.2725 255) 0.07535181 1000 "1.2813" "0.1988824 0.2156261 0.2367247"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [834.4029,551.0707,9.636454] (color 221.0902 236.6049 255) 0.07308166 1000 "7.245" "0.1990616 0.2130305 0.2295928"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [-921.3162,15.74134,388.4954] (color 174.7365 255 215.9465) 0.06949555 1000 "5.6523" "0.1496064 0.2183267 0.1848897"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [829.9219,556.93,32.53622] (color 213.4634 227.8434 255) 0.07161033 1000 "3.1885" "0.1883254 0.2010119 0.2249705"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [574.1225,-682.7294,451.9557] (color 211.9453 225.6234 255) 0.07194797 1000 "7.245" "0.1878676 0.1999919 0.2260312"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [609.5221,-619.8054,494.2915] (color 217.09 232.3684 255) 0.06757684 1000 "7.245" "0.1807372 0.1934572 0.2122989"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [-957.8301,-267.3357,105.324] (color 226.4223 246.3433 255) 0.06408988 1000 "1.2136" "0.1787798 0.1945091 0.2013443"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [613.1438,-635.8185,468.8172] (color 215.8536 231.0154 255) 0.06666657 1000 "2.2949" "0.1772871 0.18974 0.2094392"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [832.1655,553.8763,26.86193] (color 188.2367 206.7222 255) 0.07408599 1000 "4.0269" "0.1718106 0.188683 0.232748"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [897.1843,417.6295,-143.6869] (color 199.8317 246.762 255) 0.06325161 1000 "7.245" "0.1557204 0.1922913 0.1987108"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [-923.9588,-364.2339,116.7636] (color 213.519 232.161 255) 0.06499509 1000 "1.2773" "0.1709727 0.1859 0.2041881"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [830.2027,556.5301,32.21482] (color 217.5771 234.1783 255) 0.06414743 1000 "3.2461" "0.1719501 0.1850699 0.2015251"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-924.7359,-361.3579,119.516] (color 214.4463 233.3457 255) 0.06437907 1000 "1.2127" "0.1700877 0.1850777 0.2022528"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [828.3112,560.0813,-14.47373] (color 216.6673 236.1679 255) 0.06278542 1000 "1.0293" "0.1675952 0.1826792 0.1972462"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [878.5235,470.5179,-82.5193] (color 206.6884 239.6208 255) 0.06256282 1000 "7.245" "0.1593097 0.184693 0.1965469"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [-929.9899,-359.8873,74.83289] (color 207.3243 228.5494 255) 0.06414533 1000 "5.6127" "0.1638418 0.1806154 0.2015185"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [613.1216,-635.7685,468.9139] (color 227.523 240.78 255) 0.06006947 1000 "2.2647" "0.1683794 0.1781902 0.1887138"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [-930.1444,-359.7472,73.57512] (color 200.212 222.5427 255) 0.06448029 1000 "5.8635" "0.1590475 0.1767869 0.2025708"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [822.3337,568.2633,29.05501] (color 214.3393 231.0265 255) 0.0610237 1000 "1.0324" "0.1611424 0.1736881 0.1917116"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [-896.4376,-442.8458,-16.94994] (color 221.2039 248.2444 255) 0.05491715 1000 "1.2785" "0.1496616 0.1679566 0.1725273"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [-932.5366,-355.4557,63.45702] (color 197.8713 219.2706 255) 0.0611663 1000 "7.245" "0.1491093 0.1652351 0.1921596"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [769.4621,638.1853,25.44886] (color 159.0469 191.7658 255) 0.06537703 1000 "5.0322" "0.1281032 0.1544564 0.205388"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [-932.5532,-355.4607,63.18444] (color 192.6981 217.9636 255) 0.05644268 1000 "7.245" "0.1339969 0.1515658 0.1773199"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [-962.7274,-269.5605,-22.20444] (color 197.3346 239.4984 255) 0.05228332 1000 "7.245" "0.1271089 0.1542679 0.1642529"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [-356.1361,198.4113,-913.1265] (color 200.2943 255 228.7595) 0.03941625 1000 "7.245" "0.09726436 0.1238298 0.1110873"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [319.7768,-267.1,-909.0657] (color 210.1728 239.5689 255) 0.03605515 1000 "7.245" "0.09335844 0.1064162 0.1132706"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [206.8298,398.0377,-893.7491] (color 212.5641 251.8672 255) 0.03137499 1000 "7.245" "0.08216432 0.0973565 0.09856745"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [-249.0085,-428.3402,-868.6308] (color 204.9374 255 238.7684) 0.03126474 1000 "7.245" "0.07893793 0.09822109 0.09196899"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [727.0827,87.91218,680.8981] (color 228.8977 255 248.0795) 0.01945682 1000 "7.245" "0.05486847 0.06112539 0.05946648"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [-852.4346,445.7572,-273.232] (color 206.2685 255 227.9641) 0.01740538 1000 "7.245" "0.04423094 0.05468062 0.04888321"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [-937.3519,-345.4008,45.4942] (color 197.9339 226.4559 255) 0.008025592 1000 "7.245" "0.01957073 0.02239084 0.02521314"
    )
)
