-- usdlightcut 0.1.0: DistantLight rig of </World/Env/Sky> (64 lights)
-- texture: ./sun_sky.exr; N = 64; method irradiance-fit
-- axes: USD Z-up -> 3ds Max Z-up (unchanged); lights 1000 units from the origin, aimed at it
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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [601.1601,-341.1083,722.6698] (color 255 234.8367 204.9016) 0.7113166 1000 "0.6609" "2.234667 2.057967 1.795635"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [603.1061,-345.5037,718.9507] (color 255 234.8118 204.8397) 0.7042734 1000 "0.6609" "2.21254 2.037374 1.777317"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [604.8116,-350.4377,715.1199] (color 255 234.7902 204.7861) 0.7039178 1000 "0.6651" "2.211423 2.036158 1.775956"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [600.8429,-340.2948,723.3169] (color 255 234.8442 204.9246) 0.7037106 1000 "0.6609" "2.210772 2.036028 1.776634"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [604.9223,-350.5595,714.9664] (color 255 234.7896 204.7854) 0.7022301 1000 "0.6651" "2.206121 2.031272 1.771692"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [600.6326,-339.9128,723.671] (color 255 234.8497 204.9419) 0.6964595 1000 "0.6567" "2.187992 2.015096 1.758476"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [600.0935,-338.8716,724.606] (color 255 234.8602 204.9725) 0.6892173 1000 "0.6567" "2.16524 1.99423 1.740449"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [604.4031,-349.8058,715.7743] (color 255 234.7984 204.8131) 0.6892393 1000 "0.6651" "2.165309 1.993769 1.739152"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [600.7934,-340.6103,723.2095] (color 255 234.8505 204.9488) 0.6847126 1000 "0.6567" "2.151088 1.981115 1.728875"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [584.4304,-367.3314,723.539] (color 255 234.9849 205.3134) 0.682761 1000 "0.6609" "2.144957 1.976598 1.727013"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [586.2423,-365.7723,722.8627] (color 255 234.9705 205.2773) 0.676215 1000 "0.6609" "2.124392 1.957527 1.710154"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [600.3868,-339.3661,724.1314] (color 255 234.8621 204.9841) 0.6736933 1000 "0.6609" "2.11647 1.949328 1.701344"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [586.8163,-374.9441,717.6793] (color 255 234.9724 205.2935) 0.6708359 1000 "0.6609" "2.107493 1.941971 1.696685"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [583.6242,-367.4033,724.1531] (color 255 235.0009 205.3616) 0.6686182 1000 "0.6567" "2.100526 1.935786 1.691637"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [587.6534,-377.0821,715.8719] (color 255 234.9674 205.2844) 0.6678033 1000 "0.6651" "2.097966 1.933152 1.68894"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [587.6267,-376.6457,716.1235] (color 255 234.9686 205.2881) 0.6655732 1000 "0.6651" "2.09096 1.926706 1.68333"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [579.488,-368.7573,726.7817] (color 255 235.0469 205.4872) 0.6598535 1000 "0.6567" "2.072991 1.910785 1.670482"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [585.3576,-366.4769,723.2228] (color 255 234.989 205.3339) 0.6595823 1000 "0.6567" "2.072139 1.909528 1.66855"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [587.4057,-376.1576,716.5613] (color 255 234.9742 205.3054) 0.6588292 1000 "0.6609" "2.069773 1.907228 1.666414"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [609.2267,-371.3945,700.649] (color 255 234.7694 204.7844) 0.6436118 1000 "0.6692" "2.021966 1.861552 1.623793"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [590.4591,-361.6091,721.5241] (color 255 234.9441 205.2193) 0.6430796 1000 "0.6651" "2.020294 1.861397 1.625896"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [612.8536,-352.967,706.9828] (color 255 234.7366 204.6831) 0.6427116 1000 "0.6692" "2.019138 1.858689 1.62072"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [610.2397,-362.3675,704.4837] (color 255 234.7554 204.7381) 0.6416459 1000 "0.6692" "2.01579 1.855755 1.618466"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [608.5348,-371.8989,700.9826] (color 255 234.7778 204.8101) 0.6371297 1000 "0.6692" "2.001602 1.84287 1.60764"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [587.6655,-377.3817,715.7041] (color 255 234.9939 205.3772) 0.623416 1000 "0.6651" "1.958519 1.804863 1.577393"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [590.3968,-380.0088,712.0568] (color 255 234.9788 205.3518) 0.6063822 1000 "0.6692" "1.905006 1.755436 1.534104"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [618.1573,-352.1503,702.7601] (color 255 234.7067 204.6387) 0.5975991 1000 "0.6692" "1.877413 1.728005 1.506632"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [600.9463,-343.157,721.8773] (color 255 234.8788 205.0663) 0.5956587 1000 "0.6651" "1.871317 1.723658 1.504879"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [591.5694,-340.8207,730.6756] (color 255 234.9885 205.3554) 0.5850972 1000 "0.6524" "1.838137 1.693886 1.48028"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [585.5944,-346.8921,732.6289] (color 255 235.0445 205.5042) 0.5827108 1000 "0.6524" "1.83064 1.68738 1.47531"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [599.9546,-339.3249,724.5089] (color 255 234.9287 205.2283) 0.5463436 1000 "0.6524" "1.716389 1.58129 1.381378"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [582.8311,-367.5247,724.73] (color 255 235.1136 205.737) 0.5325455 1000 "0.6524" "1.673041 1.542568 1.349829"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [599.9633,-339.3809,724.4754] (color 255 234.9986 205.4889) 0.4515872 1000 "0.6567" "1.418703 1.307424 1.143246"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [578.7155,-368.0116,727.7746] (color 255 235.2718 206.2267) 0.4468743 1000 "0.6567" "1.403897 1.295284 1.135376"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [609.9505,-373.5679,698.8615] (color 255 234.8526 205.1867) 0.422692 1000 "0.6732" "1.327926 1.223007 1.068521"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [626.7053,-367.3661,687.2282] (color 255 234.6394 204.6541) 0.4182614 1000 "0.6732" "1.314007 1.209089 1.054576"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [599.7997,-340.1099,724.2691] (color 255 235.1088 205.9006) 0.3538505 1000 "0.6524" "1.111654 1.02494 0.8976088"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [579.8574,-368.0206,726.8605] (color 255 235.4571 206.8556) 0.3424585 1000 "0.6524" "1.075865 0.9934123 0.8727405"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [609.3413,-373.6148,699.3677] (color 255 234.9336 205.5425) 0.3317712 1000 "0.6732" "1.04229 0.96027 0.8401366"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [637.1392,-358.0615,682.5288] (color 255 234.5236 204.5192) 0.3315745 1000 "0.6732" "1.041672 0.9580262 0.8354585"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [586.495,-379.7536,715.4096] (color 255 235.5354 207.246) 0.2737049 1000 "0.6692" "0.8598692 0.7942338 0.6988409"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [-649.3325,452.8325,-610.991] (color 255 246.225 198.2457) 0.1477641 1000 "7.245" "0.4642145 0.4482401 0.3608962"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [728.3016,574.2574,-373.9054] (color 174.7027 202.3515 255) 0.1489401 1000 "7.245" "0.3205686 0.3713022 0.467909"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [-914.9969,396.0443,77.00391] (color 82.45027 141.234 255) 0.203971 1000 "7.245" "0.2071906 0.3549091 0.6407937"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [728.3752,570.5301,379.4271] (color 67.26721 127.4023 255) 0.2165671 1000 "7.245" "0.1794756 0.339922 0.6803655"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-613.3738,13.21739,789.6821] (color 90.1771 140.8867 255) 0.1924968 1000 "7.245" "0.21386 0.3341205 0.6047465"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [-454.1136,633.1532,626.8157] (color 86.08828 142.1921 255) 0.1879041 1000 "7.245" "0.199292 0.3291709 0.5903181"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [130.4749,377.9348,916.5924] (color 84.81277 138.4365 255) 0.1797692 1000 "7.245" "0.1878391 0.3066024 0.5647615"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [-176.3025,-842.2022,-509.5221] (color 255 247.2664 252.333) 0.0949166 1000 "7.245" "0.2981893 0.2891458 0.2950705"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [-168.7356,-972.7304,159.1346] (color 77.2076 134.2487 255) 0.1741916 1000 "7.245" "0.1656902 0.2881024 0.5472389"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [967.9159,93.64333,233.1734] (color 124.3322 161.9317 255) 0.1317699 1000 "7.245" "0.201841 0.2628801 0.4139672"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [-83.90279,-195.1351,977.181] (color 145.0653 177.8438 255) 0.1143671 1000 "7.245" "0.2043969 0.2505817 0.3592947"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [-158.9285,-709.2635,686.7947] (color 82.32769 136.9586 255) 0.1366944 1000 "7.245" "0.1386457 0.2306481 0.4294381"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [604.6945,124.3116,786.6964] (color 189.7978 208.9144 255) 0.08212984 1000 "7.245" "0.1920445 0.2113873 0.2580185"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [363.2492,-855.0998,369.9382] (color 161.0628 198.302 255) 0.07401717 1000 "7.245" "0.1468715 0.1808295 0.2325318"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [300.569,-935.3454,-186.5135] (color 170.1834 196.972 255) 0.06350772 1000 "7.245" "0.1331538 0.1541136 0.1995154"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [245.5626,-505.4802,827.157] (color 190.4281 211.144 255) 0.05642393 1000 "7.245" "0.1323744 0.1467749 0.177261"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [600.044,-799.7811,17.24386] (color 247.6667 255 236.4352) 0.04286278 1000 "7.245" "0.130785 0.1346574 0.1248539"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [882.9931,209.5691,-420.0047] (color 255 215.2847 155.821) 0.04151646 1000 "7.245" "0.1304278 0.1101142 0.07969957"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [690.2323,-262.376,674.3428] (color 255 237.068 222.651) 0.03039911 1000 "7.245" "0.09550161 0.0887858 0.08338637"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [-370.1569,-884.6878,283.3926] (color 20.24165 76.70117 255) 0.04402796 1000 "7.245" "0.01097953 0.04160448 0.1383179"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-793.9742,289.3911,534.6567] (color 174.0043 179.4813 255) 0.01766953 1000 "7.245" "0.03787866 0.03907094 0.05551046"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [-472.4722,783.5522,-403.5047] (color 17.53842 50.39935 255) 0.0243921 1000 "7.245" "0.005270465 0.0151455 0.07663003"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [-726.957,683.1803,69.26941] (color 0 10.32202 255) 0.02480913 1000 "7.245" "0 0.003154904 0.07794019"
    )
)
