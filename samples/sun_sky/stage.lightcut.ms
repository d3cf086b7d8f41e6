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
        usdlightcutLight rigLayer "usdlightcut_Sky_light_000" [601.2499,-343.0546,721.6731] (color 255 234.8742 204.73) 0.6943262 1000 "0.6609" "2.18129 2.009132 1.751277"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_001" [601.2353,-347.6478,719.4839] (color 255 234.8997 204.8753) 0.6894439 1000 "0.6609" "2.165952 1.995222 1.740197"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_002" [601.1004,-340.8707,722.8316] (color 255 234.8679 204.6759) 0.6862946 1000 "0.6609" "2.156058 1.985838 1.730561"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_003" [604.6077,-348.3822,716.2956] (color 255 234.9953 205.2155) 0.6852244 1000 "0.6651" "2.152696 1.983817 1.732418"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_004" [585.6313,-368.2691,722.0899] (color 255 234.7538 204.5947) 0.6841969 1000 "0.6609" "2.149468 1.978806 1.724587"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_005" [604.086,-349.9392,715.9768] (color 255 234.9957 205.2346) 0.6830176 1000 "0.6651" "2.145763 1.977432 1.727"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_006" [589.8717,-362.1905,721.7128] (color 255 234.7798 204.6186) 0.6800127 1000 "0.6609" "2.136323 1.966924 1.714241"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_007" [599.8874,-340.4702,724.027] (color 255 234.8403 204.5709) 0.6789225 1000 "0.6567" "2.132898 1.964276 1.711093"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_008" [584.4435,-374.8423,719.666] (color 255 234.7995 204.8368) 0.6758935 1000 "0.6609" "2.123382 1.955173 1.705674"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_009" [605.6618,-346.4099,716.3616] (color 255 235.0178 205.2663) 0.6722867 1000 "0.6651" "2.112051 1.946547 1.700129"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_010" [600.0903,-338.307,724.8724] (color 255 234.8433 204.5492) 0.6724554 1000 "0.6567" "2.112581 1.945591 1.694615"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_011" [586.9517,-378.1691,715.8742] (color 255 234.8973 205.223) 0.6717672 1000 "0.6651" "2.110419 1.944045 1.698456"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_012" [588.1053,-374.8165,716.6902] (color 255 234.8851 205.1394) 0.6700881 1000 "0.6651" "2.105144 1.939086 1.693521"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_013" [583.0826,-367.0335,724.7766] (color 255 234.6866 204.3429) 0.6696788 1000 "0.6567" "2.103858 1.936263 1.685915"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_014" [597.8567,-343.6307,724.2136] (color 255 234.805 204.4863) 0.6686618 1000 "0.6567" "2.100663 1.934299 1.684536"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_015" [583.8225,-377.3247,718.8723] (color 255 234.8181 204.9365) 0.6633769 1000 "0.6609" "2.08406 1.919118 1.674902"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_016" [580.8175,-369.8126,725.1825] (color 255 234.6662 204.3049) 0.6632524 1000 "0.6567" "2.083669 1.917517 1.669427"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_017" [586.6381,-361.5966,724.6404] (color 255 234.7064 204.3514) 0.6619945 1000 "0.6567" "2.079717 1.914208 1.66664"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_018" [595.8711,-361.843,716.943] (color 255 234.9169 205.0985) 0.6602785 1000 "0.6651" "2.074326 1.910958 1.668397"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_019" [608.363,-371.3135,701.4419] (color 255 235.3916 206.8682) 0.6576333 1000 "0.6692" "2.066016 1.907148 1.676051"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_020" [615.0755,-352.4659,705.3013] (color 255 235.3524 206.5078) 0.6563976 1000 "0.6692" "2.062134 1.903248 1.669987"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_021" [603.4923,-376.5824,702.839] (color 255 235.3337 206.7311) 0.6557667 1000 "0.6692" "2.060152 1.901268 1.670187"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_022" [611.704,-361.1079,703.8603] (color 255 235.3452 206.5862) 0.6553173 1000 "0.6692" "2.05874 1.900057 1.667872"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_023" [601.7117,-338.4209,723.4738] (color 255 234.8914 204.7115) 0.6560185 1000 "0.6609" "2.060943 1.898423 1.654505"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_024" [584.2939,-350.9753,731.7219] (color 255 234.5447 203.65) 0.6263536 1000 "0.6524" "1.967748 1.809901 1.571497"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_025" [595.7458,-381.8589,706.5909] (color 255 235.2255 206.4322) 0.6240153 1000 "0.6692" "1.960402 1.808379 1.58702"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_026" [587.0033,-379.2892,715.239] (color 255 234.9362 205.3882) 0.6244899 1000 "0.6651" "1.961893 1.807528 1.580195"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_027" [587.7047,-345.347,731.6684] (color 255 234.582 203.7072) 0.6220842 1000 "0.6524" "1.954335 1.79785 1.561224"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_028" [618.3859,-348.5491,704.3525] (color 255 235.4931 206.9393) 0.6127726 1000 "0.6692" "1.925082 1.777818 1.562255"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_029" [608.465,-340.0073,717.0532] (color 255 235.1463 205.5884) 0.5835976 1000 "0.6651" "1.833426 1.69068 1.478162"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_030" [581.5133,-366.0298,726.5428] (color 255 234.6499 204.2086) 0.5266026 1000 "0.6524" "1.654371 1.522345 1.32485"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_031" [597.6712,-339.3378,726.3876] (color 255 234.84 204.4684) 0.521559 1000 "0.6524" "1.638526 1.508986 1.31383"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_032" [580.8337,-371.8615,724.121] (color 255 234.7381 204.6344) 0.4349307 1000 "0.6567" "1.366375 1.257805 1.0965"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_033" [612.0286,-375.2724,696.1261] (color 255 236.0698 209.3776) 0.4231586 1000 "0.6732" "1.329392 1.230703 1.091548"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_034" [618.7777,-366.7839,694.6824] (color 255 236.2009 209.6803) 0.4190034 1000 "0.6732" "1.316338 1.219295 1.082393"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_035" [599.9685,-338.3834,724.9376] (color 255 234.9907 204.8796) 0.4160998 1000 "0.6567" "1.307216 1.204641 1.050282"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_036" [611.3163,-376.6811,695.9911] (color 255 236.5057 211.0072) 0.3264032 1000 "0.6732" "1.025426 0.9510551 0.8485186"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_037" [622.2364,-358.3338,696.002] (color 255 236.7009 211.2582) 0.3214662 1000 "0.6732" "1.009916 0.9374432 0.8366786"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_038" [581.2858,-369.3412,725.0476] (color 255 234.7518 204.6693) 0.3212819 1000 "0.6524" "1.009337 0.9291914 0.8101191"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_039" [600.0068,-339.3326,724.462] (color 255 235.1324 205.2356) 0.3096314 1000 "0.6524" "0.9727356 0.8969477 0.782902"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_040" [588.9094,-378.757,713.953] (color 255 235.56 207.8685) 0.2492613 1000 "0.6692" "0.7830775 0.7233794 0.6383416"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_041" [744.213,545.0056,-386.1553] (color 157.4364 187.3135 255) 0.205468 1000 "7.245" "0.3985283 0.4741581 0.6454969"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_042" [764.9859,483.5028,425.4664] (color 77.30934 135.0083 255) 0.2542476 1000 "7.245" "0.2421578 0.4228896 0.7987423"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_043" [-677.5138,430.0295,-596.699] (color 255 202.9426 89.97958) 0.1520803 1000 "7.245" "0.4777745 0.3802385 0.168588"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_044" [626.7308,-314.7958,712.8198] (color 255 242.9973 229.3032) 0.1250437 1000 "7.245" "0.3928363 0.3743457 0.3532494"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_045" [-159.5683,-865.8705,-474.1374] (color 161.7514 183.976 255) 0.1590822 1000 "7.245" "0.3170147 0.3605722 0.4997714"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_046" [179.863,310.2687,933.4788] (color 115.0158 157.8741 255) 0.1835265 1000 "7.245" "0.2600556 0.35696 0.5765656"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_047" [-595.8289,6.058882,803.0885] (color 93.60731 140.4038 255) 0.2054864 1000 "7.245" "0.2369751 0.3554444 0.6455547"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_048" [-97.18899,-984.5467,145.678] (color 68.08658 127.1421 255) 0.2274517 1000 "7.245" "0.1907921 0.3562773 0.7145605"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_049" [-453.7662,608.1434,651.3508] (color 84.52592 143.6334 255) 0.176908 1000 "7.245" "0.1842244 0.3130492 0.5557728"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_050" [-931.4284,348.3632,105.2815] (color 50.94859 127.4549 255) 0.202783 1000 "7.245" "0.1272839 0.3184183 0.6370617"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_051" [36.32475,-267.7176,962.8124] (color 142.3843 177.591 255) 0.1338505 1000 "7.245" "0.2347967 0.2928537 0.4205039"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_052" [-58.35586,-729.0554,681.9625] (color 91.69833 142.488 255) 0.1517722 1000 "7.245" "0.1714602 0.2664281 0.4768064"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_053" [987.0846,60.80852,148.2106] (color 247.7813 234.1989 255) 0.07559494 1000 "7.245" "0.2307655 0.2181159 0.2374885"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_054" [656.4016,-173.8041,734.1179] (color 203.6228 219.4564 255) 0.0790605 1000 "7.245" "0.1983333 0.2137556 0.2483759"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_055" [444.3893,-879.8719,-168.3555] (color 255 204.9646 37.08258) 0.04963295 1000 "7.245" "0.1559265 0.125331 0.02267513"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_056" [538.9339,-802.7253,255.3085] (color 80.05603 137.3255 255) 0.05447772 1000 "7.245" "0.05373071 0.09216793 0.1711468"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_057" [-793.9731,289.3658,534.672] (color 255 210.1242 112.1357) 0.03115763 1000 "7.245" "0.09788458 0.0806585 0.04304453"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_058" [532.3576,-441.3134,722.3834] (color 255 240.901 253.5321) 0.02622481 1000 "7.245" "0.08238767 0.07783245 0.08191342"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_059" [574.6988,-818.263,-12.92466] (color 255 190.7121 0) 0.03059061 1000 "7.245" "0.09610324 0.07187471 0"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_060" [-441.1065,793.905,-418.4972] (color 169.014 235.2183 255) 0.02504279 1000 "7.245" "0.05214531 0.07257106 0.07867425"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_061" [-726.9626,683.1731,69.28099] (color 0 32.5046 255) 0.09292767 1000 "7.245" "0 0.03721341 0.2919409"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_062" [97.44355,-825.1613,556.4293] (color 255 164.0257 115.4532) 0.01571463 1000 "7.245" "0.04936897 0.031756 0.02235217"
        usdlightcutLight rigLayer "usdlightcut_Sky_light_063" [-472.4755,783.5527,-403.4997] (color 0 102.6867 255) 0.01949215 1000 "7.245" "0 0.02465948 0.06123641"
    )
)
