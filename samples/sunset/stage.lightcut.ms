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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [982.3368,168.8207,80.70979] (color 255 125.5425 64.60438) 0.137099 1000 "7.245" "0.4307091 0.2120483 0.1091204"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [914.4752,315.3401,253.5659] (color 255 157.8382 105.32) 0.07097492 1000 "7.245" "0.2229743 0.1380152 0.09209276"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [939.0719,-167.3653,300.2214] (color 255 161.0179 114.0004) 0.06725213 1000 "7.245" "0.2112788 0.1334105 0.0944544"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [959.3069,95.46623,265.7378] (color 255 135.183 82.48077) 0.07442913 1000 "7.245" "0.233826 0.123958 0.07563195"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [-993.5167,55.66906,-99.12338] (color 255 162.7301 160.1917) 0.06212613 1000 "7.245" "0.195175 0.1245524 0.1226095"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [834.0098,515.4228,196.8933] (color 255 188.7538 137.587) 0.05065981 1000 "7.245" "0.1591525 0.1178064 0.08587181"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [850.9164,256.9743,458.1545] (color 236.4325 229.586 255) 0.04135985 1000 "7.245" "0.1204747 0.1169861 0.1299358"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [850.4753,-378.437,365.3453] (color 212.3964 219.3613 255) 0.04317495 1000 "7.245" "0.1129766 0.1166814 0.1356381"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [703.3093,685.5797,187.9801] (color 255 190.69 149.5484) 0.04683465 1000 "7.245" "0.1471354 0.1100285 0.08628966"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [770.8291,481.3263,417.3099] (color 229.3273 231.0651 255) 0.0401673 1000 "7.245" "0.1134849 0.1143449 0.1261893"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [891.4315,30.49523,452.1281] (color 248.7525 231.6493 255) 0.03903972 1000 "7.245" "0.1196421 0.111416 0.1226469"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [181.1113,962.7419,200.8151] (color 209.4625 211.7981 255) 0.04305396 1000 "7.245" "0.1111038 0.1123427 0.135258"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [811.2998,-172.6836,558.5454] (color 209.6487 217.1845 255) 0.0418164 1000 "7.245" "0.1080061 0.1118884 0.1313701"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [-546.5253,797.4749,255.6245] (color 128.8834 182.0404 255) 0.05136789 1000 "7.245" "0.08156396 0.1152044 0.161377"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [-666.9219,-473.3175,575.4874] (color 68.7992 133.8705 255) 0.06910199 1000 "7.245" "0.05857114 0.1139686 0.2170903"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [940.9272,-323.8687,98.81864] (color 255 163.5558 111.1935) 0.04903061 1000 "7.245" "0.1540342 0.09879676 0.06716704"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [643.1064,408.9456,647.4393] (color 135.9059 168.6458 255) 0.05205439 1000 "7.245" "0.08715759 0.108154 0.1635337"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [420.3329,840.452,341.9952] (color 185.9012 195.6658 255) 0.04416572 1000 "7.245" "0.1011526 0.1064658 0.1387507"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [-894.2829,-320.8564,311.9444] (color 98.8214 169.4659 255) 0.05395365 1000 "7.245" "0.06568734 0.1126453 0.1695004"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [-823.566,513.8601,240.1809] (color 138.857 185.9181 255) 0.04787231 1000 "7.245" "0.08189585 0.1096518 0.1503953"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [828.4188,-535.443,164.3871] (color 255 190.4937 157.5576) 0.04282089 1000 "7.245" "0.1345258 0.1004954 0.0831199"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [618.5535,661.585,423.9065] (color 222.8391 220.4013 255) 0.03832454 1000 "7.245" "0.1052151 0.104064 0.1204001"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [-836.952,207.9363,506.235] (color 60.22009 133.2754 255) 0.06709699 1000 "7.245" "0.0497799 0.1101699 0.2107914"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [679.257,-605.2139,415.1216] (color 160.6908 186.0577 255) 0.04547219 1000 "7.245" "0.09002154 0.1042325 0.1428551"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [739.4765,111.7121,663.8485] (color 139.9143 174.2632 255) 0.04871532 1000 "7.245" "0.08397255 0.1045878 0.1530437"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [535.5195,836.9544,112.8104] (color 255 193.565 168.8094) 0.03959597 1000 "7.245" "0.1243944 0.09442509 0.0823488"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [-653.3294,533.5181,537.1398] (color 93.05042 146.9791 255) 0.05616858 1000 "7.245" "0.06439043 0.1017088 0.1764588"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [89.90824,-905.6907,414.2956] (color 108.2911 157.3496 255) 0.05104927 1000 "7.245" "0.068107 0.09896118 0.160376"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [923.2894,382.888,30.55189] (color 255 62.78388 20.82883) 0.07755834 1000 "7.245" "0.2436567 0.05999103 0.0199023"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [221.8778,-963.591,-149.2064] (color 255 208.8878 220.0488) 0.03527612 1000 "7.245" "0.1108232 0.09078282 0.09563339"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [661.6698,-738.4709,129.8223] (color 255 215.234 212.9484) 0.03409067 1000 "7.245" "0.107099 0.09039741 0.08943745"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [674.0333,-416.5449,610.0569] (color 138.7969 172.9025 255) 0.04354241 1000 "7.245" "0.07445638 0.09275203 0.1367925"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [427.9174,653.8246,624.0193] (color 103.8029 145.8518 255) 0.04987722 1000 "7.245" "0.06378541 0.08962388 0.1566939"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [-349.2455,779.4466,520.0871] (color 81.9916 140.8387 255) 0.05276005 1000 "7.245" "0.05329473 0.09154547 0.1657506"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [-365.9802,913.0475,-180.0077] (color 141.6988 196.5824 255) 0.03758132 1000 "7.245" "0.06560664 0.09101777 0.1180652"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [599.0165,-139.1723,788.5495] (color 103.815 147.2478 255) 0.04829907 1000 "7.245" "0.06177439 0.08761874 0.151736"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [422.1757,-460.7143,780.7112] (color 99.69299 142.7286 255) 0.04931604 1000 "7.245" "0.06057069 0.08671794 0.1549309"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [165.9995,820.5836,546.8882] (color 101.023 148.5137 255) 0.04763463 1000 "7.245" "0.05928608 0.08715629 0.1496486"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [-678.6012,-96.77412,728.1038] (color 48.45604 117.3844 255) 0.06165624 1000 "7.245" "0.03680736 0.08916553 0.1936988"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [456.8255,-777.8253,431.6228] (color 121.4385 160.1759 255) 0.04367836 1000 "7.245" "0.06534799 0.08619321 0.1372196"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [-86.73126,908.7724,408.1794] (color 84.69272 152.9917 255) 0.0466451 1000 "7.245" "0.04867004 0.08791917 0.1465399"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [-351.9361,-788.8341,503.8668] (color 165.8757 169.331 255) 0.03861395 1000 "7.245" "0.07891082 0.08055458 0.1213093"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [948.7752,-239.5181,-206.0503] (color 255 195.2533 167.1471) 0.03156468 1000 "7.245" "0.09916336 0.07592931 0.0649995"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [381.2682,513.5384,-768.7086] (color 185.0973 209.9461 255) 0.03118166 1000 "7.245" "0.07110646 0.08065228 0.09796007"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [-85.53475,-724.2726,684.1878] (color 75.54701 129.0888 255) 0.05098131 1000 "7.245" "0.04745021 0.08107914 0.1601625"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [303.283,-91.04389,948.5412] (color 111.7577 149.2637 255) 0.04312953 1000 "7.245" "0.05938298 0.07931198 0.1354954"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [-405.6755,-180.149,896.088] (color 72.24938 125.8664 255) 0.05153739 1000 "7.245" "0.04587396 0.07991748 0.1619095"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [-499.6547,-200.4298,-842.7177] (color 245.7342 230.9749 255) 0.02697967 1000 "7.245" "0.0816793 0.07677346 0.08475913"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [46.34568,-451.4505,891.0917] (color 92.01321 135.7079 255) 0.04706826 1000 "7.245" "0.05335659 0.07869426 0.1478693"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [792.2552,607.2739,-59.58312] (color 255 193.9442 144.5396) 0.03090363 1000 "7.245" "0.09708662 0.07384072 0.05503081"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [6.513439,-651.7675,-758.3908] (color 248.141 220.1661 255) 0.02662474 1000 "7.245" "0.08139423 0.07221803 0.0836441"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [987.9199,127.4967,-88.08382] (color 255 45.25437 7.809273) 0.06958865 1000 "7.245" "0.2186192 0.03879793 0.006695116"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [589.9449,-247.1786,-768.6792] (color 236.8173 232.8842 255) 0.0257392 1000 "7.245" "0.07509622 0.07384903 0.08086208"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [301.001,472.2397,828.4854] (color 81.99561 130.4794 255) 0.04673158 1000 "7.245" "0.04720746 0.07512112 0.1468116"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [953.6525,1.451442,-300.9066] (color 255 193.7085 170.2956) 0.02940874 1000 "7.245" "0.09239029 0.07018346 0.06170061"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [395.922,913.3642,-94.92921] (color 255 191.8576 173.5061) 0.02933232 1000 "7.245" "0.09215019 0.0693322 0.06270048"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [-328.622,548.382,768.9504] (color 64.58454 123.4793 255) 0.04915736 1000 "7.245" "0.0391135 0.07478119 0.1544324"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [-63.61461,-990.8926,118.6807] (color 255 210.8478 210.4782) 0.02655301 1000 "7.245" "0.08341874 0.06897514 0.06885422"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [844.9843,150.3332,-513.2264] (color 160.3241 207.911 255) 0.02890344 1000 "7.245" "0.05708971 0.07403492 0.09080282"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [-277.2209,706.5059,-651.1513] (color 184.7765 210.9523 255) 0.02747851 1000 "7.245" "0.06255322 0.07141464 0.08632629"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [89.93781,256.1673,962.4394] (color 90.34803 139.535 255) 0.04118898 1000 "7.245" "0.04584683 0.07080661 0.129399"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-284.1703,230.7514,930.5918] (color 74.10246 129.4027 255) 0.04458146 1000 "7.245" "0.04070021 0.07107341 0.1400568"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [-72.2122,-126.2138,989.3712] (color 111.6696 152.2314 255) 0.03348104 1000 "7.245" "0.04606211 0.06279325 0.1051838"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [646.7339,708.1941,-283.1896] (color 241.3036 255 217.6328) 0.01720312 1000 "7.245" "0.05114235 0.05404518 0.04612549"
    )
)
