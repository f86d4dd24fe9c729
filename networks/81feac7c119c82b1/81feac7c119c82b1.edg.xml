<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="185" from="n0" to="n1" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7699.649,2406.518 7767.986,2407.179">
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n2" to="n3" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7699.682,2403.087 7768.019,2403.748">
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n4" to="n5" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7699.715,2399.657 7768.052,2400.317">
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n6" to="n7" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7767.952,2410.61 7699.615,2409.949">
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n8" to="n9" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7767.919,2414.041 7699.582,2413.38">
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n10" to="n11" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7767.886,2417.472 7699.549,2416.811">
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n12" to="n13" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7812.019,2295.511 7814.378,2362.466">
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n14" to="n15" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7815.448,2295.391 7817.807,2362.345">
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="193" from="n16" to="n17" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7818.877,2295.27 7821.236,2362.224">
        <param key="womd_lane_id" value="193"/>
    </edge>
    <edge id="194" from="n18" to="n19" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7810.949,2362.586 7808.59,2295.632">
        <param key="womd_lane_id" value="194"/>
    </edge>
    <edge id="195" from="n20" to="n21" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7807.52,2362.707 7805.161,2295.753">
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="196" from="n22" to="n23" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7804.091,2362.828 7801.732,2295.874">
        <param key="womd_lane_id" value="196"/>
    </edge>
    <edge id="197" from="n24" to="n25" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7935.645,2395.779 7861.005,2405.187">
        <param key="womd_lane_id" value="197"/>
    </edge>
    <edge id="198" from="n26" to="n27" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7936.074,2399.183 7861.434,2408.591">
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="199" from="n28" to="n29" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7936.503,2402.587 7861.863,2411.995">
        <param key="womd_lane_id" value="199"/>
    </edge>
    <edge id="200" from="n30" to="n31" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7860.576,2401.782 7935.216,2392.375">
        <param key="womd_lane_id" value="200"/>
    </edge>
    <edge id="201" from="n32" to="n33" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7860.147,2398.378 7934.787,2388.97">
        <param key="womd_lane_id" value="201"/>
    </edge>
    <edge id="202" from="n34" to="n35" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7859.718,2394.974 7934.358,2385.566">
        <param key="womd_lane_id" value="202"/>
    </edge>
    <edge id="203" from="n36" to="n37" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7826.098,2522.126 7818.059,2455.032">
        <param key="womd_lane_id" value="203"/>
    </edge>
    <edge id="204" from="n38" to="n39" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7822.691,2522.534 7814.652,2455.44">
        <param key="womd_lane_id" value="204"/>
    </edge>
    <edge id="205" from="n40" to="n41" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7819.284,2522.942 7811.245,2455.848">
        <param key="womd_lane_id" value="205"/>
    </edge>
    <edge id="206" from="n42" to="n43" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7821.466,2454.623 7829.504,2521.718">
        <param key="womd_lane_id" value="206"/>
    </edge>
    <edge id="207" from="n44" to="n45" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7824.872,2454.215 7832.911,2521.31">
        <param key="womd_lane_id" value="207"/>
    </edge>
    <edge id="208" from="n46" to="n47" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7828.279,2453.807 7836.318,2520.901">
        <param key="womd_lane_id" value="208"/>
    </edge>
    <edge id="209" from="n1" to="n30" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7767.986,2407.179 7773.475,2407.21 7779.463,2407.191 7784.952,2407.128 7790.939,2407.008 7796.426,2406.852 7802.41,2406.632 7808.392,2406.36 7814.371,2406.036 7819.85,2405.694 7825.823,2405.272 7831.793,2404.798 7837.758,2404.273 7843.718,2403.696 7849.177,2403.122 7855.127,2402.447 7860.576,2401.782">
        <param key="womd_lane_id" value="209"/>
    </edge>
    <edge id="212" from="n3" to="n32" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7768.019,2403.748 7773.51,2403.779 7779.5,2403.76 7784.991,2403.696 7790.981,2403.575 7796.47,2403.418 7802.456,2403.196 7807.942,2402.947 7813.924,2402.626 7819.405,2402.285 7825.38,2401.864 7831.352,2401.392 7837.32,2400.868 7843.282,2400.292 7848.744,2399.718 7854.696,2399.043 7860.147,2398.378">
        <param key="womd_lane_id" value="212"/>
    </edge>
    <edge id="215" from="n5" to="n22" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7768.052,2400.317 7771.049,2400.313 7773.547,2400.253 7776.042,2400.129 7778.532,2399.931 7780.517,2399.709 7782.495,2399.42 7784.459,2399.052 7786.404,2398.594 7788.32,2398.029 7789.732,2397.526 7791.114,2396.946 7792.458,2396.284 7793.755,2395.532 7794.992,2394.688 7796.161,2393.75 7797.248,2392.719 7798.248,2391.603 7799.153,2390.409 7799.962,2389.148 7800.677,2387.831 7801.303,2386.469 7801.845,2385.072 7802.31,2383.647 7802.825,2381.717 7803.233,2379.761 7803.551,2377.788 7803.791,2375.804 7803.999,2373.315 7804.122,2370.82 7804.173,2368.323 7804.165,2365.825 7804.091,2362.828">
        <param key="womd_lane_id" value="215"/>
    </edge>
    <edge id="218" from="n13" to="n42" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7814.378,2362.466 7814.842,2373.951 7815.425,2385.431 7816.158,2397.403 7816.981,2408.868 7817.921,2420.324 7818.98,2431.769 7820.161,2443.203 7821.466,2454.623">
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="221" from="n15" to="n44" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7817.807,2362.345 7818.27,2373.794 7818.85,2385.238 7819.581,2397.173 7820.401,2408.602 7821.339,2420.022 7822.395,2431.432 7823.572,2442.831 7824.872,2454.215">
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="224" from="n17" to="n34" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7821.236,2362.224 7821.374,2365.217 7821.548,2367.708 7821.784,2370.193 7822.096,2372.67 7822.41,2374.643 7822.792,2376.603 7823.253,2378.546 7823.807,2380.465 7824.47,2382.349 7825.048,2383.731 7825.704,2385.077 7826.445,2386.379 7827.277,2387.624 7828.203,2388.801 7829.224,2389.897 7830.335,2390.901 7831.531,2391.803 7832.799,2392.6 7834.127,2393.291 7835.505,2393.879 7836.919,2394.372 7838.362,2394.776 7839.824,2395.1 7841.795,2395.422 7843.78,2395.637 7845.774,2395.76 7847.771,2395.805 7849.768,2395.785 7851.764,2395.707 7854.255,2395.543 7856.741,2395.316 7859.718,2394.974">
        <param key="womd_lane_id" value="224"/>
    </edge>
    <edge id="227" from="n25" to="n6" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7861.005,2405.187 7855.558,2405.851 7849.611,2406.527 7843.657,2407.151 7837.699,2407.724 7831.736,2408.246 7825.768,2408.717 7819.797,2409.136 7814.321,2409.476 7808.343,2409.798 7802.364,2410.068 7796.382,2410.286 7790.897,2410.441 7784.912,2410.56 7779.425,2410.623 7773.439,2410.641 7767.952,2410.61">
        <param key="womd_lane_id" value="227"/>
    </edge>
    <edge id="230" from="n27" to="n8" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7861.434,2408.591 7855.99,2409.255 7850.044,2409.931 7844.093,2410.555 7838.137,2411.129 7832.176,2411.652 7826.211,2412.124 7820.243,2412.545 7814.768,2412.887 7808.793,2413.211 7802.816,2413.483 7796.836,2413.705 7791.353,2413.862 7785.371,2413.984 7779.388,2414.054 7773.404,2414.072 7767.919,2414.041">
        <param key="womd_lane_id" value="230"/>
    </edge>
    <edge id="233" from="n29" to="n46" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7861.863,2411.995 7858.911,2412.396 7855.969,2412.862 7853.527,2413.312 7851.099,2413.827 7848.689,2414.422 7846.778,2414.966 7844.89,2415.58 7843.029,2416.275 7841.207,2417.064 7839.873,2417.726 7838.149,2418.711 7836.908,2419.535 7835.721,2420.435 7834.599,2421.414 7833.551,2422.472 7832.586,2423.606 7831.71,2424.811 7830.928,2426.079 7830.241,2427.4 7829.647,2428.766 7829.141,2430.166 7828.594,2432.075 7828.271,2433.529 7827.942,2435.488 7827.715,2437.46 7827.575,2439.442 7827.512,2441.427 7827.513,2443.413 7827.592,2445.894 7827.744,2448.372 7827.957,2450.845 7828.279,2453.807">
        <param key="womd_lane_id" value="233"/>
    </edge>
    <edge id="236" from="n37" to="n18" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7818.059,2455.032 7816.757,2443.637 7815.578,2432.23 7814.519,2420.81 7813.579,2409.38 7812.755,2397.942 7812.02,2385.997 7811.412,2374.045 7810.949,2362.586">
        <param key="womd_lane_id" value="236"/>
    </edge>
    <edge id="239" from="n39" to="n20" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7814.652,2455.44 7813.353,2444.071 7812.176,2432.689 7811.118,2421.296 7810.139,2409.396 7809.319,2397.983 7808.587,2386.065 7807.982,2374.14 7807.52,2362.707">
        <param key="womd_lane_id" value="239"/>
    </edge>
    <edge id="242" from="n41" to="n10" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7811.245,2455.848 7810.862,2452.892 7810.411,2449.945 7809.975,2447.499 7809.473,2445.066 7808.894,2442.65 7808.365,2440.734 7807.77,2438.838 7807.099,2436.967 7806.343,2435.13 7805.49,2433.335 7804.53,2431.595 7803.735,2430.334 7802.57,2428.725 7801.615,2427.58 7800.591,2426.498 7799.501,2425.482 7798.347,2424.538 7797.137,2423.668 7795.876,2422.873 7794.128,2421.929 7792.774,2421.305 7790.926,2420.575 7789.039,2419.953 7787.122,2419.428 7785.184,2418.988 7783.23,2418.623 7781.266,2418.323 7778.799,2418.027 7776.325,2417.806 7773.845,2417.648 7770.867,2417.528 7767.886,2417.472">
        <param key="womd_lane_id" value="242"/>
    </edge>
</edges>
