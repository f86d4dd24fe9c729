<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="185" from="n0" to="n1" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7703.237,2406.553 7771.574,2407.214">
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n2" to="n3" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7703.27,2403.122 7771.607,2403.783">
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n4" to="n5" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7771.541,2410.645 7703.204,2409.984">
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n6" to="n7" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7771.508,2414.076 7703.171,2413.415">
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n8" to="n9" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7812.151,2299.264 7814.51,2366.219">
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n10" to="n11" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7815.58,2299.144 7817.939,2366.098">
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n12" to="n13" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7811.081,2366.339 7808.723,2299.385">
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n14" to="n15" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7807.652,2366.46 7805.294,2299.506">
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="193" from="n16" to="n17" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7931.919,2396.248 7857.279,2405.656">
        <param key="womd_lane_id" value="193"/>
    </edge>
    <edge id="194" from="n18" to="n19" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7932.348,2399.652 7857.708,2409.06">
        <param key="womd_lane_id" value="194"/>
    </edge>
    <edge id="195" from="n20" to="n21" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7856.85,2402.252 7931.49,2392.844">
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="196" from="n22" to="n23" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7856.421,2398.848 7931.061,2389.44">
        <param key="womd_lane_id" value="196"/>
    </edge>
    <edge id="197" from="n24" to="n25" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7825.692,2518.74 7817.653,2451.646">
        <param key="womd_lane_id" value="197"/>
    </edge>
    <edge id="198" from="n26" to="n27" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7822.285,2519.148 7814.246,2452.054">
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="199" from="n28" to="n29" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7821.06,2451.238 7829.099,2518.332">
        <param key="womd_lane_id" value="199"/>
    </edge>
    <edge id="200" from="n30" to="n31" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7824.467,2450.829 7832.505,2517.924">
        <param key="womd_lane_id" value="200"/>
    </edge>
    <edge id="201" from="n1" to="n20" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7771.574,2407.214 7776.573,2407.242 7782.072,2407.226 7787.071,2407.169 7792.569,2407.061 7797.566,2406.921 7803.061,2406.722 7808.555,2406.475 7814.046,2406.18 7819.534,2405.839 7825.02,2405.45 7830.501,2405.014 7835.481,2404.577 7840.955,2404.051 7846.424,2403.478 7851.888,2402.857 7856.85,2402.252">
        <param key="womd_lane_id" value="201"/>
    </edge>
    <edge id="204" from="n3" to="n22" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7771.607,2403.783 7776.579,2403.811 7782.048,2403.795 7787.02,2403.739 7792.488,2403.631 7797.458,2403.492 7802.924,2403.293 7808.387,2403.048 7813.849,2402.755 7819.307,2402.415 7824.763,2402.028 7830.215,2401.595 7835.168,2401.16 7840.612,2400.637 7846.052,2400.067 7851.486,2399.45 7856.421,2398.848">
        <param key="womd_lane_id" value="204"/>
    </edge>
    <edge id="207" from="n3" to="n14" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7771.607,2403.783 7774.598,2403.779 7777.09,2403.719 7779.579,2403.598 7782.064,2403.402 7784.045,2403.183 7786.019,2402.897 7787.979,2402.533 7789.92,2402.08 7791.834,2401.521 7793.244,2401.023 7794.625,2400.45 7795.969,2399.794 7797.265,2399.049 7798.504,2398.213 7799.675,2397.282 7800.765,2396.259 7801.768,2395.15 7802.677,2393.963 7803.49,2392.709 7804.209,2391.398 7804.839,2390.042 7805.549,2388.179 7805.993,2386.751 7806.484,2384.819 7806.871,2382.863 7807.171,2380.892 7807.396,2378.911 7807.556,2376.923 7807.68,2374.434 7807.733,2371.942 7807.726,2369.45 7807.652,2366.46">
        <param key="womd_lane_id" value="207"/>
    </edge>
    <edge id="210" from="n9" to="n28" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7814.51,2366.219 7814.933,2376.685 7815.491,2387.644 7816.166,2398.597 7816.918,2409.045 7817.82,2419.982 7818.791,2430.411 7819.87,2440.831 7821.06,2451.238">
        <param key="womd_lane_id" value="210"/>
    </edge>
    <edge id="213" from="n11" to="n30" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7817.939,2366.098 7818.36,2376.529 7818.917,2387.451 7819.589,2398.367 7820.339,2408.78 7821.238,2419.679 7822.205,2430.074 7823.281,2440.458 7824.467,2450.829">
        <param key="womd_lane_id" value="213"/>
    </edge>
    <edge id="216" from="n11" to="n22" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7817.939,2366.098 7818.078,2369.091 7818.251,2371.581 7818.487,2374.067 7818.73,2376.049 7819.029,2378.024 7819.393,2379.988 7819.833,2381.936 7820.362,2383.862 7820.996,2385.756 7821.55,2387.148 7822.179,2388.507 7822.891,2389.824 7823.693,2391.09 7824.587,2392.291 7825.576,2393.415 7826.658,2394.451 7827.827,2395.388 7829.072,2396.22 7830.382,2396.946 7831.744,2397.568 7833.147,2398.092 7834.581,2398.524 7836.038,2398.874 7838.004,2399.226 7839.986,2399.466 7841.978,2399.611 7843.975,2399.675 7845.972,2399.669 7848.467,2399.581 7850.958,2399.417 7853.445,2399.189 7856.421,2398.848">
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="219" from="n17" to="n4" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7857.279,2405.656 7852.319,2406.261 7846.858,2406.882 7841.391,2407.456 7835.92,2407.982 7830.942,2408.42 7825.463,2408.857 7819.98,2409.248 7814.494,2409.591 7809.005,2409.887 7803.514,2410.137 7798.021,2410.339 7793.026,2410.482 7787.531,2410.594 7782.034,2410.657 7776.538,2410.673 7771.541,2410.645">
        <param key="womd_lane_id" value="219"/>
    </edge>
    <edge id="222" from="n19" to="n6" priority="2" numLanes="1" speed="13.411" width="3.431" spreadType="center" disallow="pedestrian" shape="7857.708,2409.06 7852.75,2409.665 7847.291,2410.286 7841.827,2410.86 7836.358,2411.387 7830.885,2411.868 7825.407,2412.302 7819.927,2412.69 7814.443,2413.031 7808.956,2413.325 7803.468,2413.573 7797.977,2413.774 7792.984,2413.915 7787.491,2414.026 7781.997,2414.089 7776.502,2414.104 7771.508,2414.076">
        <param key="womd_lane_id" value="222"/>
    </edge>
    <edge id="225" from="n19" to="n30" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7857.708,2409.06 7854.747,2409.464 7852.287,2409.851 7849.836,2410.293 7847.398,2410.802 7844.978,2411.39 7843.059,2411.928 7841.162,2412.536 7839.293,2413.227 7837.461,2414.01 7836.12,2414.668 7834.386,2415.649 7833.137,2416.469 7831.943,2417.367 7830.813,2418.345 7829.757,2419.402 7828.785,2420.537 7827.904,2421.743 7827.117,2423.013 7826.426,2424.338 7825.828,2425.707 7825.32,2427.112 7824.771,2429.027 7824.447,2430.486 7824.118,2432.451 7823.892,2434.43 7823.754,2436.418 7823.692,2438.409 7823.694,2440.402 7823.775,2442.891 7823.929,2445.377 7824.143,2447.858 7824.467,2450.829">
        <param key="womd_lane_id" value="225"/>
    </edge>
    <edge id="228" from="n25" to="n12" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7817.653,2451.646 7816.466,2441.264 7815.34,2430.376 7814.375,2419.971 7813.478,2409.061 7812.73,2398.639 7812.058,2387.713 7811.503,2376.78 7811.081,2366.339">
        <param key="womd_lane_id" value="228"/>
    </edge>
    <edge id="231" from="n27" to="n14" priority="2" numLanes="1" speed="20.117" width="3.431" spreadType="center" disallow="pedestrian" shape="7814.246,2452.054 7813.055,2441.637 7811.925,2430.712 7810.957,2420.273 7810.057,2409.326 7809.273,2398.37 7808.633,2387.905 7808.075,2376.936 7807.652,2366.46">
        <param key="womd_lane_id" value="231"/>
    </edge>
    <edge id="234" from="n27" to="n6" priority="2" numLanes="1" speed="11.176" width="3.431" spreadType="center" disallow="pedestrian" shape="7814.246,2452.054 7813.861,2449.091 7813.409,2446.137 7812.971,2443.685 7812.465,2441.247 7811.881,2438.826 7811.347,2436.907 7810.744,2435.008 7810.064,2433.136 7809.295,2431.298 7808.654,2429.949 7807.706,2428.197 7806.918,2426.928 7805.761,2425.307 7804.81,2424.154 7803.79,2423.063 7802.702,2422.04 7801.549,2421.089 7800.338,2420.214 7799.076,2419.416 7797.323,2418.469 7795.967,2417.843 7794.113,2417.114 7792.696,2416.64 7790.78,2416.095 7788.841,2415.639 7786.885,2415.261 7784.917,2414.951 7782.446,2414.646 7779.966,2414.418 7777.481,2414.256 7774.495,2414.133 7771.508,2414.076">
        <param key="womd_lane_id" value="234"/>
    </edge>
</edges>
